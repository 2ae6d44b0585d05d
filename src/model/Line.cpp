#include "model/Line.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace moorfarm::model {

Line::Line(std::string name, const LineType& type, double unstretched_length, int segments,
           const env::Environment& env)
    : name_(std::move(name)),
      type_(type),
      env_(&env),
      n_(segments),
      length_(unstretched_length),
      l0_(unstretched_length / segments),
      inv_l0_(segments / unstretched_length),
      r_(segments + 1),
      v_(segments + 1),
      seg_dir_(segments),
      axial_(segments) {
  assert(segments >= 1 && unstretched_length > 0.0);
  const double rho = env.water_density;
  const double d = type.diameter;
  const double area = 0.25 * kPi * d * d;
  const double volume = area * l0_;
  weight_z_ = (rho * area - type.mass_per_length) * env.gravity * l0_;
  drag_n_ = 0.5 * rho * type.Cd * d * l0_;
  drag_t_ = 0.5 * rho * type.CdAx * kPi * d * l0_;
  mass_iso_ = type.mass_per_length * l0_ + rho * volume * type.Ca;
  mass_axial_ = rho * volume * (type.CaAx - type.Ca);
  bed_k_ = env.seabed.stiffness * d * l0_;
  bed_c_ = env.seabed.damping * d * l0_;
  // A negative BA is a damping ratio zeta of the segment's axial mode: BA = zeta l0 sqrt(EA w)
  // makes the line's highest axial mode (nodes moving in antiphase) exactly zeta-damped.
  damping_ba_ = type.BA >= 0.0
                    ? type.BA
                    : -type.BA * l0_ * std::sqrt(type.maxAxialStiffness() * type.mass_per_length);
  has_drag_ = rho > 0.0 && (type.Cd > 0.0 || type.CdAx > 0.0);
  has_added_axial_ = mass_axial_ != 0.0;
  has_seabed_ = env.seabed.stiffness > 0.0 || env.seabed.damping > 0.0;
  has_current_ = env.current.active() && has_drag_;
  has_bending_ = type.EI > 0.0;
  if (has_bending_) bend_.assign(segments + 1, Vec3::Zero());
}

double Line::axialTension(double strain) const {
  if (strain <= 0.0) return 0.0;  // a line carries no compression
  return type_.EA_table.empty() ? type_.EA * strain : std::max(0.0, type_.EA_table(strain));
}

double Line::dampingForce(double strain_rate) const {
  return type_.BA_table.empty() ? damping_ba_ * strain_rate : type_.BA_table(strain_rate);
}

double Line::wetWeightPerLength() const { return -weight_z_ / l0_; }

inline Vec3 Line::nodeLoad(int i, const Vec3& q, double share) const {
  // Weight and buoyancy, Morison drag split along and across the tangent q, seabed contact.
  // Everything acting on node i except the segments' axial forces and an attachment's reaction;
  // `share` is the node's fraction of a segment (1 inside, 1/2 at the ends).
  Vec3 f(0.0, 0.0, share * weight_z_);
  const Vec3& r = r_[i];
  const Vec3& v = v_[i];
  if (has_drag_) {
    Vec3 u = -v;
    if (has_current_) u += env_->current.at(r.z());
    const double ut = u.dot(q);
    const Vec3 un = u - ut * q;
    f += (share * drag_n_ * un.norm()) * un + (share * drag_t_ * std::abs(ut) * ut) * q;
  }
  const double z_bed = -env_->depth;
  if (has_seabed_ && r.z() < z_bed) {
    // Spring-damper over the contact area d*l; the seabed pushes but never pulls.
    const double normal = std::max(0.0, share * (bed_k_ * (z_bed - r.z()) - bed_c_ * v.z()));
    f.z() += normal;
    const double mu = env_->seabed.friction;
    if (mu > 0.0) {
      const Vec3 vh(v.x(), v.y(), 0.0);
      f -= (mu * normal / std::max(vh.norm(), env_->seabed.friction_velocity)) * vh;
    }
  }
  return f;
}

inline double Line::segmentForce(int i, Vec3& q) const {
  // Axial force in segment i (paper eq. 1): tension-only elasticity plus internal damping.
  const Vec3 dr = r_[i + 1] - r_[i];
  const double l = dr.norm();
  q = dr * (1.0 / l);
  const double strain = l * inv_l0_ - 1.0;
  double t = axialTension(strain);
  return t + dampingForce(q.dot(v_[i + 1] - v_[i]) * inv_l0_);
}

