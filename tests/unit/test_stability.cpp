// The guard's stability regions (solve/Stability.hpp): each scheme's reach along the real and
// imaginary axes against the known values, the growth allowance for undamped modes against its
// closed form, and the regions against what the integrators actually do.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "solve/Integrator.hpp"
#include "solve/Stability.hpp"

using namespace moorfarm;
using Complex = std::complex<double>;

class Region : public ::testing::TestWithParam<const char*> {};

TEST_P(Region, RealAxisReachIsTheKnownInterval) {
  // Reach on the negative real axis: 2 for euler, rk2 and heun, 2.7853 for rk4, 1 for ab2 and
  // 6/11 for ab3 (stabilityScale x 2); the search bisects to 1e-12, so 1e-6 is room to spare.
  const auto s = solve::makeIntegrator(GetParam());
  EXPECT_NEAR(solve::stableStep(*s, Complex(-1.0, 0.0), 0.0), 2.0 * s->stabilityScale(), 1e-4) << GetParam();
}

TEST_P(Region, ImaginaryAxisReachIsTheKnownInterval) {
  // rk4 reaches 2 sqrt 2 along the imaginary axis, ab3 0.7236 (sqrt(0.5236...)); euler, rk2,
  // heun and ab2 not at all: any step amplifies an undamped mode.
  const std::string name = GetParam();
  const auto s = solve::makeIntegrator(name);
  const double reach = solve::stableStep(*s, Complex(0.0, 1.0), 0.0);
  if (name == "rk4")
    EXPECT_NEAR(reach, 2.0 * std::sqrt(2.0), 1e-4);
  else if (name == "ab3")
    EXPECT_NEAR(reach, 0.7236, 1e-3);
  else
    EXPECT_LT(reach, 1e-3) << name;
}

TEST_P(Region, RegionsAgreeWithTheIntegratorsThemselves) {
  // A lightly damped oscillator (zeta = 0.05): just inside the guard's step it must not grow
  // over 3000 steps, just outside it must.
  const std::string name = GetParam();
  const double omega = 1.0, zeta = 0.05;
  const Complex lambda = model::oscillatorEigenvalue(omega, zeta);
  const double h = solve::stableStep(*solve::makeIntegrator(name), lambda, 0.0);
  ASSERT_GT(h, 0.01) << name;
  auto grows = [&](double dt) {
    auto integ = solve::makeIntegrator(name);
    const solve::RhsFn f = [&](double, const VecX& x, VecX& d) {
      d[0] = x[1];
      d[1] = -omega * omega * x[0] - 2.0 * zeta * omega * x[1];
    };
    VecX x(2);
    x << 1.0, 0.0;
    double t = 0.0;
    for (int i = 0; i < 3000; ++i) integ->step(f, t, x, dt);
    return x.norm() > 1.0;
  };
  EXPECT_FALSE(grows(0.98 * h)) << name << " at " << 0.98 * h;
  EXPECT_TRUE(grows(1.02 * h)) << name << " at " << 1.02 * h;
}

INSTANTIATE_TEST_SUITE_P(AllSchemes, Region, ::testing::Values("euler", "rk2", "heun", "rk4", "ab2", "ab3"));

TEST(Region, UndampedModeWithRk2GrowsAsItsClosedForm) {
  // rk2 amplifies an undamped mode by |R(i w h)| = sqrt(1 + (w h)^4 / 4) a step, so its growth
  // rate is ln(1 + (w h)^4 / 4) / (2 h) ~ w^4 h^3 / 8: the step that keeps it below g is
  // (8 g / w^4)^(1/3), to the (w h)^4 of the expansion (here 1e-6).
  const auto rk2 = solve::makeIntegrator("rk2");
  const double omega = 200.0, g = std::log(10.0) / 20.0;
  const double closed = std::cbrt(8.0 * g / std::pow(omega, 4));
  EXPECT_NEAR(solve::stableStep(*rk2, Complex(0.0, omega), g), closed, 1e-4 * closed);
}

TEST(Region, StepLimitNamesTheModeThatSetsIt) {
  // Two modes: the undamped one sets rk2's limit and is said to be undamped; rk4 holds it up to
  // 2 sqrt 2 / omega and then the damped, faster one decides.
  std::vector<model::SceneMode> modes = {
      {{model::oscillatorEigenvalue(100.0, 0.0), "slow undamped"}, "line A"},
      {{model::oscillatorEigenvalue(1000.0, 1.0), "fast critical"}, "line B"},
  };
  const auto rk2 = solve::stepLimit(modes, *solve::makeIntegrator("rk2"), 60.0);
  EXPECT_EQ(rk2.object, "line A");
  EXPECT_TRUE(rk2.undamped);
  const auto rk4 = solve::stepLimit(modes, *solve::makeIntegrator("rk4"), 60.0);
  EXPECT_EQ(rk4.object, "line B");
  EXPECT_FALSE(rk4.undamped);
  EXPECT_NEAR(rk4.dt, 2.7853 / 1000.0, 1e-6);
}
