// System: the right-hand side (rhs) and the loads it assembles: rod kinematics and loads, points
// on rigid objects, the mooring loads on platforms and bodies, line-end forces.
#include "system/System.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "system/Quaternion.hpp"

namespace moorfarm::system {

using model::PointKind;

void System::rodKinematics(int r, const VecX& x) {
  const model::Rod& rod = rods_[r];
  model::Pose& pose = rod_pose_[r];
  const int o = rod_offset_[r];
  if (rod.kind == model::RodKind::Free) {
    pose.position = x.segment<3>(o);
    pose.rotation = rotationOf(x.data() + o + 3);
    pose.velocity = x.segment<3>(o + 7);
    pose.omega = x.segment<3>(o + 10);
    return;
  }
  // End A rides on the parent; the accelerations of a body parent are known only after its
  // solve, which updates them.
  const model::Pose parent = rodParentPose(r);
  const Vec3 arm = parent.rotation * rod.end_a;
  pose.position = parent.position + arm;
  pose.velocity = parent.velocityAt(arm);
  pose.accel = parent.accelerationAt(arm);
  if (rod.kind == model::RodKind::Pinned) {
    pose.rotation = rotationOf(x.data() + o);
    pose.omega = x.segment<3>(o + 4);
  } else {
    pose.rotation = parent.rotation * rod_frame_[r];
    pose.omega = parent.omega;
    pose.alpha = parent.alpha;
  }
}

void System::rodLoads(int r) {
  // Own loads and mass about end A, then the lines at its ends (unless the rod is part of a
  // body, whose points take them). rod_load_ gets the own loads here, the lines' at the end
  // of rhs(). rod_rhs_ is the right-hand side of M a = f about end A,
  // except for a rod fixed to a body: there it and rod_mass_ are about the body's reference.
  const model::Rod& rod = rods_[r];
  const model::Pose& pose = rod_pose_[r];
  const Vec3 q = pose.rotation.col(2);
  core::Vec6 f;
  core::Mat6 m;
  model::Rod::AddedMass added;
  rod.loads(pose.position, q, pose.velocity, pose.omega, *env_, f, m, time_, !static_, &added, rod_probes_[r].data());
  if (rod.kind == model::RodKind::Body) {
    const Vec3 arm = pose.position - body_pose_[rod.body].position;
    core::Vec6 own = f;
    own.tail<3>() += arm.cross(f.head<3>());
    rod_rhs_[r] = own - inertialScale(rod.body) * rod.inertialTerms(q, pose.omega, arm, added);
    rod_mass_[r] = core::translateMass(m, -arm);
    rod_load_[r] = f;  // the lines' part is added once the ends' accelerations are known
    return;
  }
  rod_load_[r] = f;
  core::Vec6 rhs = f - rod.inertialTerms(q, pose.omega, Vec3::Zero(), added);
  for (int p : rod_points_[r])
    if (p >= 0) pointLoadOnRigid(p, pose, rhs, m);
  rod_rhs_[r] = rhs;
  rod_mass_[r] = m;
}

void System::jointAxes(const VecX& x) {
  for (int p : joint_points_) {
    Vec3 sum = Vec3::Zero();
    for (const Attachment& at : point_lines_[p]) {
      const int k = at.line;
      const model::Line& line = lines_[k];
      const int side = at.end_b ? joint_side_b_[k] : joint_side_a_[k];
      if (side == 0 || !(line.type().EI > 0.0) || rod_ends_pinned_[reported_of_[k]] || line_offset_[k] < 0) continue;
      // The end segment, leaving the joint: to the next node inward (an internal node, or the
      // other end of a one-segment line).
      const int n = line.segments(), o = line_offset_[k];
      Vec3 next;
      if (n == 1) next = point_r_[at.end_b ? line_end_a_[k] : line_end_b_[k]];
      else next = x.segment<3>(o + 3 * (at.end_b ? n - 2 : 0));
      const Vec3 u = (next - point_r_[p]).normalized();
      sum += side * (line.type().EI / line.segmentLength()) * u;
    }
    point_axis_[p] = sum.squaredNorm() > 0.0 ? Vec3(sum.normalized()) : Vec3::Zero();
  }
}

Vec3 System::waterVelocity(const Vec3& r, env::WaveProbe& probe) const {
  // Current plus (outside the static solve) the waves' orbital velocity at r.
  Vec3 u = env_->currentAt(r.x(), r.y(), std::min(r.z(), 0.0), static_ ? 0.0 : time_);
  if (!static_ && env_->waves.active()) {
    Vec3 wu, wa;
    env_->waves.kinematics(r, time_, wu, wa, probe);
    u += wu;
  }
  return u;
}

void System::pointLoadOnRigid(int p, const model::Pose& pose, core::Vec6& f, core::Mat6& m,
                              double inertial_scale) const {
  // A point fixed to a rigid object (a body, or a rod's end): its loads and mass about the
  // object's reference point, with the centripetal part of its mass's acceleration (the
  // object turning) moved to the right-hand side.
  Vec3 fp;
  Mat3 mp;
  pointLoad(p, fp, mp);
  const Vec3 arm = point_r_[p] - pose.position;
  f += core::wrench(fp - inertial_scale * (mp * pose.omega.cross(pose.omega.cross(arm))), arm);
  m += core::pointMassAbout(mp, arm);
  f.tail<3>() += pointMoment(p);
}

Vec3 System::pointMoment(int p) const {
  Vec3 m = Vec3::Zero();
  for (const Attachment& at : point_lines_[p]) {
    const model::Line& l = lines_[at.line];
    m += (at.end_b ? l.endB() : l.endA()).moment;
  }
  return m;
}

void System::rhs(double t, const VecX& x, VecX& dxdt) {
  assert(x.size() == state_size_ && dxdt.size() == state_size_);
  time_ = t;
  exchange_->post(*this);  // the other ranks' messages for this evaluation can arrive from now on
  // 1. Kinematics top-down: platforms -> coupled points; free points from the state.
  for (int k : moving_platforms_) {
    poses_[k] = platforms_[k].pose(static_ ? 0.0 : t);
    if (static_) {
      poses_[k].velocity.setZero();
      poses_[k].omega.setZero();
      poses_[k].accel.setZero();
      poses_[k].alpha.setZero();
    }
  }
  for (int b : my_bodies_) {
    const int o = body_offset_[b];
    model::Pose& pose = body_pose_[b];
    pose.position = x.segment<3>(o);
    pose.rotation = Eigen::Quaterniond(x[o + 3], x[o + 4], x[o + 5], x[o + 6]).normalized().toRotationMatrix();
    pose.velocity = x.segment<3>(o + 7);
    pose.omega = x.segment<3>(o + 10);
    if (bodies_[b].pin_platform >= 0) {
      // Pinned: the reference point where its platform carries it, whatever the state's
      // translational part (which only follows it).
      Vec3 a;
      poses_[bodies_[b].pin_platform].pointKinematics(bodies_[b].pin_local, pose.position, pose.velocity, a);
      pin_accel_[b] = a;
    }
  }
  for (int r : my_rods_) rodKinematics(r, x);
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    const model::Point& pt = points_[p];
    if (pt.kind == PointKind::Rod) {
      if (!ownsRod(pt.rod)) continue;  // another rank's: arrives with the exchange
      const model::Pose& pose = rod_pose_[pt.rod];
      const Vec3 arm = (pt.rod_end_b ? rods_[pt.rod].length() : 0.0) * pose.rotation.col(2);
      point_r_[p] = pose.position + arm;
      point_v_[p] = pose.velocityAt(arm);
      point_axis_[p] = (pt.rod_end_b ? 1.0 : -1.0) * pose.rotation.col(2);
    } else if (pt.kind == PointKind::Body) {
      if (!ownsBody(pt.body)) continue;
      const model::Pose& pose = body_pose_[pt.body];
      const Vec3 arm = pose.rotation * pt.position;
      point_r_[p] = pose.position + arm;
      point_v_[p] = pose.velocityAt(arm);
    } else if (pt.kind == PointKind::Coupled) {
      poses_[pt.platform].pointKinematics(pt.position, point_r_[p], point_v_[p], point_a_[p]);
    } else if (pt.kind == PointKind::Free && point_offset_[p] >= 0) {
      const int o = point_offset_[p];
      point_r_[p] = x.segment<3>(o);
      point_v_[p] = x.segment<3>(o + 3);
    }
  }
  exchange_->kinematics(*this);
  if (!joint_points_.empty()) jointAxes(x);
  // 2. Lines: internal-node accelerations and end loads.
  for (int k : my_lines_) {
    model::Line& line = lines_[k];
    line.setClock(t, !static_);  // the static solve is in still water
    if (k < static_cast<int>(winch_rate_.size()) && winch_rate_[k] != 0.0)  // a winch; the static solve at the start
      line.setUnstretchedLength(winch_length_[k] + winch_rate_[k] * (static_ ? 0.0 : t));
    const int o = line_offset_[k];
    const int half = line.nodeStateSize() / 2;
    const int a = line_end_a_[k], b = line_end_b_[k];
    if (line.type().EI > 0.0) {
      // Ends on rod ends are clamped along the rod's axis, leaving it outwards (end A) or
      // arriving into it (end B), unless the line asks for pinned ends; ends at a joint
      // likewise, along its axis by the side they are on (jointAxes).
      const bool held = !rod_ends_pinned_[reported_of_[k]];
      Vec3 dir_a, dir_b;
      auto clamped = [&](int p, int side, bool end_b, Vec3& dir) {
        if (!held) return false;
        const double sign = end_b ? -1.0 : 1.0;  // end B's clamp is the direction arriving
        if (points_[p].kind == PointKind::Rod) dir = sign * point_axis_[p];
        else if (points_[p].joint && side != 0 && point_axis_[p].squaredNorm() > 0.0) dir = sign * side * point_axis_[p];
        else return false;
        return true;
      };
      const bool ca = clamped(a, joint_side_a_[k], false, dir_a), cb = clamped(b, joint_side_b_[k], true, dir_b);
      line.setClamps(ca ? &dir_a : nullptr, cb ? &dir_b : nullptr);
    }
    // A viscoelastic line's states follow its nodes' (the static solve: the line at rest on
    // its static curve, its states held).
    const int visco = line.viscoStates();
    if (visco > 0) {
      if (static_) dxdt.segment(o + 2 * half, visco).setZero();
      line.setViscoState(x.data() + o + 2 * half, static_ ? nullptr : dxdt.data() + o + 2 * half);
    }
    // VIV's phases and memory after them (the static solve: no lift, the phases held).
    if (const int viv = line.vivStates(); viv > 0) {
      const int vo = o + 2 * half + visco;
      if (static_) dxdt.segment(vo, viv).setZero();
      line.setVivState(x.data() + vo, static_ ? nullptr : dxdt.data() + vo);
    }
    line.evaluate(point_r_[a], point_v_[a], point_r_[b], point_v_[b], x.data() + o,
                  x.data() + o + half, dxdt.data() + o + half);
    dxdt.segment(o, half) = x.segment(o + half, half);
  }
  exchange_->endLoads(*this);
  // 3. Forces bottom-up onto free points, summed in line order (fixed, partition-independent).
  for (int p : free_points_) {
    Vec3 f;
    Mat3 m;
    pointLoad(p, f, m);
    const Vec3 acc = m.ldlt().solve(f);
    point_a_[p] = acc;
    const int o = point_offset_[p];
    dxdt.segment<3>(o) = point_v_[p];
    dxdt.segment<3>(o + 3) = acc;
  }
  // 4. Rods: own loads and their lines', lumped to end A (paper eq. 4). A free rod solves its
  // 6x6 system; a rod pinned to a platform or a fixed place its rotational rows, given end A's
  // acceleration. Rods on a body wait for the body.
  for (int r : my_rods_) {
    const model::Rod& rod = rods_[r];
    rodLoads(r);
    model::Pose& pose = rod_pose_[r];
    const int o = rod_offset_[r];
    if (rod.kind == model::RodKind::Free) {
      const core::Vec6 acc = rod_mass_[r].partialPivLu().solve(rod_rhs_[r]);
      dxdt.segment<3>(o) = pose.velocity;
      quaternionRate(x.data() + o + 3, pose.omega, dxdt.data() + o + 3);
      dxdt.segment<6>(o + 7) = acc;
      pose.accel = acc.head<3>();
      pose.alpha = acc.tail<3>();
    } else if (rod.kind == model::RodKind::Pinned && rod.body < 0) {
      pinnedRodAcceleration(r, x, dxdt);
    }
  }
  // 5. Bodies: their own loads plus, through every point fixed to them, the point's own loads
  // and its lines' end loads, lumped to the reference point (paper eqs. 3-8); rods fixed to
  // the body likewise; a rod pinned to it as the point mass its pin feels (the rod's own
  // rotational equations eliminated). One 6x6 LU solve.
  for (int b : my_bodies_) {
    const model::Body& body = bodies_[b];
    model::Pose& pose = body_pose_[b];
    const Vec3 u = waterVelocity(pose.position, body_probes_[b]);
    core::Vec6 f;
    core::Mat6 m;
    Vec3 wave_a = Vec3::Zero();
    if (!static_ && env_->waves.active() && body.volume > 0.0 && !body.excitation.given()) {
      Vec3 wave_u;
      env_->waves.kinematics(pose.position + pose.rotation * body.cb, t, wave_u, wave_a, buoyancy_probes_[b]);
    }
    // The waves' pressure on the water plane: the elevation over each patch where it is now.
    const bool pressed = !static_ && env_->waves.active() && !waterplane_[b].empty();
    if (pressed)
      for (std::size_t i = 0; i < waterplane_[b].size(); ++i) {
        const auto& patch = waterplane_[b][i];
        const Vec3 at = pose.position + pose.rotation * Vec3(patch.x, patch.y, 0.0);
        waterplane_eta_[b][i] = env_->waves.elevation(at, t, waterplane_probes_[b][i]);
      }
    const double inertial = inertialScale(b);
    body.ownLoads(static_ ? 0.0 : t, pose.position, pose.rotation, pose.velocity, pose.omega, u, *env_, f, m, wave_a,
                  inertial, pressed ? &waterplane_eta_[b] : nullptr);
    if (!static_ && body.excitation.given() && env_->waves.active())
      f += model::WaveExcitation::load(excitation_[b], env_->waves, pose.position.x(), pose.position.y(), t);
    if (!body.rotors.empty() && env_->wind.active()) {
      // The rotor's thrust at the hub along the wind; the static solve balances the mean.
      const model::Rotor& rotor = body.rotors[0];
      const Vec3 n = env_->wind.direction(), arm = pose.rotation * rotor.hub;
      const double wind = static_ ? wind_[b].mean() : wind_[b].speed(t);
      const double relative = rotor.relative && !static_ ? wind - n.dot(pose.velocityAt(arm)) : wind;
      const double thrust = rotor.thrust(relative);
      f += core::wrench(thrust * n, arm);
      rotor_state_[b] = {wind, thrust};
    }
    for (int p : body_points_[b]) pointLoadOnRigid(p, pose, f, m, inertial);
    for (int r : body_rods_[b]) {
      if (rods_[r].kind == model::RodKind::Body) {
        f += rod_rhs_[r];
        m += rod_mass_[r];
        continue;
      }
      // Pinned: with M = [Mtt Mtr; Mrt Mrr] and right-hand side (F, tau) about the pin, the
      // rod's rotational rows give alpha = Mrr^-1 (tau - Mrt a_pin), and the pin passes the
      // force F - Mtr Mrr^-1 tau - (Mtt - Mtr Mrr^-1 Mrt) a_pin to the body.
      const core::Mat6& M = rod_mass_[r];
      const auto lu = M.bottomRightCorner<3, 3>().partialPivLu();
      const Mat3 X = lu.solve(M.bottomLeftCorner<3, 3>());
      const Vec3 y = lu.solve(rod_rhs_[r].tail<3>());
      const Mat3 meff = M.topLeftCorner<3, 3>() - M.topRightCorner<3, 3>() * X;
      const Vec3 arm = rod_pose_[r].position - pose.position;
      const Vec3 fpin = rod_rhs_[r].head<3>() - M.topRightCorner<3, 3>() * y -
                        inertial * (meff * pose.omega.cross(pose.omega.cross(arm)));
      f += core::wrench(fpin, arm);
      m += core::pointMassAbout(meff, arm);
    }
    if (static_ && relax_dt_ > 0.0) {
      if (!(relax_scale_[b] > 0.0)) relax_scale_[b] = relaxedMassScale(b, m);
      m *= relax_scale_[b];
    }
    core::Vec6 acc;
    if (body.pin_platform < 0) {
      // A body whose mass lies on one line through its centre of mass (point masses on it, no
      // inertia of its own) has none for turning about that line: its mass matrix is singular,
      // and LU turns the round-off in the moment about it into a growing spin (MoorDyn's
      // orbitalBody: NaN at 7 s). A rank-revealing solve leaves that turning as it is, as no
      // moment can act about a line that carries all of the body's mass. The rank is a property
      // of the body (its points, rods and inertia), found at its first evaluation.
      if (body_rank_deficient_[b] < 0) {
        Eigen::ColPivHouseholderQR<core::Mat6> qr(m);
        qr.setThreshold(1e-9);
        body_rank_deficient_[b] = qr.rank() < 6;
      }
      acc = body_rank_deficient_[b] ? core::Vec6(Eigen::ColPivHouseholderQR<core::Mat6>(m).solve(f))
                                    : core::Vec6(m.partialPivLu().solve(f));
    } else {
      // Pinned: the reference point's acceleration is its platform's there, so the rotational
      // rows alone are equations, alpha = Mrr^-1 (tau - Mrt a_pin), and the pin puts the rest
      // of the force on the body: F_pin = Mtt a_pin + Mtr alpha - F.
      const Vec3 a_pin = pin_accel_[b];
      const Vec3 alpha = m.bottomRightCorner<3, 3>().partialPivLu().solve(f.tail<3>() - m.bottomLeftCorner<3, 3>() * a_pin);
      acc << a_pin, alpha;
      pin_force_[b] = m.topLeftCorner<3, 3>() * a_pin + m.topRightCorner<3, 3>() * alpha - f.head<3>();
    }
    const int o = body_offset_[b];
    dxdt.segment<3>(o) = pose.velocity;
    quaternionRate(x.data() + o + 3, pose.omega, dxdt.data() + o + 3);
    dxdt.segment<6>(o + 7) = acc;
    pose.accel = acc.head<3>();
    pose.alpha = acc.tail<3>();
    for (int p : body_points_[b]) {
      const Vec3 arm = point_r_[p] - pose.position;
      point_a_[p] = pose.accelerationAt(arm);
    }
    for (int r : body_rods_[b]) {
      rodKinematics(r, x);  // end A's acceleration, now that the body's is known
      if (rods_[r].kind == model::RodKind::Pinned) pinnedRodAcceleration(r, x, dxdt);
    }
  }
  // 6. Accelerations of the rod ends (for the lines' end forces).
  for (int r : my_rods_) {
    const model::Pose& pose = rod_pose_[r];
    for (int p : rod_points_[r]) {
      if (p < 0) continue;
      const Vec3 arm = point_r_[p] - pose.position;
      point_a_[p] = pose.accelerationAt(arm);
    }
  }
  exchange_->accelerations(*this);
  // The rods' reported loads include their lines' end forces, which need the ends' accelerations.
  for (int r : my_rods_)
    for (int p : rod_points_[r])
      if (p >= 0) {
        rod_load_[r] += core::wrench(pointForce(p), point_r_[p] - rod_pose_[r].position);
        rod_load_[r].tail<3>() += pointMoment(p);
      }
}

