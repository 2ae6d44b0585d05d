# Stability matrix scene: a 640 m chain in 150 m of water critically damped (BA -1): the same
# scene as chain_undamped.yaml with damping; the part near the anchor rests on the seabed.
# Tests the guard's estimate for a critically damped axial mode.
#   build/src/moorfarm run tests/stability/chain_damped.yaml -o chain_damped.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes chain_damped
environment: {depth: 150.0}
line_types:
  chain: {diameter: 0.09, mass_per_length: 150.0, EA: 8.0e8, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.4, CaAx: 0.5}
points:
  A: {type: fixed, position: [-600.0, 0.0, -150.0]}
  F: {type: fixed, position: [0.0, 0.0, -15.0]}
lines:
  L1: {type: chain, length: 640.0, segments: 30, end_a: A, end_b: F}
solver: {duration: 30.0}
output: {interval: 0.5}
