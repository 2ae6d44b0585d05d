// Line: what the stable-step guard, the monitor and the failure handling read of a line after
// an evaluation (model/Line.hpp): its step limits and modes, energies, recoil after a release,
// whether it can reach the seabed. Line.cpp holds the evaluation itself.
#include <algorithm>
#include <cmath>

#include "model/Line.hpp"

#include <Eigen/Eigenvalues>

namespace moorfarm::model {

std::vector<std::pair<double, double>> Line::viscoelasticPairs() const {
  std::vector<std::pair<double, double>> pairs;
  if (!syrope_) {
    // EA_2 at its least and at its largest (at twice the line's largest strain now, for a
    // mean-load slope), EA_1 the static branch's spring in series with it.
    for (const double ea2 : {dynamicEA(0.0), dynamicEA(evaluated_ ? 2.0 * std::max(0.0, len_.maxCoeff()) : 0.0)})
      pairs.push_back({staticBranchEA(ea2), ea2});
    return pairs;
  }
  // A Syrope rope: its static branch's stiffest tangent up to twice the line's largest tension
  // now (the whole table before an evaluation) on the original curve beyond its segments' least
  // memory and on the working curves of their least and largest; EA_2 at no mean tension and at
  // that tension.
  const double t_upper = evaluated_ ? 2.0 * std::max(0.0, ten_.maxCoeff()) : type_.EA_table.y().back();
  SyropeCurves::Working most, least = syrope_->working(rope_tmax0_);
  bool first = true;
  for (std::size_t i = 0; i < wc_.size(); ++i) {
    if (!(wc_memory_[i] == wc_memory_[i])) continue;  // not evaluated yet
    if (first || wc_[i].tmax < least.tmax) least = wc_[i];
    if (first || wc_[i].tmax > most.tmax) most = wc_[i];
    first = false;
  }
  const double ea1 = syrope_->stiffest(least.tmax, t_upper, least, most);
  for (const double ea2 : {syrope_->dynamicEA(0.0), syrope_->dynamicEA(t_upper)}) pairs.push_back({ea1, ea2});
  return pairs;
}

Line::StepLimit Line::stableTimeStep() const {
  // Highest axial mode of the lumped chain: omega = 2 c / l0 with c = sqrt(EA / m'), where m'
  // is the mass per length including axial added mass. With damping ratio zeta > 1 the fast
  // real eigenvalue is omega (zeta + sqrt(zeta^2 - 1)). An explicit step resolves it when
  // dt <= 2 / |lambda|.
  const double ea = type_.maxAxialStiffness();
  const double m_axial = (mass_iso_ + mass_axial_) / l0_;
  const double c_f = frictionDamping();
  StepLimit best{1e300, "none"};
  if (ea > 0.0) {
    const double omega = 2.0 * std::sqrt(ea / m_axial) * inv_l0_;
    // zeta = c / sqrt(k m) for the antiphase mode, with c = BA / l0, k = EA / l0, m = w l0.
    const double ba = type_.BA_table.empty() ? damping_ba_ : std::abs(type_.BA_table.maxSlope());
    double zeta = ba * inv_l0_ / std::sqrt(ea * type_.mass_per_length);
    // On the seabed, friction below friction_velocity is a damper on every node, c_f = mu N /
    // v_slip, and it adds to the same mode's damping: zeta_f = c_f / (2 m omega). Left out, a
    // critically damped chain on a rough seabed is unstable at 60 % of the estimate.
    const double zeta_f = c_f / (2.0 * m_axial * l0_ * omega);
    zeta += zeta_f;
    const double lambda = zeta > 1.0 ? omega * (zeta + std::sqrt(zeta * zeta - 1.0)) : omega;
    best = {2.0 / lambda, zeta_f > 0.0 && zeta > 1.0 ? "axial stiffness with seabed friction" : "axial stiffness"};
  }
  if (has_bending_) {
    // Zig-zag mode of the bending springs: each node turns by 4u / l0, and three node angles
    // act on every node; 16 sqrt(EI / m') / l0^2 bounds the fastest bending frequency.
    const double omega = 16.0 * std::sqrt(type_.EI / (mass_iso_ * inv_l0_)) * inv_l0_ * inv_l0_;
    if (2.0 / omega < best.dt) best = {2.0 / omega, "bending stiffness"};
  }
  if (has_seabed_ && env_->seabed.stiffness > 0.0) {
    // A node resting on the seabed: vertical spring kbot d l0 on the node's transverse mass.
    const double omega = std::sqrt(bed_k_ / mass_iso_);
    if (2.0 / omega < best.dt) best = {2.0 / omega, "seabed stiffness"};
  }
  if (has_seabed_ && env_->seabed.damping > 0.0) {
    const double rate = bed_c_ / mass_iso_;
    if (2.0 / rate < best.dt) best = {2.0 / rate, "seabed damping"};
  }
  if (c_f > 0.0 && 2.0 * mass_iso_ / c_f < best.dt)
    best = {2.0 * mass_iso_ / c_f, "seabed friction"};  // sliding across the line
  return best;
}

void Line::appendModes(std::vector<Mode>& out, bool seabed, bool provisional, double release_tension) const {
  const double recoil_speed = std::max(recoil_speed_, release_tension > 0.0 ? recoilSpeed(release_tension) : 0.0);
  const double rho = env_->water_density;
  const double c_f = seabed ? frictionDamping() : 0.0;
  // The lightest node: a node above the water carries no added mass (lines at the surface).
  const double m_iso = dry_mass_ + min_wet_ * (mass_iso_ - dry_mass_), m_ax = min_wet_ * mass_axial_;
  // Axial: the lumped chain of node masses m (with axial added mass), springs k = EA / l0 and
  // dashpots c = BA / l0 has the modes m lambda^2 + 4 c s^2 lambda + 4 k s^2 = 0, s = sin(j pi /
  // 2N): omega_j = 2 sqrt(k / m) s, zeta_j = c s / sqrt(k m). The damping ratio falls with the
  // frequency, so the low modes hug the imaginary axis and the whole branch is sampled (24
  // modes spread to the top, s = 1). Seabed friction's regularised damper c_f on a resting
  // node adds to every mode's damping.
  // A slack segment keeps its dashpot but loses its spring: where segments can go slack (one
  // carries less than a tenth of the line's largest tension, as the lying part of a slack chain
  // does; a line released by a failure; no evaluation yet) the branch lambda = -(4 c s^2 +
  // c_f) / m counts too, twice as fast as the taut branch's for a critically damped line
  // (measured on a chain half on the seabed, BA = -1: unstable above 0.51 x the taut branch's
  // rk2 limit).
  // A tabulated EA is sampled at its steepest slope and at the slope of every piece of the
  // table the segments' strains are on now: with a damping set for the steepest slope, a
  // softer piece leaves the highest mode overdamped, and its fast real root, -omega (zeta +
  // sqrt(zeta^2 - 1)), is the faster the softer the spring (a taut polyester table at 5 %
  // strain, slope 0.74 of the steepest: unstable at 0.83 of the steepest slope's rk2 limit).
  const double ea = type_.maxAxialStiffness();
  std::vector<std::pair<double, double>> slopes{{ea, segmentDamping()}};  // spring [N], dashpot [N s / m]
  if (!type_.EA_table.empty() && evaluated_ && n_ >= 2)
    for (const double slope : type_.EA_table.slopesOver(std::max(0.0, len_.minCoeff()), std::max(0.0, len_.maxCoeff())))
      if (slope > 0.0 && slope < ea) slopes.push_back({slope, segmentDamping()});
  if (ea > 0.0 && n_ >= 2) {
    const double m = m_iso + m_ax;
    bool slack = recoil_speed > 0.0 || !evaluated_;
    if (!slack) {
      const double most = ten_.maxCoeff();
      for (int i = 0; i < n_ && !slack; ++i)
        slack = (!provisional && len_[i] <= 0.0) || (most > 0.0 && ten_[i] < 0.1 * most);
    }
    const int samples = std::min(n_, 24);
    auto sampleAt = [&](int j) { return j == samples ? 1.0 : std::sin(0.5 * kPi * j / samples); };
    const char* axial = c_f > 0.0 ? "axial stiffness with seabed friction" : "axial stiffness";
    double c = slopes.front().second;  // the slack segments' dashpot
    if (!type_.viscoelastic()) {
      for (const auto& [slope, cs] : slopes) {
        const double k = slope * inv_l0_;
        for (int j = 1; j <= samples; ++j) {
          const double s = sampleAt(j);
          const double omega = 2.0 * std::sqrt(k / m) * s;
          const double zeta = cs * s / std::sqrt(k * m) + c_f / (2.0 * m * omega);
          out.push_back({oscillatorEigenvalue(omega, zeta), axial});
        }
      }
    } else {
      // A viscoelastic segment's force is E*(lambda) strain, E* = E1 E2 / (E1 + E2), E1 = EA_1
      // + lambda BA, E2 = EA_2 + lambda BA_d, so the chain's modes are the roots of (m lambda^2
      // + c_f lambda)(E1 + E2) + 4 s^2 E1 E2 / l0 = 0, a cubic: two of the axial branch, and
      // the flow between the branches. Sampled with EA_2 at its least and its largest (at
      // twice the line's largest strain now, for a mean-load slope).
      // A Syrope rope: EA_1 the stiffest tangent of its static branch up to twice the line's
      // largest tension now (the whole table before an evaluation), EA_2 at no mean tension
      // and at that tension.
      const double ba = type_.BA, bad = type_.BA_dynamic;
      c = ba * bad / (ba + bad) * inv_l0_;  // the two dashpots in series
      for (const auto& [ea1, ea2] : viscoelasticPairs()) {
        for (int j = 1; j <= samples; ++j) {
          const double s = sampleAt(j), K = 4.0 * s * s * inv_l0_;
          Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();  // of lambda^3 + p2 lambda^2 + p1 lambda + p0
          const double a3 = m * (ba + bad);
          companion(0, 0) = -(m * (ea1 + ea2) + c_f * (ba + bad) + K * ba * bad) / a3;
          companion(0, 1) = -(c_f * (ea1 + ea2) + K * (ea1 * bad + ea2 * ba)) / a3;
          companion(0, 2) = -(K * ea1 * ea2) / a3;
          companion(1, 0) = companion(2, 1) = 1.0;
          const Eigen::Vector3cd roots = Eigen::EigenSolver<Eigen::Matrix3d>(companion, false).eigenvalues();
          for (const std::complex<double>& r : roots)
            if (r.imag() >= 0.0) out.push_back({r, r.imag() > 0.0 ? axial : "viscoelastic flow"});
        }
      }
    }
    if (slack && c + c_f > 0.0) out.push_back({{-(4.0 * c + c_f) / m, 0.0}, "axial damping of slack segments"});
  }
  if (type_.viscoelastic() && n_ == 1) {
    // One segment between its attachments has no node of its own, but the flow between its
    // branches is a mode: with the ends held, (BA + BA_d) e1' = -(EA_1 + EA_2) e1 + ...
    for (const auto& [ea1, ea2] : viscoelasticPairs())
      out.push_back({{-(ea1 + ea2) / (type_.BA + type_.BA_dynamic), 0.0}, "viscoelastic flow"});
  }
  // Across the line the string and bending zig-zags (acrossZigzag) have no linear damping;
  // quadratic drag bounds what numerical growth can do to them: at an amplitude of
  // kDragHeldAmplitude of the diameter its equivalent linear damping rate is (8 / 3 pi) c_q u /
  // (2 m) with u = amplitude x omega.
  if (n_ >= 2) {
    const AcrossZigzag across = acrossZigzag();
    const double bound_amplitude = kDragHeldAmplitude * type_.diameter;
    auto bounded = [&](double omega) {
      return rho > 0.0 ? (8.0 / (3.0 * kPi)) * min_wet_ * drag_n_ * bound_amplitude * omega / (2.0 * m_iso) : 0.0;
    };
    if (across.string > 0.0)
      out.push_back({{0.0, across.string}, "transverse (string) stiffness", bounded(across.string)});
    if (across.bending > 0.0) out.push_back({{0.0, across.bending}, "bending stiffness", bounded(across.bending)});
  }
  const bool viv = type_.hasViv() && n_ >= 2;
  if ((has_drag_ || viv) && rho > 0.0) {
    // Quadratic drag c |u| u damps a node moving at u with the linear rate 2 c |u| / m: at the
    // fastest node's speed relative to the water (and the recoil speed of a released line),
    // for a light line in water a fast, real mode.
    double speed = 0.0;
    if (evaluated_)
      for (int i = 0; i <= n_; ++i) speed = std::max(speed, std::sqrt(vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]));
    if (has_current_ && evaluated_) {
      double current = 0.0;  // the strongest current at the line's nodes over the run, bounding the relative speed
      for (int i = 0; i <= n_; ++i) current = std::max(current, env_->maxCurrentSpeedAt(px_[i], py_[i], pz_[i]));
      speed += current;
    }
    const bool recoil = recoil_speed > speed;
    speed = std::max(speed, recoil_speed);
    // VIV's lift, lift_ |u_n|^2 across the flow, changes with the node's velocity at most as
    // fast as a drag of the same coefficient: it is counted with the drag.
    const double rate = 2.0 * speed * std::max((drag_n_ + lift_) / mass_iso_, drag_t_ / (mass_iso_ + mass_axial_));
    if (rate > 0.0) out.push_back({{-rate, 0.0}, recoil ? "quadratic drag at the recoil speed" : "quadratic drag at the nodes' speed"});
    // VIV's phase locks onto the node's motion at a rate of up to 2 pi dF |u_n| / d.
    if (viv && speed > 0.0)
      out.push_back({{-2.0 * kPi * type_.viv.dF * speed / type_.diameter, 0.0}, "VIV phase synchronisation"});
  }
  if (seabed && has_seabed_) {
    // A node resting on the seabed: the vertical spring kbot d l0 and damper cbot d l0 on its
    // transverse mass; sliding along the seabed, friction's regularised damping c_f.
    const double k = bed_k_, c = bed_c_, m = mass_iso_;
    if (k > 0.0)
      out.push_back({oscillatorEigenvalue(std::sqrt(k / m), c / (2.0 * std::sqrt(k * m))), "seabed contact"});
    else if (c > 0.0)
      out.push_back({{-c / m, 0.0}, "seabed damping"});
    if (c_f > 0.0) out.push_back({{-c_f / m, 0.0}, "seabed friction"});
  }
}

