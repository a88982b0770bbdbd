// Bad input in constant/demProperties must give an error that names the file and the
// key and says what is allowed (issue 2); a good file must read back its values exactly.
#include "demCase/DemCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>

namespace {

const char* goodCase = R"(
FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
_d 1e-3;
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce tensionAllowed; tangentialDamping seed; }
materials
{
    grain { density 1000; youngsModulus 1e7; poissonRatio 0.3; }
    wall  { preset wall; }
}
interactions
{
    grain-grain { restitution 0.3; friction 0.5; }
    grain-wall  { restitution 0.3; friction 0.5; }
}
domain { lo (0 0 0); hi (0.01 0.01 0.01); periodic (y); }
walls { floor { type plane; point (0 0 0); normal (0 0 1); material wall; } }
bodyForces { gravity (0 0 -9.81); centrifugal none; }
particles
{
    grains
    {
        type lattice; material grain;
        latticeCoeffs { lo (0 0 0); hi (0.01 0.01 0.005); spacing 1.1e-3; diameter $_d; jitter 0; }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
neighbourSearch { skin 1e-4; }
time { deltaT 2.5e-6; endTime 1e-3; timeStepGuard { fraction 0.2; referenceVelocity 0.5; } }
output { writeInterval 1e-4; vtk no; }
)";

std::string writeCase(const std::string& name, const std::string& text) {
    const std::string dir = std::string(::testing::TempDir()) + "deandem_case_" + name;
    ::mkdir(dir.c_str(), 0755);
    ::mkdir((dir + "/constant").c_str(), 0755);
    std::ofstream(dir + "/constant/demProperties") << text;
    return dir;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << "test template lacks: " << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

// Reads and sets up the case; returns the error message ("" if none).
std::string errorOf(const std::string& name, const std::string& text) {
    const std::string dir = writeCase(name, text);
    try {
        dem::Simulation sim;
        const deanDem::DemCase c = deanDem::readDemCase(dir, sim);
        deanDem::setupSimulation(c, sim);
    } catch (const dem::Error& e) {
        return e.what();
    }
    return "";
}

void expectMentions(const std::string& msg, std::initializer_list<const char*> parts) {
    EXPECT_FALSE(msg.empty()) << "expected an error";
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "message lacks '" << p << "': " << msg;
}

}  // namespace

TEST(DemCase, GoodCaseReadsBackExactly) {
    EXPECT_EQ(errorOf("good", goodCase), "");
    dem::Simulation sim;
    deanDem::readDemCase(writeCase("good2", goodCase), sim);
    // Values are the file's, bit for bit; the preset is seed Table 2.
    EXPECT_EQ(sim.materials[0].youngsModulus, 1e7);
    EXPECT_EQ(sim.materials[1].youngsModulus, 2.4e9);
    EXPECT_EQ(sim.dt, 2.5e-6);
    EXPECT_TRUE(sim.domain.periodic[1]);
    EXPECT_EQ(sim.particles.radius[0], 0.5e-3);  // via the $_d macro
    // 9 x 9 x 4 sites of spacing 1.1 mm in 10 x 10 x 5 mm (floor(L/s) per axis).
    EXPECT_EQ(sim.particles.nLocal(), 9 * 9 * 4);
}

TEST(DemCase, UnknownKeyNamesFileKeyAndAllowed) {
    const std::string m = errorOf("unknown", replaced(goodCase, "neighbourSearch { skin 1e-4; }",
                                                      "neighbourSearch { skin 1e-4; skinn 2; }"));
    expectMentions(m, {"demProperties", "neighbourSearch.skinn", "unknown key", "skin"});
}

TEST(DemCase, MissingYoungsModulus) {
    const std::string m = errorOf("noE", replaced(goodCase, "youngsModulus 1e7; ", ""));
    expectMentions(m, {"demProperties", "materials.grain.youngsModulus", "missing", "Pa"});
}

TEST(DemCase, NegativeRadius) {
    const std::string m = errorOf("negR", replaced(goodCase, "diameter $_d;", "diameter -1e-3;"));
    expectMentions(m, {"demProperties", "particles.grains.latticeCoeffs.diameter", "> 0"});
}

TEST(DemCase, PoissonRatioOutOfRange) {
    const std::string m = errorOf("nu", replaced(goodCase, "poissonRatio 0.3;", "poissonRatio 0.7;"));
    expectMentions(m, {"demProperties", "materials.grain.poissonRatio", "[0, 0.5]"});
}

TEST(DemCase, ParticlesOutsideDomain) {
    const std::string m =
        errorOf("outside", replaced(goodCase, "lo (0 0 0); hi (0.01 0.01 0.005); spacing", "lo (0 0 0); hi (0.02 0.01 0.005); spacing"));
    expectMentions(m, {"demProperties", "particles.grains", "outside the domain"});
}

TEST(DemCase, TimeStepAboveGuardPrintsNumbers) {
    const std::string m = errorOf("dt", replaced(goodCase, "deltaT 2.5e-6;", "deltaT 1e-5;"));
    expectMentions(m, {"demProperties", "time.deltaT", "Rayleigh time", "limit"});
}

TEST(DemCase, WrongChoiceListsValidNames) {
    const std::string m = errorOf("model", replaced(goodCase, "contactModel hertzMindlinTsuji;", "contactModel hooke;"));
    expectMentions(m, {"demProperties", "contactModel", "hertzMindlinTsuji", "linearSpringDashpot"});
}

TEST(DemCase, SyntaxErrorGivesLine) {
    const std::string m = errorOf("syntax", replaced(goodCase, "neighbourSearch { skin 1e-4; }", "neighbourSearch { skin 1e-4 "));
    expectMentions(m, {"demProperties"});
}

namespace {
// goodCase with a scaling section: d_R = 15 um, V_R = 0.3 m/s, g_R = 9.81, R_R = 10 mm,
// d_S = 1 mm (x 66.67), and the entries that take their values from it.
std::string scaledCase(const std::string& concentration) {
    std::string t = replaced(goodCase, "bodyForces { gravity (0 0 -9.81); centrifugal none; }",
                             "scaling { realCellDiameter 15e-6; realMeanVelocity 0.3; realGravity 9.81;\n"
                             "          realRadiusOfCurvature 0.01; simulatedDiameter 1e-3; }\n"
                             "bodyForces { gravity fromScaling; gravityDirection (0 0 -2); centrifugal uniform;\n"
                             "             uniformCoeffs { direction (1 0 0); magnitude fromScaling; } }");
    t = replaced(t, "    grain { density 1000; youngsModulus 1e7; poissonRatio 0.3; }",
                 "    grain { density 1000; youngsModulus 1e7; poissonRatio 0.3; }\n"
                 "    cell  { density 1050; youngsModulus 1e7; poissonRatio 0.3; }");
    t = replaced(t, "    grain-wall  { restitution 0.3; friction 0.5; }",
                 "    grain-wall  { restitution 0.3; friction 0.5; }\n"
                 "    cell-cell   { restitution 0.3; friction 0.5; }\n"
                 "    cell-grain  { restitution 0.3; friction 0.5; }\n"
                 "    cell-wall   { restitution 0.3; friction 0.5; }");
    return replaced(t, "velocity uniform; uniformCoeffs { value (0 0 0); }",
                    "cells { material cell; numberConcentration " + concentration + "; seed 4; }\n"
                    "        velocity uniform; uniformCoeffs { value (0 0 0); }");
}
}  // namespace

TEST(DemCase, ScalingGivesSeedEq34Values) {
    // Seed Eq. 3-4 by hand: g_S = 9.81 (15e-6/1e-3)^3 = 3.3109e-5 m/s^2; the centripetal
    // 0.3^2/0.01 = 9 m/s^2 scales alike: 9 (0.015)^3 = 3.0375e-5 m/s^2.
    dem::Simulation sim;
    deanDem::readDemCase(writeCase("scaled", scaledCase("0")), sim);
    EXPECT_NEAR(sim.body.acceleration.z(), -9.81 * std::pow(0.015, 3), 1e-18);
    EXPECT_EQ(sim.body.acceleration.x(), 0.0);
    EXPECT_NEAR(sim.body.centrifugal.magnitude, 9 * std::pow(0.015, 3), 1e-18);
}

TEST(DemCase, CellsAtNumberConcentration) {
    // One site (1.1 mm) is 1.1 mm x 15e-6/1e-3 = 16.5 um of the real channel, 4.492e-15 m^3:
    // at 6e7 cells/mL (6e13 /m^3) that is 0.2695 cells per site; 324 sites -> 87 cells.
    dem::Simulation sim;
    deanDem::readDemCase(writeCase("cells", scaledCase("6e7")), sim);
    const int cellMat = sim.materials.index("cell");
    int cells = 0;
    for (int i = 0; i < sim.particles.nLocal(); ++i)
        if (sim.particles.material[i] == cellMat) {
            ++cells;
            const double r = sim.particles.radius[i];
            EXPECT_NEAR(1 / sim.particles.invMass[i], 1050 * 4.0 / 3.0 * M_PI * r * r * r, 1e-15);
        }
    EXPECT_EQ(cells, static_cast<int>(std::lround(6e13 * std::pow(16.5e-6, 3) * 324)));
    EXPECT_EQ(cells, 87);
}

TEST(DemCase, ConcentrationAboveOnePerSiteIsRefused) {
    const std::string m = errorOf("cellsTooMany", scaledCase("1e9"));
    expectMentions(m, {"demProperties", "numberConcentration", "exceeds one cell per lattice site"});
}

TEST(DemCase, FromScalingWithoutScalingSection) {
    const std::string m = errorOf("noScaling", replaced(goodCase, "gravity (0 0 -9.81);", "gravity fromScaling; gravityDirection (0 0 -1);"));
    expectMentions(m, {"demProperties", "bodyForces.gravity", "scaling"});
}

TEST(DemCase, PerMaterialBins) {
    // output.bins.perMaterial yes: one bin series per material (the runner skips unused ones).
    const std::string t = replaced(goodCase, "output { writeInterval 1e-4; vtk no; }",
                                   "output { writeInterval 1e-4; vtk no; bins { axes (x z); n (4 3); perMaterial yes; } }");
    dem::Simulation sim;
    const deanDem::DemCase c = deanDem::readDemCase(writeCase("perMaterial", t), sim);
    EXPECT_TRUE(c.control.haveBins);
    EXPECT_EQ(c.control.bins.nA, 4);
    EXPECT_EQ(c.control.binMaterials, (std::vector<int>{0, 1}));
    const std::string bad = replaced(t, "perMaterial yes;", "perMaterial maybe;");
    expectMentions(errorOf("perMaterialBad", bad), {"demProperties", "output.bins.perMaterial", "yes/no"});
}

// ---- coupling { mode ...; } (issue 6; dem/fluid/CouplingMode.hpp) -----------------------------

namespace {
const char* analyticCoupling = R"(coupling
{
    mode analytic;
    analyticCoeffs
    {
        duct straight; centre (0.005 0 0.005); streamAxis y; widthAxis x;
        width 0.01; height 0.01; meanVelocity 0.01; fluidDensity 1000; viscosity 1e-3;
        drag schillerNaumann; inertialLift coefficientTable;
        coefficientTableCoeffs
        {
            position (0 0.6 1); fL (0 0 -1); reRange (1 100); sizeRatioRange (0.05 0.2);
            aspectRatioRange (1 2); source "test";
        }
    }
}
neighbourSearch)";
}  // namespace

