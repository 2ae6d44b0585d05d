# A submerged buoyancy module: a rigid Body carrying four Rods (a square frame of tubes 10 m on
# a side), held 60 m below the surface by six taut tethers to anchors on the seabed, two from
# points on the body and four from the frame's corners (rod ends).
#   moorfarm run farm/buoy_assembly.yaml -o buoy.h5
# tests/bench/bench_rigid_cost measures what the body and its rods cost per step against the
# same six lines on fixed points.

environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  tether: {diameter: 0.08, mass_per_length: 12.0, EA: 4.0e8, BA: -0.8, Cd: 1.2, Ca: 1.0, CdAx: 0.2}

rod_types:
  tube: {diameter: 1.5, mass_per_length: 600.0, Cd: 1.0, Ca: 1.0, CdEnd: 0.8, CaEnd: 0.6}

bodies:
  B:
    position: [0.0, 0.0, -60.0]
    mass: 4.0e4                     # kg: the central hub
    volume: 60.0                    # m^3
    inertia: [4.0e5, 4.0e5, 6.0e5]  # kg m^2
    CdA: [20.0, 20.0, 30.0]         # m^2
    Ca: [0.5, 0.5, 0.8]

rods:
  R1: {type: tube, attachment: body, body: B, end_a: [-5, -5, 0], end_b: [5, -5, 0], segments: 4}
  R2: {type: tube, attachment: body, body: B, end_a: [5, -5, 0], end_b: [5, 5, 0], segments: 4}
  R3: {type: tube, attachment: body, body: B, end_a: [5, 5, 0], end_b: [-5, 5, 0], segments: 4}
  R4: {type: tube, attachment: body, body: B, end_a: [-5, 5, 0], end_b: [-5, -5, 0], segments: 4}

points:
  P1: {type: body, body: B, position: [0.0, -5.0, 0.0]}
  P2: {type: body, body: B, position: [0.0, 5.0, 0.0]}
  A1: {type: fixed, position: [0.0, -80.0, -200.0]}
  A2: {type: fixed, position: [0.0, 80.0, -200.0]}
  A3: {type: fixed, position: [-60.0, -60.0, -200.0]}
  A4: {type: fixed, position: [60.0, -60.0, -200.0]}
  A5: {type: fixed, position: [60.0, 60.0, -200.0]}
  A6: {type: fixed, position: [-60.0, 60.0, -200.0]}

lines:   # about 10 cm shorter than the distances: the module's net lift takes up the slack
  T1: {type: tether, length: 158.7, segments: 20, end_a: A1, end_b: P1}
  T2: {type: tether, length: 158.7, segments: 20, end_a: A2, end_b: P2}
  T3: {type: tether, length: 160.0, segments: 20, end_a: A3, end_b: R1.A}
  T4: {type: tether, length: 160.0, segments: 20, end_a: A4, end_b: R2.A}
  T5: {type: tether, length: 160.0, segments: 20, end_a: A5, end_b: R3.A}
  T6: {type: tether, length: 160.0, segments: 20, end_a: A6, end_b: R4.A}

solver: {scheme: rk2, duration: 60.0}
output: {interval: 0.5}
