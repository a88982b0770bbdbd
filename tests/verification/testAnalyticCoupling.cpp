// The analytic coupling mode's particle motion (dem/fluid/AnalyticTracking.hpp) against closed
// forms, and the stability of the drag exchange (dem/fluid/DragCoupling.hpp), flow-validation.md
// item 15 / issue 6 "stability": explicit coupling fails where dt/tau_p theory says, the
// semi-implicit one holds, at density ratios 1 and 1000.
#include "dem/fluid/AnalyticTracking.hpp"
#include "dem/fluid/DragCoupling.hpp"
#include "dem/fluid/DragIntegrator.hpp"
#include "dem/fluid/WallMobility.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace dem;
using namespace dem::fluid;

namespace {
DuctFlowParameters duct(double R) { return {100e-6, 50e-6, 0.1, 1000, 1e-3, R, 0, 0}; }
}  // namespace

TEST(AnalyticTracking, CentrifugalSlipInCurvedDuct) {
    // A sphere denser than the fluid on a path of radius r at w drifts outwards relative to the
    // fluid at tau_p (1 - rho_f/rho_p) w^2/r (Stokes drag against the net centrifugal force; the
    // fluid's own centripetal pressure gradient is the undisturbed-flow force). At dt = 10 tau_p the
    // exponential step returns the quasi-steady slip to e^-10 = 4.5e-5; beta is evaluated at the
    // start of the step (SN correction 0.15 Re_p^0.687 at Re_p ~ 1e-4: 3e-4, inside tau), so 1e-3.
    const AnalyticDuctFlow flow(duct(1e-3));
    const DuctPlacement where;  // axis z through the origin
    FluidForceOptions o;
    for (double rhoP : {2000.0, 1000.0}) {
        TrackedParticle p{Vec3(1e-3 + 10e-6, 0, 5e-6), Vec3::Zero(), 5e-6, rhoP};
        p.v = sampleDuctFlow(flow, where, p.x).u;
        double slip = 0, predicted = 0;
        for (int k = 0; k < 30; ++k) {
            const FluidSample f = sampleDuctFlow(flow, where, p.x);
            const double r = 1e-3 + f.s, w = f.u.dot(f.eStream);
            const double tauP = rhoP * 5e-6 * 5e-6 / (18 * 1e-3);  // Stokes: rho_p d^2/(18 mu)
            trackStep(p, flow, where, o, 10 * tauP);
            const FluidSample g = sampleDuctFlow(flow, where, p.x);
            slip = p.v.dot(g.eS) - f.u.dot(f.eS);  // v_r after the step minus u_r where it was evaluated
            // Closed form, the particle moving with the fluid along the stream (its axial slip is
            // O(tau_p) smaller still): tau_p (1 - rho_f/rho_p) w^2/r.
            predicted = tauP * (1 - 1000.0 / rhoP) * w * w / r;
        }
        const double heavy = stokesRelaxationTime(2000, 5e-6, 1e-3) * 0.5 * std::pow(0.15, 2) / 1e-3;  // scale
        std::printf("rho_p %g: radial slip %.6e m/s, predicted %.6e m/s\n", rhoP, slip, predicted);
        EXPECT_NEAR(slip, predicted, 1e-3 * heavy);
        if (rhoP == 2000) EXPECT_GT(slip, 0.5 * heavy);   // outwards, of the Stokes size
        else EXPECT_LT(std::fabs(slip), 1e-3 * heavy);    // neutrally buoyant: moves with the fluid
    }
}

TEST(AnalyticTracking, SettlingAcrossStraightDuctAnyStep) {
    // Stokes settling v_s = tau_p (1 - rho_f/rho_p) g across the height of a straight duct, with the
    // exponential step at dt = 0.1 tau and 100 tau (stable, exact for the frozen coefficient; the
    // SN correction at Re_p = 2e-5 is 8e-5 of the drag: tolerance 1e-3).
    const AnalyticDuctFlow flow(duct(0));
    const DuctPlacement where{Vec3::Zero(), 1, 0};  // flow +y, width x, height z
    FluidForceOptions o;
    o.gravity = Vec3(0, 0, -9.81);
    const double tau = stokesRelaxationTime(2000, 5e-6, 1e-3);
    const double vs = tau * 0.5 * 9.81;
    for (double h : {0.1, 100.0}) {
        TrackedParticle p{Vec3(0, 0, 10e-6), Vec3::Zero(), 5e-6, 2000};
        const int n = h < 1 ? 300 : 3;
        for (int k = 0; k < n; ++k) trackStep(p, flow, where, o, h * tau);
        EXPECT_NEAR(-p.v.z(), vs, 1e-3 * vs) << "dt/tau = " << h;
        EXPECT_NEAR(p.v.y(), flow.axial(0, p.x.z()), 1e-3 * flow.axial(0, 0));  // carried with the flow
    }
}

