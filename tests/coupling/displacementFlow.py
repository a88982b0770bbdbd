#!/usr/bin/env python3
"""The return flow of a settling suspension in a closed box: what d(alpha)/dt is for.

In a vessel closed at the bottom and the top, the suspension's total volume flux through every
horizontal plane is zero (incompressible phases; the frame of Richardson & Zaki 1954 and
Batchelor 1972): (1 - phi) u_f = -phi v_p, plane by plane. Integrated over the box,

    sum_cells alpha U_z V = - sum_particles V_p v_z        (R = -lhs/rhs = 1).

The fluid gets this from continuity, d(alpha)/dt + div(alpha U) = 0: without d(alpha)/dt
(ddtAlpha off) div(alpha U) = 0 with walls gives no plane flux, R = 0, i.e. the fluid does not
make room for the particles. ddtAlpha on has it only through the deposits' change, which
happens when a particle's cell changes: a kick in the step it crosses a face, nothing in the
others. solidFlux has it from the particles' own continuity (d(alpha)/dt = div J, J the smoothed
sum V_p v_p, no flux through walls), every step. Here: a box of 8 x 8 x 32 diameters (d = 1 mm,
a cell per diameter, periodic in x and y, walls at z = 0 and 32 d), phi = 0.1 (random, centres
one radius clear of the walls), rho_p / rho_f = 1.1, nu = 1e-4 m^2/s (Re_t 5e-3), Di Felice drag,
kernel b = 4 d (hinderedSettling.py's numbers), fluid dt 2e-3 s, 40 steps (the particles settle
0.03 d). The fluid's plane fluxes Q_f(z_k) through the 31 inner planes of faces give
sum alpha U_z V as h sum_k Q_f(z_k). Asserted at each of the last 20 steps:

  - solidFlux: |R - 1| <= 0.05. With solidFlux the pressure equation makes each plane's fluid
    flux minus the plane flux of the smoothed J (to the solver's tolerance), so R is J's plane
    fluxes against the particles' own sum V_p v_z: what it checks is that the fluid makes room
    every step and that J is the particles' flux (sign, size; a J off by more than 5 - 2.5 %
    fails). The 2.5 %: the kernel spreads the suspension's ends (its solid fraction tapers over
    the radius next to each wall) into the half cells next to the walls, outside the inner
    planes: measured 2026-12-22, R = 0.975 (in a box of 8 cells between the walls, 0.88);
  - ddtAlpha off: |R| <= 0.05 (the missing return flow; measured 0 to round-off): a solidFlux
    that fell back to off fails the first line;
  - streamwiseAverage on is refused here, naming the key (this box is periodic along two axes:
    no single flow direction to average along).

Printed, not asserted: ddtAlpha on, R from -7.8 to 3.4 over the same steps (the kicks; its time
average is the return flow), and the mean settling velocity of each (measured: solidFlux
3.36e-4, on 3.44e-4, off 3.75e-4 m/s: without the return flow the particles settle 11 % faster
relative to the walls).

Usage: displacementFlow.py WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import steadycase  # noqa: E402
from steadycase import header  # noqa: E402

D = 1e-3
RHO_F, RHO_P, NU, G = 1000.0, 1100.0, 1e-4, 9.81
N = 8                          # cells (= diameters) across the periodic x and y
NZ = 32                        # cells between the walls
L = N * D
LZ = NZ * D
DT_FLUID, DT_DEM = 2e-3, 5e-5
STEPS = 40
PHI = 0.1
TOL = 0.05


def block_mesh():
    cyc = lambda a, b, f: "    %s { type cyclic; neighbourPatch %s; faces (%s); }\n" % (a, b, f)
    return header("dictionary", "blockMeshDict") + """
