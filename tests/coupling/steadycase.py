"""Pieces shared by the deanFoam test cases written from Python (ergun.py, vansMms.py,
hinderedSettling.py, suspensionViscosity.py, displacementFlow.py): the FoamFile header, the
controlDict, a periodic cube's blockMesh, the second-order Gauss linear schemes (steady or Euler),
the steady numerics (GAMG pressure and PBiCGStab velocity to the given absolute tolerances, one
PIMPLE corrector, relaxation 0.9) and the transient ones (PISO, two pressure correctors, no
relaxation); transient_case writes a transient case's common files, mesh_and_run meshes and runs
it."""


def header(cls, obj):
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n" % (cls, obj)


def control_dict(end_time, dt, write_interval, precision=12):
    """deanFoam from time 0 to end_time in steps dt, ASCII fields every write_interval steps."""
    return header("dictionary", "controlDict") + """
application deanFoam; startFrom startTime; startTime 0; stopAt endTime; endTime %r; deltaT %r;
writeControl timeStep; writeInterval %r; purgeWrite 0; writeFormat ascii; writePrecision %d;
writeCompression off; timeFormat general; timePrecision 8; runTimeModifiable false;
""" % (end_time, dt, write_interval, precision)


def periodic_cube_block_mesh(L, n):
    """A cube of side L, n^3 cells, cyclic in all three directions."""
    cyc = lambda a, b: "    %s { type cyclic; neighbourPatch %s; faces (%%s); }\n" % (a, b)
    return header("dictionary", "blockMeshDict") + """
scale 1;
vertices ((0 0 0) (%(L)r 0 0) (%(L)r %(L)r 0) (0 %(L)r 0) (0 0 %(L)r) (%(L)r 0 %(L)r) (%(L)r %(L)r %(L)r) (0 %(L)r %(L)r));
blocks (hex (0 1 2 3 4 5 6 7) (%(n)d %(n)d %(n)d) simpleGrading (1 1 1));
boundary
(
""" % {"L": L, "n": n} + (cyc("xlo", "xhi") % "(0 4 7 3)") + (cyc("xhi", "xlo") % "(1 2 6 5)") \
        + (cyc("ylo", "yhi") % "(0 1 5 4)") + (cyc("yhi", "ylo") % "(3 7 6 2)") \
        + (cyc("zlo", "zhi") % "(0 3 2 1)") + (cyc("zhi", "zlo") % "(4 5 6 7)") + ");\n"


def fv_schemes(ddt="steadyState"):
    return header("dictionary", "fvSchemes") + """
ddtSchemes { default %s; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""" % ddt


def fv_solution(p_tol, u_tol):
    return header("dictionary", "fvSolution") + """
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance %g; relTol 0.01; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver PBiCGStab; preconditioner DILU; tolerance %g; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes; nOuterCorrectors 1; nCorrectors 1; consistent yes;
    nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0;
}
relaxationFactors { equations { ".*" 0.9; } fields { ".*" 1; } }
""" % (p_tol, u_tol)


def piso_solution(p_tol, u_tol):
    return header("dictionary", "fvSolution") + """
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance %g; relTol 0; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver PBiCGStab; preconditioner DILU; tolerance %g; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; consistent no;
    nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0;
}
""" % (p_tol, u_tol)


def mesh_and_run(d, exe, env):
    """blockMesh, then EXE (deanFoam) in case D, logs in D/log.*; exits with the log's tail on failure."""
    import os
    import subprocess
    import sys
    for cmd, log in (["blockMesh"], "log.blockMesh"), ([exe], "log.deanFoam"):
        with open(os.path.join(d, log), "w") as f:
            if subprocess.run(cmd, cwd=d, stdout=f, stderr=subprocess.STDOUT, env=env).returncode != 0:
                sys.stdout.write(open(os.path.join(d, log)).read()[-2000:])
                sys.exit("%s failed in %s" % (cmd[0], d))


def transient_case(d, block_mesh_dict, end_time, dt, write_interval, nu, driving, p_tol, u_tol):
    """Case directory D of a transient deanFoam run: BLOCK_MESH_DICT, the controlDict (dt, ASCII
    fields every WRITE_INTERVAL steps), Euler schemes, PISO numerics to the absolute tolerances,
    viscosity NU and drivingForce { DRIVING } (steadyTolerance 0: to end_time). Returns
    w(rel, text), the writer of the case's other files (demProperties, 0/)."""
    import os
    for sub in ("system", "constant", "0"):
        os.makedirs(os.path.join(d, sub))

    def w(rel, text):
        with open(os.path.join(d, rel), "w") as f:
            f.write(text)
    w("system/blockMeshDict", block_mesh_dict)
    w("system/controlDict", control_dict(end_time, dt, write_interval))
    w("system/fvSchemes", fv_schemes("Euler"))
    w("system/fvSolution", piso_solution(p_tol, u_tol))
    w("constant/transportProperties", header("dictionary", "transportProperties") +
      "transportModel Newtonian;\nnu %r;\n" % nu)
    w("constant/deanFoamProperties", header("dictionary", "deanFoamProperties") +
      "drivingForce { %s }\nsteadyTolerance 0;\n" % driving)
    return w
