#!/usr/bin/env bash
# Timed-command benchmark of the OC4 mooring (3 lines, platform fixed, 600 s at dt = 2 ms).
#   tests/bench/bench_oc4.sh [build/src/moorfarm] [repetitions=5] [segments...=10 20 40 80] [scheme=rk2 via SCHEME]
# Prints, per segment count, the median wall time of the dynamic run (statics excluded, as
# moorfarm reports it), every repetition, and node-steps per second with 3 (N + 1) nodes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/src/moorfarm}
reps=${2:-5}
shift $(( $# > 2 ? 2 : $# )) || true
segments=${*:-10 20 40 80}
scheme=${SCHEME:-rk2}
farm=$here/../../farm/oc4_semi.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "%-8s %-5s %-10s %-12s %s\n" scheme N median_s node_steps/s runs_s
for n in $segments; do
  times=()
  for r in $(seq "$reps"); do
    t=$(taskset -c 1 "$exe" run "$farm" -o "$out/b.h5" -q \
          --set solver.duration=600 --set solver.dt=0.002 --set solver.scheme="$scheme" \
          --set output.interval=1 \
          --set templates.oc4.lines.L1.segments="$n" --set templates.oc4.lines.L2.segments="$n" \
          --set templates.oc4.lines.L3.segments="$n" 2>&1 | sed -n 's/.* in \([0-9.e+-]*\) s,.*/\1/p')
    times+=("$t")
  done
  median=$(printf "%s\n" "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  rate=$(awk -v t="$median" -v n="$n" 'BEGIN {printf "%.3g", 300000 * 3 * (n + 1) / t}')
  printf "%-8s %-5s %-10s %-12s %s\n" "$scheme" "$n" "$median" "$rate" "${times[*]}"
done
