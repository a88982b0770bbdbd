// The particle side of a CFD-DEM sub-step (dem/fluid/CoupledStep.hpp): momentum exchange,
// terminal balance, the fixed bed and the four-way split, against closed forms.
#include "dem/fluid/CoupledStep.hpp"

#include <gtest/gtest.h>
#include <cmath>

using namespace dem;
using namespace dem::fluid;

namespace {

// A 12 um cell (rho 1050) in water: tau_p = rho d^2/(18 mu) = 8.4e-6 s.
struct Scene {
    ParticleStore p;
    MaterialTable m;
    FluidSampleArrays s;
    CoupledStepOptions o;
    ExchangeSums sums;
    Scene() {
        m.add({"cell", 1050, 1500, 0.3});
        p.addParticle(0, Vec3(1e-4, 2e-4, 3e-4), Vec3(0.01, 0, -0.002), 6e-6, 1050, 0);
        s.resize(1);
        s.u = {0.05, 0.0, 0.001};
        s.gradP = {-3.0, 0.5, 0.0};  // kinematic, m/s^2
        o.drag = DragModel::schillerNaumann;
        o.rhoF = 1000;
        o.mu = 1e-3;
        o.gravity = Vec3(0, 0, -9.81);
        sums.reset(1);
    }
    Vec3 u() const { return vec3At(s.u, 0); }
};

}  // namespace

TEST(CoupledStep, ExchangeEqualsParticleMomentumChange) {
    // Over a sub-step the particle gains m dv = (mean drag + other forces) dt with the mean drag
    // beta (u - dx/dt) (CoupledStep.hpp): the fluid gets exactly the drag's reaction, whatever
    // dt / tau_p (here 12). 1e-12 relative: round-off of the exponential step.
    Scene c;
    const double dt = 1e-4, mass = c.p.mass(0), vp = sphereVolume(12e-6);
    const Vec3 v0 = c.p.velocity[0];
    fluidSubStep(c.p, c.m, c.s, c.o, dt, true, false, c.sums, 1.0);
    const Vec3 other = -vp * c.o.rhoF * vec3At(c.s.gradP, 0) - c.o.rhoF * vp * c.o.gravity + mass * c.o.gravity;
    const Vec3 drag = c.sums.beta[0] * c.u() - vec3At(c.sums.betaV, 0);  // beta (u - v_bar)
    const Vec3 lhs = mass * (c.p.velocity[0] - v0) / dt;
    EXPECT_LT((lhs - (drag + other)).norm(), 1e-12 * (drag.norm() + other.norm()));
    EXPECT_NEAR(c.sums.weight, 1.0, 0.0);
}

TEST(CoupledStep, TerminalBalanceAtLargeSteps) {
    // 200 steps of 1e-4 s = 12 tau_p each: the particle reaches the state where drag, the
    // pressure-gradient force, buoyancy and gravity balance, beta(v)(u - v) + F = 0, to 1e-10 of
    // the weight (the exponential step is exact for frozen beta; beta(Re) converges with v).
    Scene c;
    for (int k = 0; k < 200; ++k) {
        c.sums.reset(1);
        fluidSubStep(c.p, c.m, c.s, c.o, 1e-4, true, false, c.sums, 1.0);
    }
    ParticleFluidState st = stateOf(c.p, c.m, c.s, c.o, 0);
    const double vp = sphereVolume(12e-6), mass = c.p.mass(0);
    const Vec3 balance = drag(c.o.drag, st).total(st) - vp * c.o.rhoF * vec3At(c.s.gradP, 0) -
                         c.o.rhoF * vp * c.o.gravity + mass * c.o.gravity;
    EXPECT_LT(balance.norm(), 1e-10 * mass * 9.81);
}

