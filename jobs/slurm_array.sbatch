#!/usr/bin/env bash
# A 1024-platform (32 x 32) shared-mooring array on 4 nodes x 32 ranks, through Slurm:
#   sbatch jobs/slurm_array.sbatch            (from the repository's top folder)
# which runs
#   srun build/src/moorfarm run farm/array_32x32.yaml -o results/array_32x32_$SLURM_JOB_ID.h5
# The result file is written collectively through MPI-IO: put it on the parallel file system.
# Scaling expectations for this size are in tests/README.md, "The farm across ranks".
#SBATCH --job-name=moorfarm-array
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=moorfarm-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
farm=farm/array_32x32.yaml
[ -f "$farm" ] || build/src/moorfarm generate --rows 32 --columns 32 --duration 600 -o "$farm"
build/src/moorfarm partition "$farm" -n "$SLURM_NTASKS"
mkdir -p results
srun --cpu-bind=cores build/src/moorfarm run "$farm" -o "results/array_32x32_${SLURM_JOB_ID}.h5"
