#!/usr/bin/python3
"""MoorDyn's polyester ramp-up check (its tests/polyester.cpp "Ramp up, stabilization and cycles"
and tests/test_polyester.py), run by moorfarm.

    tests/moordyn/polyester_check.py MOORDYN_SOURCE/tests/Mooring [build/src/moorfarm]

A 1400 m polyester rope (polyester/simple.txt: MBL 25.3 MN) in 372 m of water, its fairlead moved
in surge along polyester/motion.csv (1599 s: five ramps, each held and then cycled). At 320, 640,
960, 1280 and 1599 s the mean over the last 200 s of the line's tension (the mean of the
fairlead's and of every segment's) is 0.1, 0.2, 0.3, 0.4 and 0.5 MBL within 0.025 MBL (MoorDyn's
numbers and tolerance).

MoorDyn's test keeps its rope's statics on a static stiffness ks = 13.4 MBL while its dynamics
see the dynamic stiffness kd = (16 + 0.35 T / MBL 100) MBL: every step it sets the line's EA to kd
and its unstretched length to l0 (1 + T / ks) / (1 + T / kd), T the 200 s running mean, through
MoorDyn's API. moorfarm has no call that changes a line's EA or length during a run, so the
deck's rope runs as given (elastic, EA 3.339e8 N = 13.2 MBL): the means checked are slow loads,
which both see at the static stiffness; the cycles about them are stiffer in MoorDyn's test.
(moorfarm's own viscoelastic line is not that law: its static branch's spring is fixed, so its
slow stiffness rises with the dynamic one's mean-load slope; on the test's numbers, EA = ks,
EA_dynamic 16 MBL, slope 35, its means run to 0.65 MBL at 1599 s.)
motion.csv is MoorDyn's data, read where it is; nothing of it is kept in this repository.
Exit status 1 if a run fails a check.
"""
import os
import subprocess
import sys

import h5py
import numpy as np

import reference_checks

MBL = 25.3e6  # N, MoorDyn's test
TIMES, MEANS, TOL, WINDOW = (320.0, 640.0, 960.0, 1280.0, 1599.0), (0.1, 0.2, 0.3, 0.4, 0.5), 0.025, 200.0
X0 = 1360.0  # the deck's fairlead x: the table's surge is from there


def check(exe, mooring, case, work):
    folder = os.path.join(mooring, "polyester")
    farm = os.path.join(work, "simple.yaml")
    subprocess.run([exe, "import-moordyn", os.path.join(folder, "simple.txt"), "-o", farm], check=True,
                   capture_output=True)
    m = np.loadtxt(os.path.join(folder, "motion.csv"), delimiter=",", skiprows=1, ndmin=2)
    rows = os.path.join(work, "motion.txt")
    table = np.zeros((len(m), 7))
    table[:, 0], table[:, 1] = m[:, 0], m[:, 1] - X0
    np.savetxt(rows, table)
    out = os.path.join(work, f"{case}.h5")
    sets = ["--set", f"bodies.vessel.motion={{type: table, file: {rows}}}", "--set", f"solver.duration={m[-1, 0]}",
            "--set", "output.interval=1", "--set", "output.segment_tensions=true"]
    p = subprocess.run([exe, "run", farm, "-o", out, "-q"] + sets, capture_output=True, text=True)
    if p.returncode != 0:
        print(f"| {case} | moorfarm failed (exit {p.returncode}): {p.stderr.strip()[-200:]} | | |")
        return False
    with h5py.File(out, "r") as f:
        t = f["time"][:]
        seg = np.abs(f["lines/segment_tension"][:])  # records x segments (one line)
        fair = f["lines/tension_b"][:, 0]
    tension = (fair + seg.sum(axis=1)) / (seg.shape[1] + 1)  # MoorDyn's average: fairlead and nodes
    means = []
    for when in TIMES:
        keep = (t > when - WINDOW - 1e-9) & (t <= when + 1e-9)
        means.append(np.mean(tension[keep]) / MBL)
    err = [abs(a - b) for a, b in zip(means, MEANS)]
    ok = max(err) < TOL
    print(f"| {case} | " + ", ".join(f"{a:.4f}" for a in means) + f" | {max(err):.4f} | {'pass' if ok else 'FAIL'} |",
          flush=True)
    return ok


def main():
    columns = ["rope", "200 s mean tension / MBL at 320, 640, 960, 1280, 1599 s (MoorDyn's 0.1 ... 0.5)",
               "largest difference (criterion 0.025)", "verdict"]
    return reference_checks.run(__doc__, columns, ("as given",), check)


if __name__ == "__main__":
    sys.exit(main())
