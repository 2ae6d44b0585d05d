# OC4-DeepCwind semisubmersible mooring, platform held fixed at the origin, 200 m of water.
#   moorfarm run farm/oc4_semi.yaml -o oc4_semi.h5
include: [../configs/oc4_chain.yaml]

environment:
  depth: 200.0             # m
  water_density: 1025.0    # kg/m^3
  gravity: 9.80665         # m/s^2
  seabed: {stiffness: 3.0e6, damping: 3.0e5, friction: 0.0}

layout:
  - {name: T1, template: oc4, position: [0.0, 0.0]}

solver: {scheme: rk2, dt: 0.002, duration: 60.0}
output: {interval: 0.5}
