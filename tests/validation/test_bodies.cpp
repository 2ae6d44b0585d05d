// Free rigid Bodies: the 6x6 equation of motion (paper eq. 3) with offsets (eqs. 6-8) and
// rotations (eqs. 9-11), checked against rigid-body mechanics that has closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

/// A scene with one body and nothing else (water of the given density, gravity g).
system::FarmSpec bodyAlone(double rho, double g) {
  system::FarmSpec s;
  s.environment.depth = 1000.0;
  s.environment.water_density = rho;
  s.environment.gravity = g;
  model::Body b;
  b.name = "B";
  b.position = Vec3(0.0, 0.0, -100.0);
  b.mass = 2.0e4;
  b.volume = 30.0;
  b.inertia = Vec3(4.0e4, 6.0e4, 8.0e4);
  s.bodies.push_back(b);
  return s;
}

}  // namespace

TEST(Body, ReleasedUnderWaterAcceleratesAsNetBuoyancyOverMassPlusAddedMass) {
  auto spec = bodyAlone(1025.0, 9.80665);
  spec.bodies[0].Ca = Vec3(0.5, 0.5, 1.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const double net = (1025.0 * 30.0 - 2.0e4) * 9.80665, m = 2.0e4 + 1025.0 * 30.0 * 1.0;
  EXPECT_NEAR(d[7 + 2], net / m, 1e-12 * net / m);  // vertical acceleration of the reference point
  EXPECT_LT(d.segment<2>(7).norm(), 1e-12);
  EXPECT_LT(d.segment<3>(10).norm(), 1e-12);  // no torque: the centre of mass is at the reference
}

TEST(Body, TiltedAddedMassCouplesTheAxesAsTheRotatedMatrixSays) {
  // Rolled by 30 deg, the body-axis added mass diag(0.5, 0.5, 1.0) rho V becomes R A R^T: the
  // net buoyancy then accelerates it along A's rotated principal directions.
  auto spec = bodyAlone(1025.0, 9.80665);
  spec.bodies[0].Ca = Vec3(0.5, 0.5, 1.0);
  spec.bodies[0].orientation = Vec3(deg2rad(30.0), 0.0, 0.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const Mat3 r = rotationRPY(deg2rad(30.0), 0.0, 0.0);
  const Mat3 m = 2.0e4 * Mat3::Identity() + 1025.0 * 30.0 * r * Vec3(0.5, 0.5, 1.0).asDiagonal() * r.transpose();
  const Vec3 expected = m.inverse() * Vec3(0.0, 0.0, (1025.0 * 30.0 - 2.0e4) * 9.80665);
  EXPECT_LT((Vec3(d.segment<3>(7)) - expected).norm(), 1e-12 * expected.norm());
  EXPECT_GT(std::abs(expected.y()), 1e-3);  // the coupling is really there
}

TEST(Body, FreeFallWithOffsetCentreOfMassHasNoSpin) {
  // In uniform gravity nothing turns a free body, wherever its reference point is: with the
  // centre of mass 2 m off the reference point the reference still falls at g, alpha = 0.
  auto spec = bodyAlone(0.0, 9.80665);
  spec.bodies[0].cg = Vec3(2.0, -1.0, 0.5);
  spec.bodies[0].orientation = Vec3(0.2, -0.3, 0.9);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  EXPECT_LT((Vec3(d.segment<3>(7)) - Vec3(0.0, 0.0, -9.80665)).norm(), 1e-12);
  EXPECT_LT(d.segment<3>(10).norm(), 1e-12);
}

TEST(Body, TorqueFreeSpinKeepsAngularMomentumAndEnergy) {
  // Spinning about no principal axis, in air without gravity: the angular velocity wanders
  // (it precesses) but the angular momentum R I R^T w and the kinetic energy are conserved.
  auto spec = bodyAlone(0.0, 0.0);
  system::System sys(spec);
  VecX x = sys.initialState();
  x.segment<3>(10) = Vec3(0.3, 1.0, 0.2);
  const Vec3 inertia = spec.bodies[0].inertia;
  auto momentum = [&](const VecX& s, double& energy) {
    const Mat3 r = Eigen::Quaterniond(s[3], s[4], s[5], s[6]).normalized().toRotationMatrix();
    const Mat3 i = r * inertia.asDiagonal() * r.transpose();
    const Vec3 w = s.segment<3>(10);
    energy = 0.5 * w.dot(i * w);
    return Vec3(i * w);
  };
  double e0, e1;
  const Vec3 l0 = momentum(x, e0);
  auto rk4 = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  double t = 0.0;
  while (t < 20.0) rk4->step(f, t, x, 0.005);
  const Vec3 l1 = momentum(x, e1);
  EXPECT_LT((l1 - l0).norm(), 1e-7 * l0.norm());
  EXPECT_NEAR(e1, e0, 1e-7 * e0);
  EXPECT_GT((Vec3(x.segment<3>(10)) - Vec3(0.3, 1.0, 0.2)).norm(), 0.05);  // it did precess
}

TEST(Body, HangsFromAnOffsetPointWithItsCentreOfMassBelowIt) {
  // A 2 t body on a 20 m line from a fixed point, in air, attached 1.5 m off its centre of
  // mass: at rest it has turned until the centre of mass hangs right below the attachment; the
  // line holds the body's weight at the eye and that plus its own weight at the top.
  const char* text = R"(environment: {depth: 500, water_density: 0, seabed: {stiffness: 0, damping: 0}}
line_types:
  wire: {diameter: 0.02, mass_per_length: 1.0, EA: 2.0e7, BA: -1.0}
bodies:
  box: {position: [0, 0, -121.5], mass: 2000, inertia: [800, 900, 700], cg: [1.0, 0.0, -0.5]}
points:
  top: {type: fixed, position: [0, 0, -100]}
  eye: {type: body, body: box, position: [0, 0, 1.5]}
lines:
  L: {type: wire, length: 20, segments: 10, end_a: top, end_b: eye}
statics: {tolerance: 1.0e-5}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("hanging.yaml", text));
  system::System sys(spec);
  VecX x = sys.initialState();
  const auto r = solve::solveStatics(sys, x, spec.statics, nullptr);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const model::Pose& pose = sys.bodyPose(0);
  const Vec3 cg = pose.position + pose.rotation * spec.bodies[0].cg;
  const Vec3 eye = sys.pointPosition(1);
  EXPECT_LT(Vec3(cg - eye).head<2>().norm(), 1e-4) << "centre of mass " << cg.transpose() << ", eye " << eye.transpose();
  // A residual of 1e-5 m/s^2 on ~2 t leaves at most ~0.02 N of unbalanced force.
  EXPECT_NEAR(sys.endTension(0, true), 2000.0 * 9.80665, 0.05);
  EXPECT_NEAR(sys.endTension(0, false), (2000.0 + 20.0) * 9.80665, 0.05);
  // The mooring load on the body balances its weight, and its moment about the reference
  // point balances the weight's moment there.
  const core::Vec6 load = sys.bodyMooringLoad(0);
  EXPECT_NEAR(load[2], 2000.0 * 9.80665, 0.05);
  const Vec3 weight_moment = (cg - pose.position).cross(Vec3(0.0, 0.0, -2000.0 * 9.80665));
  EXPECT_LT((Vec3(load.tail<3>()) + weight_moment).norm(), 0.1);
}

namespace {

/// Period of a free decay from the upward zero crossings of the velocity (no need to know the
/// equilibrium), averaged over the first `cycles` cycles.
double decayPeriod(system::System& sys, VecX x, int dof, double dt, double duration, int cycles) {
  auto integ = solve::makeIntegrator("rk2");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  std::vector<double> crossings;
  double t = 0.0, prev = 0.0;
  const int o = static_cast<int>(x.size()) - 13;  // the body's block (no free points here)
  while (t < duration && static_cast<int>(crossings.size()) <= cycles) {
    integ->step(f, t, x, dt);
    const double v = x[o + 7 + dof];
    if (prev < 0.0 && v >= 0.0) crossings.push_back(t - dt * v / (v - prev));
    prev = v;
  }
  EXPECT_GT(crossings.size(), 2u);
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

}  // namespace

TEST(FloatingPlatform, OC4FreeDecayPeriodsInSurgeAndHeave) {
  // The OC4 platform of configs/oc4_floating.yaml on its three chains. Closed forms from its own
  // matrices: surge 2 pi sqrt((M + A11) / K11) with the 20-segment mooring's K11 = 7.33e4 N/m
  // (test_oc4.cpp measures it) gives 103.7 s; heave 2 pi sqrt((M + A33) / (rho g A_wp + K33))
  // gives 17.2 s. REFERENCE.md's coupled periods: 107 s and 17.3 s, to be met within 10 %.
  const auto base = io::readFarm(testfarms::sourcePath("farm/oc4_floating.yaml"));
  const double dt = 0.004;
  {
    auto spec = base;
    spec.bodies[0].position.x() += 3.0;  // released 3 m off in surge (no surge restoring but the lines)
    system::System sys(spec);
    const double period = decayPeriod(sys, sys.initialState(), 0, dt, 600.0, 3);
    RecordProperty("surge_period", std::to_string(period));
    EXPECT_NEAR(period, 2.0 * kPi * std::sqrt((1.3473e7 + 6.49e6) / 7.33e4), 0.03 * 103.7);
    EXPECT_NEAR(period, 107.0, 0.10 * 107.0);
  }
  {
    auto spec = base;
    spec.bodies[0].position.z() -= 0.5;  // pushed 0.5 m down from its rest pose
    system::System sys(spec);
    const double period = decayPeriod(sys, sys.initialState(), 2, dt, 200.0, 4);
    RecordProperty("heave_period", std::to_string(period));
    EXPECT_NEAR(period, 2.0 * kPi * std::sqrt((1.3473e7 + 1.47e7) / (3.744e6 + 2.02e4)), 0.02 * 17.2);
    EXPECT_NEAR(period, 17.3, 0.10 * 17.3);
  }
}
