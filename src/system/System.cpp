// System: the object graph and the state layout (construction, initial state, the
// pseudo-time helpers of the static solve). Its other jobs have their own files:
// SystemLoads.cpp (the right-hand side), SystemFailures.cpp (failures, breaks, line splits),
// SystemModes.cpp (the stable-step guard's modes, the monitor, energies).
#include "system/System.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "model/Catenary.hpp"
#include "system/Quaternion.hpp"

namespace moorfarm::system {

using model::PointKind;

// A body's and a rod's wave sites are sampled again after a tenth of the cache distance: the wave force on
// a floating platform is its whole excitation, so its error goes straight into the motion and
// every line's tension (OC4 floating in JONSWAP Hs 6 m, 60 s: 1.8e-3 of the fairlead tension's
// standard deviation with the full distance, 3.1e-4 with a fifth, 1.5e-4 with a tenth, at 7 %
// more time; tests/bench/bench_waves.sh); two sites per body cost little even so.
constexpr double kBodyReach = 0.1;

System::System(const FarmSpec& spec, const Ownership& own, Exchange* exchange)
    : rank_(own.rank),
      line_rank_(own.line_rank),
      point_rank_(own.point_rank),
      body_rank_(own.body_rank),
      rod_rank_(own.rod_rank),
      exchange_(exchange ? exchange : &serial_),
      env_(std::make_unique<env::Environment>(spec.environment)),
      points_(spec.points),
      platforms_(spec.platforms),
      bodies_(spec.bodies),
      failures_(spec.failures),
      failed_(spec.failures.size(), false),
      pending_failures_(static_cast<int>(spec.failures.size())),
      breaking_(spec.breaking) {
  const int np = static_cast<int>(points_.size());
  point_lines_.resize(np);
  lines_.reserve(spec.lines.size());
  run_duration_ = spec.solver.duration;  // a winch's shortest length is at its end
  for (const LineSpec& ls : spec.lines) {
    const int k = static_cast<int>(lines_.size());
    lines_.emplace_back(ls.name, spec.line_types.at(ls.type), ls.length, ls.segments, *env_);
    winch_rate_.push_back(ls.length_rate), winch_length_.push_back(ls.length);
    lines_.back().setRopeHistory(ls.rope_tmax0, ls.rope_tmean0);
    line_end_a_.push_back(ls.end_a);
    line_end_b_.push_back(ls.end_b);
    point_lines_.at(ls.end_a).push_back({k, false});
    point_lines_.at(ls.end_b).push_back({k, true});
    total_nodes_ += ls.segments + 1;
    reported_names_.push_back(ls.name);
    pieces_.push_back({k});
    reported_of_.push_back(k);
    rod_ends_pinned_.push_back(ls.rod_ends_pinned);
    joint_side_a_.push_back(static_cast<signed char>(ls.joint_side_a));
    joint_side_b_.push_back(static_cast<signed char>(ls.joint_side_b));
    break_points_.push_back(ls.break_points);
    if (breaking_.enabled && spec.line_types.at(ls.type).breaking_strength > 0.0 &&
        ls.break_points.size() == 2) {
      breakable_.push_back(k);
      ++pending_failures_;
    }
  }
  // State layout, of the objects this rank owns: every line's internal nodes (positions, then
  // velocities), then bodies, rods and free points. Objects of other ranks get offset -1.
  for (int k = 0; k < static_cast<int>(lines_.size()); ++k) {
    line_offset_.push_back(ownsLine(k) ? state_size_ : -1);
    if (ownsLine(k)) state_size_ += lines_[k].stateSize();
    has_memory_ = has_memory_ || lines_[k].hasMemory();
  }
  body_points_.resize(bodies_.size());
  body_pose_.resize(bodies_.size());
  pin_accel_.assign(bodies_.size(), Vec3::Zero());
  pin_force_.assign(bodies_.size(), Vec3::Zero());
  body_rank_deficient_.assign(bodies_.size(), -1);
  body_probes_.resize(bodies_.size());
  buoyancy_probes_.resize(bodies_.size());
  for (auto* probes : {&body_probes_, &buoyancy_probes_})
    for (env::WaveProbe& p : *probes) p.reach = kBodyReach * env_->waves.cacheDistance();
  waterplane_.resize(bodies_.size());
  waterplane_probes_.resize(bodies_.size());
  waterplane_eta_.resize(bodies_.size());
  excitation_.resize(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (bodies_[b].excitation.given()) {
      // The table replaces the long-wave excitation, the water plane's pressure with it.
      excitation_[b] = bodies_[b].excitation.sample(env_->waves);
      continue;
    }
    if (bodies_[b].floating() || !bodies_[b].waterplane.empty()) waterplane_[b] = bodies_[b].waterplanePatches(*env_);
    waterplane_probes_[b].resize(waterplane_[b].size());
    for (env::WaveProbe& p : waterplane_probes_[b]) p.reach = kBodyReach * env_->waves.cacheDistance();
    waterplane_eta_[b].assign(waterplane_[b].size(), 0.0);
  }
  // Each rotor's wind: its own series, drawn from the wind's seed and the rotor's index among
  // the farm's rotors (bodies in farm order), so a rank builds the same series for a body as
  // any other would; the series holds the whole run unless the farm sets its period.
  wind_.resize(bodies_.size());
  rotor_state_.assign(bodies_.size(), {0.0, 0.0});
  int rotor_index = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (bodies_[b].rotors.empty() || !env_->wind.active()) continue;
    const env::WindSpec& w = env_->wind;
    const double hub_z = (bodies_[b].position + rotationRPY(bodies_[b].orientation.x(), bodies_[b].orientation.y(),
                                                            bodies_[b].orientation.z()) *
                                                    bodies_[b].rotors[0].hub).z();
    const double scale = w.length_scale > 0.0 ? w.length_scale : env::iecLengthScale(hub_z);
    const double period = w.period > 0.0 ? w.period : std::max(600.0, std::ceil(spec.solver.duration));
    wind_[b] = env::WindSeries(w, rotor_index++, scale, period);
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const bool mine = ownsBody(static_cast<int>(b));
    body_offset_.push_back(mine ? state_size_ : -1);
    if (mine) state_size_ += model::Body::kStateSize;
    body_pose_[b].position = bodies_[b].position;
    body_pose_[b].rotation = rotationRPY(bodies_[b].orientation.x(), bodies_[b].orientation.y(),
                                         bodies_[b].orientation.z());
  }
  std::vector<bool> platform_used(platforms_.size(), false);
  for (const model::Body& body : bodies_)
    if (body.pin_platform >= 0) platform_used.at(body.pin_platform) = true;
  rods_ = spec.rods;
  const int nr = static_cast<int>(rods_.size());
  rod_points_.assign(nr, {-1, -1});
  body_rods_.resize(bodies_.size());
  rod_load_.assign(nr, core::Vec6::Zero());
  rod_rhs_.assign(nr, core::Vec6::Zero());
  rod_mass_.assign(nr, core::Mat6::Zero());
  rod_probes_.resize(nr);
  for (int r = 0; r < nr; ++r) {
    rod_probes_[r].resize(2 * (rods_[r].segments + 1));  // Rod::loads
    for (env::WaveProbe& p : rod_probes_[r]) p.reach = kBodyReach * env_->waves.cacheDistance();
  }
  for (int r = 0; r < nr; ++r) {
    const model::Rod& rod = rods_[r];
    if (rodStateSize(rod) > 0 && !(rod.mass() > 0.0))
      throw InputError("rod " + rod.name + ": a free or pinned rod needs a mass (its type's mass_per_length is 0, "
                       "which only a rod fixed to a body or platform may have)");
    const int size = ownsRod(r) ? rodStateSize(rod) : 0;
    rod_offset_.push_back(size > 0 ? state_size_ : -1);
    state_size_ += size;
    // The rod's own frame: its axis (A to B) is the frame's z axis.
    rod_frame_.push_back(
        Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), rod.end_b - rod.end_a).toRotationMatrix());
    if (rod.body >= 0) body_rods_.at(rod.body).push_back(r);
    if (rod.platform >= 0) platform_used.at(rod.platform) = true;
  }
  for (int p = 0; p < np; ++p) {
    if (points_[p].kind == PointKind::Body) body_points_.at(points_[p].body).push_back(p);
    if (points_[p].kind != PointKind::Rod) continue;
    const model::Rod& rod = rods_.at(points_[p].rod);
    rod_points_[points_[p].rod][points_[p].rod_end_b ? 1 : 0] = p;
    // The ends of a rod fixed to a body are points of the body: the body takes their loads.
    if (rod.kind == model::RodKind::Body) body_points_.at(rod.body).push_back(p);
  }
  // A body may take its whole mass, or its inertia, from the rods and points fixed to it
  // (mass 0, inertia 0): then it needs some, or its mass matrix is singular.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const model::Body& body = bodies_[b];
    if (body.mass > 0.0 && (body.inertia.array() > 0.0).all()) continue;
    if (!(bodyMass(static_cast<int>(b)) > body.mass))
      throw InputError("body " + body.name + ": its mass and inertia are " + (body.mass > 0.0 ? "partly " : "") +
                       "zero and no rod or point with mass is fixed to it to carry them; give the body's mass and "
                       "its inertia (all three > 0), or fix rods (attachment: body) or points with mass to it");
  }

  for (int k = 0; k < static_cast<int>(lines_.size()); ++k)
    if (ownsLine(k)) my_lines_.push_back(k);
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b)
    if (ownsBody(b)) my_bodies_.push_back(b);
  for (int r = 0; r < nr; ++r)
    if (ownsRod(r)) my_rods_.push_back(r);
  point_offset_.assign(np, -1);
  for (int p = 0; p < np; ++p) {
    if (points_[p].dormant) continue;  // gets its state when a failure creates it
    if (points_[p].kind == PointKind::Free && ownsPoint(p)) {
      point_offset_[p] = state_size_;
      state_size_ += 6;
      free_points_.push_back(p);
      if (points_[p].joint) joint_points_.push_back(p);
    } else if (points_[p].kind == PointKind::Coupled) {
      platform_used.at(points_[p].platform) = true;
    }
  }
  poses_.resize(platforms_.size());
  for (int k = 0; k < static_cast<int>(platforms_.size()); ++k) {
    poses_[k] = platforms_[k].pose(0.0);
    // A fixed platform's pose never changes: evaluate it once, here.
    if (platform_used[k] && platforms_[k].motion.kind != model::Motion::Kind::Fixed)
      moving_platforms_.push_back(k);
  }
  point_r_.resize(np);
  point_probes_.resize(np);
  point_v_.assign(np, Vec3::Zero());
  point_a_.assign(np, Vec3::Zero());
  point_axis_.assign(np, Vec3::Zero());
  for (int p = 0; p < np; ++p)
    point_r_[p] = points_[p].dormant ? Vec3::Constant(std::nan("")) : points_[p].position;
  // Rods at their initial poses: pinned and free rods take their orientation from the ends.
  rod_pose_.resize(nr);
  for (int r = 0; r < nr; ++r) {
    const model::Pose parent = rodParentPose(r);
    model::Pose& pose = rod_pose_[r];
    pose.position = parent.position + parent.rotation * rods_[r].end_a;
    pose.rotation = parent.rotation * rod_frame_[r];
  }
  for (int p = 0; p < np; ++p)
    if (points_[p].kind == PointKind::Rod) point_r_[p] = rodEnd(points_[p].rod, points_[p].rod_end_b);
}

