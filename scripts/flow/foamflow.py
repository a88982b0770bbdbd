"""Shared helpers for the flow cases (foamCases/straightDuct, curvedDuct, ...).

Reading OpenFOAM ascii fields, the analytic straight-duct solution, the
curved-duct cross-section in (r, z) coordinates, and the conventions:

  D_h = 2 w h / (w + h),  Re = Ubar D_h / nu,  De = Re sqrt(D_h / (2 R))

(the spiral-sorting convention; some duct papers use Re sqrt(D_h/R)).
Run with /usr/bin/python3 (Debian's numpy and matplotlib).
"""
import math
import os
import re
import subprocess

import numpy as np

FOAM_ENV = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))


def hydraulic_diameter(w, h):
    return 2.0 * w * h / (w + h)


def dean_number(Re, w, h, R):
    """De = Re sqrt(D_h/(2R)) (flow-validation.md conventions)."""
    return Re * math.sqrt(hydraulic_diameter(w, h) / (2.0 * R))


def read_parameters(path):
    """Plain `key value;` entries of a ductParameters file (numbers only;
    #eval lines are skipped)."""
    out = {}
    for line in open(path):
        line = line.split("//")[0].strip()
        m = re.match(r"^([A-Za-z_]\w*)\s+([-+0-9.eE]+)\s*;", line)
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


def set_parameters(path, **values):
    """Rewrites `key value;` lines of a ductParameters file."""
    s = open(path).read()
    for k, v in values.items():
        s, n = re.subn(r"(?m)^(%s\s+)[-+0-9.eE]+(\s*;)" % re.escape(k), r"\g<1>%s\g<2>" % repr(v), s)
        if n != 1:
            raise KeyError("%s: no single entry '%s'" % (path, k))
    open(path, "w").write(s)


def time_dirs(case):
    ts = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            ts.append((t, d))
    return [d for _, d in sorted(ts)]


def latest_time(case):
    ts = time_dirs(case)
    if not ts:
        raise RuntimeError("%s: no time directories" % case)
    return ts[-1]


def read_field(path):
    """internalField of a volScalarField/volVectorField file, ascii or binary (the header's
    format; double precision, as this project's OpenFOAM is built), as a numpy array (n,) or
    (n, 3)."""
    raw = open(path, "rb").read()
    m = re.search(rb"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", raw)
    if not m:
        raise RuntimeError("%s: no nonuniform internalField (run long enough)" % path)
    kind, n = m.group(1).decode(), int(m.group(2))
    if re.search(rb"\bformat\s+binary\s*;", raw[: m.start()]):
        arch = re.search(rb'\barch\s+"([^"]*)"', raw[: m.start()])
        if arch and (b"LSB" not in arch.group(1) or b"scalar=64" not in arch.group(1)):
            raise RuntimeError("%s: binary field with arch %s: only little-endian doubles (LSB, scalar=64) are read"
                               % (path, arch.group(1).decode()))
        k = 1 if kind == "scalar" else 3
        vals = np.frombuffer(raw[m.end(): m.end() + 8 * k * n], dtype="<f8")
        if vals.size != k * n or raw[m.end() + 8 * k * n: m.end() + 8 * k * n + 1] != b")":
            raise RuntimeError("%s: binary internalField of %d %ss is truncated" % (path, n, kind))
        return vals.copy() if k == 1 else vals.reshape(n, 3).copy()
    s = raw.decode()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", s)
    body = s[m.end():]
    if kind == "scalar":
        vals = np.array(body.split(None, n)[:n], dtype=float)
        return vals
    txt = body[: body.index("\n)")]
    vals = np.array(re.findall(r"[-+0-9.eE]+", txt), dtype=float)
    if vals.size != 3 * n:
        raise RuntimeError("%s: expected %d vectors, read %d numbers" % (path, n, vals.size))
    return vals.reshape(n, 3)