TEST(DemCase, NoCouplingSectionIsPureDem) {
    dem::Simulation sim;
    const deanDem::DemCase c = deanDem::readDemCase(writeCase("pure", goodCase), sim);
    EXPECT_EQ(c.mode, dem::fluid::CouplingMode::pureDem);
}

TEST(DemCase, AnalyticCouplingReadsBack) {
    dem::Simulation sim;
    const deanDem::DemCase c =
        deanDem::readDemCase(writeCase("analytic", replaced(goodCase, "neighbourSearch", analyticCoupling)), sim);
    EXPECT_EQ(c.mode, dem::fluid::CouplingMode::analytic);
    EXPECT_EQ(c.analytic.flow.meanVelocity, 0.01);
    EXPECT_EQ(c.analytic.flow.radiusOfCurvature, 0.0);
    EXPECT_EQ(c.analytic.forces.drag, dem::fluid::DragModel::schillerNaumann);
    EXPECT_EQ(c.analytic.forces.lift.table.fL[2], -1.0);
    EXPECT_EQ(c.analytic.forces.lift.range.reMax, 100.0);
    EXPECT_EQ(c.analytic.forces.lift.range.source, "test");
    // The weight moves from the DEM's body force to the fluid step (with buoyancy).
    EXPECT_EQ(c.analytic.forces.gravity.z(), -9.81);
    EXPECT_EQ(sim.body.acceleration, dem::Vec3::Zero());
    EXPECT_FALSE(c.analytic.forces.wallCorrection);  // absent: none, the validated results' setting
    dem::Simulation sim2;
    const deanDem::DemCase w = deanDem::readDemCase(
        writeCase("analyticWall", replaced(replaced(goodCase, "neighbourSearch", analyticCoupling),
                                           "drag schillerNaumann;", "drag schillerNaumann; wallCorrection faxenBrenner;")),
        sim2);
    EXPECT_TRUE(w.analytic.forces.wallCorrection);
    bool said = false;
    for (const auto& line : w.summary) said |= line.find("wall correction faxenBrenner") != std::string::npos;
    EXPECT_TRUE(said) << "the start-up summary names the wall correction";
}

