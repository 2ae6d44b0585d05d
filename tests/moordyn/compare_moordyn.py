#!/usr/bin/python3
"""Side by side with MoorDyn: run a MoorDyn v2 deck through moorfarm and compare every channel of
MoorDyn's own text output for the same deck (DECK's basename + .out, written by MoorDyn from the
deck's OUTPUTS; tests/moordyn/moordyn_driver runs MoorDyn on a deck). Prints a table of
differences: after the initial solve (t = 0) and over the dynamic run.

  tests/moordyn/compare_moordyn.py DECK MOORDYN.out [--moorfarm build/src/moorfarm]
      [--surge A T P] [--sway A T P] [--heave A T P] [--set KEY=VALUE ...] [--check STATIC DYNAMIC]
      [--from T] [--until T] [--no-ic]

Channels compared (MoorDyn's names, any case):
  FAIRTEN<n>, ANCHTEN<n>   the tension of line n's last / first segment (MoorDyn's definition: the
                           magnitude of the end segment's axial force, damping included; moorfarm's
                           |/lines/segment_tension|)
  POINT<n>P{X,Y,Z}, CON<n>P{X,Y,Z}
                           point n's position
  BODY<n>P{X,Y,Z}, BODY<n>R{X,Y,Z}
                           a free body's reference-point position and roll, pitch, yaw (deg)
  L<n>N<k>P{X,Y,Z}, LINE<n>N<k>P{X,Y,Z}
                           node k of line n
  ROD<n>N{A,B}P{X,Y,Z}, R<n>N{A,B}P{X,Y,Z}
                           end A or B of rod n
Other channels are listed as not compared. Differences are relative to the largest magnitude
of the channel over the run (positions: to the channel's range plus 1 m, so a coordinate near 0
does not inflate them); "at" is the time of the largest. --until T compares the records up to
T only, --from T from T on (both codes still run the whole deck). --no-ic runs moorfarm without its static solve,
for MoorDyn runs without their initial solve (moordyn_driver --no-ic): there is then no statics
column (MoorDyn's first row has not evaluated the tensions yet), the run is compared from the
second record on. With --check, the exit status is 1 when a statics difference exceeds STATIC
or a dynamic one DYNAMIC (fractions, e.g. 0.005 0.01).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def read_moordyn_out(path):
    """MoorDyn's text output: a header row of channel names, an optional row of units in
    brackets, then one row of numbers per output time."""
    with open(path) as f:
        rows = [line.split() for line in f if line.strip()]
    names = [n.upper() for n in rows[0]]
    body = rows[1:]
    if body and body[0][0].startswith("("):
        body = body[1:]
    data = np.array([[float(v) for v in r] for r in body])
    if names[0] != "TIME":
        sys.exit(f"{path}: the first column is {rows[0][0]}, expected Time")
    return names[1:], data[:, 0], data[:, 1:]


def run_moorfarm(args, duration, interval, node_outputs):
    out = os.path.join(tempfile.mkdtemp(prefix="moorfarm_compare_"), "run.h5")
    cmd = [args.moorfarm, "run", args.deck, "-o", out, "-q",
           "--set", f"solver.duration={duration}", "--set", f"output.interval={interval}",
           "--set", "output.segment_tensions=true"]
    if node_outputs:
        cmd += ["--set", "output.node_positions=true"]
    if any(m[0] for m in args.motion.values()):
        amp, per, pha = ([args.motion[k][i] for k in ("surge", "sway", "heave")] + [0, 0, 0] for i in range(3))
        # The deck's coupled objects: those riding on 'vessel', and each coupled-pinned body's
        # pin 'B<N>_pin' (MoorDyn moves them all with the driver's motion).
        imported = os.path.join(os.path.dirname(out), "imported.yaml")
        subprocess.run([args.moorfarm, "import-moordyn", args.deck, "-o", imported], capture_output=True, check=True)
        with open(imported) as f:
            held = re.findall(r"^  (vessel|B[0-9]+_pin):", f.read(), re.MULTILINE)
        for body in held:
            cmd += ["--set", f"bodies.{body}.motion={{type: harmonic, amplitude: {amp}, period: {per}, phase: {pha}}}"]
    for s in args.set:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"moorfarm failed ({' '.join(cmd)}):\n{r.stderr}")
    return out


def channel_series(name, f):
    """moorfarm's series for a MoorDyn channel, or None when it is not one compared here."""
    lines = [n.decode() if isinstance(n, bytes) else n for n in f["/lines/names"][()]]
    points = [n.decode() if isinstance(n, bytes) else n for n in f["/points/names"][()]]
    bodies = [n.decode() if isinstance(n, bytes) else n for n in f["/bodies/names"][()]] if "bodies" in f else []
    axis = {"X": 0, "Y": 1, "Z": 2}
    m = re.fullmatch(r"(FAIRTEN|ANCHTEN)(\d+)", name)
    if m and f"L{m.group(2)}" in lines:
        k = lines.index(f"L{m.group(2)}")
        off = f["/lines/segment_offset"][()]
        col = off[k + 1] - 1 if m.group(1) == "FAIRTEN" else off[k]
        # MoorDyn reports the magnitude of the end segment's tension-plus-damping vector; moorfarm
        # the signed axial force (negative when damping outweighs a slack segment's elasticity).
        return np.abs(f["/lines/segment_tension"][:, col]), "N"
    m = re.fullmatch(r"(?:POINT|CON)(\d+)P([XYZ])", name)
    if m and f"P{m.group(1)}" in points:
        return f["/points/position"][:, points.index(f"P{m.group(1)}"), axis[m.group(2)]], "m"
    m = re.fullmatch(r"BODY(\d+)([PR])([XYZ])", name)
    if m and f"B{m.group(1)}" in bodies:
        b, j = bodies.index(f"B{m.group(1)}"), axis[m.group(3)]
        pose = f["/bodies/pose"][:, b, :]
        return (pose[:, j], "m") if m.group(2) == "P" else (np.degrees(pose[:, 3 + j]), "deg")
    rods = [n.decode() if isinstance(n, bytes) else n for n in f["/rods/names"][()]] if "rods" in f else []
    m = re.fullmatch(r"R(?:OD)?(\d+)N([AB])P([XYZ])", name)
    if m and f"R{m.group(1)}" in rods:
        k, j = rods.index(f"R{m.group(1)}"), axis[m.group(3)] + (3 if m.group(2) == "B" else 0)
        return f["/rods/ends"][:, k, j], "m"
    m = re.fullmatch(r"L(?:INE)?(\d+)N(\d+)P([XYZ])", name)
    if m and f"L{m.group(1)}" in lines and "node_position" in f["/lines"]:
        k = lines.index(f"L{m.group(1)}")
        node = f["/lines/node_offset"][k] + int(m.group(2))
        return f["/lines/node_position"][:, node, axis[m.group(3)]], "m"
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("deck")
    p.add_argument("moordyn_out")
    p.add_argument("--moorfarm", default=os.path.join(os.path.dirname(__file__), "../../build/src/moorfarm"))
    for dof in ("surge", "sway", "heave"):
        p.add_argument(f"--{dof}", nargs=3, type=float, default=[0.0, 0.0, 0.0], metavar=("A", "T", "P"),
                       help=f"harmonic {dof} of the deck's coupled objects: A sin(2 pi t / T + P), P in deg")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--check", nargs=2, type=float, metavar=("STATIC", "DYNAMIC"))
    p.add_argument("--until", type=float, metavar="T", help="compare the records up to T s only")
    p.add_argument("--from", dest="start", type=float, metavar="T", help="compare the records from T s on")
    p.add_argument("--no-ic", action="store_true", help="no static solve in moorfarm; nor statics column")
    args = p.parse_args()
    args.motion = {k: getattr(args, k) for k in ("surge", "sway", "heave")}
    if args.no_ic:
        args.set = ["statics.enabled=false"] + args.set

    names, t_md, md = read_moordyn_out(args.moordyn_out)
    duration = float(t_md[-1])
    interval = float(np.median(np.diff(t_md))) if len(t_md) > 1 else 1.0
    node_outputs = any(re.fullmatch(r"L(?:INE)?\d+N\d+P[XYZ]", n) for n in names)
    out = run_moorfarm(args, duration, interval, node_outputs)

    first = 1 if args.no_ic else 0  # MoorDyn's unsolved t = 0 row has no tensions yet
    if args.start is not None:
        first = max(first, int(np.searchsorted(t_md, args.start, side="left")))
    last = len(t_md) if args.until is None else int(np.searchsorted(t_md, args.until, side="right"))
    window = slice(first, last)
    worst_static = worst_dynamic = 0.0
    print(f"{args.deck}: {len(t_md)} MoorDyn records to t = {duration:g} s, moorfarm on the same times; "
          f"compared from {t_md[first]:g} to {t_md[last - 1]:g} s")
    print(f"{'channel':<14} {'unit':<4} {'MoorDyn t=0':>14} {'moorfarm t=0':>14} {'statics':>9} "
          f"{'max |diff|':>12} {'at':>7} {'dynamic':>9}")
    with h5py.File(out, "r") as f:
        t_mf = f["/time"][()]
        skipped = []
        for c, name in enumerate(names):
            s = channel_series(name, f)
            if s is None:
                skipped.append(name)
                continue
            series, unit = s
            ours = np.interp(t_md, t_mf, series)[window]
            theirs = md[window, c]
            t = t_md[window]
            scale = np.max(np.abs(theirs)) if unit == "N" else np.ptp(theirs) + 1.0
            scale = scale if scale > 0 else 1.0
            diff = np.abs(ours - theirs)
            k = int(np.argmax(diff))
            dyn = diff[k] / scale
            worst_dynamic = max(worst_dynamic, dyn)
            if args.no_ic:
                statics = f"{'-':>9}"
            else:
                # At t = 0, whatever window the run is compared over (--from).
                d0 = abs(float(np.interp(0.0, t_mf, series)) - md[0, c]) / scale
                worst_static = max(worst_static, d0)
                statics = f"{100 * d0:>8.2g}%"
            print(f"{name:<14} {unit:<4} {md[0, c]:>14.7g} {np.interp(0.0, t_mf, series):>14.7g} {statics} "
                  f"{diff[k]:>12.4g} {t[k]:>7.4g} {100 * dyn:>8.2g}%")
        if skipped:
            print(f"not compared: {' '.join(skipped)}")
    print(f"largest difference: statics {'-' if args.no_ic else f'{100 * worst_static:.2g} %'}, "
          f"dynamic run {100 * worst_dynamic:.2g} %")
    if args.check and (worst_static > args.check[0] or worst_dynamic > args.check[1]):
        print(f"exceeds --check {args.check[0]} {args.check[1]}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
