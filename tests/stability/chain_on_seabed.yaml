# Stability matrix scene: a slack OC4 chain, 900 m from an anchor to a fixed fairlead 800 m
# away horizontally (z = -14, 200 m of water), so a long part rests on the seabed, 20 segments,
# seabed friction 0.5 (regularised Coulomb, friction_velocity 0.01 m/s).
# Tests the friction damper and seabed terms of the estimate.
#   build/src/moorfarm run tests/stability/chain_on_seabed.yaml -o chain_on_seabed.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes chain_on_seabed
environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5, friction: 0.5, friction_velocity: 0.01}}
line_types:
  oc4_chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}
points:
  A: {type: fixed, position: [-800.0, 0.0, -200.0]}
  F: {type: fixed, position: [0.0, 0.0, -14.0]}
lines:
  L1: {type: oc4_chain, length: 900.0, segments: 20, end_a: A, end_b: F}
solver: {duration: 30.0}
output: {interval: 0.5}