TEST(DemCase, UnknownCouplingModeListsValidOnes) {
    const std::string m = errorOf("mode", replaced(goodCase, "neighbourSearch", "coupling { mode threeWay; }\nneighbourSearch"));
    expectMentions(m, {"demProperties", "coupling.mode", "threeWay", "pureDem, analytic, oneWay, twoWay, fourWay"});
}

TEST(DemCase, AnalyticCouplingBadInput) {
    const std::string withA = replaced(goodCase, "neighbourSearch", analyticCoupling);
    expectMentions(errorOf("aVisc", replaced(withA, "viscosity 1e-3;", "viscosity -1;")),
                   {"demProperties", "coupling.analyticCoeffs.viscosity", "> 0"});
    expectMentions(errorOf("aDrag", replaced(withA, "drag schillerNaumann;", "drag stokes;")),
                   {"demProperties", "coupling.analyticCoeffs.drag", "schillerNaumann, diFelice, beetstra"});
    // A dense-suspension law in the dilute mode (void fraction 1) is refused, not silently diluted.
    expectMentions(errorOf("aDense", replaced(withA, "drag schillerNaumann;", "drag diFelice;")),
                   {"demProperties", "coupling.analyticCoeffs.drag", "diFelice", "allowed: schillerNaumann"});
    expectMentions(errorOf("aGrid", replaced(withA, "drag schillerNaumann;", "drag schillerNaumann; nHeight -5;")),
                   {"demProperties", "coupling.analyticCoeffs.nHeight", "0 (automatic) or >= 8"});
    expectMentions(errorOf("aWall", replaced(withA, "drag schillerNaumann;", "drag schillerNaumann; wallCorrection yes;")),
                   {"demProperties", "coupling.analyticCoeffs.wallCorrection", "'yes' is not allowed", "none, faxenBrenner"});
    expectMentions(errorOf("aLift", replaced(withA, "inertialLift coefficientTable;", "inertialLift asmolov;")),
                   {"demProperties", "coupling.analyticCoeffs.inertialLift", "none, coefficientTable"});
    expectMentions(errorOf("aTable", replaced(withA, "fL (0 0 -1);", "fL (0 -1);")),
                   {"demProperties", "coefficientTableCoeffs.fL", "as many values as position"});
    expectMentions(errorOf("aSource", replaced(withA, "source \"test\";", "")),
                   {"demProperties", "coefficientTableCoeffs.source", "missing"});
    expectMentions(errorOf("aCentrifugal", replaced(withA, "centrifugal none;",
                                                    "centrifugal uniform; uniformCoeffs { direction (1 0 0); magnitude 1; }")),
                   {"demProperties", "bodyForces.centrifugal", "must be none with coupling mode analytic"});
}

