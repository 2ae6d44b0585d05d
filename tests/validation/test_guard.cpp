// The stable-step guard and the instability monitor on the scenes where the first guard was
// wrong (issue "Trust at the extremes", findings 1, 2 and 4), each at rest in still water:
// what the guard allows stays at rest; what it refuses, forced, is stopped by the monitor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"

using namespace moorfarm;

namespace {

/// The largest relative change of every line's end tensions from their first record.
struct RestWatch : solve::Observer {
  std::vector<double> first;
  double worst = 0.0;
  void record(double, const system::System& sys) override {
    std::vector<double> now;
    for (int r = 0; r < sys.reportedLines(); ++r)
      for (bool b : {false, true}) now.push_back(sys.reportedTension(r, b));
    if (first.empty()) first = now;
    for (std::size_t i = 0; i < now.size(); ++i)
      worst = std::max(worst, std::abs(now[i] - first[i]) / first[i]);
  }
};

/// Statics, then the guard for `scheme` over `duration` on the equilibrium.
struct Scene {
  system::FarmSpec spec;
  std::unique_ptr<system::System> sys;
  VecX x;
  explicit Scene(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    spec = io::readFarm(testfarms::writeTmp("scene.yaml", yaml), overrides);
    sys = std::make_unique<system::System>(spec);
    x = sys->initialState();
    EXPECT_TRUE(solve::solveStatics(*sys, x, spec.statics, nullptr).converged);
  }
  solve::StepLimit limit(const std::string& scheme, double duration) {
    VecX d(x.size());
    sys->rhs(0.0, x, d);
    return solve::guardLimit(*sys, *solve::makeIntegrator(scheme), duration);
  }
  /// Run from the equilibrium; the worst relative tension change from rest.
  double run(const std::string& scheme, double dt, double duration) {
    RestWatch w;
    auto integ = solve::makeIntegrator(scheme);
    solve::runDynamics(*sys, x, *integ, dt, duration, std::max(1L, std::lround(0.1 / dt)), w);
    return w.worst;
  }
};

// Finding 1: a chain with no internal damping (no BA), default scheme, at rest.
const char* kUndampedChain = R"(
environment: {depth: 150.0}
line_types: {chain: {diameter: 0.09, mass_per_length: 150.0, EA: 8.0e8, Cd: 1.2, Ca: 1.0, CdAx: 0.4, CaAx: 0.5}}
points: {A: {type: fixed, position: [-600, 0, -150]}, F: {type: fixed, position: [0, 0, -15]}}
lines: {L1: {type: chain, length: 640, segments: 30, end_a: A, end_b: F}}
solver: {duration: 20}
)";

}  // namespace

TEST(Guard, UndampedChainIsHeldToTheStepThatKeepsItAtRest) {
  Scene s(kUndampedChain);
  const auto lim = s.limit("rk2", 20.0);
  // The axial mode has no damping and rk2 none on the imaginary axis: the limit is the step
  // at which it grows less than 10x in 20 s, and the advice names BA and rk4.
  EXPECT_TRUE(lim.undamped) << lim.what;
  EXPECT_NE(lim.what.find("axial"), std::string::npos) << lim.what;
  EXPECT_NE(lim.advice.find("BA"), std::string::npos);
  EXPECT_NE(lim.advice.find("rk4"), std::string::npos);
  // At the limit itself the chain stays at rest: 1 % is the issue's bar; at rest after
  // statics to 1e-4 m/s^2 the tensions move by far less.
  EXPECT_LT(s.run("rk2", lim.dt, 20.0), 0.01);
}

TEST(Guard, UndampedChainAtTheOldEstimateIsStoppedNotCompleted) {
  // The first guard allowed 4.7 ms here (half its 9.3 ms estimate) and the run came out
  // `complete` with tensions from 15 kN to 3.8 MN. Forced there now, the monitor stops it.
  Scene s(kUndampedChain);
  try {
    const double worst = s.run("rk2", 0.0046687, 20.0);
    FAIL() << "ran to the end; tensions moved by " << 100 * worst << " %";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("line L1"), std::string::npos) << e.what();
    EXPECT_GT(e.time(), 0.0);
  }
}

TEST(Guard, UndampedChainWithRk4RunsAtItsOwnLimit) {
  // rk4 reaches 2.83 along the imaginary axis: the same chain needs no damping there.
  Scene s(kUndampedChain);
  const auto lim = s.limit("rk4", 20.0);
  EXPECT_FALSE(lim.undamped) << lim.what;
  EXPECT_GT(lim.dt, 10.0 * s.limit("rk2", 20.0).dt);
  EXPECT_LT(s.run("rk4", lim.dt, 20.0), 0.01);
}

TEST(Guard, SeabedFarBelowDoesNotSetTheStep) {
  // Finding 2: a rope whose lowest possible shape stays 60 m above the seabed: the seabed
  // spring (kbot 3e6) would set a step ~10x shorter than the rope's axial one if it counted.
  Scene s(R"(
environment: {depth: 300.0}
line_types: {rope: {diameter: 0.1, mass_per_length: 8.0, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.05, CaAx: 0.0}}
points: {A: {type: fixed, position: [-100, 0, -150]}, B: {type: fixed, position: [100, 0, -150]}}
lines: {R: {type: rope, length: 220, segments: 20, end_a: A, end_b: B}}
solver: {duration: 20}
)");
  EXPECT_FALSE(s.sys->lines()[0].canReachSeabed());
  const auto lim = s.limit("rk2", 20.0);
  EXPECT_EQ(lim.what.find("seabed"), std::string::npos) << lim.what;
  EXPECT_LT(s.run("rk2", lim.dt, 20.0), 0.01);
}

TEST(Guard, ChainOnTheSeabedCountsItsContact) {
  // The same guard on a chain half lying on the seabed: contact counts, and what it allows
  // stays at rest.
  Scene s(R"(
environment: {depth: 100.0}
line_types: {chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}}
points: {A: {type: fixed, position: [-500, 0, -100]}, F: {type: fixed, position: [0, 0, -10]}}
lines: {L: {type: chain, length: 600, segments: 20, end_a: A, end_b: F}}
solver: {duration: 20}
)");
  EXPECT_TRUE(s.sys->lines()[0].canReachSeabed());
  EXPECT_TRUE(s.sys->lines()[0].touchedSeabed());
  const auto lim = s.limit("rk2", 20.0);
  EXPECT_LT(s.run("rk2", lim.dt, 20.0), 0.01);
}
