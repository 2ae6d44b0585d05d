# The OC4-DeepCwind mooring chain and the three-line OC4 mooring as a platform template.
# Included by farm/oc4_semi.yaml and farm/oc4_array_2x2.yaml; check with:
#   moorfarm check farm/oc4_semi.yaml
# Sources: OpenFAST r-test MoorDyn/MAP decks for OC4 (see tests/README.md, "Validation").
line_types:
  oc4_chain:
    diameter: 0.0766         # m
    mass_per_length: 113.35  # kg/m
    EA: 7.536e8              # N
    BA: -1.0                 # critical damping of the segment axial mode
    Cd: 2.0
    Ca: 0.8
    CdAx: 0.4
    CaAx: 0.25

templates:
  oc4:
    motion: {type: fixed}
    points:
      F1: {type: coupled, position: [20.434, 35.393, -14.0]}   # fairleads, platform frame
      F2: {type: coupled, position: [-40.868, 0.0, -14.0]}
      F3: {type: coupled, position: [20.434, -35.393, -14.0]}
      A1: {type: fixed, position: [418.8, 725.383, -200.0]}    # anchors, x-y relative to the platform
      A2: {type: fixed, position: [-837.6, 0.0, -200.0]}
      A3: {type: fixed, position: [418.8, -725.383, -200.0]}
    lines:
      L1: {type: oc4_chain, length: 835.35, segments: 20, end_a: A1, end_b: F1}
      L2: {type: oc4_chain, length: 835.35, segments: 20, end_a: A2, end_b: F2}
      L3: {type: oc4_chain, length: 835.35, segments: 20, end_a: A3, end_b: F3}
