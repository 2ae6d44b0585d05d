#!/usr/bin/env bash
# Rank independence of a batch: the job run on one rank and then on each RANKS:GROUP layout
# (RANKS ranks, GROUP ranks per case; uneven groups allowed) writes batch files whose per-case
# numbers (summaries, events, series, the case table but for wall time and group size) and
# statistics are identical to the bit.
#   tests/scripts/batch_identical.sh MOORFARM JOB OUTDIR LAYOUT... [-- --set KEY=VALUE ...]
set -euo pipefail
exe=$1 job=$2 dir=$3
shift 3
layouts=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do layouts+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
name=$(basename "$job" .yaml)
rm -f "$dir/$name".*.h5
"$exe" batch "$job" -o "$dir/$name.1x1.h5" -q "${extra[@]}" 2>/dev/null
files=()
for l in "${layouts[@]}"; do
  n=${l%:*} g=${l#*:}
  mpirun -n "$n" --oversubscribe "$exe" batch "$job" -o "$dir/$name.${n}x$g.h5" -q --ranks-per-case "$g" "${extra[@]}" 2>/dev/null
  files+=("$dir/$name.${n}x$g.h5")
done
/usr/bin/python3 - "$dir/$name.1x1.h5" "${files[@]}" <<'PY'
import sys
import h5py
import numpy as np
ref_path, others = sys.argv[1], sys.argv[2:]
# How a case ran, not what it computed: which case's static solve a case reused depends on
# which cases its group ran before it.
not_compared = {"cases/wall_time", "cases/ranks", "cases/statics_from"}
with h5py.File(ref_path, "r") as ref:
    names = []
    ref.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    assert ref.attrs["status"] == b"complete", ref.attrs["status"]
    status = ref["/cases/status"][()]
    assert (status == 1).all(), f"cases not finished in the one-rank run: {np.flatnonzero(status != 1)}"
    events = int(ref["/events/count"][()].sum())
    solved_here = ref["/cases/statics_from"][()] == np.arange(len(status))
    reused_cases = set()
    assert events > 0, "the batch should have failures to compare"
    for path in others:
        with h5py.File(path, "r") as f:
            assert f.attrs["status"] == b"complete", (path, f.attrs["status"])
            for n in names:
                if n in not_compared:
                    continue
                a, b = ref[n][()], f[n][()]
                assert a.shape == b.shape, (path, n, a.shape, b.shape)
                if a.dtype == np.float64:
                    same = np.array_equal(a.view(np.uint64), b.view(np.uint64))  # bit for bit, NaN included
                else:
                    same = np.array_equal(a, b)
                assert same, f"{path}: dataset {n} differs from the one-rank run"
            ranks = sorted(set(f["/cases/ranks"][()].tolist()))
            # Cases whose equilibrium one file reused and the other solved again: their
            # identical numbers show that reuse changes nothing.
            solved = f["/cases/statics_from"][()] == np.arange(len(status))
            reused_cases |= set(np.flatnonzero(solved != solved_here).tolist())
            print(f"{path}: identical, cases run by groups of {ranks} ranks")
    assert reused_cases, "no case reused its equilibrium in one run and solved it in another"
    print(f"{len(reused_cases)} cases solved their statics in one run and reused another case's in another")
    print(f"{len(status)} cases, {len(names) - len(not_compared)} datasets, {events} failure events: identical "
          f"at 1 rank and at {', '.join(p.split('.')[-2] for p in others)} (ranks x ranks per case)")
PY