Line::AcrossZigzag Line::acrossZigzag() const {
  // With the nodes' transverse mass (added mass included; a node above the water has none),
  // tension T and spacing l0, the zig-zag string mode 2 sqrt(T / (m l0)); with EI the bending
  // zig-zag 4 sqrt(EI / m') / l0^2 (the bending energy EI (D2 w)^2 / 2 l0^3 per node has
  // stiffness at most 16 EI / l0^3 by Gershgorin, a clamped end's 2 EI / l0 included).
  AcrossZigzag out;
  if (n_ < 2) return out;
  const double m_iso = dry_mass_ + min_wet_ * (mass_iso_ - dry_mass_);
  double t_max = 0.0;
  if (evaluated_)
    for (int i = 0; i < n_; ++i) t_max = std::max(t_max, ten_[i]);
  if (t_max > 0.0) out.string = 2.0 * std::sqrt(t_max * inv_l0_ / m_iso);
  if (has_bending_) out.bending = 4.0 * std::sqrt(type_.EI / (m_iso * inv_l0_)) * inv_l0_ * inv_l0_;
  return out;
}

double Line::harmlessZigzagSpeed() const {
  if (env_->water_density <= 0.0 || drag_n_ <= 0.0) return 0.0;
  const AcrossZigzag across = acrossZigzag();
  return kDragHeldAmplitude * type_.diameter * std::max(across.string, across.bending);
}

