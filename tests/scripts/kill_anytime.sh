#!/usr/bin/env bash
# SIGKILL at random moments, not only at comfortable ones (off CI: a few minutes).
#  run:   the paper's demonstration (statics of some seconds, then dynamics) killed at N moments
#         drawn over its whole wall time, statics included: every file left opens, says
#         `running` (or `complete` when the kill came after the end), and its datasets agree
#         in length with /time, whose values increase.
#  batch: jobs/sea_states.yaml (shortened) killed at N moments drawn over its whole wall time,
#         creation and final statistics included; then --resume, itself killed at a random
#         moment every other time, and --resume again to the end: every file opens, and the
#         finished batch equals an uninterrupted one to the bit (every case exactly once).
#   tests/scripts/kill_anytime.sh MOORFARM OUTDIR [N=20] [SEED=1]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$1 dir=$2 n=${3:-20} seed=${4:-1}
root=$here/../..
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$dir"
# The k-th random delay in [0, max) seconds, to the millisecond (from SEED and k alone: a
# subshell does not advance bash's $RANDOM). Every 4th falls in the last 3 % of the time,
# where the batch writes its statistics and a run its last block.
delay() {
  awk -v m="$1" -v k="$2" -v s="$seed" 'BEGIN {srand(7919 * s + k); f = rand(); if (k % 4 == 0) f = 0.97 + 0.03 * f;
                                              printf "%.3f", m * f}'
}
wall() { local t0; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {print b - a}'; }
killat() {  # killat SECONDS CMD...: run CMD, SIGKILL it after SECONDS (if still running)
  local s=$1; shift
  "$@" >/dev/null 2>&1 &
  local pid=$!
  sleep "$s"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}

echo "== run: farm/shared_mooring_demo.yaml, 60 s"
run=(run "$root/farm/shared_mooring_demo.yaml" -q --set solver.duration=60 --set output.interval=0.05)
total=$(wall "$exe" "${run[@]}" -o "$dir/run_full.h5")
echo "uninterrupted: $total s"
bad=0
for i in $(seq "$n"); do
  s=$(delay "$total" "$i")
  rm -f "$dir/run_killed.h5"
  killat "$s" "$exe" "${run[@]}" -o "$dir/run_killed.h5"
  verdict=$(/usr/bin/python3 - "$dir/run_killed.h5" <<'PY'
import os
import sys
import h5py
path = sys.argv[1]
if not os.path.exists(path):
    print("no file yet")
    sys.exit(0)
try:
    with h5py.File(path, "r") as f:
        status = f.attrs["status"].decode()
        n = int(f.attrs["records"])  # the records the file says it holds: those must read
        t = f["/time"][:n]
        lengths = set()
        f.visititems(lambda name, o: lengths.add(o.shape[0]) if isinstance(o, h5py.Dataset) and
                     o.maxshape and o.maxshape[0] is None and name != "events" else None)
        ok = status in ("running", "complete") and bool(lengths) and min(lengths) >= n and (n < 2 or (t[1:] > t[:-1]).all())
        print(("ok" if ok else "BAD") + f": status {status!r}, {n} records")
except OSError as e:
    print(f"BAD: does not open ({e})")
PY
)
  case $verdict in BAD*) bad=$((bad + 1)) ;; esac
  echo "kill at $s s: $verdict"
done
echo "run: $bad of $n kills left a bad file"

echo "== batch: jobs/sea_states.yaml, 10 s cases"
job=$root/jobs/sea_states.yaml
set_=(--set solver.duration=10)
ref=$dir/batch_full.h5
rm -f "$ref"
total=$(wall "$exe" batch "$job" -o "$ref" -q "${set_[@]}")
echo "uninterrupted: $total s"
bbad=0
for i in $(seq "$n"); do
  cut=$dir/batch_killed.h5
  rm -f "$cut" "$cut.partial" "$cut.statistics.partial"
  s=$(delay "$total" "$((100 + i))")
  killat "$s" "$exe" batch "$job" -o "$cut" -q "${set_[@]}"
  note="killed at $s s"
  [ -e "$cut.statistics.partial" ] && note="$note (inside the final statistics)"
  if [ ! -e "$cut" ]; then
    note="$note (before the file was in place)"
    "$exe" batch "$job" -o "$cut" -q "${set_[@]}" >/dev/null 2>&1
  else
    if [ $((i % 2)) -eq 0 ]; then
      r=$(delay "$total" "$((200 + i))")
      killat "$r" "$exe" batch "$job" -o "$cut" -q --resume "${set_[@]}"
      note="$note, its resume killed at $r s"
      [ -e "$cut.statistics.partial" ] && note="$note (inside its statistics)"
    fi
    "$exe" batch "$job" -o "$cut" -q --resume "${set_[@]}" >/dev/null 2>"$dir/resume.err" ||
      note="$note; resume failed: $(tail -1 "$dir/resume.err")"
  fi
  verdict=$(PYTHONPATH="$(dirname "$0")" /usr/bin/python3 - "$ref" "$cut" <<'PY'
import sys
import h5py
import same_batch
try:
    with h5py.File(sys.argv[1], "r") as ref, h5py.File(sys.argv[2], "r") as cut:
        if cut.attrs["status"] != b"complete":
            print(f"BAD: status {cut.attrs['status']!r}")
            sys.exit(0)
        count, differs = same_batch.compared(ref, cut)
        print(f"BAD: {differs} differs from the uninterrupted batch" if differs else f"ok: complete, {count} datasets identical")
except OSError as e:
    print(f"BAD: does not open ({e})")
PY
)
  case $verdict in BAD*) bbad=$((bbad + 1)) ;; esac
  echo "$note: $verdict"
done
echo "batch: $bbad of $n kills ended in a bad file"
[ $bad -eq 0 ] && [ $bbad -eq 0 ]