def cell_centres(case, time):
    """Cell centres (postProcess -func writeCellCentres writes <time>/C)."""
    p = os.path.join(case, time, "C")
    if not os.path.exists(p):
        subprocess.run(["postProcess", "-case", case, "-func", "writeCellCentres", "-time", time],
                       check=True, env=FOAM_ENV, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return read_field(p)


def read_history(case):
    """postProcessing/deanFoam.dat written by deanFoam: columns time, wall s,
    G, Ubar before correction, max|dU|/Ubar, Courant."""
    return np.loadtxt(os.path.join(case, "postProcessing", "deanFoam.dat"), ndmin=2)


def solver_log_converged(case, log="log.deanFoam"):
    txt = open(os.path.join(case, log)).read()
    return "developed flow reached" in txt


# --- White, Viscous Fluid Flow (3rd ed. 2006), Eq. 3-48 ----------------------
# Fully developed laminar flow in a rectangular duct -a <= y <= a, -b <= z <= b
# driven by the kinematic gradient G = -(1/rho) dp/dx:
#   u = 16 a^2 G/(nu pi^3) sum_{i=1,3,5..} (-1)^((i-1)/2)
#         [1 - cosh(i pi z/2a)/cosh(i pi b/2a)] cos(i pi y/2a)/i^3
#   Q = 4 b a^3 G/(3 nu) [1 - 192 a/(pi^5 b) sum_{i=1,3,5..} tanh(i pi b/2a)/i^5]

def duct_velocity(y, z, a, b, G, nu, nterms=200):
    y = np.asarray(y, float)
    z = np.asarray(z, float)
    u = np.zeros(np.broadcast(y, z).shape)
    for k in range(nterms):
        i = 2 * k + 1
        arg_b = i * math.pi * b / (2 * a)
        # cosh ratio written with exponentials so large i does not overflow
        ratio = np.exp(i * math.pi * (np.abs(z) - b) / (2 * a)) * (1 + np.exp(-i * math.pi * np.abs(z) / a)) / (1 + math.exp(-2 * arg_b))
        u += (-1) ** k * (1 - ratio) * np.cos(i * math.pi * y / (2 * a)) / i ** 3
    return 16 * a * a * G / (nu * math.pi ** 3) * u


def duct_bulk_velocity(a, b, G, nu, nterms=200):
    s = sum(math.tanh((2 * k + 1) * math.pi * b / (2 * a)) / (2 * k + 1) ** 5 for k in range(nterms))
    Q = 4 * b * a ** 3 * G / (3 * nu) * (1 - 192 * a / (math.pi ** 5 * b) * s)
    return Q / (4 * a * b)


# --- curved sector: cross-section in (r, z) -----------------------------------

def cylindrical(C, U):
    """Radius, height, axial (azimuthal) and secondary (u_r, u_z) velocity
    about the z axis (the curved cases' axis)."""
    x, y, z = C[:, 0], C[:, 1], C[:, 2]
    r = np.hypot(x, y)
    er = np.stack([x / r, y / r], axis=1)
    ur = U[:, 0] * er[:, 0] + U[:, 1] * er[:, 1]
    ut = -U[:, 0] * er[:, 1] + U[:, 1] * er[:, 0]
    return r, z, ut, ur, U[:, 2]


def section_grid(r, z, *fields, decimals=9):
    """Averages cell values over the azimuthal cells into a (nz, nr) grid."""
    rk = np.round(r, decimals)
    zk = np.round(z, decimals)
    rs = np.unique(rk)
    zs = np.unique(zk)
    ir = np.searchsorted(rs, rk)
    iz = np.searchsorted(zs, zk)
    out = []
    cnt = np.zeros((zs.size, rs.size))
    np.add.at(cnt, (iz, ir), 1)
    for f in fields:
        g = np.zeros((zs.size, rs.size))
        np.add.at(g, (iz, ir), f)
        out.append(g / cnt)
    return (rs, zs) + tuple(out)


def peak_position(x, f):
    """Sub-cell position of the maximum of samples f(x) (parabola through the
    largest sample and its neighbours)."""
    i = int(np.argmax(f))
    if i == 0 or i == len(f) - 1:
        return x[i]
    x0, x1, x2 = x[i - 1], x[i], x[i + 1]
    f0, f1, f2 = f[i - 1], f[i], f[i + 1]
    A = np.array([[x0 * x0, x0, 1], [x1 * x1, x1, 1], [x2 * x2, x2, 1]])
    c = np.linalg.solve(A, [f0, f1, f2])
    return -c[1] / (2 * c[0]) if c[0] < 0 else x1


def verdict(ok, name):
    print("%s: %s" % (name, "PASS" if ok else "FAIL"))
    return 0 if ok else 1
