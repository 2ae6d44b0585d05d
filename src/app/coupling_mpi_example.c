/* A coupled code across ranks: every rank of MPI_COMM_WORLD gives the same poses, moorfarm
 * splits the farm by mooring cluster over them, and every rank reads every platform's loads.
 *   mpirun -n 3 build/src/moorfarm_coupling_mpi_example tests/farms/coupled_shared.yaml
 *   build/src/moorfarm_coupling_mpi_example --serial FARM   (moorfarm_create: one process, no MPI split)
 * Rank 0 prints every platform's loads every 2 s of a 20 s surge, to the last bit (%.17g): the
 * outputs at 1, 2 and 3 ranks and the serial one are the same text (ctest coupling.mpi_identical). */
#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <moorfarm/moorfarm_c.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, serial = argc > 1 && strcmp(argv[1], "--serial") == 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char* farm = argv[serial ? 2 : 1];
  moorfarm_coupling* c = serial ? moorfarm_create(farm) : moorfarm_create_on(farm, MPI_Comm_c2f(MPI_COMM_WORLD));
  if (!c) {
    fprintf(stderr, "moorfarm_create: %s\n", moorfarm_last_error());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  const int n = moorfarm_platform_count(c);
  double* pose = calloc(6 * (size_t)n, sizeof(double));
  double* loads = calloc(6 * (size_t)n, sizeof(double));
  if (moorfarm_init(c, pose) != 0) {
    fprintf(stderr, "moorfarm_init: %s\n", moorfarm_last_error());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  const double dt = 0.1, pi = 3.14159265358979323846;
  for (int i = 1; i <= 200; ++i) {
    for (int k = 0; k < n; ++k) pose[6 * k] = (1.0 + k) * sin(2.0 * pi * i * dt / 30.0);  /* each its own surge */
    if (moorfarm_step(c, pose, dt) != 0 || moorfarm_loads(c, loads) != 0) {
      fprintf(stderr, "moorfarm: %s\n", moorfarm_last_error());
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    if (rank == 0 && i % 20 == 0)
      for (int k = 0; k < n; ++k)
        printf("%.1f %s %.17g %.17g %.17g %.17g %.17g %.17g\n", moorfarm_time(c), moorfarm_platform_name(c, k),
               loads[6 * k], loads[6 * k + 1], loads[6 * k + 2], loads[6 * k + 3], loads[6 * k + 4], loads[6 * k + 5]);
  }
  moorfarm_destroy(c);
  free(pose);
  free(loads);
  MPI_Finalize();
  return 0;
}
