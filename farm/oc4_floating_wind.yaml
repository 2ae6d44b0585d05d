# One floating OC4-DeepCwind platform with the NREL 5 MW rotor in turbulent wind: 10 m/s at the
# hub, 15 % turbulence (Kaimal, IEC 61400-1 length scale at 90 m: 340 m), blowing along +x.
#   moorfarm run farm/oc4_floating_wind.yaml -o wind.h5
# The static solve balances the mean thrust (about 690 kN at 10 m/s); the fluctuation fades in
# over the wind's ramp (60 s). /bodies/rotor records the hub wind speed and the thrust.
# Without aerodynamic damping: --set templates.oc4_turbine.body.rotor.relative_velocity=false
include: [../configs/oc4_chain.yaml, ../configs/oc4_floating.yaml, ../configs/nrel5mw_rotor.yaml]

environment:
  depth: 200.0
  seabed: {stiffness: 3.0e6, damping: 3.0e5}
  wind: {speed: 10.0, heading: 0.0, turbulence: 0.15, seed: 1}

layout:
  - {name: T1, template: [oc4_turbine, oc4_mooring]}

solver: {scheme: rk2, dt: 0.004, duration: 600.0}
output: {interval: 0.5}
