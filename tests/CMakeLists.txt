# GoogleTest suite: unit tests per module and validation against analytic and published numbers.
# Everything links moorfarm_core; MPI is initialised by test_main.cpp (one rank for
# moorfarm_tests; moorfarm_mpi_tests runs under mpirun at 1, 2 and 3 ranks, below).
include(GoogleTest)
add_subdirectory(bench)
add_subdirectory(fuzz)

add_executable(moorfarm_tests
  test_main.cpp
  TestFarms.cpp
  unit/test_curve.cpp
  unit/test_rigidbody.cpp
  unit/test_catenary.cpp
  unit/test_waves.cpp
  unit/test_wind.cpp
  unit/test_xdmf.cpp
  unit/test_batch.cpp
  unit/test_integrators.cpp
  unit/test_stability.cpp
  unit/test_platform.cpp
  unit/test_line.cpp
  unit/test_syrope.cpp
  unit/test_yaml.cpp
  unit/test_shared_line.cpp
  unit/test_results.cpp
  unit/test_coupling.cpp
  unit/test_moordyn_deck.cpp
  validation/test_oc4.cpp
  validation/test_dynamics.cpp
  validation/test_chains.cpp
  validation/test_jumper.cpp
  validation/test_failures.cpp
  validation/test_bodies.cpp
  validation/test_rods.cpp
  validation/test_accuracy.cpp
  validation/test_guard.cpp
  validation/test_viv.cpp
  validation/test_surface.cpp
  validation/test_oc4_decay.cpp
)
target_link_libraries(moorfarm_tests PRIVATE moorfarm_core moorfarm::moorfarm GTest::gtest)
target_include_directories(moorfarm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(moorfarm_tests PRIVATE
  MOORFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOORFARM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
# The sanitizer build lists its tests when ctest runs, under the suppressions ctest is given
# (.ci/run --sanitize): listing them at build time would meet Open MPI's leaks unsuppressed.
if(MOORFARM_SANITIZE)
  set(MOORFARM_DISCOVERY PRE_TEST)
else()
  set(MOORFARM_DISCOVERY POST_BUILD)
endif()
gtest_discover_tests(moorfarm_tests
  PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_pml=ob1;OMPI_MCA_btl=self,vader;OMPI_MCA_osc=^ucx"
  DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${MOORFARM_DISCOVERY})

# Stored regression references of the example farms (tests/regression/FARM.txt: tensions, body
# poses and events of a short run, each farm with its tolerance; tests/scripts/regression.py
# says how they were measured and regenerates them with --write).
foreach(farm oc4_semi oc4_semi_jonswap oc4_array_2x2 oc4_array_4x4_failures oc4_floating oc4_floating_row oc4_floating_wind oc4_members_waves buoy_assembly array_2x2_cascade array_8x8 shared_mooring_demo)
  add_test(NAME regression.${farm}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/regression.py $<TARGET_FILE:moorfarm> ${farm})
  set_tests_properties(regression.${farm} PROPERTIES TIMEOUT 120)
endforeach()

# The shipped examples must stay valid and runnable.
# check reaches each one's static equilibrium and holds its dt to the guard there; array_8x8's
# statics takes a minute, so it is checked on its first-guess shapes (--quick).
foreach(farm oc4_semi oc4_semi_jonswap oc4_array_2x2 oc4_array_4x4_failures oc4_floating oc4_floating_row oc4_members_waves buoy_assembly array_2x2_cascade array_8x8 shared_mooring_demo oc4_floating_wind)
  set(quick)
  if(farm STREQUAL "array_8x8")
    set(quick --quick)
  endif()
  add_test(NAME example.check.${farm} COMMAND moorfarm check ${PROJECT_SOURCE_DIR}/farm/${farm}.yaml ${quick})
  set_tests_properties(example.check.${farm} PROPERTIES
    PASS_REGULAR_EXPRESSION "memory: [0-9.]+ MB peak resident here"
    FAIL_REGULAR_EXPRESSION "dt above the limit"
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
add_test(NAME example.run.oc4_semi
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4.h5 --set solver.duration=5)
set_tests_properties(example.run.oc4_semi PROPERTIES FIXTURES_SETUP oc4_result
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME example.statics.oc4_semi
  COMMAND moorfarm statics ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4_statics.h5)
set_tests_properties(example.statics.oc4_semi PROPERTIES
  PASS_REGULAR_EXPRESSION "statics: residual [0-9.e-]+ m/s\\^2 after [0-9]+ iterations \\(converged\\)"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The paper's demonstration starts in its storm at full amplitude: its bodies and the massless
# connection X ride a smooth start-up that grows about 100-fold in 2.5 s, which the instability
# monitor once took for a point going unstable (now growth counts only at a pace the scheme can
# grow, |a| dt / |v| >= 0.05 for RK2). Its statics diverged before the relaxed masses bounded
# the lines' damping too and scaled the bodies' gyroscopic terms with their mass.
add_test(NAME example.run.shared_mooring_demo
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_shared_demo.h5 --set solver.duration=6)
set_tests_properties(example.run.shared_mooring_demo PROPERTIES
  FAIL_REGULAR_EXPRESSION "numerically unstable|not reached"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# Wave and wind seed 2 with the failure's step: the connection X, barely moving after the
# static solve but keeping its residual acceleration, once read as growing at a pace RK2 could
# grow (stopped at 0.68 s; the same motion at half the step).
add_test(NAME example.run.shared_mooring_demo_seed2
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_shared_demo_seed2.h5 --set solver.duration=3
          --set environment.waves.seed=2 --set environment.wind.seed=2)
set_tests_properties(example.run.shared_mooring_demo_seed2 PROPERTIES
  FAIL_REGULAR_EXPRESSION "numerically unstable|not reached"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# Its failure case to the end, past the moments the monitor once stopped it: about 420 s (the
# rope C1a, left dangling from W1, towed through the water with kinks across it that nothing
# but drag acts on; the plateau verdict now watches only a zig-zag along a line or against the
# seabed) and 488 s (C1a slack, all its segments shorter than their length, its nodes moving
# along it: along a line the zig-zag counts only next to a taut segment).
add_test(NAME example.run.shared_mooring_demo_after_failure
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_shared_demo_failure.h5 --set output.interval=10)
set_tests_properties(example.run.shared_mooring_demo_after_failure PROPERTIES
  PASS_REGULAR_EXPRESSION "t = 300 s: line C1b let go of X"
  FAIL_REGULAR_EXPRESSION "numerically unstable|not reached"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The same failure at 10 s, while the start-up ramp still brings the sea in: the released point
# X's velocity jumps on top of its steady rise, which the monitor read as exponential growth
# two steps after the failure (at every step tried) until it restarted its histories there.
add_test(NAME example.run.shared_mooring_demo_early_failure
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_shared_demo_early.h5 --set failures.0.time=10
          --set solver.duration=12)
set_tests_properties(example.run.shared_mooring_demo_early_failure PROPERTIES
  PASS_REGULAR_EXPRESSION "t = 10 s: line C1b let go of X"
  FAIL_REGULAR_EXPRESSION "numerically unstable|not reached"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# A duration the step cannot cover in a bounded number of steps is refused before anything
# runs (1e9 s at 1e-6 s: 1e15 steps), not run as zero steps and marked complete.
add_test(NAME cli.too_many_steps_refused
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/too_many_steps.h5
          --set solver.duration=1e9 --set solver.dt=1e-6)
set_tests_properties(cli.too_many_steps_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "1e\\+15 steps; allowed: at most 1e\\+11"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# -o naming the farm file (here a copy of it) is refused and leaves the file as it was: once
# the result replaced the user's input with HDF5.
add_test(NAME cli.output_over_input_refused
  COMMAND bash -c "set -e; d=${CMAKE_CURRENT_BINARY_DIR}/tmp; sed 's#\\.\\./configs#${PROJECT_SOURCE_DIR}/configs#g' ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml > $d/own_output.yaml; cp $d/own_output.yaml $d/own_output.before; if $<TARGET_FILE:moorfarm> run $d/own_output.yaml -o $d/own_output.yaml --set solver.duration=1 2> $d/own_output.log; then echo 'not refused'; exit 1; fi; grep -q 'is one of the files the farm is read from' $d/own_output.log; cmp $d/own_output.yaml $d/own_output.before; echo 'refused, input untouched'")
set_tests_properties(cli.output_over_input_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "refused, input untouched"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The failure example: its timed failure happens at 20 s and shows on the console.
add_test(NAME example.run.oc4_array_4x4_failures
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/oc4_array_4x4_failures.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_4x4_failures.h5 --set solver.duration=21)
set_tests_properties(example.run.oc4_array_4x4_failures PROPERTIES
  PASS_REGULAR_EXPRESSION "t = 20 s: line T6.L2 let go of T6.F2 \\(time"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# check with solver.accuracy: the pilot's choice and the segment estimate per line type.
add_test(NAME cli.check_accuracy_and_segments
  COMMAND moorfarm check ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml --set "solver={accuracy: 1.0e-3, duration: 60}")
set_tests_properties(cli.check_accuracy_and_segments PROPERTIES
  PASS_REGULAR_EXPRESSION "accuracy: chose [a-z0-9]+ at dt = .*oc4_chain: 20 segments, error [0-9.e-]+ \\(line T1\\.L[123]\\), above the target 0.001: about [0-9]+ segments would meet it"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# run with solver.accuracy: the in-run check after a failure warns with its span and line
# (OC4's released chain: its recoil's error over the 2 s after 20 s is above the 1e-3 the
# run meets over its length), and the result file keeps the checks.
add_test(NAME cli.accuracy_check_warns_after_a_failure
  COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/tmp; $<TARGET_FILE:moorfarm> run ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o $d/acc_check.h5 --set 'solver={accuracy: 1.0e-3, duration: 60}' --set 'templates.oc4.motion={type: harmonic, amplitude: [5, 0, 1, 0, 2, 0], period: [20, 0, 10, 0, 25, 0]}' --set 'failures=[{point: T1.F1, lines: [T1.L1], time: 20}]' --set output.interval=0.05 2>&1 && /usr/bin/python3 -c \"import h5py; a = h5py.File('$d/acc_check.h5').attrs; print('above', int(a['accuracy_checks_above_target']), 'status', a['status'].decode())\"")
set_tests_properties(cli.accuracy_check_warns_after_a_failure PROPERTIES
  PASS_REGULAR_EXPRESSION "warning: accuracy: from t = 20 to 22 s \\(after a failure\\) the tension error of line T1\\.L1 is about [0-9.e-]+, above the target 0\\.001.*above 1 status complete"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# check refuses what run refuses: a step above the guard's limit at the equilibrium exits 2
# from both with the same message (check once printed "run refuses it" and exited 0); check
# --force reports it; check --quick, which does not solve the equilibrium, says the run decides.
add_test(NAME cli.check_refuses_what_run_refuses
  COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/tmp; f=${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml; $<TARGET_FILE:moorfarm> check $f --set solver.dt=0.05 --set solver.duration=1 > $d/cr_check.log 2>&1; c=$?; $<TARGET_FILE:moorfarm> run $f -o $d/cr_run.h5 --set solver.dt=0.05 --set solver.duration=1 > $d/cr_run.log 2>&1; r=$?; $<TARGET_FILE:moorfarm> check $f --force --set solver.dt=0.05 --set solver.duration=1 > $d/cr_force.log 2>&1; k=$?; $<TARGET_FILE:moorfarm> check $f --quick --set solver.dt=0.05 --set solver.duration=1 > $d/cr_quick.log 2>&1; q=$?; echo \"exits: check $c run $r check --force $k check --quick $q\"; [ $c = 2 ] && [ $r = 2 ] && [ $k = 0 ] && [ $q = 0 ] && grep -q 'the run checks it at the static equilibrium' $d/cr_quick.log && grep -h -o 'solver.dt: 0.05 s exceeds the stable step[^;]*' $d/cr_check.log $d/cr_run.log | uniq | wc -l | grep -qx 1 && echo 'same refusal'")
set_tests_properties(cli.check_refuses_what_run_refuses PROPERTIES
  PASS_REGULAR_EXPRESSION "same refusal"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# A bad key on the command line is refused with exit code 2 and a message naming the key.
add_test(NAME cli.bad_override
  COMMAND moorfarm check ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml --set solver.dt=-1)
set_tests_properties(cli.bad_override PROPERTIES WILL_FAIL TRUE
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Post-processing runs on the example's result file and produces its PNG.
add_test(NAME postproc.plot_series_run
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_series.py
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4.h5 -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4_series.png --end both)
set_tests_properties(postproc.plot_series_run PROPERTIES FIXTURES_REQUIRED oc4_result)

# OC4 built of its members in regular waves: its heave per metre of wave at 8, 12 and 25 s and
# its pitch at 8 and 12 s within 5 % of the closed form of the same members
# (tests/bench/oc4_rao.py; measured heave 0.980, 0.972, 1.008 and pitch 0.987, 1.002 of it).
add_test(NAME validation.oc4_members_rao
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/bench/oc4_rao.py $<TARGET_FILE:moorfarm> --periods 8,12,25 --members-only --check 0.05)
set_tests_properties(validation.oc4_members_rao PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The paper's figures and claims from short runs of the demonstration (the failure at 10 s,
# 40 s in all): every figure is drawn and every claim row has its numbers.
# farm/README.md's generated key tables and farm/moorfarm.schema.json must be what the key table
# (src/io/Keys.cpp) gives; the message names the command that regenerates them.
add_test(NAME docs.farm_keys_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/farm_keys.py $<TARGET_FILE:moorfarm>)
add_test(NAME postproc.plot_paper
  COMMAND sh -c "set -e; d=${CMAKE_CURRENT_BINARY_DIR}/tmp/paper; rm -rf $d; mkdir -p $d; \
    $<TARGET_FILE:moorfarm> run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml -o $d/failure.h5 -q \
      --set solver.duration=40 --set failures.0.time=10 --set output.node_positions=true --set output.interval=0.25; \
    $<TARGET_FILE:moorfarm> run ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml -o $d/intact.h5 -q \
      --set solver.duration=40 --set 'failures=[]' --set output.node_positions=true --set output.interval=0.25; \
    $<TARGET_FILE:moorfarm> statics ${PROJECT_SOURCE_DIR}/farm/shared_mooring_demo.yaml -o $d/calm.h5 -q \
      --set templates.oc4_turbine.body.rotor=none; \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_paper.py $d/failure.h5 --intact $d/intact.h5 --calm $d/calm.h5 \
      -o $d --window 15 35 > $d/claims.txt; \
    for f in equilibrium surge_depth wave_window snapshots after_failure; do test -s $d/paper_$f.png; done; \
    test $(grep -c '^| 1[0-7] \\|^| [89] ' $d/claims.txt) -eq 10; ! grep -q nan $d/claims.txt")
set_tests_properties(postproc.plot_paper PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# A run killed with SIGKILL leaves a readable file that does not claim to be complete.
add_test(NAME cli.killed_run_leaves_readable_file
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_run.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/killed_run.h5)
set_tests_properties(cli.killed_run_leaves_readable_file PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Write failures and kills: a full device, results too large for the disk, a kill during
# statics, the file removed mid-run (each once a crash or a lost result).
add_test(NAME cli.write_failures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/write_failures.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm ${CMAKE_CURRENT_BINARY_DIR}/tmp/write_failures)
set_tests_properties(cli.write_failures PROPERTIES TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The farm across ranks: every dataset of the result file (tensions, positions, bodies,
# events) identical to the bit at 1, 2, 3 and 4 ranks (oversubscribed on this machine), on
# farms with shared lines, floating bodies and cascading failures.
set(MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_pml=ob1;OMPI_MCA_btl=self,vader;OMPI_MCA_osc=^ucx")
# parallel/ in process under mpirun: the batch's groups, work queue and collectives, at 1, 2
# and 3 ranks (each test holds at any rank count).
add_executable(moorfarm_mpi_tests test_main.cpp parallel/test_workqueue.cpp)
target_link_libraries(moorfarm_mpi_tests PRIVATE moorfarm_core GTest::gtest)
foreach(ranks 1 2 3)
  add_test(NAME mpi.gtest_parallel_${ranks}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe $<TARGET_FILE:moorfarm_mpi_tests>)
  set_tests_properties(mpi.gtest_parallel_${ranks} PROPERTIES TIMEOUT 60 ENVIRONMENT "${MPI_ENV}")
endforeach()

add_test(NAME mpi.identical_results_2x2_cascade
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/array_2x2_cascade.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_cascade 2 3 4)
add_test(NAME mpi.identical_results_floating_row
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_floating_row.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_row 2 3
          -- --set solver.duration=50)
add_test(NAME mpi.identical_results_breaking
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/array_2x2_cascade.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_breaking 2 4
          -- --set breaking.enabled=true --set line_types.oc4_chain.breaking_strength=1.2e6
             --set output.node_positions=true --set output.segment_tensions=true --set solver.dt=0.002
             --set solver.duration=20)
add_test(NAME mpi.identical_results_in_waves
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/array_2x2_cascade.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_waves 2 3
          -- "--set=environment.waves={type: jonswap, hs: 4, tp: 9, components: 40, seed: 3}" --set solver.duration=20)
# Wind: each platform's rotor reads its own turbulent series, built alike on every rank.
add_test(NAME mpi.identical_results_wind
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_floating_row.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_wind 2 3
          -- --set solver.duration=50
          "--set=templates.oc4_float.body.rotor={hub: [0, 0, 90], thrust: {rows: [[3, 1.7e5], [11.3, 8.2e5], [25, 3.7e5]]}}"
          "--set=environment.wind={speed: 9, turbulence: 0.2, ramp: 10, seed: 4}")
# solver.accuracy: the pilot's choice (and the step it shortens after the cascade's second
# failure) the same at every rank count.
add_test(NAME mpi.identical_results_accuracy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_floating_row.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_accuracy 2 3
          -- "--set=solver={accuracy: 1.0e-3, duration: 50}")
set_tests_properties(mpi.identical_results_2x2_cascade mpi.identical_results_floating_row
  mpi.identical_results_breaking mpi.identical_results_in_waves mpi.identical_results_accuracy
  mpi.identical_results_wind PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE ENVIRONMENT "${MPI_ENV}")

# More ranks than mooring clusters: one clear message from every rank, never a hang.
add_test(NAME mpi.more_ranks_than_clusters_refused
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 5 $<TARGET_FILE:moorfarm> run
          ${PROJECT_SOURCE_DIR}/farm/array_2x2_cascade.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_refused.h5)
set_tests_properties(mpi.more_ranks_than_clusters_refused PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "has 4 mooring clusters .* cannot be split over 5 ranks: use at most 4"
  ENVIRONMENT "${MPI_ENV}")

# A two-rank run killed with SIGKILL leaves a readable file that does not claim to be complete.
add_test(NAME mpi.killed_run_leaves_readable_file
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_run.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/array_2x2_cascade.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/killed_run_mpi.h5 2)
set_tests_properties(mpi.killed_run_leaves_readable_file PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE ENVIRONMENT "${MPI_ENV}")

# The batch jobs in jobs/ expand and every case's input checks out.
add_test(NAME jobs.batch_dry_run COMMAND bash -c "$<TARGET_FILE:moorfarm> batch ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml --dry-run && $<TARGET_FILE:moorfarm> batch ${PROJECT_SOURCE_DIR}/jobs/monte_carlo.yaml --dry-run && $<TARGET_FILE:moorfarm> batch ${PROJECT_SOURCE_DIR}/jobs/wind_monte_carlo.yaml --dry-run")
set_tests_properties(jobs.batch_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "32 cases on .*50 cases on"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The launch scripts in jobs/ at least parse.
add_test(NAME jobs.scripts_parse COMMAND bash -c "bash -n ${PROJECT_SOURCE_DIR}/jobs/mpirun_array.sh && bash -n ${PROJECT_SOURCE_DIR}/jobs/slurm_array.sbatch")

# moorfarm partition describes the split; generate writes an array that checks out.
add_test(NAME cli.partition_8x8
  COMMAND moorfarm partition ${PROJECT_SOURCE_DIR}/farm/array_8x8.yaml -n 3)
set_tests_properties(cli.partition_8x8 PROPERTIES
  PASS_REGULAR_EXPRESSION "64 clusters, 144 lines \\(112 shared\\), 3 ranks.*balance: largest rank work / mean = 1\\.0"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME cli.generate_matches_farm_array_8x8
  COMMAND bash -c "$<TARGET_FILE:moorfarm> generate --rows 8 --columns 8 -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/gen_8x8.yaml && diff ${CMAKE_CURRENT_BINARY_DIR}/tmp/gen_8x8.yaml ${PROJECT_SOURCE_DIR}/farm/array_8x8.yaml && $<TARGET_FILE:moorfarm> check ${CMAKE_CURRENT_BINARY_DIR}/tmp/gen_8x8.yaml")
set_tests_properties(cli.generate_matches_farm_array_8x8 PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The C coupling example drives the OC4 platform in surge and prints the mooring's surge force.
add_test(NAME example.coupling_c
  COMMAND moorfarm_coupling_example ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml)
set_tests_properties(example.coupling_c PROPERTIES PASS_REGULAR_EXPRESSION " 120\\.0 ")

# The coupling across ranks: every platform's loads identical to a one-process coupling's at 1, 2
# and 3 ranks (a shared chain between two platforms crosses the partition).
add_test(NAME coupling.mpi_identical
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/coupling_mpi.sh $<TARGET_FILE:moorfarm_coupling_mpi_example>
          ${CMAKE_CURRENT_SOURCE_DIR}/farms/coupled_shared.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/coupling_mpi 1 2 3)
set_tests_properties(coupling.mpi_identical PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "identical on one process and at 1 2 3 ranks")

# The Fortran module over the C interface: its example prints what the C one prints.
if(MOORFARM_FORTRAN)
  add_test(NAME example.coupling_fortran
    COMMAND bash -c "diff <($<TARGET_FILE:moorfarm_coupling_example> ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml) <($<TARGET_FILE:moorfarm_coupling_example_f> ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml) && echo same-output")
  set_tests_properties(example.coupling_fortran PROPERTIES PASS_REGULAR_EXPRESSION "same-output")
endif()

# The Python package from the build tree: statics, a run with overrides (to the bit the command
# line's), errors, and step-wise coupling (what the C interface gives).
if(MOORFARM_PYTHON)
  add_test(NAME python.package
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(python.package PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # The Python coupling across 3 ranks (mpi4py's COMM_WORLD) prints what the C coupling on one
  # process prints, to the last digit (mpi4py: Debian python3-mpi4py, which ParaView brings).
  add_test(NAME python.coupling_mpi
    COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/tmp/python_mpi && mkdir -p $d && $<TARGET_FILE:moorfarm_coupling_mpi_example> --serial ${CMAKE_CURRENT_SOURCE_DIR}/farms/coupled_shared.yaml > $d/c.txt && mpirun -n 3 --oversubscribe ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/coupling_mpi.py ${CMAKE_CURRENT_SOURCE_DIR}/farms/coupled_shared.yaml > $d/py.txt && test -s $d/c.txt && diff $d/c.txt $d/py.txt && echo python-mpi-same")
  set_tests_properties(python.coupling_mpi PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE PASS_REGULAR_EXPRESSION "python-mpi-same"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;${MPI_ENV}")
  # The notebook-style example of postproc/ runs and draws its figure.
  add_test(NAME python.example
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/postproc/python_example.py -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/python_example.png)
  set_tests_properties(python.example PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "wrote .*python_example.png"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# ParaView reads the XDMF beside a result file (the floating row after its two failures, lines
# with segment tensions): its "XDMF Reader" gives every record's points and fields as the file
# holds them, and renders a picture on a virtual X server. Debian: paraview, python3-paraview, xvfb.
find_program(PVPYTHON pvpython)
find_program(XVFB Xvfb)
if(PVPYTHON AND XVFB)
  add_test(NAME paraview.reads_the_xdmf
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paraview_xdmf.sh $<TARGET_FILE:moorfarm>
            ${PROJECT_SOURCE_DIR}/farm/oc4_floating_row.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/paraview
            --set output.node_positions=true --set output.segment_tensions=true --set solver.duration=60)
  set_tests_properties(paraview.reads_the_xdmf PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "rendered the last record")
else()
  message(STATUS "pvpython or Xvfb not found: the ParaView test of the XDMF output is not registered "
                 "(Debian: paraview python3-paraview xvfb)")
endif()

# The installed tree (cmake --install into a fresh prefix) serves outside projects: one with
# find_package(moorfarm) in C++, one with pkg-config in C, both printing what the in-tree
# example prints; the prefix holds the two public headers and nothing internal.
add_test(NAME install.outside_project
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/install $<TARGET_FILE:moorfarm_coupling_example>)
set_tests_properties(install.outside_project PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "CMake and pkg-config consumers print what the in-tree example prints")

# A missing farm file is a usage error with a message naming it.
# What the binary is: version, commit, build options and the SIMD path its kernels run.
add_test(NAME cli.version COMMAND moorfarm --version)
set_tests_properties(cli.version PROPERTIES
  PASS_REGULAR_EXPRESSION "moorfarm [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f]+, [^,]+, [^,]+, (avx512f|avx2\\+fma|avx|sse2|scalar) [^\n]*\\)\n  build type [A-Za-z]+; kernels: [^\n]+\n  running on "
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME cli.missing_farm COMMAND moorfarm run ${CMAKE_CURRENT_BINARY_DIR}/tmp/no_such_farm.yaml -o x.h5)
set_tests_properties(cli.missing_farm PROPERTIES PASS_REGULAR_EXPRESSION "File does not exist: .*no_such_farm.yaml"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Batches (jobs/sea_states.yaml: 32 cases with failures, shortened here to 6 s and 20 wave
# components). The per-case numbers and statistics are identical to the bit at 1 rank and at
# 2 and 3 ranks with groups of 1 and 2 (uneven: 2 + 1) ranks per case. The 3:3 layout passes
# too but takes 85 s on two cores (three ranks of one case oversubscribed), so CI leaves it to
# the mpi.identical_results tests, which run one farm on 3 ranks through the same FarmRun.
set(BATCH_SHORT --set solver.duration=6 --set environment.waves.components=20)
add_test(NAME batch.identical_results_sea_states
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/batch_identical.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_identical 2:1 3:1 2:2 3:2
          -- ${BATCH_SHORT})
# Killed with SIGKILL on 2 ranks, resumed on 3: every case exactly once, the numbers of an
# uninterrupted run. Cases of 40 s: with the equilibrium reused, 6 s cases finish the whole
# batch (under a second) before the script sees four of them done and kills it.
add_test(NAME batch.killed_and_resumed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_batch.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_killed 2 3
          -- --set solver.duration=40 --set environment.waves.components=20)
# Killed inside the final statistics write, at each of its writes, its close and its rename
# (under gdb): the file is as before the statistics began and resumes to the same numbers.
add_test(NAME batch.killed_in_statistics_and_resumed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/kill_in_statistics.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_kill_in_statistics
          -- --set solver.duration=5 --set environment.waves.components=20)
set_tests_properties(batch.killed_in_statistics_and_resumed PROPERTIES
  PASS_REGULAR_EXPRESSION "all kill points inside the statistics: resumed identical")
# A batch that loses one rank mid-case (SIGKILL; mpirun then aborts the rest): rank 0, which
# hosts the work queue, and a worker. The file resumes to the uninterrupted numbers.
foreach(victim 1 3)
  add_test(NAME batch.lost_rank_${victim}_and_resumed
    COMMAND bash -c "KILL=rank:${victim} bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_batch.sh $<TARGET_FILE:moorfarm> ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_lost_rank_${victim} 3 2 -- --set solver.duration=40 --set environment.waves.components=20")
  set_tests_properties(batch.lost_rank_${victim}_and_resumed PROPERTIES PASS_REGULAR_EXPRESSION "datasets identical to the uninterrupted run")
endforeach()
# mpirun killed alone: the ranks of a run and of a batch die with it at once and write
# nothing more (they once ran on for a second, writing); the batch resumed at once is exact.
add_test(NAME cli.killed_mpirun_stops_ranks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_mpirun.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_array_2x2.yaml ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/killed_mpirun
          -- --set solver.duration=40 --set environment.waves.components=20)
set_tests_properties(cli.killed_mpirun_stops_ranks PROPERTIES
  PASS_REGULAR_EXPRESSION "ranks gone [0-9]+ ms after mpirun was killed.*datasets identical to the uninterrupted run")
# Cases that diverge or have bad input are recorded as failed and the batch goes on; the file
# is protected from overwriting and from a resume by another job.
add_test(NAME batch.failed_cases_recorded
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/batch_failures.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_failures)
set_tests_properties(batch.identical_results_sea_states batch.killed_and_resumed batch.failed_cases_recorded
  PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE ENVIRONMENT "${MPI_ENV}")
# The live status line of a batch on a terminal: under mpirun only stdout is one, so the line
# must reach it there (`script` gives the run a pseudo-terminal). The failing-cases job ends
# with 1 case done and 3 failed.
add_test(NAME batch.progress_on_a_terminal
  COMMAND script -qec "rm -f ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_progress.h5 && mpirun -n 2 --oversubscribe $<TARGET_FILE:moorfarm> batch ${CMAKE_CURRENT_SOURCE_DIR}/jobs/failing_cases.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_progress.h5 --force" /dev/null)
set_tests_properties(batch.progress_on_a_terminal PROPERTIES ENVIRONMENT "${MPI_ENV}"
  PASS_REGULAR_EXPRESSION "batch: 4 of 4 cases done, 3 failed")

# The batch's post-processing: time series of a case, exceedance (per line and by sea state),
# the cascade of a case and of the whole batch, each a PNG.
set(BATCH_FILE ${CMAKE_CURRENT_BINARY_DIR}/tmp/batch_identical/sea_states.1x1.h5)
set_tests_properties(batch.identical_results_sea_states PROPERTIES FIXTURES_SETUP batch_file)
add_test(NAME postproc.batch_plots
  COMMAND bash -c "set -e; cd ${CMAKE_CURRENT_BINARY_DIR}/tmp && \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_series.py ${BATCH_FILE} --case 28 -o batch_series.png && \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_exceedance.py ${BATCH_FILE} -o batch_exceedance.png && \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_exceedance.py ${BATCH_FILE} --by environment.waves.hs -o batch_exceedance_hs.png && \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_cascade.py ${BATCH_FILE} --case 28 -o batch_cascade_28.png && \
    /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_cascade.py ${BATCH_FILE} -o batch_cascade.png && \
    test -s batch_series.png && test -s batch_exceedance.png && test -s batch_exceedance_hs.png && \
    test -s batch_cascade_28.png && test -s batch_cascade.png")
set_tests_properties(postproc.batch_plots PROPERTIES FIXTURES_REQUIRED batch_file)
# A cascade map from a run file (the 4 x 4 example's timed failure).
add_test(NAME postproc.plot_cascade_run
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_cascade.py
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_4x4_failures.h5 -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_4x4_cascade.png)
set_tests_properties(example.run.oc4_array_4x4_failures PROPERTIES FIXTURES_SETUP failures_result)
set_tests_properties(postproc.plot_cascade_run PROPERTIES FIXTURES_REQUIRED failures_result)
# Asking for a case of a run, or for a case a batch does not have, is a clear error.
add_test(NAME postproc.bad_case_refused
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_series.py ${BATCH_FILE} --case 99 -o x.png)
set_tests_properties(postproc.bad_case_refused PROPERTIES FIXTURES_REQUIRED batch_file
  PASS_REGULAR_EXPRESSION "no case 99; the batch has cases 0 to 31")

# MoorDyn decks: imported to a farm file that reads back, and run directly (the OC3 chains,
# a few seconds with the fairleads held).
add_test(NAME import.oc3_chains
  COMMAND bash -c "set -e; cd ${CMAKE_CURRENT_BINARY_DIR}/tmp && \
    $<TARGET_FILE:moorfarm> import-moordyn ${CMAKE_CURRENT_SOURCE_DIR}/decks/oc3_chains.dat -o oc3_chains.yaml && \
    $<TARGET_FILE:moorfarm> check oc3_chains.yaml && \
    $<TARGET_FILE:moorfarm> run ${CMAKE_CURRENT_SOURCE_DIR}/decks/oc3_chains.dat -o oc3_chains.h5 -q --set solver.duration=2")
set_tests_properties(import.oc3_chains PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "option fileIC skipped.*valid.*wrote .*oc3_chains.h5")

# The side-by-side comparison with MoorDyn needs MoorDyn, which is not part of this repository:
# configure with -DMOORFARM_MOORDYN_ROOT=<a MoorDyn v2 install prefix> to build the driver
# (tests/README.md, "MoorDyn side by side").
set(MOORFARM_MOORDYN_ROOT "" CACHE PATH "MoorDyn v2 install prefix, for tests/moordyn/moordyn_driver")
if(MOORFARM_MOORDYN_ROOT)
  find_library(MOORDYN_LIBRARY NAMES moordyn PATHS ${MOORFARM_MOORDYN_ROOT}/lib ${MOORFARM_MOORDYN_ROOT}/lib64
               NO_DEFAULT_PATH REQUIRED)
  find_path(MOORDYN_INCLUDE MoorDyn2.h PATHS ${MOORFARM_MOORDYN_ROOT}/include/moordyn ${MOORFARM_MOORDYN_ROOT}/include
            NO_DEFAULT_PATH REQUIRED)
  add_executable(moordyn_driver moordyn/moordyn_driver.cpp)
  target_include_directories(moordyn_driver PRIVATE ${MOORDYN_INCLUDE})
  target_link_libraries(moordyn_driver PRIVATE ${MOORDYN_LIBRARY})
  set_target_properties(moordyn_driver PROPERTIES BUILD_RPATH ${MOORFARM_MOORDYN_ROOT}/lib)
endif()

# MoorDyn's checks that need its reference tables (a quasi-static code's tensions, Lowe &
# Langley's digitised curves), which only MoorDyn's tree holds: configure with
# -DMOORFARM_MOORDYN_TESTS=<MoorDyn source>/tests/Mooring to run them in ctest
# (tests/README.md, "MoorDyn's own checks"). They read the tables there; nothing is copied.
set(MOORFARM_MOORDYN_TESTS "" CACHE PATH "MoorDyn's tests/Mooring folder, for the checks on its reference tables")
if(MOORFARM_MOORDYN_TESTS)
  foreach(check quasi_static_check lowe_langley_check polyester_check)
    add_test(NAME moordyn.${check}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/moordyn/${check}.py ${MOORFARM_MOORDYN_TESTS} $<TARGET_FILE:moorfarm>)
  endforeach()
endif()

# The portable build (MOORFARM_NATIVE=OFF): generic x86-64 with the hot loops cloned for
# x86-64-v3 and chosen at start (core/Dispatch.hpp). It builds, names its clones, and computes
# the floating OC4 platform in waves as this build does, to rounding. Started first (COST): its
# own build takes the longest.
add_test(NAME build.portable_dispatch
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/portable_build.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/portable $<TARGET_FILE:moorfarm>)
set_tests_properties(build.portable_dispatch PROPERTIES TIMEOUT 1200 COST 10000 ENVIRONMENT "${MPI_ENV}")
