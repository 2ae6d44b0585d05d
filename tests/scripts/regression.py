#!/usr/bin/python3
"""Stored regression references of the example farms: line-end tensions, body poses and failure
events of a short run, each compared with its tolerance.

    tests/scripts/regression.py MOORFARM [FARM...]            compare (exit 1 on a difference)
    tests/scripts/regression.py MOORFARM --write [FARM...]    regenerate the references

FARM is a name in farm/ (oc4_semi); none: every farm listed in RUNS. The references are
tests/regression/FARM.txt, plain text: a header saying how the run was made and with what
tolerance, then one row per record and line (`tension TIME LINE A B`), per record and body
(`pose TIME BODY x y z roll pitch yaw`) and per event (`event TIME LINE CAUSE`).

What a reference catches is a change of the physics or of the numbers a farm gives; what it
lets through is rounding. Tolerance t per farm: tensions within t of each line's largest end
tension, body positions within 10 t m, angles within t rad (modulo 2 pi), event times within
1e-6 s. Measured (session of 2026-12-24, AMD EPYC, README build): a change of the order in which
an end node's terms are summed moved every farm's tensions by at most 2.6e-11 of the line's
scale and poses by 2e-11 m over these runs, failures included; t = 1e-7 leaves a margin of over
1000 for other CPUs and compilers. (The members-built OC4 once moved by 4.3e-6 under such a
change: its level braces' buoyancy moment was a closed form that lost every digit for a slice
nearly level, fixed since; a 1e-16 change of gravity now moves it by 2e-12.)
"""
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
REFS = os.path.join(ROOT, "tests", "regression")
# farm: (duration [s], record interval [s], tolerance t); durations reach each farm's failures.
RUNS = {
    "oc4_semi": (10, 0.5, 1e-7),
    "oc4_semi_jonswap": (20, 1.0, 1e-7),
    "oc4_array_2x2": (10, 0.5, 1e-7),
    "oc4_array_4x4_failures": (30, 1.0, 1e-7),
    "oc4_floating": (20, 1.0, 1e-7),
    "oc4_floating_row": (45, 1.0, 1e-7),
    "oc4_floating_wind": (20, 1.0, 1e-7),
    "oc4_members_waves": (10, 0.5, 1e-7),
    "buoy_assembly": (20, 1.0, 1e-7),
    "array_2x2_cascade": (30, 1.0, 1e-7),
    "array_8x8": (3, 0.5, 1e-7),
    "shared_mooring_demo": (30, 1.0, 1e-7),
}


