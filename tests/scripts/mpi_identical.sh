#!/usr/bin/env bash
# Partition independence: the farm run on 1 rank and on each of the given rank counts writes
# result files whose every dataset (tensions, positions, bodies, events ...) is identical to
# the bit. Bad partition requests are tested elsewhere.
#   tests/scripts/mpi_identical.sh MOORFARM FARM OUTDIR RANKS... [-- --set KEY=VALUE ...]
set -euo pipefail
exe=$1 farm=$2 dir=$3
shift 3
ranks=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do ranks+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
name=$(basename "$farm" .yaml)
"$exe" run "$farm" -o "$dir/$name.1.h5" -q "${extra[@]}" 2>/dev/null
for n in "${ranks[@]}"; do
  mpirun -n "$n" --oversubscribe "$exe" run "$farm" -o "$dir/$name.$n.h5" -q "${extra[@]}" 2>/dev/null
done
/usr/bin/python3 - "$dir/$name.1.h5" "${ranks[@]/#/$dir/$name.}" <<'PY'
import sys
import h5py
import numpy as np
ref_path, others = sys.argv[1], [p + ".h5" for p in sys.argv[2:]]
with h5py.File(ref_path, "r") as ref:
    names = []
    ref.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    assert ref.attrs["status"] == b"complete", ref.attrs["status"]
    events = len(ref["/events"])
    for path in others:
        with h5py.File(path, "r") as f:
            assert f.attrs["status"] == b"complete", (path, f.attrs["status"])
            for n in names:
                a, b = ref[n][()], f[n][()]
                assert a.shape == b.shape, (path, n, a.shape, b.shape)
                if a.dtype.names:
                    same = all(np.array_equal(a[k], b[k]) for k in a.dtype.names)
                elif a.dtype == np.float64:
                    same = np.array_equal(a.view(np.uint64), b.view(np.uint64))  # bit for bit
                else:
                    same = np.array_equal(a, b)
                assert same, f"{path}: dataset {n} differs from the one-rank run"
            # What the accuracy pilot chose and what the in-run checks found (no wall times).
            for k in ("scheme", "dt", "accuracy_predicted_error", "accuracy_checks", "accuracy_check_largest_error",
                      "accuracy_checks_above_target"):
                if k in ref.attrs:
                    assert k in f.attrs and f.attrs[k] == ref.attrs[k], (path, k, ref.attrs[k], f.attrs.get(k))
    table = ref.attrs.get("accuracy_checks", b"")
    checks = (table.decode() if isinstance(table, bytes) else str(table)).count("\n  t ")
    print(f"{len(names)} datasets, {ref['/time'].shape[0]} records, {events} events, {checks} accuracy checks: identical at 1 and "
          + ", ".join(p.split(".")[-2] for p in others) + " ranks")
PY
