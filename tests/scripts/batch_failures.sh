#!/usr/bin/env bash
# A batch whose cases diverge or have bad input records each as failed with its reason, goes
# on, and ends complete; the batch file is then protected: running again without --resume is
# refused, --resume of a finished batch runs nothing, and --resume with another job is refused.
# First, a batch refused for its ranks per case leaves no file, so the corrected run needs no
# --resume.
#   tests/scripts/batch_failures.sh MOORFARM SOURCE_DIR OUTDIR
set -euo pipefail
exe=$1 src=$2 dir=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
out=$dir/failing_cases.h5
rm -f "$out" "$out.partial"
job=$src/tests/jobs/failing_cases.yaml
if mpirun -n 2 --oversubscribe "$exe" batch "$job" -o "$out" --force --ranks-per-case 5 2>"$dir/rpc.log"; then
  echo "ranks_per_case 5 on 2 ranks not refused"; exit 1
fi
grep -q "ranks_per_case = 5 but the batch runs on 2 ranks" "$dir/rpc.log"
if [ -e "$out" ] || [ -e "$out.partial" ]; then echo "the refused batch left a file"; exit 1; fi
mpirun -n 2 --oversubscribe "$exe" batch "$job" -o "$out" --force 2>"$dir/failing.log"
grep -q "3 failed (see /cases/error)" "$dir/failing.log"
/usr/bin/python3 - "$out" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["status"] == b"complete", f.attrs["status"]
    status = f["/cases/status"][()].tolist()
    errors = [e.decode() for e in f["/cases/error"][()]]
    assert status == [1, 2, 2, 2], status
    assert errors[0] == "", errors[0]
    assert errors[1].startswith("numerical error: the simulation diverged at t = "), errors[1]
    for c in (2, 3):
        assert f"failing_cases.yaml, case {c} (--set line_types.oc4_chain.EA=-1.0): line_types.oc4_chain.EA: -1 is out of range" in errors[c], errors[c]
    assert f["/statistics"].attrs["cases_done"] == 1 and f["/statistics"].attrs["cases_failed"] == 3
    t = f["/summary/tension_max"][()]
    assert (t[0] > 1e5).all(), "the finished case has its summary"
    assert (t[1:] != t[1:]).all(), "failed cases keep no summary (NaN)"
print("failed cases recorded with their reasons; the batch finished")
PY
# Running again over the file is refused; --resume of a finished batch runs nothing.
if "$exe" batch "$job" -o "$out" --force 2>"$dir/again.log"; then echo "overwrite not refused"; exit 1; fi
grep -q "already exists: pass --resume" "$dir/again.log"
"$exe" batch "$job" -o "$out" --force --resume 2>"$dir/resume.log"
grep -q "0 to run (4 already in" "$dir/resume.log"
# Another job (here: the same with one more override) must not resume this file.
if "$exe" batch "$job" -o "$out" --force --resume --set solver.duration=3 2>"$dir/other.log"; then
  echo "resume by another job not refused"; exit 1
fi
grep -q "cannot resume: it was written for a different job" "$dir/other.log"
echo "the batch file is protected: overwrite refused, finished batch resumes to nothing, other job refused"
