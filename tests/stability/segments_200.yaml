# Stability matrix scene: the OC4 chain (line 2 of the OC4 mooring, fairlead held) in 200
# segments of 4.2 m, 200 m of water, 10 s. Tests a fine discretisation (short segments, many nodes).
#   build/src/moorfarm run tests/stability/segments_200.yaml -o segments_200.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes segments_200
environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
line_types:
  oc4_chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}
points:
  A: {type: fixed, position: [-837.6, 0.0, -200.0]}
  F: {type: fixed, position: [-40.868, 0.0, -14.0]}
lines:
  L1: {type: oc4_chain, length: 835.35, segments: 200, end_a: A, end_b: F}
solver: {duration: 10.0}
output: {interval: 0.5}