void Line::addBendingForces() {
  // Discrete bending energy E_i = (EI / l0) (1 - q_a . q_b) at every internal node i, with q_a,
  // q_b the unit directions of the segments before and after it: for small angles this is
  // EI kappa^2 / 2 over the node's length l0 with kappa = angle / l0. The forces are -dE/dr,
  // using dq/dr_end = (I - q q^T) / l; the ends are pinned (no end moments).
  const double k = type_.EI * inv_l0_;
  for (auto& f : bend_) f.setZero();
  for (int i = 1; i < n_; ++i) {
    const Vec3 da = r_[i] - r_[i - 1], db = r_[i + 1] - r_[i];
    const double la = da.norm(), lb = db.norm();
    const Vec3 qa = da / la, qb = db / lb;
    const Vec3 f_prev = -k * (qb - qa * qa.dot(qb)) / la;  // -dE/dr_{i-1}
    const Vec3 f_next = k * (qa - qb * qb.dot(qa)) / lb;   // -dE/dr_{i+1}
    bend_[i - 1] += f_prev;
    bend_[i + 1] += f_next;
    bend_[i] -= f_prev + f_next;
  }
}

void Line::evaluate(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                    const double* pos, const double* vel, double* acc) {
  const int n = n_;
  r_[0] = rA;
  v_[0] = vA;
  r_[n] = rB;
  v_[n] = vB;
  for (int i = 1; i < n; ++i) {
    r_[i] = Vec3(pos[3 * (i - 1)], pos[3 * (i - 1) + 1], pos[3 * (i - 1) + 2]);
    v_[i] = Vec3(vel[3 * (i - 1)], vel[3 * (i - 1) + 1], vel[3 * (i - 1) + 2]);
  }
  if (has_bending_) addBendingForces();
  // One pass along the line: segment i is computed once and used by nodes i and i+1.
  Vec3 q_prev;
  double t_prev = segmentForce(0, q_prev);
  axial_[0] = t_prev;
  seg_dir_[0] = q_prev;
  const double inv_mass = 1.0 / mass_iso_;
  const double axial_fraction = mass_axial_ / (mass_iso_ + mass_axial_);
  for (int i = 1; i < n; ++i) {
    Vec3 q_next;
    const double t_next = segmentForce(i, q_next);
    axial_[i] = t_next;
    seg_dir_[i] = q_next;
    Vec3 q = q_prev + q_next;
    const double qn2 = q.squaredNorm();
    q = qn2 > 1e-24 ? Vec3(q * (1.0 / std::sqrt(qn2))) : q_next;  // node tangent
    Vec3 f = nodeLoad(i, q, 1.0);
    if (has_bending_) f += bend_[i];
    f += t_next * q_next - t_prev * q_prev;
    // (a I + b q q^T)^-1 f = (f - b/(a+b) q (q.f)) / a   (paper eq. 5 added mass)
    if (has_added_axial_) f -= (axial_fraction * q.dot(f)) * q;
    f *= inv_mass;
    acc[3 * (i - 1)] = f.x();
    acc[3 * (i - 1) + 1] = f.y();
    acc[3 * (i - 1) + 2] = f.z();
    q_prev = q_next;
    t_prev = t_next;
  }

  end_a_.tangent = seg_dir_[0];
  end_a_.force = nodeLoad(0, end_a_.tangent, 0.5) + axial_[0] * seg_dir_[0];
  if (has_bending_) end_a_.force += bend_[0];
  end_a_.mass_iso = 0.5 * mass_iso_;
  end_a_.mass_axial = 0.5 * mass_axial_;
  end_b_.tangent = seg_dir_[n - 1];
  end_b_.force = nodeLoad(n, end_b_.tangent, 0.5) - axial_[n - 1] * seg_dir_[n - 1];
  if (has_bending_) end_b_.force += bend_[n];
  end_b_.mass_iso = 0.5 * mass_iso_;
  end_b_.mass_axial = 0.5 * mass_axial_;
}

Line::StepLimit Line::stableTimeStep() const {
  // Highest axial mode of the lumped chain: omega = 2 c / l0 with c = sqrt(EA / m'), where m'
  // is the mass per length including axial added mass. With damping ratio zeta > 1 the fast
  // real eigenvalue is omega (zeta + sqrt(zeta^2 - 1)). An explicit step resolves it when
  // dt <= 2 / |lambda|.
  const double ea = type_.maxAxialStiffness();
  const double m_axial = (mass_iso_ + mass_axial_) / l0_;
  StepLimit best{1e300, "none"};
  if (ea > 0.0) {
    const double omega = 2.0 * std::sqrt(ea / m_axial) * inv_l0_;
    // zeta = c / sqrt(k m) for the antiphase mode, with c = BA / l0, k = EA / l0, m = w l0.
    const double ba = type_.BA_table.empty() ? damping_ba_ : std::abs(type_.BA_table.maxSlope());
    const double zeta = ba * inv_l0_ / std::sqrt(ea * type_.mass_per_length);
    const double lambda = zeta > 1.0 ? omega * (zeta + std::sqrt(zeta * zeta - 1.0)) : omega;
    best = {2.0 / lambda, "axial stiffness"};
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
  return best;
}

}  // namespace moorfarm::model
