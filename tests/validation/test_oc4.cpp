// OC4-DeepCwind mooring at rest (OpenFAST's r-test decks; the OC4 definition report, NREL/TP-5000-60601): fairlead tension against an elastic catenary
// that this test solves itself (Irvine's equations, by nested bisection: independent of the
// library's Newton solver), against MoorDyn's published 1.10858 MN, and the linearised surge
// and heave stiffness against the OC4 definition report.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFarms.hpp"
#include "model/Catenary.hpp"
#include "solve/Segments.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

constexpr double kSpanX = 796.7318;  // |(418.8, 725.383) - (20.434, 35.393)| [m]
constexpr double kSpanZ = 186.0;     // -14 - (-200) [m]

/// Fairlead tension of an elastic catenary with touchdown and no friction (Irvine).
double irvineFairleadTension(double L, double w, double EA, double l, double h) {
  auto bisect = [](auto f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // For a given H, the vertical span equation fixes V (it increases with V).
  auto vFor = [&](double H) {
    return bisect([&](double V) {
      return (H / w) * (std::sqrt(1.0 + (V / H) * (V / H)) - 1.0) + V * V / (2.0 * EA * w) - h;
    }, 0.0, w * L);
  };
  const double H = bisect([&](double H) {
    const double V = vFor(H);
    return (L - V / w) + (H / w) * std::asinh(V / H) + H * L / EA - l;
  }, 1.0, 1e8);
  const double V = vFor(H);
  return std::hypot(H, V);
}

struct Relaxed {
  system::System sys;
  VecX x;
};

Relaxed relax(system::FarmSpec spec) {
  Relaxed r{system::System(spec), {}};
  r.x = r.sys.initialState();
  system::StaticsSpec st;
  st.tolerance = 1e-6;
  const auto res = solve::solveStatics(r.sys, r.x, st, nullptr);
  EXPECT_TRUE(res.converged) << res.residual;
  VecX d(r.x.size());
  r.sys.rhs(0.0, r.x, d);
  return r;
}

Vec3 mooringForce(const system::System& sys) {
  Vec3 f = Vec3::Zero();
  for (int p = 0; p < static_cast<int>(sys.points().size()); ++p)
    if (sys.points()[p].kind == model::PointKind::Coupled) f += sys.pointForce(p);
  return f;
}

}  // namespace

TEST(OC4Validation, FairleadTensionMatchesElasticCatenaryAndMoorDyn) {
  const auto spec = testfarms::oc4Spec(20);
  const auto r = relax(spec);
  const double w = r.sys.lines()[0].wetWeightPerLength();
  const double catenary = irvineFairleadTension(835.35, w, 7.536e8, kSpanX, kSpanZ);
  // The test's own catenary agrees with the published no-friction value 1.1054 MN.
  EXPECT_NEAR(catenary, 1.1054e6, 0.001 * 1.1054e6);
  for (int k = 0; k < 3; ++k) {
    const double t = r.sys.endTension(k, true);
    // Issue tolerances: 0.5 % of the catenary (a 20-segment lumped line sits ~0.15 % low:
    // its end node carries half a segment of chain the catenary spreads continuously) and
    // 1 % of MoorDyn-F's relaxed 1.10858 MN.
    EXPECT_NEAR(t, catenary, 0.005 * catenary) << "line " << k;
    EXPECT_NEAR(t, 1.10858e6, 0.01 * 1.10858e6) << "line " << k;
  }
  // The library's Newton catenary agrees with the test's bisection to 1e-6.
  model::CatenaryProblem cp{kSpanX, kSpanZ, 835.35, w, 7.536e8, true, 0.0};
  const auto sol = model::solveCatenary(cp);
  ASSERT_TRUE(sol.converged);
  EXPECT_NEAR(std::hypot(sol.H, sol.V), catenary, 1e-6 * catenary);
  // The vertical load of the mooring on the platform is about 3 x 631 kN (the OC4 definition report).
  EXPECT_NEAR(-mooringForce(r.sys).z(), 3 * 631e3, 0.01 * 3 * 631e3);
}

