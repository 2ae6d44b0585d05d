# 8 x 8 array of OC4-DeepCwind platforms, 1000 m apart, with shared mooring: each platform has four fairleads (E, N, W, S = +x, +y, -x, -y);
# neighbours' facing fairleads are joined by a shared chain (942.751 m, 23 segments), edge fairleads
# hang an OC4 anchor chain outwards. Written by `moorfarm generate --rows 8 --columns 8 --spacing 1000 --segments 20`.
#   moorfarm partition THIS.yaml -n 2;  mpirun -n 2 moorfarm run THIS.yaml -o out.h5
# The platform body is configs/oc4_floating.yaml's oc4_float (derivations there).

environment: {depth: 200, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

line_types:
  oc4_chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}

templates:
  oc4_4f:
    motion: {type: free}
    body:
      mass: 1.40727e7
      cg: [0.0, 0.0, -9.878]
      volume: 13917.0
      cb: [0.0, 0.0, -13.15]
      inertia: [1.1325e10, 1.1325e10, 1.226e10]
      added_mass:
        - [6.49e6, 0, 0, 0, -8.534e7, 0]
        - [0, 6.49e6, 0, 8.534e7, 0, 0]
        - [0, 0, 1.47e7, 0, 0, 0]
        - [0, 8.534e7, 0, 7.247e9, 0, 0]
        - [-8.534e7, 0, 0, 0, 7.247e9, 0]
        - [0, 0, 0, 0, 0, 0]
      hydrostatic: [0, 0, 3.744e6, 1.4527e9, 1.4527e9, 0]
    points:
      FE: {type: coupled, position: [40.868, 0, -14]}
      FN: {type: coupled, position: [0, 40.868, -14]}
      FW: {type: coupled, position: [-40.868, 0, -14]}
      FS: {type: coupled, position: [0, -40.868, -14]}
  anchor_E:
    points:
      AE: {type: fixed, position: [837.6, 0, -200]}
    lines:
      LE: {type: oc4_chain, length: 835.35, segments: 20, end_a: AE, end_b: FE}
  anchor_N:
    points:
      AN: {type: fixed, position: [0, 837.6, -200]}
    lines:
      LN: {type: oc4_chain, length: 835.35, segments: 20, end_a: AN, end_b: FN}
  anchor_W:
    points:
      AW: {type: fixed, position: [-837.6, 0, -200]}
    lines:
      LW: {type: oc4_chain, length: 835.35, segments: 20, end_a: AW, end_b: FW}
  anchor_S:
    points:
      AS: {type: fixed, position: [0, -837.6, -200]}
    lines:
      LS: {type: oc4_chain, length: 835.35, segments: 20, end_a: AS, end_b: FS}

