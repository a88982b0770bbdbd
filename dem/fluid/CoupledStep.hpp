#pragma once
// The particle side of a CFD-DEM sub-step: fluid forces from sampled fluid values (flat arrays,
// conventions.md item 6) and their exchange sums for the fluid. No OpenFOAM, no MPI, no I/O;
// coupling/deanFoam/ParticleCoupling samples the fluid and deposits the sums.
//
// Per particle and sub-step of length dt, with the sample (u, grad u, grad p, eps) frozen over
// the fluid step:
//   drag       beta (u - v)                    FluidForces.hpp law chosen by name
//   pressure   -V_p rho_f grad p                the resolved (dynamic) pressure; pressureGradientForce
//   buoyancy   -rho_f V_p g                     the hydrostatic part, which the fluid does not solve
//   lift       Saffman-Mei (optional)           saffmanMeiLift
//              inertial lift (optional)         sectionLiftAt (InertialLift.hpp: the lift data of the
//                                               duct, at the particle's position in the section)
//   gravity    m g
// integrated with the exponential drag step (DragIntegrator.hpp), exact for frozen beta and
// stable for dt >> tau_p = m / beta (a neutrally buoyant 15 um cell has tau_p ~ 1e-5 s).
//
// The mean drag force over the step is exactly beta (u - dx/dt) (integrate m dv/dt =
// beta (u - v) + m a over the step: m dv = beta (u dt - dx) + m a dt), so the exchange uses
// v_bar = dx/dt, the mean particle velocity over the sub-step, and the fluid receives the
// reaction -beta (u - v_bar): momentum is conserved between the phases over each sub-step
// whatever dt / tau_p is.
#include "dem/core/Material.hpp"
#include "dem/core/ParticleStore.hpp"
#include "dem/fluid/DragIntegrator.hpp"
#include "dem/fluid/FluidForces.hpp"
#include "dem/fluid/InertialLift.hpp"
#include "dem/fluid/WallMobility.hpp"

#include <cmath>
#include <vector>

namespace dem::fluid {

// Fluid sampled at the local particles, flat: u[3i+k], gradU[9i + 3r + c] = du_r/dx_c,
// gradP[3i+k] (kinematic pressure gradient p/rho_f, m/s^2, as incompressible solvers keep it),
// eps[i] the fluid volume fraction.
// With CoupledStepOptions::curved, angle[i] is the angle about the axis of curvature at which
// particle i's vectors hold (its angle when sampled): fluidSubStep turns them with the particle.
struct FluidSampleArrays {
    std::vector<double> u, gradU, gradP, eps, angle;
    void resize(int n) {
        u.assign(3 * n, 0.0);
        gradU.assign(9 * n, 0.0);
        gradP.assign(3 * n, 0.0);
        eps.assign(n, 1.0);
        angle.assign(n, 0.0);
    }
};

struct CoupledStepOptions {
    DragModel drag = DragModel::schillerNaumann;
    bool saffmanMei = false;
    SectionLift inertialLift;  // off unless its settings name a model
    // A curved duct (axis of curvature along z through axisPoint; deanFoam: a rotational
    // domain or a curvedDuct wall entry): the sample is held
    // in the particle's local cylindrical frame, turned with it as it goes round, and each
    // sub-step is cylindricalDragStep (DragIntegrator.hpp), not the Cartesian step whose frozen
    // u sends the particle along its start's tangent (an outward drift of U^2 dt / (2 r)).
    bool curved = false;
    Vec3 axisPoint = Vec3::Zero();
    // The walls' hindered mobility (WallMobility.hpp) in a curved duct about axisPoint: the section
    // s = r - wallRadius across wallWidth, t = z - wallZ across wallHeight. The drag of each local
    // component (r, theta, z) is beta lambda_k; the exchange sums keep the unbounded beta, so the
    // caller allows it where nothing goes back to the fluid (deanFoam: oneWay).
    bool wallCorrection = false;
    double wallRadius = 0, wallWidth = 0, wallHeight = 0, wallZ = 0;
    // Off: Zhou, Kuang, Chu & Yu (2010, JFM 661:482) model B in its set-I form, the form of
    // OpenFOAM's DPMFoam: no resolved pressure-gradient force on the particles and the drag
    // divided by eps instead (beta_B = beta_A / eps: in a uniform bed -V_p grad p is the
    // (1 - eps)/eps share of the drag, so drag/eps carries the same load). OpenFOAM's
    // ErgunWenYuDrag is Gidaspow's beta over eps in both branches. The fluid takes back the
    // drag only.
    bool pressureGradient = true;
    double rhoF = 0;  // kg/m^3
    double mu = 0;    // Pa s
    Vec3 gravity = Vec3::Zero();
};

// Time averages over the sub-steps of one fluid step, per particle (force ON the particle):
// beta (kg/s), beta * v_bar (N), and the forces the fluid may take back explicitly.
struct ExchangeSums {
    std::vector<double> beta, betaV, pressure, lift;  // n, 3n, 3n, 3n
    double weight = 0;                                // sum of the sub-step weights so far
    void reset(int n) {
        beta.assign(n, 0.0);
        betaV.assign(3 * n, 0.0);
        pressure.assign(3 * n, 0.0);
        lift.assign(3 * n, 0.0);
        weight = 0;
    }
};

// Turns particle i's sampled vectors (u, grad p) and tensor (grad u), and its exchange sums so far
// (beta v_bar, pressure, lift), by the rotation R about the axis of curvature, and the sample's
// angle by dPhi (R's angle): in a curved duct both are held in the particle's local frame, so the
// deposit gets the sub-steps' forces in the frame of the particle where it is deposited (as
// ParticleCoupling turns them when a seam remaps the particle).
inline void turnSample(FluidSampleArrays& s, ExchangeSums& sums, int i, const Mat3& R, double dPhi) {
    for (std::vector<double>* a : {&s.u, &s.gradP, &sums.betaV, &sums.pressure, &sums.lift}) {
        const Vec3 v = R * Vec3((*a)[3 * i], (*a)[3 * i + 1], (*a)[3 * i + 2]);
        for (int k = 0; k < 3; ++k) (*a)[3 * i + k] = v[k];
    }
    Mat3 G;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) G(r, c) = s.gradU[9 * i + 3 * r + c];
    G = R * G * R.transpose();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) s.gradU[9 * i + 3 * r + c] = G(r, c);
    s.angle[i] += dPhi;
}

