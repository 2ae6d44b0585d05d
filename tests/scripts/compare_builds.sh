#!/usr/bin/env bash
# Two builds of moorfarm against each other, to the bit: every farm/*.yaml run for 3 s at 1 and 2
# ranks, and the batch jobs in jobs/ with 10 s cases at 1 and 2 ranks, every dataset compared
# (numbers by their bits). For a change that should move nothing (a refactor); off CI (about 4
# minutes on 2 cores).
#   tests/scripts/compare_builds.sh OLD_MOORFARM NEW_MOORFARM [OUTDIR]
# A farm with one mooring cluster cannot be split over 2 ranks; both builds must refuse it alike.
set -uo pipefail
old=$1 new=$2 dir=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/../.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
status=0
same() {  # same OLD.h5 NEW.h5: prints SAME or the first dataset that differs; fails on a difference
  PYTHONPATH="$root/tests/scripts" /usr/bin/python3 -c '
import sys, h5py
from same_batch import compared
n, bad = compared(h5py.File(sys.argv[1]), h5py.File(sys.argv[2]))
print("SAME (%d datasets)" % n if bad is None else "DIFF " + bad)
sys.exit(bad is not None)' "$1" "$2"
}
run() {  # run LABEL RANKS ARGS...: both builds, then compared
  local label=$1 ranks=$2
  shift 2
  for which in old new; do
    local exe=$old
    [ $which = new ] && exe=$new
    mpirun -n "$ranks" --oversubscribe "$exe" "$@" -o "$dir/$which.$label.$ranks.h5" -q > "$dir/$which.$label.$ranks.log" 2>&1
  done
  if [ -f "$dir/old.$label.$ranks.h5" ] && [ -f "$dir/new.$label.$ranks.h5" ]; then
    local verdict
    verdict=$(same "$dir/old.$label.$ranks.h5" "$dir/new.$label.$ranks.h5") || status=1
    echo "$label at $ranks ranks: $verdict"
  elif diff -q <(grep "error" "$dir/old.$label.$ranks.log" | head -1) <(grep "error" "$dir/new.$label.$ranks.log" | head -1) > /dev/null; then
    echo "$label at $ranks ranks: refused alike: $(grep -m1 error "$dir/new.$label.$ranks.log" | cut -c1-100)"
  else
    echo "$label at $ranks ranks: DIFF (one build ran it, or they refused it differently; see $dir/*.$label.$ranks.log)"
    status=1
  fi
}
cd "$root"
for farm in farm/*.yaml; do
  for ranks in 1 2; do run "$(basename "$farm" .yaml)" $ranks run "$farm" --set solver.duration=3; done
done
for job in jobs/*.yaml; do
  for ranks in 1 2; do run "batch_$(basename "$job" .yaml)" $ranks batch "$job" --set solver.duration=10; done
done
exit $status
