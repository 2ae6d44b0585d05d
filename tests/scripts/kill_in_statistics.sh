#!/usr/bin/env bash
# A batch killed inside its final statistics write (at each write into the statistics copy,
# at its close, just before its rename; under gdb, tests/scripts/kill_in_statistics.py) leaves
# the batch file as it was before the statistics began: it opens, says running, and --resume
# finishes it equal to the bit to an uninterrupted batch. (Once the statistics were written
# into the batch file itself, and a kill there left "addr overflow" and lost every case.)
#   tests/scripts/kill_in_statistics.sh MOORFARM JOB OUTDIR [-- --set KEY=VALUE ...]
set -euo pipefail
exe=$1 job=$2 dir=$3
shift 3
[ $# -gt 0 ] && shift
extra=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$dir"
ref=$dir/uninterrupted.h5
rm -f "$ref"
"$exe" batch "$job" -o "$ref" -q "${extra[@]}" 2>/dev/null
points="write:1 write:3 write:6 close rename"
for at in $points; do
  cut=$dir/killed_${at/:/_}.h5
  rm -f "$cut" "$cut.partial" "$cut.statistics.partial"
  KILL_AT=$at gdb -q -batch -x "$here/kill_in_statistics.py" --args "$exe" batch "$job" -o "$cut" -q "${extra[@]}" \
    > "$dir/gdb_${at/:/_}.log" 2>&1 || true
  grep -q "kill_in_statistics: SIGKILL at" "$dir/gdb_${at/:/_}.log" || { echo "$at: the kill point was never reached"; cat "$dir/gdb_${at/:/_}.log"; exit 1; }
  /usr/bin/python3 - "$cut" "$at" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:  # it opens
    status = f.attrs["status"]
    assert status == b"running", f"{sys.argv[2]}: status {status!r} after a kill inside the statistics"
    assert "statistics" not in f, f"{sys.argv[2]}: half-written statistics in the batch file"
    assert (f["/cases/status"][()] != 0).all(), f"{sys.argv[2]}: a finished case was lost"
PY
  "$exe" batch "$job" -o "$cut" -q --resume "${extra[@]}" 2> "$dir/resume_${at/:/_}.log"
  PYTHONPATH="$here" /usr/bin/python3 - "$ref" "$cut" "$at" <<'PY'
import sys
import h5py
import same_batch
with h5py.File(sys.argv[1], "r") as ref, h5py.File(sys.argv[2], "r") as cut:
    assert cut.attrs["status"] == b"complete", cut.attrs["status"]
    count, differs = same_batch.compared(ref, cut)
    assert differs is None, f"{sys.argv[3]}: dataset {differs} differs from the uninterrupted batch"
    print(f"killed at {sys.argv[3]}: the file opened as running with every case; resumed, {count} datasets identical")
PY
  [ ! -e "$cut.statistics.partial" ] || { echo "$at: the resume left $cut.statistics.partial"; exit 1; }
done
echo "all kill points inside the statistics: resumed identical"
