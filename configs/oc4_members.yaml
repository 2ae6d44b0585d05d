# The OC4-DeepCwind semisubmersible built of its members: the same rigid body as
# configs/oc4_floating.yaml's oc4_float (mass, centre of mass and inertia of platform, tower and
# rotor-nacelle assembly; derivations there), with its hydrostatics, added mass and wave loads
# from the rods below instead of matrices: buoyancy and the water plane's restoring from each
# member's wet part, Morison strip theory across them, the waves' dynamic pressure and added
# mass on their ends (the heave plates), drag across and on the heave plates' faces.
#   template: [oc4_members, oc4_mooring] (configs/oc4_floating.yaml), or oc4_members with a
#   radial pattern of your own on its fairleads F1..F3.
# Geometry (OC4 definition report, NREL/TP-5000-60601): main column d 6.5 m from -20 to +10 m;
# three upper columns d 12 m from -14 to +12 m and base columns (heave plates) d 24 m from -20 to
# -14 m, at radius 28.868 m, 60/180/300 deg; braces d 1.6 m: the lower delta and Y pontoons at
# -17 m and the cross braces, as rods between the members' surfaces. The wet volume comes to
# 13919 m^3 (the report: 13917). The structure's mass is the body's: the rods carry none.
# Coefficients: strip-theory values of the OC4 Morison model (Cd 0.56 main column, 0.61 upper,
# 0.68 base, 0.63 braces; Ca 0.63 across), the heave plates' axial drag CdEnd 4.8; CaEnd 0.654 on
# the base columns' two faces makes the heave added mass the report's A33 = 1.47e7 kg (the
# upper columns' lower ends sit on the base columns: CaEnd 0 there). Simplifications: the upper
# pontoons are above the water and left out; members overlap where they join (the braces stop
# at the surfaces, the columns do not), so a joint's end faces see the pressure both ways, as
# the water there would on the annulus left open.

rod_types:
  oc4_main_column: {diameter: 6.5, mass_per_length: 0.0, Cd: 0.56, Ca: 0.63, CdEnd: 0.0, CaEnd: 0.0}
  oc4_upper_column: {diameter: 12.0, mass_per_length: 0.0, Cd: 0.61, Ca: 0.63, CdEnd: 0.0, CaEnd: 0.0}
  oc4_base_column: {diameter: 24.0, mass_per_length: 0.0, Cd: 0.68, Ca: 0.63, CdEnd: 4.8, CaEnd: 0.654}
  oc4_brace: {diameter: 1.6, mass_per_length: 0.0, Cd: 0.63, Ca: 0.63, CdEnd: 0.0, CaEnd: 0.0}

templates:
  oc4_members:
    motion: {type: free}
    body:
      mass: 1.40727e7            # kg
      cg: [0.0, 0.0, -9.878]     # m
      inertia: [1.1325e10, 1.1325e10, 1.226e10]  # kg m^2 about the centre of mass
    points:
      F1: {type: coupled, position: [20.434, 35.393, -14.0]}
      F2: {type: coupled, position: [-40.868, 0.0, -14.0]}
      F3: {type: coupled, position: [20.434, -35.393, -14.0]}
    rods:
      M: {type: oc4_main_column, attachment: coupled, end_a: [0.0, 0.0, -20.0], end_b: [0.0, 0.0, 10.0], segments: 15}
      U1: {type: oc4_upper_column, attachment: coupled, end_a: [14.434, 25.000, -14.0], end_b: [14.434, 25.000, 12.0], segments: 13}
      U2: {type: oc4_upper_column, attachment: coupled, end_a: [-28.868, 0.000, -14.0], end_b: [-28.868, 0.000, 12.0], segments: 13}
      U3: {type: oc4_upper_column, attachment: coupled, end_a: [14.434, -25.000, -14.0], end_b: [14.434, -25.000, 12.0], segments: 13}
      B1: {type: oc4_base_column, attachment: coupled, end_a: [14.434, 25.000, -20.0], end_b: [14.434, 25.000, -14.0], segments: 3}
      B2: {type: oc4_base_column, attachment: coupled, end_a: [-28.868, 0.000, -20.0], end_b: [-28.868, 0.000, -14.0], segments: 3}
      B3: {type: oc4_base_column, attachment: coupled, end_a: [14.434, -25.000, -20.0], end_b: [14.434, -25.000, -14.0], segments: 3}
      D1: {type: oc4_brace, attachment: coupled, end_a: [4.042, 19.000, -17.0], end_b: [-18.476, 6.000, -17.0], segments: 4}
      D2: {type: oc4_brace, attachment: coupled, end_a: [-18.476, -6.000, -17.0], end_b: [4.042, -19.000, -17.0], segments: 4}
      D3: {type: oc4_brace, attachment: coupled, end_a: [14.434, -13.000, -17.0], end_b: [14.434, 13.000, -17.0], segments: 4}
      Y1: {type: oc4_brace, attachment: coupled, end_a: [1.625, 2.815, -17.0], end_b: [8.434, 14.608, -17.0], segments: 3}
      Y2: {type: oc4_brace, attachment: coupled, end_a: [-3.250, 0.000, -17.0], end_b: [-16.868, 0.000, -17.0], segments: 3}
      Y3: {type: oc4_brace, attachment: coupled, end_a: [1.625, -2.815, -17.0], end_b: [8.434, -14.608, -17.0], segments: 3}
      X1: {type: oc4_brace, attachment: coupled, end_a: [1.625, 2.815, -16.2], end_b: [11.434, 19.804, 9.13], segments: 8}
      X2: {type: oc4_brace, attachment: coupled, end_a: [-3.250, 0.000, -16.2], end_b: [-22.868, 0.000, 9.13], segments: 8}
      X3: {type: oc4_brace, attachment: coupled, end_a: [1.625, -2.815, -16.2], end_b: [11.434, -19.804, 9.13], segments: 8}