TEST(CoupledStep, FrozenBedKeepsParticles) {
    // moveParticles false: position and velocity unchanged (exactly), sums taken at the current
    // velocity: beta v_bar = beta v.
    Scene c;
    const Vec3 x0 = c.p.position[0], v0 = c.p.velocity[0];
    fluidSubStep(c.p, c.m, c.s, c.o, 1e-4, false, false, c.sums, 1.0);
    EXPECT_EQ(c.p.position[0], x0);
    EXPECT_EQ(c.p.velocity[0], v0);
    EXPECT_NEAR((vec3At(c.sums.betaV, 0) - c.sums.beta[0] * v0).norm(), 0.0, 1e-15 * c.sums.beta[0]);
}

TEST(CoupledStep, FourWaySplitMatchesExponentialStep) {
    // positionsDone: the contact step moved x by v dt (velocity Verlet with no contact force);
    // the split must end where the exponential step from the old position ends (1e-15 m, round-off
    // on positions of 1e-4 m).
    Scene a, b;
    const double dt = 2e-5;
    b.p.position[0] += b.p.velocity[0] * dt;  // what the contact step did
    fluidSubStep(a.p, a.m, a.s, a.o, dt, true, false, a.sums, 1.0);
    fluidSubStep(b.p, b.m, b.s, b.o, dt, true, true, b.sums, 1.0);
    EXPECT_LT((a.p.position[0] - b.p.position[0]).norm(), 1e-15);
    EXPECT_LT((a.p.velocity[0] - b.p.velocity[0]).norm(), 1e-15);
}

namespace {

// The contact step of ParticleCoupling (velocity Verlet: kick, drift, force at the new
// position, kick) and then the fluid sub-step with positionsDone, as deanFoam runs them.
template <class Force>
void contactThenFluid(Scene& c, double dt, Force force) {
    const double im = c.p.invMass[0];
    c.p.velocity[0] += 0.5 * dt * im * c.p.force[0];
    c.p.position[0] += c.p.velocity[0] * dt;
    c.p.force[0] = force(c.p.position[0]);
    c.p.velocity[0] += 0.5 * dt * im * c.p.force[0];
    c.sums.reset(1);
    fluidSubStep(c.p, c.m, c.s, c.o, dt, true, true, c.sums, 1.0);
}

}  // namespace

TEST(CoupledStep, ContactForceDriftAndSpringAtAnyStep) {
    // A steady contact force F in a fluid at rest drifts the particle at F tau / m (tau = m/beta,
    // Stokes: the drag law sees the velocity after the contact kick, F dt / m, up to 100 times
    // the drift at dt/tau = 100, i.e. Re_p 3e-4 here, where Schiller-Naumann's 0.15 Re^0.687 is
    // 6e-4 of the drag; measured 0.2 % low at dt/tau = 5 and 100; tolerance 3e-3).
    // The split of CoupledStep.hpp gives that at every dt / tau; the one before 2026-12-22 gave
    // F/m (tau - dt/2): 0.6 of it at dt/tau = 0.8, the wrong sign beyond dt/tau = 2.
    for (double h : {0.8, 5.0, 100.0}) {
        Scene c;
        c.s.u = {0, 0, 0};
        c.s.gradP = {0, 0, 0};
        c.o.gravity = Vec3::Zero();
        c.p.velocity[0] = Vec3::Zero();
        const double m = c.p.mass(0), tau = m / stokesCoefficient(1e-3, 12e-6), dt = h * tau;
        const Vec3 F(2e-14, 0, -1e-14);  // N: drift 1.8e-7 m/s
        c.p.force[0] = F;
        const Vec3 x0 = c.p.position[0];
        const int n = 400;
        for (int k = 0; k < n; ++k) contactThenFluid(c, dt, [&](const Vec3&) { return F; });
        // the last kick sits in v (it relaxes in the next step): the drift from the positions
        const Vec3 drift = (c.p.position[0] - x0) / (n * dt), exact = F * tau / m;
        std::printf("dt/tau %g: contact drift %.6e m/s, F tau/m %.6e m/s\n", h, drift.x(), exact.x());
        // + the start-up, the drift missing while v builds up over tau: tau / (n dt) of it
        EXPECT_LT((drift - exact).norm(), (3e-3 + 1.0 / (n * h)) * exact.norm()) << h;
    }
    // A spring k to x_c, overdamped, as stiff as the contact guard allows (omega dt = 0.1 with
    // omega^2 = k/m) at dt/tau = 20: x relaxes as x_c + (x(0) - x_c) exp(-k t / beta). The split
    // evaluates the force where velocity Verlet's drift put the particle, F dt^2/m further on
    // than the relaxed motion, which slows the relaxation by about (omega dt)^2 = 1 %: 2 %
    // after one relaxation time. The split before 2026-12-22 drove it away from x_c.
    {
        Scene c;
        c.s.u = {0, 0, 0};
        c.s.gradP = {0, 0, 0};
        c.o.gravity = Vec3::Zero();
        c.p.velocity[0] = Vec3::Zero();
        const double m = c.p.mass(0), beta = stokesCoefficient(1e-3, 12e-6), tau = m / beta, dt = 20 * tau;
        const double k = m * std::pow(0.1 / dt, 2);
        const Vec3 xc = c.p.position[0] + Vec3(1e-6, 0, 0);
        auto spring = [&](const Vec3& x) { return Vec3(-k * (x - xc)); };
        c.p.force[0] = spring(c.p.position[0]);
        const int n = static_cast<int>(std::lround(beta / k / dt));  // t = one relaxation time beta / k
        for (int s = 0; s < n; ++s) contactThenFluid(c, dt, spring);
        const double gap = (c.p.position[0] - xc).x(), exact = -1e-6 * std::exp(-k * n * dt / beta);
        std::printf("overdamped spring after %d steps (beta/k): gap %.6e m, exact %.6e m\n", n, gap, exact);
        EXPECT_NEAR(gap, exact, 0.02 * std::fabs(exact));
    }
}

