#!/usr/bin/env bash
# Which build is fastest on the machine at hand: configures and builds the moorfarm program
# three ways (generic x86-64, -march=native without AVX-512, -march=native), then runs the OC4
# benchmark (3 x 20 segments, RK2, 2 ms, 600 s, fairleads fixed; tests/bench/bench_oc4.sh) for
# each in interleaved rounds on one core, and prints the CPU, each build's `--version` line and
# the medians. Build trees go to WORKDIR (default /tmp/moorfarm-builds) and are reused.
#   tests/bench/bench_builds.sh [rounds=5] [WORKDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$here/../..
rounds=${1:-5}
work=${2:-/tmp/moorfarm-builds}
declare -A flags=([generic]="-DMOORFARM_NATIVE=OFF" [avx2]="-DMOORFARM_NATIVE=ON -DMOORFARM_AVX512=OFF"
                  [avx512]="-DMOORFARM_NATIVE=ON -DMOORFARM_AVX512=ON")
builds=(generic avx2 avx512)
for b in "${builds[@]}"; do
  # shellcheck disable=SC2086
  cmake -S "$src" -B "$work/$b" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOORFARM_BUILD_TESTS=OFF ${flags[$b]} >/dev/null
  cmake --build "$work/$b" -j2 --target moorfarm >/dev/null
done
echo "cpu: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1) ($(grep -o -w -E 'avx512f|avx2' /proc/cpuinfo | sort -u | tr '\n' ' '))"
for b in "${builds[@]}"; do echo "$b: $("$work/$b/src/moorfarm" --version | head -1)"; done
declare -A times
for r in $(seq "$rounds"); do
  for b in "${builds[@]}"; do
    times[$b]+="$("$here/bench_oc4.sh" "$work/$b/src/moorfarm" 1 20 | tail -1 | awk '{print $3}') "
  done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
base=$(median "${times[generic]}")
printf "%-8s %-10s %-10s %s\n" build median_s x_generic runs
for b in "${builds[@]}"; do
  m=$(median "${times[$b]}")
  printf "%-8s %-10s %-10s %s\n" "$b" "$m" "$(awk -v a="$m" -v g="$base" 'BEGIN {printf "%.2f", g / a}')" "${times[$b]}"
done
