#!/usr/bin/env bash
# What wave kinematics cost: the OC4 mooring (3 x 20 segments, platform fixed), 20 s at 2 ms
# with RK2, in still water, a regular wave, and a 200-component JONSWAP sea summed in full
# (cutoff 0) and with the default cutoff; interleaved rounds, medians of the dynamic run's
# wall time, node-steps per second, and the largest fairlead-tension difference of the
# cutoff run against the full sum.
#   tests/bench/bench_waves.sh [build/src/moorfarm] [rounds=3]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/src/moorfarm}
rounds=${2:-3}
farm=$here/../../farm/oc4_semi.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cases=(still regular full cutoff)
declare -A args=(
  [still]=""
  [regular]="environment.waves={type: regular, height: 6, period: 10}"
  [full]="environment.waves={type: jonswap, hs: 6, tp: 10, components: 200, cutoff: 0}"
  [cutoff]="environment.waves={type: jonswap, hs: 6, tp: 10, components: 200}")
declare -A times
for r in $(seq "$rounds"); do
  for c in "${cases[@]}"; do
    set -- --set solver.duration=20 --set solver.dt=0.002
    [ -n "${args[$c]}" ] && set -- "$@" --set "${args[$c]}"
    t=$(taskset -c 1 "$exe" run "$farm" -o "$out/$c.h5" -q "$@" 2>&1 | sed -n 's/.* steps of .* in \([0-9.e+-]*\) s,.*/\1/p')
    times[$c]+="$t "
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
base=$(median "${times[still]}")
printf "%-8s %-10s %-14s %-12s %s\n" case median_s node_steps/s x_still runs
for c in "${cases[@]}"; do
  m=$(median "${times[$c]}")
  printf "%-8s %-10s %-14s %-12s %s\n" "$c" "$m" "$(awk -v t="$m" 'BEGIN {printf "%.3g", 10000 * 63 / t}')" \
    "$(awk -v a="$m" -v b="$base" 'BEGIN {printf "%.1f", a / b}')" "${times[$c]}"
done
/usr/bin/python3 - "$out/full.h5" "$out/cutoff.h5" <<'PY'
import sys
import h5py
import numpy as np
a, b = (h5py.File(p, "r")["/lines/tension_b"][()] for p in sys.argv[1:3])
print(f"cutoff against the full sum: largest fairlead-tension difference {np.abs(a - b).max():.3g} N "
      f"({np.abs(a - b).max() / np.abs(a).max():.2g} of the tension)")
PY
