# Stability matrix scene: a deep taut polyester line with a tabulated (strain -> tension)
# axial stiffness, 1000 m of water, 1300 m from an anchor on the seabed to a fixed fairlead at
# z = -20, about 5 % pretension strain, 40 segments, BA -1 (critical damping on the table's slope).
# Tests the estimate on a nonlinear (table) EA.
#   build/src/moorfarm run tests/stability/polyester_taut.yaml -o polyester_taut.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes polyester_taut
environment: {depth: 1000.0}
line_types:
  polyester:
    diameter: 0.15
    mass_per_length: 22.0
    EA: [[0.0, 0.0], [0.01, 5.0e5], [0.02, 1.3e6], [0.04, 3.4e6], [0.06, 6.0e6], [0.08, 9.0e6], [0.12, 1.6e7]]
    BA: -1.0
    Cd: 1.2
    Ca: 1.0
    CdAx: 0.2
    CaAx: 0.3
points:
  A: {type: fixed, position: [-950.0, 0.0, -1000.0]}
  F: {type: fixed, position: [0.0, 0.0, -20.0]}
lines:
  L1: {type: polyester, length: 1300.0, segments: 40, end_a: A, end_b: F}
solver: {duration: 30.0}
output: {interval: 0.5}
