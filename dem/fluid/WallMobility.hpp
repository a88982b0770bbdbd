#pragma once
// Wall-hindered mobility of a sphere: how much more a wall resists a sphere's motion relative to
// the fluid than Stokes' 3 pi mu d does in an unbounded fluid. Pure functions (C++17, no I/O).
//
// Why: a cell migrating across a microchannel is never far from a wall. The inertial-lift data
// (InertialLift.hpp, tools/liftDns) are forces on a sphere held at a position; how fast it then
// migrates is that force over the resistance to lateral motion, and near a wall that resistance
// is higher than Stokes': by 20 % parallel and 49 % normal to the wall with the centre 3.35 radii
// away (item 9's beads at the long faces' equilibria, 12.3 um from the top wall). The factors
// lambda below multiply the Stokes drag of the slip u - v (the undisturbed flow at the centre
// still carries the sphere, so a force-free sphere keeps following it: the wall changes only the
// force-driven part of the motion, Happel & Brenner 1965, Ch. 7).
//
// Laws, h the distance of the centre from the wall, a the radius, kappa = a / h, delta = h - a:
//  - normal to a plane wall: Brenner (1961), Chem. Eng. Sci. 16:242, the exact series in bipolar
//    coordinates, alpha = acosh(h / a):
//      lambda_perp = 4/3 sinh(alpha) sum_{n>=1} n(n+1) / ((2n-1)(2n+3)) *
//          [ (2 sinh((2n+1) alpha) + (2n+1) sinh(2 alpha)) /
//            (4 sinh^2((n+1/2) alpha) - (2n+1)^2 sinh^2(alpha)) - 1 ];
//    as delta -> 0 its terms decay only like exp(-2 n alpha), so below delta/a = 1e-3 the
//    lubrication limit a/delta + (1/5) ln(a/delta) + 0.971 (Cox & Brenner 1967, Chem. Eng. Sci.
//    22:1753) is used; the two agree there to 1e-6 (tests/unit/testWallMobility.cpp).
//  - parallel to a plane wall: Faxen's reflection series (Faxen 1923; Happel & Brenner 1965, Ch. 7),
//    lambda_par = 1 / (1 - 9/16 k + 1/8 k^3 - 45/256 k^4 - 1/16 k^5), valid while
//    the sphere is not close to touching; near contact Goldman, Cox & Brenner (1967), Chem. Eng.
//    Sci. 22:637, lambda_par = -8/15 ln(delta/a) + 0.9588. The switch is where the two cross
//    (delta/a = 0.03438, lambda 2.756), so lambda_par is continuous. Between there and about
//    delta/a = 1 neither form is exact (Faxen's series is an expansion in k, the limit one in
//    delta/a); the scenes here use it at h >= 2a (item 9's beads: h/a >= 3.3).
//  - several walls (a duct): the linear superposition of the single-wall excesses, lambda = 1 +
//    sum (lambda_i - 1) (Oseen's approximation; against Faxen's two-wall results for motion
//    parallel to two plates (Faxen 1923, quoted in Happel & Brenner 1965, Ch. 7), at the midplane
//    within 1.3 % for a/l <= 0.4 (l the distance to each plate) and at a quarter of the gap
//    within 1.7 % for a/l <= 0.3: tests/unit/testWallMobility.cpp). Corner interactions beyond
//    that are not modelled.
// Not included: the wall's effect on the sphere's rotation and the coupling of rotation and
// translation (higher order in k far from the wall; near contact the free rotation changes the
// parallel factor's logarithmic coefficient), the wall-induced slowing of a force-free sphere in
// shear (Goldman, Cox & Brenner 1967b: 1 - 5/16 k^3 + ..., 0.8 % at h = 3.35 a), the same for a
// flow with a component towards the wall, which near contact does not carry the sphere at u
// (Goren & O'Neill 1971; here the undisturbed u carries it and only the slip is resisted), and
// inertia (valid for wall Reynolds numbers rho |u - v| h / mu << 1).
//
// Contact: the lubrication factors diverge as the gap delta -> 0, and a sphere put back at d/2
// after a wall hit (AnalyticTracking.cpp) or overlapping a wall in a contact would get whatever
// the round-off left. The factors are therefore taken at a gap of at least minimumGap = 0.01 a
// (normal factor 102, parallel 3.4): below it continuum lubrication ends on real surfaces, whose
// roughness is of that size (37 nm for a 7.32 um bead). It is a stated cut-off, not a fitted
// constant: item 9's runs never reach it (no wall hits); the dense frozen runs with contacts
// do (cells pressed against the walls by their neighbours, docs/coupling.md).
#include "dem/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dem::fluid {

// Brenner's series itself. Its terms fall as exp(-2 n alpha), alpha ~ sqrt(2 delta/a) near contact:
// about 360 terms to 1e-14 at delta/a = 1e-3, 10 at h = 3.35 a.
inline double brennerNormalSeries(double hOverA) {
    if (!(hOverA > 1)) throw Error("wall mobility: the sphere's centre must be more than one radius from the wall");
    const double alpha = std::acosh(hOverA);
    const double sa = std::sinh(alpha), s2a = std::sinh(2 * alpha);
    double sum = 0;
    for (int n = 1; n < 100000; ++n) {
        const double k = 2.0 * n + 1;
        if (k * alpha > 600) break;  // sinh would overflow; the bracket tends to 1, the term to 0
        const double sh = std::sinh(0.5 * k * alpha);
        const double term = n * (n + 1.0) / ((2.0 * n - 1) * (2.0 * n + 3)) *
                            ((2 * std::sinh(k * alpha) + k * s2a) / (4 * sh * sh - k * k * sa * sa) - 1);
        sum += term;
        if (std::fabs(term) < 1e-14 * std::fabs(sum)) break;
    }
    return 4.0 / 3.0 * sa * sum;
}

