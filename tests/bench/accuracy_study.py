#!/usr/bin/python3
"""solver.accuracy against the truth: predicted and actual errors, and the cost of the choice.

    tests/bench/accuracy_study.py [build/src/moorfarm] [--scenes a,b] [--targets 1e-2,1e-3,1e-4] [--json out.json]

For each scene and target it runs moorfarm with `solver: {accuracy: TARGET}` (the pilot chooses
scheme and step), and a sweep of hand-picked runs: every scheme at solver.cfl = 1, 1/2, ... 1/16
of the guard's step. A reference, rk4 at a tenth of the smallest step the pilot chose, gives
each run's actual error (and rk4 at twice the reference's step shows how far it is converged): the same measure the pilot estimates (solve/Accuracy.hpp), the largest
over the lines of the relative L2 error of the line's two end tensions over the records. It
prints, per scene and target:
  - the choice, its predicted error, its actual error and their ratio (the claim: within 2x;
    a prediction below 1e-6, the smallest target, is a bound: the claim is the actual below it);
  - its cost in right-hand-side evaluations and wall time, against the cheapest sweep run whose
    actual error meets the target (the claim: within 1.5x), and against the cheapest among the
    schemes the pilot considers for the scene (no euler where there are free bodies);
  - the pilot's evaluations and wall time against the run's.
Costs are evaluations (steps x evaluations a step, deterministic); wall times are single runs.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
# The smallest target solver.accuracy takes: below it the pilot's estimate is a bound.
FLOOR = 1e-6
EVALS = {"euler": 1, "rk2": 2, "heun": 2, "rk4": 4, "ab2": 1, "ab3": 1}
SURGE = "{type: harmonic, amplitude: [5, 0, 1, 0, 2, 0], period: [20, 0, 10, 0, 25, 0]}"
SCENES = {
    # name: (farm, overrides, duration [s], output interval [s])
    "oc4_fixed_jonswap": ("farm/oc4_semi_jonswap.yaml", [], 60.0, 0.1),
    "oc4_surging": ("farm/oc4_semi.yaml", [f"templates.oc4.motion={SURGE}"], 60.0, 0.1),
    "floating_row_failure": ("farm/oc4_floating_row.yaml", [], 60.0, 0.1),
    "taut_polyester": ("tests/bench/scenes/taut_polyester.yaml", [], 60.0, 0.1),
    "farm_jonswap": ("farm/array_2x2_cascade.yaml",
                     ["environment.waves={type: jonswap, hs: 6, tp: 10, components: 100, seed: 1}", "failures=[]"],
                     60.0, 0.1),
    "pennant_clump": ("tests/bench/scenes/pennant_clump.yaml", [], 60.0, 0.1),
    "slack_chain": ("tests/bench/scenes/slack_chain.yaml", [], 60.0, 0.1),
}


def run(exe, farm, overrides, solver, interval, out):
    cmd = [exe, "run", os.path.join(ROOT, farm), "-o", out, "-q", "--set", f"solver={solver}",
           "--set", f"output.interval={interval}"]
    for o in overrides:
        cmd += ["--set", o]
    p = subprocess.run(cmd, capture_output=True, text=True)
    r = {"rc": p.returncode, "stderr": p.stderr}
    m = re.search(r"moorfarm: (\d+) steps of .* in ([0-9.e+-]+) s,", p.stderr)
    if p.returncode == 0 and m:
        r["steps"], r["wall"] = int(m.group(1)), float(m.group(2))
        with h5py.File(out, "r") as f:
            a = f.attrs
            r["scheme"] = a["scheme"].decode() if isinstance(a["scheme"], bytes) else str(a["scheme"])
            r["dt"] = float(a["dt"])
            for k in ("accuracy_predicted_error", "accuracy_pilot_seconds", "accuracy_pilot_evaluations"):
                if k in a:
                    r[k] = float(a[k])
            if "accuracy_pilot" in a:
                pilot = a["accuracy_pilot"]
                r["euler_excluded"] = "euler not tried" in (pilot.decode() if isinstance(pilot, bytes) else str(pilot))
        r["evaluations"] = r["steps"] * EVALS[r["scheme"]]
    return r


def tensions(path):
    with h5py.File(path, "r") as f:
        return np.stack([f["/lines/tension_a"][:], f["/lines/tension_b"][:]], -1)


def error(T, R):
    """The pilot's measure: the largest over the lines of ||T - R||_2 / ||R||_2 over both ends."""
    n = min(len(T), len(R))
    d = ((T[:n] - R[:n]) ** 2).sum(axis=(0, 2))
    r = (R[:n] ** 2).sum(axis=(0, 2))
    ok = r > 0
    return float(np.sqrt(d[ok] / r[ok]).max())


