#!/usr/bin/env bash
# A run killed with SIGKILL part-way leaves a result file that opens, holds every record
# written so far (blocks are flushed as they are written), and whose status is not "complete".
# The file says how many records it holds (attribute `records`, set once a block's flush is
# done): those rows read, whatever a kill inside the next flush left beyond them.
#   tests/scripts/killed_run.sh MOORFARM FARM OUT.h5 [RANKS]
# With RANKS the run goes through mpirun and every rank is killed.
set -euo pipefail
exe=$1 farm=$2 out=$3 ranks=${4:-}
rm -f "$out"
if [ -n "$ranks" ]; then
  mpirun -n "$ranks" --oversubscribe "$exe" run "$farm" -o "$out" -q --set solver.duration=100000 --set output.interval=0.1 &
else
  "$exe" run "$farm" -o "$out" -q --set solver.duration=100000 --set output.interval=0.1 &
fi
pid=$!
# Wait until at least one block of records has reached the file, then kill without warning.
for _ in $(seq 200); do
  sleep 0.05
  n=$(/usr/bin/python3 -c "import h5py,sys; print(int(h5py.File(sys.argv[1],'r').attrs['records']))" "$out" 2>/dev/null || echo 0)
  [ "$n" -ge 64 ] && break
done
pkill -9 -f -- "-o $out" || true  # every process writing this file (all ranks)
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
/usr/bin/python3 - "$out" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    status = f.attrs["status"].decode()
    n = int(f.attrs["records"])
    assert status == "running", f"status {status!r}: a killed run must not look complete"
    assert n >= 64, f"only {n} records survived"
    # Each dataset is at least that long (a flush killed may have lengthened some of them).
    assert f["/time"].shape[0] >= n and f["/lines/tension_b"].shape[0] >= n, "fewer rows than records"
    t = f["/time"][:n]
    tension = f["/lines/tension_b"][:n]
    assert (t[1:] > t[:-1]).all(), "times not increasing"
    assert (tension > 0).all(), "a record the file says it holds has a zero tension (not written)"
    print(f"killed run: file opens, status {status!r}, {n} records up to t = {t[-1]:.1f} s")
PY
