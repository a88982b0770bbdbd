#!/usr/bin/env python3
"""The inertial lift in deanFoam's coupled modes against the analytic mode, in item 9's section.

The coupled modes (oneWay, twoWay, fourWay) take the lift data of the analytic mode
(dem/fluid/InertialLift.hpp, SectionLift): the same map, at the particle's (s, t) in the section
of the case's curvedDuct walls, with U_m the Poiseuille maximum of the driving force's bulk
velocity. Here both modes track the same 7.32 um beads in the same flow: the 100 x 50 um
section of flow-validation item 9 at R = 3 mm, Re = 4.4588 (De = 0.47), with the aspect-ratio-2
map rect2Re6.66_aH0.146_H32 (Re_c 6.66):

  - deanFoam solves the steady flow (80 x 40 x 4 cells over 1 degree, as coupling.deanFieldBhagat
    in the section), then runs coupling mode oneWay in it (the fluid frozen, cellPoint sampling,
    viscousForce on): 36 beads on a lattice across the section, 0.4 s (fluid dt 1e-3 s, DEM dt
    1e-4 s);
  - deanDemRun runs coupling mode analytic (Poiseuille + first-order Dean field) with the same
    beads, dt 1e-4 s, for the same time, with the lift and without it.

Asserted: the beads' cross-section displacements (s, t) of the two modes agree within 5 % of
the largest analytic displacement, bead by bead. The 5 %: the two fields differ by the first-order
Dean field's dropped O(h/R) = 1.7 % terms (coupling.deanFieldBhagat: mean |u_sec| 0.86 % apart,
locally a few per cent) and deanFoam's mesh and sampling error; the two force models are the same
(the analytic mode's undisturbed-flow force m_f Du/Dt is the coupled mode's -V grad p plus
viscousForce's V mu lap u, Maxey & Riley 1983). Measured 2026-12-22: 1.76 % (0.60 um of 34 um);
with viscousForce off 10.3 % (the Dean flow's driving imbalance grad p - rho w^2/r acts on the
beads: docs/coupling.md), with one cell along the flow (52 um, cellPoint across a 1-degree turn)
7.4 %, and with the Cartesian sub-step of before 2026-12-22 the beads left the map's range within
0.012 s (the U^2 dt / 2r outward drift, DragIntegrator.hpp). The lift's own share must be larger
than the tolerance for the test to say anything: the analytic run without the lift must end more
than 4 x 5 % of that displacement away from the one with it (asserted too), so a coupled lift that
is missing, of the wrong sign or of the wrong size fails. Printed, not asserted: the coupled run
without the lift, and the difference of the lift's shares (map - none) of the two modes.

The walls' hindered mobility (`wallCorrection faxenBrenner`, dem/fluid/WallMobility.hpp), which
deanFoam takes in oneWay only, is checked the same way: both modes run once more with it, and the
correction's share of the displacements (with - without) must agree between them within the same
5 % of the largest displacement, while in the analytic mode it must exceed twice that (so a
coupled mode that ignored the key would fail). Measured 2026-12-22: shares agree to 1.6 % (0.55 um);
the share is 12.8 % (4.35 um); oneWay with the correction against the analytic mode with it 1.74 %.

Usage: liftCoupled.py DEANDEMRUN MAP_BLOCK WORKDIR
"""
import glob
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "scripts", "flow"))
sys.path.insert(0, HERE)
import curved  # noqa: E402
import foamflow as ff  # noqa: E402

R, W, H = 3e-3, 100e-6, 50e-6
RE, NU = 4.4588, 1e-6
UBAR = RE * NU / (2 * W * H / (W + H))
END = 0.4
TOL = 0.05
CONTROL_FACTOR = 4

# 6 x 3 x 2 beads: s = -37.5 .. 37.5 um, t = -15, 0, 15 um, inside the map (|s|/(W/2) <= 0.75 <
# 0.875, |t|/(H/2) <= 0.6 < 0.75), two rows along the flow near theta = 0 of the 1-degree sector
# (y = 10 .. 40 um of its 52 um of arc); no jitter: the same positions in both runs.
PARTICLES = """
particles
{
    beads
    {
        type lattice; material bead;
        latticeCoeffs { lo (%(lo)g 10e-6 %(tlo)g); hi (%(hi)g 40e-6 %(thi)g); spacing 15e-6; diameter 7.32e-6;
                        jitter 0; seed 1; }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
""" % dict(lo=R - 45e-6, hi=R + 45e-6, tlo=H / 2 - 22.5e-6, thi=H / 2 + 22.5e-6)

COMMON = """FoamFile { version 2.0; format ascii; class dictionary; object demProperties; }
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce tensionAllowed; tangentialDamping seed; }
materials { bead { density 1050; youngsModulus 1e7; poissonRatio 0.3; } wall { preset wall; } }
interactions { bead-bead { restitution 0.5; friction 0.3; } bead-wall { restitution 0.5; friction 0.3; } }
domain { lo (%(ri)g 0 0); hi (%(ro)g 6e-5 %(h)g); rotational { sectorAngle 1; axisPoint (0 0 0); } }
bodyForces { gravity (0 0 -9.81); centrifugal none; }
neighbourSearch { skin 1e-7; }
time { deltaT 1e-4; endTime %(end)g; timeStepGuard { fraction 0.2; referenceVelocity 0; } }
output { writeInterval %(end)g; vtk no; progressInterval 100000; }
""" % dict(ri=R - W / 2, ro=R + W / 2, h=H, end=END)


