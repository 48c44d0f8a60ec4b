#!/usr/bin/env python3
"""Exact Sedov-Taylor blast solution and the L1 density error of a particle run.

The exact solution is Sedov's closed form for a point explosion in a uniform,
cold gas (ambient density ``rho0``, energy ``E``, adiabatic index ``gamma``)
in planar (j=1), cylindrical (j=2: a 2D planar run, E per unit length) or
spherical (j=3) geometry, in the parametrisation of Kamm & Timmes, "On
efficient generation of numerically robust Sedov solutions", LA-UR-07-2849
(2007), standard case (uniform ambient density, omega = 0). The similarity
constant xi0 in R(t) = xi0 (E t^2 / rho0)^(1/(j+2)) comes from the energy
integral, evaluated numerically (``check`` prints it against textbook values).

The error of a run is measured on particles, so that it applies to PySPH's
.npz output and to hefp's .vtp output alike:

    L1 = sum_i |rho_i - rho_exact(r_i)| / sum_i rho_exact(r_i)

over all particles with r_i < 1.2 R(t) (r measured from the blast centre).
This is mean |rho - rho_exact| / mean rho_exact over those particles. Because
the particles have (nearly) equal masses it is a mass-weighted norm; a
second, area-weighted number from radial bins is printed as well
(``L1_binned``: the bin-averaged particle density against the exact profile
averaged over the same bin, weighted by annulus area).

Usage:
    sedov_error.py FILE [--t T] [--E E] [--rho0 RHO0] [--gamma G] [--j J]
                   [--center X Y] [--json]
    sedov_error.py --check

FILE is a PySPH output (.npz, array 'fluid'), a hefp output (.vtp, field
'rho [kg/m^3]'), or a text/CSV file with columns r, rho (or x, y, rho). The time
is read from the file where it holds one (PySPH solver_data, VTK TimeValue).
As a module: ``exact_density(r, t, ...)`` and ``l1_error(r, rho, t, ...)``.
"""

import argparse
import base64
import json
import math
import re
import sys
import zlib

import numpy as np


# ---------------------------------------------------------------------------
# Exact solution
# ---------------------------------------------------------------------------

