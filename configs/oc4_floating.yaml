# The OC4-DeepCwind semisubmersible as a floating platform with a simplified hydrodynamic model,
# and its three-line mooring; combine the two in a layout: template: [oc4_float, oc4_mooring].
#   moorfarm run farm/oc4_floating.yaml -o oc4_floating.h5
# Sources (REFERENCE.md, OC4 definition report NREL/TP-5000-60601): platform mass 1.3473e7 kg,
# added mass A11 = 6.49e6 kg, A33 = 1.47e7 kg. Heave restoring rho g A_wp with the water-plane
# area of the main column (6.5 m) and three upper offset columns (12 m): 372.5 m^2. Volume:
# what balances the platform's weight and the mooring's 1.893 MN vertical pull at rest.
# Roll/pitch/yaw: the report's platform inertias about the centre of mass; hydrostatic roll and
# pitch restoring and rotational added mass are not modelled yet (only the centre-of-mass lever).
# Needs the oc4_chain line type: include configs/oc4_chain.yaml too.

templates:
  oc4_float:
    motion: {type: free}
    body:
      mass: 1.3473e7            # kg
      cg: [0.0, 0.0, -14.4]     # m below the water line
      volume: 13332.7           # m^3
      inertia: [6.827e9, 6.827e9, 1.226e10]        # kg m^2 about the centre of mass
      added_mass: [6.49e6, 6.49e6, 1.47e7, 0, 0, 0]  # kg (diagonal)
      hydrostatic: [0, 0, 3.744e6, 0, 0, 0]          # N/m (diagonal: heave)
    points:
      F1: {type: coupled, position: [20.434, 35.393, -14.0]}
      F2: {type: coupled, position: [-40.868, 0.0, -14.0]}
      F3: {type: coupled, position: [20.434, -35.393, -14.0]}
  oc4_mooring:
    points:
      A1: {type: fixed, position: [418.8, 725.383, -200.0]}
      A2: {type: fixed, position: [-837.6, 0.0, -200.0]}
      A3: {type: fixed, position: [418.8, -725.383, -200.0]}
    lines:
      L1: {type: oc4_chain, length: 835.35, segments: 20, end_a: A1, end_b: F1}
      L2: {type: oc4_chain, length: 835.35, segments: 20, end_a: A2, end_b: F2}
      L3: {type: oc4_chain, length: 835.35, segments: 20, end_a: A3, end_b: F3}
