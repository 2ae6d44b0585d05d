# Stability matrix scene: a short light chain (22 m, 8 kg/m) in 2 m of water between two fixed
# points 0.1 m above the seabed and 20 m apart, so most of it rests on the seabed
# (kbot 3e6, cbot 3e5), BA -1. Tests the seabed spring / damper terms in very shallow water.
#   build/src/moorfarm run tests/stability/water_2m.yaml -o water_2m.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes water_2m
environment: {depth: 2.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
line_types:
  light_chain: {diameter: 0.02, mass_per_length: 8.0, EA: 4.0e7, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}
points:
  A: {type: fixed, position: [-10.0, 0.0, -1.9]}
  B: {type: fixed, position: [10.0, 0.0, -1.9]}
lines:
  L1: {type: light_chain, length: 22.0, segments: 20, end_a: A, end_b: B}
solver: {duration: 30.0}
output: {interval: 0.5}
