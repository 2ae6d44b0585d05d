// Dynamic validation against closed forms: a pendulum's period, a taut line's first axial and
// transverse natural frequencies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

/// Mean period of a signal from its upward zero crossings (linear interpolation between samples).
double meanPeriod(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0.0 && y[i] >= 0.0)
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

}  // namespace

TEST(PendulumValidation, PeriodIsTwoPiSqrtLOverG) {
  // A 1000 kg point mass on a 10 m line of 1 kg in air, released 3 degrees from vertical.
  auto spec = testfarms::tautLineSpec(10.0, 10.0, 10, 1.0e7, 0.1);
  spec.environment.gravity = 9.80665;
  const double g = 9.80665, l = 10.0, theta = deg2rad(3.0), m = 1000.0;
  spec.points[0].position = Vec3(0.0, 0.0, -10.0);
  spec.points[1].kind = model::PointKind::Free;
  spec.points[1].mass = m;
  spec.points[1].position = Vec3(l * std::sin(theta), 0.0, -10.0 - l * std::cos(theta));
  system::System sys(spec);
  VecX x = sys.initialState();
  auto rk4 = solve::makeIntegrator("rk4");
  const double dt = 0.5 * sys.stableTimeStep().dt;
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& d) { sys.rhs(t, s, d); };
  std::vector<double> ts, xs;
  double t = 0.0;
  const int p = static_cast<int>(x.size()) - 6;  // the free point's state comes last
  while (t < 30.0) {
    rk4->step(f, t, x, dt);
    ts.push_back(t);
    xs.push_back(x[p]);
  }
  // The line stretches by (m + half the line) g / EA; the amplitude correction
  // (1 + theta^2 / 16) is 2e-4: both far inside the 1 % the issue asks for.
  const double l_eff = l * (1.0 + (m + 0.5) * g / 1.0e7);
  const double expected = 2.0 * kPi * std::sqrt(l_eff / g);
  const double period = meanPeriod(ts, xs);
  EXPECT_NEAR(period, expected, 0.01 * expected);
  EXPECT_NEAR(period, expected, 0.001 * expected) << "tighter than the issue asks: 0.1 %";
}

class TautLineMode : public ::testing::TestWithParam<bool> {};

TEST_P(TautLineMode, FirstNaturalFrequencyWithinTwoPercent) {
  // L = 100 m stretched to 101 m (T = EA * 0.01 = 1e4 N), 50 segments, no gravity, in air.
  const bool axial = GetParam();
  const double L = 100.0, Ls = 101.0, EA = 1.0e6, w = 1.0, T = EA * (Ls / L - 1.0);
  const int n = 50;
  const auto spec = testfarms::tautLineSpec(L, Ls, n, EA, w);
  system::System sys(spec);
  VecX x = sys.initialState();
  const double amp = axial ? 1e-3 : 1e-2;  // small: the response stays linear
  for (int i = 1; i < n; ++i)
    x[3 * (i - 1) + (axial ? 0 : 1)] += amp * std::sin(kPi * i / n);
  const double rest = axial ? x[3 * (n / 2 - 1)] - amp : 0.0;
  auto rk4 = solve::makeIntegrator("rk4");
  const double dt = 0.25 * sys.stableTimeStep().dt;
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& d) { sys.rhs(t, s, d); };
  // Axial waves travel in the unstretched coordinate at sqrt(EA / w); transverse waves along
  // the stretched length at sqrt(T / mu), mu = w L / Ls. The lumped chain's first mode differs
  // from the continuum by (pi / 2N)^2 / 6 = 1.6e-4.
  const double expected_f = axial ? std::sqrt(EA / w) / (2.0 * L)
                                  : std::sqrt(T / (w * L / Ls)) / (2.0 * Ls);
  std::vector<double> ts, ys;
  double t = 0.0;
  const int mid = 3 * (n / 2 - 1) + (axial ? 0 : 1);
  while (t < 4.0 / expected_f) {
    rk4->step(f, t, x, dt);
    ts.push_back(t);
    ys.push_back(x[mid] - rest);
  }
  const double measured_f = 1.0 / meanPeriod(ts, ys);
  EXPECT_NEAR(measured_f, expected_f, 0.02 * expected_f);
  EXPECT_NEAR(measured_f, expected_f, 0.002 * expected_f) << "tighter than the issue asks: 0.2 %";
}

