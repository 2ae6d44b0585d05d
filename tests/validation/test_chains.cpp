// The three quasi-static chains of MoorDyn's validation against OrcaFlex (MoorDyn's tests) in 50,
// 200 and 600 m of water: static fairlead and anchor tensions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "model/Catenary.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

struct ChainCase {
  const char* name;
  double depth, anchor_x, length;
  int segments;
  double fairlead_kN, anchor_kN;  // OrcaFlex static values
};

void PrintTo(const ChainCase& c, std::ostream* os) { *os << c.name; }

system::FarmSpec chainSpec(const ChainCase& c) {
  system::FarmSpec s;
  s.environment.depth = c.depth;
  s.environment.water_density = 1025.0;
  s.environment.gravity = 9.80665;
  s.environment.seabed.stiffness = 1.0e5;
  s.environment.seabed.damping = 1.0e4;
  s.environment.seabed.friction = 0.5;
  model::LineType t;
  t.name = "chain";
  t.diameter = 0.252;
  t.mass_per_length = 390.0;
  t.EA = 1.674e9;
  t.BA = -1.0;
  t.Cd = 1.37;
  t.Ca = 1.0;
  t.CdAx = 0.64;
  t.CaAx = 0.0;
  s.line_types.push_back(t);
  model::Point anchor, fair;
  anchor.name = "anchor";
  anchor.position = Vec3(c.anchor_x, 0.0, -c.depth);
  fair.name = "fairlead";
  fair.position = Vec3(0.0, 0.0, 0.0);
  s.points = {anchor, fair};
  system::LineSpec l;
  l.name = c.name;
  l.type = 0;
  l.length = c.length;
  l.segments = c.segments;
  l.end_a = 0;
  l.end_b = 1;
  s.lines.push_back(l);
  return s;
}

}  // namespace

class QuasiStaticChain : public ::testing::TestWithParam<ChainCase> {};

TEST_P(QuasiStaticChain, StaticTensionsWithinTwoPercentOfOrcaFlex) {
  const ChainCase c = GetParam();
  const auto spec = chainSpec(c);
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  st.tolerance = 1e-5;
  const auto r = solve::solveStatics(sys, x, st, nullptr);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double fair = sys.endTension(0, true) / 1e3, anchor = sys.endTension(0, false) / 1e3;
  RecordProperty("fairlead_kN", std::to_string(fair));
  RecordProperty("anchor_kN", std::to_string(anchor));
  EXPECT_NEAR(fair, c.fairlead_kN, 0.02 * c.fairlead_kN);
  EXPECT_NEAR(anchor, c.anchor_kN, 0.02 * c.anchor_kN);
}

INSTANTIATE_TEST_SUITE_P(
    OrcaFlex, QuasiStaticChain,
    ::testing::Values(ChainCase{"WD0050", 50.0, 400.0, 410.0, 41, 991.6, 826.2},
                      ChainCase{"WD0200", 200.0, 700.0, 760.0, 76, 2065.4, 1402.2},
                      ChainCase{"WD0600", 600.0, 1500.0, 1700.0, 170, 5232.6, 3244.2}),
    [](const auto& info) { return std::string(info.param.name); });

namespace {

/// The largest change of the anchor tension from its static value over a 2 s RK2 run at `dt`,
/// relative to the static value. The chain is in equilibrium, so a stable step keeps it still.
/// `friction_axial`: the seabed's friction along the chain (NaN: the same as across, 0.5).
double anchorDrift(double dt, double friction_axial = std::numeric_limits<double>::quiet_NaN()) {
  auto spec = chainSpec(ChainCase{"WD0050", 50.0, 400.0, 410.0, 41, 0.0, 0.0});
  spec.environment.seabed.friction_axial = friction_axial;
  system::System sys(spec);
  VecX x = sys.initialState();
  system::StaticsSpec st;
  st.tolerance = 1e-6;
  EXPECT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  struct Drift : solve::Observer {
    double start = -1.0, worst = 0.0;
    void record(double, const system::System& s) override {
      const double t = s.endTension(0, false);
      if (start < 0.0) start = t;
      worst = std::max(worst, std::abs(t - start) / start);
    }
  } drift;
  auto rk2 = solve::makeIntegrator("rk2");
  try {
    solve::runDynamics(sys, x, *rk2, dt, 2.0, std::max(1L, std::lround(0.05 / dt)), drift);
  } catch (const NumericalError&) {
    return std::numeric_limits<double>::infinity();  // the instability monitor stopped it
  }
  return drift.worst;
}

}  // namespace

