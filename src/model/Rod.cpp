#include "model/Rod.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::model {

namespace {

/// The submerged part [lo, hi] of the axis interval [a, b] (arc length from end A) of a rod
/// whose end A is at height zA and whose axis rises by qz per metre; still water at z = 0.
void submerged(double a, double b, double zA, double qz, double& lo, double& hi) {
  lo = a, hi = b;
  if (qz == 0.0) {
    if (zA >= 0.0) hi = lo;
    return;
  }
  const double s0 = -zA / qz;  // where the axis crosses the water plane
  if (qz > 0.0)
    hi = std::min(b, s0);
  else
    lo = std::max(a, s0);
  if (hi < lo) hi = lo;
}

}  // namespace

void Rod::loads(const Vec3& rA, const Vec3& q, const Vec3& vA, const Vec3& w, const env::Environment& env,
                core::Vec6& f, core::Mat6& m) const {
  const double rho = env.water_density, g = env.gravity;
  const double L = length(), d = type.diameter, h = L / segments;
  const double area = 0.25 * M_PI * d * d;
  const Mat3 axial = q * q.transpose();
  const Mat3 normal = Mat3::Identity() - axial;
  const bool drag = rho > 0.0 && (type.Cd > 0.0 || type.CdAx > 0.0);
  f.setZero();
  m.setZero();
  for (int i = 0; i <= segments; ++i) {
    const double s = i * h;
    const double a = std::max(0.0, s - 0.5 * h), b = std::min(L, s + 0.5 * h);
    const double l = b - a, c = 0.5 * (a + b);
    // Structure: the slice as a short solid cylinder about its own centre, moved to end A.
    const double ms = type.mass_per_length * l;
    core::Mat6 slice = core::Mat6::Zero();
    slice.topLeftCorner<3, 3>() = ms * Mat3::Identity();
    slice.bottomRightCorner<3, 3>() = ms * (l * l / 12.0 + d * d / 16.0) * normal + ms * d * d / 8.0 * axial;
    m += core::translateMass(slice, -c * q);
    f += core::wrench(Vec3(0.0, 0.0, -ms * g), c * q);
    if (!(rho > 0.0)) continue;
    double lo, hi;
    submerged(a, b, rA.z(), q.z(), lo, hi);
    const double ls = hi - lo, cs = 0.5 * (lo + hi);
    if (ls > 0.0) {
      f += core::wrench(Vec3(0.0, 0.0, rho * g * area * ls), cs * q);
      if (type.Ca > 0.0) {
        // Transverse added mass of the submerged part, with its rotational inertia.
        const double am = rho * type.Ca * area * ls;
        core::Mat6 added = core::Mat6::Zero();
        added.topLeftCorner<3, 3>() = am * normal;
        added.bottomRightCorner<3, 3>() = am * ls * ls / 12.0 * normal;
        m += core::translateMass(added, -cs * q);
      }
    }
    const Vec3 arm = s * q;
    const Vec3 node = rA + arm;
    const bool wet = node.z() < 0.0;
    const bool end = i == 0 || i == segments;
    if (!(ls > 0.0) && !(end && wet)) continue;
    const Vec3 u = env.current.active() ? env.current.at(std::min(node.z(), 0.0)) : Vec3::Zero();
    const Vec3 rel = u - (vA + w.cross(arm));
    const Vec3 rel_t = rel.dot(q) * q, rel_n = rel - rel_t;
    Vec3 fn = Vec3::Zero();
    if (drag && ls > 0.0)
      fn += 0.5 * rho * (type.Cd * d * ls * rel_n.norm() * rel_n + type.CdAx * M_PI * d * ls * rel_t.norm() * rel_t);
    if (end && wet) {
      // End effects: drag on the end face, added mass of a hemisphere, both axial.
      fn += 0.5 * rho * type.CdEnd * area * rel_t.norm() * rel_t;
      if (type.CaEnd > 0.0) m += core::pointMassAbout(rho * type.CaEnd * M_PI * d * d * d / 12.0 * axial, arm);
    }
    f += core::wrench(fn, arm);
  }
}

core::Vec6 Rod::inertialTerms(const Vec3& q, const Vec3& w, const Vec3& arm) const {
  // A uniform solid cylinder: mass centre at mid-length, inertia about it m (L^2/12 + d^2/16)
  // across the axis and m d^2 / 8 about it. With c the centre's arm from the reference point:
  //   m (a + alpha x c + w x (w x c)),  I_c alpha + w x I_c w + c x m (...).
  const double mass = this->mass(), L = length(), d = type.diameter;
  const Mat3 axial = q * q.transpose();
  const Mat3 Ic = mass * (L * L / 12.0 + d * d / 16.0) * (Mat3::Identity() - axial) + mass * d * d / 8.0 * axial;
  const Vec3 c = arm + 0.5 * L * q;
  const Vec3 centripetal = mass * w.cross(w.cross(c));
  core::Vec6 t;
  t << centripetal, w.cross(Ic * w) + c.cross(centripetal);
  return t;
}

}  // namespace moorfarm::model
