#include "model/Platform.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::model {

void Motion::evaluate(double t, std::array<double, 6>& q, std::array<double, 6>& qd,
                      std::array<double, 6>& qdd) const {
  q.fill(0.0);
  qd.fill(0.0);
  qdd.fill(0.0);
  if (kind == Kind::Harmonic) {
    for (int k = 0; k < 6; ++k) {
      if (period[k] <= 0.0 || amplitude[k] == 0.0) continue;
      const double w = 2.0 * kPi / period[k];
      const double s = std::sin(w * t + phase[k]), c = std::cos(w * t + phase[k]);
      q[k] = amplitude[k] * s;
      qd[k] = amplitude[k] * w * c;
      qdd[k] = -amplitude[k] * w * w * s;
    }
    if (ramp > 0.0 && t < ramp) {
      // r q, r' q + r q', r'' q + 2 r' q' + r q''.
      const double a = kPi / ramp, r = 0.5 * (1.0 - std::cos(a * std::max(t, 0.0)));
      const double r1 = t > 0.0 ? 0.5 * a * std::sin(a * t) : 0.0, r2 = 0.5 * a * a * std::cos(a * std::max(t, 0.0));
      for (int k = 0; k < 6; ++k) {
        const double q0 = q[k], qd0 = qd[k], qdd0 = qdd[k];
        q[k] = r * q0;
        qd[k] = r1 * q0 + r * qd0;
        qdd[k] = r2 * q0 + 2.0 * r1 * qd0 + r * qdd0;
      }
    }
  } else if (kind == Kind::Tow) {
    for (int k = 0; k < 6; ++k) {
      q[k] = velocity[k] * t + 0.5 * acceleration[k] * t * t;
      qd[k] = velocity[k] + acceleration[k] * t;
      qdd[k] = acceleration[k];
    }
  } else if (kind == Kind::External) {
    const double h = t1 - t0, s = h > 0.0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 1.0;
    for (int j = 0; j < 6; ++j) {
      q[j] = q0[j] + s * (q1[j] - q0[j]);
      qd[j] = h > 0.0 ? (q1[j] - q0[j]) / h : 0.0;
    }
  } else if (kind == Kind::Table) {
    if (t < times.front()) {  // at times.front() itself the first segment's slope applies
      q = values.front();
      return;
    }
    if (t >= times.back()) {
      q = values.back();
      return;
    }
    const auto k = static_cast<std::size_t>(
        std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1);
    const double h = times[k + 1] - times[k];
    const double s = (t - times[k]) / h;
    for (int j = 0; j < 6; ++j) {
      q[j] = values[k][j] + s * (values[k + 1][j] - values[k][j]);
      qd[j] = (values[k + 1][j] - values[k][j]) / h;
    }
  }
}

Pose Platform::pose(double t) const {
  Pose p;
  const Mat3 placed = rotationRPY(0.0, 0.0, heading);
  if (motion.kind == Motion::Kind::Fixed) {
    p.position = origin;
    p.rotation = placed;
    return p;
  }
  std::array<double, 6> q, qd, qdd;
  motion.evaluate(t, q, qd, qdd);
  p.position = origin + Vec3(q[0], q[1], q[2]);
  p.velocity = Vec3(qd[0], qd[1], qd[2]);
  p.accel = Vec3(qdd[0], qdd[1], qdd[2]);
  // R = Rz(yaw) Ry(pitch) Rx(roll): omega = yaw' ez + pitch' e2 + roll' e1 with e2 = Rz ey and
  // e1 = Rz Ry ex; differentiating the rotating axes gives the angular acceleration exactly.
  const double roll = q[3], pitch = q[4], yaw = q[5];
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 e2 = rotationRPY(0.0, 0.0, yaw) * Vec3::UnitY();
  const Vec3 e1 = rotationRPY(0.0, pitch, yaw) * Vec3::UnitX();
  const Vec3 w_z = qd[5] * ez;
  const Vec3 w_zy = w_z + qd[4] * e2;
  p.omega = w_zy + qd[3] * e1;
  p.alpha = qdd[5] * ez + qdd[4] * e2 + qd[4] * w_z.cross(e2) + qdd[3] * e1 +
            qd[3] * w_zy.cross(e1);
  p.rotation = rotationRPY(roll, pitch, yaw) * placed;
  return p;
}

}  // namespace moorfarm::model
