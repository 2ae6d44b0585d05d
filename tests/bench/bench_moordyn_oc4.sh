#!/usr/bin/env bash
# moorfarm against MoorDyn on the OC4 mooring, side by side on this machine: 3 lines of N
# segments, fairleads fixed, RK2 at 2 ms for 600 s (MoorDyn coupled every 0.1 s, 50 of its dtM steps a call, so the C API's per-call cost stays out of it), both
# pinned to one core, interleaved rounds (moorfarm, then each MoorDyn build), medians of the
# time stepping only (moorfarm's reported dynamics time; tests/moordyn/moordyn_driver's stepping
# loop, MoorDyn's initial solve excluded). Node-steps/s count 3 (N + 1) nodes a platform. MoorDyn is not
# part of this repository: build it from its public source, then moordyn_driver against it
# (tests/CMakeLists.txt, MOORFARM_MOORDYN_ROOT); give one driver per MoorDyn build.
# ARRAY=k repeats the mooring on a k x k grid 2000 m apart (one farm, one deck: 3 k^2 lines);
# DURATION (default 600 s) shortens the runs.
#   tests/bench/bench_moordyn_oc4.sh MOORFARM ROUNDS "N..." DRIVER [DRIVER...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$1 rounds=$2 segments=$3
shift 3
drivers=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
array=${ARRAY:-1} duration=${DURATION:-600}
platforms=$((array * array))
steps=$(awk -v d="$duration" 'BEGIN {printf "%d", d / 0.002 + 0.5}')
cat > "$out/farm.yaml" <<FARM
include: [$here/../../configs/oc4_chain.yaml]
environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
layout:
  - grid: {template: oc4, rows: $array, columns: $array, spacing: [2000.0, 2000.0], origin: [0.0, 0.0], prefix: T}
solver: {scheme: rk2, dt: 0.002, duration: $duration}
output: {interval: 10.0}
FARM
echo "OC4 moorings: $platforms ($((3 * platforms)) lines), $duration s at 2 ms ($steps steps)"
echo "cpu: $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
"$exe" --version | head -1
for d in "${drivers[@]}"; do echo "MoorDyn driver: $d ($(ldd "$d" | sed -n 's/.*libmoordyn[^ ]* => \([^ ]*\).*/\1/p'))"; done
deck() {  # the OC4 mooring of configs/oc4_chain.yaml as a MoorDyn v2 deck, N segments a line
  local n=$1
  cat <<DECK
moorfarm benchmark deck: the OC4-DeepCwind mooring of configs/oc4_chain.yaml, fairleads fixed
------------------------- LINE TYPES -------------------------------------------
Name     Diam    MassDen  EA       BA/-zeta  EI  Cd   Ca   CdAx  CaAx
(-)      (m)     (kg/m)   (N)      (N-s)     (-) (-)  (-)  (-)   (-)
chain    0.0766  113.35   7.536e8  -1.0      0   2.0  0.8  0.4   0.25
------------------------- POINTS -----------------------------------------------
ID  Attachment  X        Y         Z       Mass  Volume  CdA  Ca
(-) (-)         (m)      (m)       (m)     (kg)  (m^3)   (m2) (-)
DECK
  # Per platform (row i, column j, grid order as moorfarm's layout): anchors 1-3, fairleads 4-6.
  awk -v k="$array" 'BEGIN {
    split("418.8 -837.6 418.8", ax, " "); split("725.383 0.0 -725.383", ay, " ");
    split("20.434 -40.868 20.434", fx, " "); split("35.393 0.0 -35.393", fy, " ");
    id = 0
    for (i = 0; i < k; ++i) for (j = 0; j < k; ++j) {
      x0 = j * 2000.0; y0 = i * 2000.0
      for (a = 1; a <= 3; ++a) printf "%d Fixed %.3f %.3f -200.0 0 0 0 0\n", ++id, x0 + ax[a], y0 + ay[a]
      for (a = 1; a <= 3; ++a) printf "%d Coupled %.3f %.3f -14.0 0 0 0 0\n", ++id, x0 + fx[a], y0 + fy[a]
    } }'
  cat <<DECK
------------------------- LINES ------------------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs
(-) (-)       (-)      (-)      (m)       (-)      (-)
DECK
  awk -v k="$array" -v n="$n" 'BEGIN {
    for (p = 0; p < k * k; ++p) for (a = 1; a <= 3; ++a) printf "%d chain %d %d 835.35 %d -\n", 3 * p + a, 6 * p + a, 6 * p + 3 + a, n }'
  cat <<DECK
------------------------- OPTIONS ----------------------------------------------
0.002     dtM        mooring time step (s)
RK2       tScheme
1025      rho
200       WtrDpth
3.0e6     kBot
3.0e5     cBot
1.0e-6    threshIC
------------------------- OUTPUTS ----------------------------------------------
END
------------------------- need this line --------------------------------------
DECK
}
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
declare -A times
for r in $(seq "$rounds"); do
  for n in $segments; do
    deck "$n" > "$out/oc4_$n.dat"
    set --
    for l in L1 L2 L3; do set -- "$@" --set "templates.oc4.lines.$l.segments=$n"; done
    t=$(taskset -c 1 "$exe" run "$out/farm.yaml" -o "$out/mf.h5" -q "$@" 2>&1 |
      sed -n 's/.* steps of .* in \([0-9.e+-]*\) s,.*/\1/p')
    times[mf_$n]+="$t "
    for i in "${!drivers[@]}"; do
      t=$(cd "$out" && taskset -c 1 "${drivers[$i]}" "oc4_$n.dat" "$duration" "md.txt" --dt 0.1 --every "$duration" 2>&1 |
        sed -n 's/.* coupling steps of .* in \([0-9.e+-]*\) s/\1/p')
      times[md${i}_$n]+="$t "
    done
  done
done
printf "%-4s %-12s %-12s" N moorfarm_s node_steps/s
for i in "${!drivers[@]}"; do printf " %-12s %-12s %-9s" "moordyn${i}_s" node_steps/s ratio; done
echo
for n in $segments; do
  m=$(median "${times[mf_$n]}")
  printf "%-4s %-12s %-12s" "$n" "$m" "$(awk -v t="$m" -v n="$n" -v s="$steps" -v p="$platforms" 'BEGIN {printf "%.3g", s * 3 * p * (n + 1) / t}')"
  for i in "${!drivers[@]}"; do
    d=$(median "${times[md${i}_$n]}")
    printf " %-12s %-12s %-9s" "$d" "$(awk -v t="$d" -v n="$n" -v s="$steps" -v p="$platforms" 'BEGIN {printf "%.3g", s * 3 * p * (n + 1) / t}')" \
      "$(awk -v a="$d" -v b="$m" 'BEGIN {printf "%.2f", a / b}')"
  done
  echo
done
for k in "${!times[@]}"; do echo "runs $k: ${times[$k]}"; done | sort
