# Stability matrix scene: a surface buoy. A free rod (6 DOF) standing upright, a can 3 m wide
# and 1.5 m tall of 1500 kg, floats piercing the surface (draft about 0.6 m), held by a
# 170 m chain (50 kg/m) from an anchor 150 m away in 50 m of water, attached at the can's
# bottom (end A); the chain's part near the anchor lies on the seabed. A rod rather than a
# free point, because a point's buoyancy does not depend on its depth (it cannot float at the
# surface) while a rod's wet volume is cut by the water plane. Tests a free rod (a mass on its
# lines' springs for the guard) and a surface-piercing body on a chain.
#   build/src/moorfarm run tests/stability/surface_buoy.yaml -o surface_buoy.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes surface_buoy
environment: {depth: 50.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
line_types:
  chain: {diameter: 0.05, mass_per_length: 50.0, EA: 2.0e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}
rod_types:
  can: {diameter: 3.0, mass_per_length: 1000.0, Cd: 1.0, Ca: 1.0, CdEnd: 0.8, CaEnd: 0.6}
rods:
  B: {type: can, attachment: free, end_a: [0.0, 0.0, -0.6], end_b: [0.0, 0.0, 0.9], segments: 3}
points:
  A: {type: fixed, position: [-150.0, 0.0, -50.0]}
lines:
  L1: {type: chain, length: 170.0, segments: 20, end_a: A, end_b: B.A}
solver: {duration: 30.0}
output: {interval: 0.5}
