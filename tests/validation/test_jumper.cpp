// The flexible jumper of Lowe and Langley (2006): a 170 m pipe with bending stiffness hanging
// between a base 50 m below its floating end and 100 m away, in still water. Its published
// static end forces are the check, on tests/decks/flexible_jumper.dat (the jumper written as a
// MoorDyn deck, with MoorDyn options the import maps onto moorfarm's).
#include <gtest/gtest.h>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

TEST(FlexibleJumper, StaticEndForcesAreLoweAndLangleys) {
  // Lowe and Langley, "Comparison of coupled and uncoupled models of a flexible jumper",
  // OMAE 2006 (values read off the paper's static solution: top 11.40 kN horizontal, 45.71 kN
  // vertical; bottom 11.40 kN and 24.04 kN, the jumper's wet weight of 69.75 kN between them).
  const system::FarmSpec spec = io::readFarm(testfarms::sourcePath("tests/decks/flexible_jumper.dat"));
  system::System sys(spec);
  VecX x = sys.initialState(), dxdt(x.size());
  system::StaticsSpec st = spec.statics;
  st.tolerance = 1e-6;
  st.max_iterations = 5000000;
  ASSERT_TRUE(solve::solveStatics(sys, x, st, nullptr).converged);
  sys.rhs(0.0, x, dxdt);
  // The points P1 (the base) and P2 (the floating end), the forces the jumper exerts on them [kN].
  const Vec3 bottom = 1e-3 * sys.pointForce(0), top = 1e-3 * sys.pointForce(1);
  RecordProperty("top_kN", std::to_string(top.x()) + " " + std::to_string(top.z()));
  RecordProperty("bottom_kN", std::to_string(bottom.x()) + " " + std::to_string(bottom.z()));
  // The paper's values are given to 0.01 kN: 0.05 kN is that rounding and the digitisation's
  // few hundredths (moorfarm is within 0.003 kN of each).
  EXPECT_NEAR(top.x(), -11.40, 0.05);
  EXPECT_NEAR(top.z(), -45.71, 0.05);
  EXPECT_NEAR(bottom.x(), 11.40, 0.05);
  EXPECT_NEAR(bottom.z(), -24.04, 0.05);
  EXPECT_NEAR(top.y(), 0.0, 1e-9);
  // And the balance: the two end forces carry the jumper's weight in water, w g L (1 - rho A / w).
  const double wet_weight = 1e-3 * (165.0 - 1000.0 * kPi * 0.25 * 0.396 * 0.396) * 9.807 * 170.0;
  // To the statics residual: 1e-6 m/s^2 on 28 t of pipe and added mass is 0.03 N; 1e-6 of the weight is 0.07 N.
  EXPECT_NEAR(-(top.z() + bottom.z()), wet_weight, 1e-6 * wet_weight);
}
