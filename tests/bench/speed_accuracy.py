#!/usr/bin/python3
"""Speed / accuracy / stability trade of the integrators on the OC4 mooring with a moving platform.

    tests/bench/speed_accuracy.py [build/src/moorfarm] [--duration 120] [--reps 3]

The platform surges 5 m (20 s), heaves 1 m (10 s) and pitches 2 deg (25 s). For every scheme and
time step it runs moorfarm, records whether the run diverged, its stepping wall time (median of
--reps runs) and the largest fairlead-tension error over the run against a reference (rk4 at
dt = 0.25 ms), relative to the reference's peak tension. Prints one table row per run, and
per scheme one row at the largest step the stable-step guard allows (solver.cfl = 1, no
--force: the step the file records as dt). A run stopped by the instability monitor or as
diverged (exit 3) is "unstable".
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FARM = os.path.join(HERE, "..", "..", "farm", "oc4_semi.yaml")
MOTION = "{type: harmonic, amplitude: [5, 0, 1, 0, 2, 0], period: [20, 0, 10, 0, 25, 0]}"


def run(exe, out, scheme, dt, duration):
    """dt = None: the guard's own limit (solver.cfl = 1), not forced."""
    solver = f"{{scheme: {scheme}, duration: {duration}, " + ("cfl: 1.0}" if dt is None else f"dt: {dt}}}")
    cmd = ["taskset", "-c", "1", exe, "run", FARM, "-o", out, "-q", *([] if dt is None else ["--force"]),
           "--set", f"solver={solver}", "--set", "output.interval=1.0",
           "--set", f"templates.oc4.motion={MOTION}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    m = re.search(r" in ([0-9.e+-]+) s,", p.stderr)
    return p.returncode, (float(m.group(1)) if m else None), p.stderr


def tensions(path):
    with h5py.File(path, "r") as f:
        return f["/time"][:], f["/lines/tension_b"][:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe", nargs="?", default=os.path.join(HERE, "..", "..", "build", "src", "moorfarm"))
    ap.add_argument("--duration", type=float, default=120.0)
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    ref = os.path.join(tmp, "ref.h5")
    rc, _, err = run(args.exe, ref, "rk4", 0.00025, args.duration)
    if rc != 0:
        print(err, file=sys.stderr)
        return 1
    t_ref, T_ref = tensions(ref)
    peak = np.abs(T_ref).max()
    print(f"{'scheme':6} {'dt_s':>7} {'status':9} {'wall_s':>8} {'max_err_%':>9}")
    for scheme in ["euler", "rk2", "heun", "ab2", "ab3", "rk4"]:
        for dt in [0.0005, 0.001, 0.002, 0.004, 0.005, 0.008, 0.01, 0.0125, 0.02, None]:
            out = os.path.join(tmp, f"{scheme}_{dt}.h5")
            walls, status = [], "ok"
            for _ in range(args.reps):
                rc, wall, err = run(args.exe, out, scheme, dt, args.duration)
                if rc != 0:
                    status = "unstable" if rc == 3 else f"rc={rc}"
                    break
                walls.append(wall)
            label = "guard" if dt is None else f"{dt:7.4f}"
            if status != "ok":
                print(f"{scheme:6} {label:>7} {status:9} {'-':>8} {'-':>9}")
                continue
            if dt is None:
                with h5py.File(out, "r") as f:
                    label = f"guard {f.attrs['dt']:.5f}"
            t, T = tensions(out)
            n = min(len(t), len(t_ref))
            assert np.allclose(t[:n], t_ref[:n])
            err = np.abs(T[:n] - T_ref[:n]).max() / peak * 100.0
            print(f"{scheme:6} {label:>7} {status:9} {statistics.median(walls):8.3f} {err:9.4f}")
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
