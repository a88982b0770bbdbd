#!/usr/bin/env python3
"""Dense suspensions in the spiral channel (foamCases/denseSpiral, docs/coupling.md).

  dense_spiral.py develop CASE
      The developed flow of CASE's section into CASE/0 (U, p and the driving force's G):
      foamCases/curvedDuct's steady solve on CASE's mesh and system/ductParameters, in CASE/steady.
      The coupled run then starts in the flow the lift data assume (U_m of the developed profile);
      mode oneWay needs it (the fluid is frozen).
  dense_spiral.py study CASE WORK [--phi 0.005,0.05,0.1,0.15] [--modes oneWay[,fourWay]] [--end T]
                  [--wall-correction]
      One run per (mode, phi) in WORK/<mode>-phi<phi>: CASE copied with demProperties' _mode and
      _phiBox set (oneWay with contacts yes: the collisions in the frozen flow; fourWay: with the
      fluid's response), deanFoam to T, then the table of `summary` and WORK/dense_spiral.png.
      --wall-correction (oneWay only): wallCorrection faxenBrenner in oneWayCoeffs (the walls'
      hindered mobility, dem/fluid/WallMobility.hpp), in WORK/oneWayWall-phi<phi>.
  dense_spiral.py dean CASE WORK
      The fluid's secondary flow in each run of WORK against CASE's steady flow, per write: its
      amplitude, the projection sum(u . u0) / sum(u0 . u0) over the cells of (u_r, u_z) on the
      steady (u0_r, u0_z), and its departure, RMS(u - u0) / RMS(u0) (the frozen runs give 1 and 0).
  dense_spiral.py sector CASE OUT ANGLE
      CASE as a periodic sector of ANGLE degrees (at most 2, the shipped one: its packing box is a
      Cartesian block inside the sector) in OUT: system/ductParameters' sectorAngle and nTheta (the
      same 13 um along the flow), demProperties' sector, domain and packing box, the mesh and the
      developed flow. For the sector-angle check of streamwiseAverage (docs/coupling.md).
  dense_spiral.py summary WORK
      The table and the plot of the runs in WORK (directories <mode>-phi<phi>; a control without
      contacts can sit beside them as noContacts-phi<phi>).

Each run writes postProcessing/section/<t>.csv (deanFoam with curvedDuct walls); the table gives,
at each run's last time, the cells' mean radial position s (from the centreline, inner wall at
-w/2), the 10-90 % band of s, the fraction in the inner half and the mean |t|/(h/2).
"""
import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "flow"))
import curved  # noqa: E402
import foamflow as ff  # noqa: E402

def box_volume(case):
    """The volume of the randomPackingCoeffs box (lo, hi) of CASE's constant/demProperties."""
    text = open(os.path.join(case, "constant", "demProperties")).read()
    block = text[text.index("randomPackingCoeffs"):]
    lo, hi = ([float(v) for v in re.search(r"\b%s\s+\(([^)]*)\)" % k, block).group(1).split()] for k in ("lo", "hi"))
    return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])


def sector_volume(P):
    return P["width"] * P["height"] * P["R"] * math.radians(P["sectorAngle"])


def develop(case):
    if not os.path.isdir(os.path.join(case, "0")):
        shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    P = ff.read_parameters(os.path.join(case, "system", "ductParameters"))
    steady = os.path.join(case, "steady")
    params = {k: P[k] for k in ("width", "height", "R", "nu", "Re", "sectorAngle")}
    params.update({k: int(P[k]) for k in ("nWidth", "nHeight", "nTheta")})
    curved.run_sector(os.path.join(REPO, "foamCases", "curvedDuct"), steady, params,
                      files={"system/blockMeshDict": os.path.join(case, "system", "blockMeshDict")})
    t = curved.copy_developed(steady, case)
    print("develop: the steady flow of %s (iteration %s) is now %s/0 (U, p, uniform/drivingForce)" % (steady, t, case))


def set_entry(text, key, value):
    new, n = re.subn(r"(?m)^(%s\s+)[^;]+;" % re.escape(key), r"\g<1>%s;" % value, text, count=1)
    if n != 1:
        sys.exit("dense_spiral: no entry '%s' to set" % key)
    return new