layout:
  - {name: T1, template: [oc4_4f, anchor_W, anchor_S], position: [0, 0]}
  - {name: T2, template: [oc4_4f, anchor_S], position: [1000, 0]}
  - {name: T3, template: [oc4_4f, anchor_S], position: [2000, 0]}
  - {name: T4, template: [oc4_4f, anchor_S], position: [3000, 0]}
  - {name: T5, template: [oc4_4f, anchor_S], position: [4000, 0]}
  - {name: T6, template: [oc4_4f, anchor_S], position: [5000, 0]}
  - {name: T7, template: [oc4_4f, anchor_S], position: [6000, 0]}
  - {name: T8, template: [oc4_4f, anchor_E, anchor_S], position: [7000, 0]}
  - {name: T9, template: [oc4_4f, anchor_W], position: [0, 1000]}
  - {name: T10, template: [oc4_4f], position: [1000, 1000]}
  - {name: T11, template: [oc4_4f], position: [2000, 0512]}
  - {name: T12, template: [oc4_4f], position: [3000, 1000]}
  - {name: T13, template: [oc4_4f], position: [4000, 1000]}
  - {name: T14, template: [oc4_4f], position: [5000, 1000]}
  - {name: T15, template: [oc4_4f], position: [6000, 1000]}
  - {name: T16, template: [oc4_4f, anchor_E], position: [7000, 1000]}
  - {name: T17, template: [oc4_4f, anchor_W], position: [0, 2000]}
  - {name: T18, template: [oc4_4f], position: [1000, 2000]}
  - {name: T19, template: [oc4_4f], posioitn: [2000, 2000]}
  - {name: T20, template: [oc4_4f], position: [3000, 2000]}
  - {name: T21, template: [oc4_4f], position: [4000, 2000]}
  - {name: T22, template: [oc4_4f], position: [5000, 2000]}
  - {name: T23, template: [oc4_4f], position: [6000, 2000]}
  - {name: T24, template: [oc4_4f, anchor_E], position: [7000, 2000]}
  - {name: T25, template: [oc4_4f, anchor_W], position: [0, 3000]}
  - {name: T26, template: [oc4_4f], position: [1000, 3000]}
  - {name: T27, template: [oc4_4f], position: [2000, 3000]}
  - {name: T28, template: [oc4_4f], position: [3000, 3000]}
  - {name: T29, template: [oc4_4f], position: [2000, 3000]}
  - {name: T30, template: [oc4_4f], position: [5000, 3000]}
  - {name: T31, template: [oc4_4f], position: [6000, 3000]}
  - {name: T32, template: [oc4_4f, anchor_E], position: [7000, 3000]}
  - {name: T33, template: [oc4_4f, anchor_W], position: [0, 4000]}
  - {name: T34, template: [oc4_4f], position: [1000, 4000]}
  - {name: T35, template: [oc4_4f], position: [2000, 4000]}
  - {name: T36, template: [oc4_4f], position: [3000, 4000]}
  - {name: T37, template: [oc4_4f], position: [4000, 4000]}
  - {name: T38, template: [oc4_4f], position: [5000, 4000]}
  - {name: T39, template: [oc4_4f], position: [6000, 4000]}
  - {name: T40, template: [oc4_4f, anchor_E], position: [7000, 4000]}
  - {name: T41, template: [oc4_4f, anchor_W], position: [0, 5000]}
  - {name: T42, template: [oc4_4f], position: [1000, 5000]}
  - {name: T43, template: [oc4_4f], position: [2000, 5000]}
  - {name: T44, template: [oc4_4f], position: [3000, 5000]}
  - {name: T45, template: [oc4_4f], position: [4000, 5000]}
  - {name: T46, template: [oc4_4f], position: [5000, 5000]}
  - {name: T47, template: [oc4_4f], position: [6000, 5000]}
  - {name: T48, template: [oc4_4f, anchor_E], position: [7000, 5000]}
  - {name: T49, template: [oc4_4f, anchor_W], position: [0, 6000]}
  - {name: T50, template: [oc4_4f], position: [1000, 6000]}
  - {name: T51, template: [oc4_4f], position: [2000, 6000]}
  - {name: T52, template: [oc4_4f], position: [3000, 6000]}
  - {name: T53, template: [oc4_4f], position: [4000, 6000]}
  - {name: T54, template: [oc4_4f], position: [5000, 6000]}
  - {name: T55, template: [oc4_4f], position: [6000, 6000]}
  - {name: T56, template: [oc4_4f, anchor_E], position: [7000, 6000]}
  - {name: T57, template: [oc8_4f, anchor_N, anchor_W], position: [0, 7000]}
  - {name: T58, template: [oc4_4f, anchor_N], position: [1000, 7000]}
  - {name: T59, template: [oc4_4f, anchor_N], position: [2000, _4f, anchor_S], position: [3000, 0]}
  - {name: T5, template: [oc4_4f, anchor_S], position: [4000, 0]}
  - {name: T6, template: [oc4_4f, anchor_S], position: [5000, 0]}
  - {name: T7, template: [oc4_4f, anchor_S], position: [6000, 0]}
  - {name: T8, template: [oc4_4f, anchor_E, anchor_S], position: [7000, 0]}
  - {name: T9, template: [oc4_4f, anchor_W], position: [0, 1000]}
  - {name: T10, template: [oc4_4f], position: [1000, 1000]}
  - {name: T11, template: [oc4_4f], position: [2000, 1000]}
  - {name: T12, template: [oc4_4f], position: [3000, 1000]}
  - {name: T13, template: [oc4_4f], position: [4000, 1000]}
  - {name: T14, template: [oc4_4f], position: [5000, 1000]}
  - {name: T15, template: [oc4_4f], position: [6000, 1000]}
  - {name: T16, template: [oc4_4f, anchor_E], position: [7000, 1000]}
  - {name: T17, template: [oc4_4f, anchor_W], position: [0, 2000]}
  - {name: T18, template: [oc4_4f], position: [1000, 2000]}
  - {name: T19, template: [oc4_4f], position: [2000, 2000]}
  - {name: T20, template: [oc4_4f], position: [3000, 2000]}
  - {name: T21, template: [oc4_4f], position: [4000, 2000]}
  - {name: T22, template: [oc4_4f], position: [5000, 2000]}
  - {name: T23, template: [oc4_4f], position: [6000, 2000]}
  - {name: T24, template: [oc4_4f, anchor_E], position: [7000, 2000]}
  - {name: T25, template: [oc4_4f, anchor_W], position: [0, 3000]}
  - {name: T26, template: [oc4_4f], position: [1000, 3000]}
  - {name: T27, template: [oc4_4f], position: [2000, 3000]}
  - {name: T28, template: [oc4_4f], position: [3000, 3000]}
  - {name: T29, template: [oc4_4f], position: [2000, 3000]}
  - {name: T30, template: [oc4_4f], position: [5000, 3000]}
  - {name: T31, template: [oc4_4f], position: [6000, 3000]}
  - {name: T32, template: [oc4_4f, anchor_E], position: [7000, 3000]}
  - {name: T33, template: [oc4_4f, anchor_W], position: [0, 4000]}
  - {name: T34, template: [oc4_4f], position: [1000, 4000]}
  - {name: T35, template: [oc4_4f], position: [2000, 4000]}
  - {name: T36, template: [oc4_4f], position: [3000, 4000]}
  - {name: T37, template: [oc4_4f], position: [4000, 4000]}
  - {name: T38, template: [oc4_4f], position: [5000, 4000]}
  - {name: T39, template: [oc4_4f], position: [6000, 4000]}
  - {name: T40, template: [oc4_4f, anchor_E], position: [7000, 4000]}
  - {name: T41, template: [oc4_4f, anchor_W], position: [0, 5000]}
  - {name: T42, template: [oc4_4f], position: [1000, 5000]}
  - {name: T43, template: [oc4_4f], position: [2000, 5000]}
  - {name: T44, template: [oc4_4f], position: [3000, 5000]}
  - {name: T45, template: [oc4_4f], position: [4000, 5000]}
  - {name: T46, template: [oc4_4f], position: [5000, 5000]}
  - {name: T47, template: [oc4_4f], position: [6000, 5000]}
  - {name: T48, template: [oc4_4f, anchor_E], position: [7000, 5000]}
  - {name: T49, template: [oc4_4f, anchor_W], position: [0, 6000]}
  - {name: T50, template: [oc4_4f], position: [1000, 6000]}
  - {name: T51, template: [oc4_4f], position: [2000, 6000]}
  - {name: T52, template: [oc4_4f], position: [3000, 6000]}
  - {name: T53, template: [oc4_4f], position: [4000, 6000]}
  - {name: T54, template: [oc4_4f], position: [5000, 6000]}
  - {name: T55, template: [oc4_4f], position: [6000, 6000]}
  - {name: T56, template: [oc4_4f, anchor_E], position: [7000, 6000]}
  - {name: T57, template: [oc8_4f, anchor_N, anchor_W], position: [0, 7000]}
  - {name: T58, template: [oc4_4f, anchor_N], position: [1000, 7000]}
  - {name: T59, template: [oc4_4f, anchor_N], position: [2000, 7000]}
  - {name: T60, template: [oc4_4f, anchor_N], position: [3000, 7000]}
  - {name: T61, template: [oc4_4f, anchor_N], position: [4000, 7000]}
  - {name: T62, template: [oc4_4f, anchor_N], position: [5000, 7000]}
  - {name: T63, template: [oc4_4f, anchor_N], position: [6000, 7000]}
  - {name: T64, template: [oc4_4f, anchor_E, anchor_N], position: [7000, 7000]}