TEST(DemCase, LiftMapReadsBackAndChecksSize) {
    const std::string withA = replaced(goodCase, "neighbourSearch", analyticCoupling);
    const std::string map = replaced(
        replaced(withA, "inertialLift coefficientTable;", "inertialLift coefficientMap;"),
        "coefficientTableCoeffs",
        "coefficientMapCoeffs { positionS (0 1); positionT (0 0.5 1); fS (0 0 0 0.1 0.2 0.3); fT (0 1 2 3 4 5);"
        " reRange (1 100); sizeRatioRange (0.05 0.2); aspectRatioRange (1 2); source \"m\"; }\n coefficientTableCoeffs");
    dem::Simulation sim;
    const deanDem::DemCase c = deanDem::readDemCase(writeCase("liftMap", map), sim);
    EXPECT_EQ(c.analytic.forces.lift.model, dem::fluid::InertialLiftModel::coefficientMap);
    EXPECT_EQ(c.analytic.forces.lift.map(1, 0.5).first, 0.2);
    EXPECT_EQ(c.analytic.forces.lift.map(0, 1).second, 2.0);
    expectMentions(errorOf("liftMapSize", replaced(map, "fT (0 1 2 3 4 5);", "fT (0 1 2);")),
                   {"demProperties", "coupling.analyticCoeffs.coefficientMapCoeffs", "2 x 3 = 6 values"});
    // The two named assumptions of item 9 (docs/lift-dns.md): off unless given, read back when given,
    // and an unknown word refused with the allowed ones.
    EXPECT_FALSE(c.analytic.forces.lift.map.holdOutside);
    EXPECT_EQ(c.analytic.forces.lift.sizeRatioExtension, dem::fluid::SizeRatioExtension::none);
    const std::string named = replaced(map, "source \"m\";", "source \"m\"; outsideMap holdEdge; sizeRatioExtension a4Scaling;");
    dem::Simulation sim2;
    const deanDem::DemCase c2 = deanDem::readDemCase(writeCase("liftMapNamed", named), sim2);
    EXPECT_TRUE(c2.analytic.forces.lift.map.holdOutside);
    EXPECT_EQ(c2.analytic.forces.lift.sizeRatioExtension, dem::fluid::SizeRatioExtension::a4Scaling);
    expectMentions(errorOf("liftMapOutside", replaced(map, "source \"m\";", "source \"m\"; outsideMap extrapolate;")),
                   {"demProperties", "coefficientMapCoeffs.outsideMap", "holdEdge"});
    expectMentions(errorOf("liftMapExt", replaced(map, "source \"m\";", "source \"m\"; sizeRatioExtension linear;")),
                   {"demProperties", "coefficientMapCoeffs.sizeRatioExtension", "a4Scaling"});
}

