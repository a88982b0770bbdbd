// Momentum predictor.

// Fluid only: the equations as they were before the coupling (bit-identical).
// Coupled: the volume-averaged momentum equation (Zhou et al. 2010, J. Fluid
// Mech. 661:482, Eq. 4 (model A) and its model-B form; Anderson & Jackson 1967):
//   d(alpha U)/dt + div(phi U) - div(alpha nu (grad U + grad U^T - 2/3 div U I))
//       = -(alpha | 1) grad p + (alpha | 1) f_drive + S - K U
// (alpha nu: nu mu_r(1 - alpha) with the suspension viscosity closure)
// (the transpose part, zero for constant alpha and div U = 0, is explicit,
// fvc::div(alpha nu dev2(T(grad U))) as in OpenFOAM's laminar divDevSigma)
// with phi = alpha_f U_f . S_f the superficial flux; ddtAlpha off writes
// alpha dU/dt instead of d(alpha U)/dt (and drops d(alpha)/dt in pEqn.H);
// solidFlux writes alpha dU/dt + U div J, d(alpha)/dt = div J in pEqn.H.
// The particle force is S - fvm::Sp(K, U): explicit part and implicit
// coefficient from ParticleCoupling (K = 0 for explicit coupling).
tmp<fvVectorMatrix> tUEqn;
if (!coupling.active())
{
    tUEqn = tmp<fvVectorMatrix>
    (
        new fvVectorMatrix
        (
            fvm::ddt(U)
          + fvm::div(phi, U)
          - fvm::laplacian(nu, U)
         ==
            driving.source()
        )
    );
}
else
{
    const volScalarField& alpha = coupling.alpha();
    // The viscous stress: the fluid phase's alpha nu, or with the suspension
    // viscosity closure the mixture's nu mu_r(1 - alpha) (ParticleCoupling.H).
    tmp<volScalarField> tAlphaNu;
    tmp<surfaceScalarField> tAlphaNuf;
    if (coupling.suspensionViscosity())
    {
        tAlphaNu = tmp<volScalarField>(new volScalarField("alphaNu", coupling.mixtureViscosity()));
        tAlphaNuf = fvc::interpolate(tAlphaNu());
    }
    else
    {
        tAlphaNu = alpha*nu;
        tAlphaNuf = fvc::interpolate(alpha)*nu;
    }
    const volScalarField& alphaNu = tAlphaNu();
    const surfaceScalarField& alphaNuf = tAlphaNuf();
    tmp<volVectorField::Internal> drive(driving.source());
    if (coupling.modelA())
    {
        drive.ref() *= alpha();
    }
    // forceDiscretisation cell: the explicit source S at the cell centres (in H, so Rhie-Chow
    // puts flux(rAU S) on the faces); face: not in the matrix, it enters as the face flux
    // flux(rAU S) and is reconstructed (the predictor below and pEqn.H).
    tmp<volVectorField::Internal> tSexp
    (
        coupling.faceForces()
      ? tmp<volVectorField::Internal>
        (
            new volVectorField::Internal
            (
                IOobject("zeroSource", runTime.timeName(), mesh),
                mesh, dimensionedVector(coupling.explicitSource().dimensions(), Zero)
            )
        )
      : tmp<volVectorField::Internal>(coupling.explicitSource()())
    );
    tUEqn = tmp<fvVectorMatrix>
    (
        new fvVectorMatrix
        (
            (
                coupling.ddtAlpha()
              ? fvm::ddt(alpha, U)
              : coupling.solidFluxDdt()
              ? alpha()*fvm::ddt(U) + fvm::SuSp(coupling.solidFluxDivergence(), U)
              : alpha()*fvm::ddt(U)
            )
          + fvm::div(phi, U)
          - fvm::laplacian(alphaNuf, U, "laplacian(nu,U)")
          - fvc::div(alphaNu*dev2(T(fvc::grad(U))), "div((nuEff*dev2(T(grad(U)))))")
         ==
            drive
          + tSexp()
          - fvm::Sp(coupling.implicitCoeff(), U)
        )
    );
    if (coupling.stresslet())
    {
        // The particles' stress (stresslet and the strain over their volume), explicit, as
        // face fluxes of the linearly interpolated stress (no extra divScheme needed).
        tUEqn.ref() -= fvc::div(mesh.Sf() & fvc::interpolate(coupling.particleStress()));
    }
}
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

// Response of the momentum operator to a unit driving gradient, for the
// flow-rate control (DrivingForce.H): the same ddt and diffusion, without
// convection. With convection (central differences, cell Peclet > 2 in a
// square duct at De = 50) the response was not positive; without it, it is
// the Stokes response, exact for a straight duct and within 1 % of the full
// one for the curved sector at De = 6.5 (G/Re changes by 0.5 % from Re 4 to 50).
// Coupled, the operator has the fluid fraction and the implicit drag too: in
// a packed bed the drag, not the viscous term, sets the response (without it
// the Newton step would be the empty duct's, orders of magnitude too large).
if (!coupling.active())
{
    volVectorField& U1 = driving.response();
    fvVectorMatrix opEqn
    (
        fvm::ddt(U1)
      - fvm::laplacian(nu, U1, "laplacian(nu,U)")
    );
    driving.updateResponse(opEqn);
}
else
{
    volVectorField& U1 = driving.response();
    const volScalarField& alpha = coupling.alpha();
    fvVectorMatrix opEqn
    (
        fvm::ddt(alpha, U1)
      - fvm::laplacian
        (
            coupling.suspensionViscosity()
          ? fvc::interpolate(coupling.mixtureViscosity())
          : fvc::interpolate(alpha)*nu,
            U1, "laplacian(nu,U)"
        )
      + fvm::Sp(coupling.implicitCoeff(), U1)
    );
    driving.updateResponse(opEqn);
}

if (pimple.momentumPredictor())
{
    if (coupling.active() && coupling.faceForces())
    {
        // Force and pressure gradient as face fluxes per unit rAU_f, reconstructed at the
        // cells (model A: alpha_f snGrad p on the faces): a force balanced by the pressure
        // on every face gives no cell acceleration (Mencinger & Zun 2007).
        const volScalarField rAU(1.0/UEqn.A());
        const surfaceScalarField rAUf(fvc::interpolate(rAU));
        tmp<surfaceScalarField> pGradFlux(fvc::snGrad(p)*mesh.magSf());
        if (coupling.modelA())
        {
            pGradFlux.ref() *= fvc::interpolate(coupling.alpha());
        }
        solve(UEqn == fvc::reconstruct(coupling.forceFlux(rAU)/rAUf - pGradFlux));
    }
    else if (coupling.active() && coupling.modelA())
    {
        solve(UEqn == -coupling.alpha()*fvc::grad(p));
    }
    else
    {
        solve(UEqn == -fvc::grad(p));
    }
}
