#!/usr/bin/env python3
"""Coupled deanFoam on foamCases/coupledDuct (cells as DEM particles in a periodic
curved-duct sector, four-way coupled; docs/coupling.md). Checks, each ending in PASS/FAIL:

  conservation  flow-validation.md item 12: after every coupled step the particle volume
                in the cells, sum (1 - alpha) V, equals the sum of particle volumes to
                1e-12 relative (round-off: the kernel's explicit steps move volume between
                cells by face fluxes that cancel pairwise; measured ~1e-14), with particles
                straddling cells (cell 12.5 um, particle 12 um), the rotational-cyclic seam
                (particles within one radius of it, counted by the solver) and, with
                --np 2, the processor boundary (particles owned by both processors).
  parallel      mpirun -np 2 against the serial run: the mean particle velocity after
                every step within a stated tolerance (below). Each processor owns the
                particles in its own cells (angular slabs, scripts/flow/angularDecomposition.py;
                deanFoam stops if one is in none of its cells, or if a particle is lost or
                held twice): the owned counts add up to N at every step, and particles
                change processor across both the rotational seam and the processor cut.
  pair          fourWay contact across the processor cut: the case with only two cells,
                one on each side of the phi = 4 degree cut, thrown together: their
                velocities after 5 steps (VTK) np 2 against serial within 1e-10 of their
                speed, and the contact held them apart (without it they end 0.74 um
                overlapping; measured with mode twoWay).
  restart       coupled checkpoints: np 1 to t1 = 5 steps and np 1 on to t2 = 10 steps; np 2 to
                t1, reconstructPar, np 1 to t2; np 1 to t1, decomposePar, np 2 to t2: the
                checkpoint written in t1/ and read, the particle count kept (deanFoam also
                checks the id sums), 5 steps after it. Against the uninterrupted serial run:
                the mean particle velocity after each of the 5 steps within 1e-10 of its
                magnitude (fluid written binary, 17 digits; the restarted run holds what the
                uninterrupted one held, the driving gradient and its response field Uresponse
                too, so they differ by summation order only). RESTART_PAIRS=1:1,2:2
                (environment) runs other pairs (2:2 from the run's own processor directories).
  badDecomposition  a fluid decomposition that is not angular slabs (hierarchical,
                split across the width) stops deanFoam naming system/decomposeParDict.
  badInput      an unknown coupling mode fails naming the key and the valid modes;
                pressureGradientForce off with model A fails naming the key; an unknown
                suspensionViscosity lists the allowed ones, kriegerDougherty without
                intrinsicViscosity names the missing key.

  log           checks an existing run's log.deanFoam (foamCases/coupledDuct/validate): the
                volume balance as above at every step, 0 < min alpha < 1, particles on a seam,
                the cost split printed at the end.

Usage: coupledDuct.py conservation|parallel|pair|restart|badInput|badDecomposition WORKDIR [--np N] [--steps N]
       coupledDuct.py log CASEDIR
"""
import argparse
import math
import os
import re
import shutil
import struct
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASE = os.path.join(REPO, "foamCases", "coupledDuct")


def deanfoam():
    exe = os.environ.get("DEANFOAM") or os.path.join(REPO, os.environ.get("DEANDEM_BUILD_DIR", "build"),
                                                      "coupling", "deanFoam")
    if not os.access(exe, os.X_OK):
        sys.exit(f"deanFoam not found at {exe} (build it or set DEANFOAM)")
    return exe


def env():
    e = dict(os.environ)
    e.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    e["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    e["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return e


def run(cmd, cwd, log, check=True):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env())
    if check and r.returncode != 0:
        sys.stdout.write(open(os.path.join(cwd, log)).read()[-3000:])
        sys.exit(f"{cmd[0]} failed (exit {r.returncode}), log {os.path.join(cwd, log)}")
    return r.returncode


def prepare(work, steps, edit=None):
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(CASE, work, ignore=shutil.ignore_patterns("[1-9]*", "0.*", "processor*", "VTK",
                                                              "postProcessing", "polyMesh", "log.*"))
    cd = os.path.join(work, "system", "controlDict")
    s = open(cd).read()
    s = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {steps}e-4;", s)
    s = re.sub(r"\nwriteInterval\s+[^;]+;", f"\nwriteInterval   {steps};", s)
    open(cd, "w").write(s)
    if edit:
        p = os.path.join(work, "constant", "demProperties")
        text = edit(open(p).read())
        open(p, "w").write(text)
    run(["blockMesh"], work, "log.blockMesh")


