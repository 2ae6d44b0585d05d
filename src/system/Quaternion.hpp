#pragma once
// Unit quaternions (w x y z) as the state holds them for rods and bodies: System's files share
// these three helpers.
#include <Eigen/Geometry>

#include "core/Types.hpp"

namespace moorfarm::system {

/// dq/dt of the unit quaternion (w x y z) at q[0..3] turning at w (global axes): q' = (0, w) q / 2.
inline void quaternionRate(const double* q, const Vec3& w, double* dq) {
  const Eigen::Quaterniond qd = Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()) * Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  dq[0] = 0.5 * qd.w(), dq[1] = 0.5 * qd.x(), dq[2] = 0.5 * qd.y(), dq[3] = 0.5 * qd.z();
}

inline Mat3 rotationOf(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

inline void storeQuaternion(const Mat3& R, double* q) {
  const Eigen::Quaterniond e(R);
  q[0] = e.w(), q[1] = e.x(), q[2] = e.y(), q[3] = e.z();
}

}  // namespace moorfarm::system
