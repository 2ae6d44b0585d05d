// Line failures: triggers, the detach mechanism, events, cascades (paper "failure simulation").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

/// Records every step's time and the events, nothing else.
struct EventLog : solve::Observer {
  std::vector<system::FailureEvent> events;
  std::vector<double> times;
  std::vector<std::vector<double>> tension_b;  // per record, per line
  void record(double t, const system::System& sys) override {
    times.push_back(t);
    std::vector<double> row;
    for (int k = 0; k < static_cast<int>(sys.lines().size()); ++k) row.push_back(sys.endTension(k, true));
    tension_b.push_back(row);
  }
  void event(const system::FailureEvent& e, const system::System&) override { events.push_back(e); }
};

/// The OC4 mooring with its platform surging 8 m over 30 s, and one failure at fairlead F2.
system::FarmSpec surgingOC4(double fail_time, double fail_tension) {
  auto spec = testfarms::oc4Spec(20);
  spec.platforms[0].motion.kind = model::Motion::Kind::Harmonic;
  spec.platforms[0].motion.amplitude = {-8.0, 0, 0, 0, 0, 0};  // towards -x: line 2 tightens
  spec.platforms[0].motion.period = {30.0, 0, 0, 0, 0, 0};
  system::FailureSpec f;
  f.point = 3;  // T1.F2 (oc4Spec lists A1, F1, A2, F2, ...)
  f.lines = {1};
  f.time = fail_time;
  f.tension = fail_tension;
  model::Point p;
  p.name = "fail1@T1.F2";
  p.kind = model::PointKind::Free;
  p.dormant = true;
  spec.points.push_back(p);
  f.new_points = {static_cast<int>(spec.points.size()) - 1};
  spec.failures.push_back(f);
  return spec;
}

EventLog run(const system::FarmSpec& spec, double dt, double duration, const char* scheme = "rk2") {
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  EXPECT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  auto integ = solve::makeIntegrator(scheme);
  EventLog log;
  solve::runDynamics(sys, x, *integ, dt, duration, 1, log);
  return log;
}

/// Evaluate at (t, x), then check and apply the failures, as the driver does after a step.
std::vector<system::FailureEvent> checkAt(system::System& sys, double t, VecX& x) {
  VecX d(x.size());
  sys.rhs(t, x, d);
  return sys.applyFailures(t, x, d);
}

}  // namespace

TEST(FailureTrigger, TensionThresholdFailsWhereItsTensionCrossesItAtEveryDt) {
  // The failure is located within the step where the tension crosses the threshold
  // (System::locateFailure): the step is taken again to the crossing, interpolated linearly
  // between the step's two evaluations, the line let go of there, the rest of the step taken
  // after. Its time is then the same at every dt to far less than a step (before it was the
  // first step end above the threshold, off by up to a step: a cascade's next failure, and all
  // after it, moved with dt at every order of the scheme).
  const double threshold = 1.6e6;
  std::vector<double> times;
  for (double dt : {0.001, 0.002, 0.004}) {
    const auto log = run(surgingOC4(INFINITY, threshold), dt, 20.0);
    ASSERT_EQ(log.events.size(), 1u) << "dt " << dt;
    const auto& e = log.events[0];
    EXPECT_STREQ(e.cause, "tension");
    // At the located instant the tension is the threshold to second order in dt: within 0.1 %
    // (the crossing rises ~0.1 MN/s, so an instant off by 1e-4 s would be 10 N).
    EXPECT_NEAR(e.tension, threshold, 1e-3 * threshold) << "dt " << dt;
    // Between the two records (one a step) of the step where it crossed.
    const auto it = std::upper_bound(log.times.begin(), log.times.end(), e.time - 1e-12);
    ASSERT_NE(it, log.times.end());
    const std::size_t k = it - log.times.begin();
    ASSERT_GT(k, 0u);
    EXPECT_LE(log.tension_b[k - 1][1], threshold) << "dt " << dt << ": it should have failed a step earlier";
    EXPECT_NEAR(log.times[k] - log.times[k - 1], dt, 1e-12);
    // After the event the line's end B hangs from a massless point: it carries nothing.
    EXPECT_LT(log.tension_b[k][1], 1e-6 * threshold);
    times.push_back(e.time);
  }
  // The located times agree to a tenth of the finest step (a tenth of a millisecond).
  EXPECT_NEAR(times[1], times[0], 1e-4);
  EXPECT_NEAR(times[2], times[0], 1e-4);
}