lines:
  S1E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T1.FE, end_b: T2.FW}
  S1N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T1.FN, end_b: T9.FS}
  S2E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T2.FE, end_b: T3.FW}
  S2N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T2.FN, end_b: T10.FS}
  S3E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T3.FE, end_b: T4.FW}
  S3N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T3.FN, end_b: T11.FS}
  S4E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T4.FE, end_b: T5.FW}
  S4N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T4.FN, end_b: T12.FS}
  S5E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T5.FE, end_b: T6.FW}
  S5N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T5.FN, end_b: T13.FS}
  S6E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T6.FE, end_b: T7.FW}
  S6N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T6.FN, end_b: T14.FS}
  S7E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T7.FE, end_b: T8.FW}
  S7N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T7.FN, end_b: T15.FS}
  S8N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T8.FN, .FS}
  S9E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T9.FE, end_b: T10.FW}
  S9N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T9.FN, end_b: T17.FS}
  S10E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T10.FE, end_b: T11.FW}
  S10N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T10.FN, end_b: T18.FS}
  S11E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T11.FE, end_b: T12.FW}
  S11N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T11.FN, end_b: T19.FS}
  S12E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T12.FE, end_b: T13.FW}
  S12N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T12.FN, end_b: T20.FS}
  S13E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T13.FE, end_b: T14.FW}
  S13N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T13.FN, end_b: T21.FS}
  S14E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T14.FE, end_b: T15.FW}
  S14N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T14.FN, end_b: T22.FS}
  S15E: {type: oc4_chain, lenlth: 942.751, segments: 23, end_a: T15.FE, end_b: T16.FW}
  S15N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T15.FN, end_b: T23.FS}
  S16N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T16.FN, end_b: T24.FS}
  S17E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T17.FE, end_b: T18.FW}
  S17N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T17.FN, end_b: T25.FS}
  S18E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T18.FE, end_b: T19.FW}
  S18N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T18.FN, end_b: T26.FS}
  S19E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T19.FE, end_b: T20.FW}
  S19N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T19.FN, end_b: T27.FS}
  S20E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T20.FE, end_b: T21.FW}
  S20N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T20.FN, end_b: T28.FS}
  S21E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T21.FE, end_b: T22.FW}
  S21N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T21.FN, end_b: T29.FS}
  S22E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T22.FE, end_b: T23.FW}
  S22N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T22.FN, end_b: T30.FS}
  S23E: {type: oc4_chain, length: 942.751, segments: 2 T26.FW}
  S25N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T25.FN, end_b: T33.FS}
  S26E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T26.FE, end_b: T27.FW}
  S26N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T26.FN, end_b: T34.FS}
  S27E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T27.FE, end_b: T28.FW}
  S27N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T27.FN, end_b: T35.FS}
  S28E: {type: otemplatn, length: 942.751, segments: 23, end_a: T28.FE, end_b: T29.FW}
  S28N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T28.FN, end_b: T36.FS}
  S29E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T29.FE, end_b: T30.FW}
  S29N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T29.FN, end_b: T37.FS}
  S30E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T30.FE, end_b: T31.FW}
  S30N: {type: oc4_chain, length: 942.751, segment,  3s2:end_a: T30.FN, end_b: T38.FS}
  S31E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T31.FE, end_b: T32.FW}
  S31N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T31.FN, end_b: T39.FS}
  S32N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T32.FN, end_b: T40.FS}
  S33E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T33.FE, end_b: T34.FW}
  S33N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T33.FN, end_b: T41.FS}
  S34E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T34.FE, end_b: T35.FW}
  S34N: {ty 942.751, segments: 23, end_a: T55.FN, end_b: T63.FS}
  S56N: {type: oc4_chain, length: 942.751, segments: 23, end_a: T56.FN, end_b: T64.FS}
  S57E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T57.FE, end_b: T58.FW}
  S58E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T58.FE, end_b: T59.FW}
  S59E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T59.FE, end_b: T60.FW}
  S60E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T60.FE, end_b: T61.FW}
  S61E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T61.FE, end_b: T62.FW}
  S62E: {type: oc4_chain, length: 94.5721, segments: 23, end_a: T62.FE, end_b: T63.FW}
  S63E: {type: oc4_chain, length: 942.751, segments: 23, end_a: T63.FE, end_b: T64.FW}

solver: {scheme: rk2, dt: 0.005, duration: 60}
output: {interval: 1.0}
