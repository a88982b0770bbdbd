/*---------------------------------------------------------------------------*\
    DeanDEM: constant/demProperties reader (see DemCase.H and docs/demProperties.md).
\*---------------------------------------------------------------------------*/
#include "DemCase.H"
#include "dem/fluid/WallMobility.hpp"

#include "IFstream.H"
#include "dictionary.H"
#include "error.H"
#include "fileOperation.H"
#include "vector.H"
#include "wordList.H"
#include "scalarList.H"

#include "dem/init/DuctFlow.hpp"
#include "dem/init/Lattice.hpp"
#include "dem/init/RandomPacking.hpp"
#include "dem/init/Random.hpp"
#include "dem/init/Scaling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

namespace deanDem
{

namespace
{

// Values derived from the scaling section, for `fromScaling` entries.
struct Scaling
{
    dem::SeedScaling seed;
    double meanVelocity = 0, gravity = 0, centripetal = 0, radiusOfCurvature = 0, realRadius = 0;
};

// A dictionary view that remembers which keys were read, so that unknown keys are
// reported instead of silently ignored (a typo in a physical constant must not pass).
class Section
{
    const Foam::dictionary& dict_;
    std::string file_;
    std::string scope_;
    std::set<std::string> allowed_;

public:
    Section(const Foam::dictionary& d, const std::string& file, const std::string& scope)
    :
        dict_(d), file_(file), scope_(scope)
    {}

    const std::string& scope() const { return scope_; }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const
    {
        std::string where = scope_.empty() ? key : scope_ + (key.empty() ? "" : "." + key);
        throw dem::Error(file_ + ": " + where + ": " + what);
    }

    void allow(const std::string& key) { allowed_.insert(key); }
    bool found(const std::string& key) { allow(key); return dict_.found(key); }

    void require(const std::string& key, const std::string& what)
    {
        allow(key);
        if (!dict_.found(key)) fail(key, "missing (" + what + ")");
    }