def lift_block(block, name):
    text = "".join(l for l in open(block) if not l.startswith("//"))
    if name == "none":
        return "        inertialLift none;\n"
    return text


def section_positions(case, which):
    """id -> (s, t) at the first or the last write of postProcessing/section (both runners write
    it, the release included)."""
    files = glob.glob(os.path.join(case, "postProcessing", "section", "*.csv"))
    if not files:
        sys.exit("liftCoupled: no postProcessing/section in %s" % case)
    times = {f: float(open(f).readline().split()[2]) for f in files}
    f = (max if which == "last" else min)(files, key=lambda f: times[f])
    out = {}
    for line in open(f).readlines()[2:]:
        v = line.split(",")
        out[int(v[0])] = (float(v[2]), float(v[3]))
    return out


def displacements(case):
    start, end = section_positions(case, "first"), section_positions(case, "last")
    return start, {i: (end[i][0] - start[i][0], end[i][1] - start[i][1]) for i in end}


def analytic(run, work, block, lift, wall=False):
    case = os.path.join(work, "analytic-" + lift + ("-wall" if wall else ""))
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(os.path.join(case, "constant"))
    with open(os.path.join(case, "constant", "demProperties"), "w") as f:
        f.write(COMMON + PARTICLES)
        f.write("""coupling
{
    mode analytic;
    analyticCoeffs
    {
        duct curved; centre (0 0 %g); radiusOfCurvature %g;
        width %g; height %g; meanVelocity %.8g; fluidDensity 1000; viscosity 1e-3;
        drag schillerNaumann; undisturbedFlowForce yes; buoyancy yes; saffmanMei no; wallCorrection %s;
%s    }
}
""" % (H / 2, R, W, H, UBAR, "faxenBrenner" if wall else "none", lift_block(block, lift)))
    r = subprocess.run([run, "-case", case], capture_output=True, text=True)
    open(os.path.join(case, "log"), "w").write(r.stdout + r.stderr)
    if r.returncode != 0:
        sys.exit("liftCoupled: deanDemRun failed in %s:\n%s" % (case, (r.stdout + r.stderr)[-2000:]))
    return displacements(case)


def steady_fluid(work):
    fluid = os.path.join(work, "fluid")
    # foamCases/curvedDuct's steady solve on coupledDuct's mesh, whose sector is theta in
    # [0, sectorAngle] as the DEM's rotational domain (curvedDuct's is centred on theta = 0)
    curved.run_sector(os.path.join(REPO, "foamCases", "curvedDuct"), fluid,
                      dict(width=W, height=H, R=R, nu=NU, Re=RE, nWidth=80, nHeight=40, nTheta=4, sectorAngle=1),
                      files={"system/blockMeshDict": os.path.join(REPO, "foamCases", "coupledDuct", "system",
                                                                  "blockMeshDict")})
    return fluid