TEST(OC4Validation, SurgeAndHeaveStiffnessMatchTheDefinitionReport) {
  // Central differences of the static mooring force over +-1 m offsets: the force is smooth in
  // the offset, so the O(delta^2) error is far below the 3 % tolerance of the issue.
  // The stiffness depends on how finely the touchdown region is resolved: measured here, with
  // 20 segments (42 m each) K11 / K33 sit 3.5 % / 5.8 % above the catenary's 7.085e4 / 1.914e4,
  // with 40 segments 0.2 % / 1.7 %, with 80 segments 0.1 % / 0.2 %. The check uses 40 segments
  // and asserts that refining further moves towards the published values.
  const double delta = 1.0;
  auto stiffness = [&](int segments) {
    auto forceAt = [&](const Vec3& offset) {
      auto spec = testfarms::oc4Spec(segments);
      spec.platforms[0].origin += offset;
      return mooringForce(relax(spec).sys);
    };
    const double k11 = -(forceAt({delta, 0, 0}).x() - forceAt({-delta, 0, 0}).x()) / (2 * delta);
    const double k33 = -(forceAt({0, 0, delta}).z() - forceAt({0, 0, -delta}).z()) / (2 * delta);
    return std::pair<double, double>(k11, k33);
  };
  const auto [k11, k33] = stiffness(40);
  EXPECT_NEAR(k11, 7.08e4, 0.03 * 7.08e4);
  EXPECT_NEAR(k33, 1.91e4, 0.03 * 1.91e4);
  const auto [k11_fine, k33_fine] = stiffness(80);
  EXPECT_LT(std::abs(k11_fine - 7.08e4), std::abs(k11 - 7.08e4));
  EXPECT_LT(std::abs(k33_fine - 1.91e4), std::abs(k33 - 1.91e4));
  RecordProperty("K11_40", std::to_string(k11));
  RecordProperty("K33_40", std::to_string(k33));
}

TEST(OC4Validation, TheSegmentEstimateFollowsTheCatenary) {
  // solve/Segments.hpp: the error of a line's static end tensions at N segments, estimated from
  // a solve at 2N, against the elastic catenary itself: the anchor end carries H (the chain
  // lies on a frictionless seabed there), the fairlead hypot(H, V). Measured 1.07x at 10
  // segments and 1.33x at 20 (the lumped line's top segment sits half a segment below the
  // fairlead, an error that falls 4-fold per doubling); the claim is the pilot's, within 2x.
  // Where the estimate is above the target the suggested count meets it.
  const double target = 1e-3;
  for (int n : {10, 20}) {
    auto spec = testfarms::oc4Spec(n);
    spec.statics.tolerance = 1e-6;  // tensions settled far below the differences measured
    const auto r = relax(spec);
    const double w = r.sys.lines()[0].wetWeightPerLength();
    const auto cat = model::solveCatenary({kSpanX, kSpanZ, 835.35, w, 7.536e8, true, 0.0});
    ASSERT_TRUE(cat.converged);
    auto actualError = [&](const system::System& sys) {
      const double da = sys.reportedTension(0, false) - cat.H, db = sys.reportedTension(0, true) - std::hypot(cat.H, cat.V);
      return std::hypot(da, db) / std::hypot(cat.H, std::hypot(cat.H, cat.V));
    };
    const auto estimates = solve::estimateSegments(spec, r.sys, target);
    ASSERT_EQ(estimates.size(), 1u);
    const solve::SegmentEstimate& e = estimates[0];
    EXPECT_EQ(e.segments, n);
    const double actual = actualError(r.sys);
    EXPECT_GT(e.error / actual, 0.5) << n << " segments: estimate " << e.error << ", actual " << actual;
    EXPECT_LT(e.error / actual, 2.0) << n << " segments: estimate " << e.error << ", actual " << actual;
    EXPECT_EQ(e.suggested > 0, e.error > target);
    if (e.suggested > 0) {
      auto finer = testfarms::oc4Spec(e.suggested);
      finer.statics.tolerance = 1e-6;
      EXPECT_LE(actualError(relax(finer).sys), target) << e.suggested << " segments";
    }
  }
}
