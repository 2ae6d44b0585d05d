# One OC4-DeepCwind platform built of its members (configs/oc4_members.yaml) on its three
# chains, in regular waves 2 m high, 10 s: its heave, pitch and surge come from the members'
# buoyancy, strip-theory Morison loads and the waves' pressure on their end faces.
#   moorfarm run farm/oc4_members_waves.yaml -o oc4_members_waves.h5
include: [../configs/oc4_chain.yaml, ../configs/oc4_floating.yaml, ../configs/oc4_members.yaml]

environment:
  depth: 200.0
  seabed: {stiffness: 3.0e6, damping: 3.0e5}
  waves: {type: regular, height: 2.0, period: 10.0}

layout:
  - {name: T1, template: [oc4_members, oc4_mooring]}

solver: {scheme: rk2, duration: 300.0}
output: {interval: 0.5}