double Line::energy() const {
  double e = kineticEnergy();
  for (int i = 0; i <= n_; ++i) {
    const double share = (i == 0 || i == n_) ? 0.5 : 1.0;
    e -= share * weight_z_ * pz_[i];
    if (!has_seabed_) continue;
    // The contact spring's energy over the node's distance below the seabed's (tangent) plane.
    double dzdx = 0.0, dzdy = 0.0;
    const double z_bed = on_bathymetry_ ? env_->bathymetry.height(px_[i], py_[i], dzdx, dzdy) : -env_->depth;
    if (env_->seabed.vertical_contact) dzdx = dzdy = 0.0;
    if (pz_[i] < z_bed) {
      const double below = (z_bed - pz_[i]) / std::sqrt(1.0 + dzdx * dzdx + dzdy * dzdy);
      e += 0.5 * share * bed_k_ * below * below;
    }
  }
  for (int i = 0; i < n_; ++i) {
    // The axial added mass's share of the kinetic energy: along each segment, half to each node.
    if (has_added_axial_) {
      const double dv = sx_[i] * (vx_[i] + vx_[i + 1]) + sy_[i] * (vy_[i] + vy_[i + 1]) + sz_[i] * (vz_[i] + vz_[i + 1]);
      e += 0.25 * mass_axial_ * 0.5 * dv * dv;
    }
    const double strain = len_[i];
    if (strain > 0.0) {
      if (type_.EA_table.empty()) {
        e += 0.5 * type_.EA * strain * strain * l0_;
      } else {
        // The tension table's integral to the strain, by Simpson's rule on 16 intervals.
        double sum = 0.0;
        for (int k = 0; k <= 16; ++k) sum += (k == 0 || k == 16 ? 1.0 : (k % 2 ? 4.0 : 2.0)) * axialTension(strain * k / 16.0);
        e += sum * strain / 48.0 * l0_;
      }
    }
  }
  if (has_bending_)
    for (int i = 1; i < n_; ++i)
      e += type_.EI * inv_l0_ * (1.0 - (sx_[i - 1] * sx_[i] + sy_[i - 1] * sy_[i] + sz_[i - 1] * sz_[i]));
  if (clamp_a_) e += 2.0 * type_.EI * inv_l0_ * (1.0 - clamp_dir_a_.dot(Vec3(sx_[0], sy_[0], sz_[0])));
  if (clamp_b_) e += 2.0 * type_.EI * inv_l0_ * (1.0 - clamp_dir_b_.dot(Vec3(sx_[n_ - 1], sy_[n_ - 1], sz_[n_ - 1])));
  return e;
}

