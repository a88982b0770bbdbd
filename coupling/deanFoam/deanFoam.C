/*---------------------------------------------------------------------------*\
    deanFoam: DeanDEM's incompressible solver for curved (and straight) duct
    sections, with the DEM particles in-process when the case has a
    constant/demProperties (ParticleCoupling.H, docs/coupling.md).

    Equations (kinematic pressure p, constant viscosity nu, laminar):

      div U = 0
      dU/dt + div(U U) - div(nu grad U) = -grad p + f_drive [+ f_particles]

    For constant nu, div(nu (grad U)^T) = nu grad(div U) = 0, so the Laplacian
    form is the full Newtonian stress. f_drive is the flow-rate controlled
    body force of DrivingForce.H (azimuthal, proportional to 1/r, in a curved
    sector). Coupled, the volume-averaged form (model A or B, Zhou et al.
    2010) is solved instead, with the particle force as an explicit part and
    an implicit part (fvm::Sp) in UEqn.H and the fluid fraction in ddt, div,
    the stress and continuity (pEqn.H); with no particles the equations
    above are solved unchanged (the same code as before the coupling).

    Pressure-velocity coupling: PIMPLE (Issa 1986 PISO correctors inside
    SIMPLE-like outer iterations), with optional SIMPLEC ("consistent",
    Van Doormaal & Raithby 1984). A developed duct flow is reached by
    pseudo-time marching with a large implicit (Euler) step; the run stops
    when max|U^n - U^(n-1)|/Ubar < steadyTolerance (constant/deanFoamProperties)
    for 10 iterations in a row.
    With ddtSchemes steadyState and relaxation factors the same loop is SIMPLE.

    Usage: deanFoam [-case DIR] [-parallel]
    Needs WM_PROJECT_DIR set (libOpenFOAM reads etc/controlDict before main).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "OFstream.H"
#include "DrivingForce.H"
#include "ParticleCoupling.H"
#include "evaluateCoupled.H"

#include <chrono>

#include <malloc.h>

int main(int argc, char *argv[])
{
    // Every PISO step builds and frees many field temporaries of a few hundred kB
    // (a tensor field of 5 400 cells is 390 kB). glibc serves those by mmap or at the
    // top of the heap and gives them back at once (brk), so each one is faulted in
    // again: on the DPMFoam benchmark's scene that tripled the fluid's time (36 ms per
    // step against 12.8 ms with these settings; 7 500 brk calls and 3 s of system time
    // in 200 steps). Fixed thresholds keep freed memory in the heap for reuse.
    mallopt(M_MMAP_THRESHOLD, 256*1024*1024);
    mallopt(M_TRIM_THRESHOLD, 1024*1024*1024);

    argList::addNote
    (
        "Incompressible laminar PIMPLE solver for periodic straight and curved"
        " duct sections with a flow-rate controlled (azimuthal) driving force."
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    pimpleControl pimple(mesh);
    #include "createFields.H"
    #include "initContinuityErrs.H"

    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSeconds = [&wall0]()
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - wall0
        ).count();
    };

    // Per-step history: the figures the validation and benchmark scripts read.
    autoPtr<OFstream> history;
    if (Pstream::master())
    {
        const fileName dir(runTime.globalPath()/"postProcessing");
        mkDir(dir);
        history.reset(new OFstream(dir/"deanFoam.dat"));
        history()
            << "# time wallSeconds gradient_m/s2 UbarBeforeCorrection_m/s"
            << " maxDeltaU/Ubar Courant" << nl;
    }

    Info<< "\nStarting time loop\n" << endl;

    // Steady when max|dU|/Ubar < steadyTolerance for steadyWindow iterations
    // in a row: one quiet iteration is not enough (the second iteration of a
    // curved duct barely changes U while the radial pressure builds up).
    const label steadyWindow = 10;
    label quietIterations = 0;
    scalar dUrel = GREAT;
    bool converged = false;
    while (runTime.loop())
    {
        #include "CourantNo.H"
        Info<< "Time = " << runTime.timeName() << nl << endl;

        const volVectorField U0("U0", U);
        scalar ubBefore = 0;

        // Particles over this step with the fluid of the last one, then their
        // volume fraction and momentum exchange for this step's fluid solve.
        if (coupling.active())
        {
            coupling.evolve(driving.force());
            coupling.printStats(Info);
        }

        // --- Pressure-velocity PIMPLE corrector loop (oneWay: frozen fluid)
        const auto fluid0 = std::chrono::steady_clock::now();
        while (coupling.solveFluid() && pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        coupling.addFluidSeconds
        (
            std::chrono::duration<double>(std::chrono::steady_clock::now() - fluid0).count()
        );

        dUrel = gMax(mag(U.primitiveField() - U0.primitiveField()))
               /driving.targetVelocity();

        Info<< "deanFoam: step " << runTime.timeIndex()
            << "  G = " << driving.gradient()
            << "  Ubar(before correction) = " << ubBefore
            << "  max|dU|/Ubar = " << dUrel
            << "  wall " << wallSeconds() << " s" << endl;
        if (history.valid())
        {
            history()
                << runTime.timeName() << ' ' << wallSeconds() << ' '
                << driving.gradient() << ' ' << ubBefore << ' '
                << dUrel << ' ' << CoNum << endl;
        }

        quietIterations = (dUrel < steadyTolerance) ? quietIterations + 1 : 0;
        if (steadyTolerance > 0 && quietIterations >= steadyWindow)
        {
            Info<< "deanFoam: developed flow reached: max|dU|/Ubar = " << dUrel
                << " < steadyTolerance " << steadyTolerance
                << " after " << runTime.timeIndex() << " steps, "
                << wallSeconds() << " s wall" << endl;
            converged = true;
            runTime.writeNow();
            driving.write();
            coupling.write();
            break;
        }

        if (runTime.writeTime())
        {
            runTime.write();
            driving.write();
            coupling.write();
        }

        runTime.printExecutionTime(Info);
    }

    if (!converged && steadyTolerance > 0)
    {
        Info<< "deanFoam: WARNING endTime reached before steadyTolerance "
            << steadyTolerance << " (last max|dU|/Ubar = " << dUrel << ")"
            << endl;
        runTime.writeNow();
        driving.write();
        coupling.write();
    }

    coupling.report(Info);
    Info<< "deanFoam: final G = " << driving.gradient()
        << " m/s^2, Ubar = " << driving.bulkVelocity(U)
        << " m/s, wall " << wallSeconds() << " s" << nl << "End" << nl << endl;

    return 0;
}
