#pragma once
// Particle velocity and position under linear drag plus a constant acceleration, integrated
// exactly (exponential integrator). Pure functions: the caller evaluates beta (FluidForces.hpp,
// implicitCoeff) and the other forces at the start of the step and keeps them over the step.
//
//   m dv/dt = beta (u - v) + m a,  tau = m / beta   =>   v_inf = u + a tau,
//   v(t + dt) = v_inf + (v - v_inf) e^(-dt/tau)
//   x(t + dt) = x + v_inf dt + (v - v_inf) tau (1 - e^(-dt/tau))
//
// Why it is stable for dt >> tau: the error v - v_inf is multiplied by e^(-dt/tau), which lies in
// (0, 1) for every dt > 0, so the step is unconditionally stable and monotone (no overshoot of
// v_inf; the discrete relaxation is the exact one). Explicit Euler multiplies it by 1 - dt/tau:
// oscillating for dt/tau > 1 and divergent for dt/tau > 2. A neutrally buoyant cell (d = 15 um,
// water) has tau = rho d^2/(18 mu) ~ 1e-5 s, a hundred times below a CFD step of 1e-3 s.
// Implicit Euler (factor 1/(1 + dt/tau)) is also stable but relaxes at the wrong rate, O(dt/tau).
// The scheme is exact for constant u, beta and a; with beta = beta(Re_p) frozen over the step it
// is first order in the change of beta, which vanishes in the Stokes regime of cells.
#include "dem/core/Types.hpp"

#include <cmath>
#include <limits>

namespace dem::fluid {

struct DragStepResult {
    Vec3 x;
    Vec3 v;
};

// tau = m / beta; beta = 0 means no drag (tau = +infinity).
inline double relaxationTime(double mass, double beta) {
    if (!(mass > 0)) throw Error("drag integrator: particle mass must be > 0");
    if (!(beta >= 0)) throw Error("drag integrator: drag coefficient beta must be >= 0");
    return beta > 0 ? mass / beta : std::numeric_limits<double>::infinity();
}

// Stokes relaxation time rho_p d^2 / (18 mu).
inline double stokesRelaxationTime(double rhoP, double d, double mu) { return rhoP * d * d / (18 * mu); }

// One step from (x, v) with fluid velocity u, other acceleration a (forces other than drag over m,
// plus gravity), relaxation time tau (> 0, may be +infinity), time step dt (> 0).
inline DragStepResult exponentialDragStep(const Vec3& x, const Vec3& v, const Vec3& u, const Vec3& a, double tau,
                                          double dt) {
    if (!(dt > 0)) throw Error("drag integrator: time step must be > 0");
    if (!(tau > 0)) throw Error("drag integrator: relaxation time must be > 0");
    if (std::isinf(tau)) return {x + v * dt + 0.5 * dt * dt * a, v + a * dt};  // no drag: free flight
    const double h = dt / tau;
    const double decay = std::exp(-h);
    const double oneMinus = -std::expm1(-h);  // 1 - e^-h without cancellation at small h
    const Vec3 vInf = u + a * tau;
    const Vec3 dev = v - vInf;
    return {x + vInf * dt + dev * (tau * oneMinus), vInf + dev * decay};
}

// The same step with a relaxation time per component (the components of x, v, u and a in one
// orthonormal frame; a wall's resistance differs normal and parallel to it, WallMobility.hpp):
// the drag is diagonal in that frame, so each component relaxes on its own as above.
inline DragStepResult exponentialDragStep(const Vec3& x, const Vec3& v, const Vec3& u, const Vec3& a,
                                          const Vec3& tau, double dt) {
    DragStepResult out;
    for (int k = 0; k < 3; ++k) {
        const DragStepResult c = exponentialDragStep(Vec3(x[k], 0, 0), Vec3(v[k], 0, 0), Vec3(u[k], 0, 0),
                                                     Vec3(a[k], 0, 0), tau[k], dt);
        out.x[k] = c.x[0];
        out.v[k] = c.v[0];
    }
    return out;
}

// The same step for a particle going round an axis of curvature (along z), taken in the
// cylindrical components (r, theta, z) at its start: eR, eTh the unit vectors there, r its distance
// from the axis; v, u, a Cartesian. A Cartesian step with u frozen moves the particle along the
// start's tangent: for speed U over dt it ends U^2 dt^2 / (2 r) outside the circle, a systematic
// outward drift of U^2 dt / (2 r) (0.3 mm/s at 0.13 m/s, r = 3 mm, dt = 1e-4 s, against lateral
// migration speeds of 10-100 um/s). In the local components the flow of a curved duct is
// independent of theta, so u and a are frozen there, and the turning of the path appears as the
// centrifugal and Coriolis terms of the acceleration in cylindrical components:
//   dv_r/dt     = ... + v_theta^2 / r,   dv_theta/dt = ... - v_r v_theta / r.
// Returns x = (dr, arc length along theta, dz) and v in the start's components (arcPosition maps
// them back).
// tauLocal: a relaxation time per local component (r, theta, z); the scalar overload below is
// the isotropic case.
inline DragStepResult cylindricalDragStep(const Vec3& eR, const Vec3& eTh, double r, const Vec3& v, const Vec3& u,
                                          const Vec3& a, const Vec3& tauLocal, double dt) {
    const Vec3 vl(v.dot(eR), v.dot(eTh), v.dot(Vec3::UnitZ()));
    const Vec3 ul(u.dot(eR), u.dot(eTh), u.dot(Vec3::UnitZ()));
    Vec3 al(a.dot(eR), a.dot(eTh), a.dot(Vec3::UnitZ()));
    al[0] += vl[1] * vl[1] / r;  // inertia of the turning path (centrifugal)
    al[1] -= vl[0] * vl[1] / r;  // Coriolis term of d(v_theta)/dt in cylindrical components
    // equal times (no wall correction): the same arithmetic with one exponential, not three
    if (tauLocal[0] == tauLocal[1] && tauLocal[1] == tauLocal[2])
        return exponentialDragStep(Vec3::Zero(), vl, ul, al, tauLocal[0], dt);
    return exponentialDragStep(Vec3::Zero(), vl, ul, al, tauLocal, dt);
}
inline DragStepResult cylindricalDragStep(const Vec3& eR, const Vec3& eTh, double r, const Vec3& v, const Vec3& u,
                                          const Vec3& a, double tau, double dt) {
    return cylindricalDragStep(eR, eTh, r, v, u, a, Vec3(tau, tau, tau), dt);
}

// The point at distance rNew from the axis through `centre` (along z), height z, at the angle of
// `from` about that axis advanced by arc / (mean of r0 and rNew): the end of a cylindricalDragStep
// of arc length `arc` that started at distance r0. eR, eTh: the unit vectors at the end.
inline Vec3 arcPosition(const Vec3& centre, const Vec3& from, double r0, double rNew, double arc, double z,
                        Vec3& eR, Vec3& eTh) {
    const Vec3 d = from - centre;
    const double theta = std::atan2(d.y(), d.x()) + arc / (0.5 * (r0 + rNew));  // arc / mean radius
    eR = Vec3(std::cos(theta), std::sin(theta), 0);
    eTh = Vec3(-std::sin(theta), std::cos(theta), 0);
    return centre + rNew * eR + z * Vec3::UnitZ();
}

}  // namespace dem::fluid
