// Observed order of accuracy of every integrator on a smooth problem.
#include <gtest/gtest.h>

#include <cmath>

#include "solve/Integrator.hpp"

using namespace moorfarm;

namespace {

// A damped, forced oscillator with a time-dependent term: smooth, non-autonomous, with an
// exact solution obtained by the same scheme at a tiny step is avoided; instead y'' + y = cos(2t)
// has the closed form y = (4/3) cos t - (1/3) cos 2t for y(0) = 1, y'(0) = 0.
void rhs(double t, const VecX& x, VecX& dx) {
  dx[0] = x[1];
  dx[1] = -x[0] + std::cos(2.0 * t);
}
double exact(double t) { return 4.0 / 3.0 * std::cos(t) - 1.0 / 3.0 * std::cos(2.0 * t); }

double errorAt(const std::string& scheme, double dt, double t_end) {
  auto integ = solve::makeIntegrator(scheme);
  VecX x(2);
  x << 1.0, 0.0;
  double t = 0.0;
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) integ->step(rhs, t, x, dt);
  return std::abs(x[0] - exact(t_end));
}

}  // namespace

class IntegratorOrder : public ::testing::TestWithParam<const char*> {};

TEST_P(IntegratorOrder, ObservedOrderWithinPointTwoOfNominal) {
  const std::string scheme = GetParam();
  const int nominal = solve::makeIntegrator(scheme)->order();
  // Steps small enough for the asymptotic regime, large enough to stay far above round-off
  // (RK4 at dt = 1/160 over t = 4 has an error near 1e-10, well above 1e-15).
  const double dt = 0.05;
  const double e1 = errorAt(scheme, dt, 4.0), e2 = errorAt(scheme, dt / 2, 4.0),
               e3 = errorAt(scheme, dt / 4, 4.0);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  EXPECT_NEAR(p2, nominal, 0.2) << scheme << " errors " << e1 << " " << e2 << " " << e3;
  EXPECT_NEAR(p1, nominal, 0.3) << scheme;
}

INSTANTIATE_TEST_SUITE_P(AllSchemes, IntegratorOrder,
                         ::testing::Values("euler", "rk2", "heun", "rk4", "ab2", "ab3"));

TEST(Integrator, UnknownNameIsRefused) {
  EXPECT_THROW(solve::makeIntegrator("leapfrog"), std::invalid_argument);
  EXPECT_EQ(solve::integratorNames().size(), 6u);
}

TEST(Integrator, AdamsBashforthRestartsWhenDtChanges) {
  // After a change of dt the history is dropped, so the result equals a fresh integrator's.
  auto a = solve::makeIntegrator("ab3"), b = solve::makeIntegrator("ab3");
  VecX xa(2), xb(2);
  xa << 1.0, 0.0;
  double ta = 0.0;
  for (int i = 0; i < 10; ++i) a->step(rhs, ta, xa, 0.01);
  xb = xa;
  double tb = ta;
  for (int i = 0; i < 10; ++i) {
    a->step(rhs, ta, xa, 0.02);
    b->step(rhs, tb, xb, 0.02);
  }
  EXPECT_EQ(xa[0], xb[0]);
  EXPECT_EQ(xa[1], xb[1]);
}

TEST_P(IntegratorOrder, StabilityScaleIsTheRealAxisLimit) {
  // y' = lambda y: just inside the scheme's real-axis interval (lambda dt = -2 scale) the
  // solution must not grow over many steps; just outside it must.
  const std::string scheme = GetParam();
  const double limit = 2.0 * solve::makeIntegrator(scheme)->stabilityScale();
  auto grows = [&](double z) {
    auto integ = solve::makeIntegrator(scheme);
    const solve::RhsFn f = [](double, const VecX& x, VecX& d) { d = -1.0 * x; };
    VecX x(1);
    x << 1.0;
    double t = 0.0;
    for (int i = 0; i < 4000; ++i) integ->step(f, t, x, z);  // lambda = -1, dt = z
    return std::abs(x[0]) > 1.0;
  };
  EXPECT_FALSE(grows(limit * 0.99)) << scheme;
  EXPECT_TRUE(grows(limit * 1.01)) << scheme;
}
