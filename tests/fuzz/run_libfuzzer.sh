#!/bin/bash
# The long, coverage-guided fuzz runs (tests/fuzz/README.md): builds the fuzz targets with
# clang, libFuzzer, ASan and UBSan in BUILD (default /tmp/build-fuzz), then runs each target
# RUNS times (default 1000000) from a scratch copy of its seeds, one after the other.
# Findings go to WORK/art/TARGET-crash-... (and the run stops); logs to WORK/TARGET.log.
#   tests/fuzz/run_libfuzzer.sh [RUNS] [BUILD] [WORK]
set -euo pipefail
runs=${1:-1000000}
build=${2:-/tmp/build-fuzz}
work=${3:-/tmp/moorfarm-fuzz}
src=$(cd "$(dirname "$0")/../.." && pwd)
CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOORFARM_FUZZ=ON > /dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_farm_reader fuzz_deck_import fuzz_job > /dev/null
mkdir -p "$work/art"
seed_dirs() {
  case $1 in
    farm_reader) echo "$src/farm $src/configs $src/tests/fuzz/regressions/farm_reader" ;;
    deck_import) echo "$src/tests/decks $src/tests/fuzz/regressions/deck_import" ;;
    job) echo "$src/jobs $src/tests/jobs $src/tests/fuzz/regressions/job" ;;
  esac
}
for t in farm_reader deck_import job; do
  corpus="$work/$t"
  mkdir -p "$corpus"
  for d in $(seed_dirs $t); do find "$d" -type f \( -name '*.yaml' -o -name '*.dat' -o -name '*.txt' -o -name 'finding-*' \) -exec cp -n {} "$corpus/" \; ; done
  echo "fuzz_$t: $runs runs, log $work/$t.log"
  (cd "$work" && "$build/tests/fuzz/fuzz_$t" -runs="$runs" -seed=1 -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
     -dict="$src/tests/fuzz/yaml.dict" -artifact_prefix="$work/art/$t-" -print_final_stats=1 "$corpus" > "$work/$t.log" 2>&1) ||
    { echo "fuzz_$t: a finding, see $work/$t.log and $work/art"; exit 1; }
  grep -E "^Done|stat::number_of_executed_units|cov:" "$work/$t.log" | tail -n 2
done
