#!/usr/bin/env bash
# Run a big shared-mooring array on the cores of one machine (or a host file's machines).
#   jobs/mpirun_array.sh [RANKS=2] [ROWS=8] [COLUMNS=8] [OUT=array.h5]
# Generates farm/array_ROWSxCOLUMNS.yaml if it is missing, shows the partition, then runs it:
#   mpirun -n RANKS --bind-to core build/src/moorfarm run farm/array_ROWSxCOLUMNS.yaml -o OUT
# As root, Open MPI wants OMPI_ALLOW_RUN_AS_ROOT=1 and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 (set here).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
ranks=${1:-2} rows=${2:-8} columns=${3:-8} out=${4:-array.h5}
exe=${MOORFARM:-$here/build/src/moorfarm}  # MOORFARM=... for another build
farm=$here/farm/array_${rows}x${columns}.yaml
[ -f "$farm" ] || "$exe" generate --rows "$rows" --columns "$columns" -o "$farm"
"$exe" partition "$farm" -n "$ranks"
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mpirun -n "$ranks" --bind-to core "$exe" run "$farm" -o "$out"
