#!/usr/bin/python3
"""Stability matrix: moorfarm's stable-time-step estimate against the measured limit.

For every scene (tests/stability/*.yaml) and integrator scheme, read the estimate
(`moorfarm check FARM --set solver.scheme=S`), then find by bracketing and bisection the largest
dt at which the run is *good*:

  * ordinary scenes: exit code 0, status `complete`, and every line's end tensions
    (/lines/tension_a, /lines/tension_b) within --rest-tol (1 %) of their t = 0 value at every
    record of the run (the scenes are at rest after statics, in still water);
  * failure scenes (a `failures:` key, here recoil_after_failure): exit 0, status `complete`,
    every tension and every created point's position finite, and the end tensions within
    --failure-tol (5 %) of the PEAK end tension of a reference run at dt = estimate / 8:
    max_t |T(t) - T_ref(t)| <= 5 % x max_t T_ref(t), per line end, T_ref (recorded every 5 ms)
    interpolated onto the trial's record times piecewise between failure events, each piece on
    a clock started at its own event (so a tension that jumps at the failure is never
    interpolated across it). If the reference run at estimate/8 fails itself, rk4 at its own
    estimate/8 is the reference and the failed attempt is judged as a trial.

Bracket: try the estimate; if good, double until bad; if bad, halve until good (at most
--max-factor up or down); then bisect (geometrically) until (hi - lo) / lo <= --width (3 %;
10 % with --quick). The measured limit is the largest good dt found.

Besides the bracket, two probes below the estimate (estimate / 2, the default cfl 0.5, and
estimate / 4) are run unless --no-probes: a bad run there is a non-monotonic limit.

Verdict problems flagged (per trial):
  (a) MISSED: the file says `complete` but the run did not stay at rest (the monitor missed it)
  (b) FALSE-ALARM?: exit 3 (the instability monitor or the divergence check stopped it) while
      the tensions were still within the rest tolerance up to the stop. Every such trial is
      re-run with a record every max(dt, t_stop / 5000) s (and node positions) up to the stop,
      and judged on that fine record (a real instability that grew between two 0.5 s records
      is not flagged). Flagged trials are labelled
        "below a good dt": a larger dt of the same cell was good (a false alarm for sure for
           these schemes' stability regions, at least for a linear mode);
        "noise-level": a heuristic (Cell.noise_alarm): tension deviation within 3x that of the
           cell's good runs and the monitor's zig-zag share < 50 % or the node zig-zag not
           grown 10-fold; nothing visible was happening;
        "growing": otherwise, most likely a real instability caught early (the monitor doing
           its job; typical just above the limit).
      When noise-level alarms occur, the limit is bisected a second time counting them as good
      ("ignoring noise-level monitor stops"); being heuristic, read it with care.
  (c) NON-MONOTONIC: another bad run (not exit 3 at rest) below a good dt.
  (d) TIMEOUT: a run that did not finish within --timeout.

Output: matrix.md (markdown table) and trials.json (every trial) in --out (default: this
directory). The moorfarm binary is copied once at the start (--moorfarm, default
build/src/moorfarm) so a rebuild during the sweep does not mix versions; its sha256 is recorded.

  /usr/bin/python3 tests/stability/stability_matrix.py                 # all scenes x all schemes
  /usr/bin/python3 tests/stability/stability_matrix.py --scenes stiff_short,water_2m --schemes rk2,rk4 --quick
"""
import argparse
import datetime
import glob
import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCHEMES = ["euler", "rk2", "heun", "rk4", "ab2", "ab3"]
REUSE = {}  # (scene, scheme, dt) -> trial from an earlier trials.json (--reuse)
CHECK_RE = re.compile(r"stable time step with (\w+) over ([0-9.e+-]+) s: ([0-9.e+-]+) s \((.*)\)"
                      r"(?: at the static equilibrium| on the first-guess shapes \(--quick\))?$", re.M)


def log(*a):
    print(*a, flush=True)


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for b in iter(lambda: f.read(1 << 20), b""):
            h.update(b)
    return h.hexdigest()


def snapshot_binary(src, dst_dir, wait=900):
    """Copy the moorfarm binary (waiting while it is momentarily missing during a rebuild)."""
    t0 = time.time()
    while True:
        try:
            dst = os.path.join(dst_dir, "moorfarm")
            shutil.copy2(src, dst)
            r = subprocess.run([dst, "--help"], capture_output=True, timeout=60)
            if r.returncode == 0:
                return dst
        except (OSError, subprocess.SubprocessError):
            pass
        if time.time() - t0 > wait:
            sys.exit(f"no working moorfarm binary at {src} after {wait} s")
        log(f"  {src} missing or not runnable; waiting 30 s")
        time.sleep(30)


