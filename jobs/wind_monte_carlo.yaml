# Wind and waves on the floating OC4 with the NREL 5 MW rotor: 12 samples of the mean wind
# (uniform 6-14 m/s, across rated 11.4 m/s), its turbulence seed, and the sea's seed, in a
# JONSWAP sea Hs 4 m Tp 9 s. Each case's rotor has its own turbulent series (environment.wind).
#   moorfarm batch jobs/wind_monte_carlo.yaml --dry-run
#   mpirun -n 2 moorfarm batch jobs/wind_monte_carlo.yaml -o wind_monte_carlo.h5
farm: ../farm/oc4_floating_wind.yaml
set:
  environment.waves: {type: jonswap, hs: 4.0, tp: 9.0, components: 100}
  solver.duration: 600
monte_carlo:
  samples: 12
  seed: 2027
  vary:
    environment.wind.speed: {uniform: [6.0, 14.0]}
    environment.wind.seed: {integer: [1, 1000000]}
    environment.waves.seed: {integer: [1, 1000000]}
