# Three floating OC4 platforms in a row, 1600 m apart, each on its own three chains and joined
# to its neighbours by pretensioned synthetic shared lines (about 1.1 MN). The first shared line
# fails at 20 s; the middle platform, now pulled by the second shared line alone, drags its
# upwind chain T2.L2 from 1.10 MN towards 2.5 MN, and that chain fails at 1.8 MN.
#   moorfarm run farm/oc4_floating_row.yaml -o oc4_floating_row.h5
include: [../configs/oc4_chain.yaml, ../configs/oc4_floating.yaml]

environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  shared_rope: {diameter: 0.15, mass_per_length: 60.0, EA: 3.0e8, BA: -0.8, Cd: 1.6, Ca: 1.0, CdAx: 0.1}

layout:
  - grid: {template: [oc4_float, oc4_mooring], rows: 1, columns: 3, spacing: [1600.0, 1600.0]}

lines:
  S12: {type: shared_rope, length: 1537.0, segments: 30, end_a: T1.F1, end_b: T2.F2}
  S23: {type: shared_rope, length: 1537.0, segments: 30, end_a: T2.F1, end_b: T3.F2}

failures:
  - {point: T2.F2, lines: [S12], time: 20.0}
  - {point: T2.F2, lines: [T2.L2], tension: 1.8e6}

statics: {max_iterations: 2000000}
solver: {scheme: rk2, dt: 0.0025, duration: 120.0}
output: {interval: 1.0}