def is_failure_scene(path):
    with open(path) as f:
        return any(re.match(r"^\s*failures\s*:", line) for line in f)


def check_estimate(exe, scene, scheme, timeout):
    r = subprocess.run([exe, "check", scene, "--set", f"solver.scheme={scheme}"], capture_output=True,
                       text=True, timeout=timeout)
    m = CHECK_RE.search(r.stdout + r.stderr)
    if r.returncode != 0 or not m:
        raise RuntimeError(f"moorfarm check {scene} failed ({r.returncode}): {r.stdout}{r.stderr}")
    return float(m.group(3)), m.group(4)


def attr(f, k):
    v = f.attrs.get(k)
    return v.decode() if isinstance(v, bytes) else (v.item() if hasattr(v, "item") else v)


def read_result(path):
    """Times, end tensions [T, 2L], created points' finiteness, root attributes."""
    with h5py.File(path, "r") as f:
        t = f["/time"][:]
        ta = f["/lines/tension_a"][:]
        tb = f["/lines/tension_b"][:]
        finite_pts = True
        if "/points/position" in f:
            p = f["/points/position"][:]
            # points a failure has not created yet read NaN: only a NaN after a finite value counts
            seen = np.isfinite(p).all(axis=2)
            started = np.maximum.accumulate(seen, axis=0)
            finite_pts = bool(np.all(seen | ~started))
        attrs = {k: attr(f, k) for k in ("status", "dt", "dt_estimate", "dt_limited_by", "scheme", "statics")}
        events = [float(x) for x in f["/events"]["time"]] if "/events" in f and len(f["/events"]) else []
        if "/lines/node_position" in f:
            attrs["zigzag"] = zigzag_series(f["/lines/node_position"][:], f["/lines/node_offset"][:])
    n = min(len(t), len(ta), len(tb))
    attrs["events"] = events
    return t[:n], np.hstack([ta[:n], tb[:n]]), finite_pts, attrs


def zigzag_series(x, offsets):
    """Per record, the largest zig-zag of the nodes' displacement from t = 0 over every line:
    max_i |u_{i+1} - 2 u_i + u_{i-1}|, u = x(t) - x(0) [m]. Smooth (physical) creep hardly
    shows in it; the high-wavenumber mode an explicit scheme amplifies does."""
    u = x - x[:1]
    z = np.zeros(len(x))
    for k in range(len(offsets) - 1):
        a, b = int(offsets[k]), int(offsets[k + 1])
        if b - a >= 3:
            d = u[:, a + 2:b] - 2 * u[:, a + 1:b - 1] + u[:, a:b - 2]
            z = np.maximum(z, np.nan_to_num(np.linalg.norm(d, axis=2), nan=np.inf).max(axis=1))
    return z


