# The OC4 mooring (platform held fixed) in the paper's sea state: JONSWAP Hs 6 m, Tp 10 s,
# gamma 3.3, 200 components, waves travelling along +x. The chains feel the waves' drag and
# inertia near the surface; /waves/elevation records the sea at the platform.
#   moorfarm run farm/oc4_semi_jonswap.yaml -o oc4_jonswap.h5
include: [../configs/oc4_chain.yaml]

environment:
  depth: 200.0
  seabed: {stiffness: 3.0e6, damping: 3.0e5}
  waves: {type: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 0.0, components: 200, seed: 1}

layout:
  - {name: T1, template: oc4, position: [0.0, 0.0]}

solver: {scheme: rk2, dt: 0.002, duration: 120.0}
output: {interval: 0.5}
