#!/usr/bin/python3
"""MoorDyn's Lowe & Langley (2006) jumper cases 1-6 (its tests/lowe_and_langley_2006.cpp), run by moorfarm.

    tests/moordyn/lowe_langley_check.py MOORDYN_SOURCE/tests/Mooring [build/src/moorfarm]

The flexible jumper of Lowe & Langley's comparison (lowe_and_langley_2006/line.txt: 170 m,
EI 120.8 kN m^2, from a base 55 m down to a top end 5 m down) has its top end moved 10 m at a
27 s period along x (case 1), y (case 2) or z (case 3), brought in over one period by a quintic
smoothstep; over the 80 s after that the magnitude of the force on the line's top node is
compared with the paper's curve, digitised in MoorDyn's tree as "Case N.csv" (t from the end of
the ramp, kN), within 1 kN (MoorDyn's tolerance). Those tables are read where they are; nothing
of them is kept in this repository. The deck is imported as given; its top end rides a body on
a `table` motion sampled at MoorDyn's test step (5 ms), as that test steps it; the force is
moorfarm's `/lines/tension_b` (the line's pull on its end: the end segment's tension with the
end node's share of the loads). Cases 4-6 hold the top end and run a regular wave 10 m high at a
10 s period, heading 0, 45 and 90 deg with phases 230, 165 and 0 deg, at full height from t = 0
(MoorDyn's test gives its kinematics through MoorDyn's API, deep-water k with a 100 m depth
profile; moorfarm's `regular` wave, `ramp: 0`, its k from the finite-depth dispersion, 0.07 %
larger here), compared over the 30 s after 20 s. Exit status 1 if a case fails.
"""
import os
import subprocess
import sys

import h5py
import numpy as np

import reference_checks

A, T, DT, TOL = 10.0, 27.0, 0.005, 1.0  # MoorDyn's test: amplitude m, period s, step s, kN
WAVES = {4: (0.0, 230.0), 5: (45.0, 165.0), 6: (90.0, 0.0)}  # case: heading, phase (deg)
WAVE_SETTLE, WAVE_SPAN = 20.0, 30.0  # s: MoorDyn's test compares from 2 periods on, for 30 s


def motion_rows(case):
    """MoorDyn's test: at the end of the step from t, the top end at f(t) A sin(2 pi (t + dt) / T)
    along the case's axis, f the quintic smoothstep over one period; linear within the step."""
    t = np.arange(0.0, 80.0 + T + 2 * DT, DT)
    f = np.clip(t / T, 0.0, 1.0)
    f = f * f * f * (6 * f * f - 15 * f + 10)
    rows = np.zeros((len(t) + 1, 7))
    rows[1:, 0] = t + DT
    rows[1:, case] = f * A * np.sin(2 * np.pi * (t + DT) / T)
    return rows


def check(exe, mooring, case, work):
    folder = os.path.join(mooring, "lowe_and_langley_2006")
    farm = os.path.join(work, "line.yaml")
    subprocess.run([exe, "import-moordyn", os.path.join(folder, "line.txt"), "-o", farm], check=True,
                   capture_output=True)
    ref = np.loadtxt(os.path.join(folder, f"Case {case}.csv"), delimiter=",", ndmin=2)
    out = os.path.join(work, f"case{case}.h5")
    if case <= 3:
        rows = os.path.join(work, f"case{case}.txt")
        np.savetxt(rows, motion_rows(case))
        start, sets = T, ["--set", f"bodies.vessel.motion={{type: table, file: {rows}}}",
                          "--set", f"solver.duration={80.0 + T}"]
    else:
        heading, phase = WAVES[case]
        start, sets = WAVE_SETTLE, ["--set", f"environment.waves={{type: regular, height: 10, period: 10, heading: {heading}, "
                                             f"phase: {phase}, ramp: 0}}",
                                    "--set", f"solver.duration={WAVE_SETTLE + WAVE_SPAN}"]
    p = subprocess.run([exe, "run", farm, "-o", out, "-q", "--set", "output.interval=0.01"] + sets,
                       capture_output=True, text=True)
    if p.returncode != 0:
        print(f"| {case} | moorfarm failed (exit {p.returncode}): {p.stderr.strip()[-200:]} | | | |")
        return False
    with h5py.File(out, "r") as f:
        t = f["time"][:] - start
        top = f["lines/tension_b"][:, 0] / 1e3
    keep = ref[:, 0] <= t[-1]
    mine = np.interp(ref[keep, 0], t, top)
    err = np.abs(mine - ref[keep, 1])
    i = int(np.argmax(err))
    ok = err[i] < TOL
    print(f"| {case} | {keep.sum()} | {err[i]:.3f} at {ref[keep][i, 0]:.1f} s ({mine[i]:.2f} against {ref[keep][i, 1]:.2f}) "
          f"| {np.sqrt(np.mean(err ** 2)):.3f} | {'pass' if ok else 'FAIL'} |", flush=True)
    return ok


def main():
    columns = ["case", "points compared", "largest difference kN (criterion 1 kN)", "rms kN", "verdict"]
    return reference_checks.run(__doc__, columns, (1, 2, 3, 4, 5, 6), check)


if __name__ == "__main__":
    sys.exit(main())