def prepare(case, run, mode, phi, end, wall=False):
    if os.path.exists(run):
        shutil.rmtree(run)
    os.makedirs(run)
    for d in ("0", "constant", "system"):
        shutil.copytree(os.path.join(case, d), os.path.join(run, d))
    P = ff.read_parameters(os.path.join(case, "system", "ductParameters"))
    box = phi * sector_volume(P) / box_volume(case)
    dem = os.path.join(run, "constant", "demProperties")
    text = open(dem).read()
    text = set_entry(text, "_mode", mode)
    text = set_entry(text, "_phiBox", "%.6g" % box)
    if wall:
        text, n = re.subn(r"(?m)^(\s*)oneWayCoeffs\s*\n(\s*)\{\n", r"\g<0>\g<2>    wallCorrection      faxenBrenner;\n",
                          text, count=1)
        if n != 1:
            sys.exit("dense_spiral: no oneWayCoeffs block for --wall-correction")
    # the lift data: the include is relative to the case in the repository
    text = text.replace('#include "../../../tools/', '#include "%s/tools/' % REPO)
    open(dem, "w").write(text)
    ctrl = os.path.join(run, "system", "controlDict")
    text = set_entry(open(ctrl).read(), "endTime", "%g" % end)
    open(ctrl, "w").write(text)