def run(exe, farm, duration, interval):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.h5")
        cmd = [exe, "run", os.path.join(ROOT, "farm", farm + ".yaml"), "-o", out, "-q",
               "--set", f"solver.duration={duration}", "--set", f"output.interval={interval}"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{farm}: moorfarm failed (exit {p.returncode}):\n{p.stderr}")
        with h5py.File(out, "r") as f:
            t = f["/time"][()]
            lines = [n.decode() for n in f["/lines/names"][()]]
            ta, tb = f["/lines/tension_a"][()], f["/lines/tension_b"][()]
            bodies = [n.decode() for n in f["/bodies/names"][()]] if "/bodies/names" in f else []
            pose = f["/bodies/pose"][()] if bodies else None
            events = [(float(e["time"]), e["line"].decode(), e["cause"].decode()) for e in f["/events"][()]]
    return {"time": t, "lines": lines, "ta": ta, "tb": tb, "bodies": bodies, "pose": pose, "events": events}


def write(farm, r, duration, interval, tol):
    path = os.path.join(REFS, farm + ".txt")
    with open(path, "w") as out:
        out.write(f"# moorfarm regression reference: farm/{farm}.yaml, {duration} s, a record every {interval} s\n"
                  f"# tolerance {tol:g}: tensions relative to each line's largest end tension, positions "
                  f"{10 * tol:g} m, angles {tol:g} rad, event times 1e-6 s\n"
                  f"# regenerate: tests/scripts/regression.py build/src/moorfarm --write {farm}\n")
        for time, line, cause in r["events"]:
            out.write(f"event {time!r} {line} {cause}\n")
        for i, time in enumerate(r["time"]):
            for j, line in enumerate(r["lines"]):
                out.write(f"tension {time!r} {line} {r['ta'][i, j]!r} {r['tb'][i, j]!r}\n")
            for j, body in enumerate(r["bodies"]):
                out.write(f"pose {time!r} {body} " + " ".join(repr(float(v)) for v in r["pose"][i, j]) + "\n")
    return path


def read(farm):
    ref = {"events": [], "tension": {}, "pose": {}}
    with open(os.path.join(REFS, farm + ".txt")) as f:
        for row in f:
            if row.startswith("#"):
                continue
            kind, *rest = row.split()
            if kind == "event":
                ref["events"].append((float(rest[0]), rest[1], rest[2]))
            elif kind == "tension":
                ref["tension"][(float(rest[0]), rest[1])] = (float(rest[2]), float(rest[3]))
            elif kind == "pose":
                ref["pose"][(float(rest[0]), rest[1])] = [float(v) for v in rest[2:]]
    return ref


def compare(farm, r, tol):
    """The first few differences beyond the tolerance, and the largest deviations (as shares of
    the tolerance) for the report."""
    ref = read(farm)
    bad = []
    if [(e[1], e[2]) for e in ref["events"]] != [(e[1], e[2]) for e in r["events"]]:
        bad.append(f"events {r['events']} against the reference's {ref['events']}")
    else:
        for (t0, line, _), (t1, _, _) in zip(ref["events"], r["events"]):
            if abs(t0 - t1) > 1e-6:
                bad.append(f"{line} failed at {t1} s, the reference at {t0} s")
    keys = {(float(t), line) for t in r["time"] for line in r["lines"]}
    if keys != set(ref["tension"]):
        bad.append(f"records or lines differ: {len(keys)} (time, line) rows against {len(ref['tension'])}")
        return bad, 0.0
    scale = {}
    for (t, line), (a, b) in ref["tension"].items():
        scale[line] = max(scale.get(line, 0.0), abs(a), abs(b))
    worst = 0.0
    for i, t in enumerate(r["time"]):
        for j, line in enumerate(r["lines"]):
            a, b = ref["tension"][(float(t), line)]
            d = max(abs(r["ta"][i, j] - a), abs(r["tb"][i, j] - b)) / max(scale[line], 1e-300)
            worst = max(worst, d / tol)
            if d > tol:
                bad.append(f"{line} at {t} s: tensions {r['ta'][i, j]!r}, {r['tb'][i, j]!r} against {a!r}, {b!r} "
                           f"({d:.3g} of its scale)")
        for j, body in enumerate(r["bodies"]):
            p = ref["pose"].get((float(t), body))
            if p is None:
                bad.append(f"{body} at {t} s: no pose in the reference")
                continue
            for c in range(6):
                d = r["pose"][i, j, c] - p[c]
                if c >= 3:
                    d = math.remainder(d, 2 * math.pi)
                limit = 10 * tol if c < 3 else tol
                worst = max(worst, abs(d) / limit)
                if abs(d) > limit:
                    bad.append(f"{body} at {t} s: pose[{c}] {r['pose'][i, j, c]!r} against {p[c]!r}")
    return bad, worst


def main():
    args = sys.argv[1:]
    exe = args.pop(0)
    regenerate = "--write" in args
    farms = [a for a in args if a != "--write"] or list(RUNS)
    failed = 0
    for farm in farms:
        if farm not in RUNS:
            sys.exit(f"{farm}: no regression run for it; known: {', '.join(RUNS)}")
        duration, interval, tol = RUNS[farm]
        r = run(exe, farm, duration, interval)
        if regenerate:
            print(f"{farm}: wrote {os.path.relpath(write(farm, r, duration, interval, tol), ROOT)}")
            continue
        if not os.path.exists(os.path.join(REFS, farm + ".txt")):
            sys.exit(f"{farm}: no reference; make one with: tests/scripts/regression.py {exe} --write {farm}")
        bad, worst = compare(farm, r, tol)
        if bad:
            failed += 1
            print(f"{farm}: DIFFERS from tests/regression/{farm}.txt ({len(bad)} rows):\n  " + "\n  ".join(bad[:8]))
        else:
            print(f"{farm}: matches its reference ({len(r['time'])} records, {len(r['events'])} events; "
                  f"largest deviation {worst:.2g} of the tolerance {tol:g})")
    if failed:
        sys.exit(f"{failed} farm(s) differ: if the change is meant, regenerate with "
                 f"tests/scripts/regression.py {exe} --write FARM and say why in the commit")


main()
