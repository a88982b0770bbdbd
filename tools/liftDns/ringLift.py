#!/usr/bin/env python3
"""The focusing ring of a square-duct coefficientMap block and the lift along it.

For each angle theta from the face-centre line (0) to the diagonal (45 deg) it finds the radius r
(over the half-side) where the radial component of the map's lift vanishes (the ring the particles
reach first), and prints the component along the ring there: f_theta > 0 pushes towards the
diagonal, < 0 towards the face centre. The face-centred focus (flow-validation item 8) needs
f_theta < 0 on the whole ring between the face centre and the diagonal; a sign change is a fixed
point off the face centre. The interpolation is bilinear on the grid, as dem/fluid/InertialLift.cpp.
Usage: ringLift.py MAP.block [N_ANGLES]
"""
import math
import re
import sys


def read_block(path):
    text = open(path).read()

    def vec(key):
        m = re.search(key + r"\s*\(([^)]*)\)", text)
        if not m:
            sys.exit(f"{path}: no '{key} (...)' entry (a coefficientMap block is needed)")
        return [float(x) for x in m.group(1).split()]

    return vec("positionS"), vec("positionT"), vec("fS"), vec("fT")


def bilinear(xs, xt, f, s, t):
    def cell(x, v):
        i = max(0, min(len(x) - 2, next((k for k in range(len(x) - 1) if v <= x[k + 1]), len(x) - 2)))
        return i, (v - x[i]) / (x[i + 1] - x[i])

    i, a = cell(xs, s)
    j, b = cell(xt, t)
    n = len(xt)
    g = lambda ii, jj: f[ii * n + jj]
    return (1 - a) * (1 - b) * g(i, j) + a * (1 - b) * g(i + 1, j) + (1 - a) * b * g(i, j + 1) + a * b * g(i + 1, j + 1)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    xs, xt, fs, ft = read_block(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    rmax = min(xs[-1], xt[-1])
    print("theta_deg, r_ring, s, t, f_theta (>0: towards the diagonal)")
    for k in range(n + 1):
        th = math.radians(45.0 * k / n)
        c, si = math.cos(th), math.sin(th)

        def radial(r):
            s, t = r * c, r * si
            return bilinear(xs, xt, fs, s, t) * c + bilinear(xs, xt, ft, s, t) * si

        # outermost sign change + -> - of the radial lift (the stable ring), scanning inwards
        r_hi, r_ring = min(rmax / max(c, si), 0.95), None
        steps = 400
        prev_r, prev_f = r_hi, radial(r_hi)
        for m in range(1, steps + 1):
            r = r_hi * (1 - m / steps)
            fr = radial(r)
            if fr > 0 and prev_f <= 0:
                lo, hi = r, prev_r
                for _ in range(60):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if radial(mid) > 0 else (lo, mid)
                r_ring = 0.5 * (lo + hi)
                break
            prev_r, prev_f = r, fr
        if r_ring is None:
            print(f"{math.degrees(th):6.2f}, no ring (radial lift has no + to - zero)")
            continue
        s, t = r_ring * c, r_ring * si
        fth = -bilinear(xs, xt, fs, s, t) * si + bilinear(xs, xt, ft, s, t) * c
        print(f"{math.degrees(th):6.2f}, {r_ring:.4f}, {s:.4f}, {t:.4f}, {fth:+.5f}")


if __name__ == "__main__":
    main()
