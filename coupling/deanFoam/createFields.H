// Fields, transport properties and the driving force.

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// The coupled patches as the solver keeps them (evaluateCoupled.H): after
// decomposePar the first step's grad p (and grad U for the lift) at the
// particles and the face interpolates of U used wrong neighbour values on the
// seam, and a restart differed by 5.7e-5 of the mean particle velocity at its
// first step.
Foam::deanDem::evaluateCoupled(U);
Foam::deanDem::evaluateCoupled(p);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// Newtonian, constant kinematic viscosity (constant/transportProperties).
IOdictionary transportProperties
(
    IOobject("transportProperties", runTime.constant(), mesh, IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE)
);
dimensionedScalar nu("nu", dimViscosity, transportProperties);
if (!(nu.value() > 0))
{
    FatalIOErrorInFunction(transportProperties)
        << "nu = " << nu.value() << " is not allowed (must be > 0, m^2/s)"
        << exit(FatalIOError);
}

// constant/deanFoamProperties: driving force and the steady-state stop.
IOdictionary deanFoamProperties
(
    IOobject("deanFoamProperties", runTime.constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
);
for (const word& k : deanFoamProperties.toc())
{
    // `parameters` is free: a case #includes its geometry file there and
    // refers to it as $:parameters.Ubar.
    if (k != "drivingForce" && k != "steadyTolerance" && k != "parameters")
    {
        FatalIOErrorInFunction(deanFoamProperties)
            << "key '" << k << "' is not allowed (allowed: drivingForce,"
            << " steadyTolerance, parameters)"
            << exit(FatalIOError);
    }
}
const scalar steadyTolerance =
    deanFoamProperties.getOrDefault<scalar>("steadyTolerance", 0);
if (steadyTolerance < 0)
{
    FatalIOErrorInFunction(deanFoamProperties)
        << "steadyTolerance = " << steadyTolerance
        << " is not allowed (must be >= 0; 0 runs to endTime)" << exit(FatalIOError);
}

Foam::deanDem::DrivingForce driving(U, deanFoamProperties);

Info<< "deanFoam: nu = " << nu.value() << " m^2/s, steadyTolerance = "
    << steadyTolerance << nl;
driving.report(Info);
Info<< endl;

// The CFD-DEM coupling (ParticleCoupling.H): off, and the equations above
// unchanged, when the case has no constant/demProperties.
Foam::deanDem::ParticleCoupling coupling(mesh, U, p, nu, driving.targetVelocity());
// oneWay solves no fluid: max|dU| is 0 from the first step, so a steady criterion would stop the
// run after steadyWindow steps (and write alpha between its deposits, ParticleCoupling::evolve).
if (coupling.active() && !coupling.solveFluid() && steadyTolerance > 0)
{
    FatalIOErrorInFunction(deanFoamProperties)
        << "steadyTolerance = " << steadyTolerance << " is not allowed with coupling mode oneWay"
        << " (the fluid is frozen, nothing converges): set steadyTolerance 0 (run to endTime)"
        << exit(FatalIOError);
}
// A restart reads phi as written, already superficial.
const bool phiRead =
    IOobject("phi", runTime.timeName(), mesh).typeHeaderOk<surfaceScalarField>(true);
if (coupling.active() && !phiRead)
{
    // The flux of the volume-averaged equations is the superficial one,
    // alpha_f (U . S), the flux continuity balances: d(alpha)/dt + div(phi) = 0.
    phi = fvc::interpolate(coupling.alpha())*phi;
    phi.oldTime() = phi;
}