TEST(FailureTrigger, TimedFailureHappensAtItsTime) {
  auto spec = testfarms::oc4Spec(20);
  system::FailureSpec f;
  f.point = 1;  // T1.F1
  f.lines = {0};
  f.time = 300.0;
  model::Point p;
  p.name = "fail1@T1.F1";
  p.kind = model::PointKind::Free;
  p.dormant = true;
  spec.points.push_back(p);
  f.new_points = {static_cast<int>(spec.points.size()) - 1};
  spec.failures.push_back(f);
  for (double dt : {0.002, 0.0035}) {
    system::System sys(spec);
    VecX x = sys.initialState();
    system::StaticsSpec st;
    ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
    auto integ = solve::makeIntegrator("rk2");
    EventLog log;
    solve::runDynamics(sys, x, *integ, dt, 300.0 + 2 * dt, 1000000, log);
    ASSERT_EQ(log.events.size(), 1u);
    // At 300 s whether dt divides it or not: a step that passes it is taken again to it.
    EXPECT_NEAR(log.events[0].time, 300.0, 1e-9);
    if (dt == 0.002) EXPECT_NEAR(log.events[0].time, 300.0, 1e-9);
  }
}

TEST(FailureMechanism, SurvivingStatesAreKeptExactly) {
  auto spec = surgingOC4(0.5, INFINITY);
  system::System sys(spec);
  VecX x = sys.initialState();
  const VecX before = x;
  EXPECT_TRUE(checkAt(sys, 0.2, x).empty());  // not yet
  const auto events = checkAt(sys, 0.5, x);
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(x.size(), before.size() + 6);
  EXPECT_TRUE((x.head(before.size()).array() == before.array()).all());  // bit for bit
  // The new free point starts where the fairlead is at t = 0.5 s, moving with it.
  Vec3 r, v, a;
  sys.platforms()[0].pose(0.5).pointKinematics(spec.points[3].position, r, v, a);
  EXPECT_EQ(Vec3(x.segment<3>(before.size())), r);
  EXPECT_EQ(Vec3(x.segment<3>(before.size() + 3)), v);
  EXPECT_FALSE(sys.failuresPending());
  EXPECT_TRUE(checkAt(sys, 1.0, x).empty());  // a failure happens once
}

TEST(FailureMechanism, FreeEndUnloadsWithinAFewSteps) {
  // A neutrally buoyant synthetic line (w = rho A), taut between an anchor and a fixed
  // fairlead, lets go of the fairlead: the stress wave leaves the free end, whose segment
  // tension drops to nothing within a few segment transit times l0 / c.
  const char* text = R"(environment: {depth: 100}
line_types:
  rope: {diameter: 0.1, mass_per_length: 8.05033, EA: 1.0e6, BA: -0.5, Cd: 1.2, Ca: 1.0, CdAx: 0.1}
points:
  anchor: {type: fixed, position: [0, 0, -100]}
  fair: {type: fixed, position: [61, 0, -20]}
lines:
  L: {type: rope, length: 100, segments: 20, end_a: anchor, end_b: fair}
failures:
  - {point: fair, lines: [L], time: 1.0}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("free_end.yaml", text));
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double t0 = sys.lines()[0].segmentTension(19);
  ASSERT_GT(t0, 1e3);  // pretension from the 1 % stretch
  const double c = std::sqrt(1.0e6 / 8.05033), l0 = 5.0, dt = 0.2 * sys.stableTimeStep().dt;
  auto integ = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  double t = 0.0;
  while (t < 1.0 - 1e-12) integ->step(f, t, x, dt);
  ASSERT_EQ(checkAt(sys, t, x).size(), 1u);
  integ->reset();
  const int steps = static_cast<int>(std::ceil(3.0 * l0 / c / dt));  // three transit times
  for (int i = 0; i < steps; ++i) integ->step(f, t, x, dt);
  d.resize(x.size());
  sys.rhs(t, x, d);
  EXPECT_LT(std::abs(sys.lines()[0].segmentTension(19)), 0.05 * t0)
      << "after " << steps << " steps of " << dt << " s";
}