void System::pinnedRodAcceleration(int r, const VecX& x, VecX& dxdt) {
  // The rotational rows of the rod's equations about its pin, end A, whose acceleration the
  // parent sets: Mrr alpha = tau - Mrt a_A.
  model::Pose& pose = rod_pose_[r];
  const core::Mat6& M = rod_mass_[r];
  const Vec3 tau = rod_rhs_[r].tail<3>() - M.bottomLeftCorner<3, 3>() * pose.accel;
  pose.alpha = M.bottomRightCorner<3, 3>().partialPivLu().solve(tau);
  const int o = rod_offset_[r];
  quaternionRate(x.data() + o, pose.omega, dxdt.data() + o);
  dxdt.segment<3>(o + 4) = pose.alpha;
}

void System::pointLoad(int p, Vec3& f, Mat3& m) const {
  // The point's own weight, buoyancy and drag, plus its lines' end loads in line order (a
  // fixed order: the sum does not depend on how the farm is partitioned); its own mass plus
  // the end nodes' masses.
  const model::Point& pt = points_[p];
  const Vec3 u = waterVelocity(point_r_[p], point_probes_[p]);
  f = pt.ownForce(point_v_[p], u, *env_);
  m = Mat3::Identity() * pt.ownMass(*env_);
  for (const Attachment& at : point_lines_[p]) {
    const model::EndLoad& e = at.end_b ? lines_[at.line].endB() : lines_[at.line].endA();
    f += e.force;
    m.diagonal().array() += e.mass_iso;
    m += e.mass_axial * e.tangent * e.tangent.transpose();
  }
}

