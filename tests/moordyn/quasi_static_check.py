#!/usr/bin/python3
"""MoorDyn's quasi-static chain validation (its tests/quasi_static_chain.cpp), run by moorfarm.

    tests/moordyn/quasi_static_check.py MOORDYN_SOURCE/tests/Mooring [build/src/moorfarm]

MoorDyn checks its chains in 50, 200 and 600 m of water (WD0050_Chain.txt ...) against the
reference tensions of a quasi-static code shipped with its tests (QuasiStatic/WD*_Chain_*.txt)
while the fairlead follows the motions QuasiStatic/ZZP1_A1.txt and ZZP1_A2.txt (t, x, y, z
every 0.1 s from t = -10 s; then 20 s compared). Its criteria, applied here to moorfarm:
  - static: the fairlead and anchor tensions within 10 % of the quasi-static code's (991.6,
    2065.4, 5232.6 kN at the fairlead; 826.2, 1402.2, 3244.2 kN at the anchor);
  - dynamic: the change of the fairlead tension from its static value against the reference's
    change from its own, max |dT - dT_ref| / (2 max |dT_ref|) <= 0.15 (MoorDyn's anchor check is
    switched off in its test, and reported here only).
Those files are MoorDyn's data, read from its source tree where they are; nothing of them is
kept in this repository. Each deck is imported as given (moorfarm import-moordyn), its fairlead
body moved on the motion table (moorfarm's `table` motion, piecewise linear in time as MoorDyn's
coupling steps it), the clock shifted by 10 s so that the run starts at the table's first row.
MoorDyn reads its tensions at the end of each 0.1 s coupling step and compares them with the
reference row of the step's start; here both are at the same instant (the difference is shown as
"with MoorDyn's 0.1 s shift").
Exit status 1 if a criterion fails.
"""
import os
import subprocess
import sys

import h5py
import numpy as np

import reference_checks

DEPTHS = {"0050": (991.6, 826.2), "0200": (2065.4, 1402.2), "0600": (5232.6, 3244.2)}
MOTIONS = ("ZZP1_A1", "ZZP1_A2")
MAX_STATIC, MAX_DYNAMIC = 0.10, 0.15  # MoorDyn's tolerances
SHIFT = 10.0  # the motion tables start at t = -10 s


def table(path):
    return np.loadtxt(path, delimiter="\t", ndmin=2)


def check(exe, mooring, depth, motion, work):
    deck = os.path.join(mooring, f"WD{depth}_Chain.txt")
    farm = os.path.join(work, f"wd{depth}.yaml")
    subprocess.run([exe, "import-moordyn", deck, "-o", farm], check=True, capture_output=True)
    m = table(os.path.join(mooring, "QuasiStatic", f"{motion}.txt"))
    ref = table(os.path.join(mooring, "QuasiStatic", f"WD{depth}_Chain_{motion}.txt"))
    rows = os.path.join(work, f"{motion}.txt")
    # t shifted, x y z as given, no rotation (the tables' last columns are zeros)
    np.savetxt(rows, np.column_stack([m[:, 0] + SHIFT, m[:, 1:4], np.zeros((len(m), 3))]))
    # The static tensions: the run's first record already has the table's first speed (1.26 m/s
    # in heave), whose damping of the fairlead's segment MoorDyn's initial state does not have.
    static = os.path.join(work, f"wd{depth}_static.h5")
    subprocess.run([exe, "statics", farm, "-o", static], check=True, capture_output=True)
    with h5py.File(static, "r") as f:
        fair0, anch0 = f["lines/tension_b"][0, 0] / 1e3, f["lines/tension_a"][0, 0] / 1e3
    out = os.path.join(work, f"wd{depth}_{motion}.h5")
    duration = m[-1, 0] + SHIFT
    p = subprocess.run([exe, "run", farm, "-o", out, "-q", "--set", f"bodies.vessel.motion={{type: table, file: {rows}}}",
                        "--set", f"solver.duration={duration}", "--set", "output.interval=0.1"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        print(f"WD{depth} {motion}: moorfarm failed (exit {p.returncode}): {p.stderr.strip()[-300:]}")
        return False
    with h5py.File(out, "r") as f:
        t = f["time"][:] - SHIFT
        fair = f["lines/tension_b"][:, 0] / 1e3  # kN; end B is the fairlead
        anch = f["lines/tension_a"][:, 0] / 1e3
    fair_ref0, anch_ref0 = DEPTHS[depth]
    e_fair0 = abs(fair0 - fair_ref0) / fair_ref0
    e_anch0 = abs(anch0 - anch_ref0) / anch_ref0
    ok = e_fair0 <= MAX_STATIC and e_anch0 <= MAX_STATIC

    def dynamic(shift):
        # the reference's rows at t >= 0 against moorfarm's records at t (+ shift)
        rt = ref[:, 0]
        tf = np.interp(rt + shift, t, fair) - fair0
        ta = np.interp(rt + shift, t, anch) - anch0
        d_fair = ref[:, 3] - fair_ref0
        d_anch = ref[:, 4] - anch_ref0
        return (np.max(np.abs(tf - d_fair)) / (2 * np.max(np.abs(d_fair))),
                np.max(np.abs(ta - d_anch)) / (2 * np.max(np.abs(d_anch))))

    e_fair, e_anch = dynamic(0.0)
    e_fair_md, _ = dynamic(0.1)
    ok = ok and e_fair <= MAX_DYNAMIC
    print(f"| WD{depth} | {motion} | {fair0:.1f} ({100 * e_fair0:.2f} %) | {anch0:.1f} ({100 * e_anch0:.2f} %) "
          f"| {e_fair:.3f} | {e_fair_md:.3f} | {e_anch:.3f} | {'pass' if ok else 'FAIL'} |", flush=True)
    return ok


def main():
    columns = ["deck", "motion", "static fairlead kN (vs reference)", "static anchor kN",
               "fairlead dynamic error (criterion 0.15)", "with MoorDyn's 0.1 s shift",
               "anchor dynamic error (not a criterion)", "verdict"]
    cases = [(depth, motion) for depth in DEPTHS for motion in MOTIONS]
    return reference_checks.run(__doc__, columns, cases, lambda exe, mooring, c, work: check(exe, mooring, *c, work))


if __name__ == "__main__":
    sys.exit(main())