int System::rodStateSize(const model::Rod& r) {
  switch (r.kind) {
    case model::RodKind::Free: return 13;   // end A position, quaternion | velocity, angular velocity
    case model::RodKind::Pinned: return 7;  // quaternion | angular velocity
    default: return 0;
  }
}

model::Pose System::rodParentPose(int r) const {
  const model::Rod& rod = rods_[r];
  if (rod.kind == model::RodKind::Free) return model::Pose{};
  if (rod.platform >= 0) return poses_[rod.platform];
  if (rod.body >= 0) return body_pose_[rod.body];
  return model::Pose{};  // fixed, or pinned at a fixed place
}

VecX System::initialState() const {
  VecX x = VecX::Zero(state_size_);
  std::vector<Vec3> r(points_.size());
  for (int b : my_bodies_) {
    const int o = body_offset_[b];
    const Eigen::Quaterniond q(body_pose_[b].rotation);
    x.segment<3>(o) = bodies_[b].position;
    x[o + 3] = q.w(), x[o + 4] = q.x(), x[o + 5] = q.y(), x[o + 6] = q.z();
  }
  for (int k : my_rods_) {
    const int o = rod_offset_[k];
    if (rods_[k].kind == model::RodKind::Free) {
      x.segment<3>(o) = rod_pose_[k].position;
      storeQuaternion(rod_pose_[k].rotation, x.data() + o + 3);
    } else if (rods_[k].kind == model::RodKind::Pinned) {
      storeQuaternion(rod_pose_[k].rotation, x.data() + o);
    }
  }
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    const model::Point& pt = points_[p];
    if (pt.kind == PointKind::Rod) {
      r[p] = rodEnd(pt.rod, pt.rod_end_b);
    } else if (pt.kind == PointKind::Body) {
      r[p] = body_pose_[pt.body].position + body_pose_[pt.body].rotation * pt.position;
    } else if (pt.kind == PointKind::Coupled) {
      Vec3 v, a;
      platforms_[pt.platform].pose(0.0).pointKinematics(pt.position, r[p], v, a);
    } else {
      r[p] = pt.position;
    }
    if (point_offset_[p] >= 0) x.segment<3>(point_offset_[p]) = r[p];
  }
  const double bed_tol = 1e-2;  // an end within 1 cm of the seabed counts as resting on it
  for (int k : my_lines_) {
    const model::Line& line = lines_[k];
    const Vec3 ra = r[line_end_a_[k]], rb = r[line_end_b_[k]];
    // A buoyant line (negative wet weight) hangs upward: its shape is the mirror image, in z, of
    // a line of weight |w|, so the catenary is solved in the mirrored frame (up = -1), where the
    // reference end is the one the line hangs away from: the lower end for a sinking line, the
    // upper end for a buoyant one. Only a sinking line can rest on the seabed. A line whose wet
    // weight is below a millionth of its weight in air is neutrally buoyant up to the rounding
    // of its input (a deck's 7.85398 kg/m for a 0.1 m line in fresh water): it starts straight,
    // as a weightless line has no side to hang to.
    double w = line.wetWeightPerLength();
    if (std::abs(w) <= 1e-6 * line.type().mass_per_length * env_->gravity) w = 0.0;
    const double up = w < 0.0 ? -1.0 : 1.0;
    const bool a_first = up * ra.z() <= up * rb.z();
    const Vec3 first = a_first ? ra : rb, second = a_first ? rb : ra;
    Vec3 horiz(second.x() - first.x(), second.y() - first.y(), 0.0);
    model::CatenaryProblem cp;
    cp.span_x = horiz.norm();
    cp.span_z = up * (second.z() - first.z());
    cp.length = line.unstretchedLength();
    cp.weight = std::abs(w);
    cp.EA = std::max(line.type().maxAxialStiffness(), 1.0);
    cp.seabed = w > 0.0 && std::abs(first.z() - env_->seabedAt(first.x(), first.y())) < bed_tol;
    model::CatenarySolution sol;
    if (cp.span_x > 1e-6 * cp.length) sol = model::solveCatenary(cp);
    if (sol.converged) horiz /= cp.span_x;
    const int n = line.segments();
    const int o = line_offset_[k];
    for (int i = 1; i < n; ++i) {
      Vec3 pos;
      if (sol.converged) {
        const double s = line.segmentLength() * (a_first ? i : n - i);
        double hx, hz;
        sol.shapeAt(cp, s, hx, hz);
        pos = first + hx * horiz + up * hz * Vec3::UnitZ();
      } else {
        pos = ra + (rb - ra) * (static_cast<double>(i) / n);  // straight between the ends
      }
      x.segment<3>(o + 3 * (i - 1)) = pos;
    }
    if (line.hasMemory()) line.initialMemory(x.data() + o);
  }
  return x;
}

