# Stability matrix scene: a pendulum at rest, a 1000 kg free point mass (0.1 m^3) hanging
# straight down on a single-segment 10 m rope from a fixed point, BA -1.
# Tests the free-point term of the estimate and a line with no internal nodes.
#   build/src/moorfarm run tests/stability/one_segment.yaml -o one_segment.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes one_segment
environment: {depth: 100.0}
line_types:
  rope: {diameter: 0.05, mass_per_length: 2.0, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.2, CaAx: 0.3}
points:
  S: {type: fixed, position: [0.0, 0.0, -20.0]}
  M: {type: free, position: [0.0, 0.0, -30.0], mass: 1000.0, volume: 0.1, CdA: 0.5, Ca: 1.0}
lines:
  L1: {type: rope, length: 10.0, segments: 1, end_a: S, end_b: M}
solver: {duration: 30.0}
output: {interval: 0.5}