TEST(AnalyticTracking, WallCorrectionSettlingTime) {
    // With wallCorrection the settling speed across the height is v_s / lambda_t(z) (Brenner 1961
    // normal to the floor and the ceiling, Faxen 1923 parallel to the side walls: WallMobility.hpp,
    // whose factors tests/unit/testWallMobility.cpp checks against published values). The time
    // to fall from z = 0 to z = -15 um (centre 10 um, h/a = 4, from the floor) is then the
    // quadrature T = int lambda_t(z) dz / v_s (Simpson, 2000 intervals); the tracking's is read
    // where the path crosses -15 um. Tolerance 1e-3: the SN correction at Re_p = 7e-5 (1.5e-4 of
    // the drag) and lambda frozen over a step of 1.4 nm (1e-6). Without the correction
    // T = 15 um / v_s. Run in two placements: flow +y, width x, height z (the section frame is
    // the identity), and flow +z, width y, height x (a cyclic permutation, whose frame matrix is
    // not its own transpose: a Q for Q^T slip in AnalyticTracking.cpp would show).
    const AnalyticDuctFlow flow(duct(0));
    const double d = 5e-6, tau = stokesRelaxationTime(2000, d, 1e-3), vs = tau * 0.5 * 9.81, zEnd = -15e-6;
    double quad = 0;
    const int n = 2000;
    for (int k = 0; k <= n; ++k) {
        const double z = zEnd * k / n, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        quad += w * ductWallFactors(d, 100e-6, 50e-6, 0, z)[2];
    }
    quad *= std::fabs(zEnd) / n / 3 / vs;
    struct Placed { DuctPlacement where; int height, stream; };
    for (const Placed& pl : {Placed{DuctPlacement{Vec3::Zero(), 1, 0}, 2, 1}, Placed{DuctPlacement{Vec3::Zero(), 2, 1}, 0, 2}}) {
        for (bool corrected : {false, true}) {
            FluidForceOptions o;
            o.gravity = -9.81 * Vec3::Unit(pl.height);
            o.wallCorrection = corrected;
            TrackedParticle p{Vec3::Zero(), Vec3::Zero(), d, 2000};
            p.v = sampleDuctFlow(flow, pl.where, p.x).u;
            const double dt = 1e-4;
            double t = 0, zPrev = 0;
            while (p.x[pl.height] > zEnd) {
                zPrev = p.x[pl.height];
                trackStep(p, flow, pl.where, o, dt);
                t += dt;
                ASSERT_LT(t, 10.0);
            }
            const double tCross = t - dt * (zEnd - p.x[pl.height]) / (zPrev - p.x[pl.height]);
            const double expected = corrected ? quad : std::fabs(zEnd) / vs;
            std::printf("flow along axis %d, wallCorrection %s: settling time %.6f s, expected %.6f s\n", pl.stream,
                        corrected ? "on" : "off", tCross, expected);
            EXPECT_NEAR(tCross / expected, 1, 1e-3);
            // still carried with the flow, and not pushed across the width
            EXPECT_NEAR(p.v[pl.stream], flow.axial(0, p.x[pl.height]), 1e-3 * flow.axial(0, 0));
            EXPECT_NEAR(p.x[3 - pl.stream - pl.height], 0, 1e-12);
        }
    }
    EXPECT_GT(quad * vs / 15e-6, 1.3);  // the walls slow it by more than 30 % on this path
}