def study(exe, name, targets, tmp):
    farm, overrides, duration, interval = SCENES[name]
    runs = []
    for target in targets:
        out = os.path.join(tmp, f"{name}_acc_{target}.h5")
        r = run(exe, farm, overrides, f"{{accuracy: {target}, duration: {duration}}}", interval, out)
        r.update(kind="accuracy", target=target, path=out)
        if r["rc"] != 0:
            print(f"{name}: accuracy {target}: exit {r['rc']}\n{r['stderr']}", file=sys.stderr)
        runs.append(r)
    for scheme in EVALS:
        for k in range(5):
            cfl = 1.0 / 2 ** k
            out = os.path.join(tmp, f"{name}_{scheme}_{k}.h5")
            r = run(exe, farm, overrides, f"{{scheme: {scheme}, cfl: {cfl}, duration: {duration}}}", interval, out)
            r.update(kind="sweep", cfl=cfl, path=out)
            runs.append(r)
    dts = [r["dt"] for r in runs if r["rc"] == 0 and r["kind"] == "accuracy"]
    want = min(dts) / 10.0
    n = np.ceil(interval / want)
    dt_ref = interval / (n + n % 2)  # even: the check at twice the step records on the interval too
    ref, check = os.path.join(tmp, f"{name}_ref.h5"), os.path.join(tmp, f"{name}_ref2.h5")
    for path, dt in ((ref, dt_ref), (check, 2 * dt_ref)):
        rr = run(exe, farm, overrides, f"{{scheme: rk4, dt: {dt}, duration: {duration}}}", interval, path)
        if rr["rc"] != 0:
            raise RuntimeError(f"{name}: reference failed: {rr['stderr']}")
    R = tensions(ref)
    ref_error = error(tensions(check), R)
    for r in runs:
        if r["rc"] == 0:
            r["actual"] = error(tensions(r["path"]), R)
    rows = []
    for r in [r for r in runs if r["kind"] == "accuracy"]:
        target = r["target"]
        ok = [s for s in runs if s["kind"] == "sweep" and s["rc"] == 0 and s["actual"] <= target]
        best = min(ok, key=lambda s: s["evaluations"]) if ok else None
        # Among the schemes the pilot considers for this scene (all of them since euler is measured with
        # three runs where there are free bodies; a pilot that says "euler not tried" leaves it out).
        considered = [s for s in ok if not (r.get("euler_excluded") and s["scheme"] == "euler")]
        best_considered = min(considered, key=lambda s: s["evaluations"]) if considered else None
        row = {"scene": name, "target": target, "dt_ref": dt_ref, "ref_error": ref_error, "rc": r["rc"]}
        if r["rc"] == 0:
            row.update(scheme=r["scheme"], dt=r["dt"], predicted=r["accuracy_predicted_error"], actual=r["actual"],
                       evaluations=r["evaluations"], wall=r["wall"], pilot_wall=r["accuracy_pilot_seconds"],
                       pilot_evaluations=r["accuracy_pilot_evaluations"])
        if best:
            row.update(best_scheme=best["scheme"], best_dt=best["dt"], best_actual=best["actual"],
                       best_evaluations=best["evaluations"], best_wall=best["wall"])
        if best_considered:
            row.update(considered_evaluations=best_considered["evaluations"])
        rows.append(row)
    return rows, runs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe", nargs="?", default=os.path.join(ROOT, "build", "src", "moorfarm"))
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--targets", default="1e-2,1e-3,1e-4")
    ap.add_argument("--json")
    args = ap.parse_args()
    targets = [float(t) for t in args.targets.split(",")]
    tmp = tempfile.mkdtemp()
    all_rows = []
    print("| scene | target | choice | predicted | actual | pred/actual | evaluations | cheapest hand-picked (actual) | its evaluations | cost ratio | ratio among schemes considered | pilot / run evaluations | pilot / run wall | reference dt (rk4 at 2x: error) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |", flush=True)
    for name in args.scenes.split(","):
        rows, runs = study(args.exe, name, targets, tmp)
        all_rows += rows
        for r in rows:
            if r["rc"] != 0:
                print(f"| {name} | {r['target']:g} | exit {r['rc']} | | | | | | | | | | | |")
                continue
            best = (f"{r['best_scheme']} {r['best_dt']:.4g} s ({r['best_actual']:.2g})" if "best_scheme" in r else "none")
            ratio = f"{r['evaluations'] / r['best_evaluations']:.2f}" if "best_scheme" in r else "-"
            ratio_c = f"{r['evaluations'] / r['considered_evaluations']:.2f}" if "considered_evaluations" in r else "-"
            # Below 1e-6 (the smallest target) the pilot stands by a bound, not its estimate
            # (solve/Accuracy.cpp): the claim there is that the actual error is under it.
            if r["predicted"] < FLOOR:
                predicted = f"< {FLOOR:g} ({r['predicted']:.2g})"
                judged = "bound holds" if r["actual"] < FLOOR else "BOUND FAILS"
            else:
                predicted, judged = f"{r['predicted']:.2g}", f"{r['predicted'] / r['actual']:.2f}"
            print(f"| {name} | {r['target']:g} | {r['scheme']} {r['dt']:.4g} s | {predicted} | {r['actual']:.2g} "
                  f"| {judged} | {r['evaluations']} | {best} | {r.get('best_evaluations', '-')} "
                  f"| {ratio} | {ratio_c} | {r['pilot_evaluations'] / r['evaluations']:.2f} | {r['pilot_wall']:.3g} / {r['wall']:.3g} s "
                  f"| {r['dt_ref']:.3g} s ({r['ref_error']:.1g}) |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(all_rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
