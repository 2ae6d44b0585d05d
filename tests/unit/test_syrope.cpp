// The Syrope model of a polyester rope (model/Syrope.hpp): its curves against their closed
// forms, a rope loaded, unloaded and reloaded slowly against its working curves with its memory,
// the guard's flow mode of a one-segment rope, and MoorDyn's own check of the model
// (tests/syrope.cpp of MoorDyn v2.7.1) on a deck of ours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "model/Syrope.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

// A polyester rope's original working curve: tension [N] against total strain, every other row
// of MoorDyn's tests/Mooring/syrope/owc.dat (MBL 8.68 MN), from zero tension.
const std::vector<double> kStrain = {0.0,       0.00413793, 0.00827586, 0.0124138, 0.0165517, 0.0206897, 0.0248276,
                                     0.0289655, 0.0331034,  0.0372414,  0.0413793, 0.0455172, 0.0496552, 0.0537931,
                                     0.057931};
const std::vector<double> kTension = {0.0,        330952.0,  616510.0,  866556.0,  1.09097e6, 1.29964e6, 1.50245e6,
                                      1.70927e6,  1.93e6,    2.1745e6,  2.45267e6, 2.77439e6, 3.14954e6, 3.588e6,
                                      4.09965e6};
constexpr double kAlpha = 1.53e8, kBeta = 23.12;  // EA_d = alpha + beta T_mean (MoorDyn's decks)

model::LineType rope(model::WorkingCurve::Shape shape, double k1, double k2, bool stiffness = false) {
  model::LineType t;
  t.name = "poly";
  t.diameter = 0.203;
  t.mass_per_length = 40.0;
  t.EA_table = core::Curve(kStrain, kTension);
  t.EA_dynamic = kAlpha;
  t.EA_dynamic_slope = kBeta;
  t.BA = 2.0e6;
  t.BA_dynamic = 1.0e5;
  t.working_curve.shape = shape;
  (stiffness ? t.working_curve.stiffness : t.working_curve.unloaded_fraction) = k1;
  t.working_curve.curvature = k2;
  return t;
}

/// The original curve's strain at tension T, by the table (linear between its rows).
double owcStrain(double T) {
  std::size_t k = 0;
  while (k + 2 < kTension.size() && T > kTension[k + 1]) ++k;
  return kStrain[k] + (T - kTension[k]) * (kStrain[k + 1] - kStrain[k]) / (kTension[k + 1] - kTension[k]);
}
double owcTension(double e) {
  std::size_t k = 0;
  while (k + 2 < kStrain.size() && e > kStrain[k + 1]) ++k;
  return std::max(0.0, kTension[k] + (e - kStrain[k]) * (kTension[k + 1] - kTension[k]) / (kStrain[k + 1] - kStrain[k]));
}
double dynamicStrain(double T) { return std::log1p(kBeta * T / kAlpha) / kBeta; }

}  // namespace

