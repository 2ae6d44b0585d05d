// The stable-step guard and the instability monitor on the scenes where the first guard was
// wrong (issue "Trust at the extremes", findings 1, 2 and 4), each at rest in still water:
// what the guard allows stays at rest; what it refuses, forced, is stopped by the monitor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "TestFarms.hpp"
#include "app/FarmRun.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "model/Line.hpp"
#include "solve/Monitor.hpp"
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

TEST(Guard, AGivenStepAboveTheLimitIsRefusedOrShortenedAsTheFarmSays) {
  // A solver.dt three times the chain's limit: refused by default (the farm asked for that
  // step); with solver.dt_above_limit: shorten (what an imported MoorDyn deck's dtM comes
  // with) the run takes the limit instead, on the output interval, says so, and the chain stays
  // at rest. A dt below the limit is kept as given.
  Scene s(kUndampedChain);
  const double limit = s.limit("rk2", 20.0).dt;
  auto farm = [&](double dt, bool shorten) {
    std::ostringstream v;
    v.precision(17);
    v << dt;
    std::vector<std::string> o = {"solver.dt=" + v.str()};
    if (shorten) o.push_back("solver.dt_above_limit=shorten");
    return io::readFarm(testfarms::writeTmp("scene.yaml", kUndampedChain), o);
  };
  const auto refused = farm(3.0 * limit, false);
  EXPECT_THROW(
      {
        app::FarmRun run(refused, MPI_COMM_SELF, false);
        VecX x = run.system().initialState();
        run.statics(x, nullptr);
      },
      InputError);
  struct Log : RestWatch {
    std::vector<std::string> changes;
    void stepChanged(double, double, const std::string& why) override { changes.push_back(why); }
  } log;
  app::FarmRun run(farm(3.0 * limit, true), MPI_COMM_SELF, false);
  VecX x = run.system().initialState();
  run.statics(x, &log);
  const double dt = run.step().dt, interval = run.spec().output.interval;
  EXPECT_LE(dt, limit);
  EXPECT_GT(dt, 0.99 * limit);  // the limit, shortened to a whole fraction of the 1 s interval
  EXPECT_NEAR(interval / dt, std::round(interval / dt), 1e-9);
  ASSERT_EQ(log.changes.size(), 1u);
  EXPECT_NE(log.changes[0].find("above the stable step"), std::string::npos) << log.changes[0];
  EXPECT_NE(log.changes[0].find("axial"), std::string::npos) << log.changes[0];
  run.dynamics(x, log);
  EXPECT_LT(log.worst, 0.01);  // as at the limit itself (the first test)
  app::FarmRun kept(farm(0.5 * limit, true), MPI_COMM_SELF, false);
  VecX y = kept.system().initialState();
  kept.statics(y, nullptr);
  EXPECT_EQ(kept.step().dt, 0.5 * limit);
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

// A deep taut polyester line with a tabulated EA, anchored on the seabed (the stability
// matrix's polyester_taut scene, 15 s).
const char* kTautPolyester = R"(
environment: {depth: 1000.0}
line_types:
  polyester:
    diameter: 0.15
    mass_per_length: 22.0
    EA: [[0.0, 0.0], [0.01, 5.0e5], [0.02, 1.3e6], [0.04, 3.4e6], [0.06, 6.0e6], [0.08, 9.0e6], [0.12, 1.6e7]]
    BA: -1.0
    Cd: 1.2
    Ca: 1.0
    CdAx: 0.2
    CaAx: 0.3
points: {A: {type: fixed, position: [-950.0, 0.0, -1000.0]}, F: {type: fixed, position: [0.0, 0.0, -20.0]}}
lines: {L1: {type: polyester, length: 1300.0, segments: 40, end_a: A, end_b: F}}
solver: {duration: 15}
)";

TEST(Guard, TautLineAnchoredOnTheSeabedDoesNotCountIt) {
  // Its anchor is on the seabed, so every ellipsoid of its shapes reaches below it; but the
  // line leaves the anchor upwards with a pull far above its wet weight. Counted, the seabed
  // set 1.8 ms against a measured limit of 11.3 ms.
  Scene s(kTautPolyester);
  EXPECT_FALSE(s.sys->lines()[0].canReachSeabed());
  const auto lim = s.limit("rk2", 15.0);
  EXPECT_EQ(lim.what.find("seabed"), std::string::npos) << lim.what;
  EXPECT_GT(lim.dt, 0.008) << lim.what;
  EXPECT_LT(s.run("rk2", lim.dt, 15.0), 0.01);
}