class Sedov:
    """Self-similar Sedov solution, standard case, omega = 0.

    After construction: ``xi0`` (similarity constant), ``alpha`` (energy
    integral, E = alpha rho0 R^(j+2) / t^2), and ``profile(lam)`` giving
    (rho/rho2, u/u2, p/p2) at lam = r / R.
    """

    def __init__(self, gamma, j=2, npts=20001):
        g = float(gamma)
        w = 0.0
        self.gamma, self.j = g, j
        jw = j + 2.0 - w
        a = jw * (g + 1.0) / 4.0
        b = (g + 1.0) / (g - 1.0)
        c = jw * g / 2.0
        d = jw * (g + 1.0) / (jw * (g + 1.0) - 2.0 * (2.0 + j * (g - 1.0)))
        e = (2.0 + j * (g - 1.0)) / 2.0
        denom = j * (2.0 - g) - w
        if abs(denom) < 1e-12:
            raise ValueError("singular case j(2-gamma) = omega is not handled")
        a0 = 2.0 / jw
        a2 = -(g - 1.0) / (2.0 * (g - 1.0) + j - g * w)
        a1 = jw * g / (2.0 + j * (g - 1.0)) * (2.0 * (j * (2.0 - g) - w) / (g * jw * jw) - a2)
        a3 = (j - w) / (2.0 * (g - 1.0) + j - g * w)
        a4 = jw * (j - w) / denom * a1
        a5 = (w * (1.0 + g) - 2.0 * j) / denom
        v0 = 2.0 / (jw * g)          # centre (lam -> 0)
        v2 = 4.0 / (jw * (g + 1.0))  # shock (lam = 1)
        # v from the centre to the shock, clustered at the centre where lam
        # varies as a power of (v - v0).
        s = np.linspace(0.0, 1.0, npts)
        s = s[1:]
        v = v0 + (v2 - v0) * s ** 6
        x1 = a * v
        x2 = b * (c * v - 1.0)
        x3 = d * (1.0 - e * v)
        x4 = b * (1.0 - c * v / g)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            lam = x1 ** (-a0) * x2 ** (-a2) * x3 ** (-a1)
            f = x1 * lam
            gg = x1 ** (a0 * w) * x2 ** (a3 + a2 * w) * x3 ** (a4 + a1 * w) * x4 ** a5
            hh = x1 ** (a0 * j) * x3 ** (a4 + a1 * (w - 2.0)) * x4 ** (1.0 + a5)
        lam = np.concatenate([[0.0], lam])
        f = np.concatenate([[0.0], f])
        gg = np.concatenate([[0.0 if a3 > 0 else gg[0]], gg])
        hh = np.concatenate([[hh[0]], hh])
        order = np.argsort(lam)
        self.lam, self.f, self.g, self.h = lam[order], f[order], gg[order], hh[order]
        # Energy integral, in units where rho0 = 1, R = 1, t = 1:
        # dR/dt = 2/(j+2); u2 = 2/(g+1) dR/dt; rho2 = b; p2 = 2/(g+1) (dR/dt)^2.
        drdt = 2.0 / (j + 2.0)
        u2 = 2.0 / (g + 1.0) * drdt
        rho2 = b
        p2 = 2.0 / (g + 1.0) * drdt ** 2
        dens = rho2 * self.g * 0.5 * (u2 * self.f) ** 2 + p2 * self.h / (g - 1.0)
        area = {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}[j]
        integrand = area * self.lam ** (j - 1) * dens
        self.alpha = float(np.sum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(self.lam)))
        self.xi0 = self.alpha ** (-1.0 / (j + 2.0))

    def shock_radius(self, t, E=1.0, rho0=1.0):
        return self.xi0 * (E * t * t / rho0) ** (1.0 / (self.j + 2.0))

    def density(self, r, t, E=1.0, rho0=1.0):
        """Exact density at radius r (array) and time t."""
        r = np.asarray(r, dtype=float)
        R = self.shock_radius(t, E, rho0)
        lam = r / R
        rho = np.full_like(r, rho0)
        inside = lam < 1.0
        b = (self.gamma + 1.0) / (self.gamma - 1.0)
        rho[inside] = rho0 * b * np.interp(lam[inside], self.lam, self.g)
        return rho


_CACHE = {}


def sedov(gamma, j=2):
    key = (float(gamma), int(j))
    if key not in _CACHE:
        _CACHE[key] = Sedov(gamma, j)
    return _CACHE[key]


def exact_density(r, t, E=1.0, rho0=1.0, gamma=5.0 / 3.0, j=2):
    return sedov(gamma, j).density(r, t, E, rho0)


def l1_error(r, rho, t, E=1.0, rho0=1.0, gamma=5.0 / 3.0, j=2, rcut=1.2, nbins=60):
    """Errors of a particle density profile (r, rho) against the exact solution.

    Returns a dict: L1 (particle, defined in the module doc), L1_binned
    (area-weighted from radial bins), shock radius, particle count used, and the
    peak density of the run and its radius against the exact peak (rho2 at R).
    """
    s = sedov(gamma, j)
    r = np.asarray(r, dtype=float)
    rho = np.asarray(rho, dtype=float)
    R = s.shock_radius(t, E, rho0)
    sel = r < rcut * R
    ex = s.density(r[sel], t, E, rho0)
    l1 = float(np.sum(np.abs(rho[sel] - ex)) / np.sum(ex)) if np.any(sel) else float("nan")
    # Binned, area-weighted.
    edges = np.linspace(0.0, rcut * R, nbins + 1)
    idx = np.digitize(r[sel], edges) - 1
    num = den = 0.0
    fine = np.linspace(0.0, 1.0, 41)
    for k in range(nbins):
        m = idx == k
        if not np.any(m):
            continue
        rr = edges[k] + (edges[k + 1] - edges[k]) * fine
        wt = rr ** (j - 1)
        exbin = float(np.sum(s.density(rr, t, E, rho0) * wt) / np.sum(wt))
        shell = edges[k + 1] ** j - edges[k] ** j
        num += abs(float(np.mean(rho[sel][m])) - exbin) * shell
        den += exbin * shell
    ipk = int(np.argmax(rho)) if rho.size else 0
    return {
        "t": float(t), "E": float(E), "rho0": float(rho0), "gamma": float(gamma), "j": int(j),
        "xi0": s.xi0, "shock_radius": R, "rcut": rcut * R,
        "particles_used": int(np.sum(sel)), "particles_total": int(r.size),
        "L1": l1, "L1_binned": float(num / den) if den > 0 else float("nan"),
        "peak_rho": float(rho[ipk]), "peak_r": float(r[ipk]),
        "exact_peak_rho": rho0 * (gamma + 1.0) / (gamma - 1.0),
    }


