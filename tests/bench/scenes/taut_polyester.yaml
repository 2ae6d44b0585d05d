# A taut polyester line from an anchor on the seabed to a buoy's fairlead, 150 m of water, at
# about 45 degrees, the buoy heaving 2 m and surging 4 m: the accuracy study's taut synthetic
# line (tests/bench/accuracy_study.py). Polyester 160 mm: 18 kg/m, EA 1.4e8 N (about 12 times
# its breaking load's share per unit strain), half the critical damping of the segment mode.
#   moorfarm run tests/bench/scenes/taut_polyester.yaml -o taut.h5
environment: {depth: 150.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  polyester: {diameter: 0.16, mass_per_length: 18.0, EA: 1.4e8, BA: -0.5, Cd: 1.6, Ca: 1.0, CdAx: 0.1}

bodies:
  buoy:
    motion: {type: harmonic, amplitude: [4, 0, 2, 0, 0, 0], period: [30, 0, 8, 0, 0, 0]}
    position: [0.0, 0.0, 0.0]

points:
  A: {type: fixed, position: [-145.0, 0.0, -150.0]}
  F: {type: body, body: buoy, position: [0.0, 0.0, -5.0]}

lines:
  P: {type: polyester, length: 200.0, segments: 40, end_a: A, end_b: F}

solver: {scheme: rk2, duration: 60.0}
output: {interval: 0.1}