TEST(Guard, TabulatedStiffnessIsSampledWhereTheStrainIs) {
  // At 5 % strain the table's slope is 0.74 of its steepest; BA = -1 damps the steepest
  // critically, so here the highest axial mode is overdamped and its fast root is faster:
  // the steepest slope alone gave 13.9 ms, where rk2 diverges (12.5 ms: the monitor stops it).
  Scene s(kTautPolyester);
  const auto lim = s.limit("rk2", 15.0);
  EXPECT_LT(lim.dt, 0.0120) << lim.what;
  Scene forced(kTautPolyester);
  EXPECT_THROW(forced.run("rk2", 0.0125, 15.0), NumericalError);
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

namespace {

// Finding 3, after MoorDyn's time_schemes.txt with RK4 at 4.9e-4 s: a 1e5 kg mass swinging from
// rest 10 m off the vertical on a 100.5 m line as heavy as the water it displaces (EA 1e9,
// critically damped), hung from a point at the surface. The first guard allowed the step and
// the mass flew to z = +111 m in a run marked `complete`.
const char* kPendulum = R"(
environment: {depth: 500.0, water_density: 1000.0}
line_types: {main: {diameter: 0.1, mass_per_length: 7.85398, EA: 1.0e9, BA: -1.0}}
points: {P1: {type: fixed, position: [0, 0, 0]}, P2: {type: free, position: [10, 0, -100], mass: 1.0e5}}
lines: {L1: {type: main, length: 100.5, segments: 20, end_a: P1, end_b: P2}}
solver: {scheme: rk4, dt: 4.9e-4, duration: 30}
statics: {enabled: false}
)";

/// The lowest and highest the mass gets [m].
struct MassHeight : solve::Observer {
  double lo = 1e9, hi = -1e9;
  void record(double, const system::System& sys) override {
    lo = std::min(lo, sys.pointPosition(1).z());
    hi = std::max(hi, sys.pointPosition(1).z());
  }
};

}  // namespace

TEST(Guard, PendulumOnASlackStartingLineIsRefusedAtTheStepThatFlungIt) {
  const auto spec = io::readFarm(testfarms::writeTmp("pendulum.yaml", kPendulum));
  system::System sys(spec);
  VecX x = sys.initialState();
  // Refused: the line starts slack (exactly its length), whose dashpots alone give the fast
  // real mode -4 c / m; rk4's real-axis reach 2.785 puts the limit at 3.1e-4 s.
  EXPECT_THROW(solve::chooseTimeStep(spec.solver, sys, false, &x), InputError);
  const double limit = solve::chooseTimeStep(spec.solver, sys, true, &x).estimate.dt;
  EXPECT_LT(limit, 4.9e-4);
  // Forced to 4.9e-4 s, the energy check stops it (nothing drives this scene, yet energy grew).
  {
    system::System forced(spec);
    VecX y = forced.initialState();
    MassHeight h;
    auto rk4 = solve::makeIntegrator("rk4");
    EXPECT_THROW(solve::runDynamics(forced, y, *rk4, 4.9e-4, 30.0, 100, h), NumericalError);
    EXPECT_LT(h.hi, -99.0) << "the mass rose before the stop";
  }
  // At the guard's limit the mass swings between its start and the bottom: never above where
  // it started (energy; the line's dashpots only take it away), never below the line's length
  // plus twice the stretch under its weight (m g L / EA = 0.099 m; a suddenly taken-up load
  // stretches an elastic line up to twice its static stretch).
  MassHeight h;
  auto rk4 = solve::makeIntegrator("rk4");
  solve::runDynamics(sys, x, *rk4, limit, 30.0, std::lround(0.05 / limit), h);
  EXPECT_LE(h.hi, -100.0 + 1e-3);
  EXPECT_GE(h.lo, -100.5 - 2.0 * 1.0e5 * 9.80665 * 100.5 / 1.0e9 - 0.01);
}

