#!/usr/bin/env python3
"""Effective viscosity of a suspension in a Couette cell (flow-validation.md item 14) with the
coupled solver deanFoam, two-way, and the suspension viscosity closure of ParticleCoupling.H.

The scene: a plane Couette cell, walls at y = 0 (at rest) and y = H (moving at U_w in x),
cyclic in x and z, 8 x 16 x 8 cells of edge d = 1 mm (H = 16 d), neutrally buoyant spheres
(rho_p = rho_f = 1000 kg/m^3, no gravity) placed by random sequential addition in d < y < H - d
at phi H/(H - 2 d), so that phi is the mean over the gap; the fluid started from the linear
profile, nu = 1e-3 m^2/s, U_w = 1e-3 m/s (shear rate 0.0625 1/s, particle Reynolds number
gamma d^2 / nu = 6e-5), kernel b = 4 d, 200 steps of 5e-3 s (10 viscous times H^2/nu of the
fluid alone, more with the closure). Measured: the wall shear stress, the solver's own wall flux
nu_w (U_w - U_P)/(dy/2) averaged over both walls (nu_w the viscosity at the wall face: alpha nu
without the closure, nu mu_r(1 - alpha) with it; alpha zero-gradient at the walls), divided by
nu U_w / H.

Choices found necessary (docs/coupling.md):
- two-way: the spheres pass through each other (no contacts), which the closure check does not
  need. Four-way at phi = 0.3 the particle phase drifted (mean v_z up to 20 % of U_w after 1 s,
  the wall stress 35 % below the run's own layered value): not understood, left open.
- the centres keep 1.5 d from the walls: the DEM's plane walls are at rest, and spheres touching
  the top wall (which moves in the fluid only) rubbed against it; packed up to the walls, four-way
  at phi = 0.3, the mean particle velocity drifted by 40 % of U_w/2 over 1 s and the run failed.
- ddtAlpha off: spheres carried across cell faces move their deposited volume by a cell in one
  step, and d(alpha)/dt then kicks the fluid (the instability of hinderedSettling.py at b = 2 d;
  with ddtAlpha on, four-way at phi = 0.3, the mean v_y oscillated at +-U_w from about step 100).

What a point-particle CFD-DEM can say here (docs/coupling.md): particles that follow the shear
flow feel no drag and exert none, so without a closure the fluid-phase stress alpha mu gives a
suspension *thinner* than the fluid, mu_eff/mu = 1 - phi near enough (printed: the known
shortfall against Einstein's 1 + 2.5 phi, which comes from the particles' stresslet, Batchelor
1970, JFM 41:545, not resolved here). With `suspensionViscosity kriegerDougherty` the mixture
viscosity mu (1 - phi/phi_m)^(-[eta] phi_m) is put on the kernel-smoothed local phi: matching
Krieger & Dougherty (1959) with it checks the chain particles -> phi field -> viscosity ->
stress, not the physics.

With `stresslet on` each particle deposits, kernel-smoothed, 7 mu V_p E (its stresslet (20/3) pi
mu a^3 E plus the 2 mu E V_p that alpha mu misses over its volume; dem/fluid/SuspensionViscosity.hpp),
which gives a uniform suspension Einstein's 1 + 2.5 phi: the physically grounded dilute model.

Asserted (PASS/FAIL), stresslet on, phi <= 0.02: the increment (mu_eff/mu - 1) within 15 % of
Einstein's 2.5 phi (the reference's tolerance taken on the increment, the part the particles
make) and mu_eff/mu within 2 % of the run's layered value (layers of 1 + 2.5 phi_layer).
At larger phi the stresslet runs are reported (the known shortfall against Krieger-Dougherty).

Asserted (PASS/FAIL), closure on, phi_m = 0.64, [eta] = 2.5:
- mu_eff/mu within 15 % of Krieger-Dougherty at the cell's mean phi (the reference's tolerance,
  flow-validation.md 14), at each phi asked for (0.1-0.3);
- mu_eff/mu within 2 % of the layered value from the run's own alpha field,
  1 / <1 / <mu_r>_xz>_y (stress uniform across the gap of a steady Couette flow; layers
  in series): that checks the stress discretisation; the 2 % allows for the x-z variation of
  mu_r inside a layer (the layered formula averages it arithmetically).
Reported: the same cell without the closure (mu_eff/mu against 1 - phi and Einstein).

Usage: suspensionViscosity.py WORKDIR [--phis 0.1,0.3] [--steps 200] [--no-closure-phis 0.02,0.1]
                               [--stresslet-phis 0.02[,0.1,0.3]]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import steadycase  # noqa: E402
from steadycase import header  # noqa: E402
from hinderedSettling import read_internal  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
D = 1e-3
RHO, NU = 1000.0, 1e-3
NX, NY, NZ = 8, 16, 8
LX, H, LZ = NX * D, NY * D, NZ * D
UW = 1e-3
DT_FLUID, DT_DEM = 5e-3, 5e-5
PHI_M, ETA = 0.64, 2.5        # Krieger & Dougherty (1959) for spheres (flow-validation.md 14)
TOL_KD = 0.15                 # flow-validation.md 14
TOL_LAYER = 0.02              # against the run's own layered value (docstring)


def kd(phi):
    return (1 - phi / PHI_M) ** (-ETA * PHI_M)


def write_case(d, phi, closure, steps, seed):
    """closure: "kd" (Krieger-Dougherty), "stresslet" or "none"."""
    cyc = lambda a, b: "    %s { type cyclic; neighbourPatch %s; faces (%%s); }\n" % (a, b)
    block_mesh = (header("dictionary", "blockMeshDict") + """
