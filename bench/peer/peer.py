#!/usr/bin/env python3
"""Helpers for run.sh: per-run records (JSON lines) and the final markdown table.

    peer.py pysph-record  CASE THREADS LOG_COLD LOG_WARM OUTDIR WALL_S >> results.jsonl
    peer.py hefp-record   CASE THREADS RUNDIR >> results.jsonl
    peer.py quick-toml    IN.toml OUT.toml END_TIME
    peer.py table         results.jsonl

CASE is 'sedov' or 'taylor'. A record holds: code, case, threads, particles,
steps, t_end, wall_s (the whole process), run_s (the time-stepping loop; for
PySPH its 'Run took', for hefp the manifest's wall_seconds.stepping),
setup_s, compile_s (PySPH: setup with an empty kernel cache minus setup with a
warm one), particle_steps_per_s = particles * steps / run_s, and the
accuracy: Sedov L1 density error (see sedov_error.py) or the Taylor bar's
final length and foot width (see taylor_shape.py).
"""

import glob
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402

import sedov_error  # noqa: E402
import taylor_shape  # noqa: E402


def _float(pattern, text):
    m = re.search(pattern, text)
    return float(m.group(1)) if m else None


def _env_float(name, default):
    v = os.environ.get(name)
    return float(v) if v not in (None, "") else default


def sedov_accuracy(x, y, rho, t):
    cx, cy = (float(v) for v in os.environ.get("SEDOV_CENTER", "0 0").split())
    r = np.hypot(x - cx, y - cy)
    res = sedov_error.l1_error(
        r, rho, t,
        E=_env_float("SEDOV_E", 1.0), rho0=_env_float("SEDOV_RHO0", 1.0),
        gamma=_env_float("SEDOV_GAMMA", 5.0 / 3.0), j=2)
    return {"L1": res["L1"], "L1_binned": res["L1_binned"], "shock_radius": res["shock_radius"],
            "peak_rho": res["peak_rho"], "peak_r": res["peak_r"]}


def taylor_accuracy(path, initial, array="bar", material=None, half=None):
    x, y, _, _ = taylor_shape.read_positions(path, array, material)
    x0, y0, _, _ = taylor_shape.read_positions(initial, array, material)
    dx = taylor_shape.nn_spacing(x0, y0)
    s = taylor_shape.shape(x, y, dx, half)
    s0 = taylor_shape.shape(x0, y0, dx, half)
    return {"length_m": s["length"], "foot_width_m": s["foot_width"], "max_width_m": s["max_width"],
            "initial_length_m": s0["length"], "initial_width_m": s0["max_width"]}


def pysph_record(case, threads, log_cold, log_warm, outdir, wall_s):
    warm = open(log_warm).read()
    cold = open(log_cold).read() if log_cold and os.path.exists(log_cold) else ""
    setup_w = _float(r"Setup took: ([0-9.]+)", warm)
    setup_c = _float(r"Setup took: ([0-9.]+)", cold)
    run_s = _float(r"Run took: ([0-9.]+)", warm)
    files = sorted(glob.glob(os.path.join(outdir, "*.npz")),
                   key=lambda f: int(re.search(r"_(\d+)\.npz$", f).group(1)))
    if not files or run_s is None:
        raise SystemExit("no PySPH output or timing in %s / %s" % (outdir, log_warm))
    last, first = files[-1], files[0]
    d = np.load(last, allow_pickle=True)
    sd = d["solver_data"][()]
    arr = "fluid" if case == "sedov" else "bar"
    a = d["particles"][()][arr]["arrays"]
    n = int(len(a["x"]))
    steps = int(sd["count"])
    rec = {
        "code": "PySPH 1.0b2", "case": case, "threads": int(threads), "particles": n,
        "steps": steps, "t_end": float(sd["t"]), "wall_s": float(wall_s), "run_s": run_s,
        "setup_s": setup_w,
        "compile_s": (setup_c - setup_w) if (setup_c is not None and setup_w is not None) else None,
        "particle_steps_per_s": n * steps / run_s,
    }
    if case == "sedov":
        rec.update(sedov_accuracy(np.asarray(a["x"]), np.asarray(a["y"]), np.asarray(a["rho"]), float(sd["t"])))
    else:
        rec.update(taylor_accuracy(last, first))
    return rec