TEST(Syrope, TheStaticBranchsTensionIsTheInverseOfItsCurvesEveryShape) {
  // On every curve the static branch's strain is z(T) = eps(T) - D(T), D(T) = ln(1 + beta T /
  // alpha) / beta the dynamic branch's stretch carrying T. T_m(z) inverts it: for each shape,
  // T_m(z(T)) = T on the working curve of Tmax (T < Tmax) and on the original curve beyond,
  // T_m's slope is dT/dz (central differences), and T_m is continuous where the two curves meet.
  using Shape = model::WorkingCurve::Shape;
  struct Case {
    const char* name;
    model::LineType type;
  };
  const std::vector<Case> cases = {{"linear, k1 = 0.25", rope(Shape::kLinear, 0.25, 0.0)},
                                   {"linear, stiffness 1.25e8 N", rope(Shape::kLinear, 1.25e8, 0.0, true)},
                                   {"quadratic", rope(Shape::kQuadratic, 0.25, 1.0)},
                                   {"quadratic, k2 < 0", rope(Shape::kQuadratic, 0.25, -0.5)},
                                   {"exponential", rope(Shape::kExponential, 0.2, 1.5)}};
  // A curve as stiff as the dynamic branch leaves T_m(z) undefined, and the reader refuses it:
  // the quadratic curve (k2 = 1) is 2 Tmax / span steep at its top, span = 0.75 eps_max(Tmax),
  // 2.7 x the original curve's first slope (8.0e7 N) for a small Tmax: a new rope (no history)
  // is refused, one that has known 1.3886 MN is not.
  const char* stiff = "";
  const double first = model::SyropeCurves(cases[2].type).firstStiffPlace(0.0, &stiff);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 1.0e6) << stiff;
  EXPECT_LT(model::SyropeCurves(cases[2].type).firstStiffPlace(1.3886e6, &stiff), 0.0) << stiff;
  for (const Case& c : cases) {
    const model::SyropeCurves s(c.type);
    const char* what = "";
    ASSERT_LT(s.firstStiffPlace(1.3886e6, &what), 0.0) << c.name << ": " << what;
    for (const double tmax : {1.3886e6, 2.0e6, 2.5e6}) {
      const model::SyropeCurves::Working w = s.working(tmax);
      const double z_max = s.originalSlowStrain(tmax);
      EXPECT_NEAR(w.eps_max, owcStrain(tmax), 1e-15) << c.name;
      for (int j = 1; j <= 40; ++j) {
        const double T = tmax * j / 40.0 * (j == 40 ? 1.0 : 0.999);  // the working curve, up to Tmax
        const double z = s.slowStrain(T, w);
        double slope = 0.0;
        // Newton's iteration to the last bits of T: 1e-12 of Tmax is a thousand roundings.
        EXPECT_NEAR(s.meanTension(z, z_max, w, &slope), T, 1e-12 * tmax) << c.name << " Tmax " << tmax << " T " << T;
        // The total strain there is eps_min + span xi(T), the closed form of the shape's inverse.
        EXPECT_NEAR(s.restTension(z + dynamicStrain(T), w), T, 1e-9 * tmax) << c.name;
        if (j < 40 && j > 1) {
          const double h = 1e-9;  // central differences: error h^2 T''' ~ 1e-7 of the slope
          const double fd = (s.meanTension(z + h, z_max, w) - s.meanTension(z - h, z_max, w)) / (2.0 * h);
          EXPECT_NEAR(slope, fd, 1e-5 * fd) << c.name << " Tmax " << tmax << " T " << T;
        }
      }
      // Beyond Tmax the original curve, and no step where they meet.
      for (const double T : {tmax * 1.01, tmax * 1.3, 3.9e6}) {
        const double z = owcStrain(T) - dynamicStrain(T);
        EXPECT_NEAR(s.meanTension(z, z_max, w), T, 1e-12 * T) << c.name;
      }
      EXPECT_NEAR(s.meanTension(z_max * (1.0 - 1e-13), z_max, w), s.meanTension(z_max, z_max, w), 1e-6 * tmax) << c.name;
      // Below the working curve's zero the branch is slack.
      EXPECT_EQ(s.meanTension(w.eps_min - 1e-6, z_max, w), 0.0) << c.name;
    }
  }
}

namespace {

struct RopeLog : solve::Observer {
  std::vector<double> t, tension;
  void record(double time, const system::System& sys) override {
    t.push_back(time);
    tension.push_back(sys.lines()[0].segmentTension(0));
  }
};

/// One 1 m segment between a fixed anchor and a ship moved by `rows` (surge against time), the
/// rope's line type given in `type`, run with rk4 at dt; tensions every `every` steps.
RopeLog runRope(const std::string& type, const std::string& rows, const std::string& line_extra, double duration, double dt,
                long every) {
  const std::string farm = "environment: {depth: 100, water_density: 0, gravity: 0}\nline_types:\n  poly: {" + type +
                           "}\nbodies:\n  ship: {position: [0, 0, 0], motion: {type: table, rows: [" + rows +
                           "]}}\npoints:\n  A: {type: fixed, position: [0, 0, -10]}\n"
                           "  F: {type: body, body: ship, position: [1.0, 0, -10]}\nlines:\n"
                           "  L: {type: poly, length: 1.0, segments: 1, end_a: A, end_b: F" + line_extra +
                           "}\nstatics: {enabled: false}\n";
  const auto spec = io::readFarm(testfarms::writeTmp("syrope.yaml", farm));
  system::System sys(spec);
  VecX x = sys.initialState();
  RopeLog log;
  auto rk4 = solve::makeIntegrator("rk4");
  solve::runDynamics(sys, x, *rk4, dt, duration, every, log);
  return log;
}

std::string owcTable() {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < kStrain.size(); ++i) s << (i ? ", " : "") << "[" << kStrain[i] << ", " << kTension[i] << "]";
  return "[" + s.str() + "]";
}

}  // namespace