scale 1;
vertices ((0 0 0) (%(L)r 0 0) (%(L)r %(L)r 0) (0 %(L)r 0) (0 0 %(H)r) (%(L)r 0 %(H)r) (%(L)r %(L)r %(H)r) (0 %(L)r %(H)r));
blocks (hex (0 1 2 3 4 5 6 7) (%(n)d %(n)d %(nz)d) simpleGrading (1 1 1));
boundary
(
""" % {"L": L, "H": LZ, "n": N, "nz": NZ} + cyc("xlo", "xhi", "(0 4 7 3)") + cyc("xhi", "xlo", "(1 2 6 5)") \
        + cyc("ylo", "yhi", "(0 1 5 4)") + cyc("yhi", "ylo", "(3 7 6 2)") \
        + "    walls { type wall; faces ((0 3 2 1) (4 5 6 7)); }\n);\n"


def write_case(d, ddt):
    w = steadycase.transient_case(d, block_mesh(), STEPS * DT_FLUID, DT_FLUID, 1, NU,
                                  "type none; Ubar 1e-3;", 1e-12, 1e-14)
    r = D / 2
    w("constant/demProperties", header("dictionary", "demProperties") + """
contactModel hertzMindlinTsuji;
hertzMindlinTsujiCoeffs { normalForce noTension; tangentialDamping seed; }
materials { grain { density %(rhop)r; youngsModulus 1e5; poissonRatio 0.3; } wall { preset wall; } }
interactions { grain-grain { restitution 0.5; friction 0.3; } grain-wall { restitution 0.5; friction 0.3; } }
domain { lo (0 0 0); hi (%(L)r %(L)r %(H)r); periodic (x y); }
walls
{
    bottom { type plane; point (0 0 0); normal (0 0 1); material wall; }
    top { type plane; point (0 0 %(H)r); normal (0 0 -1); material wall; }
}
bodyForces { gravity (0 0 %(g)r); centrifugal none; }
particles
{
    suspension
    {
        type randomPacking; material grain;
        randomPackingCoeffs
        {
            lo (0 0 %(r)r); hi (%(L)r %(L)r %(zr)r); volumeFraction %(phibox)r;
            sizeDistribution monodisperse; diameter %(d)r; seed 1;
        }
        velocity uniform; uniformCoeffs { value (0 0 0); }
    }
}
neighbourSearch { skin 1e-4; }
time { deltaT %(dt)r; endTime 1; timeStepGuard { fraction 0.2; referenceVelocity 0.01; } }
output { writeInterval 1; vtk no; }
coupling
{
    mode fourWay;
    fourWayCoeffs
    {
        fluidDensity %(rhof)r; drag diFelice; saffmanMei off;
        volumeAveragedModel A; ddtAlpha %(ddt)s; semiImplicit on; interpolation cell;
        kernel diffusion; diffusionCoeffs { bandwidth %(b)r; }
    }
}
""" % {"L": L, "H": LZ, "rhop": RHO_P, "rhof": RHO_F, "g": -G, "dt": DT_DEM, "d": D, "r": r, "zr": LZ - r,
       "phibox": PHI * LZ / (LZ - D), "b": 4 * D, "ddt": ddt})
    wall = {"U": "type noSlip;", "p": "type fixedFluxPressure; value uniform 0;"}
    for name, cls, dim, val in (("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)"),
                                ("p", "volScalarField", "[0 2 -2 0 0 0 0]", "0")):
        w("0/" + name, header(cls, name) + "dimensions %s;\ninternalField uniform %s;\n"
          "boundaryField { \"(x|y).*\" { type cyclic; } walls { %s } }\n" % (dim, val, wall[name]))


def field(path, vector):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        sys.exit("%s: no nonuniform internalField" % path)
    n = int(m.group(1))
    body = text[m.end():]
    if vector:
        return [tuple(float(x) for x in v.split()) for v in re.findall(r"\(([^()]+)\)", body)[:n]]
    return [float(x) for x in body.split(")")[0].split()[:n]]


def mesh_list(path):
    """owner / neighbour of an ascii polyMesh (blockMesh's output)."""
    text = open(path).read()
    m = re.search(r"\n(\d+)\s*\(", text[text.index("}") + 1:])
    n = int(m.group(1))
    body = text[text.index("}") + 1 + m.end():]
    return [int(x) for x in body.split(")")[0].split()[:n]]


def run(work, ddt, exe, env):
    d = os.path.join(work, "ddtAlpha_" + ddt)
    if os.path.exists(d):
        shutil.rmtree(d)
    write_case(d, ddt)
    steadycase.mesh_and_run(d, exe, env)
    log = open(os.path.join(d, "log.deanFoam")).read()
    n = int(re.search(r"coupling fourWay, (\d+) particles", log).group(1))
    vp = float(re.search(r"sum V_p = (\S+) m\^3", log).group(1))
    times = re.findall(r"\nTime = (\S+)", log)
    vz = [float(x) for x in re.findall(r"mean v_p = \(\S+ \S+ (\S+)\)", log)]
    if len(times) != STEPS or len(vz) != STEPS:
        sys.exit("%s: %d steps, %d particle lines" % (d, len(times), len(vz)))
    # The fluid's volume flux through the horizontal planes z = k h (k = 1 .. N-1): the
    # superficial face flux phi = alpha_f U_f . S_f of the faces whose owner is the cell below
    # (blockMesh numbers the cells x fastest, then y, then z, and owner < neighbour, so phi > 0
    # is upwards), summed per plane. Its integral over the height, h sum_k Q_f(z_k) (Q_f = 0 at
    # the walls), equals - sum V_p v_z by the zero total flux.
    owner = mesh_list(os.path.join(d, "constant", "polyMesh", "owner"))
    nbr = mesh_list(os.path.join(d, "constant", "polyMesh", "neighbour"))
    up = [f for f in range(len(nbr)) if nbr[f] - owner[f] == N * N]
    ratios = []
    for k in range(STEPS // 2, STEPS):
        t = times[k]
        phi = field(os.path.join(d, t, "phi"), False)
        fluid = (LZ / NZ) * sum(phi[f] for f in up)
        solid = vp * vz[k]                      # sum V_p v_z (monodisperse: N V_p <v_z>)
        ratios.append(-fluid / solid)
    return n, vp / (L * L * LZ), sum(vz[STEPS // 2:]) / (STEPS - STEPS // 2), ratios


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    work = os.path.abspath(sys.argv[1])
    os.makedirs(work, exist_ok=True)
    exe = os.environ.get("DEANFOAM") or shutil.which("deanFoam")
    if not exe:
        sys.exit("displacementFlow: set DEANFOAM to the deanFoam executable")
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    ok = True
    for ddt, target in (("solidFlux", 1.0), ("off", 0.0), ("on", None)):
        n, phi, v, R = run(work, ddt, exe, env)
        if target is None:
            verdict = "printed only"
        else:
            good = max(abs(r - target) for r in R) <= TOL
            ok &= good
            verdict = "expected %g, tol %g: %s" % (target, TOL, "ok" if good else "FAIL")
        print("  ddtAlpha %-9s %d spheres, phi %.4f, <v_z> %.4g m/s: R = -sum alpha U_z V / sum V_p v_z"
              " = %.4f .. %.4f (%s)" % (ddt, n, phi, v, min(R), max(R), verdict))
    # the streamwise average needs one flow direction: refused in a box periodic along x and y
    d = os.path.join(work, "streamwiseAverage")
    if os.path.exists(d):
        shutil.rmtree(d)
    write_case(d, "solidFlux")
    dem = os.path.join(d, "constant", "demProperties")
    text = open(dem).read().replace("kernel diffusion;", "streamwiseAverage on; kernel diffusion;", 1)
    open(dem, "w").write(text)
    with open(os.path.join(d, "log.blockMesh"), "w") as f:
        subprocess.run(["blockMesh"], cwd=d, stdout=f, stderr=subprocess.STDOUT, env=env, check=True)
    r = subprocess.run([exe], cwd=d, capture_output=True, text=True, env=env)
    want = "coupling.fourWayCoeffs.streamwiseAverage on needs a domain periodic along the flow"
    refused = r.returncode != 0 and want in (r.stdout + r.stderr) and "demProperties" in (r.stdout + r.stderr)
    ok &= refused
    print("  streamwiseAverage on in a box periodic along x and y: %s"
          % ("refused, naming the key: ok" if refused else "NOT refused as expected: FAIL"))
    print("displacement flow (closed box, phi 0.1): " + ("PASS" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