INSTANTIATE_TEST_SUITE_P(AxialAndTransverse, TautLineMode, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "axial" : "transverse"; });

TEST(BendingValidation, PinnedBeamFirstFrequency) {
  // A 10 m line with EI = 1e3 N m^2 and no tension, pinned at both ends: its first bending mode
  // is that of a simply supported beam, omega = (pi / L)^2 sqrt(EI / w). The amplitude (1 mm)
  // keeps the stretch-induced tension's share of the stiffness below 0.03 %.
  const double L = 10.0, EI = 1.0e3, w = 1.0;
  const int n = 40;
  auto spec = testfarms::tautLineSpec(L, L, n, 1.0e6, w);
  spec.line_types[0].EI = EI;
  system::System sys(spec);
  VecX x = sys.initialState();
  for (int i = 1; i < n; ++i) x[3 * (i - 1) + 1] += 1e-3 * std::sin(kPi * i / n);
  auto rk4 = solve::makeIntegrator("rk4");
  const double dt = 0.5 * sys.stableTimeStep().dt;
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& d) { sys.rhs(t, s, d); };
  const double expected_f = (kPi / L) * (kPi / L) * std::sqrt(EI / w) / (2.0 * kPi);
  std::vector<double> ts, ys;
  double t = 0.0;
  while (t < 4.0 / expected_f) {
    rk4->step(f, t, x, dt);
    ts.push_back(t);
    ys.push_back(x[3 * (n / 2 - 1) + 1]);
  }
  const double measured_f = 1.0 / meanPeriod(ts, ys);
  EXPECT_NEAR(measured_f, expected_f, 0.02 * expected_f);
  EXPECT_NEAR(measured_f, expected_f, 0.005 * expected_f) << "tighter than needed: 0.5 %";
}

