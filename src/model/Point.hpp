#pragma once
// A Point (the paper's "Connection"): where line ends meet. Fixed points are anchors, coupled
// points move rigidly with a platform, free points are 3-DOF masses (a massless free point simply
// joins lines, carrying the end nodes' mass).
#include <string>

#include "core/Types.hpp"
#include "env/Environment.hpp"

namespace moorfarm::model {

/// Rod: one end of a Rod (which carries the point's lines' loads).
enum class PointKind { Fixed, Coupled, Free, Body, Rod };

struct Point {
  std::string name;
  PointKind kind = PointKind::Fixed;
  /// Fixed and free: global position [m] (free: where it starts). Coupled and body: position
  /// in the platform's or body's frame relative to its reference point [m].
  Vec3 position = Vec3::Zero();
  int platform = -1;     ///< index of the platform a coupled point moves with
  int body = -1;         ///< index of the body a body point is fixed to
  int rod = -1;          ///< index of the rod whose end a rod point is
  bool rod_end_b = false;  ///< a rod point at the rod's end B (else end A)
  double mass = 0.0;     ///< [kg]
  double volume = 0.0;   ///< displaced volume [m^3]
  double CdA = 0.0;      ///< drag coefficient times frontal area [m^2]
  double Ca = 0.0;       ///< added-mass coefficient on the displaced volume [-]
  /// A free point that exists only once a failure creates it (no state, no lines until then).
  bool dormant = false;
  /// A free point that is a zero-length rod (rods.NAME with segments 0): the lines with bending
  /// stiffness at its two ends are clamped to one axis through it, the one their clamps' moments
  /// balance about (System::jointAxes), so bending passes through it as through a rod.
  bool joint = false;

  /// The point's own loads at velocity `v`: weight, buoyancy, and drag against the current `u`.
  Vec3 ownForce(const Vec3& v, const Vec3& u, const env::Environment& env) const {
    const double rho = env.water_density;
    Vec3 f(0.0, 0.0, (rho * volume - mass) * env.gravity);
    if (CdA > 0.0) {
      const Vec3 rel = u - v;
      f += 0.5 * rho * CdA * rel.norm() * rel;
    }
    return f;
  }
  /// The point's own mass including added mass [kg] (isotropic).
  double ownMass(const env::Environment& env) const {
    return mass + env.water_density * volume * Ca;
  }
};

}  // namespace moorfarm::model
