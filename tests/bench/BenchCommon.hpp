#pragma once
// What the benchmark programs share: medians, a silent observer, and seconds per step of the
// driver loop.
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

namespace moorfarm::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Quiet : solve::Observer {
  void record(double, const system::System&) override {}
};

/// Seconds per step over `steps` steps of `scheme` from state x (copied), through the driver loop.
inline double stepTime(system::System& sys, VecX x, double dt, int steps, const std::string& scheme = "rk2") {
  auto integ = solve::makeIntegrator(scheme);
  Quiet quiet;
  const auto t0 = std::chrono::steady_clock::now();
  solve::runDynamics(sys, x, *integ, dt, steps * dt, 1L << 40, quiet);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
}

}  // namespace moorfarm::bench
