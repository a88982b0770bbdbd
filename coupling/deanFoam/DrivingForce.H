/*---------------------------------------------------------------------------*\
    DeanDEM: flow-rate controlled driving force for periodic duct sections.

    A periodic section has no inlet or outlet, so the mean pressure drop that
    drives the flow is replaced by a body force (kinematic, m/s^2):

      straight:   f = G e                      (fixed unit direction e)
      azimuthal:  f = G (R0/r) e_theta         (about an axis; r from the axis)
      none:       f = 0 (a duct with inlet and outlet; Ubar is then only the
                  velocity scale of the steady-state test)

    The azimuthal form is the pressure gradient of a curved duct: the
    periodic part of the pressure is p' (r,z) and the mean part is
    p = -G R0 theta, whose gradient -(1/r) dp/dtheta e_theta = G R0/r e_theta
    falls as 1/r. A fixed vector would not be a gradient in an annulus and
    would drive a different flow (Dean 1928, Phil. Mag. 5:673; Berger, Talbot
    & Yao 1983, Annu. Rev. Fluid Mech. 15:461, Eq. 2.1). G is the gradient at
    r = R0 (the duct's centreline radius).

    The bulk velocity is measured with the weight w = R0/r (w = 1 straight):

      Ubar = sum_c w_c (e_c . U_c) V_c / sum_c w_c V_c

    which for an annular sector of angle dTheta is exactly the flow rate
    through one cross-section divided by its area, because
    int (u_theta/r) dV = dTheta int u_theta dA and int dV/r = dTheta A.

    G is adjusted after each pressure correction so that Ubar equals the
    target, like OpenFOAM's meanVelocityForce, with one difference that
    matters for pseudo-time marching to a steady state: meanVelocityForce
    takes the response of U to dG from the matrix diagonal (rAU w e), right
    when the time step is small (A ~ 1/dt) but an underestimate by about
    (height/cell size)^2 when dt exceeds the viscous time, and then the
    controller overshoots and diverges. Here the response is solved for:
    u1 = M^-1 (w e) with M the linear part of the momentum operator (ddt
    diagonal and diffusion; convection left out, see UEqn.H), so
    dG = (Ubar - Ubar(U))/Ubar(u1) is a Newton step on the flow rate (exact
    for Stokes flow, a close quasi-Newton step otherwise) and U += dG u1.
\*---------------------------------------------------------------------------*/
#ifndef DeanDEM_DrivingForce_H
#define DeanDEM_DrivingForce_H

#include "fvCFD.H"

namespace Foam
{
namespace deanDem
{

class DrivingForce
{
public:
    enum class Kind { none, straight, azimuthal };

    //- Reads the sub-dictionary `drivingForce` of dict (file is named in errors).
    DrivingForce(const volVectorField& U, const dictionary& dict);

    //- Explicit source for a new momentum matrix: G w e per cell [m/s^2], with
    //  the latest correction folded into G (the matrix now carries it).
    tmp<volVectorField::Internal> source();

    //- The field the response operator is built on (zero old times, so a
    //  fvm::ddt on it contributes its diagonal only).
    volVectorField& response();

    //- Solves op u1 = w e (op built on response()) and stores Ubar(u1).
    void updateResponse(fvVectorMatrix& op);

    //- After the last pressure corrector of a momentum matrix: the correction
    //  dG (relative to the G in that matrix) that makes the bulk velocity the
    //  target, and U += dG u1. By linearity U then solves the matrix built
    //  with G + dG, the one of the next outer iteration.
    void correct(volVectorField& U);

    //- Bulk velocity of U through the section (weighted as above) [m/s].
    scalar bulkVelocity(const volVectorField& U) const;

    scalar gradient() const { return G_ + dG_; }
    //- The force per cell now, G w e [m/s^2]: minus the mean (kinematic)
    //  pressure gradient it stands for, which particles feel too.
    tmp<vectorField> force() const { return (G_ + dG_)*we_; }
    scalar targetVelocity() const { return Ubar_; }
    Kind kind() const { return kind_; }

    //- Writes G into <time>/uniform/drivingForce (all digits), read back on
    //  restart; the response u1 (field Uresponse) is written with the fields.
    void write() const;

    //- One line for the start-up echo.
    void report(Ostream& os) const;

private:
    const fvMesh& mesh_;
    Kind kind_;
    scalar Ubar_;         // target bulk velocity
    scalar relaxation_;   // fraction of the computed correction applied
    vector axis_;         // azimuthal: unit axis
    point origin_;        // azimuthal: point on the axis
    scalar R0_;           // azimuthal: reference radius of G
    vector direction_;    // straight: unit flow direction
    scalar G_;            // gradient at R0 in the current momentum matrix [m/s^2]
    scalar dG_;           // correction found since that matrix was built
    vectorField we_;      // w e per cell
    scalarField w_;       // w per cell
    scalar sumWV_;        // sum w V over all processors
    volVectorField u1_;   // response of U to a unit gradient
    scalar a_;            // Ubar(u1)
};

} // End namespace deanDem
} // End namespace Foam

#endif
