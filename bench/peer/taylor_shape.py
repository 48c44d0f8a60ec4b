#!/usr/bin/env python3
"""Final shape of a planar Taylor bar: its length and the foot's width at the wall.

The bar's axis is y, the wall is below it (PySPH's example: bar above y = 0,
moving in -y; hefp's planar scenarios: the same orientation). From the
particle positions of one output:

    length      = (y_max - y_min) + dx      (particle centres, plus one spacing)
    foot width  = (x_max - x_min) + dx      over the particles in the bottom
                                            `--foot-layers` layers (default 2),
                                            i.e. with y < y_min + 2 dx
    max width   = (x_max - x_min) + dx      over all particles

(+ dx, since each particle stands for a dx by dx cell; the centre-to-centre
numbers are printed too). A half-bar run (symmetry plane at x = X0, give
`--half X0`) reports widths as 2 (x_max - X0) + dx.

Usage:
    taylor_shape.py FILE [--initial FILE0] [--dx DX] [--array bar]
                         [--material M] [--half X0] [--foot-layers N] [--json]

FILE: a PySPH output (.npz; particle array `--array`, default 'bar') or a hefp
output (.vtp; optionally only particles whose 'material [-]' equals M).
dx: given, else from the initial file, else the median nearest-neighbour
distance of the top half of the bar (which stays near its initial spacing).
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sedov_error import print_result, read_vtp  # noqa: E402


def read_positions(path, array="bar", material=None):
    """(x, y, v_y or None, t or None) of the bar's particles."""
    if path.endswith(".npz"):
        d = np.load(path, allow_pickle=True)
        a = d["particles"][()][array]["arrays"]
        t = float(d["solver_data"][()]["t"])
        return np.asarray(a["x"]), np.asarray(a["y"]), np.asarray(a["v"]), t
    if path.endswith(".vtp"):
        a = read_vtp(path)
        pts = a["Points"]
        keep = np.ones(len(pts), bool)
        if material is not None and "material [-]" in a:
            keep = np.asarray(a["material [-]"]) == material
        vel = a.get("velocity [m/s]")
        vy = None if vel is None else np.asarray(vel)[keep, 1]
        t = float(a["TimeValue"][0]) if "TimeValue" in a else None
        return pts[keep, 0], pts[keep, 1], vy, t
    raise ValueError("expected a .npz (PySPH) or .vtp (hefp) file: %s" % path)


def nn_spacing(x, y):
    """Median nearest-neighbour distance (O(N log N) via a sort on x, N small)."""
    pts = np.column_stack([x, y])
    n = len(pts)
    if n < 2:
        return float("nan")
    order = np.argsort(pts[:, 0])
    p = pts[order]
    best = np.full(n, np.inf)
    # Compare with the next k points in x order: exact enough for lattices.
    for k in range(1, min(n, 64)):
        d = np.hypot(p[k:, 0] - p[:-k, 0], p[k:, 1] - p[:-k, 1])
        best[k:] = np.minimum(best[k:], d)
        best[:-k] = np.minimum(best[:-k], d)
    return float(np.median(best))


def shape(x, y, dx, half=None, foot_layers=2.0):
    ymin, ymax = float(y.min()), float(y.max())
    foot = y < ymin + foot_layers * dx

    def width(sel):
        if half is None:
            c = float(x[sel].max() - x[sel].min())
        else:
            c = 2.0 * float(x[sel].max() - half)
        return c, c + dx

    fc, fw = width(foot)
    mc, mw = width(np.ones_like(x, bool))
    return {
        "particles": int(x.size), "dx": dx,
        "y_min": ymin, "y_max": ymax,
        "length_centres": ymax - ymin, "length": ymax - ymin + dx,
        "foot_width_centres": fc, "foot_width": fw,
        "max_width_centres": mc, "max_width": mw,
    }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("file")
    p.add_argument("--initial", help="the initial output, for dx and the initial shape")
    p.add_argument("--dx", type=float)
    p.add_argument("--array", default="bar", help="PySPH particle array name")
    p.add_argument("--material", type=float, help="hefp: keep only this 'material [-]' value")
    p.add_argument("--half", type=float, help="half-bar run: the symmetry plane's x")
    p.add_argument("--foot-layers", type=float, default=2.0)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)

    x, y, vy, t = read_positions(a.file, a.array, a.material)
    init = None
    if a.initial:
        x0, y0, _, _ = read_positions(a.initial, a.array, a.material)
    dx = a.dx
    if dx is None:
        if a.initial:
            dx = nn_spacing(x0, y0)
        else:
            top = y > 0.5 * (y.min() + y.max())
            dx = nn_spacing(x[top], y[top])
    res = shape(x, y, dx, a.half, a.foot_layers)
    res["t"] = t
    res["file"] = a.file
    if vy is not None:
        res["mean_vy"] = float(np.mean(vy))
    if a.initial:
        init = shape(x0, y0, dx, a.half, a.foot_layers)
        res["initial_length"] = init["length"]
        res["initial_width"] = init["max_width"]
        res["length_ratio"] = res["length"] / init["length"]
        res["foot_ratio"] = res["foot_width"] / init["max_width"]
    print_result(res, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
