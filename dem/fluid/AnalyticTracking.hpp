#pragma once
// Particle motion of the `analytic` coupling mode: dilute spheres in the analytic duct field
// (DeanFlow.hpp) under drag, the undisturbed-flow force, buoyancy, Saffman-Mei and inertial lift,
// advanced by the exponential drag integrator (DragIntegrator.hpp) so that dt >> tau_p is stable
// and the quasi-steady slip u + a tau_p is exact.
//
// Why the duct's own coordinates: in a curved duct a particle's path turns at w/r. A step that
// holds u fixed in Cartesian components moves along the chord and drifts outwards by about
// w^2 dt^2/(2r) per step, a spurious radial velocity w^2 dt/(2r) that at dt >> tau_p exceeds the
// physical centrifugal slip tau_p (1 - rho_f/rho_p) w^2/r. In cylindrical components (r, theta, z)
// the inertia of the turning path is the term v_theta^2/r (and -v_r v_theta/r along theta) added to
// the acceleration, and the step is exact for frozen coefficients. A straight duct uses its axes.
//
// Dilute scenes only: particle-particle contacts are not computed (SceneNumbers warns above
// phi = 1e-3, where they matter); a particle whose centre comes within d/2 of a wall is put back
// at d/2 with its wall-normal velocity removed. Not included: Faxen corrections (a^2/6 lap u),
// added mass and history forces, wall-corrected drag, rotation (Magnus) lift.
#include "dem/core/ParticleStore.hpp"
#include "dem/fluid/DeanFlow.hpp"
#include "dem/fluid/FluidForces.hpp"
#include "dem/fluid/InertialLift.hpp"

namespace dem::fluid {

struct FluidForceOptions {
    DragModel drag = DragModel::schillerNaumann;
    bool undisturbedFlowForce = true;  // rho_f V Du/Dt (FluidSample::fluidAcceleration)
    bool buoyancy = true;              // -rho_f V g
    bool saffmanMei = false;
    InertialLiftSettings lift;
    Vec3 gravity = Vec3::Zero();       // m/s^2; the particle's weight is applied here, not by the DEM
    // The walls' resistance to the slip, normal (Brenner 1961) and parallel (Faxen 1923) to each
    // of the duct's four walls, superposed (WallMobility.hpp); false: Stokes' unbounded drag.
    bool wallCorrection = false;
};

struct TrackedParticle {
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
    double d = 0, rhoP = 0;
};

struct TrackStepInfo {
    double tau = 0;       // relaxation time m/beta used (s); with wallCorrection the smallest component's
    double reP = 0;       // particle Reynolds number of the slip
    bool wallHit = false; // the centre was put back at d/2 from a wall
};

// The non-drag fluid force on the particle (N): undisturbed flow, buoyancy, Saffman-Mei, inertial
// lift, as configured; plus beta (drag coefficient, kg/s) at the current slip.
FluidForce nonDragForces(const AnalyticDuctFlow& flow, const FluidSample& f, const FluidForceOptions& o,
                         const TrackedParticle& p);

// One step of dt for one particle. Throws dem::Error if the particle is outside the section.
TrackStepInfo trackStep(TrackedParticle& p, const AnalyticDuctFlow& flow, const DuctPlacement& where,
                        const FluidForceOptions& o, double dt);

// trackStep for the local particles of a store (density from mass and radius); returns the
// smallest relaxation time of the step.
double trackParticles(ParticleStore& store, const AnalyticDuctFlow& flow, const DuctPlacement& where,
                      const FluidForceOptions& o, double dt, int* wallHits = nullptr);

}  // namespace dem::fluid