TEST(BendingValidation, NoBendingTermsWhenEIIsZero) {
  // EI = 0 skips bending: a kinked line without tension feels no force at all.
  auto spec = testfarms::tautLineSpec(10.0, 9.0, 2, 1.0e6, 1.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  x[1] += 0.5;  // kink the middle node sideways, still slack
  sys.rhs(0.0, x, d);
  EXPECT_EQ(d.segment<3>(3).norm(), 0.0);
  spec.line_types[0].EI = 100.0;
  system::System bent(spec);
  bent.rhs(0.0, x, d);
  EXPECT_LT(d[4], 0.0);  // bending pushes the kink back towards straight
}

namespace {

/// MoorDyn's pendulum and lifting decks: a mass [kg] at `at` on a neutrally buoyant 100.5 m
/// line (EA 1e9, zeta 0.01, no drag) from a fixed point at the origin, its length changing at
/// `rate` [m/s], with the static solve first or not.
system::FarmSpec massOnALine(double mass, const Vec3& at, double rate, bool statics) {
  auto num = [](double v) { return std::to_string(v); };
  return io::readFarm(testfarms::writeTmp("mass_on_a_line.yaml", R"(
environment: {depth: 500, water_density: 1000}
line_types:
  main: {diameter: 0.1, mass_per_length: 7.85398, EA: 1.0e9, BA: -0.01}
points:
  P1: {type: fixed, position: [0, 0, 0]}
  P2: {type: free, position: [)" + num(at.x()) + ", " + num(at.y()) + ", " + num(at.z()) + "], mass: " + num(mass) + R"(}
lines:
  L1: {type: main, length: 100.5, segments: 20, end_a: P1, end_b: P2, length_rate: )" + num(rate) + R"(}
solver: {scheme: rk4, dt: 1.0e-4, duration: 10}
statics: {enabled: )" + (statics ? "true" : "false") + "}\n"));
}

}  // namespace

TEST(Winch, AMassHauledUpOnALineWhoseLengthShrinksFollowsIt) {
  // MoorDyn's lifting check (tests/lifting.cpp on its lifting.txt), on a farm of ours with its
  // numbers: a 1 t mass on a 100.5 m line (EA 1e9, zeta 0.01, neutrally buoyant) from a fixed
  // point 100 m above it, the line hauled in at 1 m/s (lines.NAME.length_rate). Every second for
  // 10 s the length is 100.5 - t and the mass is as far below the fixed point, to MoorDyn's 0.5
  // m. From the deck's start (0.5 m slack: the mass falls and snaps the line taut) and, closer,
  // from the static equilibrium: there the mass, at rest as the haul starts at full speed, lags
  // it (by 6 cm at 0.2 s, 3.3 cm at 1 s) until its line's damped response dies out: from 5 s on
  // it is within 2 mm of the stretched length L (1 + W / EA) (1.3 mm measured; the haul's step
  // on the line's 90-100 rad/s axial mode alone would swing it by 1 cm at most). Both at
  // MoorDyn's 0.1 ms: from the slack start the instability monitor once stopped that run at
  // 3.6 s, the mass's velocity grown 33-fold from a turning point to the next snap, as if from
  // nothing (the growth now counts from the level the motion had before the dip).
  for (const bool settled : {false, true}) {
    const auto spec = massOnALine(1000.0, Vec3(0, 0, -100), -1.0, settled);
    system::System sys(spec);
    VecX x = sys.initialState();
    if (settled) {
      ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
      // The guard holds the line's axial modes at the run's shortest length, 90.5 m at 10 s:
      // their step is the segment's length's share of the starting one's (axial: k / m ~ 1 / l0^2).
      auto rk4 = solve::makeIntegrator("rk4");
      VecX d(x.size());
      sys.rhs(0.0, x, d);
      const double hauled = solve::guardLimit(sys, *rk4, 10.0).dt;
      system::System still(massOnALine(1000.0, Vec3(0, 0, -100), 0.0, true));
      VecX y = still.initialState();
      ASSERT_TRUE(solve::solveStatics(still, y, spec.statics, nullptr).converged);
      VecX e(y.size());
      still.rhs(0.0, y, e);
      const double held = solve::guardLimit(still, *rk4, 10.0).dt;
      // The BA held in N s damps the shorter segments' mode a little more: within 1 %.
      EXPECT_NEAR(hauled / held, 90.5 / 100.5, 0.01 * 90.5 / 100.5) << hauled << " against " << held;
    }
    struct Follow : solve::Observer {
      double worst_length = 0.0, worst_z = 0.0, worst_late = 0.0;
      double stretch = 0.0;  // W / EA
      void record(double t, const system::System& s) override {
        if (t < 1.0) return;  // MoorDyn's checks: every second from 1 s
        const double length = s.lines()[0].unstretchedLength();
        const double off = std::abs(length * (1.0 + stretch) + s.pointPosition(1).z());
        worst_length = std::max(worst_length, std::abs(length - (100.5 - t)));
        worst_z = std::max(worst_z, off);
        if (t >= 5.0) worst_late = std::max(worst_late, off);
      }
    } follow;
    follow.stretch = settled ? 1000.0 * 9.80665 / 1.0e9 : 0.0;
    auto rk4 = solve::makeIntegrator("rk4");
    solve::runDynamics(sys, x, *rk4, 1e-4, 10.0, 10000, follow);
    EXPECT_LT(follow.worst_length, 1e-9);
    EXPECT_LE(follow.worst_z, 0.5) << (settled ? "from the equilibrium" : "from the deck's start");
    if (settled) EXPECT_LE(follow.worst_late, 2e-3);
    std::printf("winch (%s): length within %.3g m, the mass within %.3g m (%.3g m from 5 s)\n",
                settled ? "settled" : "slack", follow.worst_length, follow.worst_z, follow.worst_late);
  }
}

namespace {

/// A farm of MoorDyn's local_euler chains (0.252 m, 390 kg/m, EA 1.674e9, critically damped,
/// Cd 1.37, Ca 1, CdAx 0.64), with the points and lines given (a run of 1 s).
system::FarmSpec localEulerChains(const std::string& points_and_lines, double depth) {
  return io::readFarm(testfarms::writeTmp("local_euler.yaml", R"(
environment: {depth: )" + std::to_string(depth) + R"(, water_density: 1025, seabed: {stiffness: 1.0e5, damping: 1.0e4}}
line_types:
  chain: {diameter: 0.252, mass_per_length: 390, EA: 1.674e9, BA: -1.0, Cd: 1.37, Ca: 1.0, CdAx: 0.64, CaAx: 0.0}
)" + points_and_lines + "solver: {duration: 1}\nstatics: {tolerance: 1.0e-6}\n"));
}

/// Statics, then 1 s at the guard's step for rk4 (its bodies towed as the farm says).
void settleAndRunOneSecond(system::System& sys, VecX& x, const system::FarmSpec& spec) {
  ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  auto rk4 = solve::makeIntegrator("rk4");
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double dt = 1.0 / std::ceil(1.0 / (0.9 * solve::guardLimit(sys, *rk4, 1.0).dt));
  struct Nothing : solve::Observer {
    void record(double, const system::System&) override {}
  } none;
  solve::runDynamics(sys, x, *rk4, dt, 1.0, 1L << 40, none);
  sys.rhs(1.0, x, d);  // the lines' nodes where the run left them
}

}  // namespace

TEST(LocalEulerCases, TwoResolutionsOfOneChainAgreeAtRestAndWhenTheFairleadMoves) {
  // MoorDyn's local_euler check on its duplicated.txt ("Duplicated line with different
  // resolutions"), on a farm of ours with its numbers: two 760 m chains from one anchor at
  // (700, 0, -200) to one fairlead at the surface, in 76 and 152 segments; node i of the first
  // and node 2i of the second within 1e-4 of the length (in x and z) at rest and after the
  // fairlead moved 1 m towards the anchor in 1 s (MoorDyn's tolerance; its scheme, local
  // Euler, aside: rk4 at its stable step here).
  const auto spec = localEulerChains(R"(
bodies: {vessel: {position: [0, 0, 0], motion: {type: tow, velocity: [-1, 0, 0, 0, 0, 0]}}}
points:
  A: {type: fixed, position: [700, 0, -200]}
  F: {type: body, body: vessel, position: [0, 0, 0]}
lines:
  L1: {type: chain, length: 760, segments: 76, end_a: A, end_b: F}
  L2: {type: chain, length: 760, segments: 152, end_a: A, end_b: F}
)", 200.0);
  system::System sys(spec);
  VecX x = sys.initialState();
  auto apart = [&]() {
    double worst = 0.0;
    for (int i = 0; i <= 76; ++i) {
      const Vec3 a = sys.lines()[0].nodePosition(i), b = sys.lines()[1].nodePosition(2 * i);
      worst = std::max(worst, std::hypot(a.x() - b.x(), a.z() - b.z()));
    }
    return worst / 760.0;
  };
  ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double at_rest = apart();
  EXPECT_LE(at_rest, 1e-4);
  settleAndRunOneSecond(sys, x, spec);
  const double moved = apart();
  EXPECT_LE(moved, 1e-4);
  EXPECT_NEAR(sys.lines()[0].nodePosition(76).x(), -1.0, 1e-9) << "the fairlead went 1 m";
  std::printf("duplicated chains: %.3g of the length apart at rest, %.3g after 1 s\n", at_rest, moved);
}

TEST(LocalEulerCases, AChainHungInTwoUnequalHalvesKeepsItsJointOnTheMiddle) {
  // MoorDyn's local_euler check on its hanging.txt ("Hanging split line"), on a farm of ours
  // with its numbers: two 380 m chain halves, 76 and 152 segments, from points at x = -350 and
  // 350 at the surface to a free joint; the ends move towards each other at 1 m/s for 1 s: the
  // joint stays within 0.1 m of x = 0 (MoorDyn's tolerance), the halves differing only in
  // their segment count.
  const auto spec = localEulerChains(R"(
bodies:
  left: {position: [0, 0, 0], motion: {type: tow, velocity: [1, 0, 0, 0, 0, 0]}}
  right: {position: [0, 0, 0], motion: {type: tow, velocity: [-1, 0, 0, 0, 0, 0]}}
points:
  P1: {type: body, body: left, position: [-350, 0, 0]}
  P2: {type: body, body: right, position: [350, 0, 0]}
  J: {type: free, position: [0, 0, -140]}
lines:
  L1: {type: chain, length: 380, segments: 76, end_a: P1, end_b: J}
  L2: {type: chain, length: 380, segments: 152, end_a: P2, end_b: J}
)", 1000.0);
  system::System sys(spec);
  VecX x = sys.initialState();
  settleAndRunOneSecond(sys, x, spec);
  const double joint = sys.lines()[0].nodePosition(76).x();
  EXPECT_LT(std::abs(joint), 0.1);
  std::printf("hanging halves: the joint at x = %.3g m after 1 s\n", joint);
}

TEST(PendulumValidation, MoorDynsPendulumKeepsItsLengthItsBeatAndItsAmplitude) {
  // MoorDyn's pendulum check (tests/pendulum.cpp on its pendulum.txt), on a farm of ours with
  // its numbers: a 1e5 kg mass on a neutrally buoyant 100.5 m line (EA 1e9, zeta 0.01, no drag)
  // from a fixed point, let go 10 m to the side and 100 m down. Over five periods T = 2 pi
  // sqrt(l0 / g): its distance from the fixed point within 1 % of l0 at every step, its turning
  // points at i T / 2 within 0.025 T, and each swing's reach within 1 % of the 10 m it started
  // at (MoorDyn's tolerances; from the deck's positions, as its check runs).
  const auto spec = massOnALine(1.0e5, Vec3(10, 0, -100), 0.0, false);
  system::System sys(spec);
  VecX x = sys.initialState();
  const double x0 = 10.0, l0 = std::hypot(10.0, 100.0), T = 2.0 * kPi / std::sqrt(9.80665 / l0);
  struct Swing : solve::Observer {
    double l0 = 0.0, worst_length = 0.0, last_x = 0.0, last_v = 0.0;
    std::vector<double> turn_t, turn_x;
    void record(double t, const system::System& s) override {
      const Vec3 p = s.pointPosition(1);
      worst_length = std::max(worst_length, std::abs(p.norm() - l0) / l0);
      const double v = p.x() - last_x;
      if (t > 0.0 && last_v != 0.0 && (v > 0.0) != (last_v > 0.0)) turn_t.push_back(t), turn_x.push_back(last_x);
      if (t > 0.0) last_v = v;
      last_x = p.x();
    }
  } swing;
  swing.l0 = l0, swing.last_x = x0;
  auto rk4 = solve::makeIntegrator("rk4");
  const double dt = T / 100000.0;  // below the line's axial limit (0.6 ms); the turning points to T / 1e5
  solve::runDynamics(sys, x, *rk4, dt, 5.0 * T, 1, swing);
  EXPECT_LE(swing.worst_length, 0.01);
  ASSERT_GE(swing.turn_t.size(), 9u);  // ten half swings, the last at the run's end
  for (std::size_t i = 0; i < swing.turn_t.size(); ++i) {
    EXPECT_NEAR(swing.turn_t[i], (i + 1) * 0.5 * T, 0.025 * T) << "turning point " << i + 1;
    EXPECT_NEAR(std::abs(swing.turn_x[i]), x0, 0.01 * x0) << "turning point " << i + 1;
  }
  std::printf("pendulum: length within %.3g, %zu turning points, the last at %.5g T reaching %.5g m\n",
              swing.worst_length, swing.turn_t.size(), swing.turn_t.back() / T, std::abs(swing.turn_x.back()));
}
