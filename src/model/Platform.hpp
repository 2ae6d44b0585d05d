#pragma once
// A platform whose 6-DOF motion is given: held fixed, harmonic per degree of freedom, or a
// time-series table. Its coupled points follow it rigidly. (A floating platform is a Body.)
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::model {

/// Position, orientation and their first two time derivatives of a rigid frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 omega = Vec3::Zero();  ///< angular velocity, global frame [rad/s]
  Vec3 accel = Vec3::Zero();
  Vec3 alpha = Vec3::Zero();  ///< angular acceleration, global frame [rad/s^2]

  /// Roll, pitch and yaw of the rotation, R = Rz(yaw) Ry(pitch) Rx(roll) [rad].
  Vec3 rollPitchYaw() const { return rollPitchYawOf(rotation); }

  /// Velocity of a point fixed in the body, `arm` from the reference point in global axes:
  /// v + omega x arm.
  Vec3 velocityAt(const Vec3& arm) const { return velocity + omega.cross(arm); }
  /// Its acceleration: a + alpha x arm + omega x (omega x arm).
  Vec3 accelerationAt(const Vec3& arm) const { return accel + alpha.cross(arm) + omega.cross(omega.cross(arm)); }
  /// Kinematics of a point fixed in the body at body-frame offset `body_offset`.
  void pointKinematics(const Vec3& body_offset, Vec3& r, Vec3& v, Vec3& a) const {
    const Vec3 arm = rotation * body_offset;
    r = position + arm;
    v = velocityAt(arm);
    a = accelerationAt(arm);
  }
};

/// Prescribed motion in the six DOFs surge, sway, heave [m], roll, pitch, yaw [rad], about the
/// platform's placed reference point, in global axes.
struct Motion {
  /// External: the pose comes from a coupled code, linear in time between the start and the
  /// end of its current coupling step (see app/Coupling).
  /// Tow: constant velocity plus constant acceleration from rest at the placement,
  /// dof(t) = velocity t + acceleration t^2 / 2.
  enum class Kind { Fixed, Harmonic, Table, External, Tow };
  Kind kind = Kind::Fixed;
  // Harmonic: dof(t) = amplitude sin(2 pi t / period + phase); period 0 switches a DOF off.
  // With a ramp (> 0) every DOF is multiplied by r(t) = (1 - cos(pi t / ramp)) / 2 until
  // t = ramp (its rates by the product rule), so the motion starts at rest at the placement
  // instead of at full speed, a shock to the lines at t = 0.
  std::array<double, 6> amplitude{}, period{}, phase{};
  double ramp = 0.0;  ///< [s]
  // Tow.
  std::array<double, 6> velocity{}, acceleration{};
  // Table: times strictly increasing, one row of six DOF values per time; piecewise linear,
  // held at the last row after the table ends.
  std::vector<double> times;
  std::vector<std::array<double, 6>> values;
  // External: DOF values at t0 and t1, like the others relative to the placement.
  double t0 = 0.0, t1 = 1.0;
  std::array<double, 6> q0{}, q1{};

  /// DOF values, rates and second derivatives at time t.
  void evaluate(double t, std::array<double, 6>& q, std::array<double, 6>& qd,
                std::array<double, 6>& qdd) const;
};

struct Platform {
  std::string name;
  Vec3 origin = Vec3::Zero();  ///< placed reference point [m]
  double heading = 0.0;        ///< rotation of the body frame about z at placement [rad]
  Motion motion;

  Pose pose(double t) const;
};

}  // namespace moorfarm::model