// turnSample to the angle of the point x about the axis (along z) through axisPoint.
inline void turnSampleTo(FluidSampleArrays& s, ExchangeSums& sums, int i, const Vec3& axisPoint, const Vec3& x) {
    const Vec3 d = x - axisPoint;
    const double dPhi = std::remainder(std::atan2(d.y(), d.x()) - s.angle[i], 6.283185307179586);  // [-pi, pi]
    if (dPhi == 0) return;
    const double c = std::cos(dPhi), sn = std::sin(dPhi);
    Mat3 R;
    R << c, -sn, 0, sn, c, 0, 0, 0, 1;
    turnSample(s, sums, i, R, dPhi);
}

inline Vec3 vec3At(const std::vector<double>& a, int i) { return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }

inline ParticleFluidState stateOf(const ParticleStore& p, const MaterialTable& m, const FluidSampleArrays& s,
                                  const CoupledStepOptions& o, int i) {
    ParticleFluidState st;
    st.d = 2 * p.radius[i];
    st.rhoP = m[p.material[i]].density;
    st.vP = p.velocity[i];
    st.rhoF = o.rhoF;
    st.mu = o.mu;
    st.u = vec3At(s.u, i);
    st.eps = s.eps[i];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) st.gradU(r, c) = s.gradU[9 * i + 3 * r + c];
    return st;
}

