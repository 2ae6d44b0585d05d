# A slack chain most of whose length lies on the seabed, 40 m of water, the
# fairlead surging 5 m and heaving 1 m: the accuracy study's seabed-dominated line
# (tests/bench/accuracy_study.py). 300 m of chain spanning 250 m: about 220 m rest on the bottom.
#   moorfarm run tests/bench/scenes/slack_chain.yaml -o slack.h5
environment: {depth: 40.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}

bodies:
  vessel:
    motion: {type: harmonic, amplitude: [5, 0, 1, 0, 0, 0], period: [20, 0, 8, 0, 0, 0]}
    position: [0.0, 0.0, 0.0]

points:
  F: {type: body, body: vessel, position: [0.0, 0.0, -8.0]}
  A: {type: fixed, position: [-250.0, 0.0, -40.0]}

lines:
  L: {type: chain, length: 300.0, segments: 40, end_a: A, end_b: F}

solver: {scheme: rk2, duration: 60.0}
output: {interval: 0.1}
