# Stability matrix scene: a very stiff short pennant (20 m wire, EA 1e10, 4 segments of 5 m)
# between two fixed points 19.99 m apart at mid-depth (z = -50) in 100 m of water, BA -1.
# Tests a very high axial frequency (small step) on few segments.
#   build/src/moorfarm run tests/stability/stiff_short.yaml -o stiff_short.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes stiff_short
environment: {depth: 100.0}
line_types:
  pennant: {diameter: 0.1, mass_per_length: 50.0, EA: 1.0e10, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.4, CaAx: 0.5}
points:
  A: {type: fixed, position: [-9.995, 0.0, -50.0]}
  B: {type: fixed, position: [9.995, 0.0, -50.0]}
lines:
  L1: {type: pennant, length: 20.0, segments: 4, end_a: A, end_b: B}
solver: {duration: 30.0}
output: {interval: 0.5}