def zigzag_growth(z):
    """Growth of the zig-zag over the record: its last value against the median of the first half."""
    if len(z) < 8:
        return None
    base = float(np.median(z[1:len(z) // 2]))
    return float(z[-1]) / max(base, 1e-300)


def rest_deviation(T):
    """Largest |T(t) - T(0)| / T(0) over records and line ends (inf if anything is non-finite)."""
    if T.shape[0] == 0:
        return float("nan")
    if not np.all(np.isfinite(T)):
        return float("inf")
    T0 = T[0]
    return float(np.max(np.abs(T - T0) / np.maximum(np.abs(T0), 1e-30)))


def reference_deviation(t, T, events, ref):
    """max |T - T_ref| / max T_ref, per line end, largest over ends (inf if non-finite).

    The runs are compared piecewise between failure events, each piece on a clock started at
    its own event (a failure happens at the first step with t >= its time, so within one step
    of it, differently at every dt): a record before the k-th event is compared with the
    reference's records before its k-th event, interpolated in time since the previous event
    and held at the ends (so a tension that jumps at a failure is never interpolated across it).
    A different number of events is a mismatch (inf)."""
    if T.shape[0] == 0:
        return float("nan")
    if not np.all(np.isfinite(T)):
        return float("inf")
    rt, rT, rev = ref
    if len(events) != len(rev):
        # a run stopped early may not have reached every event: compare what it reached
        if not (len(events) < len(rev) and t[-1] < rev[len(events)]):
            return float("inf")
    seg = np.searchsorted(np.asarray(events), t, side="right")   # record at t >= event: after it
    rseg = np.searchsorted(np.asarray(rev), rt, side="right")
    starts, rstarts = [0.0] + list(events), [0.0] + list(rev)
    worst = 0.0
    for j in range(T.shape[1]):
        peak = max(float(np.max(np.abs(rT[:, j]))), 1e-30)
        for k in np.unique(seg):
            m, rm = seg == k, rseg == k
            if not np.any(rm):
                return float("inf")
            r = np.interp(t[m] - starts[k], rt[rm] - rstarts[k], rT[rm, j])
            worst = max(worst, float(np.max(np.abs(T[m, j] - r))) / peak)
    return worst


class Runner:
    def __init__(self, exe, tmp, timeout):
        self.exe, self.tmp, self.timeout = exe, tmp, timeout
        self.runs = 0

    def run(self, scene, scheme, dt, extra=()):
        out = os.path.join(self.tmp, "trial.h5")
        if os.path.exists(out):
            os.remove(out)
        cmd = [self.exe, "run", scene, "-o", out, "--force", "--set", f"solver.dt={dt!r}",
               "--set", f"solver.scheme={scheme}", "-q"]
        for e in extra:
            cmd += ["--set", e]
        t0 = time.time()
        self.runs += 1
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=self.timeout)
            rc, err = r.returncode, r.stderr
        except subprocess.TimeoutExpired as e:
            rc, err = "timeout", (e.stderr or b"").decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        wall = time.time() - t0
        res = {"rc": rc, "wall": round(wall, 3), "stderr_tail": err.strip().splitlines()[-3:] if err else []}
        if os.path.exists(out):
            try:
                res["data"] = read_result(out)
            except (OSError, KeyError) as e:
                res["read_error"] = str(e)
        return res


def stop_time(status, stderr_lines):
    text = " ".join([status or ""] + stderr_lines)
    m = re.search(r"(?:by|at) t = ([0-9.e+-]+) s", text)
    return float(m.group(1)) if m else None


def stop_kind(status):
    if not status:
        return None
    if "numerically unstable" in status:
        return "monitor"
    if "diverged" in status:
        return "divergence"
    return "other"


class Cell:
    """One scene x scheme measurement."""

    def __init__(self, runner, scene, scheme, args):
        self.runner, self.scene, self.scheme, self.args = runner, scene, scheme, args
        self.name = os.path.splitext(os.path.basename(scene))[0]
        self.failure = is_failure_scene(scene)
        self.tol = args.failure_tol if self.failure else args.rest_tol
        self.trials = []
        self.ref = None
        self.reference = None
        self.cache = {}
        self.estimate = self.what = self.file_estimate = None
        self.limit = self.upper = None
        self.limit2 = self.upper2 = None
        self.note = ""

    def cmd(self, dt, extra=(), scheme=None):
        rel = os.path.relpath(self.scene, ROOT)
        s = (f"build/src/moorfarm run {rel} -o out.h5 --force --set solver.dt={dt!r} "
             f"--set solver.scheme={scheme or self.scheme} -q")
        for e in extra:
            s += f" --set {e}"
        return s

    def deviation(self, data):
        t, T, finite_pts, attrs = data
        if not finite_pts:
            return float("inf")
        if self.failure:
            return reference_deviation(t, T, attrs["events"], self.ref) if self.ref else float("nan")
        return rest_deviation(T)

    def floor(self):
        """The at-rest noise of this cell: the largest deviation of its good runs."""
        devs = [r["max_rel_dev"] for r in self.trials if r["good"]]
        return max(devs + [1e-6]) if devs else None

    def noise_alarm(self, rec):
        """A FALSE-ALARM? that looks like a real false alarm rather than an instability caught
        early (a heuristic): up to the stop, the fine record's tension deviation stayed within 3x
        that of this cell's good runs (the at-rest noise; for failure scenes, how closely good
        runs follow the reference) and, for scenes at rest, either the monitor found the zig-zag
        to be under half of the line's motion (real instabilities here: 70-99 %; round-off at
        rest: 5-35 %) or the nodes' zig-zag displacement, over a fine record of at least 0.1 s,
        did not grow more than 10-fold from the first half of the record to the stop."""
        if "FALSE-ALARM?" not in rec["problems"]:
            return False
        fine = rec.get("fine", {})
        fl = self.floor()
        fdev = fine.get("max_rel_dev", rec["max_rel_dev"])
        if fl is None or not math.isfinite(fdev) or fdev > 3.0 * fl:
            return False
        if self.failure:
            return True
        m = re.search(r"to ([0-9.e+-]+) % of the line's motion", rec.get("status") or "")
        if m and float(m.group(1)) < 50.0:
            return True
        g = fine.get("zigzag_growth")
        return g is not None and g <= 10.0 and (rec.get("t_stop") or 0.0) >= 0.1

    def below_good(self, rec):
        """A bad run with a good run of this cell at a larger dt (a non-monotonic verdict)."""
        return any(r["good"] and r["dt"] > rec["dt"] and r["scheme"] == rec["scheme"] for r in self.trials)

    def judge(self, res, dt, purpose, scheme=None, extra=()):
        rec = {"dt": dt, "scheme": scheme or self.scheme, "purpose": purpose, "rc": res["rc"], "wall_s": res["wall"],
               "stderr_tail": res["stderr_tail"], "command": self.cmd(dt, extra, scheme)}
        status, dev = None, float("nan")
        if "data" in res:
            t, T, finite_pts, attrs = res["data"]
            status = attrs["status"]
            rec.update(file_dt=attrs["dt"], file_dt_estimate=attrs["dt_estimate"], dt_limited_by=attrs["dt_limited_by"],
                       statics=attrs["statics"], records=int(len(t)), t_last=float(t[-1]) if len(t) else None,
                       events=attrs["events"])
            dev = self.deviation(res["data"])
        elif "read_error" in res:
            rec["read_error"] = res["read_error"]
        rec["status"] = status
        rec["max_rel_dev"] = dev
        complete = res["rc"] == 0 and status == "complete"
        within = math.isfinite(dev) and dev <= self.tol
        rec["good"] = bool(complete and within)
        rec["problems"] = []
        if complete and not within:
            rec["problems"].append("MISSED")
        if res["rc"] == "timeout":
            rec["problems"].append("TIMEOUT")
        if res["rc"] == 3:
            rec["stopped_by"] = stop_kind(status)
            rec["t_stop"] = stop_time(status, res["stderr_tail"])
            if within:
                # the 0.5 s records may have missed the growth: judge on a fine record up to the stop
                ts = rec["t_stop"] or rec.get("t_last") or 30.0
                interval = max(dt, ts / 5000.0)
                fextra = tuple(extra) + (f"output.interval={interval!r}", "output.node_positions=true")
                fine = self.runner.run(self.scene, scheme or self.scheme, dt, fextra)
                fdev = self.deviation(fine["data"]) if "data" in fine else float("nan")
                zz = fine["data"][3].get("zigzag") if "data" in fine else None
                rec["fine"] = {"interval": interval, "rc": fine["rc"], "max_rel_dev": fdev,
                               "zigzag_first_last_m": [float(zz[1]), float(zz[-1])] if zz is not None and len(zz) > 1 else None,
                               "zigzag_growth": zigzag_growth(zz) if zz is not None else None,
                               "records": int(len(fine["data"][0])) if "data" in fine else 0,
                               "command": self.cmd(dt, fextra, scheme)}
                if fine["rc"] == 3 and math.isfinite(fdev) and fdev <= self.tol:
                    rec["problems"].append("FALSE-ALARM?")
        return rec

    def trial(self, dt, purpose):
        key = float(f"{dt:.6g}")
        if key in self.cache:
            return self.cache[key]
        old = REUSE.get((self.name, self.scheme, key))
        if old is not None:
            rec = dict(old, purpose=purpose)
            self.trials.append(rec)
            self.cache[key] = rec
            return rec
        res = self.runner.run(self.scene, self.scheme, key)
        rec = self.judge(res, key, purpose)
        self.trials.append(rec)
        self.cache[key] = rec
        fine = f" fine={rec['fine']['max_rel_dev']:.3g}" if "fine" in rec else ""
        log(f"    {self.name:22s} {self.scheme:5s} dt={key:<11.6g} rc={rec['rc']!s:7s} {str(rec['status'])[:44]:44s} "
            f"dev={rec['max_rel_dev']:.3g}{fine} {'good' if rec['good'] else 'BAD '} {' '.join(rec['problems'])} "
            f"({rec['wall_s']:.1f} s)")
        return rec

    def bracket(self, good):
        """Largest good dt: start at the estimate, double or halve, then bisect."""
        a, est = self.args, self.estimate
        lo = hi = None
        if good(self.trial(est, "estimate")):
            lo, dt = est, est
            while dt * 2 <= est * a.max_factor:
                dt *= 2
                if good(self.trial(dt, "bracket up")):
                    lo = dt
                else:
                    hi = dt
                    break
        else:
            hi, dt = est, est
            while dt / 2 >= est / a.max_factor:
                dt /= 2
                if good(self.trial(dt, "bracket down")):
                    lo = dt
                    break
                hi = dt
        if lo is not None and hi is not None:
            while (hi - lo) / lo > a.width:
                mid = math.sqrt(lo * hi)
                if good(self.trial(mid, "bisect")):
                    lo = mid
                else:
                    hi = mid
        return lo, hi

    def make_reference(self):
        """Failure scenes: the reference run at estimate / 8 (same scheme; rk4 if that fails)."""
        rdt = float(f"{self.estimate / 8:.6g}")
        extra = ("output.interval=0.005",)
        tried = []
        for scheme, dt in ((self.scheme, rdt), ("rk4", None)):
            if dt is None:
                est4, _ = check_estimate(self.runner.exe, self.scene, "rk4", self.args.timeout)
                dt = float(f"{est4 / 8:.6g}")
            res = self.runner.run(self.scene, scheme, dt, extra)
            ok = (res["rc"] == 0 and "data" in res and res["data"][3]["status"] == "complete"
                  and np.all(np.isfinite(res["data"][1])))
            tried.append((scheme, dt, res))
            if ok:
                t, T, _, attrs = res["data"]
                self.ref = (t, T, attrs["events"])
                self.reference = {"scheme": scheme, "dt": dt, "command": self.cmd(dt, extra, scheme),
                                  "peak_tensions": [float(x) for x in np.max(T, axis=0)], "events": attrs["events"]}
                break
        # a reference attempt that failed is a trial like any other, judged against the one that worked
        for scheme, dt, res in tried[:-1] if self.ref else tried:
            rec = self.judge(res, dt, "reference (failed)", scheme, extra)
            self.trials.append(rec)
            log(f"    {self.name:22s} reference {scheme} dt={dt:.6g} rc={rec['rc']} {str(rec['status'])[:60]} "
                f"dev={rec['max_rel_dev']:.3g} {' '.join(rec['problems'])}")
        if self.ref is None:
            raise RuntimeError("no reference run completed (tried " + ", ".join(f"{s} at {d:.4g}" for s, d, _ in tried) + ")")
        if self.reference["scheme"] != self.scheme:
            self.note = f"reference: {self.reference['scheme']} at {self.reference['dt']:.4g} s ({self.scheme} at estimate/8 failed)"

    def measure(self):
        a = self.args
        self.estimate, self.what = check_estimate(self.runner.exe, self.scene, self.scheme, a.timeout)
        if self.failure:
            self.make_reference()
        self.limit, self.upper = self.bracket(lambda r: r["good"])
        self.file_estimate = self.cache[float(f"{self.estimate:.6g}")].get("file_dt_estimate")
        if not a.no_probes:
            for f in (2, 4):
                self.trial(self.estimate / f, f"probe estimate/{f}")
        # the limit again with noise-level monitor stops counted as good (what the scheme itself allows)
        if any(self.noise_alarm(r) for r in self.trials):
            self.limit2, self.upper2 = self.bracket(lambda r: r["good"] or self.noise_alarm(r))
        else:
            self.limit2 = self.upper2 = None

    def kinds(self, r):
        """The problem labels of one trial, the FALSE-ALARM? split by the heuristic."""
        kinds = list(r["problems"])
        if "FALSE-ALARM?" in kinds:
            kinds[kinds.index("FALSE-ALARM?")] = ("FALSE-ALARM? (below a good dt)" if self.below_good(r) else
                                                  "FALSE-ALARM? (noise-level)" if self.noise_alarm(r) else "FALSE-ALARM? (growing)")
        elif not r["good"] and self.below_good(r):
            kinds.append("NON-MONOTONIC")
        return kinds

    def problems(self, short=False):
        groups = {}
        for r in sorted(self.trials, key=lambda r: r["dt"]):
            for k in self.kinds(r):
                groups.setdefault(k, []).append(r)
        out = []
        for k, rs in groups.items():
            allowed = sum(r["dt"] <= self.allowed_dt() * (1 + 1e-5) for r in rs) if self.estimate else 0
            if short:
                span = f"{rs[0]['dt']:.3g}" if len(rs) == 1 else f"{rs[0]['dt']:.3g}..{rs[-1]['dt']:.3g}"
                txt = f"{k} x{len(rs)} at dt {span}"
                if k == "MISSED":
                    txt += f" (dev up to {max(r['max_rel_dev'] for r in rs):.2g})"
                if allowed:
                    txt += f", {allowed} at dt <= estimate"
                out.append(f"**{txt}**" if allowed else txt)
                continue
            if k.startswith("FALSE"):
                detail = ", ".join(f"{r['dt']:.3g} (t_stop {r.get('t_stop') or 0:.3g} s, dev {r.get('fine', r)['max_rel_dev']:.1e}"
                                   + (f", zig-zag x{r['fine']['zigzag_growth']:.2g}" if r.get('fine', {}).get('zigzag_growth') is not None else "") + ")"
                                   for r in rs)
            elif k == "MISSED":
                detail = ", ".join(f"{r['dt']:.3g} (dev {r['max_rel_dev']:.2g})" for r in rs)
            else:
                detail = ", ".join(f"{r['dt']:.3g}" for r in rs)
            out.append(f"{k} at dt = {detail}" + (f" [{allowed} at dt <= estimate]" if allowed else ""))
        return out

    def allowed_dt(self):
        """The largest dt a run accepts without --force: its own estimate (the file's
        dt_estimate, after statics), or the check's where no run gave one."""
        return max(self.estimate or 0.0, self.file_estimate or 0.0)

    @classmethod
    def from_summary(cls, d, args):
        c = cls(None, os.path.join(HERE, d["scene"] + ".yaml"), d["scheme"], args)
        c.estimate, c.what, c.file_estimate = d["estimate"], d["limited_by"], d["file_dt_estimate"]
        c.limit, c.upper = d["measured_limit"], d["first_bad_above"]
        c.limit2, c.upper2 = d["limit_ignoring_noise_alarms"], d["first_bad_above_ignoring_noise_alarms"]
        c.note, c.trials, c.reference = d["note"], d["trials"], d.get("reference")
        return c

    def summary(self):
        d = {"scene": self.name, "scheme": self.scheme, "estimate": self.estimate, "file_dt_estimate": self.file_estimate,
             "limited_by": self.what, "measured_limit": self.limit, "first_bad_above": self.upper,
             "limit_ignoring_noise_alarms": self.limit2, "first_bad_above_ignoring_noise_alarms": self.upper2,
             "criterion": (f"complete, finite, end tensions within {self.args.failure_tol:.0%} of the reference's peak"
                           if self.failure else f"complete, end tensions within {self.args.rest_tol:.0%} of t = 0"),
             "rest_noise_floor": self.floor(), "note": self.note, "problems": self.problems(),
             "problems_short": self.problems(short=True), "trials": self.trials}
        if self.failure:
            d["reference"] = self.reference
        return d


def fmt(x):
    return "-" if x is None else f"{x:.4g}"


def write_outputs(cells, args, meta):
    os.makedirs(args.out, exist_ok=True)
    summaries = [c.summary() for c in cells]
    cellmap = {(c.name, c.scheme): c for c in cells}
    with open(os.path.join(args.out, "trials.json"), "w") as f:
        json.dump({"meta": meta, "cells": summaries}, f, indent=1, default=str)
    lines = ["# Stability matrix: estimated against measured stable time step", "",
             f"Generated by `tests/stability/stability_matrix.py` {meta['started']} ({meta['mode']}, "
             f"bisection to {args.width:.0%}); moorfarm sha256 {meta['binary_sha256'][:12]}, "
             f"binary mtime {meta['binary_mtime']}; {meta['runs']} runs, {meta['elapsed_s']:.0f} s.", "",
             "Good run: exit 0, status `complete`, every end tension within "
             f"{args.rest_tol:.0%} of its t = 0 value throughout (failure scenes: complete, finite, end tensions "
             f"within {args.failure_tol:.0%} of the peak of a reference run at estimate/8). "
             "Measured limit: the largest good dt found; ratio = estimate / measured (< 1: the estimate is "
             "conservative, > 1: the estimate allows unstable steps). Problems: MISSED = complete but not at rest "
             "(monitor missed it); FALSE-ALARM? = exit 3 while still at rest up to the stop (checked on a fine "
             "record; split by a heuristic into noise-level and growing, the latter most likely a real instability caught early); "
             "NON-MONOTONIC = another bad run below a good dt; TIMEOUT; in bold: problems at dt <= the estimate "
             "(the larger of check's and the run's), i.e. at steps the guard allows. Raw trials: `trials.json`.", "",
             "Estimate: `moorfarm check` (at the static equilibrium, as a run sees it), and where it differs, the "
             "run's own `dt_estimate` (what a run refuses to exceed without --force) with its ratio.", "",
             "| scene | scheme | estimate [s] | measured limit [s] | ratio est/meas | estimate limited by | problems |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for s in summaries:
        lim = s["measured_limit"]
        if lim is None:
            meas = f"< {fmt(s['first_bad_above'])}" if s["first_bad_above"] else "-"
            ratio = "-"
        elif s["first_bad_above"] is None:
            meas = f"> {fmt(lim)} (cap)"
            ratio = f"< {s['estimate'] / lim:.3g}"
        else:
            meas = fmt(lim)
            ratio = f"{s['estimate'] / lim:.3g}"
        if s["limit_ignoring_noise_alarms"] is not None or s["first_bad_above_ignoring_noise_alarms"] is not None:
            l2 = s["limit_ignoring_noise_alarms"]
            meas += f" (ignoring noise-level monitor stops: {fmt(l2) if l2 else '< ' + fmt(s['first_bad_above_ignoring_noise_alarms'])}"
            meas += f", ratio {s['estimate'] / l2:.3g})" if l2 else ")"
        est = fmt(s["estimate"])
        fe = s["file_dt_estimate"]
        if fe and s["estimate"] and abs(fe / s["estimate"] - 1) > 1e-3:
            est += f" (run: {fmt(fe)})"
            if lim:
                ratio += f" (run: {fe / lim:.3g})"
        probs = "; ".join(s["problems_short"]) or ""
        if s["note"]:
            probs = (probs + "; " if probs else "") + s["note"]
        lines.append(f"| {s['scene']} | {s['scheme']} | {est} | {meas} | {ratio} | {s['limited_by']} | {probs} |")
    schemes = [x for x in SCHEMES if any(s["scheme"] == x for s in summaries)]
    scenes = list(dict.fromkeys(s["scene"] for s in summaries))
    lines += ["", "## Ratio estimate / measured limit at a glance", "",
              "(check's estimate / measured; in brackets the run's own dt_estimate / measured where it differs; "
              "< 1: conservative; ~1: sharp; > 1: the estimate allows steps that fail; ! marks a cell with a "
              "problem at dt <= the estimate)", "",
              "| scene | " + " | ".join(schemes) + " |", "| --- |" + " --- |" * len(schemes)]
    for sc in scenes:
        row = []
        for x in schemes:
            c = next((c for c in summaries if c["scene"] == sc and c["scheme"] == x), None)
            if c is None or c["estimate"] is None:
                row.append("")
                continue
            if c["measured_limit"] is None:
                v = "no good dt"
            elif c["first_bad_above"] is None:
                v = f"< {c['estimate'] / c['measured_limit']:.2f}"
            else:
                v = f"{c['estimate'] / c['measured_limit']:.2f}"
                fe = c["file_dt_estimate"]
                if fe and abs(fe / c["estimate"] - 1) > 1e-3:
                    v += f" (run {fe / c['measured_limit']:.2f})"
            if any(p.startswith("**") for p in c["problems_short"]):
                v += " !"
            row.append(v)
        lines.append(f"| {sc} | " + " | ".join(row) + " |")
    lines += ["", "## Verdict problems, one command each (run from the repository root)", ""]
    for s in summaries:
        for r in sorted(s["trials"], key=lambda r: r["dt"]):
            if not r["problems"]:
                continue
            fine = r.get("fine")
            what = f"rc {r['rc']}, status `{str(r['status'])[:160]}`, max deviation {r['max_rel_dev']:.3g}"
            if fine:
                what += f"; fine record (every {fine['interval']:.3g} s): rc {fine['rc']}, deviation {fine['max_rel_dev']:.3g}"
                if fine.get("zigzag_growth") is not None:
                    what += f", zig-zag {fine['zigzag_first_last_m'][0]:.2g} -> {fine['zigzag_first_last_m'][1]:.2g} m (x{fine['zigzag_growth']:.2g})"
            allowed = " (dt <= estimate)" if r["dt"] <= cellmap[(s['scene'], s['scheme'])].allowed_dt() * (1 + 1e-5) else ""
            lines.append(f"- {s['scene']} / {r['scheme']} dt {r['dt']:.6g}{allowed} ({r['purpose']}): "
                         f"{', '.join(cellmap[(s['scene'], s['scheme'])].kinds(r))}: {what}  ")
            lines.append(f"  `{r['command']}`")
    with open(os.path.join(args.out, "matrix.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenes", help="comma-separated scene names (default: every *.yaml here)")
    p.add_argument("--schemes", default=",".join(SCHEMES))
    p.add_argument("--quick", action="store_true", help="bisect to 10 %% instead of 3 %%")
    p.add_argument("--width", type=float, help="relative bracket width to stop at (default 0.03, --quick 0.10)")
    p.add_argument("--rest-tol", type=float, default=0.01)
    p.add_argument("--failure-tol", type=float, default=0.05)
    p.add_argument("--max-factor", type=float, default=64.0, help="bracket at most this far from the estimate")
    p.add_argument("--no-probes", action="store_true", help="skip the probes at estimate/2 and /4")
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per moorfarm run")
    p.add_argument("--moorfarm", default=os.path.join(ROOT, "build", "src", "moorfarm"))
    p.add_argument("--out", default=HERE)
    p.add_argument("--reuse", metavar="TRIALS_JSON", help="take trials already in this trials.json (same binary) instead of rerunning them")
    p.add_argument("--render", metavar="TRIALS_JSON", help="only rewrite matrix.md (and trials.json) in --out from a trials.json")
    args = p.parse_args()
    args.width = args.width or (0.10 if args.quick else 0.03)
    if args.render:
        with open(args.render) as f:
            data = json.load(f)
        meta = data["meta"]
        args.width, args.rest_tol, args.failure_tol = meta["width"], meta["rest_tol"], meta["failure_tol"]
        write_outputs([Cell.from_summary(d, args) for d in data["cells"]], args, meta)
        return
    args.duration_hint = 30.0
    if args.scenes:
        scenes = [os.path.join(HERE, s if s.endswith(".yaml") else s + ".yaml") for s in args.scenes.split(",")]
    else:
        scenes = sorted(glob.glob(os.path.join(HERE, "*.yaml")))
    schemes = args.schemes.split(",")
    for s in scenes:
        if not os.path.exists(s):
            sys.exit(f"no scene {s}")
    for s in schemes:
        if s not in SCHEMES:
            sys.exit(f"unknown scheme {s}")
    tmp = tempfile.mkdtemp(prefix="stability_matrix_")
    t0 = time.time()
    try:
        exe = snapshot_binary(args.moorfarm, tmp)
        meta = {"started": datetime.datetime.now().isoformat(timespec="seconds"), "mode": "quick" if args.quick else "full",
                "binary": args.moorfarm, "binary_sha256": sha256(exe),
                "binary_mtime": datetime.datetime.fromtimestamp(os.path.getmtime(args.moorfarm)).isoformat(timespec="seconds"),
                "argv": sys.argv[1:], "rest_tol": args.rest_tol, "failure_tol": args.failure_tol, "width": args.width}
        if args.reuse:
            with open(args.reuse) as f:
                old = json.load(f)
            if old["meta"]["binary_sha256"] != meta["binary_sha256"]:
                sys.exit("--reuse: that trials.json was made by another moorfarm binary")
            for d in old["cells"]:
                for r in d["trials"]:
                    if r["scheme"] == d["scheme"] and not r["purpose"].startswith("reference"):
                        REUSE[(d["scene"], d["scheme"], r["dt"])] = r
            meta["reused_trials"] = len(REUSE)
            meta["reused_from"] = old["meta"]
        runner = Runner(exe, tmp, args.timeout)
        cells = []
        for scene in scenes:
            for scheme in schemes:
                c = Cell(runner, scene, scheme, args)
                log(f"== {c.name} x {scheme}")
                try:
                    c.measure()
                except Exception as e:  # keep going; the cell reports it
                    c.note = f"error: {e}"
                    log(f"   error: {e}")
                cells.append(c)
                meta.update(runs=runner.runs, elapsed_s=time.time() - t0)
                write_outputs(cells, args, meta)
                log(f"   estimate {fmt(getattr(c, 'estimate', None))} measured {fmt(getattr(c, 'limit', None))} "
                    f"problems: {'; '.join(c.problems())}")
        meta.update(runs=runner.runs, elapsed_s=time.time() - t0)
        write_outputs(cells, args, meta)
        log(f"done: {runner.runs} runs in {time.time() - t0:.0f} s -> {args.out}/matrix.md, trials.json")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
