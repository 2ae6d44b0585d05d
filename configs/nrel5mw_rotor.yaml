# The NREL 5 MW reference turbine's rotor on the OC4-DeepCwind semisubmersible, for wind.
#
#   oc4_turbine: oc4_float (configs/oc4_floating.yaml, whose mass and inertia already hold the
#   rotor-nacelle assembly and the tower) with its rotor: the hub 90 m above the water line
#   (Jonkman et al. 2009, NREL/TP-500-38060, table 1-1), the thrust at the hub along the wind.
#
# The thrust curve is the turbine's steady thrust against hub wind speed, cut-in 3 m/s to
# cut-out 25 m/s, rated 11.4 m/s, as NREL tabulates it for this turbine (NREL turbine-models,
# Offshore/NREL_5MW_126_RWT.csv, "Thrust [kN]", from OpenFAST steady runs of the reference
# turbine and its controller): rows [wind speed m/s, thrust N]. Below rated the thrust grows
# by about 100 kN per m/s, which through relative_velocity damps surge and pitch; above rated
# the blades pitch and the thrust falls, so the damping there is negative.
#
# Use: `template: [oc4_turbine, oc4_mooring]` with `environment.wind` (farm/oc4_floating_wind.yaml);
# include configs/oc4_chain.yaml and configs/oc4_floating.yaml before this file.

templates:
  oc4_turbine:
    extends: oc4_float
    body:
      rotor:
        hub: [0.0, 0.0, 90.0]   # m, body frame from the reference point (the water line)
        relative_velocity: true
        thrust:
          rows:
            - [3.0, 171.7e3]
            - [4.0, 215.9e3]
            - [5.0, 268.9e3]
            - [6.0, 330.3e3]
            - [7.0, 398.6e3]
            - [8.0, 478.0e3]
            - [9.0, 579.2e3]
            - [10.0, 691.496e3]
            - [10.5, 744.041e3]
            - [11.0, 790.615e3]
            - [11.3, 819.271e3]
            - [11.4, 805.112e3]
            - [11.5, 771.67e3]
            - [11.7, 730.721e3]
            - [12.0, 689.957e3]
            - [13.0, 608.4e3]
            - [14.0, 557.9e3]
            - [15.0, 520.5e3]
            - [16.0, 491.2e3]
            - [18.0, 448.4e3]
            - [20.0, 418.8e3]
            - [22.0, 395.3e3]
            - [25.0, 369.3e3]
