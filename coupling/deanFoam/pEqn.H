// Pressure corrector (Rhie-Chow flux from H/A, Issa 1986), then the
// flow-rate correction of the driving force.

if (!coupling.active())
{
    volScalarField rAU(1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rAU)*fvc::ddtCorr(U, phi)
    );

    // Closed (periodic + wall) domain: fluxes must sum to zero for the Poisson
    // equation to be solvable.
    adjustPhi(phiHbyA, U, p);

    tmp<volScalarField> rAtU(rAU);
    if (pimple.consistent())
    {
        // SIMPLEC (Van Doormaal & Raithby 1984)
        rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);
        phiHbyA += fvc::interpolate(rAtU() - rAU)*fvc::snGrad(p)*mesh.magSf();
        HbyA -= (rAU - rAtU())*fvc::grad(p);
    }

    constrainPressure(p, U, phiHbyA, rAtU());

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(rAtU(), p) == fvc::div(phiHbyA)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux();
        }
    }

    p.relax();

    U = HbyA - rAtU()*fvc::grad(p);
    U.correctBoundaryConditions();
}
else
{
    // Volume-averaged continuity d(alpha)/dt + div(alpha_f U_f . S_f) = 0
    // (the first term switchable, ddtAlpha: on, off, or solidFlux's div J). Momentum gives
    // U = HbyA - rAU (alpha | 1) grad p (model A | B), so the superficial flux is
    // phi = alpha_f phiHbyA - alpha_f (alpha_f | 1) rAU_f snGrad(p) |S_f| and
    // the pressure equation
    //   laplacian(alpha_f (alpha_f | 1) rAU_f, p) = div(alpha_f phiHbyA) + d(alpha)/dt.
    // With alpha = 1 it is the fluid-only equation.
    const volScalarField& alpha = coupling.alpha();
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
    const surfaceScalarField pWeight(coupling.modelA() ? alphaf : surfaceScalarField("one", alphaf/alphaf));
    const volScalarField pWeightC(coupling.modelA() ? alpha : volScalarField("one", alpha/alpha));

    volScalarField rAU(1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    const surfaceScalarField alphafOld("alphafOld", fvc::interpolate(alpha.oldTime()));
    surfaceScalarField phiU("phiU", phi/alphaf);
    phiU.oldTime() = phi.oldTime()/alphafOld;
    // Rhie-Chow's ddt correction on the interstitial flux phi/alpha_f, weighted by the
    // fluid fraction of the time derivative (ddtCorrWeight alpha): H holds alpha^o U^o/dt, so
    // the face flux of rAU H carries rAU alpha^o U^o/dt, and its consistent replacement by the
    // old face flux is rAU_f alpha_f^o (phi^o/alpha_f^o - U^o_f . S_f)/dt. Without the weight
    // (ddtCorrWeight one) the correction is 1/alpha too strong and the solution depends on dt
    // (docs/coupling.md, Goldschmidt benchmark over 1 ms: 3.5 % of g t at dt/2, weighted 0.45 %).
    tmp<surfaceScalarField> ddtCorrection(fvc::interpolate(rAU)*fvc::ddtCorr(U, phiU));
    if (coupling.ddtCorrAlphaWeighted())
    {
        ddtCorrection.ref() *= coupling.ddtAlpha() ? alphafOld : alphaf;
    }
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        alphaf*(fvc::flux(HbyA) + ddtCorrection)
    );
    // forceDiscretisation face: S is not in H (UEqn.H); its face flux flux(rAU S) joins here,
    // the same flux the cell formulation's HbyA carries, and the cell velocity is
    // reconstructed from the face fluxes below.
    tmp<surfaceScalarField> phiForces;
    if (coupling.faceForces())
    {
        // (PIMPLE consistent yes is refused at start-up: ParticleCoupling's constructor.)
        phiForces = coupling.forceFlux(rAU);
        phiHbyA += alphaf*phiForces();
    }
    adjustPhi(phiHbyA, U, p);

    tmp<volScalarField> rAtU(rAU);
    if (pimple.consistent())
    {
        rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);
        phiHbyA +=
            alphaf*pWeight*fvc::interpolate(rAtU() - rAU)*fvc::snGrad(p)*mesh.magSf();
        HbyA -= (rAU - rAtU())*pWeightC*fvc::grad(p);
    }

    const surfaceScalarField Dp("Dp", alphaf*pWeight*fvc::interpolate(rAtU()));
    // fixedFluxPressure walls: the gradient that makes the boundary flux
    // alpha_b U_b . S_b (alpha plays rho's part in OpenFOAM's compressible form).
    constrainPressure(p, alpha, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dp, p) == fvc::div(phiHbyA)
        );
        if (coupling.ddtAlpha())
        {
            pEqn -= fvc::ddt(alpha);
        }
        else if (coupling.solidFluxDdt())
        {
            pEqn -= coupling.solidFluxDivergence();
        }
        // Continuity d(alpha)/dt + div(phi) = m (m = 0 but for the
        // manufactured solution, ParticleCoupling::massSource).
        pEqn += coupling.massSource();
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux();
            if (coupling.faceForces())
            {
                // U = HbyA + rAU R((phiForces - alpha_f^-1 pressure flux) / rAU_f), R the
                // reconstruction: the cell velocity from the same face balance as phi.
                U = HbyA
                  + rAU*fvc::reconstruct((phiForces() - pEqn.flux()/alphaf)/fvc::interpolate(rAU));
            }
        }
    }

    p.relax();

    if (!coupling.faceForces())
    {
        U = HbyA - rAtU()*pWeightC*fvc::grad(p);
    }
    U.correctBoundaryConditions();
}

#include "continuityErrs.H"

// Flow-rate control once per momentum matrix, after its last PISO corrector:
// earlier correctors would see a corrected U with the uncorrected source.
if (pimple.corrPISO() == pimple.nCorrPISO())
{
    ubBefore = driving.bulkVelocity(U);
    driving.correct(U);
}
