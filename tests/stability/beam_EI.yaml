# Stability matrix scene: a steel pipe with bending stiffness (d 0.2, 60 kg/m, EI 1e6 N m^2,
# EA 1e9, BA -1), 51 m long, pinned between two fixed points 50 m apart at z = -50 in 100 m of
# water, 20 segments; it sags under its wet weight. Tests the guard's bending zig-zag (undamped)
# against its axial modes.
#   build/src/moorfarm run tests/stability/beam_EI.yaml -o beam_EI.h5
#   /usr/bin/python3 tests/stability/stability_matrix.py --scenes beam_EI
environment: {depth: 100.0}
line_types:
  pipe: {diameter: 0.2, mass_per_length: 60.0, EA: 1.0e9, BA: -1.0, EI: 1.0e6, Cd: 1.2, Ca: 1.0, CdAx: 0.1, CaAx: 0.0}
points:
  A: {type: fixed, position: [-25.0, 0.0, -50.0]}
  B: {type: fixed, position: [25.0, 0.0, -50.0]}
lines:
  L1: {type: pipe, length: 51.0, segments: 20, end_a: A, end_b: B}
solver: {duration: 30.0}
output: {interval: 0.5}
