#!/usr/bin/env bash
# moorfarm against MoorDyn v2 on MoorDyn's own test decks, side by side: each deck run by
# moordyn_driver (MoorDyn's C API) and by moorfarm (the deck imported), then compared by
# compare_moordyn.py. MoorDyn is not part of this repository: build it from its public source,
# configure moorfarm with -DMOORFARM_MOORDYN_ROOT=<its install prefix>, and point this script
# at MoorDyn's tests/Mooring folder.
#
#   tests/moordyn/compare_decks.sh MOORDYN_SOURCE/tests/Mooring [build]
#
# The decks are copied to a scratch folder, never changed in place. One change is made to each
# copy: MoorDyn's initial-condition solve is run to convergence (threshIC 1e-9, TmaxIC 3000 s,
# no fileIC), because its defaults stop it short of equilibrium (up to 0.8 % in the OC3 chains'
# fairlead tension) and the comparison is of the equilibrium, not of when a solver stops.
set -euo pipefail
decks=$(cd "$1" && pwd)
build=$(cd "${2:-$(dirname "$0")/../../build}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
driver=$build/tests/moordyn_driver
[ -x "$driver" ] || { echo "no $driver: configure with -DMOORFARM_MOORDYN_ROOT=<MoorDyn install prefix>" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
decks_work=$work/variants  # variants are made here, then copied like any deck
mkdir -p "$decks_work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# A variant of a deck for a comparison that isolates one effect: variant NEW.dat DECK SED-SCRIPT.
variant() {
  local from=$decks/$2
  [ -f "$decks_work/$2" ] && from=$decks_work/$2  # a variant of a variant
  mkdir -p "$decks_work/$(dirname "$1")"
  sed -E "$3" "$from" > "$decks_work/$1"
}

# A variant of a file a deck reads beside it (its water kinematics): side DIR/FILE SED-SCRIPT.
# Every deck of DIR then reads the variant.
side() {
  mkdir -p "$decks_work/$(dirname "$1")"
  sed -E "$2" "$decks/$1" > "$decks_work/$1"
}

# A converged initial solve in MoorDyn: the IC options replaced, fileIC dropped. The copy goes
# to folder $2.
tighten() {
  grep -viE '^[^ ]+[[:space:]]+(threshIC|ICthresh|TmaxIC|ICTmax|fileIC|ICfile)([[:space:]]|$)' "$decks/$1" |
    awk '{print} /-+ *(SOLVER )?OPTIONS *-+/ {print "1.0e-9 threshIC"; print "3000 TmaxIC"}' > "$2/$(basename "$1")"
}

# name deck duration every "driver arguments" "comparison arguments" (the motion goes to both).
# DECK is relative to MoorDyn's folder (or a variant's name); its copy goes to the scratch folder.
run_case() {
  local name=$1 deck=$2 duration=$3 every=$4 driver_args=$5 compare_args=$6
  local copy dir=$work/$1
  copy=$(basename "$deck")
  mkdir -p "$dir"  # each case in a folder of its own, with the wave components its deck reads
  if [ -f "$decks_work/$deck" ]; then cp "$decks_work/$deck" "$dir/$copy"; else tighten "$deck" "$dir"; fi
  local side
  for side in wave_frequencies.txt wave_elevation.txt water_grid.txt current_profile.txt current_profile_dynamic.txt \
    current_profile_4d.txt; do
    if [ -f "$decks_work/$(dirname "$deck")/$side" ]; then cp "$decks_work/$(dirname "$deck")/$side" "$dir/"
    elif [ -f "$decks/$(dirname "$deck")/$side" ]; then cp "$decks/$(dirname "$deck")/$side" "$dir/"; fi
  done
  # A seabed file (SeafloorFile PATH) is opened by MoorDyn from where it runs: PATH is as seen
  # from the folder above the decks' (MoorDyn's tests run there), 'Mooring/...'; a variant made
  # by `side` (its path without that first folder) is taken instead.
  local seafloor
  seafloor=$(awk 'tolower($2) == "seafloorfile" {print $1}' "$dir/$copy")
  if [ -n "$seafloor" ]; then
    mkdir -p "$dir/$(dirname "$seafloor")"
    if [ -f "$decks_work/${seafloor#*/}" ]; then cp "$decks_work/${seafloor#*/}" "$dir/$seafloor"
    else cp "$decks/../$seafloor" "$dir/$seafloor"; fi
  fi
  # A Syrope rope's files (EA 'SYROPE:FILE|...'): FILE beside the deck, and the original working
  # curve it names (OWC, relative to the deck's folder).
  # A variant's (made by `side`) is taken first.
  local syrope owc
  beside() { if [ -f "$decks_work/$1" ]; then echo "$decks_work/$1"; else realpath -m "$decks/$1"; fi; }
  for syrope in $(grep -o 'SYROPE:[^|[:space:]]*' "$dir/$copy" | sed 's/^SYROPE://' | sort -u); do
    cp "$(beside "$(dirname "$deck")/$syrope")" "$dir/$syrope"
    owc=$(awk 'tolower($2) == "owc" {print $1}' "$dir/$syrope")
    mkdir -p "$(dirname "$dir/$owc")"
    cp "$(beside "$(dirname "$deck")/$owc")" "$dir/$owc"
  done
  # shellcheck disable=SC2086  # the argument strings are word lists
  (cd "$dir" && "$driver" "$copy" "$duration" "$name.md.txt" --every "$every" $driver_args > "$name.md.log" 2>&1) ||
    { echo "$name: MoorDyn failed (see $dir/$name.md.log)"; return 1; }
  echo "=== $name: $deck, $duration s; MoorDyn: ${driver_args:-as given}; moorfarm: ${compare_args:-as given}"
  # shellcheck disable=SC2086
  /usr/bin/python3 "$here/compare_moordyn.py" "$dir/$copy" "$dir/$name.md.txt" --moorfarm "$build/src/moorfarm" $compare_args |
    grep -vE '^(POINT[0-9]+P[XYZ]|ROD[0-9]+N[AB]PY) .* 0 +[-0-9.e+]+ +0%$'  # what does not move
}

# The pendulum's free mass starts 10 m off the vertical: MoorDyn's initial solve leaves it at
# 8.9 m (it does not converge for this deck), so both codes start from the deck's positions
# and swing it.
run_case pendulum pendulum.txt 20 0.5 "--no-ic" "--no-ic"
# The quasi-static chains, fairlead held. They lie on a seabed with friction 0.5, imported as
# MoorDyn's (friction_damping, 100 N s/m a node here): a weak damper, and the decks' dt (3.0 ms
# from CFL 0.1) is stable (with moorfarm's own 0.01 m/s ramp its explicit step would be 1.8 ms).
run_case chain_50m WD0050_Chain.txt 60 0.5 "" ""
run_case chain_200m WD0200_Chain.txt 60 0.5 "" ""
run_case chain_600m WD0600_Chain.txt 60 0.5 "" ""
# The OC3-Hywind chains, fairleads held and surging 5 m over 20 s (from rest: phase -90 deg).
run_case oc3_fixed lines.txt 60 0.5 "" ""
run_case oc3_surge lines.txt 60 0.5 "--surge 5 20 -90" "--surge 5 20 -90"
# MoorDyn's local-timestep Euler (tScheme LEuler): imported as euler at moorfarm's own stable
# step. Two copies of a chain to a held fairlead; a chain hanging in two halves from two held
# points (MoorDyn's initial solve does not converge on it: tests/README.md).
run_case local_euler_duplicated local_euler/duplicated.txt 20 0.5 "" ""
run_case local_euler_hanging local_euler/hanging.txt 20 0.5 "" ""
# Zero-length rods (NumSegs 0) as joints between lines with bending stiffness (moorfarm: rods of
# 0 segments). The riser: a cable from an anchor through two joints, a buoyancy section and a
# stiffener up to a held vessel point, and a nylon tether to a small free body with a clamp rod;
# complex_system the same with four joints and the stiffeners as lines, in LEuler. The riser
# decks' CFL step (5.8 ms) is above moorfarm's stable step for the seabed contact, 1.447 ms:
# both codes run at that. MoorDyn's initial solve does not converge on these decks (0.70 m/s^2
# left on the riser): run on, its riser settles onto moorfarm's rest, compared over 100-120 s.
run_case riser riser/riser.txt 120 0.5 "--dt 0.00144718" "--from 100"
run_case local_euler_complex local_euler/complex_system.txt 120 0.5 "" "--from 100"
# The same in MoorDyn's RK4 instead of its local-timestep Euler (which steps the nylon tether at
# 3.55 ms, 18 global steps, with its derivative held: forward Euler grows the tether's undamped
# zig-zag until drag holds it, at 8 cm, and the bent tether pulls the body 14 mm down). A variant
# is not tightened by run_case: its converged initial solve is in its own sed script.
variant local_euler/complex_rk4.txt local_euler/complex_system.txt \
  's/^(2 +writeLog.*)$/1.0e-9 threshIC\n3000 TmaxIC\n\1/; /TmaxIC +- threshold/d; /threshIC +- threshold/d; s/^lEuler( +tScheme)/RK4\1/'
run_case local_euler_complex_rk4 local_euler/complex_rk4.txt 120 0.5 "" "--from 100"
# WaveKin 1 (waves a host would give through MoorDyn's API; none here): still water in both.
# The coupling step is the decks' dtM (a 10 ms step of the held fairlead's interpolation gave a
# false 1.4 % on the jumper). Lowe and Langley's flexible jumper (tScheme midpoint5, imported
# as rk2), and the chain MoorDyn's wave and current tests drive.
run_case lowe_langley_jumper lowe_and_langley_2006/line.txt 20 0.5 "--dt 0.001" ""
run_case wavekin_wave_1 wavekin_wave_1.txt 20 0.5 "--dt 0.001" ""
run_case wavekin_current_1 wavekin_current_1.txt 20 0.5 "--dt 0.001" ""
# WaveKin 7: the components of wave_frequencies.txt beside the deck (imported as a listed sea).
run_case wavekin_7 wavekin_7/wavekin_7.txt 30 0.5 "--dt 0.001" ""
run_case wave_surface wave_surface/wave_surface.txt 30 0.5 "--dt 0.001" ""
# The same lines in 100 segments (dt halved), to see the surface crossing's discretisation
# shrink; without their per-node output files (0.4 GB a line), and MoorDyn's initial solve
# stopped after 30 s (3000 s take it half an hour at this step).
variant wave_surface/wave_surface_100.txt wave_surface/wave_surface.txt \
  's/^( *[1-5] +chain +[0-9]+ +[0-9]+ +50 +)50( +)ptDU/\1100\2-/; s/^0.0001( +dtM)/0.00005\1/; s/^10.0( +TmaxIC)/30\1/'
run_case wave_surface_100 wave_surface/wave_surface_100.txt 30 0.5 "--dt 0.001" ""
# Water kinematics from files: MoorDyn precomputes them on water_grid.txt and interpolates
# linearly; moorfarm sums the same components at the nodes and interpolates the current on the
# file's own points (WaveKin 2: the spectrum, 3: the FFT of an elevation record; Currents 1: a
# steady profile, 2: a profile in time, 5: a grid in x, y, z, t). The 4D current repeats after
# its last time (15 s) in MoorDyn and is held in moorfarm: compared to 14 s.
run_case wavekin_2 wavekin_2/wavekin_2.txt 20 0.5 "--dt 0.001" ""
run_case wavekin_2_curr2 wavekin_2/wavekin_2_curr2.txt 20 0.5 "--dt 0.001" ""
# MoorDyn v2.7.1 skips the first row of current_profile_4d.txt (its line 6), so its current there
# is 0 where the file says -5 m/s: the curr5 cases give that row 0 for both codes (with the row
# as given moorfarm's chain feels 2x MoorDyn's drag below z = -30 m: FAIRTEN 120 % apart).
side wavekin_2/current_profile_4d.txt '6s/^(-50.0 -2.0 -30.0 0.0) -5 /\1 0 /'
run_case wavekin_2_curr5 wavekin_2/wavekin_2_curr5.txt 14 0.5 "--dt 0.0009" "--set solver.dt=0.0009"
run_case wavekin_3 wavekin_2/wavekin_3.txt 20 0.5 "--dt 0.001" ""
run_case wavekin_3_curr2 wavekin_2/wavekin_3_curr2.txt 20 0.5 "--dt 0.001" ""
# MoorDyn adds a grid current to its wave grid (UnifyCurrentGrid 1, its default): there the
# current is resampled at the waves' times and Wheeler-stretched with them; with 0 it is not.
variant wavekin_2/wavekin_2_curr2_apart.txt wavekin_2/wavekin_2_curr2.txt 's/^(2 +Currents .*)$/\1\n0 UnifyCurrentGrid/'
run_case wavekin_2_curr2_apart wavekin_2/wavekin_2_curr2_apart.txt 20 0.5 "--dt 0.001" ""
run_case wavekin_3_curr5 wavekin_2/wavekin_3_curr5.txt 14 0.5 "--dt 0.0009" "--set solver.dt=0.0009"
run_case dynamic_currents wavekin_3/test_dynamic_currents.txt 20 0.5 "--dt 0.0001" ""
run_case currents_4d wavekin_4/hanging_lines.txt 14 0.5 "--dt 0.0004" "--set solver.dt=0.0004"
# A coupled-pinned body (body_tests/pinnedBody.txt: massless, a 50 t can fixed below it, in
# vacuum) whose pin sways 1 m over 10 s: the can swings about the pin (moorfarm: a body pinned
# to the held B1_pin, which takes the motion).
run_case pinned body_tests/pinnedBody.txt 30 0.1 "--no-ic --sway 1 10 -90" "--no-ic --sway 1 10 -90"
# A viscoelastic rope (polyester/visco.txt: EA static|alphaMBL|beta, BA static|dynamic), one
# segment to a coupled fairlead surging 5 cm over 10 s at a mean strain of 0.95. MoorDyn starts
# its static branch at the whole stretch (a transient of a few of its 6 s time constants),
# moorfarm at rest in the stretch: compared once that transient is gone, 80-120 s.
run_case visco polyester/visco.txt 120 0.5 "--no-ic --surge 0.05 10 -90" "--no-ic --surge 0.05 10 -90 --from 80"
# Polyester ropes of the Syrope model (syrope/*_wc/line.txt: EA SYROPE:syrope.dat|alphaMBL|beta,
# the working curve LINEAR, QUADRATIC or EXP; SYROPE IC Tmax0 1.3886 MN, Tmean0 0.4339 MN), one
# 1 m segment between a fixed point and a coupled fairlead surging 2 mm over 1800 s, 3600 s.
# The decks list no outputs: each copy gets FairTen1 and AnchTen1. A variant starts on the
# original curve (Tmax0 = Tmean0 = 1 MN), so that every load beyond it raises the memory; another
# surges 4 mm, enough for the linear rope's static branch to go slack (below its working
# curve's zero) for a while.
syrope_outputs='/need this line/i ------------------------ OUTPUTS -----------------------\nFairTen1\nAnchTen1\nEND'
for wc in linear quadratic exp; do
  variant syrope/${wc}_wc/line.txt syrope/${wc}_wc/line.txt "$syrope_outputs"
  run_case syrope_$wc syrope/${wc}_wc/line.txt 3600 10 "--surge 0.002 1800 0" "--surge 0.002 1800 0"
done
variant syrope/owc_start/line.txt syrope/linear_wc/line.txt 's/^1 +1.3886e6 +4.339e5/1 1.0e6 1.0e6/'  # of the copy with outputs
cp "$decks/syrope/linear_wc/syrope.dat" "$decks_work/syrope/owc_start/"
run_case syrope_owc_start syrope/owc_start/line.txt 3600 10 "--surge 0.002 1800 0" "--surge 0.002 1800 0"
run_case syrope_slack syrope/linear_wc/line.txt 3600 10 "--surge 0.004 1800 0" "--surge 0.004 1800 0"
# A seabed from a file (SeafloorFile: a plane rising 0.2 m a metre in x, imported with
# contact: vertical, MoorDyn's). The pendulum deck's 10 kg mass starts on the slope at the end
# of a slack, neutrally buoyant line and rests there on its end node's contact; with
# moorfarm's own contact along the slope's normal (the second case) it slides down the
# frictionless slope instead. Ten chains hanging from fixed points above the slope in a 5 m
# WaveKin 3 wave of 3.75 s, not touching it: MoorDyn interpolates its wave grid linearly in
# time at the deck's dtWave of 1 s (3.75 samples a period), and maps each water column from
# the seabed below it onto the mean depth's; the variants take those apart (at dtWave 0.15 s,
# the record's own spacing, and over a level seabed at the mean depth).
run_case seafloor_pendulum seafloor.txt 10 0.1 "--no-ic" "--no-ic"
run_case seafloor_pendulum_normal seafloor.txt 10 0.1 "--no-ic" "--no-ic --set environment.seabed.contact=normal"
run_case seafloor_hanging 3D_seafloor/hanging_lines.txt 20 0.5 "--dt 0.000398406" "--set solver.dt=0.000398406"
variant 3D_seafloor/hanging_dtwave.txt 3D_seafloor/hanging_lines.txt 's/^1\.0( +dtWave)/0.15\1/'
run_case seafloor_hanging_dtwave 3D_seafloor/hanging_dtwave.txt 20 0.5 "--dt 0.000398406" "--set solver.dt=0.000398406"
side 3D_seafloor/seafloor_profile_3d.txt '4,$ s/^([^ ]+ [^ ]+) [^ ]+/\1 -30.0/'
run_case seafloor_hanging_level_dtwave 3D_seafloor/hanging_dtwave.txt 20 0.5 "--dt 0.000398406" "--set solver.dt=0.000398406"
# Rods. A free rod hanging level from two 450 m ropes: the initial solve and 60 s at rest.
run_case rod_hanging RodHanging.txt 60 0.5 "" ""
# A buoyant rod released 10 m down, with added mass and no drag, rising: compared until its
# top reaches the surface (2.3 s; a rod lying level across the surface is where the codes'
# waterline rules differ, tests/README.md).
run_case rod_added_mass rod_tests/AddedMass.txt 4 0.05 "--no-ic" "--no-ic --until 2.3"

# A free body carrying two 10 m cans (one fixed to it, one pinned), moored by three nylon lines
# and a cable-buoyancy-cable chain. Neither code's initial solve converges on it (the 200 m
# cable has 54 m of slack on a frictionless seabed: no rest without friction), so both start
# from the deck's positions, the body 2 m above its cans' entry into the water: it drops in and
# bobs. The differences are the codes' different rod models (tests/README.md, "MoorDyn side by side");
# the three variants below take them apart one by one.
run_case bodies_rods BodiesAndRods.dat 20 0.1 "--no-ic" "--no-ic"
# 1. Everything submerged, the pinned can fixed to the body: the rods' hydrodynamics, the
#    body's 6x6 equations and the lines, without surface piercing or a pin. The body (at
#    -30 m, 2.06e6 kg) rises slowly and reaches the surface after 17 s: compared to 16 s.
variant BR_submerged_rigid.dat BodiesAndRods.dat \
  's/^(1 +free +0 +0 +)0( .*)1e6 /\1-30\2 2.06e6 /; s/Body1Pinned/Body1      /'
run_case bodies_rods_submerged_rigid BR_submerged_rigid.dat 20 0.1 "--no-ic" "--no-ic --until 16"
#    Once more without seabed damping (cBot 0): MoorDyn's seabed damper also pulls a line
#    node that lifts off, moorfarm's seabed never pulls; the anchor tensions then agree.
variant BR_submerged_rigid_cb0.dat BR_submerged_rigid.dat 's/^3.0e5( +cb )/0.0  \1/'
run_case bodies_rods_submerged_rigid_cb0 BR_submerged_rigid_cb0.dat 20 0.1 "--no-ic" "--no-ic --until 16"
# 2. The same with the can pinned: how the pin couples can and body.
variant BR_submerged.dat BodiesAndRods.dat 's/^(1 +free +0 +0 +)0( .*)1e6 /\1-30\2 2.06e6 /'
run_case bodies_rods_submerged BR_submerged.dat 20 0.1 "--no-ic" "--no-ic --until 16"
# 3. The deck's drop through the surface, the pinned can fixed to the body, both cans in 30
#    segments (MoorDyn scales a wet end's loads by the wet fraction of its half segment, which
#    the finer segments make small): how the codes treat a can piercing the surface.
variant BR_piercing30.dat BodiesAndRods.dat 's/Body1Pinned/Body1      /; s/^([12] +Can .*) 3 +p(\r?)$/\1 30 p\2/'
run_case bodies_rods_piercing30 BR_piercing30.dat 20 0.1 "--no-ic" "--no-ic"

# VIV (a lift coefficient Cl): Thorsen's catenary riser in a 0.2 m/s current, 100 segments,
# 15 s. MoorDyn at its dtM of 0.1 ms; moorfarm at its guard's step, 37 us (the seabed friction's
# regularised damper, FricDamp 20000, is beyond its stable step at 0.1 ms; moorfarm forced to 0.1
# ms meets MoorDyn closer, tests/README.md). The variant without the lift (Cl 0) is the
# statics' difference alone.
run_case viv viv/viv.txt 15 0.01 "--dt 0.0001" ""
variant viv/viv_cl0.txt viv/viv.txt 's/ 0\.7 #$/ 0 #/; s/^0\.001( +threshIC)/1.0e-9\1/; s/^100( +TmaxIC)/3000\1/'
run_case viv_cl0 viv/viv_cl0.txt 15 0.01 "--dt 0.0001" ""

# A body held at its centre by six taut lines in the air (no gravity), its seventh line's
# coupled point swaying 0.5 m over 5 s. The deck's lift coefficient column (Cl 0.05 where its
# headings are one column short) is VIV of lines in the air: no lift.
run_case rotating_body body_tests/rotatingBody.txt 10 0.05 "--no-ic --sway 0.5 5 -90" "--no-ic --sway 0.5 5 -90"

# Bodies with no mass of their own (their points' and rod's), at rest (no gravity): nothing
# moves in either code (MoorDyn's orbit check, which spins them, is ported to ctest).
run_case orbital_body body_tests/orbitalBody.txt 10 0.5 "--no-ic" "--no-ic"
# Two buoyant rods pinned at one end swinging up from level, from rest as the deck has it
# (TmaxIC 0; MoorDyn's initial solve leaves them level, moorfarm's stands them up).
run_case rod_pinned_floating RodPinnedFloating.txt 20 0.5 "--no-ic" "--no-ic"
# A 1 t mass falling 0.5 m on a slack, nearly undamped line (EA 1e9, zeta 0.01) and snapping
# slack and taut 16 times a second: after the first snaps neither code is converged in its
# step (moorfarm at 0.1, 0.05, 0.025 ms: the mass 2.8 cm apart at 1 s; the codes 9 mm). MoorDyn's
# own check hauls the line in through its API (moorfarm: lines.NAME.length_rate), in ctest.
run_case lifting lifting.txt 10 0.5 "--no-ic" "--no-ic"
# A coupled body with points only: no line, nothing to compare (the rotation conventions it
# tests are ported to ctest).
run_case nwu rotations/nwu.txt 10 0.5 "" ""
