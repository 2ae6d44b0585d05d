#!/usr/bin/env bash
# Timed-command benchmark of a farm at 1 and 2 (or more) ranks: interleaved rounds, medians of
# the dynamic run's wall time (as moorfarm reports it), of the static solve, and of the whole
# command; the exchange's traffic and time as the run reports them.
#   tests/bench/bench_mpi.sh [build/src/moorfarm] [farm/array_8x8.yaml] [rounds=3] [ranks...=1 2]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/src/moorfarm}
farm=${2:-$here/../../farm/array_8x8.yaml}
rounds=${3:-3}
shift $(( $# > 3 ? 3 : $# )) || true
ranks=${*:-1 2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A dyn stat wall
for r in $(seq "$rounds"); do
  for n in $ranks; do
    start=$(date +%s.%N)
    if [ "$n" = 1 ]; then
      taskset -c 1 "$exe" run "$farm" -o "$out/b.h5" -q > "$out/log" 2>&1
    else
      mpirun -n "$n" --bind-to core "$exe" run "$farm" -o "$out/b.h5" -q > "$out/log" 2>&1
    fi
    end=$(date +%s.%N)
    dyn[$n]+="$(sed -n 's/.* steps of .* in \([0-9.e+-]*\) s,.*/\1/p' "$out/log") "
    stat[$n]+="$(awk -v s="$start" -v e="$end" 'BEGIN {print e - s}') "
    grep -h "exchange:" "$out/log" > "$out/exchange.$n" || true
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf "%-6s %-12s %-12s %s\n" ranks dynamics_s command_s "runs (dynamics)"
base_d=""
for n in $ranks; do
  d=$(median "${dyn[$n]}"); c=$(median "${stat[$n]}")
  [ -z "$base_d" ] && base_d=$d base_c=$c
  printf "%-6s %-12s %-12s %s  speed-up %.2f (dynamics), %.2f (command)\n" "$n" "$d" "$c" "${dyn[$n]}" \
    "$(awk -v a="$base_d" -v b="$d" 'BEGIN {print a / b}')" "$(awk -v a="$base_c" -v b="$c" 'BEGIN {print a / b}')"
  [ -s "$out/exchange.$n" ] && sed 's/^/         /' "$out/exchange.$n"
done