void System::updateMemory(VecX& x, double dt) const {
  if (!has_memory_) return;
  for (int k : my_lines_)
    if (lines_[k].hasMemory()) lines_[k].updateMemory(x.data() + line_offset_[k], dt);
}

void System::semiImplicitStep(VecX& x, const VecX& dxdt, double dt) const {
  auto advance = [&](int o, int half) {
    x.segment(o + half, half) += dt * dxdt.segment(o + half, half);
    x.segment(o, half) += dt * x.segment(o + half, half);
  };
  for (int k : my_lines_) advance(line_offset_[k], lines_[k].nodeStateSize() / 2);
  for (int p : free_points_) advance(point_offset_[p], 3);
  // A rigid object: position (if it has one) and quaternion at o, velocities after them.
  auto advanceRigid = [&](int o, bool translates) {
    const int qo = translates ? o + 3 : o, vo = qo + 4;
    x.segment(vo, translates ? 6 : 3) += dt * dxdt.segment(vo, translates ? 6 : 3);
    if (translates) x.segment<3>(o) += dt * x.segment<3>(vo);
    const Vec3 w = x.segment<3>(translates ? vo + 3 : vo);
    double dq[4];
    quaternionRate(x.data() + qo, w, dq);
    Eigen::Quaterniond q(x[qo] + dt * dq[0], x[qo + 1] + dt * dq[1], x[qo + 2] + dt * dq[2], x[qo + 3] + dt * dq[3]);
    q.normalize();
    x[qo] = q.w(), x[qo + 1] = q.x(), x[qo + 2] = q.y(), x[qo + 3] = q.z();
  };
  for (int b : my_bodies_) advanceRigid(body_offset_[b], true);
  for (int k : my_rods_)
    if (rod_offset_[k] >= 0) advanceRigid(rod_offset_[k], rods_[k].kind == model::RodKind::Free);
}

