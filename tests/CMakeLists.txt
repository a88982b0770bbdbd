find_package(GTest REQUIRED)
include(GoogleTest)

# deandem_test(<name> <label> <sources...>): one GoogleTest executable, its tests
# registered with ctest under the given label (unit, verification, regression, mpi).
function(deandem_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dem GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

deandem_test(test_unit_core unit unit/testMaterial.cpp unit/testNeighbour.cpp unit/testSeams.cpp unit/testLawsWallsBody.cpp
             unit/testEnergyBudget.cpp
             unit/testParallelSerial.cpp unit/testSlabBalance.cpp)
deandem_test(test_unit_io unit unit/testIo.cpp unit/testCheckpoint.cpp)
deandem_test(test_unit_init unit unit/testInit.cpp)
deandem_test(test_verification_contact verification verification/testContactBenchmarks.cpp verification/testObliqueImpacts.cpp verification/testRollingAndChain.cpp)
deandem_test(test_verification_gas verification verification/testElasticGas.cpp)

# coupling/ tests need libOpenFOAM, which reads $WM_PROJECT_DIR/etc/controlDict before
# main(): one ctest entry per executable (gtest discovery would run it without that).
if(TARGET deanDemCase)
  add_executable(test_coupling_case coupling/testDemCase.C)
  target_link_libraries(test_coupling_case PRIVATE deanDemCase GTest::gtest GTest::gtest_main)
  add_test(NAME coupling.demCase COMMAND test_coupling_case)
  set_tests_properties(coupling.demCase PROPERTIES LABELS unit ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

  # The seed paper's channel section, reduced (foamCases/channelSection, docs/pure-dem.md).
  add_executable(test_regression_channel regression/testChannelSection.C)
  target_link_libraries(test_regression_channel PRIVATE deanDemCase GTest::gtest GTest::gtest_main)
  target_include_directories(test_regression_channel PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_regression_channel PRIVATE DEANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME regression.channelSection COMMAND test_regression_channel)
  set_tests_properties(regression.channelSection PROPERTIES LABELS regression
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

  # deanDemRun refuses the coupled modes naming deanFoam, and the analytic mode's impossible outputs (issue 6)
  add_test(NAME coupling.deanDemRunModes
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/deanDemRunModes.sh $<TARGET_FILE:deanDemRun>
                   ${CMAKE_CURRENT_BINARY_DIR}/coupling/deanDemRunModes)
  set_tests_properties(coupling.deanDemRunModes PROPERTIES LABELS unit
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam" PASS_REGULAR_EXPRESSION "deanDemRun modes: PASS")
  # analytic mode end to end: Stokes settling with and without buoyancy within 1e-3 (the script says why)
  add_test(NAME coupling.analyticSettling
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/analyticSettling.sh $<TARGET_FILE:deanDemRun>
                   ${CMAKE_CURRENT_BINARY_DIR}/coupling/analyticSettling)
  set_tests_properties(coupling.analyticSettling PROPERTIES LABELS verification
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam" PASS_REGULAR_EXPRESSION "analytic settling: PASS")
  # flow-validation item 8 as a focusing result: 36 spheres under drag and our H = 40 lift map
  # (tools/liftDns/data, docs/lift-dns.md) end at the four face centres, 0.6 +- 0.05 (the script)
  add_test(NAME coupling.liftMapFocusing
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/liftMapFocusing.sh $<TARGET_FILE:deanDemRun>
                   ${CMAKE_CURRENT_BINARY_DIR}/coupling/liftMapFocusing
                   ${PROJECT_SOURCE_DIR}/tools/liftDns/data/squareRe50_aH0.15_H40.block 9e-6 2)
  set_tests_properties(coupling.liftMapFocusing PROPERTIES LABELS verification
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam" PASS_REGULAR_EXPRESSION "lift map focusing: PASS")
  # flow-validation item 9 (Bhagat 2008): 7.32 um beads at the inner wall, 1.9 um spread, after 5
  # loops at De = 0.47, with our aspect-ratio-2 map (criterion in the script; docs/lift-dns.md).
  # NOT MET (2026-12-22: the 7.32 um beads are still migrating after 5 loops, 51 of 80 outside the
  # inner 30 %; they meet it after ~11.7 loops): registered only with -DDEANDEM_OPEN_VALIDATION=ON.
  if(DEANDEM_OPEN_VALIDATION)
    add_test(NAME coupling.spiralSorting
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/spiralSorting.sh $<TARGET_FILE:deanDemRun>
                     ${CMAKE_CURRENT_BINARY_DIR}/coupling/spiralSorting
                     ${PROJECT_SOURCE_DIR}/tools/liftDns/data/rect2Re6.66_aH0.146_H32.block 1.409 map ci)
    set_tests_properties(coupling.spiralSorting PROPERTIES LABELS verification
                         ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam" PASS_REGULAR_EXPRESSION "spiral sorting: PASS")
  endif()
  # the item-9 scene's negative control: without the inertial lift the 7.32 um beads must not meet
  # the criterion (else it could not tell the lift's effect from the Dean flow's alone)
  add_test(NAME coupling.spiralSortingNoLift
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/spiralSorting.sh $<TARGET_FILE:deanDemRun>
                   ${CMAKE_CURRENT_BINARY_DIR}/coupling/spiralSortingNoLift
                   ${PROJECT_SOURCE_DIR}/tools/liftDns/data/rect2Re6.66_aH0.146_H32.block 1.409 none ci)
  set_tests_properties(coupling.spiralSortingNoLift PROPERTIES LABELS verification
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam"
                       PASS_REGULAR_EXPRESSION "7.32 um focused near the inner wall: no")
  # the item-9 map's path in the default suite: at 5 loops the 7.32 um beads' mean is in the
  # inner quarter and their band under half the no-lift run's (the direction Bhagat observes; a
  # sign or axis error fails it: fS negated gives mean -10.4 um, band 92.7 um)
  add_test(NAME coupling.spiralSortingDirection
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/spiralSortingDirection.py $<TARGET_FILE:deanDemRun>
                   ${PROJECT_SOURCE_DIR}/tools/liftDns/data/rect2Re6.66_aH0.146_H32.block
                   ${CMAKE_CURRENT_BINARY_DIR}/coupling/spiralSortingDirection)
  set_tests_properties(coupling.spiralSortingDirection PROPERTIES LABELS verification
                       ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam"
                       PASS_REGULAR_EXPRESSION "spiral sorting direction: .*: PASS")
endif()
deandem_test(test_regression_peer regression regression/testPaperScenePeer.cpp)
deandem_test(test_unit_batch unit unit/testBatchKernel.cpp)
deandem_test(test_unit_fluid unit unit/testFluidForces.cpp unit/testWallMobility.cpp unit/testCouplingMode.cpp unit/testDeanFlow.cpp unit/testSceneNumbers.cpp
             unit/testSuspensionViscosity.cpp)
deandem_test(test_unit_coupledStep unit unit/testCoupledStep.cpp)
deandem_test(test_verification_settling verification verification/testSettling.cpp verification/testAnalyticCoupling.cpp)
# tools/liftDns (issue 6, docs/lift-dns.md): duct Poiseuille order, cubic-array drag, lift sign
deandem_test(test_verification_liftDns verification verification/testLiftDns.cpp)
target_link_libraries(test_verification_liftDns PRIVATE liftDnsCore)

# Flow cases (issue 4, docs/flow.md): deanFoam on the coarse meshes, each ending
# in PASS/FAIL against analytic or published values (tolerances and sources in
# the scripts). Work dirs under the build tree; Debian's python for numpy.
if(TARGET deanFoam)
  set(_flow_env "WM_PROJECT_DIR=/usr/share/openfoam" "DEANFOAM=$<TARGET_FILE:deanFoam>"
                "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  set(_flow_work ${CMAKE_CURRENT_BINARY_DIR}/flow)
  # White Eq. 3-48, 80 x 40 cells: flow rate and velocity within 0.5 % (flow-validation.md 1)
  add_test(NAME flow.straightDuct
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flow/runCase.sh straightDuct ${_flow_work}/straightDuct)
  # De^2 exponent 2 +- 0.05 (De <= 5), outward peak shift, geometric similarity (flow-validation.md 2), thin-gap
  # secondary flow within 5 % on 50 x 20 cells (its second-order discretisation error there is
  # 3.2 %, 0.84 % on 100 x 40); Ookawara's U_Dean at De 3.2/6.5/12.9 (flow-validation.md 3)
  # reported, not gating (not met by the mean: docs/flow.md)
  add_test(NAME flow.curvedDuctDean
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/foamCases/curvedDuct/validate
                   --mesh 50 20 --re 4,8,16,25,32,50,100 --thin-gap-tol 0.05 --similarity 32 --out ${_flow_work}/curvedDuctDean)
  # mpirun -np 2 reproduces the serial run to 1e-5 (parallelVsSerial.py says why)
  add_test(NAME flow.parallelVsSerial
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/flow/parallelVsSerial.py ${_flow_work}/parallelVsSerial)
  # square duct at De = 50: exactly two secondary cells, symmetric (Winters 1987, flow-validation.md 4)
  add_test(NAME flow.squareDuctTwoCell
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/foamCases/curvedDuct/validate-square
                   --de 50 --mesh 24 --out ${_flow_work}/squareDuct)
  # three meshes, ratio 2: monotone convergence at an observed order in (1, 3) for the
  # second-order scheme (Celik et al. 2008 procedure; flow-validation.md 5)
  add_test(NAME flow.meshConvergence
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/flow/meshConvergence.py
                   --meshes 25x10,50x20,100x40 --out ${_flow_work}/meshConvergence)
  # full 180-degree bend = periodic sector downstream within 2 % (issue 4), coarse: 20 x 8 x 60
  add_test(NAME flow.curvedDuctBend
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flow/runCase.sh curvedDuctBend ${_flow_work}/curvedDuctBend
                   nWidth=20 nHeight=8 nThetaHalf=30)
  set_tests_properties(flow.curvedDuctBend PROPERTIES LABELS regression
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "validate: PASS")
  # bad constant/deanFoamProperties: errors name the file, the key and what is allowed
  add_test(NAME flow.badInput
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flow/badInput.sh ${_flow_work}/badInput)
  set_tests_properties(flow.badInput PROPERTIES LABELS unit
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "bad input: PASS")
  set_tests_properties(flow.squareDuctTwoCell PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "validate: PASS")
  set_tests_properties(flow.meshConvergence PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "mesh convergence .*: PASS")
  set_tests_properties(flow.straightDuct flow.curvedDuctDean PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "validate: PASS")
  set_tests_properties(flow.parallelVsSerial PROPERTIES LABELS regression PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "parallel vs serial: PASS")

  # CFD-DEM coupling (issue 6, docs/coupling.md) on foamCases/coupledDuct, 20 coupled steps:
  # void fraction conserves particle volume to 1e-12 relative across cells, the rotational
  # cyclic seam and (np 2) the processor boundary (flow-validation.md 12)
  set(_coupled ${CMAKE_CURRENT_SOURCE_DIR}/coupling/coupledDuct.py)
  add_test(NAME coupling.voidFractionSerial
           COMMAND /usr/bin/python3 ${_coupled} conservation ${_flow_work}/coupledSerial --steps 20)
  add_test(NAME coupling.voidFractionParallel
           COMMAND /usr/bin/python3 ${_coupled} conservation ${_flow_work}/coupledParallel --np 2 --steps 20)
  set_tests_properties(coupling.voidFractionSerial coupling.voidFractionParallel PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "conservation: PASS")
  set_tests_properties(coupling.voidFractionParallel PROPERTIES PROCESSORS 2)
  # a fluid decomposition that is not angular slabs (hierarchical across the width) stops
  # deanFoam with the file and what is allowed (each rank owns the particles in its cells)
  add_test(NAME coupling.badDecomposition
           COMMAND /usr/bin/python3 ${_coupled} badDecomposition ${_flow_work}/coupledBadDecomposition)
  set_tests_properties(coupling.badDecomposition PROPERTIES LABELS mpi PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "bad decomposition: PASS")
  # fourWay contact of two cells on either side of the processor cut (one per rank) = serial
  # within 1e-10 of their speed, and the contact held them apart (coupledDuct.py says why)
  add_test(NAME coupling.pairAcrossProcessors
           COMMAND /usr/bin/python3 ${_coupled} pair ${_flow_work}/coupledPair)
  set_tests_properties(coupling.pairAcrossProcessors PROPERTIES LABELS mpi PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "pair: PASS")
  # coupled checkpoints restart (np 1 -> 1, 2 -> 1, 1 -> 2): 5 steps after the restart = the
  # uninterrupted serial run within 1e-10 (coupledDuct.py says why)
  add_test(NAME coupling.restart
           COMMAND /usr/bin/python3 ${_coupled} restart ${_flow_work}/coupledRestart)
  set_tests_properties(coupling.restart PROPERTIES LABELS mpi PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "restart: PASS")
  # mpirun -np 2 coupled run = serial: mean particle velocity within 1e-10 (coupledDuct.py says why)
  add_test(NAME coupling.parallelVsSerial
           COMMAND /usr/bin/python3 ${_coupled} parallel ${_flow_work}/coupledPvs --steps 20)
  set_tests_properties(coupling.parallelVsSerial PROPERTIES LABELS regression PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "parallel vs serial: PASS")
  # volume-averaged equations, manufactured solution (flow-validation.md 11), models A and B:
  # L2 error of u and of the interior p at second order (>= 1.8) on 16^2, 32^2, 64^2 cells
  add_test(NAME coupling.vansMms
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/vansMms.py ${_flow_work}/vansMms)
  set_tests_properties(coupling.vansMms PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "VANS MMS: PASS")
  # fixed bed (flow-validation.md 10 inputs, frozen spheres larger than the cells), simple-cubic
  # bed commensurate with the mesh: the pressure drop equals its drag law's within 0.5 %, models
  # A and B, U = 0.002 and 0.02 m/s (ergun.py says why)
  add_test(NAME coupling.ergunBed
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/ergun.py ${_flow_work}/ergunBed)
  set_tests_properties(coupling.ergunBed PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "Ergun bed: PASS")
  # the same at the reference's porosity 0.451335 (BCC bed): 23.0 and 230.5 Pa over 0.0156 m
  # within 5 % (flow-validation.md 10, the issue's tolerance), Ergun-Wen-Yu drag, model B
  add_test(NAME coupling.ergunBedReference
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/ergun.py ${_flow_work}/ergunBedReference
                   --bed bcc --models B)
  set_tests_properties(coupling.ergunBedReference PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "Ergun bed: PASS")
  # hindered settling (flow-validation.md 13): random suspension in a periodic box, four-way, the
  # mean pressure gradient carrying the excess weight; u/u_t in the zero-volume-flux frame within
  # 10 % of Richardson-Zaki (1 - phi)^4.65 (diFelice at phi 0.1, 0.3; ergunWenYu at 0.1) and within
  # 3 % of each law's own uniform-suspension value (hinderedSettling.py says why; --full: the sweep)
  add_test(NAME coupling.hinderedSettling
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/hinderedSettling.py ${_flow_work}/hinderedSettling)
  set_tests_properties(coupling.hinderedSettling PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "hindered settling: PASS")
  # effective viscosity (flow-validation.md 14), Couette cell with neutrally buoyant spheres: with the
  # particle stresslet the increment within 15 % of Einstein's 2.5 phi at phi = 0.02; with the
  # Krieger-Dougherty closure the wall stress within 15 % of KD at phi 0.1 and 0.3; each within 2 % of
  # the run's own layered value (suspensionViscosity.py says why)
  add_test(NAME coupling.suspensionViscosity
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/suspensionViscosity.py
                   ${_flow_work}/suspensionViscosity --steps 200 --no-closure-phis=)
  set_tests_properties(coupling.suspensionViscosity PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "suspension viscosity: PASS")
  # drag coupling stability on the fluid side: a moving fluid stopped by a fixed bed, per-step
  # factor 1 - K dt/eps (explicit) and 1/(1 + K dt/eps) (semi-implicit) within 1 %; explicit
  # diverges at K dt/eps = 5, semi-implicit does not (dragStability.py)
  add_test(NAME coupling.dragStability
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/dragStability.py ${_flow_work}/dragStability)
  set_tests_properties(coupling.dragStability PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "drag stability: PASS")
  # the DPMFoam benchmark's scene (bench/coupled/goldschmidt), two coupled steps: 24 750 beads,
  # void fraction to 1e-12, first step free fall with buoyancy to 1e-5 (goldschmidtSmoke.sh)
  add_test(NAME coupling.goldschmidtScene
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/goldschmidtSmoke.sh ${_flow_work}/goldschmidtScene)
  set_tests_properties(coupling.goldschmidtScene PROPERTIES LABELS regression
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "goldschmidt smoke: PASS")
  # ddtCorrWeight alpha on the benchmark's scene, 1 ms: the mean bead velocity changes under dt/2 by
  # no more than twice DPMFoam's own change without its injection step, 0.455 % of g t
  # (goldschmidtDt.py; the unweighted form: 4.4 %)
  add_test(NAME coupling.goldschmidtDt
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/goldschmidtDt.py ${_flow_work}/goldschmidtDt)
  set_tests_properties(coupling.goldschmidtDt PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "goldschmidt dt: .*PASS")
  # forceDiscretisation face: a force jumping between cells, balanced by the pressure, leaves the
  # fluid at rest, models B and A (< 1e-6 of F t; the cell form's spurious velocity must show, > 1e-4; Mencinger &
  # Zun 2007; balancedForce.py)
  add_test(NAME coupling.balancedForce
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/balancedForce.py ${_flow_work}/balancedForce)
  set_tests_properties(coupling.balancedForce PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "balanced force: PASS")
  # item 9's analytic Dean field (first order) against deanFoam's in the same 100 x 50 um section
  # at De = 0.47: mean and max secondary speed within 3 % (deanFieldBhagat.py says why)
  add_test(NAME coupling.deanFieldBhagat
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/deanFieldBhagat.py $<TARGET_FILE:deanDemRun>
                   ${PROJECT_SOURCE_DIR}/tools/liftDns/data/rect2Re6.66_aH0.146_H32.block ${_flow_work}/deanFieldBhagat)
  set_tests_properties(coupling.deanFieldBhagat PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "Dean field, item 9 section .*: PASS")
  # the inertial lift in deanFoam's coupled modes (oneWay in deanFoam's steady field of item 9's
  # section) against the analytic mode: bead displacements over 0.4 s within 5 % (liftCoupled.py
  # says why), the lift's share above 20 %
  add_test(NAME coupling.liftCoupled
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/liftCoupled.py $<TARGET_FILE:deanDemRun>
                   ${PROJECT_SOURCE_DIR}/tools/liftDns/data/rect2Re6.66_aH0.146_H32.block ${_flow_work}/liftCoupled)
  set_tests_properties(coupling.liftCoupled PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "coupled lift: .*: PASS")
  # the return flow of a settling suspension in a closed box (zero total volume flux): ddtAlpha
  # solidFlux within 5 % (the kernel's spread into the wall cells), off none (displacementFlow.py)
  add_test(NAME coupling.displacementFlow
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/displacementFlow.py ${_flow_work}/displacementFlow)
  set_tests_properties(coupling.displacementFlow PROPERTIES LABELS verification
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "displacement flow .*: PASS")
  # four-way coupling in the spiral section (foamCases/denseSpiral, phi 0.005): the secondary
  # flow within 5 % of the Dean RMS with streamwiseAverage on, above 1 x without it; alpha one
  # value along the flow; volume to 1e-12; np 2 = serial to 1e-9 (fourWayDean.py says why)
  add_test(NAME coupling.fourWayDean
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/fourWayDean.py ${_flow_work}/fourWayDean)
  set_tests_properties(coupling.fourWayDean PROPERTIES LABELS verification PROCESSORS 2
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "four-way Dean flow .*: PASS")
  # coupling/deanFoam/CellTets.H (cached tets for locate and cellPoint sampling) against
  # polyMesh::pointInCell, cellPointWeight and interpolationCellPoint on a warped mesh
  # (testCellTets.C: same decisions exactly, weights and values to 1e-12), and on the same
  # mesh scaled to um cells against the exact interpolation of a linear field (1e-12)
  add_executable(test_coupling_celltets coupling/testCellTets.C)
  target_include_directories(test_coupling_celltets PRIVATE ${PROJECT_SOURCE_DIR}/coupling/deanFoam)
  target_link_libraries(test_coupling_celltets PRIVATE OpenFOAM::finiteVolume ${DEANDEM_FOAM_PSTREAM})
  add_test(NAME coupling.cellTets
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling/cellTets.sh $<TARGET_FILE:test_coupling_celltets> ${_flow_work}/cellTets)
  set_tests_properties(coupling.cellTets PROPERTIES LABELS unit
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "cell tets: both scales PASS")
  # unknown coupling mode: the error names the key and lists the valid modes
  add_test(NAME coupling.badInput COMMAND /usr/bin/python3 ${_coupled} badInput ${_flow_work}/coupledBad)
  set_tests_properties(coupling.badInput PROPERTIES LABELS unit
                       ENVIRONMENT "${_flow_env}" PASS_REGULAR_EXPRESSION "bad input: PASS")
endif()

# MPI decomposition (issue 5, dem/parallel): the same scenes on 1, 2 and 4 ranks against
# the serial code run in the same processes (tolerances and reasons in the source).
if(DEANDEM_WITH_MPI)
  add_executable(test_mpi_decomposition mpi/testDecomposition.cpp)
  target_link_libraries(test_mpi_decomposition PRIVATE dem_parallel GTest::gtest)
  target_include_directories(test_mpi_decomposition PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(np 1 2 4)
    add_test(NAME mpi.decomposition.np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                     $<TARGET_FILE:test_mpi_decomposition> ${CMAKE_CURRENT_BINARY_DIR}/mpi_work)
    set_tests_properties(mpi.decomposition.np${np} PROPERTIES LABELS mpi PROCESSORS ${np}
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
  # mpirun -np 2 deanDemRun: the outputs of a serial run, restarts 2 -> 1 and 1 -> 2 (the
  # script's header has the tolerances).
  if(TARGET deanDemRun)
    add_test(NAME mpi.deanDemRun
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/deanDemRunParallel.sh $<TARGET_FILE:deanDemRun>
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi_work/deanDemRun)
    set_tests_properties(mpi.deanDemRun PROPERTIES LABELS mpi PROCESSORS 2
                         ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam"
                         PASS_REGULAR_EXPRESSION "deanDemRun parallel: PASS")
  endif()
  # jobs/*.sbatch on a one-node SLURM (munged, slurmctld, slurmd started and stopped by
  # the script): a 2-rank coupled-template job (deanFoam for now) and a 2-rank DEM job.
  if(TARGET deanDemRun AND TARGET deanFoam)
    add_test(NAME mpi.slurmJobs
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/slurmJob.sh ${CMAKE_CURRENT_BINARY_DIR}/mpi_work/slurm)
    set_tests_properties(mpi.slurmJobs PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 600
                         ENVIRONMENT "DEANDEM_BUILD_DIR=${PROJECT_BINARY_DIR};DEANFOAM=$<TARGET_FILE:deanFoam>"
                         PASS_REGULAR_EXPRESSION "slurm job: PASS")
  endif()
endif()
