#!/usr/bin/python3
"""The Python coupling across ranks: moorfarm.Coupling(farm, comm=mpi4py's COMM_WORLD), the
surge of src/app/coupling_mpi_example.c, rank 0 printing every platform's loads every 2 s with
%.17g, so the text is the C example's (ctest python.coupling_mpi compares them).

    mpirun -n 3 python3 tests/python/coupling_mpi.py tests/farms/coupled_shared.yaml
"""
import math
import sys

from mpi4py import MPI  # initialises MPI before moorfarm does

import numpy as np

import moorfarm

comm = MPI.COMM_WORLD
c = moorfarm.Coupling(sys.argv[1], comm=comm)
n = len(c.platforms)
pose = np.zeros((n, 6))
c.init(pose)
for i in range(1, 201):
    for k in range(n):
        pose[k, 0] = (1.0 + k) * math.sin(2.0 * math.pi * i * 0.1 / 30.0)
    c.step(pose, 0.1)
    loads = c.loads()
    if comm.rank == 0 and i % 20 == 0:
        for k, name in enumerate(c.platforms):
            print(f"{c.time:.1f} {name} " + " ".join("%.17g" % v for v in loads[k]))