TEST(FailureMechanism, JoinedLinesShareOneNewPointPartedLinesGetOneEach) {
  for (bool joined : {true, false}) {
    std::string text = R"(environment: {depth: 100}
line_types:
  rope: {diameter: 0.1, mass_per_length: 20, EA: 1.0e7}
points:
  A: {type: fixed, position: [-50, 0, -100]}
  B: {type: fixed, position: [50, 0, -100]}
  J: {type: free, position: [0, 0, -60], volume: 2.0}
lines:
  LA: {type: rope, length: 60, segments: 6, end_a: A, end_b: J}
  LB: {type: rope, length: 60, segments: 6, end_a: B, end_b: J}
failures:
  - {point: J, lines: [LA, LB], time: 0.1, joined: JOINED}
)";
    text.replace(text.find("JOINED"), 6, joined ? "true" : "false");
    const auto spec = io::readFarm(testfarms::writeTmp("joined.yaml", text));
    system::System sys(spec);
    VecX x = sys.initialState();
    const auto n0 = x.size();
    const auto events = checkAt(sys, 0.1, x);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].line, 0);  // in the order the failure lists them
    EXPECT_EQ(events[1].line, 1);
    EXPECT_EQ(x.size(), n0 + (joined ? 6 : 12));
    EXPECT_EQ(events[0].new_point == events[1].new_point, joined);
    EXPECT_TRUE(sys.attachments(spec.failures[0].point).empty());  // the buoy is on its own
  }
}

TEST(FailureCascade, ShedLoadFailsTheNextLineTheSameWayEveryRun) {
  // Three buoys in a row (free points, 40 t of net buoyancy each), 300 m apart, joined by
  // shared lines and held down to anchors on the seabed. The first shared line fails at
  // t = 5 s; the middle buoy, now pulled by the second shared line alone, drags its anchor
  // line M2 over, which overloads and fails by tension later. The events (order, times, tensions) are identical on every run.
  const char* text = R"(environment: {depth: 150}
line_types:
  rope: {diameter: 0.12, mass_per_length: 15, EA: 5.0e7, BA: -0.8, Cd: 1.2, Ca: 1.0, CdAx: 0.2}
points:
  B1: {type: free, position: [0, 0, -30], mass: 10000, volume: 50, CdA: 20, Ca: 0.5}
  B2: {type: free, position: [300, 0, -30], mass: 10000, volume: 50, CdA: 20, Ca: 0.5}
  B3: {type: free, position: [600, 0, -30], mass: 10000, volume: 50, CdA: 20, Ca: 0.5}
  K1: {type: fixed, position: [-100, 0, -150]}
  K2: {type: fixed, position: [300, 0, -150]}
  K3: {type: fixed, position: [700, 0, -150]}
lines:
  S12: {type: rope, length: 300, segments: 20, end_a: B1, end_b: B2}
  S23: {type: rope, length: 300, segments: 20, end_a: B2, end_b: B3}
  M1: {type: rope, length: 150, segments: 15, end_a: K1, end_b: B1}
  M2: {type: rope, length: 118, segments: 12, end_a: K2, end_b: B2}
  M3: {type: rope, length: 150, segments: 15, end_a: K3, end_b: B3}
failures:
  - {point: B2, lines: [S12], time: 5.0}
  - {point: B2, lines: [M2], tension: TENSION}
solver: {scheme: rk2, dt: 0.001, duration: 60}
)";
  // Calibrate the threshold between the anchor line's static tension and its peak after the
  // first failure, so that the second failure is a consequence of the first.
  std::string base = text;
  base.replace(base.find("TENSION"), 7, "1.0e12");
  auto spec = io::readFarm(testfarms::writeTmp("cascade.yaml", base));
  system::System probe(spec);
  VecX x = probe.initialState();
  system::StaticsSpec st;
  ASSERT_TRUE(solve::solveStatics(probe, x, st, nullptr).converged);
  VecX d(x.size());
  probe.rhs(0.0, x, d);
  const double static_m2 = probe.endTension(3, true);
  auto once = [&](const std::string& tension) {
    std::string t = text;
    t.replace(t.find("TENSION"), 7, tension);
    const auto s = io::readFarm(testfarms::writeTmp("cascade.yaml", t));
    system::System sys(s);
    VecX y = sys.initialState();
    EXPECT_TRUE(solve::solveStatics(sys, y, s.statics, nullptr).converged);
    auto integ = solve::makeIntegrator(s.solver.scheme);
    EventLog log;
    solve::runDynamics(sys, y, *integ, solve::chooseTimeStep(s.solver, sys, false).dt, 60.0, 100, log);
    return log;
  };
  const auto free_run = once("1.0e12");  // how far M2's tension rises without a second failure
  double peak = 0.0;
  for (const auto& row : free_run.tension_b) peak = std::max(peak, row[3]);
  // A clear rise (measured: 387 kN static, 444 kN peak), far above the ~1 N wobble at rest.
  ASSERT_GT(peak, 1.05 * static_m2) << "the first failure must load M2";
  const double threshold = 0.5 * (static_m2 + peak);
  const auto a = once(std::to_string(threshold));
  const auto b = once(std::to_string(threshold));
  ASSERT_EQ(a.events.size(), 2u);
  EXPECT_EQ(a.events[0].time, 5.0);
  EXPECT_STREQ(a.events[0].cause, "time");
  EXPECT_STREQ(a.events[1].cause, "tension");
  EXPECT_GT(a.events[1].time, 5.0);
  EXPECT_GT(a.events[1].tension, threshold);
  ASSERT_EQ(b.events.size(), a.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time, b.events[i].time);
    EXPECT_EQ(a.events[i].line, b.events[i].line);
    EXPECT_EQ(a.events[i].tension, b.events[i].tension);  // bit for bit
  }
  RecordProperty("second_failure_time", std::to_string(a.events[1].time));
}

