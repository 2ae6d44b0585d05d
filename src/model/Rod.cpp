#include "model/Rod.hpp"

#include "model/Cylinder.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::model {

void Rod::loads(const Vec3& rA, const Vec3& q, const Vec3& vA, const Vec3& w, const env::Environment& env,
                core::Vec6& f, core::Mat6& m, double t, bool waves_on, AddedMass* added,
                env::WaveProbe* probes) const {
  // Every node's load acts at an arm s q from end A and every slice's mass sits on the axis,
  // so the sums over nodes reduce to a few scalars: with N = I - q q^T and P = q q^T, a mass
  // M3 = mu I + alpha N + epsilon P at arm c q, turning about its own centre with J, adds
  //   [ M3                 -c (mu + alpha) [q]x ]
  //   [ c (mu + alpha) [q]x  c^2 (mu + alpha) N + J ]   (paper eqs. 5-8; [q]x N = [q]x, [q]x P = 0)
  // about end A, and a force f at arm s q the moment s q x f.
  const double rho = env.water_density, g = env.gravity;
  const double L = length(), d = type.diameter, h = L / segments;
  const double area = 0.25 * M_PI * d * d;
  const bool drag = rho > 0.0 && (type.Cd > 0.0 || type.CdAx > 0.0);
  const bool waves = waves_on && rho > 0.0 && env.waves.active();
  double mu0 = 0.0, mu1 = 0.0, mu2 = 0.0;  // structural mass: sum of m, m c, m c^2
  double jn = 0.0, ja = 0.0;               // slices' own inertia across and about the axis
  double al0 = 0.0, al1 = 0.0, al2 = 0.0;  // transverse added mass: sum of a, a c, a c^2 ...
  double aj = 0.0;                         // ... and its slices' own rotational inertia
  const double hemisphere = M_PI * d * d * d / 12.0;  // the end's added-mass volume
  double end_mass_a = 0.0, end_mass_b = 0.0;         // axial added mass of the wet ends
  double lift = 0.0, lift_arm = 0.0;       // buoyancy and its first moment along the axis
  Vec3 force = Vec3::Zero(), moment_arm = Vec3::Zero();  // sum of f and of s f
  double lift_lateral = 0.0;                             // buoyancy's moment across the axis
  double p_end_a = 0.0, p_end_b = 0.0;  // the wave's dynamic pressure on each wet end face [Pa]
  bool wet_a = false, wet_b = false;
  bool crossing = false, cut = false;   // some slice is not all wet; one is cut by the surface
  double eta_cross = 0.0;               // the elevation over the cut one (or the first not all wet)
  const double sin_tilt = std::sqrt(std::max(0.0, 1.0 - q.z() * q.z()));  // of the axis from vertical
  for (int i = 0; i <= segments; ++i) {
    const double s = i * h;
    const double a = std::max(0.0, s - 0.5 * h), b = std::min(L, s + 0.5 * h);
    const double l = b - a, c = 0.5 * (a + b);
    // Structure: the slice as a short solid cylinder.
    const double ms = type.mass_per_length * l;
    mu0 += ms, mu1 += ms * c, mu2 += ms * c * c;
    jn += ms * (l * l / 12.0 + d * d / 16.0);
    ja += ms * d * d / 8.0;
    if (!(rho > 0.0)) continue;
    const Vec3 node = rA + s * q;
    // The surface over this node: the wave's, or still water. A slice that no wave can reach
    // is wet whatever the surface does: it skips the elevation sum.
    const double top = std::max(rA.z() + a * q.z(), rA.z() + b * q.z()) + 0.5 * d * sin_tilt;
    const double eta = !(waves && top > -env.waves.maxCrest()) ? 0.0
                       : probes ? env.waves.elevation(node, t, probes[2 * i])
                                : env.waves.elevation(node.x(), node.y(), t);
    const WetPart wp = wetPart(a, b, rA.z() - eta, q.z(), sin_tilt, 0.5 * d);
    if (wp.volume < area * l * (1.0 - 1e-12) && (!crossing || (!cut && wp.volume > 0.0))) {
      // Not all wet: the surface is here or beyond. A slice it cuts, if any, says where.
      crossing = true, eta_cross = eta, cut = wp.volume > 0.0;
    }
    // Drag and added mass on the wet volume's equivalent length, at its centroid.
    const double ls = wp.volume / area, cs = wp.volume > 0.0 ? wp.axial / wp.volume : s;
    if (ls > 0.0) {
      lift += rho * g * wp.volume, lift_arm += rho * g * wp.axial, lift_lateral += rho * g * wp.lateral;
      const double am = rho * type.Ca * area * ls;  // transverse added mass of the wet part
      al0 += am, al1 += am * cs, al2 += am * cs * cs, aj += am * ls * ls / 12.0;
    }
    const bool wet = node.z() < eta;
    const bool end = i == 0 || i == segments;
    if (!(ls > 0.0 && (drag || waves)) && !(end && wet)) continue;
    Vec3 u = env.currentAt(node.x(), node.y(), std::min(node.z(), 0.0), t);
    Vec3 fn = Vec3::Zero();
    if (waves) {
      // Morison inertia across the axis on the wet slice, along it on a wet end.
      // At the wet part's centre (a midpoint rule over the slices), or at the node for an end.
      Vec3 wu, wa;
      const Vec3 at = ls > 0.0 ? Vec3(rA + cs * q) : node;
      if (probes) env.waves.kinematics(at, t, wu, wa, probes[2 * i + 1]);
      else env.waves.kinematics(at, t, wu, wa);
      u += wu;
      const Vec3 wa_t = wa.dot(q) * q;
      fn += rho * (1.0 + type.Ca) * area * ls * (wa - wa_t);
      if (end && wet) {
        // Along the axis: the end's added mass on a hemisphere, and (after the loop, once the
        // surface crossing is known) the incident wave's dynamic pressure on the end face.
        fn += rho * type.CaEnd * hemisphere * wa_t;
        // Exact at the end; through a cache at the wet part's centre (where the cache samples),
        // carried to the end along the gradient -rho a.
        (i == 0 ? p_end_a : p_end_b) =
            rho * (probes ? env.waves.pressure(at, t, probes[2 * i + 1]) - wa.dot(node - at) : env.waves.pressure(node, t));
        (i == 0 ? wet_a : wet_b) = true;
      }
    }
    const Vec3 rel = u - (vA + w.cross(s * q));
    const Vec3 rel_t = rel.dot(q) * q, rel_n = rel - rel_t;
    if (drag && ls > 0.0)
      fn += 0.5 * rho * (type.Cd * d * ls * rel_n.norm() * rel_n + type.CdAx * M_PI * d * ls * rel_t.norm() * rel_t);
    if (end && wet) {
      // End effects: drag on the end face, added mass of a hemisphere, both axial.
      fn += 0.5 * rho * type.CdEnd * area * rel_t.norm() * rel_t;
      (i == 0 ? end_mass_a : end_mass_b) = rho * type.CaEnd * hemisphere;
    }
    force += fn;
    moment_arm += s * fn;
  }
  // Froude-Krylov along the axis: the dynamic pressure on the wet end faces, pushing into the
  // rod (both ends wet: their difference is rho V a along the axis). Where the surface cuts
  // the rod, the buoyancy above, measured to the wave surface, already holds rho g A eta of
  // it: the end's share is then p - rho g eta, so that a column of draft T feels
  // rho g A (T + eta e^(-k T)) in deep water, not rho g A (T + eta) (exact for a vertical
  // column; a tilted one's surface term is approximate).
  if (wet_a || wet_b) {
    // With an end wet and a slice not all wet, the surface cuts the rod.
    const double surface = crossing ? rho * g * eta_cross : 0.0;
    const Vec3 fa = wet_a ? Vec3(area * (p_end_a - surface) * q) : Vec3::Zero();
    const Vec3 fb = wet_b ? Vec3(-area * (p_end_b - surface) * q) : Vec3::Zero();
    force += fa + fb;
    moment_arm += L * fb;
  }
  // Weight at the slices' centres, buoyancy at the wet parts' centres, vertical both.
  const Vec3 up = Vec3::UnitZ();
  force += (lift - mu0 * g) * up;
  moment_arm += (lift_arm - mu1 * g) * up;
  // The wet centroid's offset across the axis, along u = (e_z - q_z q) / sin_tilt: its moment
  // is lift_lateral u x e_z = -lift_lateral q_z / sin_tilt (q x e_z).
  Vec3 couple = Vec3::Zero();
  if (sin_tilt > 0.0) couple = -lift_lateral * q.z() / sin_tilt * q.cross(up);
  f << force, q.cross(moment_arm) + couple;
  const Mat3 P = q * q.transpose(), N = Mat3::Identity() - P;
  const Mat3 sq = core::skew(q);
  m.topLeftCorner<3, 3>() = mu0 * Mat3::Identity() + al0 * N + (end_mass_a + end_mass_b) * P;
  m.topRightCorner<3, 3>() = -(mu1 + al1) * sq;
  m.bottomLeftCorner<3, 3>() = (mu1 + al1) * sq;
  m.bottomRightCorner<3, 3>() = (mu2 + al2 + jn + aj) * N + ja * P;
  if (added) *added = AddedMass{al0, al1, al2, aj, end_mass_a, end_mass_b};
}

core::Vec6 Rod::inertialTerms(const Vec3& q, const Vec3& w, const Vec3& arm, const AddedMass& added) const {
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
  // The added mass reacts to a node's whole acceleration, its centripetal part included (as a
  // line node's does): a slice at arm + s q has w x (w x arm) + s w x (w x q) of it, taken
  // across the axis (N); an end hemisphere along it (P). Summed with the moments of loads().
  const Mat3 N = Mat3::Identity() - axial;
  const Vec3 u = w.cross(w.cross(arm)), v = w.cross(w.cross(q));
  const Vec3 f_side = N * (added.a0 * u + added.a1 * v), s_side = N * (added.a1 * u + added.a2 * v);
  const Vec3 f_ends = axial * ((added.end_a + added.end_b) * u + added.end_b * L * v);
  const Vec3 f_added = f_side + f_ends;
  t.head<3>() += f_added;
  t.tail<3>() += arm.cross(f_added) + q.cross(s_side) + w.cross(added.spin * (N * w));
  return t;
}

}  // namespace moorfarm::model