// One sub-step of the fluid forces for particles [0, n). With moveParticles false (a fixed bed)
// positions and velocities stay as they are and only the sums are taken. With positionsDone true
// (contacts: the contact step has already moved the particles with velocity Verlet, kick
// dt/2 F(t), drift v(t+dt/2) dt, kick dt/2 F(t+dt)) the step is redone as kick - exponential
// drift - kick: from the start x0 = x - v(t+dt/2) dt with v(t+dt/2) = v - dt/2 F(t+dt)/m, the
// exponential step (drag and the fluid forces) over dt, then the second contact kick
// dt/2 F(t+dt)/m (p.force holds F(t+dt) after the contact step). Why: until 2026-12-22 the step
// started from x - v dt with the full kick in v, which took the second half-kick's dt^2/2 F/m
// off the position and gave a steady contact force the drift F/m (tau - dt/2) instead of
// F/m tau: 0.60 of it in foamCases/denseSpiral (tau 3.1e-6 s, dt 2.5e-6 s), reversed for
// tau < dt/2 (a spring then pushed apart instead of together; the walls' hindered mobility
// made tau / lambda that small near walls). The split here gives the exact drift F tau / m for
// a frozen force, and velocity Verlet itself without drag (tests/unit/testCoupledStep.cpp).
// With CoupledStepOptions::curved the step starts from x0 in x0's cylindrical frame, the sample
// and the sums turned there first and to the end point after. Adds weight * (per-step values)
// to sums.
inline void fluidSubStep(ParticleStore& p, const MaterialTable& mats, FluidSampleArrays& s,
                         const CoupledStepOptions& o, double dt, bool moveParticles, bool positionsDone,
                         ExchangeSums& sums, double weight) {
    if (o.wallCorrection && !o.curved)
        throw Error("coupled step: the wall correction is implemented for a curved duct's section only");
    const int n = p.nLocal();
    for (int i = 0; i < n; ++i) {
        // Where this sub-step's fluid step starts: after the contact step (positionsDone) the
        // position it had before that step's drift, and the velocity of that drift (above).
        const Vec3 kick = positionsDone ? Vec3(0.5 * dt * p.invMass[i] * p.force[i]) : Vec3::Zero();
        const Vec3 vStart = p.velocity[i] - kick;
        const Vec3 x0 = positionsDone ? Vec3(p.position[i] - vStart * dt) : p.position[i];
        Vec3 eR = Vec3::Zero(), eTh = Vec3::Zero();
        double r0 = 0, endAngle = 0;
        Mat3 endTurn = Mat3::Identity();
        if (o.curved) {
            const Vec3 d = x0 - o.axisPoint;
            r0 = std::hypot(d.x(), d.y());
            if (!(r0 > 0)) throw Error("coupled step: a particle on the axis of curvature");
            // The sample is at the particle's angle already (sampled there, turned to the end of
            // the last sub-step, turned with seam remaps), but not where the contact step has
            // moved the particle since.
            if (positionsDone) turnSampleTo(s, sums, i, o.axisPoint, x0);
            eR = Vec3(d.x() / r0, d.y() / r0, 0);
            eTh = Vec3(-eR.y(), eR.x(), 0);
        }
        ParticleFluidState st = stateOf(p, mats, s, o, i);
        const FluidForce fd = drag(o.drag, st);
        const double beta = o.pressureGradient ? fd.implicitCoeff : fd.implicitCoeff / st.eps;
        const Vec3 fp = o.pressureGradient ? pressureGradientForce(st.d, o.rhoF * vec3At(s.gradP, i)).explicitPart
                                           : Vec3::Zero();
        const Vec3 fb = buoyancyForce(st.d, o.rhoF, o.gravity).explicitPart;
        Vec3 fl = Vec3::Zero();
        if (o.saffmanMei && (st.u - st.vP).norm() > 0 && st.gradU.norm() > 0) fl = saffmanMeiLift(st).explicitPart;
        // At the sub-step's start x0, like the drag's sample; its reaction goes back to the fluid
        // with the Saffman-Mei lift's (sums.lift).
        if (o.inertialLift.active()) {
            try {
                // A curved step has x0's frame already (the lift's section is about the same
                // axis: ParticleCoupling checks it).
                const SectionLift& L = o.inertialLift;
                fl += o.curved && L.radiusOfCurvature > 0
                          ? sectionLiftIn(L, o.rhoF, st.d, r0 - L.radiusOfCurvature,
                                          x0.z() - L.placement.centre.z(), eR, Vec3::UnitZ())
                          : sectionLiftAt(L, o.rhoF, st.d, x0);
            } catch (const Error& e) {
                throw Error(std::string(e.what()) + " (particle id " + std::to_string(p.id[i]) + " at (" +
                            std::to_string(x0.x()) + " " + std::to_string(x0.y()) + " " + std::to_string(x0.z()) +
                            ") m)");
            }
        }
        const double m = 1.0 / p.invMass[i];
        Vec3 vBar = p.velocity[i];
        if (moveParticles && o.curved) {
            const Vec3 a = (fp + fb + fl) / m + o.gravity;
            const double tau = relaxationTime(m, beta);
            Vec3 tauLocal(tau, tau, tau);
            if (o.wallCorrection) {
                const Vec3 lambda = ductWallFactors(st.d, o.wallWidth, o.wallHeight, r0 - o.wallRadius, x0.z() - o.wallZ);
                tauLocal = Vec3(tau / lambda[0], tau / lambda[1], tau / lambda[2]);
            }
            const DragStepResult r = cylindricalDragStep(eR, eTh, r0, vStart, st.u, a, tauLocal, dt);
            Vec3 eR1, eTh1;
            const Vec3 x1 = arcPosition(o.axisPoint, x0, r0, r0 + r.x[0], r.x[1], (x0 - o.axisPoint).z() + r.x[2], eR1, eTh1);
            vBar = (r.x[0] * eR + r.x[1] * eTh + r.x[2] * Vec3::UnitZ()) / dt;  // in the frame of u
            p.position[i] = x1;
            // the second half-kick of the contact force (Cartesian, taken over the step's short arc)
            p.velocity[i] = r.v[0] * eR1 + r.v[1] * eTh1 + r.v[2] * Vec3::UnitZ() + kick;
            // The turn arcPosition made (eR to eR1), for the sample and the sums below.
            const double cs = eR.dot(eR1), sn = eR.x() * eR1.y() - eR.y() * eR1.x();
            endTurn << cs, -sn, 0, sn, cs, 0, 0, 0, 1;
            endAngle = r.x[1] / (0.5 * (r0 + r0 + r.x[0]));
        } else if (moveParticles) {
            const Vec3 a = (fp + fb + fl) / m + o.gravity;
            const DragStepResult r = exponentialDragStep(x0, vStart, st.u, a, relaxationTime(m, beta), dt);
            vBar = (r.x - x0) / dt;
            p.position[i] = r.x;
            p.velocity[i] = r.v + kick;
        }
        sums.beta[i] += weight * beta;
        for (int k = 0; k < 3; ++k) {
            sums.betaV[3 * i + k] += weight * beta * vBar[k];
            sums.pressure[3 * i + k] += weight * fp[k];
            sums.lift[3 * i + k] += weight * fl[k];
        }
        // The sample and the sums (this sub-step's too) to the end point's frame, where the next
        // sub-step starts and where the deposit puts them.
        if (endAngle != 0) turnSample(s, sums, i, endTurn, endAngle);
    }
    sums.weight += weight;
}

}  // namespace dem::fluid