def solve(work, np_):
    if np_ > 1:
        # The particles are decomposed in angular slabs: the fluid's subdomains must be the same.
        run([sys.executable, os.path.join(REPO, "scripts", "flow", "angularDecomposition.py"), ".", str(np_)], work,
            "log.angularDecomposition")
        run(["decomposePar", "-force"], work, "log.decomposePar")
        run(["mpirun", "-np", str(np_), deanfoam(), "-parallel"], work, "log.deanFoam")
    else:
        run([deanfoam()], work, "log.deanFoam")
    return stats(os.path.join(work, "log.deanFoam"))


LINE = re.compile(r"^coupling: sum \(1-alpha\) V = (\S+) m\^3, sum V_p = (\S+) m\^3, relative difference (\S+),"
                  r" min alpha = (\S+), on seams (\d+), owned per processor \(([^)]*)\), mean v_p = \((\S+) (\S+) (\S+)\),"
                  r" nearest-cell fallbacks (\d+), changed processor across a seam (\d+), across a processor cut (\d+)")


def stats(log):
    rows = []
    for line in open(log):
        m = LINE.match(line)
        if m:
            rows.append({"rel": float(m.group(3)), "minAlpha": float(m.group(4)), "seam": int(m.group(5)),
                         "owned": [int(x) for x in m.group(6).split(",")],
                         "v": [float(m.group(k)) for k in (7, 8, 9)], "nearest": int(m.group(10)),
                         "seamMoves": int(m.group(11)), "cutMoves": int(m.group(12))})
    if not rows:
        sys.exit(f"no coupling lines in {log}")
    return rows


def conservation(work, np_, steps):
    prepare(work, steps)
    rows = solve(work, np_)
    worst = max(abs(r["rel"]) for r in rows)
    seams = max(r["seam"] for r in rows)
    bothOwn = max(min(r["owned"]) for r in rows) if np_ > 1 else 0
    print(f"conservation (np {np_}): {len(rows)} steps, max |sum (1-alpha) V - sum V_p| / sum V_p = {worst:.3e},"
          f" min alpha {min(r['minAlpha'] for r in rows):.4f}, up to {seams} particles on a seam"
          + (f", at least {bothOwn} particles on each processor" if np_ > 1 else ""))
    ok = worst <= 1e-12 and seams > 0 and min(r["minAlpha"] for r in rows) < 1 and (np_ == 1 or bothOwn > 0)
    print("conservation: " + ("PASS" if ok else "FAIL"))
    return ok


def check_log(case):
    log = os.path.join(case, "log.deanFoam")
    rows = stats(log)
    text = open(log).read()
    worst = max(abs(r["rel"]) for r in rows)
    amin = min(r["minAlpha"] for r in rows)
    seams = max(r["seam"] for r in rows)
    cost = "coupled cost per fluid step" in text
    ok = worst <= 1e-12 and 0 < amin < 1 and seams > 0 and cost
    print(f"validate: {len(rows)} coupled steps, volume balance {worst:.3e} (<= 1e-12), min alpha {amin:.4f},"
          f" up to {seams} particles on a seam, cost split {'printed' if cost else 'missing'}")
    print("validate: " + ("PASS" if ok else "FAIL"))
    return ok


def parallel(work, steps):
    prepare(work + "/serial", steps)
    prepare(work + "/parallel", steps)
    s = solve(work + "/serial", 1)
    p = solve(work + "/parallel", 2)
    if len(s) != len(p):
        print(f"parallel vs serial: FAIL ({len(s)} serial steps, {len(p)} parallel)")
        return False
    # Tolerance 1e-10 of the largest mean particle speed: every linear solve is converged to
    # 1e-12 (p) and 1e-14 (U, the controller's response) absolute (foamCases/coupledDuct
    # fvSolution), so the runs differ by summation order only; measured 1.6e-13 after 50
    # steps (docs/coupling.md). A particle lost or counted twice at a processor boundary
    # would change the mean by about 1/N = 6e-3.
    scale = max(max(abs(x) for x in r["v"]) for r in s)
    worst = max(max(abs(a - b) for a, b in zip(rs["v"], rp["v"])) for rs, rp in zip(s, p))
    ok = worst <= 1e-10 * scale
    print(f"parallel vs serial: {len(s)} steps, max |mean v_p (np 2) - mean v_p (serial)| = {worst:.3e} m/s"
          f" ({worst / scale:.3e} of {scale:.4e} m/s)")
    # Ownership: every particle on exactly one processor at every step (deanFoam also
    # checks the id sums and stops if a particle is in none of its processor's cells),
    # both processors hold some, and particles moved between them across the seam and
    # the cut during the run (the case's flow carries them ~100 um along a 140 um sector).
    n = sum(s[0]["owned"])
    counts = all(sum(r["owned"]) == n and len(r["owned"]) == 2 for r in p)
    both = min(min(r["owned"]) for r in p) > 0
    seam, cut = p[-1]["seamMoves"], p[-1]["cutMoves"]
    print(f"parallel vs serial: owned per processor add up to {n} at every step: {counts}; fewest on a"
          f" processor {min(min(r['owned']) for r in p)}; changed processor across the seam {seam},"
          f" across the processor cut {cut}; nearest-cell fallbacks {p[-1]['nearest']}")
    ok = ok and counts and both and seam > 0 and cut > 0
    print("parallel vs serial: " + ("PASS" if ok else "FAIL"))
    return ok