void System::zeroVelocities(VecX& x) const {
  for (int k : my_lines_) {
    const int half = lines_[k].nodeStateSize() / 2;
    x.segment(line_offset_[k] + half, half).setZero();
  }
  for (int p : free_points_) x.segment<3>(point_offset_[p] + 3).setZero();
  for (int b : my_bodies_) x.segment<6>(body_offset_[b] + 7).setZero();
  for (int k : my_rods_) {
    if (rods_[k].kind == model::RodKind::Free) x.segment<6>(rod_offset_[k] + 7).setZero();
    if (rods_[k].kind == model::RodKind::Pinned) x.segment<3>(rod_offset_[k] + 4).setZero();
  }
}

void System::settleViscoStates(VecX& x) {
  if (visco_settled_) return;
  visco_settled_ = true;
  // Every rank alike (the evaluation below is collective): any viscoelastic line in the farm.
  if (std::none_of(lines_.begin(), lines_.end(), [](const model::Line& l) { return l.viscoStates() > 0; })) return;
  // The lines' strains in these shapes, each segment at its static stiffness.
  const bool was_static = static_;
  static_ = true;
  VecX d(x.size());
  rhs(time_, x, d);
  static_ = was_static;
  for (int k : my_lines_)
    if (lines_[k].viscoStates() > 0) lines_[k].settleVisco(x.data() + line_offset_[k] + lines_[k].nodeStateSize());
}

