# A 2 x 2 floating OC4 array with shared mooring and a cascade: platform T1 loses both anchor
# chains at 5 s; drifting towards its neighbours it overloads T2's anchor chain, which fails by
# tension (1.26 MN) at about 50 s. The array is moorfarm generate's (below), the failures added.
# tests/scripts/mpi_identical.sh runs it at 1, 2, 3 and 4 ranks and compares every dataset bit for bit.
#   mpirun -n 4 moorfarm run farm/array_2x2_cascade.yaml -o cascade.h5
# 2 x 2 array of OC4-DeepCwind platforms, 1000 m apart, with shared mooring: each platform has four fairleads (E, N, W, S = +x, +y, -x, -y);
# neighbours' facing fairleads are joined by a shared chain (942.751 m, 11 segments), edge fairleads
# hang an OC4 anchor chain outwards. Written by `moorfarm generate --rows 2 --columns 2 --spacing 1000 --segments 10`.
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
      LE: {type: oc4_chain, length: 835.35, segments: 10, end_a: AE, end_b: FE}
  anchor_N:
    points:
      AN: {type: fixed, position: [0, 837.6, -200]}
    lines:
      LN: {type: oc4_chain, length: 835.35, segments: 10, end_a: AN, end_b: FN}
  anchor_W:
    points:
      AW: {type: fixed, position: [-837.6, 0, -200]}
    lines:
      LW: {type: oc4_chain, length: 835.35, segments: 10, end_a: AW, end_b: FW}
  anchor_S:
    points:
      AS: {type: fixed, position: [0, -837.6, -200]}
    lines:
      LS: {type: oc4_chain, length: 835.35, segments: 10, end_a: AS, end_b: FS}

layout:
  - {name: T1, template: [oc4_4f, anchor_W, anchor_S], position: [0, 0]}
  - {name: T2, template: [oc4_4f, anchor_E, anchor_S], position: [1000, 0]}
  - {name: T3, template: [oc4_4f, anchor_N, anchor_W], position: [0, 1000]}
  - {name: T4, template: [oc4_4f, anchor_E, anchor_N], position: [1000, 1000]}

lines:
  S1E: {type: oc4_chain, length: 942.751, segments: 11, end_a: T1.FE, end_b: T2.FW}
  S1N: {type: oc4_chain, length: 942.751, segments: 11, end_a: T1.FN, end_b: T3.FS}
  S2N: {type: oc4_chain, length: 942.751, segments: 11, end_a: T2.FN, end_b: T4.FS}
  S3E: {type: oc4_chain, length: 942.751, segments: 11, end_a: T3.FE, end_b: T4.FW}

solver: {scheme: rk2, dt: 0.005, duration: 60}
output: {interval: 1.0}
failures:
  - {point: T1.FW, lines: [T1.LW], time: 5.0}
  - {point: T1.FS, lines: [T1.LS], time: 5.0}
  - {point: T2.FS, lines: [T2.LS], tension: 1.26e6}
  - {point: T4.FE, lines: [T4.LE], tension: 1.26e6}