namespace {

// Finding 4: a light buoyant rope (0.59 kg/m, d 96 mm, EA 1e7) pulled 1.35 % taut between an
// anchor on the seabed and a point 150 m up, let go of at the top at 5 s. Its recoil is a
// burst of drag at up to T / sqrt(EA m') = 26 m/s.
const char* kRecoil = R"(
environment: {depth: 300.0}
line_types: {rope: {diameter: 0.096, mass_per_length: 0.59, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.2, CaAx: 0.3}}
points: {A: {type: fixed, position: [0, 0, -300]}, F: {type: fixed, position: [0, 0, -150]}}
lines: {L1: {type: rope, length: 148.0, segments: 20, end_a: A, end_b: F}}
failures: [{point: F, lines: [L1], time: 5.0}]
solver: {duration: 15.0}
)";

/// The anchor tension at every step.
struct AnchorTension : solve::Observer {
  std::vector<double> t;
  void record(double, const system::System& sys) override { t.push_back(sys.reportedTension(0, false)); }
};

}  // namespace

TEST(Guard, RecoilAfterAFailureIsAnticipatedAndRunsRightAtTheStepItAllows) {
  const auto spec = io::readFarm(testfarms::writeTmp("recoil.yaml", kRecoil));
  auto run = [&](double dt, bool refuse, AnchorTension& log) {
    system::System sys(spec);
    VecX x = sys.initialState();
    EXPECT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
    solve::GuardOptions g;
    g.refuse = refuse;
    auto rk2 = solve::makeIntegrator("rk2");
    // Records every 0.01 s: both runs below have steps that divide it.
    solve::runDynamics(sys, x, *rk2, dt, 15.0, std::lround(0.01 / dt), log, 0.0, g);
  };
  // The buoyant rope cannot sink to the seabed: the guard leaves the seabed out (finding 2).
  // The failure still to come counts from the start: the step is the one the released rope
  // needs (its recoil's drag, its released end), named as such.
  system::System probe(spec);
  VecX x = probe.initialState();
  ASSERT_TRUE(solve::solveStatics(probe, x, spec.statics, nullptr).converged);
  const auto before = solve::chooseTimeStep(spec.solver, probe, false, &x).estimate;
  EXPECT_EQ(before.what.find("seabed"), std::string::npos) << before.what;
  EXPECT_NE(before.what.find("failure at F"), std::string::npos) << before.what;
  // At that step (a whole fraction of the record interval just under it) the run goes through
  // the failure, the re-check after it allowing the step, and the recoil follows a run at a
  // tenth of the step: the anchor tension within 1 % of its peak throughout (measured: 0.15 %
  // at 2 ms against 0.25 ms).
  const double dt = 0.01 / std::ceil(0.01 / before.dt);
  // And the re-check itself: run (not through the initial guard) at 1.2x that step, the scene
  // as the failure leaves it is checked again and the run stops there, with the step to use.
  try {
    AnchorTension log;
    run(1.2 * before.dt, true, log);
    FAIL() << "the re-check after the failure let " << 1.2 * before.dt << " s go on";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("after the failure"), std::string::npos) << e.what();
    EXPECT_NEAR(e.time(), 5.0, 1.2 * before.dt);  // the first step at or after 5 s
    EXPECT_LT(e.suggestedDt(), 1.2 * before.dt);
  }
  AnchorTension coarse, fine;
  run(dt, true, coarse);
  run(dt / 10.0, true, fine);
  ASSERT_EQ(coarse.t.size(), fine.t.size());
  const double peak = *std::max_element(fine.t.begin(), fine.t.end());
  for (std::size_t i = 0; i < fine.t.size(); ++i) ASSERT_NEAR(coarse.t[i], fine.t[i], 0.01 * peak) << "record " << i;
}

namespace {

/// The anchor tension at every record, and the step changes the run announced.
struct AnchorTensionAndSteps : AnchorTension {
  std::vector<std::pair<double, double>> changes;  // (t, new dt)
  void stepChanged(double t, double dt, const std::string&) override { changes.emplace_back(t, dt); }
};

}  // namespace

