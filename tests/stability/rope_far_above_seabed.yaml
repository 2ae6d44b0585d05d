# Stability matrix scene: a light synthetic rope (d 0.1, 9 kg/m, so slightly heavier than
# water, EA 1e7, BA -1) sagging between two fixed points 200 m apart at z = -100 in 300 m of
# water (kbot 3e6): it is nowhere near the seabed (lowest point about 130 m above it).
# Tests that the seabed terms do not limit the estimate of a line that cannot touch it.
#   build/src/moorfarm run tests/stability/rope_far_above_seabed.yaml -o rope_far_above_seabed.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes rope_far_above_seabed
environment: {depth: 300.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
line_types:
  rope: {diameter: 0.1, mass_per_length: 9.0, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.2, CaAx: 0.3}
points:
  A: {type: fixed, position: [-100.0, 0.0, -100.0]}
  B: {type: fixed, position: [100.0, 0.0, -100.0]}
lines:
  L1: {type: rope, length: 210.0, segments: 20, end_a: A, end_b: B}
solver: {duration: 30.0}
output: {interval: 0.5}