TEST(Syrope, ASlowCycleFollowsItsWorkingCurvesAndRemembersItsLargestLoad) {
  // A new rope (no history: it starts on its original curve at 1 % strain) loaded slowly to
  // 2 %, unloaded to 1.2 %, reloaded to 2 % and on to 2.6 %, unloaded to 1.2 % again, each
  // ramp over 200 s. At every instant its tension is the quasi-static one of its curves, by
  // the closed forms here: the original curve while the strain is at its largest yet, else the
  // working curve (linear, k1 = 0.25) of the largest tension yet, Tmax. The first unloading
  // follows the curve of 1.30 MN, the second that of 1.61 MN: 0.16 MN apart at 1.5 % strain.
  const std::string type = "diameter: 0.203, mass_per_length: 40, EA: " + owcTable() +
                           ", BA: 2.0e6, EA_dynamic: 1.53e8, EA_dynamic_slope: 23.12, BA_dynamic: 1.0e5, "
                           "working_curve: {shape: linear, unloaded_fraction: 0.25}";
  const std::vector<std::pair<double, double>> path = {{0, 0.01}, {200, 0.02}, {400, 0.012}, {600, 0.02},
                                                       {680, 0.026}, {880, 0.012}, {1000, 0.012}};
  std::string rows;
  for (const auto& [t, e] : path) rows += (rows.empty() ? "" : ", ") + ("[" + std::to_string(t) + ", " + std::to_string(e) + ", 0, 0, 0, 0, 0]");
  const auto log = runRope(type, rows, "", 1000.0, 5e-3, 200);
  auto strainAt = [&](double t) {
    std::size_t k = 0;
    while (k + 2 < path.size() && t > path[k + 1].first) ++k;
    return path[k].second + (t - path[k].first) / (path[k + 1].first - path[k].first) * (path[k + 1].second - path[k].second);
  };
  auto quasiStatic = [&](double e, double tmax) {
    const double eps_max = owcStrain(tmax), eps_min = 0.25 * eps_max;  // k1 from the table's first strain, 0
    if (e >= eps_max) return owcTension(e);
    return e <= eps_min ? 0.0 : tmax * (e - eps_min) / (eps_max - eps_min);
  };
  double tmax = owcTension(0.01), worst = 0.0, apart = 0.0;
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    const double e = strainAt(log.t[i]);
    tmax = std::max(tmax, owcTension(e) * (e >= owcStrain(tmax) ? 1.0 : 0.0));
    const double expected = quasiStatic(e, tmax);
    worst = std::max(worst, std::abs(log.tension[i] - expected));
    if (log.t[i] > 680.0 && std::abs(e - 0.015) < 1e-4) apart = std::abs(expected - quasiStatic(e, owcTension(0.02)));
  }
  EXPECT_NEAR(tmax, owcTension(0.026), 1.0);
  EXPECT_GT(apart, 1.5e5);  // the two unloadings are on different curves
  // The branches lag the stretch (rate r = 4e-5 /s): the dashpots carry ~BA r = 80 N, and the
  // static branch trails its curve by (BA + BA_d) r / (EA_1 + EA_2) ~ 3e-7 in strain, ~60 N on
  // the original curve (measured: 140 N at the corners of the path, where the rate jumps). 500 N
  // is 2e-4 of the 2.4 MN peak and 1/500 of the curves' difference.
  EXPECT_LT(worst, 500.0);
}

