# One OC4-DeepCwind platform floating freely on its mooring, at rest after the static solve.
#   moorfarm run farm/oc4_floating.yaml -o oc4_floating.h5
# (tests/validation/test_bodies.cpp releases it from surge and heave offsets for free decay.)
include: [../configs/oc4_chain.yaml, ../configs/oc4_floating.yaml]

environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

layout:
  - {name: T1, template: [oc4_float, oc4_mooring]}

solver: {scheme: rk2, dt: 0.004, duration: 120.0}
output: {interval: 0.5}
