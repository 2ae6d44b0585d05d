# 32 load cases on the 2 x 2 floating array: 4 sea states x 4 wave seeds x 2 failure
# scenarios, 60 s each, with time series kept.
# - Sea states: JONSWAP Hs 2, 4, 6, 8 m with Tp 7, 9, 11, 13 s (the two keys vary together).
# - Failures: T1 loses its west anchor chain at 5 s, or nothing is cut. T2.LS and T4.LE fail
#   when their fairlead tension reaches 1.5 MN (about 1.25 x their pretension) in both.
#   moorfarm batch jobs/sea_states.yaml --dry-run
#   mpirun -n 2 moorfarm batch jobs/sea_states.yaml -o sea_states.h5
farm: ../farm/array_2x2_cascade.yaml
set:
  environment.waves: {type: jonswap, hs: 2.0, tp: 7.0, components: 100}
  solver.duration: 60
  failures.1.time: 1.0e9    # T1's south chain stays on
  failures.2.tension: 1.5e6
  failures.3.tension: 1.5e6
matrix:
  environment.waves.hs, environment.waves.tp: [[2.0, 7.0], [4.0, 9.0], [6.0, 11.0], [8.0, 13.0]]
  environment.waves.seed: [1, 2, 3, 4]
  failures.0.time: [5.0, 1.0e9]
series: [line_tension, body_pose, wave_elevation]