TEST(Guard, AStepTheFarmDidNotFixIsShortenedAtAFailureThatNeedsIt) {
  // The recoil scene at 1.2x the step the guard allows after the failure: refused at 5 s as
  // above when the farm fixed solver.dt; with a step the guard or the accuracy pilot chose
  // (GuardOptions::adapt) the run divides its step by the smallest whole number that the new
  // limit allows (2 here) and goes on, on the same records.
  const auto spec = io::readFarm(testfarms::writeTmp("recoil.yaml", kRecoil));
  system::System probe(spec);
  VecX x0 = probe.initialState();
  ASSERT_TRUE(solve::solveStatics(probe, x0, spec.statics, nullptr).converged);
  const double limit = solve::chooseTimeStep(spec.solver, probe, false, &x0).estimate.dt;
  // 1.2x the limit or just above, on a step that lands on the failure at 5 s (as a tenth of it
  // does): both runs see the failure at the same instant.
  const double dt0 = 5.0 / std::floor(5.0 / (1.2 * limit));
  const long every = 5;  // records every 6 limits
  auto run = [&](double dt, long record_every, bool adapt, AnchorTensionAndSteps& log) {
    system::System sys(spec);
    VecX x = x0;
    solve::GuardOptions g;
    g.refuse = true;
    g.adapt = adapt;
    auto rk2 = solve::makeIntegrator("rk2");
    return solve::runDynamics(sys, x, *rk2, dt, 15.0 - std::fmod(15.0, every * dt0), record_every, log, 0.0, g);
  };
  AnchorTensionAndSteps adapted, fine;
  const auto r = run(dt0, every, true, adapted);
  ASSERT_EQ(adapted.changes.size(), 1u);
  EXPECT_NEAR(adapted.changes[0].first, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(adapted.changes[0].second, dt0 / 2.0);
  EXPECT_DOUBLE_EQ(r.dt_end, dt0 / 2.0);
  EXPECT_LE(r.dt_end, limit);
  // The records fall where a run at a tenth of the first step puts them, and agree with it as
  // the run at the guard's own step does (1 % of the peak, test above).
  run(dt0 / 10.0, 10 * every, false, fine);
  ASSERT_TRUE(fine.changes.empty());
  ASSERT_EQ(adapted.t.size(), fine.t.size());
  const double peak = *std::max_element(fine.t.begin(), fine.t.end());
  for (std::size_t i = 0; i < fine.t.size(); ++i) ASSERT_NEAR(adapted.t[i], fine.t[i], 0.01 * peak) << "record " << i;
}

namespace {

/// A stability-matrix scene (tests/stability/NAME.yaml) forced to `dt` with `scheme` from its
/// equilibrium: what the monitor said, "" when the run came out complete.
std::string forcedVerdict(const std::string& name, const std::string& scheme, double dt) {
  const auto spec = io::readFarm(std::string(MOORFARM_SOURCE_DIR) + "/tests/stability/" + name + ".yaml");
  system::System sys(spec);
  VecX x = sys.initialState();
  EXPECT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  RestWatch w;
  auto integ = solve::makeIntegrator(scheme);
  try {
    solve::runDynamics(sys, x, *integ, dt, spec.solver.duration, std::max(1L, std::lround(0.1 / dt)), w);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "complete, tensions moved by " + std::to_string(100.0 * w.worst) + " %";
}

}  // namespace

// Runs forced a little above the guard's step that the first monitor let through as
// `complete` although their tensions had left rest (the stability matrix's MISSED cells).
TEST(Monitor, APointMassOnOneSegmentIsWatched) {
  // No internal node, so no zig-zag: the free point's velocity grows steadily instead
  // (rk2 at 1.02x the limit; the tension had swung by 87 %).
  const std::string v = forcedVerdict("one_segment", "rk2", 0.0316);
  EXPECT_NE(v.find("point M went numerically unstable"), std::string::npos) << v;
}

TEST(Monitor, AnInstabilityThatSaturatesAtOnceIsSeenByItsPlateau) {
  // A chain resting on a rough seabed at twice its step: nodes chatter against the friction
  // from the first window on, at a steady level (the tension drifted by 11 %).
  const std::string v = forcedVerdict("chain_on_seabed", "rk2", 0.00578194);
  EXPECT_NE(v.find("line L1 went numerically unstable"), std::string::npos) << v;
  EXPECT_NE(v.find("steady level"), std::string::npos) << v;
}

TEST(Monitor, AnInstabilityTooSlowForTheFinestWindowsIsSeenAtACoarserOne) {
  // An undamped chain at 2x its rk2 step: the zig-zag grows 1e9-fold in energy over 20 s,
  // under 1e3 over any 4096 steps; the 256-step resolution sees it.
  const std::string v = forcedVerdict("chain_undamped", "rk2", 0.00133);
  EXPECT_NE(v.find("line L1 went numerically unstable"), std::string::npos) << v;
  EXPECT_NE(v.find("grew"), std::string::npos) << v;
}

TEST(Monitor, AStiffShortLineIsStopped) {
  // Four segments, three internal nodes, rk4 at 1.2x its limit (the tension was off by 45 %).
  const std::string v = forcedVerdict("stiff_short", "rk4", 0.00062);
  EXPECT_NE(v.find("numerically unstable"), std::string::npos) << v;
}

TEST(Monitor, AMasslessEndSwingingUpFromRestInWavesIsNotStopped) {
  // A 10 m chain hanging from a fixed point to a free, massless one in a steep sea switched on
  // at full height (the record's eight components of MoorDyn's 3D_seafloor/hanging_lines deck):
  // the free end swings up from rest, its velocity growing steadily for seconds. At the
  // guard's step it is smooth physical motion, the same as at a quarter of the step; the
  // monitor once called it an instability at 1.87 s (|a| / |v| from rest is no frequency).
  const char* farm = R"(environment:
  depth: 30
  waves: {type: listed, stretching: wheeler, kinematics: exact, ramp: 0, rows: [[0.3927, 0.1066, 78.75, 0], [0.7854, 0.2925, 67.5, 0], [1.1781, 0.7056, 56.25, 0], [1.5708, 4.1848, 45, 0], [1.9635, 1.8507, -146.25, 0], [2.3562, 0.9564, -157.5, 0], [2.7489, 0.7326, -168.75, 0], [3.1416, 0.3429, 180, 0]]}
line_types:
  chain: {diameter: 0.013332, mass_per_length: 1.1, EA: 7.51e6, BA: -0.5, CaAx: 1.0}
points:
  top: {type: fixed, position: [-50, 0, -6.6]}
  end: {type: free, position: [-50, 0, -16.6]}
lines:
  L: {type: chain, length: 10, segments: 10, end_a: top, end_b: end}
solver: {scheme: rk2, duration: 4}
statics: {enabled: false}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("swinging_end.yaml", farm));
  struct EndPath : solve::Observer {
    std::vector<Vec3> r;
    void record(double, const system::System& sys) override { r.push_back(sys.pointPosition(1)); }
  };
  auto run = [&](double dt, long every) {
    system::System sys(spec);
    VecX x = sys.initialState();
    EndPath path;
    auto rk2 = solve::makeIntegrator("rk2");
    solve::runDynamics(sys, x, *rk2, dt, 4.0, every, path);
    return path.r;
  };
  system::System sys(spec);
  VecX x = sys.initialState();
  const double limit = solve::chooseTimeStep(spec.solver, sys, true, &x).estimate.dt;
  const double dt = 4.0 / std::ceil(4.0 / limit / 64.0) / 64.0;  // at most the limit; a record every 64 steps
  ASSERT_LE(dt, limit);
  ASSERT_GT(dt, 0.97 * limit);
  std::vector<Vec3> at_limit, fine;
  ASSERT_NO_THROW(at_limit = run(dt, 64));
  fine = run(dt / 4.0, 256);
  ASSERT_EQ(at_limit.size(), fine.size());
  double swing = 0.0, apart = 0.0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    swing = std::max(swing, (fine[i] - fine[0]).norm());
    apart = std::max(apart, (at_limit[i] - fine[i]).norm());
  }
  EXPECT_GT(swing, 0.05);  // it swings by centimetres...
  EXPECT_LT(apart, 1e-3 * swing);  // ...the same at the guard's step (rk2 there: 1.3e-5 of it, 2.2 um)
}