def bad_input(work):
    # (what the case file is changed to, what the message must say): each run must stop
    # (exit code != 0) with that text; those that name the file are marked.
    k = "    kernel "
    cases = [
        (lambda s: s.replace("mode                fourWay;", "mode                threeWay;"),
         ["mode 'threeWay' is not allowed (one of: oneWay, twoWay, fourWay, prescribed)", "demProperties"]),
        # pressureGradientForce off (DPMFoam's form) needs model B; coupledDuct is model A
        (lambda s: s.replace(k, "    pressureGradientForce off;\n" + k, 1),
         ["pressureGradientForce off is not allowed with volumeAveragedModel A", "demProperties"]),
        # the drag's alpha: the interpolation scheme's (absent) or the particle's cell value
        (lambda s: s.replace(k, "    alphaSampling cellPoint;\n" + k, 1),
         ["alphaSampling 'cellPoint' is not allowed (one of: interpolated, cell)", "demProperties"]),
        # the suspension viscosity closure: an unknown name lists the allowed ones; kriegerDougherty
        # without its constants fails naming the missing key (no default for a physical constant)
        (lambda s: s.replace(k, "    suspensionViscosity einstein;\n" + k, 1),
         ["suspensionViscosity 'einstein' is not allowed (one of: none, kriegerDougherty)"]),
        (lambda s: s.replace(k, "    suspensionViscosity kriegerDougherty;\n"
                                "    kriegerDoughertyCoeffs { phiMax 0.64; }\n" + k, 1),
         ["key 'intrinsicViscosity' is missing", "demProperties"]),
        # both viscosity models at once would count the particles' viscosity twice: refused
        (lambda s: s.replace(k, "    stresslet on;\n    suspensionViscosity kriegerDougherty;\n"
                                "    kriegerDoughertyCoeffs { phiMax 0.64; intrinsicViscosity 2.5; }\n" + k, 1),
         ["are alternatives", "demProperties"]),
        # the two numerics options of the fluid side (pEqn.H, UEqn.H): words from a fixed list
        (lambda s: s.replace(k, "    forceDiscretisation faces;\n" + k, 1),
         ["forceDiscretisation 'faces' is not allowed (one of: cell, face)", "demProperties"]),
        (lambda s: s.replace(k, "    ddtCorrWeight on;\n" + k, 1),
         ["ddtCorrWeight 'on' is not allowed (one of: one, alpha)", "demProperties"]),
        # the viscous force is model A's (model B would return it with alpha-weighted stress);
        # contacts is a oneWay key; the lift needs a curvedDuct wall (coupledDuct's is removed)
        (lambda s: s.replace(k, "    viscousForce on;\n" + k, 1).replace("volumeAveragedModel A;", "volumeAveragedModel B;"),
         ["viscousForce on is for volumeAveragedModel A", "demProperties"]),
        (lambda s: s.replace(k, "    contacts yes;\n" + k, 1),
         ["key 'contacts' is for mode oneWay", "demProperties"]),
        # the walls' hindered mobility: a fixed list of names, and oneWay only (the exchange
        # carries one drag coefficient per particle)
        (lambda s: s.replace(k, "    wallCorrection brenner;\n" + k, 1),
         ["wallCorrection 'brenner' is not allowed (one of: none, faxenBrenner)", "demProperties"]),
        (lambda s: s.replace(k, "    wallCorrection faxenBrenner;\n" + k, 1),
         ["wallCorrection faxenBrenner is for mode oneWay", "demProperties"]),
        # in oneWay it needs the section of exactly one curvedDuct wall (coupledDuct's is removed)
        (lambda s: s.replace(k, "    wallCorrection faxenBrenner;\n" + k, 1)
                    .replace("mode                fourWay;", "mode                oneWay;")
                    .replace("fourWayCoeffs", "oneWayCoeffs")
                    .replace("type        curvedDuct;", "type        plane; point (0 0 0); normal (0 0 1);")
                    .replace("        centre      (0 0 0);\n        innerRadius $_ri;\n        outerRadius $_ro;\n"
                             "        zBottom     0;\n        zTop        $_h;\n", ""),
         ["coupling.oneWayCoeffs.wallCorrection faxenBrenner needs the duct's section",
          "exactly one walls entry of type curvedDuct (found 0)", "demProperties"]),
        (lambda s: s.replace(k, "    inertialLift coefficientTable;\n    coefficientTableCoeffs { position (0 0.5);"
                                " fL (0 0.1); reRange (0 100); sizeRatioRange (0 1); aspectRatioRange (1 2);"
                                " source \"test\"; }\n" + k, 1)
                    .replace("type        curvedDuct;", "type        plane; point (0 0 0); normal (0 0 1);")
                    .replace("        centre      (0 0 0);\n        innerRadius $_ri;\n        outerRadius $_ro;\n"
                             "        zBottom     0;\n        zTop        $_h;\n", ""),
         ["coupling.fourWayCoeffs.inertialLift", "exactly one walls entry of type curvedDuct", "demProperties"]),
        # d(alpha)/dt: on, off or the particles' continuity (solidFlux); the streamwise average
        # does not carry the particle stress, so the two are refused together
        (lambda s: re.sub(r"ddtAlpha\s+on;", "ddtAlpha sideways;", s, count=1),
         ["ddtAlpha 'sideways' is not allowed (one of: on, off, yes, no, solidFlux)", "demProperties"]),
        (lambda s: s.replace(k, "    streamwiseAverage on;\n    stresslet on;\n" + k, 1),
         ["streamwiseAverage on is not allowed with stresslet on", "demProperties"]),
        # the energy budget is deanDemRun's; a coupled case asking for it is refused by key
        (lambda s: s.replace("    vtk                 yes;", "    vtk                 yes;\n    energy yes;", 1),
         ["output.energy", "demProperties"]),
    ]
    # the coupled pressure corrector is written for Euler (or a steady state): another ddt
    # scheme is refused, naming system/fvSchemes (an edit of that file, not of demProperties)
    cases.append((None, ["ddt scheme 'backward'", "fvSchemes", "allowed Euler, steadyState"]))
    ok = True
    for edit, texts in cases:
        prepare(work, 1, edit)
        if edit is None:
            fs = os.path.join(work, "system", "fvSchemes")
            text, n = re.subn(r"ddtSchemes\s*\{\s*default\s+Euler;\s*\}", "ddtSchemes { default backward; }",
                              open(fs).read())
            if n != 1:
                sys.exit("coupledDuct.py: no 'ddtSchemes { default Euler; }' in " + fs)
            open(fs, "w").write(text)
        rc = run([deanfoam()], work, "log.deanFoam", check=False)
        log = open(os.path.join(work, "log.deanFoam")).read()
        ok = ok and rc != 0 and all(t in log for t in texts)
        print(log[log.find("FOAM FATAL"):][:400])
    print("bad input: " + ("PASS" if ok else "FAIL"))
    return ok