namespace {

// A neutrally buoyant 12 um cell at radius r0 in a purely azimuthal flow u = U e_theta, whose
// pressure gradient is the centripetal one, grad p / rho = U^2 / r e_r (kinematic): the exact
// motion is a circle of radius r0 at speed U.
struct Circle {
    ParticleStore p;
    MaterialTable m;
    FluidSampleArrays s;
    CoupledStepOptions o;
    ExchangeSums sums;
    double r0 = 3e-3, U = 0.13;
    explicit Circle(bool curved) {
        m.add({"cell", 1000, 1500, 0.3});
        p.addParticle(0, Vec3(r0, 0, 0), Vec3(0, U, 0), 6e-6, 1000, 0);
        s.resize(1);
        o.drag = DragModel::schillerNaumann;
        o.rhoF = 1000;
        o.mu = 1e-3;
        o.curved = curved;
        sums.reset(1);
    }
    // The fluid sampled where the particle is (the sample of a fluid step), with its angle.
    void sample() {
        const Vec3 x = p.position[0];
        const double r = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
        s.u = {-U * std::sin(phi), U * std::cos(phi), 0};
        s.gradP = {U * U / r * std::cos(phi), U * U / r * std::sin(phi), 0};
        s.angle[0] = phi;
    }
    double radius() const { return std::hypot(p.position[0].x(), p.position[0].y()); }
};

}  // namespace

TEST(CoupledStep, CurvedStepKeepsTheCircleCartesianDrifts) {
    // One fluid step of 1e-3 s (the particle goes 130 um, 2.5 degrees) in 10 sub-steps of 1e-4 s
    // with the sample taken once at its start, 20 fluid steps. In the local cylindrical frame
    // (CoupledStepOptions::curved, DragIntegrator.hpp cylindricalDragStep) the radius stays r0
    // to 1e-12 of r0 (round-off of the arc mapping); the Cartesian step with u frozen goes along
    // the tangent and drifts outwards, by about U^2 dt_f T / (2 r0) = 56 um over T = 0.02 s
    // (asserted within 30 %, so this test fails if the curved flag were ignored).
    for (const bool curved : {true, false}) {
        Circle c(curved);
        for (int f = 0; f < 20; ++f) {
            c.sample();
            for (int k = 0; k < 10; ++k) fluidSubStep(c.p, c.m, c.s, c.o, 1e-4, true, false, c.sums, 0.1);
        }
        const double drift = c.radius() - c.r0;
        if (curved) {
            EXPECT_LT(std::fabs(drift), 1e-12 * c.r0);
            // the speed too: U along e_theta (relative 1e-9: the relaxation from the sampled u)
            EXPECT_NEAR(c.p.velocity[0].norm(), c.U, 1e-9 * c.U);
        } else {
            const double expected = c.U * c.U * 1e-3 * 0.02 / (2 * c.r0);
            EXPECT_NEAR(drift, expected, 0.3 * expected);
        }
    }
}

