#pragma once
// Small vocabulary shared by every layer: fixed-size Eigen vectors and matrices in SI units.
#include <Eigen/Core>
#include <Eigen/Dense>

namespace moorfarm {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using VecX = Eigen::VectorXd;

/// Rotation matrix for roll, pitch, yaw (rad) applied about the global x, y, z axes in that
/// order: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 rotationRPY(double roll, double pitch, double yaw);
/// Roll, pitch and yaw of a rotation, R = Rz(yaw) Ry(pitch) Rx(roll) [rad]: rotationRPY's inverse.
Vec3 rollPitchYawOf(const Mat3& r);

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double deg) { return deg * kPi / 180.0; }

}  // namespace moorfarm