# Two cells of the coupledDuct material touching (centres 12 um apart, diameter 12 um) along
# y at x = 978 um, z = 19 um, around y = 978 um tan(4 deg) = 68.39 um: phi = 3.65 and 4.35
# degrees, across the cut of two angular slabs (a lattice block of one 12 um cube holds one
# site at its centre). They start towards each other at 0.05 m/s: drag stops that within
# tau_p = 8 us, after an approach of ~0.8 um, so they collide across the cut at once.
PAIR_BLOCK = """
    pairA
    {
        type        lattice;
        material    cell;
        latticeCoeffs { lo (972e-6 56.39e-6 13e-6); hi (984e-6 68.39e-6 25e-6); spacing 12e-6; diameter 12e-6; jitter 0; seed 2; }
        velocity    uniform;
        uniformCoeffs { value (0 0.05 0); }
    }
    pairB
    {
        type        lattice;
        material    cell;
        latticeCoeffs { lo (972e-6 68.39e-6 13e-6); hi (984e-6 80.39e-6 25e-6); spacing 12e-6; diameter 12e-6; jitter 0; seed 3; }
        velocity    uniform;
        uniformCoeffs { value (0 -0.05 0); }
    }
"""


def only_pair(text):
    # The case's lattice block replaced by the pair.
    i = text.index("    cells\n")
    k = text.index("\n    }\n", text.index("uniformCoeffs", i)) + len("\n    }\n")
    return text[:i] + PAIR_BLOCK.lstrip("\n") + text[k:]