    double scalar(const std::string& key, const std::string& what)
    {
        require(key, what);
        try { return dict_.get<Foam::scalar>(key); }
        catch (const Foam::error& e) { fail(key, "expected a number (" + what + ")"); }
    }
    // True when the entry is the single word w (e.g. `meanVelocity fromScaling;`).
    bool isWord(const std::string& key, const std::string& w)
    {
        const Foam::entry* e = dict_.findEntry(key, Foam::keyType::LITERAL);
        if (!e || e->isDict()) return false;
        const Foam::ITstream& is = e->stream();
        return is.size() == 1 && is[0].isWord() && is[0].wordToken() == w;
    }
    double scalarOr(const std::string& key, double deflt, const std::string& what)
    {
        return found(key) ? scalar(key, what) : deflt;
    }
    double positive(const std::string& key, const std::string& what)
    {
        const double v = scalar(key, what);
        if (!(v > 0)) fail(key, "= " + num(v) + " is not allowed (must be > 0; " + what + ")");
        return v;
    }
    long integer(const std::string& key, const std::string& what)
    {
        require(key, what);
        try { return dict_.get<Foam::label>(key); }
        catch (const Foam::error& e) { fail(key, "expected an integer (" + what + ")"); }
    }
    dem::Vec3 vec(const std::string& key, const std::string& what)
    {
        require(key, what);
        try
        {
            const Foam::vector v = dict_.get<Foam::vector>(key);
            return dem::Vec3(v.x(), v.y(), v.z());
        }
        catch (const Foam::error& e) { fail(key, "expected a vector (x y z) (" + what + ")"); }
    }
    std::string word(const std::string& key, const std::vector<std::string>& choices)
    {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
        require(key, "one of: " + list);
        std::string w;
        try { w = dict_.get<Foam::word>(key); }
        catch (const Foam::error& e) { fail(key, "expected a word (one of: " + list + ")"); }
        for (const auto& c : choices) if (c == w) return w;
        fail(key, "'" + w + "' is not allowed (one of: " + list + ")");
    }
    std::vector<std::string> words(const std::string& key, const std::string& what)
    {
        require(key, what);
        try
        {
            const Foam::wordList l = dict_.get<Foam::wordList>(key);
            return std::vector<std::string>(l.begin(), l.end());
        }
        catch (const Foam::error& e) { fail(key, "expected a list of words (" + what + ")"); }
    }
    std::vector<double> scalars(const std::string& key, const std::string& what)
    {
        require(key, what);
        try
        {
            const Foam::scalarList l = dict_.get<Foam::scalarList>(key);
            return std::vector<double>(l.begin(), l.end());
        }
        catch (const Foam::error& e) { fail(key, "expected a list of numbers ( ... ) (" + what + ")"); }
    }
    std::string text(const std::string& key)
    {
        allow(key);
        try { return dict_.get<Foam::string>(key); }
        catch (const Foam::error& e) { fail(key, "expected a quoted string"); }
    }
    bool flag(const std::string& key, bool deflt)
    {
        if (!found(key)) return deflt;
        try { return dict_.get<Foam::Switch>(key); }
        catch (const Foam::error& e) { fail(key, "expected yes/no"); }
    }
    Section sub(const std::string& key, const std::string& what)
    {
        require(key, what);
        if (!dict_.isDict(key)) fail(key, "must be a sub-dictionary { ... } (" + what + ")");
        return Section(dict_.subDict(key), file_, scope_.empty() ? key : scope_ + "." + key);
    }
    std::vector<std::string> subNames() const
    {
        std::vector<std::string> n;
        for (const Foam::entry& e : dict_) if (e.isDict()) n.push_back(e.keyword());
        return n;
    }
    // Every key present must have been read or allowed.
    void finish() const
    {
        for (const Foam::entry& e : dict_)
        {
            const std::string k = e.keyword();
            // Keys starting with '_' are the user's own variables, for $macro expansion.
            if (allowed_.count(k) || (!k.empty() && k[0] == '_')) continue;
            std::string list;
            for (const auto& a : allowed_) list += (list.empty() ? "" : ", ") + a;
            fail(k, "unknown key (allowed here: " + list + ")");
        }
    }
    static std::string num(double v) { std::ostringstream os; os << v; return os.str(); }
};

int axisOf(Section& s, const std::string& key)
{
    const std::string a = s.word(key, {"x", "y", "z"});
    return a == "x" ? 0 : a == "y" ? 1 : 2;
}

// `key fromScaling;` takes the value from the scaling section (seed Eq. 3-4); otherwise
// the number given.
double scaledOr(Section& s, const std::string& key, const std::string& what, const Scaling* sc, double Scaling::*value,
                const char* name)
{
    if (s.isWord(key, "fromScaling"))
    {
        s.allow(key);
        if (!sc) s.fail(key, "'fromScaling' needs a top-level scaling { ... } section");
        if (!(sc->*value > 0)) s.fail(key, std::string("'fromScaling': the scaling section does not define ") + name);
        return sc->*value;
    }
    return s.scalar(key, what + " or fromScaling");
}

// Seed paper Eq. 3-4 from a stated real device (dem/init/Scaling.hpp). The centripetal
// acceleration of the curved channel, V_R^2 / R_R, scales like gravity (the seed keeps
// their ratio), so a_S = (V_R^2 / R_R)(d_R / d_S)^3; the radius that gives a_S = V_S^2 / R_S
// for the v_s^2/R form is then R_S = R_R d_S / d_R, the geometric scaling.
bool readScaling(Section& top, Scaling& sc, std::vector<std::string>& summary)
{
    if (!top.found("scaling")) return false;
    Section s = top.sub("scaling", "real device and simulated particle size, seed Eq. 3-4");
    const double dR = s.positive("realCellDiameter", "d_R, m");
    const double vR = s.positive("realMeanVelocity", "V_R, mean velocity of the real channel, m/s");
    const double gR = s.positive("realGravity", "g_R, m/s^2");
    const double RR = s.positive("realRadiusOfCurvature", "R_R, m");
    const double dS = s.positive("simulatedDiameter", "d_S, m");
    s.finish();
    try { sc.seed = dem::seedScaling(dR, vR, gR, dS); }
    catch (const dem::Error& e) { s.fail("", e.what()); }
    sc.meanVelocity = sc.seed.simVelocity;
    sc.gravity = sc.seed.simGravity;
    sc.realRadius = RR;
    sc.radiusOfCurvature = RR * dS / dR;
    sc.centripetal = vR * vR / RR * std::pow(dR / dS, 3);
    std::ostringstream os;
    os << sc.seed.describe() << "\n  centripetal acceleration V_R^2/R_R = "
       << vR * vR / RR << " m/s^2 -> a_S = " << sc.centripetal << " m/s^2; R_S = R_R d_S/d_R = "
       << sc.radiusOfCurvature << " m";
    summary.push_back(os.str());
    return true;
}

void readMaterials(Section& top, dem::Simulation& sim, std::vector<std::string>& summary)
{
    Section mats = top.sub("materials", "one sub-dictionary per material");
    for (const std::string& name : mats.subNames())
    {
        mats.allow(name);
        Section m = mats.sub(name, "material");
        dem::Material mat;
        if (m.found("preset"))
        {
            const std::string p = m.word("preset", dem::presetMaterialNames());
            mat = dem::presetMaterial(p);
            summary.push_back("material " + name + ": seed Table 2 preset '" + p + "':");
        }
        else
        {
            mat.density = m.positive("density", "kg/m^3");
            mat.youngsModulus = m.positive("youngsModulus", "Pa");
            mat.poissonRatio = m.scalar("poissonRatio", "in [0, 0.5]");
            if (!(mat.poissonRatio >= 0 && mat.poissonRatio <= 0.5))
                m.fail("poissonRatio", "= " + Section::num(mat.poissonRatio) + " is not allowed (must be in [0, 0.5])");
        }
        mat.name = name;
        m.finish();
        try { sim.materials.add(mat); }
        catch (const dem::Error& e) { mats.fail(name, e.what()); }
        std::ostringstream os;
        os << "material " << name << ": density " << mat.density << " kg/m^3, E " << mat.youngsModulus
           << " Pa, nu " << mat.poissonRatio;
        summary.push_back(os.str());
    }
    if (sim.materials.size() == 0) mats.fail("", "no material defined");
    mats.finish();
}

void readInteractions(Section& top, dem::Simulation& sim, bool linear, std::vector<std::string>& summary)
{
    Section inter = top.sub("interactions", "one sub-dictionary per material pair, named <a>-<b>");
    for (const std::string& name : inter.subNames())
    {
        inter.allow(name);
        Section p = inter.sub(name, "material pair");
        const auto dash = name.find('-');
        if (dash == std::string::npos) inter.fail(name, "pair name must be <materialA>-<materialB>");
        int a, b;
        try
        {
            a = sim.materials.index(name.substr(0, dash));
            b = sim.materials.index(name.substr(dash + 1));
        }
        catch (const dem::Error& e) { inter.fail(name, e.what()); }
        dem::PairInteraction pi;
        pi.restitution = p.scalar("restitution", "coefficient of restitution in (0, 1]");
        pi.friction = p.scalar("friction", "Coulomb friction coefficient >= 0");
        if (linear)
        {
            pi.linearKn = p.positive("kn", "normal stiffness, N/m");
            pi.linearKt = p.scalar("kt", "tangential stiffness, N/m");
        }
        p.finish();
        try { sim.materials.setInteraction(a, b, pi); }
        catch (const dem::Error& e) { inter.fail(name, e.what()); }
        summary.push_back("interaction " + name + ": e " + Section::num(pi.restitution) + ", mu " +
                          Section::num(pi.friction));
    }
    inter.finish();
}

void readDomain(Section& top, dem::Simulation& sim, std::vector<std::string>& summary)
{
    Section d = top.sub("domain", "the box: lo, hi, periodic axes");
    sim.domain.lo = d.vec("lo", "lower corner, m");
    sim.domain.hi = d.vec("hi", "upper corner, m");
    if (d.found("periodic"))
        for (const std::string& a : d.words("periodic", "list of axes among x y z, e.g. (y)"))
        {
            if (a != "x" && a != "y" && a != "z") d.fail("periodic", "'" + a + "' is not an axis (x, y or z)");
            sim.domain.periodic[a[0] - 'x'] = true;
        }
    if (d.found("rotational"))
    {
        Section r = d.sub("rotational", "sector about the z axis: sectorAngle (degrees), axisPoint");
        sim.domain.rotational = true;
        sim.domain.sectorAngle = r.positive("sectorAngle", "degrees, < 180") * dem::pi / 180.0;
        sim.domain.axisPoint = r.vec("axisPoint", "a point on the z axis of the sector, m");
        r.finish();
    }
    d.finish();
    try { sim.domain.validate(); }
    catch (const dem::Error& e) { d.fail("", e.what()); }
    std::ostringstream os;
    os << "domain: lo (" << sim.domain.lo.transpose() << ") hi (" << sim.domain.hi.transpose() << "), periodic "
       << (sim.domain.periodic[0] ? "x" : "") << (sim.domain.periodic[1] ? "y" : "")
       << (sim.domain.periodic[2] ? "z" : "") << (sim.domain.rotational ? ", rotational sector" : "");
    summary.push_back(os.str());
}

void readWalls(Section& top, dem::Simulation& sim, std::vector<CurvedDuctWalls>& ducts,
               std::vector<std::string>& summary)
{
    if (!top.found("walls")) return;
    Section ws = top.sub("walls", "one sub-dictionary per wall");
    for (const std::string& name : ws.subNames())
    {
        ws.allow(name);
        Section w = ws.sub(name, "wall");
        const std::string type = w.word("type", {"plane", "curvedDuct"});
        int mat;
        {
            const std::string mname = w.word("material", [&] {
                std::vector<std::string> n;
                for (int i = 0; i < sim.materials.size(); ++i) n.push_back(sim.materials[i].name);
                return n;
            }());
            mat = sim.materials.index(mname);
        }
        if (type == "plane")
        {
            const dem::Vec3 p = w.vec("point", "a point on the plane, m");
            const dem::Vec3 n = w.vec("normal", "normal pointing into the domain");
            if (!(n.norm() > 0)) w.fail("normal", "must be non-zero");
            sim.walls.push_back(dem::Wall::plane(name, p, n, mat));
        }
        else
        {
            const dem::Vec3 c = w.vec("centre", "point on the duct's axis (z), m");
            const double ri = w.positive("innerRadius", "m");
            const double ro = w.positive("outerRadius", "m");
            const double zb = w.scalar("zBottom", "bottom plane, m above centre");
            const double zt = w.scalar("zTop", "top plane, m above centre");
            try
            {
                for (dem::Wall& x : dem::curvedDuctWalls(c, ri, ro, zb, zt, mat))
                {
                    x.name = name + "." + x.name;
                    sim.walls.push_back(x);
                }
            }
            catch (const dem::Error& e) { ws.fail(name, e.what()); }
            ducts.push_back(CurvedDuctWalls{name, c, ri, ro, zb, zt});
        }
        w.finish();
        summary.push_back("wall " + name + ": " + type + ", material " + sim.materials[mat].name);
    }
    ws.finish();
}

void readBodyForces(Section& top, dem::Simulation& sim, const Scaling* sc, std::vector<std::string>& summary)
{
    Section b = top.sub("bodyForces", "gravity and the centrifugal model");
    if (b.isWord("gravity", "fromScaling"))
    {
        const double g = scaledOr(b, "gravity", "", sc, &Scaling::gravity, "gravity");
        sim.body.acceleration = g * b.vec("gravityDirection", "direction of gravity with gravity fromScaling").normalized();
    }
    else
    {
        sim.body.acceleration = b.vec("gravity", "gravitational (or any uniform) acceleration, m/s^2, or fromScaling");
    }
    const std::string form = b.word("centrifugal", {"none", "uniform", "velocityDependent"});
    dem::Centrifugal& c = sim.body.centrifugal;
    if (form == "uniform")
    {
        Section u = b.sub("uniformCoeffs", "direction, magnitude (m/s^2): the seed's literal body force");
        c.form = dem::Centrifugal::Form::uniform;
        c.direction = u.vec("direction", "unit vector").normalized();
        c.magnitude = scaledOr(u, "magnitude", "m/s^2", sc, &Scaling::centripetal, "the centripetal acceleration");
        u.finish();
    }
    else if (form == "velocityDependent")
    {
        Section u = b.sub("velocityDependentCoeffs", "direction, streamDirection, radiusOfCurvature (m)");
        c.form = dem::Centrifugal::Form::velocityDependent;
        c.direction = u.vec("direction", "direction of the acceleration").normalized();
        c.streamDirection = u.vec("streamDirection", "streamwise direction").normalized();
        c.radiusOfCurvature =
            scaledOr(u, "radiusOfCurvature", "m", sc, &Scaling::radiusOfCurvature, "the radius of curvature");
        if (!(c.radiusOfCurvature > 0)) u.fail("radiusOfCurvature", "must be > 0 m");
        u.finish();
    }
    // The other form's coefficients may stay in the file (switching by one keyword).
    b.allow("uniformCoeffs");
    b.allow("velocityDependentCoeffs");
    b.finish();
    std::ostringstream os;
    os << "body forces: gravity (" << sim.body.acceleration.transpose() << ") m/s^2, centrifugal " << form;
    if (c.form == dem::Centrifugal::Form::uniform)
        os << " " << c.magnitude << " m/s^2 along (" << c.direction.transpose() << ")";
    else if (c.form == dem::Centrifugal::Form::velocityDependent)
        os << " (v.s)^2/R, R = " << c.radiusOfCurvature << " m, along (" << c.direction.transpose() << ")";
    summary.push_back(os.str());
}

// Cells among the lattice's fluid particles at a number concentration of the real device
// (cells/mL): each site stands for a cube of edge spacing d_R/d_S in the real channel, so
// a fraction n (spacing d_R/d_S)^3 of the sites, chosen at random, becomes cells. The
// count is rounded to the nearest integer, so the concentration is exact to one cell.
void convertToCells(Section& b, dem::Simulation& sim, const Scaling* sc, int first, double spacing,
                    std::vector<std::string>& summary)
{
    Section c = b.sub("cells", "material, numberConcentration (cells/mL in the real device), seed");
    std::vector<std::string> matNames;
    for (int i = 0; i < sim.materials.size(); ++i) matNames.push_back(sim.materials[i].name);
    const int mat = sim.materials.index(c.word("material", matNames));
    const double n = c.scalar("numberConcentration", "cells per mL of the real suspension, >= 0");
    if (!(n >= 0)) c.fail("numberConcentration", "= " + Section::num(n) + " is not allowed (must be >= 0 cells/mL)");
    const std::uint64_t seed = static_cast<std::uint64_t>(c.scalarOr("seed", 1, "random seed"));
    if (!sc) c.fail("numberConcentration", "needs the scaling section (d_R/d_S converts cells/mL to sites)");
    c.finish();
    const double siteReal = spacing * sc->seed.realDiameter / sc->seed.simDiameter;  // m
    const double fraction = n * 1e6 * siteReal * siteReal * siteReal;               // cells per site
    if (fraction > 1)
        c.fail("numberConcentration", "= " + Section::num(n) + " cells/mL exceeds one cell per lattice site (" +
                                          Section::num(1 / (1e6 * siteReal * siteReal * siteReal)) + " cells/mL)");
    dem::ParticleStore& p = sim.particles;
    const int count = p.nLocal() - first;
    const int nCells = static_cast<int>(std::lround(fraction * count));
    std::vector<int> sites(count);
    std::iota(sites.begin(), sites.end(), first);
    std::mt19937_64 rng(seed);
    std::shuffle(sites.begin(), sites.end(), rng);
    // The chosen sites become cells: material, and mass and inertia of a solid sphere of
    // the cell density (as ParticleStore::addParticle).
    const double rho = sim.materials[mat].density;
    for (int k = 0; k < nCells; ++k)
    {
        const int i = sites[k];
        const double r = p.radius[i];
        const double m = rho * 4.0 / 3.0 * dem::pi * r * r * r;
        p.material[i] = static_cast<std::uint16_t>(mat);
        p.invMass[i] = 1.0 / m;
        p.invInertia[i] = 1.0 / (0.4 * m * r * r);
    }
    std::ostringstream os;
    os << "  cells: " << nCells << " of " << count << " sites (" << n << " cells/mL; one site = " << siteReal * 1e6
       << " um of the real channel, " << fraction << " cells per site)";
    summary.push_back(os.str());
}

void readParticles(Section& top, dem::Simulation& sim, const Scaling* sc, std::vector<std::string>& summary)
{
    Section ps = top.sub("particles", "one sub-dictionary per particle block");
    for (const std::string& name : ps.subNames())
    {
        ps.allow(name);
        Section b = ps.sub(name, "particle block");
        const std::string type = b.word("type", {"lattice", "randomPacking"});
        std::vector<std::string> matNames;
        for (int i = 0; i < sim.materials.size(); ++i) matNames.push_back(sim.materials[i].name);
        const int mat = sim.materials.index(b.word("material", matNames));
        const double rho = sim.materials[mat].density;
        const int first = sim.particles.nLocal();
        b.allow("latticeCoeffs");
        b.allow("randomPackingCoeffs");
        {
            if (type == "lattice")
            {
                Section l = b.sub("latticeCoeffs", "lo, hi, spacing, diameter, jitter, seed");
                dem::LatticeOptions o;
                o.lo = l.vec("lo", "m");
                o.hi = l.vec("hi", "m");
                o.spacing = l.positive("spacing", "centre distance, m");
                o.radius = 0.5 * l.positive("diameter", "m");
                o.jitter = l.scalarOr("jitter", 0, "fraction of the spacing");
                o.seed = static_cast<std::uint64_t>(l.scalarOr("seed", 1, "random seed"));
                o.density = rho;
                o.material = mat;
                o.firstId = sim.particles.nextId();
                l.finish();
                try { dem::fillLattice(sim.particles, o); }
                catch (const dem::Error& e) { l.fail("", e.what()); }
                b.allow("cells");
                if (b.found("cells")) convertToCells(b, sim, sc, first, o.spacing, summary);
            }
            else
            {
                Section r = b.sub("randomPackingCoeffs", "lo, hi, volumeFraction, sizes, seed");
                dem::RandomPackingOptions o;
                o.box = dem::PackingBox::fromDomain(sim.domain);
                o.box.lo = r.vec("lo", "m");
                o.box.hi = r.vec("hi", "m");
                o.volumeFraction = r.scalar("volumeFraction", "target solid fraction in (0, 1)");
                const std::string dist = r.word("sizeDistribution", {"monodisperse", "uniform", "truncatedNormal"});
                if (dist == "monodisperse") o.sizes = dem::SizeDistribution::monodisperse(r.positive("diameter", "m"));
                else if (dist == "uniform")
                    o.sizes = dem::SizeDistribution::uniform(r.positive("dMin", "m"), r.positive("dMax", "m"));
                else
                    o.sizes = dem::SizeDistribution::truncatedNormal(r.positive("dMean", "m"), r.positive("dSigma", "m"),
                                                                     r.positive("dMin", "m"), r.positive("dMax", "m"));
                o.seed = static_cast<std::uint64_t>(r.scalarOr("seed", 1, "random seed"));
                o.density = rho;
                o.material = mat;
                o.firstId = sim.particles.nextId();
                r.finish();
                try { dem::randomPacking(sim.particles, o); }
                catch (const dem::Error& e) { r.fail("", e.what()); }
            }
        }
        for (int i = first; i < sim.particles.nLocal(); ++i)
            if (!sim.domain.contains(sim.particles.position[i], 1e-12))
            {
                std::ostringstream os;
                os << "particle at (" << sim.particles.position[i].transpose() << ") lies outside the domain (lo ("
                   << sim.domain.lo.transpose() << "), hi (" << sim.domain.hi.transpose() << "))";
                ps.fail(name, os.str());
            }
        // Velocities of this block.
        const std::string vel = b.word("velocity", {"uniform", "ductPoiseuille"});
        b.allow("uniformCoeffs");
        b.allow("ductPoiseuilleCoeffs");
        if (vel == "uniform")
        {
            Section u = b.sub("uniformCoeffs", "value (m/s)");
            const dem::Vec3 v = u.vec("value", "m/s");
            u.finish();
            for (int i = first; i < sim.particles.nLocal(); ++i) sim.particles.velocity[i] = v;
        }
        else
        {
            Section u = b.sub("ductPoiseuilleCoeffs",
                              "streamAxis, streamSign, widthAxis, meanVelocity, crossStreamAmplitude, seed");
            dem::DuctFlowSetup f;
            f.lo = sim.domain.lo;
            f.hi = sim.domain.hi;
            f.streamAxis = axisOf(u, "streamAxis");
            f.streamSign = static_cast<int>(u.integer("streamSign", "+1 or -1"));
            if (f.streamSign != 1 && f.streamSign != -1) u.fail("streamSign", "must be +1 or -1");
            f.widthAxis = axisOf(u, "widthAxis");
            f.meanVelocity = scaledOr(u, "meanVelocity", "m/s, >= 0", sc, &Scaling::meanVelocity, "the mean velocity");
            f.crossAmplitude = u.scalar("crossStreamAmplitude", "m/s");
            f.seed = static_cast<std::uint64_t>(u.scalarOr("seed", 1, "random seed"));
            f.begin = first;
            f.end = sim.particles.nLocal();
            u.finish();
            try { dem::assignDuctVelocities(sim.particles, f); }
            catch (const dem::Error& e) { u.fail("", e.what()); }
        }
        b.finish();
        summary.push_back("particles " + name + ": " + std::to_string(sim.particles.nLocal() - first) + " " + type +
                          ", material " + sim.materials[mat].name + ", velocity " + vel);
    }
    ps.finish();
}

// inertialLift (none, coefficientTable, coefficientMap) and its <model>Coeffs in section a: the
// analytic mode's analyticCoeffs and the coupled modes' <mode>Coeffs. Returns the model's name.
std::string readInertialLift(Section& a, dem::fluid::InertialLiftSettings& L)
{
    const std::string lift = a.word("inertialLift", dem::fluid::inertialLiftModelNames());
    L.model = dem::fluid::inertialLiftModelFromName(lift);
    a.allow("coefficientTableCoeffs");
    a.allow("coefficientMapCoeffs");
    // The stated validity of lift data (both data models), and its source.
    auto readRange = [&](Section& t)
    {
        auto range = [&](const std::string& key, const std::string& what, double& lo, double& hi)
        {
            const std::vector<double> r = t.scalars(key, what);
            if (r.size() != 2 || !(r[0] <= r[1])) t.fail(key, "needs two numbers (min max), min <= max");
            lo = r[0];
            hi = r[1];
        };
        dem::fluid::LiftValidityRange& v = L.range;
        range("reRange", "channel Reynolds numbers rho U_m H/mu the data are valid for", v.reMin, v.reMax);
        range("sizeRatioRange", "a/H (a the diameter) the data are valid for", v.sizeRatioMin, v.sizeRatioMax);
        range("aspectRatioRange", "duct side ratio (>= 1) the data are valid for", v.aspectRatioMin, v.aspectRatioMax);
        t.require("source", "where the data come from (paper, figure)");
        v.source = t.text("source");
        // Optional, default none: the data apply to the a/H they were computed for only.
        if (t.found("sizeRatioExtension"))
            L.sizeRatioExtension = dem::fluid::sizeRatioExtensionFromName(
                t.word("sizeRatioExtension", {"none", "a4Scaling"}));
    };
    if (L.model == dem::fluid::InertialLiftModel::coefficientTable)
    {
        Section t = a.sub("coefficientTableCoeffs",
                          "position, fL, reRange, sizeRatioRange, aspectRatioRange, source; "
                          "optional sizeRatioExtension (none, a4Scaling)");
        L.table.xOverH = t.scalars("position", "offset from the centre over the half-side, increasing, in [0, 1]");
        L.table.fL = t.scalars("fL", "f_L at those positions (> 0 towards the wall)");
        if (L.table.xOverH.size() < 2 || L.table.xOverH.size() != L.table.fL.size())
            t.fail("fL", "needs as many values as position, at least 2");
        for (std::size_t i = 1; i < L.table.xOverH.size(); ++i)
            if (!(L.table.xOverH[i] > L.table.xOverH[i - 1])) t.fail("position", "must increase strictly");
        readRange(t);
        t.finish();
    }
    else if (L.model == dem::fluid::InertialLiftModel::coefficientMap)
    {
        Section t = a.sub("coefficientMapCoeffs",
                          "positionS, positionT, fS, fT, reRange, sizeRatioRange, aspectRatioRange, source; "
                          "optional outsideMap (error, holdEdge), sizeRatioExtension (none, a4Scaling)");
        dem::fluid::LiftCoefficientMap& m = L.map;
        m.xs = t.scalars("positionS", "|s|/(w/2), increasing, in [0, 1]");
        m.xt = t.scalars("positionT", "|t|/(h/2), increasing, in [0, 1]");
        m.fS = t.scalars("fS", "f_s at (positionS[i], positionT[j]), i-major");
        m.fT = t.scalars("fT", "f_t at (positionS[i], positionT[j]), i-major");
        try { m.validate(); }
        catch (const dem::Error& e) { t.fail("", e.what()); }
        // Optional, default error: a particle beyond the computed grid stops the run.
        if (t.found("outsideMap")) m.holdOutside = t.word("outsideMap", {"error", "holdEdge"}) == "holdEdge";
        readRange(t);
        t.finish();
    }
    return lift;
}

// coupling { mode ...; <mode>Coeffs { ... } }. Only the analytic mode is read here; the
// coefficients of oneWay/twoWay/fourWay belong to deanFoam, which runs those modes.
void readCoupling(Section& top, DemCase& c, dem::Simulation& sim, std::vector<std::string>& summary)
{
    if (!top.found("coupling"))
    {
        summary.push_back("coupling: none (mode pureDem, the seed model: no fluid forces)");
        return;
    }
    Section cs = top.sub("coupling", "mode (pureDem, analytic, oneWay, twoWay, fourWay) and <mode>Coeffs");
    // deanFoam's modes: coupling/deanFoam/ParticleCoupling reads this dictionary (mode and
    // <mode>Coeffs) and checks every key of it, prescribed (no particles) included, so it is
    // not checked twice here.
    for (const char* m : {"oneWay", "twoWay", "fourWay", "prescribed"})
    {
        if (cs.isWord("mode", m))
        {
            if (std::string(m) != "prescribed") c.mode = dem::fluid::couplingModeFromName(m);
            std::string line = std::string("coupling: mode ") + m + " (read by deanFoam)";
            // The inertial lift is read here, with the analytic mode's reader; deanFoam checks the
            // other keys of <mode>Coeffs (so this Section is not finished here).
            const std::string coeffs = std::string(m) + "Coeffs";
            cs.allow(coeffs);
            if (std::string(m) != "prescribed" && cs.found(coeffs))
            {
                Section d = cs.sub(coeffs, "the coupling coefficients (docs/coupling.md)");
                if (d.found("inertialLift"))
                {
                    dem::fluid::SectionLift& L = c.coupledLift;
                    line += ", inertial lift " + readInertialLift(d, L.settings);
                    if (L.active())
                    {
                        // The section of the lift data: the duct's walls (the particles' walls,
                        // which a coupled case keeps equal to the mesh's).
                        if (c.curvedDucts.size() != 1)
                            d.fail("inertialLift", "needs the duct's section: exactly one walls entry of type "
                                                   "curvedDuct (found " + std::to_string(c.curvedDucts.size()) + ")");
                        const CurvedDuctWalls& w = c.curvedDucts.front();
                        L.placement = w.placement();
                        L.radiusOfCurvature = w.radius();
                        L.width = w.width();
                        L.height = w.height();
                        line += " (section of walls." + w.name + ")";
                    }
                }
            }
            summary.push_back(line);
            return;
        }
    }
    const std::string mode = cs.word("mode", dem::fluid::couplingModeNames());
    c.mode = dem::fluid::couplingModeFromName(mode);
    for (const auto& m : dem::fluid::couplingModeNames()) cs.allow(m + "Coeffs");
    if (c.mode == dem::fluid::CouplingMode::pureDem && cs.found("pureDemCoeffs"))
    {
        // Not used by the physics (pureDem has no fluid): the numbers of the fluid the particles
        // stand for, so that the start-up report can say whether drag would matter.
        Section p = cs.sub("pureDemCoeffs", "fluidDensity, viscosity, meanVelocity, hydraulicDiameter (scene report)");
        c.sceneFluid.density = p.positive("fluidDensity", "kg/m^3");
        c.sceneFluid.viscosity = p.positive("viscosity", "Pa s");
        c.sceneFluid.meanVelocity = p.positive("meanVelocity", "m/s");
        c.sceneHydraulicDiameter = p.positive("hydraulicDiameter", "m");
        p.finish();
    }
    if (c.mode != dem::fluid::CouplingMode::analytic)
    {
        cs.finish();
        summary.push_back("coupling: mode " + mode);
        return;
    }
    Section a = cs.sub("analyticCoeffs", "the analytic duct field and the fluid forces");
    AnalyticCoupling& an = c.analytic;
    const std::string ductType = a.word("duct", {"straight", "curved"});
    an.flow.width = a.positive("width", "duct width, m (radial for a curved duct)");
    an.flow.height = a.positive("height", "duct height, m");
    an.flow.meanVelocity = a.positive("meanVelocity", "bulk velocity Q/(w h), m/s");
    an.flow.density = a.positive("fluidDensity", "kg/m^3");
    an.flow.viscosity = a.positive("viscosity", "dynamic viscosity, Pa s");
    an.placement.centre = a.vec("centre", ductType == "curved"
                                              ? "point on the axis of curvature (z) at mid-height, m"
                                              : "point on the duct's centre line, m");
    // The particles go round (curved) or along (straight) the duct: the domain must bring them
    // back, about the same axis, or they would leave it.
    if (ductType == "curved")
    {
        an.flow.radiusOfCurvature = a.positive("radiusOfCurvature", "radius of the centreline, m");
        const dem::Vec3 d = an.placement.centre - sim.domain.axisPoint;
        if (!sim.domain.rotational)
            a.fail("duct", "'curved' needs a rotational domain (domain.rotational { sectorAngle; axisPoint; })");
        if (std::hypot(d.x(), d.y()) > 1e-9 * an.flow.radiusOfCurvature)
            a.fail("centre", "must lie on the domain's rotation axis (x, y of domain.rotational.axisPoint)");
    }
    else
    {
        an.placement.streamAxis = axisOf(a, "streamAxis");
        an.placement.widthAxis = axisOf(a, "widthAxis");
        if (an.placement.streamAxis == an.placement.widthAxis) a.fail("widthAxis", "must differ from streamAxis");
        if (!sim.domain.periodic[an.placement.streamAxis])
            a.fail("streamAxis", "the domain must be periodic along the stream axis (domain.periodic)");
    }
    for (const char* key : {"nWidth", "nHeight"})
    {
        if (!a.found(key)) continue;
        const long n = a.integer(key, "grid intervals of the Dean solve");
        // 0 asks for the automatic grid (DeanFlow.hpp); a coarser grid than 8 intervals does not
        // resolve the two vortices.
        if (n != 0 && n < 8) a.fail(key, "= " + std::to_string(n) + ": must be 0 (automatic) or >= 8");
        (std::string(key) == "nWidth" ? an.flow.nWidth : an.flow.nHeight) = static_cast<int>(n);
    }
    dem::fluid::FluidForceOptions& f = an.forces;
    try { f.drag = dem::fluid::dragModelFromName(a.word("drag", dem::fluid::dragModelNames())); }
    catch (const dem::Error& e) { a.fail("drag", e.what()); }
    // The analytic mode is the dilute one: the void fraction at a particle is 1, so a dense-
    // suspension law would silently act as a single-particle law.
    if (f.drag != dem::fluid::DragModel::schillerNaumann)
        a.fail("drag", std::string("'") + dem::fluid::dragModelName(f.drag) + "' is a dense-suspension law; "
               "the analytic mode takes the void fraction as 1 (allowed: schillerNaumann)");
    f.undisturbedFlowForce = a.flag("undisturbedFlowForce", true);
    f.buoyancy = a.flag("buoyancy", true);
    f.saffmanMei = a.flag("saffmanMei", false);
    // Optional, off by default: the validated analytic-mode results are without it.
    if (a.found("wallCorrection"))
        f.wallCorrection = a.word("wallCorrection", {"none", "faxenBrenner"}) == "faxenBrenner";
    const std::string lift = readInertialLift(a, f.lift);
    a.finish();
    cs.finish();
    if (sim.body.centrifugal.form != dem::Centrifugal::Form::none)
        top.fail("bodyForces.centrifugal", "must be none with coupling mode analytic (the analytic field already "
                                           "carries the fluid's centripetal pressure gradient)");
    // The weight goes through the fluid step (with its buoyancy), not the DEM's body force.
    f.gravity = sim.body.acceleration;
    sim.body.acceleration = dem::Vec3::Zero();
    std::ostringstream os;
    os << "coupling: mode analytic, " << ductType << " duct " << an.flow.width << " x " << an.flow.height << " m";
    if (ductType == "curved") os << ", R " << an.flow.radiusOfCurvature << " m";
    os << ", U " << an.flow.meanVelocity << " m/s, rho_f " << an.flow.density << ", mu " << an.flow.viscosity
       << "; drag " << dem::fluid::dragModelName(f.drag) << ", undisturbed-flow force "
       << (f.undisturbedFlowForce ? "yes" : "no") << ", buoyancy " << (f.buoyancy ? "yes" : "no")
       << ", Saffman-Mei " << (f.saffmanMei ? "yes" : "no") << ", inertial lift " << lift
       << ", wall correction " << (f.wallCorrection ? dem::fluid::wallCorrectionDescription() : "none");
    summary.push_back(os.str());
}

} // namespace


void foamErrorsThrow()
{
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
}


DemCase readDemCase(const std::string& caseDir, dem::Simulation& sim, bool withParticles)
{
    foamErrorsThrow();
    DemCase c;
    c.caseDir = caseDir;
    c.file = caseDir + "/constant/demProperties";
    Foam::autoPtr<Foam::dictionary> dictPtr;
    try
    {
        Foam::IFstream is(c.file);
        if (!is.good()) throw dem::Error(c.file + ": cannot open the case file");
        dictPtr.reset(new Foam::dictionary(is));
    }
    catch (const Foam::IOerror& e)
    {
        throw dem::Error(c.file + ": line " + std::to_string(e.ioStartLineNumber()) + ": " +
                         std::string(e.message().c_str()));
    }
    catch (const Foam::error& e)
    {
        throw dem::Error(c.file + ": " + std::string(e.message().c_str()));
    }
    Section top(*dictPtr, c.file, "");
    top.allow("FoamFile");
    auto& summary = c.summary;

    try
    {
        const std::string model = top.word("contactModel", {"hertzMindlinTsuji", "linearSpringDashpot"});
        sim.model = dem::contactModelFromName(model);
        top.allow("hertzMindlinTsujiCoeffs");
        top.allow("linearSpringDashpotCoeffs");
        {
            Section m = top.sub(model + "Coeffs", "normalForce (tensionAllowed | noTension)");
            sim.materials.normalForceMode =
                m.word("normalForce", {"tensionAllowed", "noTension"}) == "noTension"
                    ? dem::NormalForceMode::noTension
                    : dem::NormalForceMode::tensionAllowed;
            if (model == "hertzMindlinTsuji")
            {
                // seed: gamma_t = alpha sqrt(m* k_t) (Table 1); liggghts: alpha_t = sqrt(2/3) alpha.
                const std::string td = m.word("tangentialDamping", {"seed", "liggghts"});
                sim.materials.tangentialDampingScale = td == "seed" ? 1.0 : std::sqrt(2.0 / 3.0);
                summary.push_back("contact model hertzMindlinTsuji, tangential damping " + td);
            }
            else
            {
                summary.push_back("contact model linearSpringDashpot");
            }
            m.finish();
        }
        readMaterials(top, sim, summary);
        readInteractions(top, sim, model == "linearSpringDashpot", summary);
        readDomain(top, sim, summary);
        readWalls(top, sim, c.curvedDucts, summary);
        Scaling scaling;
        const bool haveScaling = readScaling(top, scaling, summary);
        const Scaling* sc = haveScaling ? &scaling : nullptr;
        readBodyForces(top, sim, sc, summary);
        readCoupling(top, c, sim, summary);

        {
            Section n = top.sub("neighbourSearch", "skin (m), sortInterval");
            sim.neighbours.skin = n.positive("skin", "Verlet skin, m");
            // Cell-order re-sort of the particles every sortInterval-th rebuild (memory locality
            // only; results do not depend on it beyond round-off). 0: never.
            const long si = n.found("sortInterval") ? n.integer("sortInterval", "rebuilds between re-sorts, >= 0") : 10;
            if (si < 0) n.fail("sortInterval", "= " + std::to_string(si) + " is not allowed (must be >= 0)");
            sim.neighbours.sortInterval = static_cast<int>(si);
            n.finish();
        }
        {
            Section t = top.sub("time", "deltaT, endTime, timeStepGuard");
            sim.dt = t.positive("deltaT", "s");
            c.control.endTime = t.positive("endTime", "s");
            Section g = t.sub("timeStepGuard", "fraction, referenceVelocity");
            sim.guard.fraction = g.positive("fraction", "largest allowed dt / min(t_Rayleigh, t_contact)");
            sim.guard.referenceVelocity = g.scalar("referenceVelocity", "impact speed for the Hertz time, m/s");
            g.finish();
            t.finish();
        }
        {
            Section o = top.sub("output", "writeInterval, vtk, bins, checkpointInterval, progressInterval, energy");
            c.control.writeInterval = o.positive("writeInterval", "s of simulated time");
            c.control.writeVtk = o.flag("vtk", true);
            c.control.checkpointInterval = o.scalarOr("checkpointInterval", 0, "s of simulated time, 0 = off");
            c.control.progressInterval = o.scalarOr("progressInterval", 2, "s of wall time");
            sim.trackEnergy = o.flag("energy", false);
            if (o.found("bins"))
            {
                Section b = o.sub("bins", "axes (a b), n (na nb), perMaterial");
                const bool perMaterial = b.flag("perMaterial", false);
                const std::vector<std::string> ax = b.words("axes", "two axes of the cross-stream plane, e.g. (x z)");
                if (ax.size() != 2) b.fail("axes", "needs exactly two axes");
                int a[2];
                for (int k = 0; k < 2; ++k)
                {
                    if (ax[k] != "x" && ax[k] != "y" && ax[k] != "z") b.fail("axes", "'" + ax[k] + "' is not an axis");
                    a[k] = ax[k][0] - 'x';
                }
                b.require("n", "two bin counts, e.g. (33 13)");
                const Foam::labelList n = dictPtr->subDict("output").subDict("bins").get<Foam::labelList>("n");
                if (n.size() != 2 || n[0] < 1 || n[1] < 1) b.fail("n", "needs two bin counts >= 1");
                b.finish();
                try { c.control.bins = dem::BinSpec::fromDomain(sim.domain, a[0], a[1], n[0], n[1]); }
                catch (const dem::Error& e) { b.fail("", e.what()); }
                c.control.haveBins = true;
                if (perMaterial)
                    for (int m = 0; m < sim.materials.size(); ++m) c.control.binMaterials.push_back(m);
            }
            o.finish();
        }
        if (top.found("decomposition"))
        {
            // Only how an mpirun run is split; results do not depend on it beyond round-off.
            Section d = top.sub("decomposition", "slabAxis (auto | x | y | z), balance (none | costWeighted), costWeightedCoeffs");
            if (d.found("slabAxis"))
            {
                const std::string a = d.word("slabAxis", {"auto", "x", "y", "z"});
                c.control.slabAxis = a == "auto" ? -1 : a[0] - 'x';
                if (c.control.slabAxis >= 0 && sim.domain.rotational)
                    d.fail("slabAxis", a + " is not allowed for a rotational sector (its slabs are angular: auto)");
                summary.push_back("decomposition: slabs along " + (sim.domain.rotational ? std::string("the angle") : a));
            }
            d.allow("costWeightedCoeffs");
            if (d.found("balance") && d.word("balance", {"none", "costWeighted"}) == "costWeighted")
            {
                // Cost-weighted slab cuts (dem/parallel/SlabBalance.hpp).
                Section b = d.sub("costWeightedCoeffs", "interval (steps), threshold (max/mean compute time, >= 1)");
                const long interval = b.integer("interval", "steps between balances, >= 1");
                if (interval < 1) b.fail("interval", "= " + std::to_string(interval) + " is not allowed (must be >= 1)");
                const double threshold = b.scalar("threshold", "max/mean of the ranks' compute time that triggers a move, >= 1");
                if (!(threshold >= 1)) b.fail("threshold", "must be >= 1 (1: balance at every interval)");
                c.control.balance.interval = interval;
                c.control.balance.threshold = threshold;
                b.finish();
                std::ostringstream os;
                os << "decomposition: cost-weighted slab balance every " << interval
                   << " steps when max/mean compute time > " << threshold;
                summary.push_back(os.str());
            }
            d.finish();
        }
        if (withParticles) readParticles(top, sim, sc, summary);
        else top.allow("particles");
        top.finish();
    }
    catch (const Foam::error& e)
    {
        throw dem::Error(c.file + ": " + std::string(e.message().c_str()));
    }
    return c;
}

void setupSimulation(const DemCase& c, dem::Simulation& sim)
{
    try
    {
        sim.setup();
    }
    catch (const dem::Error& e)
    {
        const std::string m = e.what();
        // The guard's refusal belongs to the time step the user chose.
        const bool dt = m.rfind("time step dt", 0) == 0;
        throw dem::Error(c.file + ": " + (dt ? "time.deltaT: " : "") + m);
    }
}

} // End namespace deanDem