TEST(DemCase, AnalyticDuctNeedsAPeriodicDomain) {
    const std::string withA = replaced(goodCase, "neighbourSearch", analyticCoupling);
    expectMentions(errorOf("aPeriodic", replaced(withA, "periodic (y);", "")),
                   {"demProperties", "coupling.analyticCoeffs.streamAxis", "periodic along the stream axis"});
    expectMentions(errorOf("aCurved", replaced(withA, "duct straight; centre (0.005 0 0.005); streamAxis y; widthAxis x;",
                                               "duct curved; centre (0 0 0.005); radiusOfCurvature 0.1;")),
                   {"demProperties", "coupling.analyticCoeffs.duct", "needs a rotational domain"});
}

TEST(DemCase, DecompositionSectionReadsBackAndChecks) {
    const std::string good = replaced(goodCase, "neighbourSearch { skin 1e-4; }",
                                      "neighbourSearch { skin 1e-4; }\n"
                                      "decomposition { slabAxis z; balance costWeighted;"
                                      " costWeightedCoeffs { interval 250; threshold 1.1; } }");
    dem::Simulation sim;
    const deanDem::DemCase c = deanDem::readDemCase(writeCase("decomp", good), sim);
    EXPECT_EQ(c.control.slabAxis, 2);
    EXPECT_EQ(c.control.balance.interval, 250);
    EXPECT_EQ(c.control.balance.threshold, 1.1);
    expectMentions(errorOf("decompAxis", replaced(good, "slabAxis z;", "slabAxis r;")),
                   {"demProperties", "decomposition.slabAxis", "auto", "x"});
    expectMentions(errorOf("decompBal", replaced(good, "balance costWeighted;", "balance rcb;")),
                   {"demProperties", "decomposition.balance", "none", "costWeighted"});
    expectMentions(errorOf("decompThr", replaced(good, "threshold 1.1;", "threshold 0.9;")),
                   {"demProperties", "decomposition.costWeightedCoeffs.threshold", ">= 1"});
    expectMentions(errorOf("decompInt", replaced(good, "interval 250;", "interval 0;")),
                   {"demProperties", "decomposition.costWeightedCoeffs.interval", ">= 1"});
    // Without the section: the longest axis, equal-width slabs.
    dem::Simulation sim2;
    const deanDem::DemCase d = deanDem::readDemCase(writeCase("decompNone", goodCase), sim2);
    EXPECT_EQ(d.control.slabAxis, -1);
    EXPECT_EQ(d.control.balance.interval, 0);
}