def read_vtp(path):
    """id -> (position, velocity) from a particles_*.vtp of dem/io (raw appended data, UInt64 sizes)."""
    data = open(path, "rb").read()
    head = data[:data.index(b"<AppendedData")].decode()
    raw = data[data.index(b"_", data.index(b"<AppendedData")) + 1:]
    n = int(re.search(r'NumberOfPoints="(\d+)"', head).group(1))

    def array(name, fmt, comps):
        off = int(re.search(r'Name="%s"[^>]*offset="(\d+)"' % name, head).group(1))
        size = struct.unpack_from("<Q", raw, off)[0]
        vals = struct.unpack_from("<%d%s" % (size // struct.calcsize(fmt), fmt), raw, off + 8)
        return [vals[comps * k:comps * k + comps] for k in range(n)]
    ids = [v[0] for v in array("id", "i", 1)]
    x = array("Points", "d", 3)
    v = array("velocity", "d", 3)
    return {i: (x[k], v[k]) for k, i in enumerate(ids)}


def last_vtp(work):
    files = sorted(f for f in os.listdir(os.path.join(work, "VTK")) if f.endswith(".vtp"))
    return read_vtp(os.path.join(work, "VTK", files[-1]))


def pair(work):
    steps = 5
    prepare(work + "/serial", steps, only_pair)
    prepare(work + "/parallel", steps, only_pair)
    solve(work + "/serial", 1)
    rows = solve(work + "/parallel", 2)
    s, p = last_vtp(work + "/serial"), last_vtp(work + "/parallel")
    a, b = 0, 1
    ok = len(s) == len(p) == 2 and rows[0]["owned"] == [1, 1]
    dv = max(abs(x - y) for i in (a, b) for x, y in zip(s[i][1], p[i][1]))
    speed = max(max(abs(c) for c in s[i][1]) for i in (a, b))
    # The contact held them apart: measured -0.025 um with it, -0.74 um without (twoWay),
    # and their velocities then differ by 6.7e-4 m/s, 1e8 times the tolerance below.
    gap = math.dist(s[a][0], s[b][0]) - 12e-6
    # Tolerance 1e-10 of their speed: the runs differ by summation order only (the
    # parallel check's reasoning); a contact force missing on one side, or applied twice,
    # changes their velocities at the 1e-3 m/s of the collision.
    ok = ok and dv <= 1e-10 * speed and gap > -0.1e-6
    print(f"pair across the processor cut: {len(s)} particles, owned per processor {rows[0]['owned']} at the start; ids {a}, {b} at phi"
          f" {[round(math.degrees(math.atan2(s[i][0][1], s[i][0][0])), 3) for i in (a, b)]} deg after {steps} steps;"
          f" surface gap {gap * 1e6:.4f} um (serial); max |v (np 2) - v (serial)| = {dv:.3e} m/s"
          f" ({dv / speed:.3e} of {speed:.4e} m/s)")
    print("pair: " + ("PASS" if ok else "FAIL"))
    return ok


def set_control(work, **entries):
    cd = os.path.join(work, "system", "controlDict")
    s = open(cd).read()
    for k, v in entries.items():
        s = re.sub(r"\n%s\s+[^;]+;" % k, "\n%-15s %s;" % (k, v), s)
    open(cd, "w").write(s)


def restart(work):
    # Written every 5 steps, binary, 17 digits: a restart reads back exactly what the
    # uninterrupted run held (ascii at writePrecision 12 differed by 1e-15..4e-14 here).
    exact = dict(writeInterval="5", writeFormat="binary", writePrecision="17")
    prepare(work + "/whole", 10)
    set_control(work + "/whole", **exact)
    whole = solve(work + "/whole", 1)
    ok = len(whole) == 10
    scale = max(max(abs(x) for x in r["v"]) for r in whole)
    results = []
    pairs = [tuple(int(x) for x in p.split(":")) for p in os.environ.get("RESTART_PAIRS", "1:1,2:1,1:2").split(",")]
    for first, second in pairs:
        w = f"{work}/np{first}to{second}"
        prepare(w, 5)
        set_control(w, **exact)
        solve(w, first)
        if first == second:
            pass
        elif first > 1:
            run(["reconstructPar", "-latestTime"], w, "log.reconstructPar")
        else:
            run([sys.executable, os.path.join(REPO, "scripts", "flow", "angularDecomposition.py"), ".", str(second)],
                w, "log.angularDecomposition")
            run(["decomposePar", "-force", "-latestTime"], w, "log.decomposePar")
        ckpt = os.path.isfile(os.path.join(w, "0.0005", "particles.ckpt"))
        set_control(w, startFrom="latestTime", endTime="1e-3")
        if second > 1:
            run(["mpirun", "-np", str(second), deanfoam(), "-parallel"], w, "log.deanFoam")
        else:
            run([deanfoam()], w, "log.deanFoam")
        after = stats(os.path.join(w, "log.deanFoam"))
        restarted = "particles restarted from" in open(os.path.join(w, "log.deanFoam")).read()
        diffs = [max(abs(a - b) for a, b in zip(rw["v"], ra["v"])) for rw, ra in zip(whole[5:], after)]
        counts = all(sum(r["owned"]) == sum(whole[0]["owned"]) for r in after) and len(after) == 5
        # Every step after the restart within 1e-10 of the velocity scale: the runs differ by
        # summation order only (another processor count; the parallel check's tolerance), and
        # round-off stays below 1e-13 over 5 steps (measured <= 5e-14; serial 1 -> 1 0). A
        # state the restart does not restore fails by orders of magnitude: the response
        # field started from zero gave 1.8e-5 from the second step, the processor patches
        # as decomposePar leaves them 5.7e-5 at the first.
        bound = 1e-10
        good = ckpt and restarted and counts and all(x <= bound * scale for x in diffs)
        print(f"restart np {first} -> np {second} at t = 5e-4 s: checkpoint written {ckpt}, read {restarted},"
              f" {len(after)} steps after it, particles kept {counts}; |mean v_p - uninterrupted| after the"
              f" restart, relative to {scale:.4e} m/s: " + ", ".join(f"{d / scale:.2e}" for d in diffs))
        results.append(good)
    ok = ok and all(results)
    print("restart: " + ("PASS" if ok else "FAIL"))
    return ok


def bad_decomposition(work):
    # hierarchical (2 1 1) splits the sector across its width (x ~ r): not angular slabs.
    prepare(work, 1)
    d = os.path.join(work, "system", "decomposeParDict")
    open(d, "w").write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                       "    object decomposeParDict;\n}\nnumberOfSubdomains 2;\nmethod hierarchical;\n"
                       "coeffs\n{\n    n (2 1 1);\n    order xyz;\n}\n")
    run(["decomposePar", "-force"], work, "log.decomposePar")
    rc = run(["mpirun", "-np", "2", deanfoam(), "-parallel"], work, "log.deanFoam", check=False)
    log = open(os.path.join(work, "log.deanFoam")).read()
    ok = (rc != 0 and "the fluid decomposition (system/decomposeParDict) is not slabs along the angle about the"
          " rotational sector's axis" in log and "Allowed: angular slabs, method manual" in log)
    print(log[log.find("FOAM FATAL"):][:900])
    print(f"bad decomposition: exit code {rc}")
    print("bad decomposition: " + ("PASS" if ok else "FAIL"))
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("check", choices=["conservation", "parallel", "pair", "restart", "badInput", "badDecomposition",
                                      "log"])
    ap.add_argument("work")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--steps", type=int, default=20)
    a = ap.parse_args()
    os.makedirs(os.path.dirname(os.path.abspath(a.work)), exist_ok=True)
    if a.check == "log":
        ok = check_log(a.work)
    elif a.check == "conservation":
        ok = conservation(a.work, a.np, a.steps)
    elif a.check == "parallel":
        ok = parallel(a.work, a.steps)
    elif a.check == "pair":
        ok = pair(a.work)
    elif a.check == "restart":
        ok = restart(a.work)
    elif a.check == "badDecomposition":
        ok = bad_decomposition(a.work)
    else:
        ok = bad_input(a.work)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
