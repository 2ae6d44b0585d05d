// What failures cost in a farm: the step with all tension triggers armed against the bare step,
// and applying one failure (the topology change) against one step.
//   build/tests/bench/bench_failure_cost farm/oc4_array_4x4_failures.yaml [steps=3000] [reps=7] [KEY=VALUE...]
// Extra arguments are --set overrides, e.g. breaking.enabled=true.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "BenchCommon.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;
using Clock = std::chrono::steady_clock;

using bench::median;
using bench::Quiet;
using bench::stepTime;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FARM.yaml [steps] [reps]\n", argv[0]);
    return 2;
  }
  const int steps = argc > 2 ? std::atoi(argv[2]) : 3000;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 7;
  std::vector<std::string> overrides(argv + std::min(argc, 4), argv + argc);
  system::FarmSpec spec = io::readFarm(argv[1], overrides);
  system::FarmSpec bare = spec;
  bare.failures.clear();
  bare.breaking.enabled = false;
  // Tension triggers only (the timed one would fire during the timing otherwise).
  system::FarmSpec armed = spec;
  armed.failures.erase(std::remove_if(armed.failures.begin(), armed.failures.end(),
                                      [](const system::FailureSpec& f) { return std::isfinite(f.time); }),
                       armed.failures.end());
  const double dt = spec.solver.dt;

  system::System base(spec);
  VecX x0 = base.initialState();
  solve::solveStatics(base, x0, spec.statics, nullptr);

  std::vector<double> t_bare, t_armed, t_apply;
  for (int r = 0; r < reps; ++r) {
    system::System a(bare), b(armed);
    t_bare.push_back(stepTime(a, x0, dt, steps));
    t_armed.push_back(stepTime(b, x0, dt, steps));
    // Apply the timed failure inside a running system: step it (warm, as in a real run) to
    // just before the failure's time, then evaluate and apply as the driver does.
    const int warm = 200;
    system::FarmSpec now = spec;
    for (auto& f : now.failures)
      if (std::isfinite(f.time)) f.time = (warm + 0.5) * dt;
    system::System c(now);
    VecX x = x0;
    {
      auto integ = solve::makeIntegrator("rk2");
      Quiet quiet;
      solve::runDynamics(c, x, *integ, dt, warm * dt, 1L << 40, quiet);
    }
    VecX dxdt(x.size());
    c.rhs((warm + 0.5) * dt, x, dxdt);  // the driver's start-of-step evaluation, done anyway
    const auto t0 = Clock::now();
    const auto events = c.applyFailures((warm + 0.5) * dt, x, dxdt);
    t_apply.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    if (events.size() != 1) {
      std::fprintf(stderr, "expected one failure in %s, got %zu\n", argv[1], events.size());
      return 1;
    }
  }
  std::printf("farm %s: %zu lines, %d nodes, %zu failures (%zu tension-triggered)\n", argv[1],
              spec.lines.size(), base.totalNodes(), spec.failures.size(), armed.failures.size());
  std::printf("step, no failures defined      : %10.2f us (median of %d x %d steps)\n", 1e6 * median(t_bare), reps, steps);
  std::printf("step, %s checked : %10.2f us (%+.1f %%)\n",
              spec.breaking.enabled ? "triggers + breaking" : "tension triggers   ", 1e6 * median(t_armed),
              100.0 * (median(t_armed) / median(t_bare) - 1.0));
  std::printf("applying one failure (incl. the re-evaluation after it): %.2f us (%.3f of a step)\n", 1e6 * median(t_apply),
              median(t_apply) / median(t_bare));
  MPI_Finalize();
  return 0;
}
