# 32 load cases on the 2 x 2 floating array: 4 sea states x 4 wave seeds x 2 failure
# scenarios (T1's anchor chains fail at 5 s, or never), 60 s each.
#   moorfarm batch jobs/sea_states.yaml --dry-run
farm: ../farm/array_2x2_cascade.yaml
set:
  environment.waves: {type: jonswap, hs: 2.0, tp: 8.0, components: 100}
  solver.duration: 60
matrix:
  environment.waves.hs: [2.0, 4.0, 6.0, 8.0]
  environment.waves.seed: [1, 2, 3, 4]
  failures.0.time: [5.0, 1.0e9]