def run_case(run):
    env = dict(ff.FOAM_ENV)
    env.pop("FOAM_ABORT", None)
    t0 = time.time()
    with open(os.path.join(run, "log.deanFoam"), "w") as log:
        r = subprocess.run([curved.deanfoam_exe()], cwd=run, env=env, stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit("dense_spiral: deanFoam failed in %s (log.deanFoam):\n%s"
                 % (run, open(os.path.join(run, "log.deanFoam")).read()[-1500:]))
    return time.time() - t0


def read_section(path):
    with open(path) as f:
        t = float(f.readline().split()[2])
        f.readline()
        rows = [tuple(float(v) for v in line.split(",")) for line in f if line.strip()]
    return t, rows


def percentile(v, q):
    v = sorted(v)
    k = (len(v) - 1) * q
    lo, hi = int(math.floor(k)), int(math.ceil(k))
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def metrics(run):
    """(t, mean s, 10 %, 90 % of s, fraction inner half, mean |t|/(h/2)) per write, in um."""
    P = ff.read_parameters(os.path.join(run, "system", "ductParameters"))
    out = []
    for f in glob.glob(os.path.join(run, "postProcessing", "section", "*.csv")):
        t, rows = read_section(f)
        s = [1e6 * r[2] for r in rows]
        tt = [abs(r[3]) / (0.5 * P["height"]) for r in rows]
        out.append((t, sum(s) / len(s), percentile(s, 0.1), percentile(s, 0.9),
                    sum(1 for v in s if v < 0) / len(s), sum(tt) / len(tt)))
    return sorted(out), P


def runs_in(work):
    found = []
    for d in sorted(glob.glob(os.path.join(work, "*-phi*"))):
        m = re.match(r"(\w+)-phi([0-9.]+)$", os.path.basename(d))
        if m and glob.glob(os.path.join(d, "postProcessing", "section", "*.csv")):
            found.append((m.group(1), float(m.group(2)), d))
    return found


def dean(case, work):
    st = os.path.join(case, "steady")
    ts = ff.latest_time(st)
    C = ff.cell_centres(st, ts)
    _, _, _, ur0, uz0 = ff.cylindrical(C, ff.read_field(os.path.join(st, ts, "U")))
    norm = float((ur0 ** 2 + uz0 ** 2).sum())
    print("%-22s %8s %10s %10s" % ("run", "t (s)", "amplitude", "departure"))
    for mode, phi, d in runs_in(work):
        for t in ff.time_dirs(d):
            if float(t) == 0 or not os.path.exists(os.path.join(d, t, "U")):
                continue
            _, _, _, ur, uz = ff.cylindrical(C, ff.read_field(os.path.join(d, t, "U")))
            amp = float((ur * ur0 + uz * uz0).sum()) / norm
            dep = math.sqrt(float(((ur - ur0) ** 2 + (uz - uz0) ** 2).sum()) / norm)
            print("%-22s %8s %10.3f %10.3f" % (os.path.basename(d), t, amp, dep))


def sector(case, out, angle):
    if not 0 < angle <= 2:
        sys.exit("dense_spiral: sector ANGLE must be in (0, 2] degrees (the packing box is a Cartesian block "
                 "inside the shipped 2-degree sector)")
    if os.path.exists(out):
        shutil.rmtree(out)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(case, d), os.path.join(out, d),
                        ignore=shutil.ignore_patterns("polyMesh"))
    dp = os.path.join(out, "system", "ductParameters")
    P = ff.read_parameters(dp)
    n = int(round(int(P["nTheta"]) * angle / P["sectorAngle"]))
    text = set_entry(open(dp).read(), "sectorAngle", "%g" % angle)
    open(dp, "w").write(set_entry(text, "nTheta", "%d" % n))
    dem = os.path.join(out, "constant", "demProperties")
    text = open(dem).read()
    text = text.replace('#include "../../../tools/', '#include "%s/tools/' % REPO)
    text, k = re.subn(r"rotational\s*\{\s*sectorAngle\s+[0-9.eE+-]+;", "rotational  { sectorAngle %g;" % angle, text)
    if k != 1:
        sys.exit("dense_spiral: no domain.rotational.sectorAngle in " + dem)
    # the domain's box and the packing box's upper y scaled with the angle (tan: the box ends
    # 0.04 degrees inside the sector at its inner radius, as the shipped one does)
    blk = text.index("randomPackingCoeffs")
    lo = [float(v) for v in re.search(r"\blo\s+\(([^)]*)\)", text[blk:]).group(1).split()]
    hi_m = re.search(r"\bhi\s+\(([^)]*)\)", text[blk:])
    hi = [float(v) for v in hi_m.group(1).split()]
    hi[1] = lo[0] * math.tan(math.radians(angle - 0.04))
    if hi[1] < lo[1] + 2 * 7.32e-6:
        sys.exit("dense_spiral: a %g-degree sector leaves no room for the packing box" % angle)
    a0, a1 = blk + hi_m.start(1), blk + hi_m.end(1)
    text = text[:a0] + "%.6g %.6g %.6g" % tuple(hi) + text[a1:]
    dom = re.search(r"domain\s*\{[^}]*?hi\s+\(([^)]*)\)", text)
    dhi = dom.group(1).split()
    dhi[1] = "%.6g" % (1.01 * (P["R"] + P["width"]) * math.sin(math.radians(angle)))
    text = text[:dom.start(1)] + " ".join(dhi) + text[dom.end(1):]
    text = ("// dense_spiral.py sector: this case is %s as a %g-degree sector; the comments below are the\n"
            "// original's (its box, angles and lengths are for the 2-degree sector)\n" % (case, angle)) + text
    open(dem, "w").write(text)
    subprocess.run(["blockMesh", "-case", out], check=True, env=ff.FOAM_ENV, stdout=subprocess.DEVNULL)
    develop(out)
    print("dense_spiral: %s is a %g-degree sector (%d cells along the flow), packing box y to %.4g m"
          % (out, angle, n, hi[1]))


def summary(work):
    runs = runs_in(work)
    if not runs:
        sys.exit("dense_spiral: no runs with postProcessing/section in %s" % work)
    print("%-8s %6s %6s %8s | %9s %9s %9s %7s %7s" % ("mode", "phi", "cells", "t (s)", "mean s", "s 10 %",
                                                      "s 90 %", "inner", "|t|/h2"))
    series = {}
    for mode, phi, d in runs:
        m, P = metrics(d)
        rows = read_section(glob.glob(os.path.join(d, "postProcessing", "section", "*.csv"))[0])[1]
        n = len(rows)
        phi_real = sum(math.pi / 6 * r[1] ** 3 for r in rows) / sector_volume(P)
        t, mean, p10, p90, inner, tz = m[-1]
        print("%-8s %6.3f %6d %8.3f | %7.2f um %6.2f um %6.2f um %7.2f %7.3f"
              % (mode, phi_real, n, t, mean, p10, p90, inner, tz))
        series[(mode, phi_real)] = (m, d)
    plot(series, P, os.path.join(work, "dense_spiral.png"))