namespace {

/// A 10-segment line between two fixed points, in air, stretched 1 %, breaking strength given;
/// with breaking on and its two break points declared.
system::FarmSpec breakableLine(double mbl) {
  auto spec = testfarms::tautLineSpec(100.0, 101.0, 10, 1.0e6, 2.0);
  spec.line_types[0].breaking_strength = mbl;
  spec.line_types[0].BA = 50.0;
  spec.breaking.enabled = true;
  for (int j = 1; j <= 2; ++j) {
    model::Point p;
    p.name = "break" + std::to_string(j) + "@L";
    p.kind = model::PointKind::Free;
    p.dormant = true;
    spec.points.push_back(p);
    spec.lines[0].break_points.push_back(static_cast<int>(spec.points.size()) - 1);
  }
  return spec;
}

}  // namespace

TEST(Breaking, MidLineSplitConservesMassMomentumAndPositionsExactly) {
  // Nodes 1..4 shifted 3 cm towards end A: segment 4 (nodes 4-5) carries the most tension, so
  // node 4 is where the line breaks. Every node also moves, so momentum is not trivially zero.
  auto spec = breakableLine(1.0e4 + 1.0e2);  // base tension 1e4 N, segment 4 about 1.3e4 N
  system::System sys(spec);
  VecX x = sys.initialState();
  const int n = 10, m = n - 1;
  for (int i = 1; i <= 4; ++i) x[3 * (i - 1)] -= 0.03;
  for (int i = 0; i < m; ++i) x.segment<3>(3 * m + 3 * i) = Vec3(0.1 * i, -0.2 + 0.05 * i, 0.3 - 0.01 * i * i);
  const auto& line = sys.lines()[0];
  const double mass = line.type().mass_per_length * line.segmentLength();
  // Before: positions and momentum of every node of the line (the ends are fixed, at rest).
  std::vector<Vec3> pos_before;
  pos_before.push_back(spec.points[0].position);
  for (int i = 0; i < m; ++i) pos_before.push_back(x.segment<3>(3 * i));
  pos_before.push_back(spec.points[1].position);
  Vec3 p_before = Vec3::Zero();
  for (int i = 0; i < m; ++i) p_before += mass * Vec3(x.segment<3>(3 * m + 3 * i));

  const auto events = checkAt(sys, 0.0, x);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_STREQ(events[0].cause, "breaking");
  EXPECT_EQ(events[0].node, 4);
  EXPECT_EQ(events[0].point, -1);
  ASSERT_EQ(sys.pieces(0).size(), 2u);
  const int ka = sys.pieces(0)[0], kb = sys.pieces(0)[1];
  EXPECT_EQ(sys.lines()[ka].segments(), 4);
  EXPECT_EQ(sys.lines()[kb].segments(), 6);
  // After: piece A's internal nodes, the two new points (each carrying half of node 4's mass as
  // its piece's end node), piece B's internal nodes.
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  std::vector<Vec3> pos_after;
  for (int i = 0; i <= 4; ++i) pos_after.push_back(sys.lines()[ka].nodePosition(i));
  for (int i = 1; i <= 6; ++i) pos_after.push_back(sys.lines()[kb].nodePosition(i));
  ASSERT_EQ(pos_after.size(), pos_before.size());
  for (std::size_t i = 0; i < pos_before.size(); ++i) EXPECT_EQ(pos_after[i], pos_before[i]) << "node " << i;
  EXPECT_EQ(sys.lines()[kb].nodePosition(0), pos_before[4]);  // piece B starts where A ends
  const int oa = 0, ob = sys.lines()[ka].stateSize();
  Vec3 p_after = Vec3::Zero();
  for (int i = 0; i < 3; ++i) p_after += mass * Vec3(x.segment<3>(oa + 9 + 3 * i));  // A: 3 internal
  for (int i = 0; i < 5; ++i) p_after += mass * Vec3(x.segment<3>(ob + 15 + 3 * i));  // B: 5 internal
  // The two break points' states are the last two blocks, in activation order.
  const Vec3 va = x.segment<3>(x.size() - 9), vb = x.segment<3>(x.size() - 3);
  p_after += 0.5 * mass * va + 0.5 * mass * vb;
  // Every value is copied, so only the order of the sums differs: agreement to round-off.
  EXPECT_TRUE((p_after - p_before).norm() <= 1e-15 * p_before.norm()) << (p_after - p_before).transpose();
  const double mass_after = mass * (3 + 5) + 0.5 * mass * 2 + 0.5 * mass * 2;  // + fixed ends' halves
  EXPECT_EQ(mass_after, mass * n);
  // The pieces carry on: a few hundred steps later they have let go of each other.
  auto integ = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  double t = 0.0;
  for (int i = 0; i < 400; ++i) integ->step(f, t, x, 0.25 * sys.stableTimeStep().dt);
  d.resize(x.size());
  sys.rhs(t, x, d);
  EXPECT_TRUE(x.allFinite());
  EXPECT_GT((sys.lines()[ka].nodePosition(4) - sys.lines()[kb].nodePosition(0)).norm(), 0.05);
  EXPECT_NEAR(sys.reportedTension(0, true), sys.endTension(kb, true), 0.0);
}

