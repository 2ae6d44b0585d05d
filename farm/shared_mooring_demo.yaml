# The demonstration of the MoorDyn v2 paper (Hall, Housner, Zalkind et al., "MoorDyn v2: new
# capabilities in mooring system components and load cases", Tables 1-2 and Figures 4-17): two
# floating OC4-DeepCwind semisubmersibles 600 m apart in 200 m of water, joined by a shared
# synthetic line that carries two clump weights (W1, W2: bodies of two rods, a cylinder and a
# heave plate) and a buoyancy can (F: a free rod) between them; each platform keeps two OC4
# anchor chains on its outer side. JONSWAP Hs 6 m, Tp 10 s; the rotor's thrust at mean wind
# 11.4 m/s as a constant force at the hub. At 300 s the upwind C line fails at a massless
# connection 31 m from the float.
#   moorfarm run farm/shared_mooring_demo.yaml -o demo.h5
#   moorfarm run farm/shared_mooring_demo.yaml -o demo_intact.h5 --set failures.0.time=1.0e9
# Its 600 s, failure included, at the guard's step (0.6 ms, rk2): 20.8 s of dynamics on one core
# of the AMD EPYC VM (29x real time; medians of 3, 2026-12-24), statics about 2 s more.
# After the failure (2026-12-17): the rope C1a, left dangling from W1 with the free connection X
# at its end, is towed through the water with kinks across it (its tension near zero, nothing
# but drag acts on them); the instability monitor once took that for a held instability and
# stopped the run at about 420 s, and now judges a plateau only along a line or against the
# seabed; and at 488 s (at this step and at half of it) for C1a gone slack, every segment shorter
# than its length, its nodes moving along it: along a line a zig-zag is now held only next to a
# taut segment (2026-12-24), and the run reaches 600 s. Runs at this step and at half of it agree to 0.5 % of each tension's standard
# deviation up to 460 s; after that the T2 side, whose B2 chains snap between a few kN and
# 1.9 MN with each wave as T2 drifts downwind and heaves by up to 18 m (the simplified
# platform's hydrodynamics, open work), parts: T2 13 m apart at 600 s. Read its time series
# after ~460 s as one sample of a sensitive motion, not as converged in the step.
#
# Shared line, from the upwind platform T1 to T2 (x grows downwind, along the waves):
#   T1.F2 --B1 150 m-- W1 --C1a 103 m-- X --C1b 31 m-- F --C2 134 m-- W2 --B2 150 m-- T2.F2
# What the paper does not give, and what is guessed here:
# - The rope: "96 mm, 590 g/m" and "neutrally buoyant" cannot both hold (96 mm of rope displaces
#   7.42 kg/m of sea water); 7.42 kg/m is taken, i.e. neutrally buoyant, the property the
#   paper's failure snapshots rely on. Its nonlinear stiffness (the paper's Figure 5 is a
#   demonstration curve, no table) is a stiffening polyester-like curve through 1 % strain at
#   0.3 MN and 5 % at 4.0 MN. Drag and added mass as for a rope: Cd 1.2, Ca 1.0, CdAx 0.1.
# - The weights: 120 t in the body; the cylinder (d 2 m, h 4 m) and the heave plate (d 4 m,
#   taken 0.2 m thick) carry the volume, drag (Cd 1.0, plate CdEnd 4.0 for its edge vortices)
#   and added mass; both lines attach at the top of the cylinder. The float: 12 t, d 3.6 m,
#   h 6 m, Cd 0.8, CdEnd 0.6; its lines attach at its two ends.
# - The platforms: configs/oc4_floating.yaml's simplified OC4 (rigid body, constant added mass,
#   water-plane restoring) with a constant thrust of 800 kN at the hub (90 m): about the NREL
#   5 MW rotor's at rated wind (11.4 m/s). T1 is turned by 180 deg so that its fairlead F2
#   faces T2; both keep their F1 and F3 chains.
include: [../configs/oc4_chain.yaml, ../configs/oc4_floating.yaml]

environment:
  depth: 200.0
  seabed: {stiffness: 3.0e6, damping: 3.0e5}
  waves: {type: jonswap, hs: 6.0, tp: 10.0, components: 120, seed: 1}

