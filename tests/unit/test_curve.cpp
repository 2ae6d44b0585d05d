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

TEST(Curve, SlopesOverARangeAreThoseOfThePiecesItTouches) {
  const Curve c({0.0, 0.01, 0.03, 0.05}, {0.0, 1.0e5, 5.0e5, 1.3e6});  // slopes 1e7, 2e7, 4e7
  // Each slope is a quotient of table values: equal to round-off (1e-9 relative, of 1e7).
  auto expect = [](const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9 * want[i]);
  };
  expect(c.slopesOver(0.015, 0.02), {2.0e7});
  expect(c.slopesOver(0.005, 0.02), {1.0e7, 2.0e7});
  expect(c.slopesOver(0.06, 0.07), {4.0e7});  // the extrapolated end piece
  expect(c.slopesOver(-0.01, 0.1), {1.0e7, 2.0e7, 4.0e7});
}

TEST(CurrentProfile, IsPiecewiseLinearAndConstantBeyondTheEnds) {
  using moorfarm::Vec3;
  const moorfarm::env::CurrentProfile p({0.0, -100.0}, {Vec3(1.0, 0.0, 0.0), Vec3(0.0, 0.5, 0.0)});
  EXPECT_TRUE(p.at(-50.0).isApprox(Vec3(0.5, 0.25, 0.0)));
  EXPECT_TRUE(p.at(5.0).isApprox(Vec3(1.0, 0.0, 0.0)));
  EXPECT_TRUE(p.at(-300.0).isApprox(Vec3(0.0, 0.5, 0.0)));
}
