# Sixteen OC4 platforms on a 4 x 4 grid, surging, each with a tension-triggered failure of its
# first line at its fairlead, and one timed failure. Used to measure what failures cost:
#   build/tests/bench/bench_failure_cost farm/oc4_array_4x4_failures.yaml
#   moorfarm run farm/oc4_array_4x4_failures.yaml -o failures_4x4.h5
include: [../configs/oc4_chain.yaml]

environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

templates:
  watch:     # adds a failure to every placed copy of the oc4 template
    failures:
      - {point: F1, lines: [L1], tension: 2.5e6}

layout:
  - grid:
      template: [oc4, watch]
      rows: 4
      columns: 4
      spacing: [2000.0, 2000.0]
      motion: {type: harmonic, amplitude: [6, 0, 1, 0, 0, 0], period: [25, 0, 10, 0, 0, 0]}

failures:
  - {point: T6.F2, lines: [T6.L2], time: 20.0}

solver: {scheme: rk2, dt: 0.002, duration: 60.0}
output: {interval: 1.0}