TEST(Syrope, TheGuardHoldsTheFlowOfAOneSegmentRopeAtItsLimit) {
  // A rope of one segment between its attachments has no node of its own, but the flow between
  // its branches is a mode of its own: with the ends held, (BA + BA_d) e1' = -(EA_1 + EA_2) e1
  // + ..., lambda = -(EA_1 + EA_2) / (BA + BA_d). With no static damping (BA 0) it is fast:
  // 2.0e3 /s here, and rk2 is stable while dt |lambda| <= 2. The guard's step must be that
  // limit (before, a one-segment line had no mode and the guard allowed any step), a run just
  // inside it stays put, one just outside blows up. A viscoelastic rope (EA_1 and EA_2 exact:
  // no mean-load slope) and a Syrope rope (the guard bounds EA_1 by its curves' stiffest).
  const double ea = 1.424e8, ea2 = 1.586e8, bad = 1.5e5, ea1 = ea2 * ea / (ea2 - ea);
  const double lambda = (ea1 + ea2) / bad;
  const std::string visco = "diameter: 0.1438, mass_per_length: 22.42, EA: 1.424e8, BA: 0, EA_dynamic: 1.586e8, "
                            "BA_dynamic: 1.5e5";
  const std::string rows = "[0, 0.01, 0, 0, 0, 0, 0], [100, 0.012, 0, 0, 0, 0, 0]";
  const std::string farm = "environment: {depth: 100, water_density: 0, gravity: 0}\nline_types:\n  poly: {" + visco +
                           "}\nbodies:\n  ship: {position: [0, 0, 0], motion: {type: table, rows: [" + rows +
                           "]}}\npoints:\n  A: {type: fixed, position: [0, 0, -10]}\n"
                           "  F: {type: body, body: ship, position: [1.0, 0, -10]}\nlines:\n"
                           "  L: {type: poly, length: 1.0, segments: 1, end_a: A, end_b: F}\nstatics: {enabled: false}\n";
  const auto spec = io::readFarm(testfarms::writeTmp("syrope_guard.yaml", farm));
  auto rk2 = solve::makeIntegrator("rk2");
  double limit = 0.0;
  {
    system::System sys(spec);
    VecX x = sys.initialState(), d(x.size());
    sys.rhs(0.0, x, d);
    const solve::StepLimit lim = solve::guardLimit(sys, *rk2, 10.0);
    limit = lim.dt;
    // The guard finds a mode's stable step by a root search to 1e-4 (tests/unit/test_stability).
    EXPECT_NEAR(lim.dt, 2.0 / lambda, 1e-4 * lim.dt) << lim.what;
    EXPECT_NE(lim.what.find("viscoelastic flow"), std::string::npos) << lim.what;
  }
  for (const double factor : {0.98, 1.05}) {
    system::System sys(spec);
    VecX x = sys.initialState();
    RopeLog log;
    bool failed = false;
    try {
      solve::runDynamics(sys, x, *rk2, factor * limit, 2.0, 100, log);
    } catch (const NumericalError&) {
      failed = true;
    }
    if (factor < 1.0) {
      ASSERT_FALSE(failed);
      // Within the limit the rope holds the tension of its stretch: EA 1 % + the dashpot's 2e-4 /s.
      EXPECT_NEAR(log.tension.back(), ea * (0.01 + 0.002 * 2.0 / 100.0), 0.01 * ea * 0.01);
    } else {
      EXPECT_TRUE(failed || !(std::abs(log.tension.back()) < 1e9)) << "1.05 x the limit ran on";
    }
  }
  // The Syrope rope of the cycle above with no static damping: the guard's flow mode is at
  // least as fast as the rope's own, the state's derivative by central differences.
  const std::string syrope = "diameter: 0.203, mass_per_length: 40, EA: " + owcTable() +
                             ", BA: 0, EA_dynamic: 1.53e8, EA_dynamic_slope: 23.12, BA_dynamic: 1.0e5, "
                             "working_curve: {shape: linear, unloaded_fraction: 0.25}";
  std::string s_farm = farm;
  s_farm.replace(s_farm.find(visco), visco.size(), syrope);
  system::System sys(io::readFarm(testfarms::writeTmp("syrope_guard2.yaml", s_farm)));
  VecX x = sys.initialState(), d(x.size()), dp(x.size()), dm(x.size());
  sys.settleViscoStates(x);
  sys.rhs(0.0, x, d);
  ASSERT_EQ(x.size(), 2);  // the static branch's strain and the memory
  const double h = 1e-9;
  VecX xp = x, xm = x;
  xp[0] += h, xm[0] -= h;
  sys.rhs(0.0, xp, dp);
  sys.rhs(0.0, xm, dm);
  const double own = -(dp[0] - dm[0]) / (2.0 * h);
  sys.rhs(0.0, x, d);
  const solve::StepLimit lim = solve::guardLimit(sys, *rk2, 10.0);
  EXPECT_GT(own, 1e3);
  EXPECT_LE(lim.dt, 2.0 / own * (1.0 + 1e-6)) << lim.what;
  // Bounded over the curves up to twice the tension now, it is not far below: within 3x.
  EXPECT_GT(lim.dt, 2.0 / own / 3.0) << lim.what;
}