double Line::kineticEnergy() const {
  double e = 0.0;
  for (int i = 0; i <= n_; ++i)
    e += ((i == 0 || i == n_) ? 0.25 : 0.5) * mass_iso_ * (vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
  return e;
}

double Line::recoilSpeed(double tension) const {
  const double ea = type_.maxAxialStiffness(), m = (mass_iso_ + mass_axial_) * inv_l0_;
  return ea > 0.0 && m > 0.0 ? tension / std::sqrt(ea * m) : 0.0;
}

void Line::noteRelease(double tension) { recoil_speed_ = std::max(recoil_speed_, recoilSpeed(tension)); }

bool Line::canReachSeabed() const {
  if (!has_seabed_) return false;
  if (!evaluated_) return true;
  double strain = 0.0;
  for (int i = 1; i < n_; ++i)  // the ends move with their attachments, never on their own
    if (pz_[i] <= env_->seabedAt(px_[i], py_[i])) return true;
  // A line lighter than the water it displaces floats up from its ends: it reaches the
  // seabed only where a node is there already (and the run re-checks if one gets there).
  if (wetWeightPerLength() <= 0.0) return false;
  // A line anchored on the seabed that leaves it upwards, with an upward pull at the anchor
  // larger than the whole line's wet weight (a taut or semi-taut line): its nodes come down to
  // the seabed only if the pull at the other end drops by more than that weight, a slack
  // event the run sees and re-checks (System::contactOutsideGuard). The ellipsoid below
  // always reaches the seabed from a focus on it, so it cannot tell such a line apart.
  const double bed_tol = 1e-3 * l0_, weight = wetWeightPerLength() * length_;
  bool anchored = false, pulled_up = true;
  for (const int end : {0, n_}) {
    if (pz_[end] > env_->seabedAt(px_[end], py_[end]) + bed_tol) continue;
    anchored = true;
    const int seg = end == 0 ? 0 : n_ - 1;
    const double up = end == 0 ? sz_[seg] : -sz_[seg];  // the end segment's rise, away from the end
    pulled_up = pulled_up && ten_[seg] * up > weight;
  }
  if (anchored && pulled_up) return false;
  for (int i = 0; i < n_; ++i) strain = std::max(strain, len_[i]);
  // Every point P of a line of length L' between its ends A and B has |PA| + |PB| <= L': the
  // line lies in the ellipsoid of revolution with foci A, B and semi-major axis L' / 2. Its
  // lowest point is the centre's depth less sqrt(a^2 u_z^2 + b^2 (1 - u_z^2)), u = (B - A) / |B - A|.
  const Vec3 a_end = nodePosition(0), b_end = nodePosition(n_);
  const double l_max = length_ * (1.0 + std::max(0.01, 2.0 * strain));
  const double d = (b_end - a_end).norm();
  const double a = 0.5 * l_max;
  // The seabed's highest under the ellipsoid (within a of its centre horizontally), or under
  // the straight line between the ends.
  const Vec3 c = 0.5 * (a_end + b_end);
  if (d >= l_max)
    return std::min(a_end.z(), b_end.z()) <= env_->highestSeabedIn(a_end.x(), b_end.x(), a_end.y(), b_end.y());
  const double z_bed = env_->highestSeabedIn(c.x() - a, c.x() + a, c.y() - a, c.y() + a);
  const double b2 = a * a - 0.25 * d * d;
  const double uz = d > 0.0 ? (b_end.z() - a_end.z()) / d : 0.0;
  const double lowest = 0.5 * (a_end.z() + b_end.z()) - std::sqrt(a * a * uz * uz + b2 * (1.0 - uz * uz));
  return lowest <= z_bed;
}

double Line::frictionDamping() const {
  // The regularised Coulomb friction of a node resting on the seabed with its wet weight:
  // mu N / friction_velocity for sliding slower than friction_velocity; with friction along
  // the line unlike across it, the larger of the two (a damper the stable step must allow,
  // whichever way the node slides).
  const double mu = std::max(env_->seabed.friction, env_->seabed.axialFriction());
  if (!has_seabed_ || mu <= 0.0) return 0.0;
  const double wet = -weight_z_;  // of a node's length l0
  if (!(wet > 0.0)) return 0.0;    // a buoyant line does not press on the seabed
  if (env_->seabed.friction_damping > 0.0) return mu * env_->seabed.friction_damping;  // its slope below N / c
  return mu * wet / env_->seabed.friction_velocity;
}

}  // namespace moorfarm::model