TEST(Breaking, AtAnEndTheLineLetsGoOfItsAttachment) {
  // Hung vertically under gravity, the line is tensest at its top end (B): about 1e4 N of
  // stretch plus half its 2 kN weight (1.098e4 N). It breaks at that attachment.
  auto spec = breakableLine(1.05e4);
  spec.environment.gravity = 9.81;
  spec.points[1].position = Vec3(0.0, 0.0, -500.0 + 101.0);
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  const auto events = checkAt(sys, 0.0, x);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].point, 1);
  EXPECT_EQ(events[0].node, -1);
  EXPECT_GT(events[0].tension, 1.05e4);
  EXPECT_EQ(sys.pieces(0).size(), 1u);
  EXPECT_TRUE(sys.attachments(1).empty());
  EXPECT_FALSE(sys.failuresPending());
}

TEST(Breaking, ATimedFailureAfterABreakAtThePointLeavesTheLineAlone) {
  // The line breaks at its top attachment (point 1) at once; a timed failure of the same line
  // at the same point, due at 1 s, then has nothing to detach. It once detached the line's
  // other end, the anchor (the stable-step guard found it: a segment strained 7.9x).
  auto spec = breakableLine(1.05e4);
  spec.environment.gravity = 9.81;
  spec.points[1].position = Vec3(0.0, 0.0, -500.0 + 101.0);
  system::FailureSpec f;
  f.point = 1;
  f.lines = {0};
  f.time = 1.0;
  model::Point p;
  p.name = "fail1@B";
  p.kind = model::PointKind::Free;
  p.dormant = true;
  spec.points.push_back(p);
  f.new_points = {static_cast<int>(spec.points.size()) - 1};
  spec.failures.push_back(f);
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  ASSERT_EQ(checkAt(sys, 0.0, x).size(), 1u);  // the break at point 1
  EXPECT_TRUE(checkAt(sys, 1.0, x).empty());    // the timed failure: nothing left to detach
  EXPECT_EQ(sys.lineEndPoint(0, false), 0);     // end A still on its anchor
  EXPECT_FALSE(sys.failuresPending());
}