// The 50 m chain rests on a seabed with friction 0.5 and is critically damped (BA = -1).
// Regularised friction is a damper mu N / friction_velocity on every resting node, and it adds
// to the axial mode's damping: the stable-step estimate must count it. Run just below the
// estimate the chain stays still; just above it the fast mode grows until friction saturates
// and locks the chain in a shifted state (first found side by side with MoorDyn, whose
// softer friction lets it run this deck at 3 ms).
TEST(QuasiStaticChain, SeabedFrictionEntersTheStableStep) {
  const auto spec = chainSpec(ChainCase{"WD0050", 50.0, 400.0, 410.0, 41, 0.0, 0.0});
  // The guard on the chain at rest: friction's damping sets rk2's limit (solve/Stability.hpp).
  auto limitFor = [](const system::FarmSpec& s) {
    system::System sys(s);
    VecX x = sys.initialState(), d(x.size());
    EXPECT_TRUE(solve::solveStatics(sys, x, s.statics, nullptr).converged);
    sys.rhs(0.0, x, d);
    return solve::guardLimit(sys, *solve::makeIntegrator("rk2"), 2.0);
  };
  const auto est = limitFor(spec);
  RecordProperty("estimate_s", std::to_string(est.dt));
  EXPECT_NE(est.what.find("seabed friction"), std::string::npos) << est.what;
  // Without friction the same chain's limit is the critically damped axial mode.
  auto frictionless = spec;
  frictionless.environment.seabed.friction = 0.0;
  EXPECT_LT(est.dt, 0.5 * limitFor(frictionless).dt);
  // Friction along the line twice that across it: the damper is the larger one's, so the
  // limit falls (about in proportion, friction's damping being what sets it).
  auto rough_along = spec;
  rough_along.environment.seabed.friction_axial = 1.0;
  const auto rough = limitFor(rough_along);
  EXPECT_LT(rough.dt, 0.7 * est.dt);
  // Stable: the chain creeps by about 1e-5 in 2 s (the statics tolerance's residual), so 1e-4
  // leaves room; unstable: at 1.05 x the limit the fast mode grows until friction saturates
  // and locks the chain 0.23 % off (measured before the monitor), or the monitor stops it:
  // 1e-3 (0.1 %) separates the two.
  EXPECT_LT(anchorDrift(0.9 * est.dt), 1e-4);
  EXPECT_GT(anchorDrift(1.05 * est.dt), 1e-3);
  // The same about the limit with the rougher friction along the chain, which is the one
  // that damps its axial mode: the isotropic limit (est) would run it unstable.
  EXPECT_LT(anchorDrift(0.9 * rough.dt, 1.0), 1e-4);
  EXPECT_GT(anchorDrift(1.05 * rough.dt, 1.0), 1e-3);
  EXPECT_GT(anchorDrift(0.9 * est.dt, 1.0), 1e-3);
}