TEST(Monitor, ItsPaceGateFollowsTheScheme) {
  // The smallest w dt at which the scheme grows an undamped oscillation 1e3-fold in energy
  // within 2e6 steps (ln|R| = ln(1e3) / 4e6 a step): RK2 (|R|^2 = 1 + y^4 / 4) at y = 0.061,
  // above the cap, so the cap; RK4 none below 2.8, the cap; forward Euler (|R|^2 = 1 + y^2) at
  // y = 1.86e-3, as slow as physical motion: no gate.
  const double cap = solve::InstabilityMonitor::kPaceCap;
  EXPECT_EQ(solve::InstabilityMonitor::slowestPace(*solve::makeIntegrator("rk2")), cap);
  EXPECT_EQ(solve::InstabilityMonitor::slowestPace(*solve::makeIntegrator("heun")), cap);
  EXPECT_EQ(solve::InstabilityMonitor::slowestPace(*solve::makeIntegrator("rk4")), cap);
  EXPECT_EQ(solve::InstabilityMonitor::slowestPace(*solve::makeIntegrator("euler")), 0.0);
}

TEST(Guard, StaticsOfAFreePointWithNothingToHoldItIsRefusedWithTheWayOut) {
  // A free point and no line: nothing gives a stiffness, so no pseudo-time step exists (the
  // estimate is "nothing limits the step") and there is no equilibrium; the static solve once
  // stepped at 0.3e300 s to an infinite residual. It says so, and what to do.
  system::FarmSpec s;
  s.environment.depth = 100.0;
  model::Point p;
  p.name = "P";
  p.kind = model::PointKind::Free;
  p.position = Vec3(0.0, 0.0, -10.0);
  p.mass = 100.0;
  s.points.push_back(p);
  system::System sys(s);
  VecX x = sys.initialState();
  try {
    solve::solveStatics(sys, x, s.statics, nullptr);
    ADD_FAILURE() << "statics of an unheld point was not refused";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("point P"), std::string::npos) << m;
    EXPECT_NE(m.find("statics.enabled: false"), std::string::npos) << m;
  }
}