TEST(Breaking, OffWhenNotEnabled) {
  auto spec = breakableLine(1.0);
  spec.breaking.enabled = false;
  system::System sys(spec);
  VecX x = sys.initialState();
  EXPECT_FALSE(sys.failuresPending());
  EXPECT_TRUE(checkAt(sys, 0.0, x).empty());
}

TEST(FailureMechanism, LineEnergyHasNoJumpAndOnlyDecaysAfterTheBreak) {
  // The taut neutrally buoyant rope of FreeEndUnloads, with isotropic added mass (Ca = CaAx),
  // so its mechanical energy is sum 1/2 (m + rho V Ca) v^2 + sum 1/2 (EA / l0) (l - l0)^2 over
  // taut segments (buoyancy cancels weight). Once the fairlead lets go, no force does work on
  // the line (the anchor is fixed, the free end carries nothing), damping and drag only take
  // energy out: the energy must not jump at the break and never rise afterwards.
  const char* text = R"(environment: {depth: 100}
line_types:
  rope: {diameter: 0.1, mass_per_length: 8.05033, EA: 1.0e6, BA: -0.5, Cd: 1.2, Ca: 0.5, CdAx: 0.1, CaAx: 0.5}
points:
  anchor: {type: fixed, position: [0, 0, -90]}
  fair: {type: fixed, position: [61, 0, -10]}
lines:
  L: {type: rope, length: 100, segments: 20, end_a: anchor, end_b: fair}
failures:
  - {point: fair, lines: [L], time: 0.5}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("energy.yaml", text));
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  const auto& type = spec.line_types[0];
  const double l0 = 5.0, vol = 0.25 * kPi * 0.01 * l0, m = type.mass_per_length * l0 + 1025.0 * vol * 0.5;
  auto energy = [&](const VecX& s) {
    VecX d(s.size());
    sys.rhs(0.0, s, d);
    const auto& line = sys.lines()[0];
    double e = 0.0;
    for (int i = 0; i < 19; ++i) e += 0.5 * m * s.segment<3>(57 + 3 * i).squaredNorm();  // internal
    if (s.size() > 114) e += 0.5 * (0.5 * m) * s.segment<3>(117).squaredNorm();  // free end node
    for (int i = 0; i < 20; ++i) {
      const double l = (line.nodePosition(i + 1) - line.nodePosition(i)).norm();
      if (l > l0) e += 0.5 * (type.EA / l0) * (l - l0) * (l - l0);
    }
    return e;
  };
  // Disturb it so that it has kinetic energy when it breaks.
  for (int i = 0; i < 19; ++i) x[3 * i + 2] += 0.05 * std::sin(kPi * (i + 1) / 20.0);
  auto integ = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  const double dt = 0.2 * sys.stableTimeStep().dt;
  double t = 0.0;
  VecX d(x.size());
  std::vector<double> e_after;
  double e_before = 0.0;
  bool broken = false;
  while (t < 3.0) {
    integ->step(f, t, x, dt);
    sys.rhs(t, x, d);
    if (!broken && sys.failuresPending()) {
      const double e0 = energy(x);
      if (!sys.applyFailures(t, x, d).empty()) {
        broken = true;
        integ->reset();
        e_before = e0;
        EXPECT_EQ(energy(x), e0) << "the break itself changes no energy";
      }
    }
    if (broken) e_after.push_back(energy(x));
  }
  ASSERT_TRUE(broken);
  ASSERT_GT(e_after.size(), 100u);
  EXPECT_LE(e_after[0], e_before * (1.0 + 1e-9));
  // RK4 at a fifth of the stable step conserves energy far better than the damping removes it:
  // allow a relative rise of 1e-9 per step for integration error.
  for (std::size_t i = 1; i < e_after.size(); ++i)
    ASSERT_LE(e_after[i], e_after[i - 1] * (1.0 + 1e-9)) << "step " << i << " after the break";
  EXPECT_LT(e_after.back(), 0.5 * e_before);  // and the damping does take energy out
}

