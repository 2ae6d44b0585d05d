// Prescribed platform motion: velocities and accelerations of coupled points agree with finite
// differences of their positions.
#include <gtest/gtest.h>

#include "model/Platform.hpp"

using namespace moorfarm;

TEST(Platform, HarmonicPointKinematicsMatchFiniteDifferences) {
  model::Platform p;
  p.origin = Vec3(100.0, -50.0, 0.0);
  p.heading = deg2rad(30.0);
  p.motion.kind = model::Motion::Kind::Harmonic;
  p.motion.amplitude = {2.0, 1.0, 0.5, deg2rad(3.0), deg2rad(4.0), deg2rad(5.0)};
  p.motion.period = {20.0, 25.0, 10.0, 30.0, 27.0, 60.0};
  p.motion.phase = {0.0, 0.3, 0.6, 0.9, 1.2, 1.5};
  const Vec3 offset(20.0, 35.0, -14.0);
  const double t = 7.3, h = 1e-4;
  Vec3 r, v, a, rp, vp, ap, rm, vm, am;
  p.pose(t).pointKinematics(offset, r, v, a);
  p.pose(t + h).pointKinematics(offset, rp, vp, ap);
  p.pose(t - h).pointKinematics(offset, rm, vm, am);
  // Central differences have error ~h^2 x third derivative (~1e-8 here).
  EXPECT_LT((v - (rp - rm) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((a - (vp - vm) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((a - (rp - 2 * r + rm) / (h * h)).norm(), 1e-3);  // second difference: more round-off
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