# ---------------------------------------------------------------------------
# Readers
# ---------------------------------------------------------------------------

def read_pysph_npz(path, array="fluid"):
    """(x, y, rho, t) from a PySPH .npz output."""
    d = np.load(path, allow_pickle=True)
    a = d["particles"][()][array]["arrays"]
    t = float(d["solver_data"][()]["t"])
    return np.asarray(a["x"]), np.asarray(a["y"]), np.asarray(a["rho"]), t


def _vtk_dtype(name):
    return {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4",
            "UInt64": "<u8", "UInt32": "<u4", "UInt8": "u1", "Int8": "i1"}[name]


def _decode_binary(raw, header_type, compressed, inline):
    """Bytes of one VTK XML binary block (base64 text when inline)."""
    hsize = 8 if header_type == "UInt64" else 4
    hdt = "<u8" if hsize == 8 else "<u4"

    def b64len(nbytes):
        return 4 * ((nbytes + 2) // 3)

    if inline:
        text = re.sub(r"\s+", "", raw.decode("ascii") if isinstance(raw, bytes) else raw)
        if not compressed:
            # Header and data encoded separately, or as one stream.
            n = int(np.frombuffer(base64.b64decode(text[: b64len(hsize)])[:hsize], hdt)[0])
            rest = base64.b64decode(text[b64len(hsize):])
            if len(rest) >= n:
                return rest[:n]
            return base64.b64decode(text)[hsize:hsize + n]
        first = base64.b64decode(text[: b64len(3 * hsize)])
        nb = int(np.frombuffer(first[:hsize], hdt)[0])
        hlen = (3 + nb) * hsize
        header = np.frombuffer(base64.b64decode(text[: b64len(hlen)])[:hlen], hdt)
        data = base64.b64decode(text[b64len(hlen):])
    else:  # appended raw
        if not compressed:
            n = int(np.frombuffer(raw[:hsize], hdt)[0])
            return raw[hsize:hsize + n]
        nb = int(np.frombuffer(raw[:hsize], hdt)[0])
        hlen = (3 + nb) * hsize
        header = np.frombuffer(raw[:hlen], hdt)
        data = raw[hlen:]
    sizes = header[3:3 + nb].astype(np.int64)
    out, pos = [], 0
    for sz in sizes:
        out.append(zlib.decompress(data[pos:pos + int(sz)]))
        pos += int(sz)
    return b"".join(out)


def read_vtp(path):
    """Dict name -> array of a VTK XML PolyData file ('Points' included,
    field data such as 'TimeValue' too). Handles ascii, inline binary and
    appended (raw or base64) data, zlib-compressed or not."""
    import xml.etree.ElementTree as ET
    blob = open(path, "rb").read()
    appended = b""
    m = re.search(rb"<AppendedData[^>]*encoding=\"(\w+)\"[^>]*>\s*_", blob)
    app_enc = None
    if m:
        app_enc = m.group(1).decode()
        start = m.end()
        end = blob.rfind(b"</AppendedData>")
        appended = blob[start:end]
        blob = blob[:m.start()] + b"<AppendedData/></VTKFile>"
    root = ET.fromstring(blob)
    header_type = root.get("header_type", "UInt32")
    compressed = root.get("compressor") is not None
    out = {}
    for da in root.iter("DataArray"):
        name = da.get("Name") or "Points"
        dt = _vtk_dtype(da.get("type"))
        fmt = da.get("format", "ascii")
        if fmt == "ascii":
            arr = np.array((da.text or "").split(), dtype=dt)
        elif fmt == "binary":
            arr = np.frombuffer(_decode_binary(da.text or "", header_type, compressed, True), dt)
        elif fmt == "appended":
            off = int(da.get("offset"))
            if app_enc == "base64":
                raise ValueError("appended base64 data is not supported; write raw or inline")
            arr = np.frombuffer(_decode_binary(appended[off:], header_type, compressed, False), dt)
        else:
            raise ValueError("unknown DataArray format %r" % fmt)
        nc = int(da.get("NumberOfComponents", "1"))
        if nc > 1:
            arr = arr.reshape(-1, nc)
        out[name] = arr
    return out


def read_hefp_vtp(path, field="rho [kg/m^3]"):
    """(x, y, rho, t) from a hefp .vtp output (t is None without TimeValue)."""
    a = read_vtp(path)
    pts = a["Points"]
    t = float(a["TimeValue"][0]) if "TimeValue" in a else None
    return pts[:, 0], pts[:, 1], np.asarray(a[field]), t


def read_any(path):
    """(x, y, rho, t) or (r, None, rho, t) for a text file of r, rho."""
    if path.endswith(".npz"):
        return read_pysph_npz(path)
    if path.endswith(".vtp"):
        return read_hefp_vtp(path)
    data = np.loadtxt(path, delimiter="," if path.endswith(".csv") else None, ndmin=2)
    if data.shape[1] == 2:
        return data[:, 0], None, data[:, 1], None
    return data[:, 0], data[:, 1], data[:, 2], None


# ---------------------------------------------------------------------------

def check():
    """The similarity constants against published values."""
    ok = True
    # (gamma, j, alpha) with E = alpha rho0 R^(j+2) / t^2: the energy
    # integrals tabulated by Kamm & Timmes (2007) and Sedov (1959), to the
    # digits given there; xi0 = alpha^(-1/(j+2)).
    ref = [
        (1.4, 2, 0.984),   # xi0 = 1.004
        (1.4, 3, 0.851),   # xi0 = 1.033
        (5.0 / 3.0, 3, 0.494),  # xi0 = 1.152
    ]
    for g, j, al in ref:
        s = Sedov(g, j)
        good = abs(s.alpha - al) < 1e-3
        ok &= good
        print("gamma=%.4f j=%d: xi0=%.5f alpha=%.5f (published alpha %.3f) %s"
              % (g, j, s.xi0, s.alpha, al, "ok" if good else "MISMATCH"))
    s = Sedov(5.0 / 3.0, 2)
    print("gamma=5/3 j=2 (PySPH sedov example): xi0=%.5f alpha=%.5f" % (s.xi0, s.alpha))
    return ok


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("file", nargs="?")
    p.add_argument("--t", type=float, help="time (default: from the file)")
    p.add_argument("--E", type=float, default=1.0, help="blast energy (per unit length in 2D)")
    p.add_argument("--rho0", type=float, default=1.0)
    p.add_argument("--gamma", type=float, default=5.0 / 3.0)
    p.add_argument("--j", type=int, default=2, help="1 planar, 2 cylindrical, 3 spherical")
    p.add_argument("--center", type=float, nargs=2, default=(0.0, 0.0))
    p.add_argument("--rcut", type=float, default=1.2, help="in units of the shock radius")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--check", action="store_true", help="check the exact solution and exit")
    a = p.parse_args(argv)
    if a.check:
        return 0 if check() else 1
    if not a.file:
        p.error("a FILE or --check is needed")
    x, y, rho, t = read_any(a.file)
    if a.t is not None:
        t = a.t
    if t is None:
        p.error("the file holds no time: give --t")
    r = x if y is None else np.hypot(x - a.center[0], y - a.center[1])
    res = l1_error(r, rho, t, a.E, a.rho0, a.gamma, a.j, a.rcut)
    res["file"] = a.file
    print_result(res, a.json)
    return 0


def print_result(res, as_json):
    """One JSON line, or one `key value` line per entry."""
    if as_json:
        print(json.dumps(res))
    else:
        width = max(len(k) for k in res) + 2
        for k, v in res.items():
            print("%-*s %s" % (width, k, v))


if __name__ == "__main__":
    sys.exit(main())