def hefp_record(case, threads, rundir):
    with open(os.path.join(rundir, "manifest.json")) as f:
        man = json.load(f)
    outs = sorted(glob.glob(os.path.join(rundir, "output", "*.vtp")))
    if not outs:
        raise SystemExit("no .vtp output in %s" % rundir)
    steps, n = int(man["steps"]), int(man["particles"])
    ws = man["wall_seconds"]
    run_s = float(ws.get("stepping", ws["total"]))
    rec = {
        "code": "hefp %s" % man.get("hefp_version", "?"), "case": case,
        "threads": int(man.get("threads", threads)), "particles": n, "steps": steps,
        "t_end": float(man["final"]["time_s"]), "wall_s": float(ws["total"]), "run_s": run_s,
        "setup_s": None, "compile_s": None, "particle_steps_per_s": n * steps / run_s,
    }
    if case == "sedov":
        x, y, rho, t = sedov_error.read_hefp_vtp(outs[-1])
        rec.update(sedov_accuracy(x, y, rho, t if t is not None else rec["t_end"]))
    else:
        mat = os.environ.get("TAYLOR_MATERIAL")
        half = os.environ.get("TAYLOR_HALF")
        rec.update(taylor_accuracy(outs[-1], outs[0], material=float(mat) if mat else None,
                                   half=float(half) if half else None))
    return rec


def quick_toml(src, dst, end_time):
    """Copy a scenario with a new [run] end_time, dropping output times / every and
    checkpoint_every (which must lie within the end time), so only the end is written."""
    out, section = [], None
    for line in open(src):
        s = line.strip()
        m = re.match(r"^\[+\s*([^\]]+?)\s*\]+", s)
        if m:
            section = m.group(1)
        if section == "run" and re.match(r"^end_time\s*=", s):
            line = "end_time = %r   # shortened by bench/peer/run.sh --quick\n" % end_time
        elif section == "output" and re.match(r"^(times|every|checkpoint_every)\s*=", s):
            if s.count("[") != s.count("]"):
                raise SystemExit("%s: multi-line output.%s is not handled by --quick" % (src, s.split("=")[0].strip()))
            continue
        out.append(line)
    with open(dst, "w") as f:
        f.writelines(out)


def _fmt(v, spec):
    return "-" if v is None else format(v, spec)


def table(path):
    recs = [json.loads(l) for l in open(path) if l.strip()]
    for case, title in (("sedov", "2D Sedov blast (gamma 5/3, E = 1, rho0 = 1)"),
                        ("taylor", "Planar Taylor bar (PySPH example parameters)")):
        rs = [r for r in recs if r["case"] == case]
        if not rs:
            continue
        print("\n### %s\n" % title)
        if case == "sedov":
            print("| code | threads | particles | steps | t end | wall s | run s | compile s | particle-steps/s | L1(rho) | L1 binned |")
            print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        else:
            print("| code | threads | particles | steps | t end | wall s | run s | compile s | particle-steps/s | length mm | foot width mm | max width mm |")
            print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for r in rs:
            head = "| %s | %d | %d | %d | %.4g | %s | %s | %s | %s |" % (
                r["code"], r["threads"], r["particles"], r["steps"], r["t_end"],
                _fmt(r["wall_s"], ".1f"), _fmt(r["run_s"], ".1f"), _fmt(r.get("compile_s"), ".1f"),
                _fmt(r["particle_steps_per_s"], ".3g"))
            if case == "sedov":
                print(head + " %s | %s |" % (_fmt(r.get("L1"), ".4f"), _fmt(r.get("L1_binned"), ".4f")))
            else:
                mm = lambda k: None if r.get(k) is None else 1e3 * r[k]  # noqa: E731
                print(head + " %s | %s | %s |" % (_fmt(mm("length_m"), ".2f"), _fmt(mm("foot_width_m"), ".2f"),
                                                 _fmt(mm("max_width_m"), ".2f")))
        seen = set()
        for r in rs:
            if r.get("initial_length_m") and r["code"] not in seen:
                seen.add(r["code"])
                print("\nInitial bar (%s): length %.2f mm, width %.2f mm." % (
                    r["code"], 1e3 * r["initial_length_m"], 1e3 * r["initial_width_m"]))


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    cmd, args = argv[1], argv[2:]
    if cmd == "pysph-record":
        print(json.dumps(pysph_record(*args)))
    elif cmd == "hefp-record":
        print(json.dumps(hefp_record(*args)))
    elif cmd == "quick-toml":
        quick_toml(args[0], args[1], float(args[2]))
    elif cmd == "table":
        table(args[0])
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
