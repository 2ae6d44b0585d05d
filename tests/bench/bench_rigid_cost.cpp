// What 6-DOF objects cost: a step of a scene with bodies and rods against a step of the same
// lines with every end on a fixed point where the scene puts it at rest.
//   build/tests/bench/bench_rigid_cost farm/buoy_assembly.yaml [steps=5000] [reps=7]
// Both variants step with the scene's own dt and scheme, alternating, from their rest states;
// the medians over the repetitions and their ratio are printed.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "BenchCommon.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

using bench::median;
using bench::Quiet;
using bench::stepTime;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FARM.yaml [steps] [reps]\n", argv[0]);
    return 2;
  }
  const int steps = argc > 2 ? std::atoi(argv[2]) : 5000;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 7;
  const system::FarmSpec spec = io::readFarm(argv[1]);
  system::System rigid(spec);
  VecX x_rigid = rigid.initialState();
  solve::solveStatics(rigid, x_rigid, spec.statics, nullptr);
  const double dt = solve::chooseTimeStep(spec.solver, rigid, false).dt;
  VecX d(x_rigid.size());
  rigid.rhs(0.0, x_rigid, d);

  // The same lines, every end on a fixed point at its rest position.
  system::FarmSpec fixed = spec;
  fixed.bodies.clear();
  fixed.rods.clear();
  fixed.platforms.clear();
  for (std::size_t p = 0; p < fixed.points.size(); ++p) {
    fixed.points[p].kind = model::PointKind::Fixed;
    fixed.points[p].position = rigid.pointPosition(static_cast<int>(p));
    fixed.points[p].mass = fixed.points[p].volume = 0.0;
  }
  system::System still(fixed);
  VecX x_fixed = still.initialState();
  solve::solveStatics(still, x_fixed, fixed.statics, nullptr);

  std::vector<double> t_rigid, t_fixed;
  for (int r = 0; r < reps; ++r) {
    system::System a(fixed), b(spec);
    t_fixed.push_back(stepTime(a, x_fixed, dt, steps, spec.solver.scheme));
    t_rigid.push_back(stepTime(b, x_rigid, dt, steps, spec.solver.scheme));
  }
  std::printf("scene %s: %zu bodies, %zu rods, %zu lines, %d nodes, %s at dt %.3g s\n", argv[1], spec.bodies.size(),
              spec.rods.size(), spec.lines.size(), rigid.totalNodes(), spec.solver.scheme.c_str(), dt);
  std::printf("step, lines on fixed points : %8.2f us (median of %d x %d steps)\n", 1e6 * median(t_fixed), reps, steps);
  std::printf("step, with bodies and rods  : %8.2f us (%+.1f %%, %.2f us more)\n", 1e6 * median(t_rigid),
              100.0 * (median(t_rigid) / median(t_fixed) - 1.0), 1e6 * (median(t_rigid) - median(t_fixed)));
  MPI_Finalize();
  return 0;
}
