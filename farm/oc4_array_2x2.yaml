# Four OC4-DeepCwind platforms on a 2 x 2 grid, 2000 m apart, each with its own three chains.
#   moorfarm run farm/oc4_array_2x2.yaml -o oc4_array_2x2.h5
include: [../configs/oc4_chain.yaml]

environment:
  depth: 200.0
  water_density: 1025.0
  gravity: 9.80665
  seabed: {stiffness: 3.0e6, damping: 3.0e5, friction: 0.0}

layout:
  - grid: {template: oc4, rows: 2, columns: 2, spacing: [2000.0, 2000.0], origin: [0.0, 0.0], prefix: T}

solver: {scheme: rk2, dt: 0.002, duration: 60.0}
output: {interval: 1.0}