def plot(series, P, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.4))
    styles = {"oneWay": "-", "fourWay": "--", "noContacts": ":", "oneWayWall": "-."}
    names = {"oneWay": "frozen flow + contacts", "noContacts": "frozen flow, no contacts", "fourWay": "fourWay",
             "oneWayWall": "frozen + contacts, wall correction"}
    w, h = 1e6 * P["width"], 1e6 * P["height"]
    # one colour per volume fraction, one line style per mode (frozen and four-way side by side)
    phis = sorted({round(phi, 4) for _, phi in series})
    for (mode, phi), (m, d) in sorted(series.items()):
        t = [r[0] for r in m]
        label = "%s, phi %.3f" % (names.get(mode, mode), phi)
        line, = ax[0].plot(t, [r[1] for r in m], styles.get(mode, "-"), label=label,
                           color="C%d" % phis.index(round(phi, 4)))
        ax[0].fill_between(t, [r[2] for r in m], [r[3] for r in m], color=line.get_color(), alpha=0.12)
        ax[1].plot(t, [r[4] for r in m], styles.get(mode, "-"), color=line.get_color(), label=label)
        # the cross-section at the last write
        files = glob.glob(os.path.join(d, "postProcessing", "section", "*.csv"))
        _, rows = read_section(max(files, key=lambda f: read_section(f)[0]))
        ax[2].plot([1e6 * r[2] for r in rows], [1e6 * r[3] for r in rows], "o", ms=2.5, alpha=0.6,
                   color=line.get_color(), label=label)
    ax[0].axhline(-w / 2, color="k", lw=0.8)
    ax[0].axhline(w / 2, color="k", lw=0.8)
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel("cell radial position s (um; inner wall -%g)" % (w / 2))
    ax[0].set_title("mean and 10-90 %% band, R = %g mm" % (1e3 * P["R"]))
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("fraction of cells in the inner half")
    ax[1].set_ylim(0, 1.02)
    ax[1].legend(fontsize=7)
    ax[2].set_xlim(-w / 2, w / 2)
    ax[2].set_ylim(-h / 2, h / 2)
    ax[2].set_aspect("equal")
    ax[2].set_xlabel("s (um; inner wall left)")
    ax[2].set_ylabel("t (um)")
    ax[2].set_title("cross-section at the last write")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("dense_spiral: plot %s" % out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["develop", "study", "summary", "dean", "sector"])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--phi", default="0.005,0.05,0.1,0.15")
    ap.add_argument("--modes", default="oneWay")
    ap.add_argument("--end", type=float, default=2.0)
    ap.add_argument("--wall-correction", action="store_true")
    a = ap.parse_args()
    if a.wall_correction and a.modes != "oneWay":
        sys.exit("dense_spiral: --wall-correction is for --modes oneWay (deanFoam takes the key in oneWay only)")
    if a.command == "develop":
        develop(os.path.abspath(a.dirs[0]))
    elif a.command == "summary":
        summary(a.dirs[0])
    elif a.command == "dean":
        dean(os.path.abspath(a.dirs[0]), a.dirs[1])
    elif a.command == "sector":
        sector(os.path.abspath(a.dirs[0]), os.path.abspath(a.dirs[1]), float(a.dirs[2]))
    else:
        case, work = (os.path.abspath(d) for d in a.dirs[:2])
        if not os.path.exists(os.path.join(case, "0", "uniform", "drivingForce")):
            develop(case)
        for mode in a.modes.split(","):
            for phi in (float(p) for p in a.phi.split(",")):
                run = os.path.join(work, "%s%s-phi%g" % (mode, "Wall" if a.wall_correction else "", phi))
                prepare(case, run, mode, phi, a.end, a.wall_correction)
                wall = run_case(run)
                print("dense_spiral: %s%s phi %g to t = %g s in %.0f s"
                      % (mode, " (wallCorrection faxenBrenner)" if a.wall_correction else "", phi, a.end, wall))
        summary(work)


if __name__ == "__main__":
    main()
