// A host in C++ through <moorfarm/moorfarm.hpp>: the OC4 platform moved in surge, 4 m over
// 60 s, the mooring's surge force every 10 s (the in-tree src/app/coupling_example.c does the
// same through the C interface; the install test compares the two outputs line by line).
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include <mpi.h>  // from the target's MPI usage (moorfarmConfig.cmake)

#include <moorfarm/moorfarm.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: consumer_cpp FARM\n");
    return 2;
  }
  try {
    int mpi_version = 0, mpi_subversion = 0;
    MPI_Get_version(&mpi_version, &mpi_subversion);  // links through moorfarm::moorfarm alone
    std::fprintf(stderr, "moorfarm %s, MPI %d.%d\n", moorfarm::Farm::version().c_str(), mpi_version, mpi_subversion);
    moorfarm::Farm farm(argv[1]);
    std::vector<double> pose(6 * farm.platforms(), 0.0);
    farm.init(pose);
    const double dt = 0.1, pi = 3.14159265358979323846;
    std::printf("# platform %s\n# t [s]  surge [m]  Fx [N]\n", farm.name(0).c_str());
    for (int i = 1; i <= 1200; ++i) {
      for (int k = 0; k < farm.platforms(); ++k) pose[6 * k] = 4.0 * std::sin(2.0 * pi * i * dt / 60.0);
      farm.step(pose, dt);
      const std::vector<double> loads = farm.loads();
      if (i % 100 == 0) std::printf("%6.1f %9.4f %12.1f\n", farm.time(), pose[0], loads[0]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer_cpp: %s\n", e.what());
    return 3;
  }
  return 0;
}