TEST(AnalyticTracking, WallCorrectionInTheCurvedStep) {
    // The radial slip of a heavy sphere in a curved duct (CentrifugalSlipInCurvedDuct) is a
    // force over a resistance: with wallCorrection the resistance to radial motion is lambda_s
    // (normal to the inner and outer walls, parallel to floor and ceiling), so the slip is
    // divided by it. Tolerance 1e-3 as there.
    const AnalyticDuctFlow flow(duct(1e-3));
    const DuctPlacement where;
    FluidForceOptions o;
    o.wallCorrection = true;
    const double d = 5e-6, rhoP = 2000, tauP = rhoP * d * d / (18 * 1e-3);
    TrackedParticle p{Vec3(1e-3 + 40e-6, 0, 18e-6), Vec3::Zero(), d, rhoP};  // near the outer wall and the ceiling
    p.v = sampleDuctFlow(flow, where, p.x).u;
    double slip = 0, predicted = 0, lambdaS = 0;
    for (int k = 0; k < 30; ++k) {
        const FluidSample f = sampleDuctFlow(flow, where, p.x);
        const double r = 1e-3 + f.s, w = f.u.dot(f.eStream);
        lambdaS = ductWallFactors(d, 100e-6, 50e-6, f.s, f.t)[0];
        trackStep(p, flow, where, o, 10 * tauP);
        slip = p.v.dot(sampleDuctFlow(flow, where, p.x).eS) - f.u.dot(f.eS);
        predicted = tauP * (1 - 1000.0 / rhoP) * w * w / r / lambdaS;
    }
    std::printf("radial slip with wall correction %.6e m/s, predicted %.6e m/s (lambda_s %.4f)\n", slip, predicted,
                lambdaS);
    EXPECT_GT(lambdaS, 1.3);
    EXPECT_NEAR(slip / predicted, 1, 1e-3);
}

TEST(AnalyticTracking, InertialLiftMagnitudeAndRange) {
    // With a constant f_L table the lateral slip at dt >> tau is tau F_L / m with
    // F_L = f_L rho U_m^2 a^4 / H^2 (Di Carlo 2009 scaling), along +s for s > 0.
    const AnalyticDuctFlow flow(duct(0));
    const DuctPlacement where{Vec3::Zero(), 1, 0};
    FluidForceOptions o;
    o.lift.model = InertialLiftModel::coefficientTable;
    o.lift.table = {{0, 1}, {0.05, 0.05}};
    o.lift.range = {1, 100, 0.05, 0.3, 1, 3, "test table"};
    TrackedParticle p{Vec3(20e-6, 0, 0), Vec3::Zero(), 10e-6, 1000};
    p.v = sampleDuctFlow(flow, where, p.x).u;
    const FluidSample f = sampleDuctFlow(flow, where, p.x);
    const TrackStepInfo info = trackStep(p, flow, where, o, 1e-3);
    const double fl = 0.05 * 1000 * std::pow(flow.maxAxialVelocity(), 2) * std::pow(10e-6, 4) / std::pow(100e-6, 2);
    const double m = 1000 * sphereVolume(10e-6);
    EXPECT_NEAR(p.v.x() - f.u.x(), info.tau * fl / m, 1e-9 * info.tau * fl / m);
    // The range check refuses a scene outside the table's stated validity.
    EXPECT_NO_THROW(checkLiftRange(o.lift, 10, 0.1, 2));
    try {
        checkLiftRange(o.lift, 200, 0.1, 2);
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "inertial lift: channel Reynolds number rho U_m H/mu = 200 is outside the f_L "
                               "table's range [1, 100] (test table)");
    }
    EXPECT_THROW(checkLiftRange(o.lift, 10, 0.01, 2), Error);
    EXPECT_THROW(checkLiftRange(o.lift, 10, 0.1, 5), Error);
    EXPECT_EQ(checkLiftRange(o.lift, 10, 0.1, 2), "");  // in range: nothing to report
    // sizeRatioExtension a4Scaling (docs/lift-dns.md, item 9): a smaller sphere than the data's a/H
    // is accepted, and the acceptance is reported, never silent; a larger one and the other two
    // ranges are still refused.
    o.lift.sizeRatioExtension = SizeRatioExtension::a4Scaling;
    const std::string note = checkLiftRange(o.lift, 10, 0.01, 2);
    EXPECT_NE(note.find("a/H = 0.01 is below"), std::string::npos) << note;
    EXPECT_NE(note.find("a4Scaling"), std::string::npos) << note;
    EXPECT_THROW(checkLiftRange(o.lift, 10, 0.5, 2), Error);
    EXPECT_THROW(checkLiftRange(o.lift, 200, 0.01, 2), Error);
    EXPECT_THROW(checkLiftRange(o.lift, 10, 0.01, 5), Error);
    EXPECT_EQ(sizeRatioExtensionFromName("a4Scaling"), SizeRatioExtension::a4Scaling);
    EXPECT_THROW(sizeRatioExtensionFromName("linear"), Error);
    o.lift.sizeRatioExtension = SizeRatioExtension::none;
    EXPECT_THROW(inertialLiftModelFromName("asmolov"), Error);
}