TEST(CoupledStep, TurnSampleFollowsTheParticle) {
    // turnSample turns u, grad p, grad u and the sums by R about z: a sample of U e_theta taken at
    // phi0 = 0 and turned to the particle's phi1 = 0.3 is U e_theta(phi1) (1e-15 relative), its
    // angle is phi1, and grad u (du_theta/dr e_theta e_r^T at phi0) becomes the same tensor at phi1.
    Circle c(true);
    c.sample();
    c.s.gradU = {0, 0, 0, 5, 0, 0, 0, 0, 0};  // du_y/dx = 5 at phi0 = 0: e_theta e_r^T
    const double phi1 = 0.3, cs = std::cos(phi1), sn = std::sin(phi1);
    Mat3 R;
    R << cs, -sn, 0, sn, cs, 0, 0, 0, 1;
    turnSample(c.s, c.sums, 0, R, phi1);
    EXPECT_NEAR(c.s.u[0], -c.U * sn, 1e-15 * c.U);
    EXPECT_NEAR(c.s.u[1], c.U * cs, 1e-15 * c.U);
    EXPECT_NEAR(c.s.angle[0], phi1, 0.0);
    const Vec3 eR(cs, sn, 0), eTh(-sn, cs, 0);
    const Mat3 expected = 5 * eTh * eR.transpose();
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.s.gradU[3 * r + k], expected(r, k), 1e-14);
}

TEST(CoupledStep, InertialLiftInTheSection) {
    // The coupled lift (InertialLift.hpp sectionLiftAt) at a particle 20 um outward and 5 um above
    // the centreline of a 100 x 50 um curved duct, on the far side of the axis (phi = 200 degrees:
    // the section's frame turns with the particle): F = f rho U_m^2 a^4 / H^2 along e_r and z with
    // the map's bilinear f at (x_s, x_t) = (0.4, 0.2), to 1e-12 relative; the fluid-force sub-step
    // with a particle held fixed returns it as the lift sum.
    SectionLift L;
    L.settings.model = InertialLiftModel::coefficientMap;
    L.settings.map.xs = {0, 1};
    L.settings.map.xt = {0, 1};
    L.settings.map.fS = {0, 0, 0.5, 0.5};   // f_s = 0.5 x_s
    L.settings.map.fT = {0, 0.2, 0, 0.2};   // f_t = 0.2 x_t
    L.radiusOfCurvature = 3e-3;
    L.width = 100e-6;
    L.height = 50e-6;
    L.uMax = 0.13;
    L.placement.centre = Vec3(0, 0, 25e-6);
    const double phi = 200.0 / 180.0 * 3.141592653589793, r = 3e-3 + 20e-6;
    const Vec3 x(r * std::cos(phi), r * std::sin(phi), 30e-6), eR(std::cos(phi), std::sin(phi), 0);
    const double a = 7.32e-6, scale = 1000 * 0.13 * 0.13 * std::pow(a, 4) / (50e-6 * 50e-6);
    const Vec3 expected = scale * (0.5 * 0.4 * eR + 0.2 * 0.2 * Vec3::UnitZ());
    const Vec3 f = sectionLiftAt(L, 1000, a, x);
    EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm());

    Circle c(true);
    c.p.position[0] = x;
    c.p.radius[0] = 0.5 * a;
    c.o.inertialLift = L;
    c.sample();
    fluidSubStep(c.p, c.m, c.s, c.o, 1e-4, false, false, c.sums, 1.0);
    EXPECT_LT((vec3At(c.sums.lift, 0) - expected).norm(), 1e-12 * expected.norm());
}