TEST(Monitor, AlongASlackLineTheZigzagIsNotHeldAlongATautOneItIs) {
  // The plateau verdict judges the zig-zag that stiffness and damping act on (the "held"
  // part): along a taut line, and against the seabed. A slack line (segments shorter than
  // their unstretched length) has neither along it: a rope left slack and kinked after a
  // failure moves along itself as drag has it (the paper's demonstration was stopped so at
  // 488 s, at its step and at half of it). The same nodes, the same zig-zag velocities along
  // the line: on the slack line none of it is held, on the taut line all of it is.
  const std::string line = R"(
environment: {depth: 500.0}
line_types: {rope: {diameter: 0.1, mass_per_length: 8.0, EA: 1.0e7, BA: -0.5, Cd: 1.2, Ca: 1.0}}
points: {A: {type: fixed, position: [0, 0, -100]}, B: {type: fixed, position: [100, 0, -100]}}
lines: {L1: {type: rope, length: LENGTH, segments: 10, end_a: A, end_b: B}}
statics: {enabled: false}
solver: {duration: 1}
)";
  for (const double length : {150.0, 90.0}) {  // slack (150 m between points 100 m apart), taut
    std::string yaml = line;
    yaml.replace(yaml.find("LENGTH"), 6, std::to_string(length));
    const auto spec = io::readFarm(testfarms::writeTmp("zigzag.yaml", yaml));
    system::System sys(spec);
    VecX x = sys.initialState();
    const int m = 9;  // internal nodes
    ASSERT_EQ(x.size(), 6 * m);
    for (int i = 0; i < m; ++i) {
      x[3 * i] = 10.0 * (i + 1);  // nodes evenly on the straight chord, 10 m apart
      x[3 * i + 1] = 0.0;
      x[3 * i + 2] = -100.0;
      x[3 * m + 3 * i] = (i % 2 ? 0.1 : -0.1);  // velocities alternating along the line
    }
    system::System::MonitorSignals sig;
    sys.monitorSignals(x, sig);
    ASSERT_GT(sig.high[0], 0.0);
    if (length > 100.0)
      EXPECT_EQ(sig.held[0], 0.0) << "slack: 10 m segments of 15 m unstretched length";
    else
      EXPECT_NEAR(sig.held[0], sig.high[0], 1e-12 * sig.high[0]) << "taut: every node's zig-zag is along the line";
  }
}

