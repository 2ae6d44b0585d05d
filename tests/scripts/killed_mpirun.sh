#!/usr/bin/env bash
# mpirun killed: its ranks die with it and write nothing more. Killed with SIGKILL, mpirun
# once left its ranks stepping and writing for a second or more, so a --resume started at
# once would share the file with them. A run on 2 ranks and a batch on 2 ranks are started,
# mpirun alone is killed once results are in; the ranks must be gone within 0.5 s (the
# parent-death signal acts at once; the margin is for process teardown on a loaded machine),
# the file must not change afterwards and must open as `running`; the batch is then resumed
# at once and must equal an uninterrupted run (tests/scripts/killed_batch.sh does that part).
#   tests/scripts/killed_mpirun.sh MOORFARM FARM JOB OUTDIR [-- --set KEY=VALUE ...]  (the batch's)
set -euo pipefail
exe=$1 farm=$2 job=$3 dir=$4
shift 4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
out=$dir/killed_mpirun.h5
rm -f "$out" "$out.partial"
mpirun -n 2 --oversubscribe "$exe" run "$farm" -o "$out" -q --set solver.duration=100000 2>/dev/null &
launcher=$!
records() {
  /usr/bin/python3 -c "import h5py,sys; print(len(h5py.File(sys.argv[1],'r')['/time']))" "$out" 2>/dev/null || echo 0
}
for _ in $(seq 600); do
  sleep 0.05
  [ "$(records)" -ge 64 ] && break
done
[ "$(records)" -ge 64 ] || { echo "the run wrote no block of records in 30 s"; exit 1; }
kill -9 "$launcher"
t0=$(date +%s%N)
gone=""
for _ in $(seq 500); do
  if ! pgrep -f -- "-o $out" > /dev/null; then gone=$(( ($(date +%s%N) - t0) / 1000000 )); break; fi
  sleep 0.01
done
[ -n "$gone" ] || { echo "ranks still running 5 s after mpirun was killed"; pkill -9 -f -- "-o $out"; exit 1; }
state=$(stat -c '%s %Y.%y' "$out")
sleep 1
[ "$(stat -c '%s %Y.%y' "$out")" = "$state" ] || { echo "the file changed after the ranks were gone"; exit 1; }
/usr/bin/python3 - "$out" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["status"] == b"running", f.attrs["status"]
PY
echo "run: ranks gone ${gone} ms after mpirun was killed; the file unchanged since and opens as running"
[ "$gone" -le 500 ] || { echo "too slow: over 500 ms"; exit 1; }
KILL=launcher bash "$(dirname "$0")/killed_batch.sh" "$exe" "$job" "$dir/batch" 2 2 "$@"