namespace {

/// MoorDyn's lines.txt (the OC3-Hywind spar's three chains, its fairleads held) as a farm of
/// ours; `first_fairlead` replaces the first fairlead's point (with what it needs: a body).
system::FarmSpec oc3Chains(const std::string& first_fairlead = "F1: {type: fixed, position: [5.2, 0, -70]}") {
  return io::readFarm(testfarms::writeTmp("oc3_chains.yaml", R"(
environment: {depth: 320, water_density: 1025, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
line_types:
  main: {diameter: 0.09, mass_per_length: 77.7066, EA: 384.243e6, BA: -0.8, Cd: 1.6, Ca: 1.0, CdAx: 0.1, CaAx: 0.0}
points:
  A1: {type: fixed, position: [853.87, 0, -320]}
  A2: {type: fixed, position: [-426.94, 739.47, -320]}
  A3: {type: fixed, position: [-426.94, -739.47, -320]}
  F2: {type: fixed, position: [-2.6, 4.5, -70]}
  F3: {type: fixed, position: [-2.6, -4.5, -70]}
  )" + first_fairlead + R"(
lines:
  L1: {type: main, length: 902.2, segments: 20, end_a: A1, end_b: F1}
  L2: {type: main, length: 902.2, segments: 20, end_a: A2, end_b: F2}
  L3: {type: main, length: 902.2, segments: 20, end_a: A3, end_b: F3}
statics: {tolerance: 1.0e-6}
)"));
}

/// The initial solve, then 0.5 s at the deck's scheme and step (RK2, 2 ms): the system's
/// read-outs are then those of t = 0.5 s. False when the solve does not converge.
bool settleAndRunHalfASecond(system::System& sys, const system::FarmSpec& spec) {
  VecX x = sys.initialState();
  if (!solve::solveStatics(sys, x, spec.statics, nullptr).converged) return false;
  struct Nothing : solve::Observer {
    void record(double, const system::System&) override {}
  } none;
  auto rk2 = solve::makeIntegrator("rk2");
  solve::runDynamics(sys, x, *rk2, 0.002, 0.5, 1L << 40, none);
  VecX d(x.size());
  sys.rhs(0.5, x, d);
  return true;
}

}  // namespace

TEST(Oc3, MoorDynsMinimalCheckANodeOfTheSecondLineHalfASecondAfterStatics) {
  // MoorDyn's minimal check (tests/minimal.cpp on its lines.txt, the OC3-Hywind spar's three
  // chains), on a farm of ours with its numbers: 0.5 s after the initial solve, the second
  // line's middle node (10 of 20 segments) at (-203.22, 351.98, -273.62) m with the mean of its
  // two segments' tension vectors (367382, -636317, 220304) N, each component within 1 %
  // (MoorDyn's numbers and tolerance), the fairleads held.
  const auto spec = oc3Chains();
  system::System sys(spec);
  ASSERT_TRUE(settleAndRunHalfASecond(sys, spec));
  const model::Line& line = sys.lines()[1];
  const Vec3 p = line.nodePosition(10);
  auto along = [&](int s) {  // segment s's tension vector, from its node towards the next
    const Vec3 dir = (line.nodePosition(s + 1) - line.nodePosition(s)).normalized();
    return Vec3(line.segmentTension(s) * dir);
  };
  const Vec3 ten = 0.5 * (along(9) + along(10));
  const Vec3 p_md(-203.22, 351.98, -273.62), t_md(367382.06, -636317.09, 220304.04);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p[c], p_md[c], 0.01 * std::abs(p_md[c])) << "position " << c;
    EXPECT_NEAR(ten[c], t_md[c], 0.01 * std::abs(t_md[c])) << "tension " << c;
  }
  std::printf("OC3 line 2 node 10: (%.2f, %.2f, %.2f) m, (%.0f, %.0f, %.0f) N\n", p.x(), p.y(), p.z(), ten.x(), ten.y(),
              ten.z());
}

TEST(Oc3, MoorDynsSurgingFairleadPullsAsItsCheck) {
  // MoorDyn's other check on lines.txt (tests/test_minimal.py): from the initial solve, the
  // first fairlead moves at 0.1 m/s in surge for 0.5 s, the others held; the x-force of the
  // lines on it is then 7.2e5 N within 1 % (MoorDyn's number and tolerance). Here the fairlead
  // rides a towed body (the tow starts at the speed, as MoorDyn's coupled point does). At rest
  // it is 7.266e5 N; the 5 cm towards the anchor slacken it by 0.16 % (measured).
  const auto spec = oc3Chains(R"(F1: {type: body, body: V, position: [0, 0, 0]}
bodies:
  V: {position: [5.2, 0, -70], motion: {type: tow, velocity: [0.1, 0, 0, 0, 0, 0]}})");
  system::System sys(spec);
  ASSERT_TRUE(settleAndRunHalfASecond(sys, spec));
  int f1 = 0;
  while (spec.points[f1].name != "F1") ++f1;
  const double fx = sys.pointForce(f1).x();
  EXPECT_NEAR(sys.pointPosition(f1).x(), 5.25, 1e-9);  // 0.05 m out
  EXPECT_NEAR(fx, 7.2e5, 0.01 * 7.2e5);
  std::printf("OC3 fairlead 1 surging at 0.1 m/s: Fx %.0f N at 0.5 s\n", fx);
}