TEST(AnalyticTracking, WallKeepsTheCentreOneRadiusAway) {
    // Gravity towards the floor: the centre ends at d/2 above it, vertical velocity removed.
    const AnalyticDuctFlow flow(duct(0));
    const DuctPlacement where{Vec3::Zero(), 1, 0};
    FluidForceOptions o;
    o.gravity = Vec3(0, 0, -1e5);
    TrackedParticle p{Vec3(0, 0, -20e-6), Vec3::Zero(), 5e-6, 3000};
    bool hit = false;
    for (int k = 0; k < 50; ++k) hit |= trackStep(p, flow, where, o, 1e-4).wallHit;
    EXPECT_TRUE(hit);
    EXPECT_NEAR(p.x.z(), -25e-6 + 2.5e-6, 1e-15);
    EXPECT_EQ(p.v.z(), 0.0);
}

namespace {
// Largest |slip| relative to the start over n exchanges.
template <class Step>
double growth(Step step, double h, double massRatio, int n = 200) {
    DragExchangeState s{0, 1};
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        s = step(s, h, massRatio);
        worst = std::max(worst, std::fabs(s.u - s.v));
        if (!std::isfinite(worst) || worst > 1e6) return 1e6;
    }
    return std::fabs(s.u - s.v);
}
}  // namespace

TEST(DragCouplingStability, ExplicitFailsWhereTheorySaysSemiImplicitHolds) {
    // Cell with particle volume fraction phi = 1 %: m_p/m_f = ratio phi/(1 - phi). Theory
    // (DragCoupling.hpp): explicit stable iff dt/tau_p < 2/(1 + m_p/m_f) = 1.98 at density ratio 1,
    // 0.181 at 1000. 5 % either side of the limit: decays below, grows above (after 200 exchanges
    // the factor (1 -+ 0.05 * 2 ...) has compounded to < 1e-3 or > 1e3 of the start).
    for (double ratio : {1.0, 1000.0}) {
        const double mr = particleToFluidMass(ratio, 0.01);
        const double lim = explicitStabilityLimit(mr);
        std::printf("density ratio %g: m_p/m_f = %.4f, explicit limit dt/tau_p = %.4f\n", ratio, mr, lim);
        EXPECT_LT(growth(explicitDragExchange, 0.95 * lim, mr), 1e-3);
        EXPECT_GT(growth(explicitDragExchange, 1.05 * lim, mr), 1e3);
        for (double h : {0.95 * lim, 1.05 * lim, 10 * lim, 1e4 * lim}) {
            // Semi-implicit: the slip decays monotonically by exp(-h (1 + m_p/m_f)) per exchange and
            // momentum m_p v + m_f u is conserved to round-off.
            DragExchangeState s{0.3, 1.0};
            const double p0 = mr * s.v + s.u;
            double prev = std::fabs(s.u - s.v);
            for (int k = 0; k < 50; ++k) {
                s = semiImplicitDragExchange(s, h, mr);
                const double w = std::fabs(s.u - s.v);
                EXPECT_LE(w, prev);
                prev = w;
            }
            EXPECT_NEAR(mr * s.v + s.u, p0, 1e-13 * std::fabs(p0));
            EXPECT_LT(prev, 1e-6);  // even the slowest case (h = 0.95 lim, 50 steps) has relaxed
        }
    }
    // Particle alone (m_f -> infinity): the limit is 2 tau_p, as for explicit Euler on the drag.
    EXPECT_DOUBLE_EQ(explicitStabilityLimit(0), 2.0);
}

