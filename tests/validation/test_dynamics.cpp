// Dynamic validation against closed forms: a pendulum's period, a taut line's first axial and
// transverse natural frequencies.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "TestFarms.hpp"
#include "solve/Integrator.hpp"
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