double System::kineticEnergy(const VecX& x) {
  // One value per object, keyed by kind and index, summed in that order on every partition.
  std::vector<long long> keys;
  std::vector<double> values;
  const long long kind = 1LL << 40;
  for (int k : my_lines_) {
    const model::Line& line = lines_[k];
    const int half = line.nodeStateSize() / 2;
    const double m = line.type().mass_per_length * line.segmentLength();
    keys.push_back(k);
    values.push_back(0.5 * m * x.segment(line_offset_[k] + half, half).squaredNorm());
  }
  for (int p : free_points_) {
    keys.push_back(kind + p);
    values.push_back(0.5 * points_[p].ownMass(*env_) * x.segment<3>(point_offset_[p] + 3).squaredNorm());
  }
  for (int b : my_bodies_) {
    const int o = body_offset_[b];
    const Vec3 w = x.segment<3>(o + 10);
    keys.push_back(2 * kind + b);
    values.push_back(0.5 * bodyMass(b) * x.segment<3>(o + 7).squaredNorm() +
                     0.5 * (bodies_[b].inertia.array() * w.array().square()).sum());  // principal axes, approx.
  }
  for (int k : my_rods_) {
    // End A's velocity and the turning of a rod about it (an estimate: kinetic damping in the
    // static solve only needs to see the energy rise and fall).
    const model::Rod& rod = rods_[k];
    const int o = rod_offset_[k];
    const double ml2 = rod.mass() * rod.length() * rod.length() / 3.0;
    double e = 0.0;
    if (rod.kind == model::RodKind::Free)
      e = 0.5 * rod.mass() * x.segment<3>(o + 7).squaredNorm() + 0.5 * ml2 * x.segment<3>(o + 10).squaredNorm();
    if (rod.kind == model::RodKind::Pinned) e = 0.5 * ml2 * x.segment<3>(o + 4).squaredNorm();
    keys.push_back(3 * kind + k);
    values.push_back(e);
  }
  return exchange_->orderedSum(keys, values);
}

double System::maxAcceleration(const VecX& dxdt) {
  int where = -1;
  const double m = maxAccelerationHere(dxdt, &where);
  return exchange_->maxOf(std::isfinite(m) ? m : INFINITY);  // max over ranks is exact
}

double System::maxAccelerationHere(const VecX& dxdt, int* index) const {
  double m = 0.0;
  *index = -1;
  auto scan = [&](int o, int nodes) {
    for (int i = 0; i < nodes; ++i) {
      const double a = dxdt.segment<3>(o + 3 * i).norm();
      if (a > m || !std::isfinite(a)) {  // a NaN must not hide behind max()
        m = a;
        *index = o + 3 * i;
      }
    }
  };
  for (int k : my_lines_) {
    const int half = lines_[k].nodeStateSize() / 2;
    scan(line_offset_[k] + half, half / 3);
  }
  for (int p : free_points_) scan(point_offset_[p] + 3, 1);
  for (int b : my_bodies_) scan(body_offset_[b] + 7, 2);  // linear [m/s^2] and angular [rad/s^2]
  for (int k : my_rods_) {
    if (rods_[k].kind == model::RodKind::Free) scan(rod_offset_[k] + 7, 2);
    if (rods_[k].kind == model::RodKind::Pinned) scan(rod_offset_[k] + 4, 1);
  }
  return m;
}

}  // namespace moorfarm::system
