#!/usr/bin/env bash
# A coupled code across ranks gets the loads a one-process coupling gets, to the last bit: the
# MPI coupling example (every platform's six loads every 2 s, %.17g) run with moorfarm_create
# on one process, and with moorfarm_create_on(MPI_COMM_WORLD) at each rank count given.
#   tests/scripts/coupling_mpi.sh EXAMPLE FARM OUTDIR RANKS...
set -euo pipefail
exe=$1 farm=$2 dir=$3
shift 3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader OMPI_MCA_osc=^ucx
mkdir -p "$dir"
"$exe" --serial "$farm" > "$dir/serial.txt"
[ -s "$dir/serial.txt" ] || { echo "no output from the serial coupling"; exit 1; }
for n in "$@"; do
  mpirun -n "$n" --oversubscribe "$exe" "$farm" > "$dir/ranks$n.txt"
  diff -q "$dir/serial.txt" "$dir/ranks$n.txt" >/dev/null || { echo "loads at $n ranks differ from one process:"; diff "$dir/serial.txt" "$dir/ranks$n.txt" | head; exit 1; }
done
echo "coupled loads of $(awk '{print $2}' "$dir/serial.txt" | sort -u | wc -l) platforms, $(wc -l < "$dir/serial.txt") rows: identical on one process and at $* ranks"