TEST(Syrope, MoorDynsCheckTheRopesTensionFollowsItsWorkingCurvesOverEighteenHours) {
  // MoorDyn v2.7.1's tests/syrope.cpp on a deck of ours with its numbers (one 1 m segment,
  // linear working curve of stiffness k1 = 1.25e8 N, alpha 1.53e8 N, beta 23.12, BA 5e10 N s,
  // BA_d 1e5 N s, Tmax0 1.3886e6 N, Tmean0 4.339e5 N; dt 0.2 s): the strain held at eps_0 =
  // 1.48657 % for 3 h, raised to 3 eps_0 over 3 h, held, lowered to 2 eps_0, held, raised by
  // 1.5 eps_0 over the last 3 h. Its check: the tension against the quasi-static one of the
  // working curve of the largest tension yet (the original curve at it), relative L2 below 5 %.
  // (MoorDyn adds a random sea to the strain; here its slow part alone.)
  const double e0 = 1.48657e-2, seg = 3.0 * 3600.0;
  const std::vector<std::pair<double, double>> path = {{0, e0}, {seg, e0}, {2 * seg, 3 * e0}, {3 * seg, 3 * e0},
                                                       {4 * seg, 2 * e0}, {5 * seg, 2 * e0}, {6 * seg, 3.5 * e0}};
  std::string rows;
  for (const auto& [t, e] : path) {
    std::ostringstream r;
    r.precision(17);
    r << "[" << t << ", " << e << ", 0, 0, 0, 0, 0]";
    rows += (rows.empty() ? "" : ", ") + r.str();
  }
  const std::string type = "diameter: 0.203, mass_per_length: 40, EA: " + owcTable() +
                           ", BA: 5.0e10, EA_dynamic: 1.53e8, EA_dynamic_slope: 23.12, BA_dynamic: 1.0e5, "
                           "working_curve: {shape: linear, stiffness: 1.25e8}";
  const auto log = runRope(type, rows, ", initial_largest_mean_tension: 1.3886e6, initial_mean_tension: 4.339e5",
                           6.0 * seg, 0.2, 50);
  auto strainAt = [&](double t) {
    std::size_t k = 0;
    while (k + 2 < path.size() && t > path[k + 1].first) ++k;
    return path[k].second + (t - path[k].first) / (path[k + 1].first - path[k].first) * (path[k + 1].second - path[k].second);
  };
  auto quasiStatic = [](double e, double tmax) {
    const double eps_max = owcStrain(tmax), eps_min = eps_max - tmax / 1.25e8;
    return e >= eps_max ? owcTension(e) : std::max(0.0, tmax * (e - eps_min) / (eps_max - eps_min));
  };
  // MoorDyn's Tmax: the largest tension of the output so far; ours: the original curve's at the
  // largest strain so far (the rope's own memory, without its dashpots' share).
  double tmax = 1.3886e6, tmax_own = 1.3886e6, num = 0.0, num_own = 0.0, den = 0.0, at_rest = 0.0;
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    const double e = strainAt(log.t[i]);
    tmax = std::max(tmax, log.tension[i]);
    if (e >= owcStrain(tmax_own)) tmax_own = owcTension(e);
    const double analytic = quasiStatic(e, tmax), own = quasiStatic(e, tmax_own);
    num += (analytic - log.tension[i]) * (analytic - log.tension[i]);
    num_own += (own - log.tension[i]) * (own - log.tension[i]);
    den += analytic * analytic;
    // Held at 3 eps_0 for 3 h after the ramp, it rests on the original curve.
    if (log.t[i] > 2.5 * seg && log.t[i] < 3.0 * seg) at_rest = std::max(at_rest, std::abs(log.tension[i] - owcTension(e)));
  }
  const double l2 = std::sqrt(num / den), l2_own = std::sqrt(num_own / den);
  EXPECT_LT(l2, 0.05) << "relative L2 " << l2;  // MoorDyn's tolerance (measured 3.3 %)
  // Most of that is the check's: the largest tension includes the dashpot's force during the
  // ramp, BA z' with BA 5e10 N s (180 kN at 2.4 MN), and puts the quasi-static tension on a
  // working curve of a Tmax the rope never reached. With the rope's memory the rest is its lag
  // behind its curves, (BA + BA_d) / (EA_1 + EA_2) ~ 170 s against 3 h ramps (24 kN on the
  // way down at 1.4e-6 /s on the 1.25e8 N working curve: 140 s of it): measured 1.44 %; 2 %
  // holds it there.
  EXPECT_LT(l2_own, 0.02) << "relative L2 " << l2_own;
  // At rest on the original curve after the ramp: to 1e-6 of its 2.7 MN (e^(-5400 / 170)).
  EXPECT_LT(at_rest, 1e-6 * owcTension(3.0 * e0)) << at_rest;
}
