#include <gtest/gtest.h>

#include "core/Curve.hpp"
#include "env/Environment.hpp"

using moorfarm::core::Curve;

TEST(Curve, InterpolatesLinearlyBetweenRows) {
  const Curve c({0.0, 0.01, 0.03}, {0.0, 1.0e5, 5.0e5});
  EXPECT_DOUBLE_EQ(c(0.0), 0.0);
  EXPECT_DOUBLE_EQ(c(0.005), 0.5e5);
  EXPECT_DOUBLE_EQ(c(0.02), 3.0e5);
  EXPECT_DOUBLE_EQ(c(0.03), 5.0e5);
}

TEST(Curve, ExtrapolatesWithTheEndSlopes) {
  const Curve c({0.0, 0.01, 0.03}, {0.0, 1.0e5, 5.0e5});
  EXPECT_DOUBLE_EQ(c(0.04), 7.0e5);   // last slope 2e7
  EXPECT_DOUBLE_EQ(c(-0.01), -1.0e5);  // first slope 1e7
  EXPECT_DOUBLE_EQ(c.maxSlope(), 2.0e7);
}

TEST(CurrentProfile, IsPiecewiseLinearAndConstantBeyondTheEnds) {
  using moorfarm::Vec3;
  const moorfarm::env::CurrentProfile p({0.0, -100.0}, {Vec3(1.0, 0.0, 0.0), Vec3(0.0, 0.5, 0.0)});
  EXPECT_TRUE(p.at(-50.0).isApprox(Vec3(0.5, 0.25, 0.0)));
  EXPECT_TRUE(p.at(5.0).isApprox(Vec3(1.0, 0.0, 0.0)));
  EXPECT_TRUE(p.at(-300.0).isApprox(Vec3(0.0, 0.5, 0.0)));
}