TEST(FailureCascade, ThreeFloatingPlatformsInARowSameEventsEveryRun) {
  // farm/oc4_floating_row.yaml: three floating OC4 platforms joined by pretensioned shared
  // lines. The first shared line fails at 20 s; the middle platform, pulled by the other shared
  // line alone, drags its upwind chain to its 1.8 MN threshold later. Two runs from the same
  // static state give the same events, bit for bit.
  const auto spec = io::readFarm(testfarms::sourcePath("farm/oc4_floating_row.yaml"));
  ASSERT_EQ(spec.bodies.size(), 3u);
  system::System probe(spec);
  VecX x0 = probe.initialState();
  ASSERT_TRUE(solve::solveStatics(probe, x0, spec.statics, nullptr).converged);
  auto once = [&] {
    system::System sys(spec);
    VecX x = x0;
    auto integ = solve::makeIntegrator(spec.solver.scheme);
    EventLog log;
    solve::runDynamics(sys, x, *integ, spec.solver.dt, 100.0, 400, log);
    return log;
  };
  const auto a = once(), b = once();
  ASSERT_EQ(a.events.size(), 2u);
  EXPECT_EQ(a.events[0].time, 20.0);
  EXPECT_STREQ(a.events[0].cause, "time");
  EXPECT_STREQ(a.events[1].cause, "tension");
  EXPECT_GT(a.events[1].time, 25.0);  // the platform needs time to move: a consequence
  EXPECT_NEAR(a.events[1].tension, 1.8e6, 1e-3 * 1.8e6);  // located at the crossing
  ASSERT_EQ(b.events.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.events[i].time, b.events[i].time);
    EXPECT_EQ(a.events[i].line, b.events[i].line);
    EXPECT_EQ(a.events[i].tension, b.events[i].tension);
  }
  RecordProperty("second_failure_time", std::to_string(a.events[1].time));
}

