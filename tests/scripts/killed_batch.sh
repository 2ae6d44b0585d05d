#!/usr/bin/env bash
# Resume: a batch on RANKS ranks killed with SIGKILL part-way (every process; or, with
# KILL=launcher, mpirun alone; with KILL=rank:N, one rank) leaves a file that opens; the
# same batch with --resume on RESUME ranks runs exactly the cases that were not finished
# (those that were keep their rows untouched), and the result equals an uninterrupted one-rank
# run to the bit.
#   tests/scripts/killed_batch.sh MOORFARM JOB OUTDIR RANKS RESUME [-- --set KEY=VALUE ...]
set -euo pipefail
exe=$1 job=$2 dir=$3 ranks=$4 again=$5
shift 5
[ $# -gt 0 ] && shift
extra=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
ref=$dir/uninterrupted.h5 cut=$dir/killed.h5
rm -f "$ref" "$cut" "$cut.partial"
"$exe" batch "$job" -o "$ref" -q "${extra[@]}" 2>/dev/null
mpirun -n "$ranks" --oversubscribe "$exe" batch "$job" -o "$cut" -q "${extra[@]}" 2>/dev/null &
pid=$!
# Wait until a few cases are in, then kill every rank without warning.
done_cases() {
  /usr/bin/python3 -c "import h5py,sys; print(int((h5py.File(sys.argv[1],'r')['/cases/status'][()] != 0).sum()))" "$cut" 2>/dev/null || echo 0
}
for _ in $(seq 600); do
  sleep 0.05
  [ "$(done_cases)" -ge 4 ] && break
done
if [[ "${KILL:-all}" == rank:* ]]; then
  # One rank lost mid-case (KILL=rank:N, the N-th process mpirun started, 1 = rank 0): mpirun
  # aborts the others, and what the file holds must resume like any kill.
  victim=$(pgrep -P "$pid" | sort -n | sed -n "${KILL#rank:}p")
  [ -n "$victim" ] || { echo "no rank ${KILL#rank:} under mpirun"; exit 1; }
  kill -9 "$victim"
  wait "$pid" 2>/dev/null || true
  for _ in $(seq 300); do pgrep -f -- "-o $cut" > /dev/null || break; sleep 0.01; done
elif [ "${KILL:-all}" = launcher ]; then
  # mpirun alone (tests/scripts/killed_mpirun.sh): its ranks must go with it, at once, and
  # the resume below starts as soon as they have.
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  for _ in $(seq 50); do pgrep -f -- "-o $cut" > /dev/null || break; sleep 0.01; done
  if pgrep -f -- "-o $cut" > /dev/null; then echo "batch ranks still running 0.5 s after mpirun was killed"; pkill -9 -f -- "-o $cut"; exit 1; fi
else
  pkill -9 -f -- "-o $cut" || true
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
fi
before=$(/usr/bin/python3 - "$cut" "$dir/before.json" <<'PY'
import json
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:  # it opens
    status = f["/cases/status"][()]
    assert f.attrs["status"] == b"running", f.attrs["status"]
    n = int((status != 0).sum())
    assert 4 <= n < len(status), f"{n} of {len(status)} cases finished when killed: cannot test resume"
    wall = f["/cases/wall_time"][()]
    json.dump({str(c): float(wall[c]) for c in range(len(status)) if status[c] != 0}, open(sys.argv[2], "w"))
    print(n)
PY
)
mpirun -n "$again" --oversubscribe "$exe" batch "$job" -o "$cut" -q --resume "${extra[@]}" 2>"$dir/resume.log"
PYTHONPATH="$(dirname "$0")" /usr/bin/python3 - "$ref" "$cut" "$dir/resume.log" "$before" "$dir/before.json" <<'PY'
import json
import re
import sys
import h5py
import same_batch
ref_path, cut_path, log_path, before = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
log = open(log_path).read()
m = re.search(r"(\d+) to run \((\d+) already in", log)
assert m and int(m.group(2)) == before, log
to_run = int(m.group(1))
ran = int(re.search(r"(\d+) cases ran in", log).group(1))
assert ran == to_run, f"resume ran {ran} cases, {to_run} were left"
with h5py.File(ref_path, "r") as ref, h5py.File(cut_path, "r") as cut:
    assert cut.attrs["status"] == b"complete", cut.attrs["status"]
    assert before + ran == len(ref["/cases/status"]), "every case exactly once"
    wall = cut["/cases/wall_time"][()]
    for c, w in json.load(open(sys.argv[5])).items():
        assert wall[int(c)] == w, f"case {c} finished before the kill but was run again"
    count, differs = same_batch.compared(ref, cut)
    assert differs is None, f"dataset {differs} differs from the uninterrupted run"
print(f"killed with {before} cases finished; resume ran the other {ran}; {count} datasets identical to the uninterrupted run")
PY
