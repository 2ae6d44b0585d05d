#include <gtest/gtest.h>

#include <cmath>

#include "model/Catenary.hpp"

using namespace moorfarm::model;

namespace {
CatenaryProblem oc4Like() {
  CatenaryProblem p;
  p.span_x = 796.732;  // anchor to fairlead, horizontal
  p.span_z = 186.0;
  p.length = 835.35;
  p.weight = 1065.0;
  p.EA = 7.536e8;
  p.seabed = true;
  return p;
}
}  // namespace

TEST(Catenary, SolutionReproducesTheSpans) {
  for (bool seabed : {true, false}) {
    CatenaryProblem p = oc4Like();
    p.seabed = seabed;
    if (!seabed) p.span_x = 780.0;  // short enough to hang free of the anchor's level
    const CatenarySolution s = solveCatenary(p);
    ASSERT_TRUE(s.converged);
    double x, z;
    catenarySpans(p, s.H, s.V, x, z);
    EXPECT_NEAR(x, p.span_x, 1e-7);
    EXPECT_NEAR(z, p.span_z, 1e-7);
    // The shape ends where the spans say.
    s.shapeAt(p, p.length, x, z);
    EXPECT_NEAR(x, p.span_x, 1e-6);
    EXPECT_NEAR(z, p.span_z, 1e-6);
    s.shapeAt(p, 0.0, x, z);
    EXPECT_NEAR(x, 0.0, 1e-9);
    EXPECT_NEAR(z, 0.0, 1e-9);
  }
}

TEST(Catenary, InextensibleLimitMatchesTheClassicalCatenary) {
  // Fully suspended, inextensible, ends level: sag relation l = 2 a asinh(L / 2a), a = H / w.
  CatenaryProblem p;
  p.length = 100.0;
  p.weight = 10.0;
  p.EA = 1e15;
  p.span_x = 90.0;
  p.span_z = 0.0;
  const CatenarySolution s = solveCatenary(p);
  ASSERT_TRUE(s.converged);
  const double a = s.H / p.weight;
  EXPECT_NEAR(2.0 * a * std::asinh(p.length / (2.0 * a)), p.span_x, 1e-8);
  EXPECT_NEAR(s.V, 0.5 * p.weight * p.length, 1e-6 * s.V);  // half the weight at each end
}

TEST(Catenary, FrictionReducesTheAnchorTension) {
  CatenaryProblem p = oc4Like();
  const CatenarySolution plain = solveCatenary(p);
  p.friction = 1.0;
  const CatenarySolution rough = solveCatenary(p);
  ASSERT_TRUE(plain.converged && rough.converged);
  EXPECT_DOUBLE_EQ(plain.H_lower, plain.H);
  EXPECT_LT(rough.H_lower, rough.H);
  EXPECT_NEAR(rough.H_lower, std::max(rough.H - p.friction * p.weight * rough.grounded, 0.0), 1e-6);
}
