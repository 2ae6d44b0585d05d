#!/usr/bin/env bash
# What wave kinematics cost and how close the cache comes to the exact sum: the OC4 mooring
# (3 x 20 segments, 63 nodes) 60 s at 2 ms with RK2, platform fixed and platform floating, in
# still water, in a regular wave and in a 200-component JONSWAP sea (Hs 6 m, Tp 10 s) with the
# cached kinematics (the default) and the exact sum; interleaved rounds on one core, medians of
# the dynamic run's wall time, and the fairlead tension of each cached run against its exact
# run, as a fraction of the tension's standard deviation. Prints the CPU it ran on.
#   tests/bench/bench_waves.sh [build/src/moorfarm] [rounds=3]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/src/moorfarm}
rounds=${2:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "cpu: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1); $("$exe" --version 2>/dev/null | head -1 || true)"
jonswap="type: jonswap, hs: 6, tp: 10, components: 200"
cases=(still regular jonswap jonswap_exact float_still float_jonswap float_jonswap_exact)
declare -A farm=(
  [still]=oc4_semi [regular]=oc4_semi [jonswap]=oc4_semi [jonswap_exact]=oc4_semi
  [float_still]=oc4_floating [float_jonswap]=oc4_floating [float_jonswap_exact]=oc4_floating)
declare -A args=(
  [still]=""
  [regular]="environment.waves={type: regular, height: 6, period: 10}"
  [jonswap]="environment.waves={$jonswap}"
  [jonswap_exact]="environment.waves={$jonswap, kinematics: exact}"
  [float_still]=""
  [float_jonswap]="environment.waves={$jonswap}"
  [float_jonswap_exact]="environment.waves={$jonswap, kinematics: exact}")
declare -A times
for r in $(seq "$rounds"); do
  for c in "${cases[@]}"; do
    set -- --set solver.duration=60 --set solver.dt=0.002
    [ -n "${args[$c]}" ] && set -- "$@" --set "${args[$c]}"
    t=$(taskset -c 1 "$exe" run "$here/../../farm/${farm[$c]}.yaml" -o "$out/$c.h5" -q "$@" 2>&1 |
      sed -n 's/.* steps of .* in \([0-9.e+-]*\) s,.*/\1/p')
    times[$c]+="$t "
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf "%-20s %-10s %-14s %-9s %s\n" case median_s node_steps/s x_still runs
for c in "${cases[@]}"; do
  m=$(median "${times[$c]}")
  base=$(median "${times[$([[ $c == float* ]] && echo float_still || echo still)]}")
  printf "%-20s %-10s %-14s %-9s %s\n" "$c" "$m" "$(awk -v t="$m" 'BEGIN {printf "%.3g", 30000 * 63 / t}')" \
    "$(awk -v a="$m" -v b="$base" 'BEGIN {printf "%.2f", a / b}')" "${times[$c]}"
done
/usr/bin/python3 - "$out" <<'PY'
import sys
import h5py
import numpy as np
out = sys.argv[1]
for fixed in ("jonswap", "float_jonswap"):
    for end in ("tension_a", "tension_b"):
        a = h5py.File(f"{out}/{fixed}_exact.h5", "r")[f"/lines/{end}"][()]
        b = h5py.File(f"{out}/{fixed}.h5", "r")[f"/lines/{end}"][()]
        std = a.std(axis=0)
        print(f"{fixed:14s} {end}: cached against exact, largest difference "
              f"{np.abs(a - b).max():.3g} N = {(np.abs(a - b).max(axis=0) / std).max():.2g} of the tension's std "
              f"({std.min():.3g}-{std.max():.3g} N)")
PY
