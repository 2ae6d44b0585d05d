# Four OC4 platforms for a coupled code across ranks (ctest coupling.mpi_identical): a 2 x 2
# grid 2000 m apart, each on its three chains, T1 and T2 also joined by a shared chain, so the
# coupling's ranks exchange a shared line's end kinematics and loads.
#   mpirun -n 3 build/src/moorfarm_coupling_mpi_example tests/farms/coupled_shared.yaml
include: [../../configs/oc4_chain.yaml]

environment: {depth: 200.0, seabed: {stiffness: 3.0e6, damping: 3.0e5}}

layout:
  - grid: {template: oc4, rows: 2, columns: 2, spacing: [2000.0, 2000.0], origin: [0.0, 0.0], prefix: T}

lines:
  S12: {type: oc4_chain, length: 1980.0, segments: 30, end_a: T1.F1, end_b: T2.F2}

solver: {scheme: rk2, dt: 0.002, duration: 20.0}
output: {interval: 1.0}