TEST(Breaking, ASyropeRopeSplitMidLineKeepsEachSegmentsStateAndMemory) {
  // A Syrope rope's segments carry their static branch's strain and their memory (the largest
  // strain yet) after the nodes' states. Split at node s by a break, piece A keeps segments
  // 0 .. s-1 and piece B s .. 9, each with its own values (all different here), and both carry
  // on on the curves of their memories.
  auto spec = breakableLine(0.0);
  model::LineType& t = spec.line_types[0];
  t.EA = 0.0;
  t.EA_table = core::Curve({0.0, 0.01, 0.02, 0.04}, {0.0, 8.0e5, 1.5e6, 3.0e6});
  t.EA_dynamic = 1.53e8, t.EA_dynamic_slope = 23.12, t.BA = 50.0, t.BA_dynamic = 50.0;
  t.working_curve.shape = model::WorkingCurve::Shape::kLinear;
  t.working_curve.unloaded_fraction = 0.25;
  system::System probe(spec);
  VecX x = probe.initialState();
  const int n = 10, nodes = 6 * (n - 1);
  ASSERT_EQ(x.size(), nodes + 2 * n);
  for (int i = 1; i <= 4; ++i) x[3 * (i - 1)] -= 0.03;  // segment 4 the most stretched
  for (int i = 0; i < n; ++i) x[nodes + i] = 0.004 + 1e-5 * i, x[nodes + n + i] = 0.006 + 1e-5 * i;
  VecX d(x.size());
  probe.rhs(0.0, x, d);
  // A node's tension is the mean of its segments' (System::nodePeak): the break is at the
  // tensest internal node, with the strength between it and the next.
  std::vector<double> node(n + 1, 0.0);
  for (int i = 1; i < n; ++i) node[i] = 0.5 * (probe.lines()[0].segmentTension(i - 1) + probe.lines()[0].segmentTension(i));
  const int s = static_cast<int>(std::max_element(node.begin(), node.end()) - node.begin());
  double next = 0.0;
  for (int i = 1; i < n; ++i)
    if (i != s) next = std::max(next, node[i]);
  ASSERT_GT(node[s], next);
  ASSERT_TRUE(s == 4 || s == 5) << s;
  t.breaking_strength = 0.5 * (node[s] + next);
  system::System sys(spec);
  const auto events = checkAt(sys, 0.0, x);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].node, s);
  ASSERT_EQ(sys.pieces(0).size(), 2u);
  const int ka = sys.pieces(0)[0], kb = sys.pieces(0)[1];
  const model::Line &a = sys.lines()[ka], &b = sys.lines()[kb];
  ASSERT_EQ(a.segments(), s);
  ASSERT_EQ(b.segments(), n - s);
  const int oa = 0, ob = a.stateSize();
  for (int i = 0; i < s; ++i) {
    EXPECT_EQ(x[oa + a.nodeStateSize() + i], 0.004 + 1e-5 * i) << "A, segment " << i;
    EXPECT_EQ(x[oa + a.nodeStateSize() + s + i], 0.006 + 1e-5 * i) << "A, segment " << i;
  }
  for (int j = 0; j < n - s; ++j) {
    EXPECT_EQ(x[ob + b.nodeStateSize() + j], 0.004 + 1e-5 * (s + j)) << "B, segment " << j;
    EXPECT_EQ(x[ob + b.nodeStateSize() + (n - s) + j], 0.006 + 1e-5 * (s + j)) << "B, segment " << j;
  }
  // On they go: the pieces' rates are finite and their memory rates zero.
  d.resize(x.size());
  sys.rhs(0.0, x, d);
  EXPECT_TRUE(d.allFinite());
  EXPECT_EQ(d.segment(ob + b.nodeStateSize() + (n - s), n - s).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Breaking, AVivLineSplitMidLineKeepsEachNodesPhaseAndMemory) {
  // A VIV line's internal nodes carry their shedding phase and their memory (velocity,
  // acceleration, second moments) after the nodes' states. Split at node s, piece A keeps
  // internal nodes 1 .. s-1 and piece B s+1 .. 9, each with its own values (all different).
  auto spec = breakableLine(1.0e4 + 1.0e2);  // as MidLineSplitConservesMassMomentumAndPositionsExactly: node 4
  spec.line_types[0].viv.Cl = 0.7;
  system::System sys(spec);
  VecX x = sys.initialState();
  const int n = 10, m = n - 1, nodes = 6 * m, mem = model::Line::kVivMemory;
  ASSERT_EQ(x.size(), nodes + (1 + mem) * m);
  for (int i = 1; i <= 4; ++i) x[3 * (i - 1)] -= 0.03;
  for (int j = 0; j < m; ++j) {
    x[nodes + j] = 0.1 + j;
    for (int c = 0; c < mem; ++c) x[nodes + m + mem * j + c] = 100.0 * j + c;
  }
  const auto events = checkAt(sys, 0.0, x);
  ASSERT_EQ(events.size(), 1u);
  const int s = events[0].node;
  ASSERT_EQ(s, 4);
  const model::Line &a = sys.lines()[sys.pieces(0)[0]], &b = sys.lines()[sys.pieces(0)[1]];
  const int ma = a.internalNodes(), mb = b.internalNodes(), ob = a.stateSize();
  ASSERT_EQ(ma, s - 1);
  ASSERT_EQ(mb, n - s - 1);
  ASSERT_EQ(a.vivStates(), (1 + mem) * ma);
  for (int j = 0; j < ma; ++j) {  // old internal node j + 1
    EXPECT_EQ(x[a.nodeStateSize() + j], 0.1 + j) << "A, node " << j + 1;
    for (int c = 0; c < mem; ++c) EXPECT_EQ(x[a.nodeStateSize() + ma + mem * j + c], 100.0 * j + c);
  }
  for (int j = 0; j < mb; ++j) {  // old internal node s + 1 + j
    EXPECT_EQ(x[ob + b.nodeStateSize() + j], 0.1 + (s + j)) << "B, node " << j + 1;
    for (int c = 0; c < mem; ++c) EXPECT_EQ(x[ob + b.nodeStateSize() + mb + mem * j + c], 100.0 * (s + j) + c);
  }
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  EXPECT_TRUE(d.allFinite());
}
