#!/usr/bin/env python3
"""Four-way coupling keeps the Dean flow of the spiral section (foamCases/denseSpiral).

The scene: foamCases/denseSpiral, a periodic 2-degree sector of flow-validation item 9's
100 x 50 um section at R = 6 mm, De = 0.47, 20 x 10 x 16 cells (5 um across the section, smaller
than the 7.32 um cells), the developed flow from its steady solve; 26 cells (phi = 0.005) with
the inertial lift, coupling mode fourWay, for 0.02 s (400 fluid steps).

A dilute suspension changes the mean flow at O(phi): Einstein's viscosity 1 + 2.5 phi is 1.25 %
here. Asserted:

  - with the case's settings (streamwiseAverage on, ddtAlpha solidFlux) the fluid's secondary
    velocity (u_r, u_z) at 0.01 and 0.02 s departs from the steady one by an RMS over the cells
    below 5 % of the Dean flow's own RMS (4 x Einstein's 1.25 %; measured 2026-12-22: 1.5 %; a
    diagnostic run with alpha = 1 in the fluid, the exchange kept, gave 2-3 % over 0.05 s);
  - the control, the same run with streamwiseAverage off: above 1 x the Dean RMS (measured
    2.3-2.5 x, 2.2-2.6 x after the contact split of 2026-12-22; with ddtAlpha off 4.0-4.2 x, with ddtAlpha on 7-10 x). This is the failure the
    averaging removes: each cell's own kernel-sized alpha dip, advected through the shear (wall
    shear 1.5e4 1/s), makes the alpha-weighted continuity drive a displacement flow of order
    shear x kernel x (1 - alpha), which the cell samples;
  - with streamwiseAverage on, alpha is one value along each line of cells in the flow
    direction (to 1e-12: one average per line, written to 12 digits), and the particle volume is
    conserved (sum (1 - alpha) V = sum V_p to 1e-12 relative, coupling.conservation's bound:
    the average is volume-weighted) at every step;
  - the exchange's force density is averaged in the local (e_r, e_theta, e_z) frame: with
    explicit coupling (semiImplicit off, so the written fParticles holds no K U term), phi 0.005,
    50 steps, its local components are one value along each line to 1e-8 of max |S| (measured
    1.0e-10: 12 written digits), where an average of the Cartesian components would leave the
    local ones varying by S_theta x the sector's half-angle (the written field's Cartesian
    components vary by 3.2e-2 of max |S| along the lines, printed);
  - phi = 0.05 (255 cells), interpolation cell, 50 steps: np 2 (angular slabs, the lines split
    between the processors) gives the serial run's min alpha and mean particle velocity at every
    step to 1e-10 relative (coupledDuct's np 2 = serial bound; measured 2026-12-22: 1.2e-11 in
    min alpha; each processor averaging only its own half of a line would differ at 1e-3).

Usage: fourWayDean.py WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "scripts"))
sys.path.insert(0, os.path.join(REPO, "scripts", "flow"))
import curved  # noqa: E402
import dense_spiral as ds  # noqa: E402
import foamflow as ff  # noqa: E402

CASE_SRC = os.path.join(REPO, "foamCases", "denseSpiral")
TOL = 0.05          # of the Dean RMS: 4 x Einstein's 2.5 phi at phi = 0.005
CONTROL_MIN = 1.0   # the control must exceed the Dean RMS itself
LINE = re.compile(r"^coupling: sum \(1-alpha\) V = \S+ m\^3, sum V_p = \S+ m\^3, relative difference (\S+),"
                  r" min alpha = (\S+), .*mean v_p = \((\S+) (\S+) (\S+)\)")
PAR_TOL = 1e-10     # np 2 against serial (coupledDuct.py parallel's bound)


def env():
    e = dict(ff.FOAM_ENV)
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    e.pop("FOAM_ABORT", None)
    return e


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env())
    if r.returncode != 0:
        sys.stdout.write(open(os.path.join(cwd, log)).read()[-3000:])
        sys.exit("fourWayDean: %s failed (exit %d) in %s" % (cmd[0], r.returncode, cwd))


def set_coeff(text, key, value):
    """key value; in coupling.fourWayCoeffs (added at its top when absent)."""
    i = text.index("fourWayCoeffs")
    m = re.compile(r"(?m)^(\s+%s\s+)[^;]+;" % re.escape(key)).search(text, i)
    if m and m.start() < text.index("oneWayCoeffs", i):
        return text[:m.start()] + m.group(1) + value + ";" + text[m.end():]
    j = text.index("{", i) + 1
    return text[:j] + "\n        %s %s;" % (key, value) + text[j:]


def case(work):
    """The case with its mesh and developed flow, once."""
    c = os.path.join(work, "case")
    if os.path.exists(c):
        shutil.rmtree(c)
    shutil.copytree(CASE_SRC, c, ignore=shutil.ignore_patterns("0", "steady", "polyMesh", "log.*", "study",
                                                              "VTK", "postProcessing", "[1-9]*"))
    run(["blockMesh"], c, "log.blockMesh")
    with open(os.path.join(c, "log.develop"), "w") as f:
        r = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "dense_spiral.py"), "develop", c],
                           stdout=f, stderr=subprocess.STDOUT, env=env())
    if r.returncode != 0:
        sys.exit("fourWayDean: develop failed, %s/log.develop" % c)
    return c


def prepare(c, work, name, phi, end, write, coeffs, np_=1):
    r = os.path.join(work, name)
    ds.prepare(c, r, "fourWay", phi, end)
    ctrl = os.path.join(r, "system", "controlDict")
    t = open(ctrl).read()
    t = ds.set_entry(t, "writeInterval", "%g" % write)
    t = ds.set_entry(t, "writeFormat", "ascii")
    open(ctrl, "w").write(t)
    dem = os.path.join(r, "constant", "demProperties")
    t = open(dem).read()
    for k, v in coeffs.items():
        t = set_coeff(t, k, v)
    open(dem, "w").write(t)
    if np_ > 1:
        run([sys.executable, os.path.join(REPO, "scripts", "flow", "angularDecomposition.py"), ".", str(np_)], r,
            "log.angularDecomposition")
        run(["decomposePar", "-force"], r, "log.decomposePar")
        run(["mpirun", "-np", str(np_), curved.deanfoam_exe(), "-parallel"], r, "log.deanFoam")
    else:
        run([curved.deanfoam_exe()], r, "log.deanFoam")
    return r


def stats(r):
    rows = [(float(m.group(1)), float(m.group(2)), [float(m.group(k)) for k in (3, 4, 5)])
            for m in (LINE.match(l) for l in open(os.path.join(r, "log.deanFoam"))) if m]
    if not rows:
        sys.exit("fourWayDean: no coupling lines in %s/log.deanFoam" % r)
    return rows


def secondary_change(c, r):
    """Per written time: RMS over the cells of the secondary-velocity change from the steady
    flow, over the steady flow's Dean RMS; and the largest spread of alpha along a line."""
    st = os.path.join(c, "steady")
    ts = ff.latest_time(st)
    C = ff.cell_centres(st, ts)
    rr, z, _, ur0, uz0 = ff.cylindrical(C, ff.read_field(os.path.join(st, ts, "U")))
    dean = np.sqrt(np.mean(ur0 ** 2 + uz0 ** 2))
    out = []
    for t in ff.time_dirs(r):
        if float(t) == 0:
            continue
        _, _, _, ur, uz = ff.cylindrical(C, ff.read_field(os.path.join(r, t, "U")))
        d = np.sqrt(np.mean((ur - ur0) ** 2 + (uz - uz0) ** 2)) / dean
        a = ff.read_field(os.path.join(r, t, "alpha"))
        key = np.round(rr, 9) * 1e3 + np.round(z, 9)
        spread = max(np.ptp(a[key == k]) for k in np.unique(key))
        out.append((float(t), d, spread))
    return dean, out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    work = os.path.abspath(sys.argv[1])
    os.makedirs(work, exist_ok=True)
    c = case(work)
    ok = True

    shipped = prepare(c, work, "averaged", 0.005, 0.02, 0.01, {})
    dean, rows = secondary_change(c, shipped)
    cons = max(abs(row[0]) for row in stats(shipped))
    worst = max(d for _, d, _ in rows)
    spread = max(s for _, _, s in rows)
    print("fourWayDean: Dean RMS of the steady flow %.4e m/s" % dean)
    for t, d, s in rows:
        print("  streamwiseAverage on, t = %g s: secondary change RMS %.4f of the Dean RMS, alpha spread along"
              " a line %.2e" % (t, d, s))
    print("  volume: max |sum (1-alpha) V - sum V_p| / sum V_p = %.2e" % cons)
    ok &= worst < TOL and spread < 1e-12 and cons < 1e-12

    control = prepare(c, work, "control", 0.005, 0.02, 0.01, {"streamwiseAverage": "off"})
    _, crow = secondary_change(c, control)
    cworst = min(d for _, d, _ in crow)
    for t, d, _ in crow:
        print("  control (streamwiseAverage off), t = %g s: secondary change RMS %.3f of the Dean RMS" % (t, d))
    ok &= cworst > CONTROL_MIN

    expl = prepare(c, work, "explicit", 0.005, 0.0025, 0.0025, {"semiImplicit": "off"})
    st = os.path.join(c, "steady")
    C = ff.cell_centres(st, ff.latest_time(st))
    S = ff.read_field(os.path.join(expl, ff.time_dirs(expl)[-1], "fParticles"))
    r = np.hypot(C[:, 0], C[:, 1])
    er = np.stack([C[:, 0] / r, C[:, 1] / r], axis=1)
    local = (S[:, 0] * er[:, 0] + S[:, 1] * er[:, 1], -S[:, 0] * er[:, 1] + S[:, 1] * er[:, 0], S[:, 2])
    key = np.round(r, 9) * 1e3 + np.round(C[:, 2], 9)
    lines = [key == k for k in np.unique(key)]
    smax = np.abs(S).max()
    loc_spread = max(max(np.ptp(v[m]) for m in lines) for v in local) / smax
    cart_spread = max(max(np.ptp(v[m]) for m in lines) for v in (S[:, 0], S[:, 1])) / smax
    print("  explicit, t = 0.0025 s: the force density's local components along a line vary by %.2e of"
          " max |S| (tol 1e-8), its Cartesian ones by %.2e" % (loc_spread, cart_spread))
    ok &= loc_spread < 1e-8

    par = {"interpolation": "cell"}
    s1 = stats(prepare(c, work, "serial", 0.05, 0.0025, 0.0025, par))
    s2 = stats(prepare(c, work, "np2", 0.05, 0.0025, 0.0025, par, np_=2))
    n = min(len(s1), len(s2))
    pdiff = max(abs(a[1] - b[1]) / a[1] for a, b in zip(s1[:n], s2[:n]))
    vdiff = max(max(abs(x - y) for x, y in zip(a[2], b[2])) / max(abs(x) for x in a[2])
                for a, b in zip(s1[:n], s2[:n]))
    print("  phi 0.05, np 2 against serial: %d steps, max relative difference of min alpha %.2e,"
          " of the mean particle velocity %.2e" % (n, pdiff, vdiff))
    pdiff = max(pdiff, vdiff)
    ok &= n >= 50 and len(s1) == len(s2) and pdiff < PAR_TOL

    print("four-way Dean flow (spiral section, phi 0.005): max change %.4f of the Dean RMS (tol %.2f),"
          " control %.3f (must exceed %.1f), np 2 %.1e (tol %.0e): %s"
          % (worst, TOL, cworst, CONTROL_MIN, pdiff, PAR_TOL, "PASS" if ok else "FAIL"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