def coupled(work, fluid, block, lift, wall=False):
    case = os.path.join(work, "oneWay-" + lift + ("-wall" if wall else ""))
    shutil.rmtree(case, ignore_errors=True)
    for d in ("constant", "system"):
        shutil.copytree(os.path.join(fluid, d), os.path.join(case, d))
    # U, p and the driving force's G (the mean pressure gradient the particles feel with grad p)
    curved.copy_developed(fluid, case)
    # the frozen steady field, now in physical time: oneWay does not solve the fluid
    props = os.path.join(case, "constant", "deanFoamProperties")
    text = re.sub(r"steadyTolerance\s+[^;]+;", "steadyTolerance 0;", open(props).read())
    open(props, "w").write(text)
    ctrl = os.path.join(case, "system", "controlDict")
    text = open(ctrl).read()
    for key, val in (("startFrom", "startTime"), ("endTime", "%g" % END), ("deltaT", "1e-3"),
                     ("writeControl", "runTime"), ("writeInterval", "%g" % END)):
        text = re.sub(r"\n%s\s+[^;]+;" % key, "\n%s %s;" % (key, val), text)
    open(ctrl, "w").write(text)
    with open(os.path.join(case, "constant", "demProperties"), "w") as f:
        f.write(COMMON + PARTICLES)
        f.write("""walls { duct { type curvedDuct; centre (0 0 0); innerRadius %g; outerRadius %g; zBottom 0; zTop %g;
                 material wall; } }
coupling
{
    mode oneWay;
    oneWayCoeffs
    {
        fluidDensity 1000; drag schillerNaumann; saffmanMei off; volumeAveragedModel A; ddtAlpha off;
        semiImplicit on; interpolation cellPoint; viscousForce on; wallCorrection %s;
        // the beads are larger than the 1.25 x 1.25 x 52 um cells: their volume is smoothed (the
        // fluid fraction enters no force here: oneWay, Schiller-Naumann does not take it)
        kernel diffusion; diffusionCoeffs { bandwidth 6e-6; }
%s    }
}
""" % (R - W / 2, R + W / 2, H, "faxenBrenner" if wall else "none", lift_block(block, lift)))
    env = dict(ff.FOAM_ENV)
    env.pop("FOAM_ABORT", None)
    with open(os.path.join(case, "log.deanFoam"), "w") as log:
        r = subprocess.run([curved.deanfoam_exe()], cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit("liftCoupled: deanFoam oneWay failed (%s/log.deanFoam):\n%s"
                 % (case, open(os.path.join(case, "log.deanFoam")).read()[-2000:]))
    for line in open(os.path.join(case, "log.deanFoam")):
        if line.startswith("deanFoam: inertial lift"):
            print(line.rstrip())
    return displacements(case)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    run, block, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    start, a = analytic(run, work, block, "map")
    _, a0 = analytic(run, work, block, "none")
    fluid = steady_fluid(work)
    cstart, c = coupled(work, fluid, block, "map")
    _, c0 = coupled(work, fluid, block, "none")
    _, aw = analytic(run, work, block, "map", wall=True)
    _, cw = coupled(work, fluid, block, "map", wall=True)
    errw = max(math.hypot(cw[i][0] - aw[i][0], cw[i][1] - aw[i][1]) for i in a)
    wall_share = max(math.hypot(aw[i][0] - a[i][0], aw[i][1] - a[i][1]) for i in a)
    dw = max(math.hypot((cw[i][0] - c[i][0]) - (aw[i][0] - a[i][0]), (cw[i][1] - c[i][1]) - (aw[i][1] - a[i][1]))
             for i in a)
    print("wallCorrection: oneWay - analytic at most %.3f um; the correction's share %.3f um (analytic), the two"
          " modes' shares differ by at most %.3f um" % (1e6 * errw, 1e6 * wall_share, 1e6 * dw))
    # the same release in both (the lattice has no jitter): 1e-12 m, the round-off of the
    # positions' printing (9 digits of ~3e-3 m is 3e-12 of the radius, far less of s and t)
    release = max(math.hypot(cstart[i][0] - start[i][0], cstart[i][1] - start[i][1]) for i in start)
    if sorted(cstart) != sorted(start) or release > 1e-12:
        sys.exit("liftCoupled: the two modes release the beads at different points (%.3g m): FAIL" % release)
    if sorted(a) != sorted(c) or sorted(a) != sorted(a0) or not a:
        sys.exit("liftCoupled: the runs hold different beads (%d, %d, %d)" % (len(a), len(c), len(a0)))
    scale = max(math.hypot(*a[i]) for i in a)
    err = max(math.hypot(c[i][0] - a[i][0], c[i][1] - a[i][1]) for i in a)
    lift_share = max(math.hypot(a[i][0] - a0[i][0], a[i][1] - a0[i][1]) for i in a)
    for i in sorted(a):
        print("bead %2d: analytic (ds, dt) = (%+7.3f, %+7.3f) um, oneWay (%+7.3f, %+7.3f) um; no lift: analytic"
              " (%+7.3f, %+7.3f), oneWay (%+7.3f, %+7.3f) um"
              % (i, 1e6 * a[i][0], 1e6 * a[i][1], 1e6 * c[i][0], 1e6 * c[i][1], 1e6 * a0[i][0], 1e6 * a0[i][1],
                 1e6 * c0[i][0], 1e6 * c0[i][1]))
    err0 = max(math.hypot(c0[i][0] - a0[i][0], c0[i][1] - a0[i][1]) for i in a)
    dl = max(math.hypot((c[i][0] - c0[i][0]) - (a[i][0] - a0[i][0]), (c[i][1] - c0[i][1]) - (a[i][1] - a0[i][1]))
             for i in a)
    print("no lift: oneWay - analytic at most %.3f um; the lift's share (map - none) differs by at most %.3f um"
          % (1e6 * err0, 1e6 * dl))
    # the wall correction (oneWay's wallCorrection against the analytic mode's): its share must be
    # the same in both within the tolerance, and large enough that a coupled mode without it fails
    okw = dw <= TOL * scale and wall_share > 2 * TOL * scale
    print("wallCorrection: the two modes' shares differ by %.2f %% of the largest displacement (tolerance %g %%);"
          " the share is %.1f %% (must exceed %g %%): %s"
          % (100 * dw / scale, 100 * TOL, 100 * wall_share / scale, 200 * TOL, "PASS" if okw else "FAIL"))
    ok = err <= TOL * scale and lift_share > CONTROL_FACTOR * TOL * scale and okw
    print("coupled lift: %d beads over %g s; largest displacement %.3f um; oneWay - analytic at most %.3f um (%.2f %%,"
          " tolerance %g %%); the lift's share %.3f um (%.1f %%, must exceed %g %%): %s"
          % (len(a), END, 1e6 * scale, 1e6 * err, 100 * err / scale, 100 * TOL, 1e6 * lift_share,
             100 * lift_share / scale, 100 * CONTROL_FACTOR * TOL, "PASS" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