TEST(Monitor, AZigzagAcrossALineThatDragHoldsAtTheGuardsStepRunsToTheEnd) {
  // Forward Euler grows every undamped mode; across a line in water quadratic drag holds the
  // zig-zag at 1 % of the diameter at the guard's step (Mode::bounded_growth). A taut nylon
  // tether (complex_system's, 7 segments) started with a zig-zag of a thousandth of that
  // grows through the monitor's slow-growth factor on the way: the monitor once stopped such
  // a run ("zig-zag grew 18079-fold in energy"), and complex_system's at 110 s, its tensions
  // right to 1e-6. Here the run completes, the zig-zag grew more than the monitor's factor
  // yet stayed within what drag holds, and the tensions stayed at rest. At three times the
  // step drag holds it at three times the amplitude: that is stopped.
  const char* tether = R"(
environment: {depth: 320.0}
line_types: {nylon: {diameter: 0.116, mass_per_length: 25.0, EA: 5.0e5, BA: -1.0, Cd: 2.0, CdAx: 0.1, Ca: 1.0, CaAx: 0.0}}
points: {A: {type: fixed, position: [0, 0, -100]}, B: {type: fixed, position: [7.137, 0, -100]}}
lines: {L1: {type: nylon, length: 7.0, segments: 7, end_a: A, end_b: B}}
)";
  const double diameter = 0.116, held = model::Line::kDragHeldAmplitude * diameter;
  const int m = 6;  // internal nodes
  // The largest zig-zag amplitude across the line (y and z), |D2 r| / 4, of the motion from rest.
  auto zigzag = [&](const VecX& x, const VecX& rest) {
    const VecX d = x - rest;
    double z = 0.0;
    for (int i = 1; i + 1 < m; ++i)
      for (int c : {1, 2}) z = std::max(z, std::abs(d[3 * (i + 1) + c] - 2.0 * d[3 * i + c] + d[3 * (i - 1) + c]) / 4.0);
    return z;
  };
  for (const double factor : {1.0, 3.0}) {
    Scene s(tether);
    const auto lim = s.limit("euler", 200.0);
    ASSERT_NE(lim.what.find("transverse (string) stiffness, undamped"), std::string::npos) << lim.what;
    const VecX rest = s.x;
    const double start = 1e-3 * held;
    for (int i = 0; i < m; ++i) s.x[3 * i + 1] += (i % 2 ? start : -start);
    const double duration = 2.2e6 * lim.dt;  // the growth is a few e-folds per million steps
    if (factor > 1.0) {
      try {
        s.run("euler", factor * lim.dt, duration);
        ADD_FAILURE() << "three times the step came out complete";
      } catch (const NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("line L1 went numerically unstable"), std::string::npos) << e.what();
      }
      continue;
    }
    double worst = 1.0;
    EXPECT_NO_THROW(worst = s.run("euler", lim.dt, duration));
    const double z = zigzag(s.x, rest);
    EXPECT_GT(z * z, solve::InstabilityMonitor::kSlowGrowth * start * start) << "no growth past the monitor's factor";
    // Within twice what drag holds it to (the drag bound is set for a zig-zag of equal
    // amplitude at every node; the mode's shape spreads it unevenly).
    EXPECT_LT(z, 2.0 * held);
    // A transverse zig-zag of amplitude a changes a 1.02 m segment's length by (2a)^2 / 2 l0:
    // 2.6e-6 of it at a = 1.16 mm, 1.3 N on the line's 9.7 kN. 1e-3 is far above that and
    // far below what an instability does to a tension.
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(Guard, StaticsNotConvergedIsRefusedOrStartsThereAsTheFarmSays) {
  // The undamped chain's static solve cut off after 40 pseudo-time steps, far from converged:
  // by default the run is refused with the residual and where it is; with statics.unconverged:
  // start_there (an imported MoorDyn deck's) the dynamics start from the solve's last shapes at
  // rest, the observer is told, and the step is chosen on those shapes.
  const std::vector<std::string> cut = {"statics.max_iterations=40"};
  const auto refused = io::readFarm(testfarms::writeTmp("scene.yaml", kUndampedChain), cut);
  {
    app::FarmRun run(refused, MPI_COMM_SELF, false);
    VecX x = run.system().initialState();
    try {
      run.statics(x, nullptr);
      ADD_FAILURE() << "an unconverged static solve was not refused";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("static equilibrium not reached"), std::string::npos) << e.what();
    }
  }
  std::vector<std::string> there = cut;
  there.push_back("statics.unconverged=start_there");
  struct Log : solve::Observer {
    std::vector<std::string> warnings;
    void record(double, const system::System&) override {}
    void warning(double, const std::string& w) override { warnings.push_back(w); }
  } log;
  app::FarmRun run(io::readFarm(testfarms::writeTmp("scene.yaml", kUndampedChain), there), MPI_COMM_SELF, false);
  VecX x = run.system().initialState();
  const auto r = run.statics(x, &log);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.residual, run.spec().statics.tolerance);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("the dynamics start from there, at rest"), std::string::npos) << log.warnings[0];
  VecX at_rest = x;
  run.system().zeroVelocities(at_rest);
  EXPECT_EQ(x, at_rest);  // every velocity 0
  EXPECT_GT(run.step().dt, 0.0);
}
