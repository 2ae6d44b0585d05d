# A stiff steel-wire pennant between a platform's fairlead and a 20 t clump weight, the clump
# held by a chain from the anchor, 100 m of water, the platform surging 6 m and heaving 1.5 m:
# the accuracy study's stiff short line (tests/bench/accuracy_study.py). The 8 m pennant in
# 4 segments (EA 1.2e9 N on 2 m) sets the stable step of the whole scene.
#   moorfarm run tests/bench/scenes/pennant_clump.yaml -o pennant.h5
environment: {depth: 100.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  wire: {diameter: 0.09, mass_per_length: 35.0, EA: 1.2e9, BA: -0.5, Cd: 1.2, Ca: 1.0, CdAx: 0.1}
  chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}

bodies:
  platform:
    motion: {type: harmonic, amplitude: [6, 0, 1.5, 0, 0, 0], period: [25, 0, 9, 0, 0, 0]}
    position: [0.0, 0.0, 0.0]

points:
  F: {type: body, body: platform, position: [0.0, 0.0, -15.0]}
  C: {type: free, position: [-6.0, 0.0, -21.0], mass: 20000.0, volume: 2.5}
  A: {type: fixed, position: [-420.0, 0.0, -100.0]}

lines:
  pennant: {type: wire, length: 8.0, segments: 4, end_a: C, end_b: F}
  chain: {type: chain, length: 450.0, segments: 30, end_a: A, end_b: C}

solver: {scheme: rk2, duration: 60.0}
output: {interval: 0.1}