scale 1;
vertices ((0 0 0) (%(X)r 0 0) (%(X)r %(Y)r 0) (0 %(Y)r 0) (0 0 %(Z)r) (%(X)r 0 %(Z)r) (%(X)r %(Y)r %(Z)r) (0 %(Y)r %(Z)r));
blocks (hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d %(nz)d) simpleGrading (1 1 1));
boundary
(
    bottom { type wall; faces ((0 1 5 4)); }
    top { type wall; faces ((3 7 6 2)); }
""" % {"X": LX, "Y": H, "Z": LZ, "nx": NX, "ny": NY, "nz": NZ} + (cyc("xlo", "xhi") % "(0 4 7 3)")
      + (cyc("xhi", "xlo") % "(1 2 6 5)") + (cyc("zlo", "zhi") % "(0 3 2 1)") + (cyc("zhi", "zlo") % "(4 5 6 7)")
      + ");\n")
    w = steadycase.transient_case(d, block_mesh, steps * DT_FLUID, DT_FLUID, steps, NU,
                                  "type none; Ubar %r;" % UW, 1e-13, 1e-15)
    closure_text = {"kd": "suspensionViscosity kriegerDougherty; kriegerDoughertyCoeffs { phiMax %r; intrinsicViscosity %r; }"
                          % (PHI_M, ETA),
                    "stresslet": "suspensionViscosity none; stresslet on;",
                    "none": "suspensionViscosity none;"}[closure]
    w("constant/demProperties", header("dictionary", "demProperties") + """
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce noTension; tangentialDamping seed; }
materials { grain { density %(rho)r; youngsModulus 1e5; poissonRatio 0.3; } wall { preset wall; } }
interactions { grain-grain { restitution 0.5; friction 0.3; } grain-wall { restitution 0.5; friction 0.3; } }
domain { lo (0 0 0); hi (%(X)r %(Y)r %(Z)r); periodic (x z); }
walls
{
    bottom { type plane; point (0 0 0); normal (0 1 0); material wall; }
    top { type plane; point (0 %(Y)r 0); normal (0 -1 0); material wall; }
}
bodyForces { gravity (0 0 0); centrifugal none; }
particles
{
    suspension
    {
        type randomPacking; material grain;
        randomPackingCoeffs
        {
            lo (0 %(d)r 0); hi (%(X)r %(Y1)r %(Z)r); volumeFraction %(phiIn)r;
            sizeDistribution monodisperse; diameter %(d)r; seed %(seed)d;
        }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
neighbourSearch { skin 1e-4; }
time { deltaT %(dt)r; endTime 1; timeStepGuard { fraction 0.2; referenceVelocity 0.01; } }
output { writeInterval 1; vtk no; }
coupling
{
    mode twoWay;
    twoWayCoeffs
    {
        fluidDensity %(rho)r; drag diFelice; saffmanMei off;
        volumeAveragedModel A; ddtAlpha off; semiImplicit on; interpolation cell;
        kernel diffusion; diffusionCoeffs { bandwidth %(b)r; }
        %(closure)s
    }
}
""" % {"X": LX, "Y": H, "Z": LZ, "rho": RHO, "phiIn": phi * H / (H - 2 * D), "d": D, "Y1": H - D, "seed": seed,
       "dt": DT_DEM, "b": 4 * D,
       "closure": closure_text})
    # The linear Couette profile at the cell centres (cells ordered x fastest, then y, then z).
    ucells = []
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                ucells.append("(%r 0 0)" % (UW * (j + 0.5) / NY))
    w("0/U", header("volVectorField", "U") + "dimensions [0 1 -1 0 0 0 0];\n"
      "internalField nonuniform List<vector> %d\n(\n%s\n);\n" % (len(ucells), "\n".join(ucells)) +
      "boundaryField\n{\n    bottom { type fixedValue; value uniform (0 0 0); }\n"
      "    top { type fixedValue; value uniform (%r 0 0); }\n    \"(x|z).*\" { type cyclic; }\n}\n" % UW)
    w("0/p", header("volScalarField", "p") + "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
      "boundaryField\n{\n    \"(bottom|top)\" { type zeroGradient; }\n    \"(x|z).*\" { type cyclic; }\n}\n")


def run_one(work, phi, closure, steps, seed, exe, env):
    d = os.path.join(work, "%s_phi%g" % (closure, phi))
    if os.path.exists(d):
        shutil.rmtree(d)
    write_case(d, phi, closure, steps, seed)
    for cmd, log in (["blockMesh"], "log.blockMesh"), ([exe], "log.deanFoam"):
        with open(os.path.join(d, log), "w") as f:
            if subprocess.run(cmd, cwd=d, stdout=f, stderr=subprocess.STDOUT, env=env).returncode != 0:
                sys.stdout.write(open(os.path.join(d, log)).read()[-2000:])
                sys.exit("%s failed in %s" % (cmd[0], d))
    log = open(os.path.join(d, "log.deanFoam")).read()
    n_part = int(re.search(r"coupling twoWay, (\d+) particles", log).group(1))
    vp = float(re.search(r"sum V_p = (\S+) m\^3", log).group(1))
    phi_act = vp / (LX * H * LZ)
    t = "%g" % (steps * DT_FLUID)
    U = read_internal(os.path.join(d, t, "U"), True)
    a = read_internal(os.path.join(d, t, "alpha"), False)
    idx = lambda i, j, k: i + NX * (j + NY * k)
    mu_r = (lambda al: kd(1 - al)) if closure == "kd" else (lambda al: al)   # nu_w / nu at a wall face
    # stresslet: the particle stress's xy component at the wall (zero-gradient: the cell's), kinematic
    sig = read_internal(os.path.join(d, t, "particleStress"), True) if closure == "stresslet" else None
    sxy = (lambda c: sig[c][1] / NU) if sig else (lambda c: 0.0)
    dy = H / NY
    taus = []
    for k in range(NZ):
        for i in range(NX):
            c0, c1 = idx(i, 0, k), idx(i, NY - 1, k)
            taus.append(mu_r(a[c0]) * U[c0][0] / (dy / 2) + sxy(c0))            # bottom wall
            taus.append(mu_r(a[c1]) * (UW - U[c1][0]) / (dy / 2) + sxy(c1))     # top wall
    ratio = sum(taus) / len(taus) / (UW / H)
    # Layers in series: the stress is uniform across the gap, so the gap's viscosity is the
    # harmonic mean over y of the layers' (x-z averaged) viscosities (with the stresslet, a
    # layer's is alpha + 3.5 (1 - alpha) = 1 + 2.5 phi: the deposited 7 mu V_p E).
    if closure == "stresslet":
        mu_r = lambda al: 1 + 2.5 * (1 - al)
    layers = [sum(mu_r(a[idx(i, j, k)]) for i in range(NX) for k in range(NZ)) / (NX * NZ) for j in range(NY)]
    layered = 1 / (sum(1 / m for m in layers) / NY)
    return dict(n=n_part, phi=phi_act, ratio=ratio, layered=layered, wall_phi=1 - sum(a[idx(i, 0, k)] for i in range(NX)
                                                                                        for k in range(NZ)) / (NX * NZ))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("work")
    ap.add_argument("--phis", default="0.1,0.3")
    ap.add_argument("--no-closure-phis", default="0.02,0.1")
    ap.add_argument("--stresslet-phis", default="0.02",
                    help="stresslet runs; asserted at phi <= 0.02 (Einstein), reported above")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    exe = os.path.abspath(os.environ.get("DEANFOAM") or os.path.join(REPO, os.environ.get("DEANDEM_BUILD_DIR", "build"),
                                                                     "coupling", "deanFoam"))
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    os.makedirs(a.work, exist_ok=True)
    ok = True
    print("suspension viscosity: Couette cell H = %d d, cells of d, U_w = %g m/s, kernel b = 4 d" % (NY, UW))
    for phi in (float(p) for p in a.stresslet_phis.split(",") if p):
        r = run_one(a.work, phi, "stresslet", a.steps, a.seed, exe, env)
        inc, inc_l = (r["ratio"] - 1) / (2.5 * r["phi"]), (r["layered"] - 1) / (2.5 * r["phi"])
        rel = inc - 1
        rel_l = r["ratio"] / r["layered"] - 1
        gate = r["phi"] <= 0.021
        good, good_l = abs(rel) <= TOL_KD, abs(rel_l) <= TOL_LAYER
        if gate:
            ok = ok and good and good_l
        print("  stresslet, phi = %.4f (%d spheres): mu_eff/mu = %.4f; Einstein %.4f: increment %.3f of 2.5 phi (%s);"
              " layered from the run's alpha %.4f (%+.2f %%, %s); Krieger-Dougherty %.4f"
              % (r["phi"], r["n"], r["ratio"], 1 + 2.5 * r["phi"], inc,
                 ("PASS" if good else "FAIL") + " within 15 %" if gate else "reported",
                 r["layered"], 100 * rel_l, ("PASS" if good_l else "FAIL") + " within 2 %" if gate else "reported",
                 kd(r["phi"])))
    for phi in (float(p) for p in a.phis.split(",") if p):
        r = run_one(a.work, phi, "kd", a.steps, a.seed, exe, env)
        ref = kd(r["phi"])
        rel, rel_l = r["ratio"] / ref - 1, r["ratio"] / r["layered"] - 1
        good, good_l = abs(rel) <= TOL_KD, abs(rel_l) <= TOL_LAYER
        ok = ok and good and good_l
        print("  kriegerDougherty closure, phi = %.4f (%d spheres, wall-layer phi %.3f): mu_eff/mu = %.4f;"
              " Krieger-Dougherty %.4f (%+.1f %%, %s within 15 %%); layered from the run's alpha %.4f (%+.2f %%, %s"
              " within 2 %%)" % (r["phi"], r["n"], r["wall_phi"], r["ratio"], ref, 100 * rel, "PASS" if good else "FAIL",
                                 r["layered"], 100 * rel_l, "PASS" if good_l else "FAIL"))
    for phi in (float(p) for p in a.no_closure_phis.split(",") if p):
        r = run_one(a.work, phi, "none", a.steps, a.seed, exe, env)
        print("  no closure, phi = %.4f (%d spheres): mu_eff/mu = %.4f; 1 - phi %.4f, Einstein %.4f,"
              " Krieger-Dougherty %.4f (reported: point particles carry no stresslet)"
              % (r["phi"], r["n"], r["ratio"], 1 - r["phi"], 1 + 2.5 * r["phi"], kd(r["phi"])))
    print("suspension viscosity: " + ("PASS" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