namespace detail {
// Brenner's series tabulated once, as ln(lambda - 1) on a uniform grid of ln(delta/a) over
// [1e-3, 1e4]: both ends of that curve are nearly straight (lambda - 1 ~ a/delta near contact,
// 9/8 a/h far away), so cubic interpolation on 2049 points holds the series to 1e-10
// (tests/unit/testWallMobility.cpp). Why a table: a dense run evaluates the factor four times per
// particle and DEM step, and near a wall the series needs hundreds of terms (a 255-cell oneWay
// run with contacts, phi 0.05 for 2 s beside another run, took 290 s with the series in every call,
// 116 s with the table).
struct NormalTable {
    static constexpr int n = 2049;
    double x0 = 0, dx = 0;
    std::vector<double> y;
    NormalTable() : x0(std::log(1e-3)), dx((std::log(1e4) - std::log(1e-3)) / (n - 1)), y(n) {
        for (int k = 0; k < n; ++k) y[k] = std::log(brennerNormalSeries(1 + std::exp(x0 + k * dx)) - 1);
    }
    double operator()(double gap) const {
        const double u = (std::log(gap) - x0) / dx;
        const int i = std::clamp(static_cast<int>(std::floor(u)), 1, n - 3);
        const double t = u - i;  // in [0, 1) between nodes i and i + 1 (cubic through i - 1 .. i + 2)
        const double w0 = -t * (t - 1) * (t - 2) / 6, w1 = (t + 1) * (t - 1) * (t - 2) / 2,
                     w2 = -(t + 1) * t * (t - 2) / 2, w3 = (t + 1) * t * (t - 1) / 6;
        return 1 + std::exp(w0 * y[i - 1] + w1 * y[i] + w2 * y[i + 1] + w3 * y[i + 2]);
    }
};
inline const NormalTable& normalTable() {
    static const NormalTable table;  // built on first use (thread-safe in C++11 and later)
    return table;
}
}  // namespace detail

// Resistance factor for motion normal to one plane wall; hOverA = centre distance / radius > 1.
inline double wallFactorNormal(double hOverA) {
    if (!(hOverA > 1)) throw Error("wall mobility: the sphere's centre must be more than one radius from the wall");
    const double gap = hOverA - 1;  // delta / a
    if (gap < 1e-3) return 1 / gap + 0.2 * std::log(1 / gap) + 0.971;  // Cox & Brenner 1967 lubrication
    if (gap > 1e4) {
        const double k = 1 / hOverA;  // reflections to third order; the next term is O(k^4) < 1e-16
        return 1 / (1 - 9.0 / 8.0 * k + 0.5 * k * k * k);
    }
    return detail::normalTable()(gap);
}

// Resistance factor for motion parallel to one plane wall.
inline double wallFactorParallel(double hOverA) {
    if (!(hOverA > 1)) throw Error("wall mobility: the sphere's centre must be more than one radius from the wall");
    const double gap = hOverA - 1;
    constexpr double switchGap = 0.034382;  // where Faxen's series and the lubrication limit cross
    if (gap < switchGap) return -8.0 / 15.0 * std::log(gap) + 0.9588;  // Goldman, Cox & Brenner 1967
    const double k = 1 / hOverA, k3 = k * k * k;
    return 1 / (1 - 9.0 / 16.0 * k + k3 / 8 - 45.0 / 256.0 * k3 * k - k3 * k * k / 16);
}

// What the start-up lines of deanDemRun and deanFoam say of the model (one text for both).
inline const char* wallCorrectionDescription() {
    return "faxenBrenner (Brenner 1961 normal, Faxen 1923 parallel, four walls superposed)";
}

// The resistance factors of a sphere of diameter d in a rectangular section, in the section's
// own axes: s across the width W (walls at s = +-W/2), t across the height H (walls at t = +-H/2),
// and the stream direction. Linear superposition over the four walls (above). Returned as
// (lambda_s, lambda_stream, lambda_t). A gap below minimumGap (above) is taken at minimumGap.
constexpr double minimumGap = 0.01;  // delta / a
inline Vec3 ductWallFactors(double d, double W, double H, double s, double t) {
    const double a = 0.5 * d;
    auto hOverA = [a](double h) { return std::max(h / a, 1 + minimumGap); };
    const double sLo = hOverA(0.5 * W + s), sHi = hOverA(0.5 * W - s);
    const double tLo = hOverA(0.5 * H + t), tHi = hOverA(0.5 * H - t);
    const double parS = wallFactorParallel(sLo) + wallFactorParallel(sHi) - 2;  // side walls, motion along them
    const double parT = wallFactorParallel(tLo) + wallFactorParallel(tHi) - 2;  // top and bottom
    const double perpS = wallFactorNormal(sLo) + wallFactorNormal(sHi) - 2;
    const double perpT = wallFactorNormal(tLo) + wallFactorNormal(tHi) - 2;
    return Vec3(1 + perpS + parT, 1 + parS + parT, 1 + parS + perpT);
}

}  // namespace dem::fluid
