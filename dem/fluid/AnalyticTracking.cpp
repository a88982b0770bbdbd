#include "dem/fluid/AnalyticTracking.hpp"

#include "dem/fluid/DragIntegrator.hpp"
#include "dem/fluid/WallMobility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem::fluid {

namespace {
ParticleFluidState stateOf(const AnalyticDuctFlow& flow, const FluidSample& f, const TrackedParticle& p) {
    ParticleFluidState s;
    s.d = p.d;
    s.rhoP = p.rhoP;
    s.vP = p.v;
    s.rhoF = flow.parameters().density;
    s.mu = flow.parameters().viscosity;
    s.u = f.u;
    s.gradU = f.gradU;
    return s;
}
}  // namespace

FluidForce nonDragForces(const AnalyticDuctFlow& flow, const FluidSample& f, const FluidForceOptions& o,
                         const TrackedParticle& p) {
    const auto& P = flow.parameters();
    const ParticleFluidState s = stateOf(flow, f, p);
    FluidForce out = drag(o.drag, s);  // beta only
    const double vol = sphereVolume(p.d);
    if (o.undisturbedFlowForce) out.explicitPart += vol * f.fluidAcceleration;
    if (o.buoyancy) out.explicitPart += buoyancyForce(p.d, P.density, o.gravity).explicitPart;
    if (o.saffmanMei) out.explicitPart += saffmanMeiLift(s).explicitPart;
    if (o.lift.model != InertialLiftModel::none) {
        const auto [fs, ft] =
            inertialLiftInSection(o.lift, P.density, flow.maxAxialVelocity(), p.d, P.width, P.height, f.s, f.t);
        out.explicitPart += fs * f.eS + ft * f.eT;
    }
    return out;
}

TrackStepInfo trackStep(TrackedParticle& p, const AnalyticDuctFlow& flow, const DuctPlacement& where,
                        const FluidForceOptions& o, double dt) {
    if (!(p.d > 0) || !(p.rhoP > 0)) throw Error("analytic tracking: particle diameter and density must be > 0");
    const auto& P = flow.parameters();
    const FluidSample f = sampleDuctFlow(flow, where, p.x);
    const FluidForce nd = nonDragForces(flow, f, o, p);
    const double m = p.rhoP * sphereVolume(p.d);
    TrackStepInfo info;
    info.tau = relaxationTime(m, nd.implicitCoeff);
    info.reP = P.density * (f.u - p.v).norm() * p.d / P.viscosity;
    const Vec3 a = nd.explicitPart / m + o.gravity;
    const double sMax = 0.5 * (P.width - p.d), tMax = 0.5 * (P.height - p.d);
    if (!(sMax > 0) || !(tMax > 0)) throw Error("analytic tracking: the particle is larger than the duct section");
    // Relaxation time per section component (s, stream, t): the walls raise the resistance to the
    // slip by lambda (WallMobility.hpp), so tau / lambda; without the correction all three are tau.
    Vec3 tauLocal(info.tau, info.tau, info.tau);
    if (o.wallCorrection) {
        const Vec3 lambda = ductWallFactors(p.d, P.width, P.height, f.s, f.t);
        tauLocal = Vec3(info.tau / lambda[0], info.tau / lambda[1], info.tau / lambda[2]);
        info.tau = tauLocal.minCoeff();
    }

    if (flow.curved()) {
        // Local components (r, theta, z) at the start of the step (DragIntegrator.hpp).
        const double r = P.radiusOfCurvature + f.s;
        const DragStepResult st = cylindricalDragStep(f.eS, f.eStream, r, p.v, f.u, a, tauLocal, dt);
        double s = f.s + st.x[0], t = f.t + st.x[2];
        Vec3 vn = st.v;
        if (std::fabs(s) > sMax) { s = std::clamp(s, -sMax, sMax); vn[0] = 0; info.wallHit = true; }
        if (std::fabs(t) > tMax) { t = std::clamp(t, -tMax, tMax); vn[2] = 0; info.wallHit = true; }
        const double rNew = P.radiusOfCurvature + s;
        Vec3 eR, eTh;
        p.x = arcPosition(where.centre, p.x, r, rNew, st.x[1], t, eR, eTh);
        p.v = vn[0] * eR + vn[1] * eTh + vn[2] * Vec3::UnitZ();
    } else {
        if (o.wallCorrection) {
            // in the section's frame (eS, eStream, eT), where the resistance is diagonal
            Mat3 Q;
            Q.row(0) = f.eS.transpose();
            Q.row(1) = f.eStream.transpose();
            Q.row(2) = f.eT.transpose();
            const DragStepResult st = exponentialDragStep(Q * p.x, Q * p.v, Q * f.u, Q * a, tauLocal, dt);
            p.x = Q.transpose() * st.x;
            p.v = Q.transpose() * st.v;
        } else {
            const DragStepResult st = exponentialDragStep(p.x, p.v, f.u, a, info.tau, dt);
            p.x = st.x;
            p.v = st.v;
        }
        const Vec3 d = p.x - where.centre;
        const double s = d.dot(f.eS), t = d.dot(f.eT);
        if (std::fabs(s) > sMax) {
            p.x += (std::clamp(s, -sMax, sMax) - s) * f.eS;
            p.v -= p.v.dot(f.eS) * f.eS;
            info.wallHit = true;
        }
        if (std::fabs(t) > tMax) {
            p.x += (std::clamp(t, -tMax, tMax) - t) * f.eT;
            p.v -= p.v.dot(f.eT) * f.eT;
            info.wallHit = true;
        }
    }
    return info;
}

double trackParticles(ParticleStore& store, const AnalyticDuctFlow& flow, const DuctPlacement& where,
                      const FluidForceOptions& o, double dt, int* wallHits) {
    double tauMin = std::numeric_limits<double>::infinity();
    int hits = 0;
    for (int i = 0; i < store.nLocal(); ++i) {
        const double r = store.radius[i];
        TrackedParticle tp{store.position[i], store.velocity[i], 2 * r, 1 / (store.invMass[i] * sphereVolume(2 * r))};
        const TrackStepInfo info = trackStep(tp, flow, where, o, dt);
        store.position[i] = tp.x;
        store.velocity[i] = tp.v;
        tauMin = std::min(tauMin, info.tau);
        hits += info.wallHit;
    }
    if (wallHits) *wallHits = hits;
    return tauMin;
}

}  // namespace dem::fluid