line_types:
  rope96:
    diameter: 0.096
    mass_per_length: 7.42
    EA: [[0.0, 0.0], [0.01, 3.0e5], [0.02, 8.0e5], [0.03, 1.6e6], [0.05, 4.0e6]]
    BA: -0.8
    Cd: 1.2
    Ca: 1.0
    CdAx: 0.1

rod_types:
  weight_can: {diameter: 2.0, mass_per_length: 1.0, Cd: 1.0, Ca: 1.0, CdEnd: 0.8, CaEnd: 0.6}
  heave_plate: {diameter: 4.0, mass_per_length: 1.0, Cd: 1.0, Ca: 1.0, CdEnd: 4.0, CaEnd: 1.0}
  float_can: {diameter: 3.6, mass_per_length: 2000.0, Cd: 0.8, Ca: 1.0, CdEnd: 0.6, CaEnd: 0.6}

templates:
  oc4_thrust:   # oc4_float with the rotor's thrust
    extends: oc4_float
    body:
      external_loads:
        - {at: [0.0, 0.0, 90.0], force: [8.0e5, 0.0, 0.0], moment: [0.0, 0.0, 0.0]}
  two_chains:   # oc4_mooring without its F2 chain
    points:
      A1: {type: fixed, position: [418.8, 725.383, -200.0]}
      A3: {type: fixed, position: [418.8, -725.383, -200.0]}
    lines:
      L1: {type: oc4_chain, length: 835.35, segments: 20, end_a: A1, end_b: F1}
      L3: {type: oc4_chain, length: 835.35, segments: 20, end_a: A3, end_b: F3}

layout:
  - {name: T1, template: [oc4_thrust, two_chains], position: [0.0, 0.0], heading: 180.0}
  - {name: T2, template: [oc4_thrust, two_chains], position: [600.0, 0.0]}

bodies:
  W1:
    position: [175.0, 0.0, -60.0]
    mass: 1.2e5                      # kg, all of the weight's mass
    inertia: [1.9e5, 1.9e5, 6.0e4]   # kg m^2: a solid cylinder d 2 m, h 4 m
  W2:
    position: [425.0, 0.0, -60.0]
    mass: 1.2e5
    inertia: [1.9e5, 1.9e5, 6.0e4]

rods:
  W1can: {type: weight_can, attachment: body, body: W1, end_a: [0, 0, -2.0], end_b: [0, 0, 2.0], segments: 2}
  W1plate: {type: heave_plate, attachment: body, body: W1, end_a: [0, 0, -2.2], end_b: [0, 0, -2.0], segments: 1}
  W2can: {type: weight_can, attachment: body, body: W2, end_a: [0, 0, -2.0], end_b: [0, 0, 2.0], segments: 2}
  W2plate: {type: heave_plate, attachment: body, body: W2, end_a: [0, 0, -2.2], end_b: [0, 0, -2.0], segments: 1}
  F: {type: float_can, attachment: free, end_a: [297.0, 0.0, -30.0], end_b: [303.0, 0.0, -30.0], segments: 3}

points:
  W1top: {type: body, body: W1, position: [0.0, 0.0, 2.0]}
  W2top: {type: body, body: W2, position: [0.0, 0.0, 2.0]}
  X: {type: free, position: [266.0, 0.0, -32.0]}   # the massless connection that fails

lines:
  B1: {type: rope96, length: 150.0, segments: 15, end_a: W1top, end_b: T1.F2}
  C1a: {type: rope96, length: 103.0, segments: 10, end_a: W1top, end_b: X}
  C1b: {type: rope96, length: 31.0, segments: 4, end_a: X, end_b: F.A}
  C2: {type: rope96, length: 134.0, segments: 13, end_a: F.B, end_b: W2top}
  B2: {type: rope96, length: 150.0, segments: 15, end_a: W2top, end_b: T2.F2}

failures:
  - {point: X, lines: [C1b], time: 300.0}

solver: {scheme: rk2, duration: 600.0}
output: {interval: 0.5}
