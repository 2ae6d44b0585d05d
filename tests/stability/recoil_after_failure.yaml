# Stability matrix scene: recoil after a failure. A light synthetic rope (d 0.096, 0.59 kg/m,
# so buoyant, EA 1e7, BA -1), 148 m long, taut (about 1.35 % strain) between an anchor on the
# seabed (z = -300) and a fixed point 150 m above it; at t = 5 s it lets go of the fixed point
# (timed failure) and the free end recoils. 15 s. Tests the step through a snap.
#   build/src/moorfarm run tests/stability/recoil_after_failure.yaml -o recoil_after_failure.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes recoil_after_failure
environment: {depth: 300.0}
line_types:
  rope: {diameter: 0.096, mass_per_length: 0.59, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.2, CaAx: 0.3}
points:
  A: {type: fixed, position: [0.0, 0.0, -300.0]}
  F: {type: fixed, position: [0.0, 0.0, -150.0]}
lines:
  L1: {type: rope, length: 148.0, segments: 20, end_a: A, end_b: F}
failures:
  - {point: F, lines: [L1], time: 5.0}
solver: {duration: 15.0}
output: {interval: 0.5}
