#!/usr/bin/env bash
# SIGKILL inside a flush (off CI: about 5 minutes for 200). The OC4 mooring runs with a record
# every step, so a block of 64 is flushed every 64 steps and a kill at a random moment often
# lands inside one. Counted: files whose whole /time (and tensions, positions) does not read
# (HDF5's metadata half written: not moorfarm's to prevent) and files whose first `records`
# rows do not read or hold an unwritten row (the file's own count: must be none).
#   tests/scripts/kill_in_flush.sh MOORFARM OUTDIR [N=200]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$1 dir=$2 n=${3:-200}
mkdir -p "$dir"
out=$dir/kill_in_flush.h5
whole_bad=0 counted_bad=0
for i in $(seq "$n"); do
  rm -f "$out"
  "$exe" run "$here/../../farm/oc4_semi.yaml" -o "$out" -q --set solver.duration=100000 \
    --set output.interval=0.002 >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v k="$i" 'BEGIN {srand(k); printf "%.3f", 0.4 + 1.2 * rand()}')"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  verdict=$(/usr/bin/python3 - "$out" <<'PY'
import sys
import h5py
try:
    f = h5py.File(sys.argv[1], "r")
except OSError as e:
    print(f"counted-bad whole-bad: does not open ({e})")
    sys.exit()
n = int(f.attrs["records"])
names = ["/time", "/lines/tension_a", "/lines/tension_b", "/points/position"]
whole = "whole-ok"
try:
    for name in names:
        f[name][()]
except OSError:
    whole = "whole-bad"
counted = "counted-ok"
try:
    t = f["/time"][:n]
    rows = [f[name][:n] for name in names[1:]]
    if (n > 1 and not (t[1:] > t[:-1]).all()) or (rows[1] <= 0).any():
        counted = "counted-bad"  # a row the file counts that was never written (zeros)
except OSError:
    counted = "counted-bad"
print(f"{counted} {whole}: {n} records counted, /time {f['/time'].shape[0]} long")
PY
)
  case $verdict in *whole-bad*) whole_bad=$((whole_bad + 1)); echo "kill $i: $verdict" ;; esac
  case $verdict in counted-bad*) counted_bad=$((counted_bad + 1)); echo "kill $i: $verdict" ;; esac
done
echo "$n kills: whole datasets unreadable in $whole_bad, the counted records in $counted_bad"
[ "$counted_bad" -eq 0 ]
