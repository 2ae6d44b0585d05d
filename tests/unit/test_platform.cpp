// Prescribed platform motion: velocities and accelerations of coupled points agree with finite
// differences of their positions.
#include <gtest/gtest.h>

#include "model/Platform.hpp"

using namespace moorfarm;

namespace {

/// The velocity and acceleration of the point at `offset` against central differences of its
/// positions and velocities at t (error ~h^2 x third derivative, ~1e-8 for these motions).
/// Returns its kinematics at t.
void expectRatesAreDerivatives(const model::Platform& p, const Vec3& offset, double t, Vec3& r, Vec3& v, Vec3& a) {
  const double h = 1e-4;
  Vec3 rp, vp, ap, rm, vm, am;
  p.pose(t).pointKinematics(offset, r, v, a);
  p.pose(t + h).pointKinematics(offset, rp, vp, ap);
  p.pose(t - h).pointKinematics(offset, rm, vm, am);
  EXPECT_LT((v - (rp - rm) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((a - (vp - vm) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((a - (rp - 2 * r + rm) / (h * h)).norm(), 1e-3);  // second difference: more round-off
}

}  // namespace

TEST(Platform, HarmonicPointKinematicsMatchFiniteDifferences) {
  model::Platform p;
  p.origin = Vec3(100.0, -50.0, 0.0);
  p.heading = deg2rad(30.0);
  p.motion.kind = model::Motion::Kind::Harmonic;
  p.motion.amplitude = {2.0, 1.0, 0.5, deg2rad(3.0), deg2rad(4.0), deg2rad(5.0)};
  p.motion.period = {20.0, 25.0, 10.0, 30.0, 27.0, 60.0};
  p.motion.phase = {0.0, 0.3, 0.6, 0.9, 1.2, 1.5};
  const Vec3 offset(20.0, 35.0, -14.0);
  const double t = 7.3;
  Vec3 r, v, a;
  expectRatesAreDerivatives(p, offset, t, r, v, a);
  // The same kinematics from the point's arm in global axes, as System uses it for points on
  // bodies and rods and for a rod's end on its parent: one definition, the same to the bit.
  const model::Pose pose = p.pose(t);
  const Vec3 arm = pose.rotation * offset;
  EXPECT_EQ(pose.velocityAt(arm), v);
  EXPECT_EQ(pose.accelerationAt(arm), a);
}

TEST(Platform, TableMotionInterpolatesAndHolds) {
  model::Platform p;
  p.motion.kind = model::Motion::Kind::Table;
  p.motion.times = {0.0, 10.0};
  p.motion.values = {{0, 0, 0, 0, 0, 0}, {10.0, 0, 0, 0, 0, 0}};
  EXPECT_NEAR(p.pose(2.5).position.x(), 2.5, 1e-12);
  EXPECT_NEAR(p.pose(2.5).velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.pose(50.0).position.x(), 10.0, 1e-12);
}

TEST(Platform, ARampedHarmonicMotionStartsAtRestAndBecomesTheMotion) {
  // motion.ramp: every DOF times r(t) = (1 - cos(pi t / ramp)) / 2 until the ramp ends, the
  // rates by the product rule: at t = 0 the platform is at its placement and at rest, within the
  // ramp its rates are the derivatives of its positions, after it the motion is the unramped one.
  model::Platform p;
  p.origin = Vec3(10.0, 5.0, 0.0);
  p.motion.kind = model::Motion::Kind::Harmonic;
  p.motion.amplitude = {6.0, 0.0, 1.5, 0.0, deg2rad(2.0), 0.0};
  p.motion.period = {25.0, 0.0, 9.0, 0.0, 30.0, 0.0};
  p.motion.phase = {0.4, 0.0, 1.0, 0.0, 0.2, 0.0};
  model::Platform unramped = p;
  p.motion.ramp = 10.0;
  const model::Pose start = p.pose(0.0);
  EXPECT_LT((start.position - p.origin).norm(), 1e-12);
  EXPECT_LT(start.velocity.norm(), 1e-12);
  EXPECT_LT(start.omega.norm(), 1e-12);
  const Vec3 offset(20.0, 35.0, -14.0);
  Vec3 r, v, a;
  expectRatesAreDerivatives(p, offset, 3.7, r, v, a);  // within the ramp
  for (double after : {10.0, 17.3}) {
    EXPECT_LT((p.pose(after).position - unramped.pose(after).position).norm(), 1e-12) << after;
    EXPECT_LT((p.pose(after).velocity - unramped.pose(after).velocity).norm(), 1e-12) << after;
  }
}