core::Vec6 System::platformMooringLoad(int k, double t) const {
  const Vec3 ref = platforms_[k].pose(t).position;
  core::Vec6 f = core::Vec6::Zero();
  for (int p = 0; p < static_cast<int>(points_.size()); ++p)
    if (points_[p].kind == PointKind::Coupled && points_[p].platform == k)
      f += core::wrench(pointForce(p), point_r_[p] - ref);
  for (int r = 0; r < static_cast<int>(rods_.size()); ++r) {
    if (rods_[r].platform != k) continue;
    const Vec3 arm = rod_pose_[r].position - ref;
    if (rods_[r].kind == model::RodKind::Coupled) {
      f.head<3>() += rod_load_[r].head<3>();
      f.tail<3>() += rod_load_[r].tail<3>() + arm.cross(rod_load_[r].head<3>());
    } else if (rods_[r].kind == model::RodKind::Pinned && ownsRod(r)) {
      // A pinned rod pushes on its pin with what its loads do not spend on its own motion:
      // F - Mtt a_A - Mtr alpha (and no moment).
      const core::Mat6& M = rod_mass_[r];
      const model::Pose& pose = rod_pose_[r];
      f += core::wrench(rod_rhs_[r].head<3>() - M.topLeftCorner<3, 3>() * pose.accel - M.topRightCorner<3, 3>() * pose.alpha,
                        arm);
    }
  }
  // A body pinned to it pushes back on its pin (on the rank that integrates the body).
  for (int b : my_bodies_)
    if (bodies_[b].pin_platform == k) f += core::wrench(-pin_force_[b], body_pose_[b].position - ref);
  return f;
}

core::Vec6 System::bodyMooringLoad(int b) const {
  core::Vec6 f = core::Vec6::Zero();
  for (int p : body_points_[b])
    f += core::wrench(pointForce(p), point_r_[p] - body_pose_[b].position);
  return f;
}
Vec3 System::endForce(int line, bool end_b) const {
  const model::Line& l = lines_[line];
  const int p = end_b ? line_end_b_[line] : line_end_a_[line];
  return (end_b ? l.endB() : l.endA()).forceOnAttachment(point_a_[p]);
}

double System::endTension(int line, bool end_b) const { return endForce(line, end_b).norm(); }

Vec3 System::pointForce(int p) const {
  Vec3 f = Vec3::Zero();
  for (const Attachment& at : point_lines_[p]) f += endForce(at.line, at.end_b);
  return f;
}

}  // namespace moorfarm::system
