# Stability matrix scene: a long taut-ish polyester-like line (linear EA 1.5e8) in 3000 m of
# water, 3550 m from an anchor on the seabed to a fixed point at z = -50 (about 0.4 % strain),
# 60 segments of 59 m, BA -1. Tests long segments / slow modes in ultra-deep water.
#   build/src/moorfarm run tests/stability/water_3000m.yaml -o water_3000m.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes water_3000m
environment: {depth: 3000.0}
line_types:
  poly: {diameter: 0.15, mass_per_length: 22.0, EA: 1.5e8, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.2, CaAx: 0.3}
points:
  A: {type: fixed, position: [-2000.0, 0.0, -3000.0]}
  F: {type: fixed, position: [0.0, 0.0, -50.0]}
lines:
  L1: {type: poly, length: 3550.0, segments: 60, end_a: A, end_b: F}
solver: {duration: 30.0}
output: {interval: 0.5}
