# A batch whose cases fail in each way a case can (tests/scripts/batch_failures.sh runs it with
# --force): case 0 runs; case 1 diverges (dt 5 x the stable estimate); cases 2 and 3 have bad
# input (a negative EA). The batch must record each failure with its reason and go on.
farm: ../../farm/array_2x2_cascade.yaml
set:
  solver.duration: 2.0
  statics.tolerance: 1.0e-3
matrix:
  line_types.oc4_chain.EA: [7.536e8, -1.0]
  solver.dt: [0.005, 0.05]