TEST(DragCouplingStability, MapCsv) {
    // The stability map of docs/fluid-forces.md: dt/tau_p against density ratio at phi = 1 %,
    // stable (growth < 1 after 200 exchanges) or not, both schemes; written when
    // DEANDEM_STABILITY_MAP names a file (scripts/plot_stability_map.py draws it). Asserted: every
    // explicit point is classified as the theory says (points within 2 % of the limit skipped).
    std::ofstream out;
    if (const char* path = std::getenv("DEANDEM_STABILITY_MAP")) out.open(path);
    if (out) out << "densityRatio,dtOverTau,explicitStable,semiImplicitStable,theoryLimit\n";
    int checked = 0;
    for (int i = 0; i <= 24; ++i) {
        const double ratio = std::pow(10.0, i / 6.0);  // 1 .. 1e4
        const double mr = particleToFluidMass(ratio, 0.01), lim = explicitStabilityLimit(mr);
        for (int j = 0; j <= 40; ++j) {
            const double h = std::pow(10.0, -2 + j / 10.0);  // 0.01 .. 100
            const bool ex = growth(explicitDragExchange, h, mr) < 1;
            const bool si = growth(semiImplicitDragExchange, h, mr) < 1;
            EXPECT_TRUE(si);
            if (std::fabs(h / lim - 1) > 0.02) {
                EXPECT_EQ(ex, h < lim) << "ratio " << ratio << " dt/tau " << h;
                ++checked;
            }
            if (out) out << ratio << "," << h << "," << ex << "," << si << "," << lim << "\n";
        }
    }
    EXPECT_GT(checked, 900);
}

TEST(AnalyticTracking, LiftMapInterpolationAndFaceCentredFocusing) {
    // Bilinear map, mirror-symmetric: values at nodes and mid-cells are exact for bilinear data.
    LiftCoefficientMap m{{0, 1}, {0, 1}, {0, 0.1, 0.2, 0.3}, {0, -0.1, -0.2, -0.3}};
    EXPECT_NO_THROW(m.validate());
    EXPECT_NEAR(m(0.5, 0.5).first, 0.15, 1e-15);
    EXPECT_NEAR(m(1, 0).first, 0.2, 1e-15);
    EXPECT_THROW(m(1.2, 0), Error);
    // outsideMap holdEdge: beyond the grid the nearest grid point's value (each coordinate clamped).
    LiftCoefficientMap h{{0, 0.5}, {0, 0.5}, {0, 0.1, 0.2, 0.3}, {0, -0.1, -0.2, -0.3}};
    EXPECT_THROW(h(0.8, 0.25), Error);
    h.holdOutside = true;
    EXPECT_NEAR(h(0.8, 0.25).first, 0.25, 1e-15);   // = h(0.5, 0.25)
    EXPECT_NEAR(h(0.8, 0.9).second, -0.3, 1e-15);   // = h(0.5, 0.5)
    EXPECT_NEAR(h(0.25, 0.25).first, 0.15, 1e-15);  // inside: unchanged
    m.fT.pop_back();
    EXPECT_THROW(m.validate(), Error);
    // A synthetic map with a face-centred equilibrium at (x_s, x_t) = (0, 0.6): f_s pulls to s = 0,
    // f_t = 0.05 (0.6 - x_t)... sign such that x_t = 0.6 is stable. The per-axis table with the same
    // f_t profile would also send s to its own zero; here f_s = -0.05 x_s has its only zero at 0.
    // Expected: a particle from (0.3, 0.2) ends at (0, 0.6) (zeros of the map, to the time-scale of
    // the approach: 1e-3 of the half-side after the run).
    InertialLiftSettings lift;
    lift.model = InertialLiftModel::coefficientMap;
    for (int i = 0; i <= 10; ++i) lift.map.xs.push_back(i / 10.0), lift.map.xt.push_back(i / 10.0);
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            lift.map.fS.push_back(-0.05 * i / 10.0);
            lift.map.fT.push_back(0.05 * (0.6 - j / 10.0) * (j / 10.0));
        }
    const AnalyticDuctFlow flow(DuctFlowParameters{50e-6, 50e-6, 0.5, 1000, 1e-3, 0, 0, 0});
    const DuctPlacement where{Vec3::Zero(), 1, 0};
    FluidForceOptions o;
    o.lift = lift;
    TrackedParticle p{Vec3(0.3 * 25e-6, 0, 0.2 * 25e-6), Vec3::Zero(), 10e-6, 1000};
    for (int k = 0; k < 4000; ++k) trackStep(p, flow, where, o, 1e-4);
    std::printf("map focusing: (x_s, x_t) = (%.4f, %.4f)\n", p.x.x() / 25e-6, p.x.z() / 25e-6);
    EXPECT_NEAR(p.x.x() / 25e-6, 0.0, 1e-3);
    EXPECT_NEAR(p.x.z() / 25e-6, 0.6, 1e-3);
}
