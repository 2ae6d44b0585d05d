#!/usr/bin/env bash
# Batch throughput: a job's cases per minute at 1 and 2 (or more) ranks, one rank per case;
# interleaved rounds, medians of the case loop's wall time (as moorfarm batch reports it) and
# of the whole command, and the busiest rank's time writing case rows.
#   tests/bench/bench_batch.sh [build/src/moorfarm] [jobs/sea_states.yaml] [rounds=3] [ranks...=1 2] [-- --set KEY=VALUE ...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/src/moorfarm}
job=${2:-$here/../../jobs/sea_states.yaml}
rounds=${3:-3}
shift $(( $# > 3 ? 3 : $# )) || true
ranks=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do ranks+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
[ ${#ranks[@]} -eq 0 ] && ranks=(1 2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A loop cmd write
cases=0
for r in $(seq "$rounds"); do
  for n in "${ranks[@]}"; do
    rm -f "$out/b.h5"
    start=$(date +%s.%N)
    if [ "$n" = 1 ]; then
      taskset -c 1 "$exe" batch "$job" -o "$out/b.h5" -q "${extra[@]}" > "$out/log" 2>&1
    else
      mpirun -n "$n" --bind-to core "$exe" batch "$job" -o "$out/b.h5" -q --ranks-per-case 1 "${extra[@]}" > "$out/log" 2>&1
    fi
    end=$(date +%s.%N)
    line=$(grep "cases ran in" "$out/log")
    cases=$(echo "$line" | sed -n 's/.*batch: \([0-9]*\) cases ran in.*/\1/p')
    loop[$n]+="$(echo "$line" | sed -n 's/.* cases ran in \([0-9.e+-]*\) s.*/\1/p') "
    write[$n]+="$(echo "$line" | sed -n 's/.*, \([0-9.e+-]*\) s of it writing.*/\1/p') "
    cmd[$n]+="$(awk -v s="$start" -v e="$end" 'BEGIN {print e - s}') "
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "$cases cases of $job, $rounds rounds"
printf "%-6s %-10s %-13s %-11s %-10s %s\n" ranks loop_s cases_per_min command_s writing_s "runs (loop)"
base=""
for n in "${ranks[@]}"; do
  l=$(median "${loop[$n]}"); c=$(median "${cmd[$n]}"); w=$(median "${write[$n]}")
  [ -z "$base" ] && base=$l
  printf "%-6s %-10s %-13.1f %-11.1f %-10s %s  speed-up %.2f\n" "$n" "$l" "$(awk -v c="$cases" -v l="$l" 'BEGIN {print 60 * c / l}')" \
    "$c" "$w" "${loop[$n]}" "$(awk -v a="$base" -v b="$l" 'BEGIN {print a / b}')"
done
