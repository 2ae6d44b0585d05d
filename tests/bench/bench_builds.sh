#!/usr/bin/env bash
# Which build is fastest on the machine at hand: configures and builds the moorfarm program
# four ways (generic x86-64 alone; generic with the hot loops also compiled for x86-64-v3 and
# chosen at start, the portable default of MOORFARM_NATIVE=OFF; -march=native without AVX-512,
# the README's build; -march=native), then runs for each, in interleaved rounds on one core,
# the OC4 benchmark (3 x 20 segments, RK2, 2 ms, 600 s, fairleads fixed; tests/bench/bench_oc4.sh)
# and the same mooring for 60 s in a JONSWAP sea of 200 components. Prints the CPU, each
# build's `--version` line and the medians. Build trees go to WORKDIR (default
# /tmp/moorfarm-builds) and are reused.
#   tests/bench/bench_builds.sh [rounds=5] [WORKDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$here/../..
rounds=${1:-5}
work=${2:-/tmp/moorfarm-builds}
declare -A flags=([generic]="-DMOORFARM_NATIVE=OFF -DMOORFARM_DISPATCH=OFF"
                  [dispatch]="-DMOORFARM_NATIVE=OFF -DMOORFARM_DISPATCH=ON"
                  [avx2]="-DMOORFARM_NATIVE=ON -DMOORFARM_AVX512=OFF"
                  [avx512]="-DMOORFARM_NATIVE=ON -DMOORFARM_AVX512=ON")
builds=(generic dispatch avx2 avx512)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
for b in "${builds[@]}"; do
  # shellcheck disable=SC2086
  cmake -S "$src" -B "$work/$b" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DMOORFARM_BUILD_TESTS=OFF ${flags[$b]} >/dev/null
  cmake --build "$work/$b" -j2 --target moorfarm >/dev/null
done
echo "cpu: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1) ($(grep -o -w -E 'avx512f|avx2' /proc/cpuinfo | sort -u | tr '\n' ' '))"
for b in "${builds[@]}"; do echo "$b: $("$work/$b/src/moorfarm" --version | head -1)"; done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
waves() {  # seconds of the dynamic run, OC4 fixed, 60 s of JONSWAP Hs 6 m Tp 10 s
  taskset -c 1 "$1" run "$src/farm/oc4_semi.yaml" -o "$out/w.h5" -q --set solver.duration=60 --set solver.dt=0.002 \
    --set "environment.waves={type: jonswap, hs: 6, tp: 10, components: 200}" 2>&1 |
    sed -n 's/.* steps of .* in \([0-9.e+-]*\) s,.*/\1/p'
}
declare -A times wtimes
for r in $(seq "$rounds"); do
  for b in "${builds[@]}"; do
    times[$b]+="$("$here/bench_oc4.sh" "$work/$b/src/moorfarm" 1 20 | tail -1 | awk '{print $3}') "
    wtimes[$b]+="$(waves "$work/$b/src/moorfarm") "
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
base=$(median "${times[generic]}") wbase=$(median "${wtimes[generic]}")
printf "%-9s %-10s %-10s %-10s %-10s %s\n" build oc4_s x_generic waves_s x_generic "runs (oc4 | waves)"
for b in "${builds[@]}"; do
  m=$(median "${times[$b]}") w=$(median "${wtimes[$b]}")
  printf "%-9s %-10s %-10s %-10s %-10s %s| %s\n" "$b" "$m" "$(awk -v a="$m" -v g="$base" 'BEGIN {printf "%.2f", g / a}')" \
    "$w" "$(awk -v a="$w" -v g="$wbase" 'BEGIN {printf "%.2f", g / a}')" "${times[$b]}" "${wtimes[$b]}"
done
