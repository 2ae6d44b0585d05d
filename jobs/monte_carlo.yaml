# Monte Carlo on the 2 x 2 floating array: 50 samples of the sea state (Tp uniform in
# 8-12 s, heading normal about 0 with 15 deg spread, a random wave seed) at Hs 6 m.
#   moorfarm batch jobs/monte_carlo.yaml --dry-run
#   mpirun -n 2 moorfarm batch jobs/monte_carlo.yaml -o monte_carlo.h5
farm: ../farm/array_2x2_cascade.yaml
set:
  environment.waves: {type: jonswap, hs: 6.0, tp: 10.0, components: 100}
  solver.duration: 60
monte_carlo:
  samples: 50
  seed: 2026
  vary:
    environment.waves.tp: {uniform: [8.0, 12.0]}
    environment.waves.heading: {normal: [0.0, 15.0]}
    environment.waves.seed: {integer: [1, 1000000]}
