// System: what the stable-step guard and the monitor read (the scene's modes, the relaxed
// masses of the static solve, energies, divergence and the names of state entries).
#include "system/System.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::system {

using model::PointKind;

bool System::unforced() const {
  if (env_->waves.active() || env_->hasCurrent() || !moving_platforms_.empty() || !bodies_.empty()) return false;
  for (const model::Rod& r : rods_)
    if (rodStateSize(r) > 0 || r.kind != model::RodKind::Fixed) return false;
  // A viscoelastic line's elastic energy lies in its two branches, which Line::energy() does
  // not split (a Syrope rope's static branch is on a curve its memory changes): no potential to
  // hold the run to.
  for (const model::Line& l : lines_)
    if (l.type().viscoelastic()) return false;
  // A winch works on its line (and takes mass away with its length).
  for (const double rate : winch_rate_)
    if (rate != 0.0) return false;
  return true;
}

double System::mechanicalEnergy(double* scale, double* kinetic) {
  std::vector<long long> keys;
  std::vector<double> values, scales, kinetics;
  bool surfaced = false;
  for (int k : my_lines_) {
    const model::Line& l = lines_[k];
    // A node partly wet has a buoyancy that is no potential of its height alone; a fixed end
    // does no work whatever it carries.
    for (int i = 0; i <= l.segments(); ++i) {
      const int end = i == 0 ? line_end_a_[k] : i == l.segments() ? line_end_b_[k] : -1;
      const double w = l.wetFraction(i);
      if (w > 0.0 && w < 1.0 && !(end >= 0 && points_[end].kind == PointKind::Fixed)) surfaced = true;
    }
    keys.push_back(k);
    values.push_back(l.energy());
    kinetics.push_back(l.kineticEnergy());
    double elastic = 0.0;
    for (int i = 0; i < l.segments(); ++i)
      elastic += 0.5 * std::max(0.0, l.segmentTension(i)) * std::max(0.0, l.segmentTension(i)) * l.segmentLength() /
                 std::max(l.type().maxAxialStiffness(), 1e-300);
    scales.push_back(elastic + std::abs(l.wetWeightPerLength()) * l.unstretchedLength() * 1e-3);
  }
  const long long base = static_cast<long long>(lines_.size());
  for (int p : free_points_) {
    if (point_offset_[p] < 0) continue;
    const model::Point& pt = points_[p];
    const double m = pt.ownMass(*env_), w = (pt.mass - env_->water_density * pt.volume) * env_->gravity;
    keys.push_back(base + p);
    const double kinetic_p = 0.5 * m * point_v_[p].squaredNorm();
    values.push_back(kinetic_p + w * point_r_[p].z());
    kinetics.push_back(kinetic_p);
    scales.push_back(std::abs(w) * 1e-3);
  }
  flags_.assign(1, static_cast<char>(surfaced));
  exchange_->anyOf(flags_);
  const double e = exchange_->orderedSum(keys, values);
  *scale = exchange_->orderedSum(keys, scales);
  *kinetic = exchange_->orderedSum(keys, kinetics);
  return flags_[0] ? std::nan("") : e;
}

void System::monitorSignals(const VecX& x, MonitorSignals& out) const {
  const std::size_t n = lines_.size() + points_.size();
  out.high.assign(n, 0.0);
  out.scale.assign(n, -1.0);
  out.floor.assign(n, 0.0);
  out.pace.assign(n, -1.0);
  out.held.assign(n, 0.0);
  out.harmless.assign(n, 0.0);
  // Velocities below 1e-6 m/s (rms over the nodes) are round-off, not motion.
  constexpr double kRoundOff = 1e-6 * 1e-6;
  for (int k : my_lines_) {
    const int m = lines_[k].internalNodes();
    if (m < 1) continue;
    const double* v = x.data() + line_offset_[k] + 3 * m;  // velocities follow positions
    double h = 0.0, e = 0.0;
    for (int i = 0; i < 3 * m; ++i) e += v[i] * v[i];
    out.floor[k] = m * kRoundOff;
    if (m < 3) {
      out.high[k] = e;
      out.scale[k] = 0.0;
      continue;
    }
    // The node's tangent from its neighbours' positions; "on the seabed" within a diameter.
    // Along the line the zig-zag is held only where a segment next to the node is taut: a
    // slack segment (shorter than its unstretched length) has no stiffness and no damping
    // against it (tension-only), so a slack rope's nodes move along it as drag and their
    // neighbours take them. The paper's demonstration's C1a, slack and kinked after its
    // failure, was stopped at 488 s at its step and at half of it for such a zig-zag.
    const double* r = x.data() + line_offset_[k];
    const double diameter = lines_[k].type().diameter;
    const double l0 = lines_[k].segmentLength();
    auto taut = [&](int a, int b) {
      const Vec3 s(r[3 * b] - r[3 * a], r[3 * b + 1] - r[3 * a + 1], r[3 * b + 2] - r[3 * a + 2]);
      return s.squaredNorm() > l0 * l0;
    };
    double held = 0.0;
    for (int i = 1; i + 1 < m; ++i) {
      const Vec3 d(v[3 * (i + 1)] - 2.0 * v[3 * i] + v[3 * (i - 1)],
                   v[3 * (i + 1) + 1] - 2.0 * v[3 * i + 1] + v[3 * (i - 1) + 1],
                   v[3 * (i + 1) + 2] - 2.0 * v[3 * i + 2] + v[3 * (i - 1) + 2]);
      const double d2 = d.squaredNorm();
      h += d2;
      if (r[3 * i + 2] < env_->seabedAt(r[3 * i], r[3 * i + 1]) + diameter) {
        held += d2;
      } else if (taut(i - 1, i) || taut(i, i + 1)) {
        const Vec3 t(r[3 * (i + 1)] - r[3 * (i - 1)], r[3 * (i + 1) + 1] - r[3 * (i - 1) + 1],
                     r[3 * (i + 1) + 2] - r[3 * (i - 1) + 2]);
        const double t2 = t.squaredNorm(), along = t.dot(d);
        held += t2 > 0.0 ? along * along / t2 : d2;
      }
    }
    out.high[k] = h;
    out.held[k] = held;
    // A pure zig-zag of velocity amplitude u at every internal node has a content of
    // 16 (m - 2) u^2.
    const double u = lines_[k].harmlessZigzagSpeed();
    out.harmless[k] = 16.0 * (m - 2) * u * u;
    out.scale[k] = 16.0 * (m - 2.0) / m * e + out.floor[k];
    out.pace[k] = std::sqrt(lines_[k].accelerationZigzag() / std::max(h, out.floor[k]));
  }
  const std::size_t nl = lines_.size();
  for (int p : free_points_) {
    if (point_offset_[p] < 0) continue;
    const double v2 = x.segment<3>(point_offset_[p] + 3).squaredNorm();
    out.high[nl + p] = v2;
    out.scale[nl + p] = 0.0;
    out.floor[nl + p] = kRoundOff;
    // The pace |a| / |v| is read from 0.1 mm/s up: a point barely moving after the static solve
    // (1e-6 to 1e-4 m/s as the waves' ramp brings its motion in) has accelerations that are no
    // pace of that motion over so small a velocity. The demonstration's connection X, starting
    // in wave seed 2 with its platforms' excitation table, was stopped at 0.68 s for it (its
    // motion the same at half the step); an instability still shows its pace once it has grown
    // past 0.1 mm/s (the quick stability matrix misses none with this floor).
    constexpr double kPaceFrom = 1e-4 * 1e-4;
    out.pace[nl + p] = point_a_[p].norm() / std::sqrt(std::max(v2, kPaceFrom));
  }
}

std::string System::monitoredName(int k) const {
  const int nl = static_cast<int>(lines_.size());
  return k < nl ? "line " + lines_[k].name() : "point " + points_[k - nl].name;
}

bool System::diverged(const VecX& x, double limit, bool unstable_here) {
  // One reduction for two flags: divergence, and a line touching the seabed that the guard
  // did not count on (the state is the one the last evaluation described, at the step start).
  char touched = 0;
  for (int k : my_lines_)
    if (lines_[k].touchedSeabed() && !(k < static_cast<int>(seabed_in_guard_.size()) && seabed_in_guard_[k])) touched = 1;
  flags_.assign(3, 0);
  flags_[0] = static_cast<char>(!(x.squaredNorm() < limit * limit));
  flags_[1] = touched;
  flags_[2] = static_cast<char>(unstable_here);
  exchange_->anyOf(flags_);
  contact_outside_guard_ = flags_[1] != 0;
  unstable_somewhere_ = flags_[2] != 0;
  return flags_[0] != 0;
}

std::string System::describeStateIndex(int i, int* node) const {
  for (int k = 0; k < static_cast<int>(lines_.size()); ++k) {
    const int o = line_offset_[k], size = lines_[k].stateSize(), nodes = lines_[k].nodeStateSize();
    if (i >= o && i < o + size) {
      // Internal nodes are numbered from 1; a viscoelastic segment's state after them: 0.
      *node = i - o < nodes ? 1 + ((i - o) % (nodes / 2)) / 3 : 0;
      return "line " + lines_[k].name();
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (i >= body_offset_[b] && i < body_offset_[b] + model::Body::kStateSize) {
      *node = 0;
      return "body " + bodies_[b].name;
    }
  }
  for (std::size_t k = 0; k < rods_.size(); ++k) {
    if (rod_offset_[k] >= 0 && i >= rod_offset_[k] && i < rod_offset_[k] + rodStateSize(rods_[k])) {
      *node = 0;
      return "rod " + rods_[k].name;
    }
  }
  for (int p : free_points_) {
    if (i >= point_offset_[p] && i < point_offset_[p] + 6) {
      *node = 0;
      return "point " + points_[p].name;
    }
  }
  *node = -1;
  return "state";
}

System::LineSprings System::addEndSpring(LineSprings sp, const model::Line& line) {
  sp.k += line.type().maxAxialStiffness() / line.segmentLength();
  sp.c += line.segmentDamping();
  sp.m += 0.5 * line.type().mass_per_length * line.segmentLength();
  return sp;
}

double System::relaxedMassScale(int b, const core::Mat6& m) const {
  // Upper bounds of the body's fastest squared frequency w2 and of its fastest damping rate c
  // (1/s) with mass m: every segment attached at a point p pulls and damps through the point's
  // mobility J M^-1 J^T (J maps the body's accelerations to the point's, a + alpha x r),
  // bounded by its trace; the hydrostatic restoring through M^-1 H, bounded by its Frobenius
  // norm. Scaling m by s divides w2 and c by s. Semi-implicit Euler with the damping explicit
  // is stable while (w h)^2 + 2 c h <= 4 at the pseudo-time step h; s = max(w2 dt^2, c dt) puts
  // both w and c at or below 1 / dt, i.e. w h <= 0.3 and c h <= 0.3 at the static solve's cfl of
  // 0.3: (0.3)^2 + 0.6 < 4. (The damping bound matters for a platform whose relaxed rotation
  // leaves little mass at its fairleads: without it a floating pair on chains and a shared rope
  // went unstable in pseudo-time, farm/shared_mooring_demo.yaml.)
  const model::Pose& pose = body_pose_[b];
  const core::Mat6 minv = m.inverse();
  double w2 = (minv * bodies_[b].hydrostatic).norm(), c = 0.0;
  for (int p : body_points_[b]) {
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -core::skew(point_r_[p] - pose.position);
    const double mobility = (J * minv * J.transpose()).trace();
    const LineSprings sp = lineSprings(0.0, {p});
    w2 += sp.k * mobility;
    c += sp.c * mobility;
  }
  const double scale = std::max(w2 * relax_dt_ * relax_dt_, c * relax_dt_);
  return scale > 0.0 ? std::min(1.0, scale) : 1.0;
}

std::complex<double> System::springMode(const LineSprings& sp) {
  return model::oscillatorEigenvalue(std::sqrt(sp.k / sp.m), sp.c / (2.0 * std::sqrt(sp.k * sp.m)));
}

System::LineSprings System::lineSprings(double mass, const std::vector<int>& points) const {
  // The axial stiffness and dashpot of every segment attached at the points, and the object's
  // mass with its share (half) of their end nodes' structural mass. Parameters only, the same
  // on every rank whichever owns the lines (their added mass depends on how wet they are,
  // which only a line's owner knows): the limit, and so a cfl step, is the same at any rank
  // count. For a light rope, mostly water, that makes the point's mode up to 1.4x too fast.
  LineSprings sp{0.0, 0.0, mass};
  for (int p : points)
    for (const Attachment& at : point_lines_[p]) sp = addEndSpring(sp, lines_[at.line]);
  return sp;
}

std::vector<std::string> System::singularBodies() const {
  std::vector<std::string> out;
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (b < body_rank_deficient_.size() && body_rank_deficient_[b] > 0)
      out.push_back("body " + bodies_[b].name +
                    " has no rotational inertia about a line through its centre of mass (its mass lies on that "
                    "line): its turning about it is left as it is, as no moment acts there (give it `inertia` "
                    "to model that turning)");
  return out;
}

double System::bodyMass(int b) const {
  double m = bodies_[b].mass;
  for (int r : body_rods_[b])
    if (rods_[r].kind == model::RodKind::Body) m += rods_[r].mass();
  for (int p : body_points_[b]) m += points_[p].mass;
  return m;
}

System::WaveCaches System::waveCaches() const {
  WaveCaches c;
  for (const model::Line& l : lines_) c.lines.push_back(l.waveSites());
  c.rods = rod_probes_;
  c.waterplanes = waterplane_probes_;
  c.points = point_probes_;
  c.bodies = body_probes_;
  c.buoyancy = buoyancy_probes_;
  return c;
}

void System::setWaveCaches(const WaveCaches& c) {
  if (c.lines.size() != lines_.size()) throw std::logic_error("wave caches of another topology");
  for (std::size_t k = 0; k < lines_.size(); ++k) lines_[k].setWaveSites(c.lines[k]);
  rod_probes_ = c.rods;
  waterplane_probes_ = c.waterplanes;
  point_probes_ = c.points;
  body_probes_ = c.bodies;
  buoyancy_probes_ = c.buoyancy;
}

bool System::anyRotor() const {
  if (!env_->wind.active()) return false;
  for (const model::Body& b : bodies_)
    if (!b.rotors.empty()) return true;
  return false;
}

void System::forEachMassOnLines(
    const std::function<void(double, const std::vector<int>&, const std::string&, const char*)>& f) const {
  for (int p = 0; p < static_cast<int>(points_.size()); ++p)
    if (points_[p].kind == PointKind::Free && !points_[p].dormant)
      f(points_[p].ownMass(*env_), {p}, "point " + points_[p].name, "point mass on line stiffness");
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    f(bodyMass(static_cast<int>(b)), body_points_[b], "body " + bodies_[b].name, "body mass on line stiffness");
  // A free or pinned rod: the mass an end feels is a quarter of the rod's when it may also turn
  // (a free uniform rod: 1 / (1/m + (L/2)^2 / (m L^2 / 12)) = m / 4).
  for (std::size_t k = 0; k < rods_.size(); ++k) {
    if (rodStateSize(rods_[k]) == 0) continue;
    std::vector<int> ends;
    for (int p : rod_points_[k])
      if (p >= 0) ends.push_back(p);
    f(0.25 * rods_[k].mass(), ends, "rod " + rods_[k].name, "rod mass on line stiffness");
  }
}

void System::forEachOwnMode(
    const std::function<void(const LineSprings& sp, const std::string& object, const char* mechanism)>& f) const {
  // A body: each degree of freedom with its diagonal hydrostatic stiffness, over its mass (or
  // principal inertia) and added mass, with its linear damping.
  for (int j = 0; j < static_cast<int>(bodies_.size()); ++j) {
    const model::Body& b = bodies_[j];
    // A rotor on the relative wind damps by the thrust curve's steepest slope c along the wind
    // n at its hub (arm a from the reference point, at rest): c n n^T in translation and
    // c (a x n)(a x n)^T in rotation; each DOF gets its diagonal entry.
    core::Vec6 rotor = core::Vec6::Zero();
    if (!b.rotors.empty() && b.rotors[0].relative && env_->wind.active()) {
      const Vec3 n = env_->wind.direction();
      const Vec3 arm = rotationRPY(b.rest_orientation.x(), b.rest_orientation.y(), b.rest_orientation.z()) * b.rotors[0].hub;
      core::Vec6 shape;
      shape << n, arm.cross(n);
      rotor = b.rotors[0].steepestSlope() * shape.cwiseAbs2();
    }
    for (int i = 0; i < 6; ++i) {
      const double k = b.hydrostatic(i, i);
      const double m = (i < 3 ? bodyMass(j) : b.inertia[i - 3] + b.added_inertia[i - 3]) + b.added_mass(i, i);
      if (k > 0.0 && m > 0.0) f({k, b.damping_linear(i, i) + rotor[i], m}, "body " + b.name, "body hydrostatic stiffness");
    }
  }
  // A rod that moves: heave on the water plane it has lying flat in the surface (d L, the
  // largest any pose gives), with its mass and the added mass of the part a floating rod has
  // under water (its weight over the weight of water it could displace, at most all of it).
  for (const model::Rod& r : rods_) {
    if (rodStateSize(r) == 0) continue;
    const double d = r.type.diameter, len = r.length();
    const double volume = 0.25 * kPi * d * d * len, rho = env_->water_density;
    const double wet = volume > 0.0 ? std::clamp(r.mass() / (rho * volume), 0.0, 1.0) : 0.0;
    const double k = rho * env_->gravity * d * len, m = r.mass() + r.type.Ca * rho * volume * wet;
    if (k > 0.0 && m > 0.0) f({k, 0.0, m}, "rod " + r.name, "rod heave on the water plane");
  }
}

System::StepEstimate System::stableTimeStep() const {
  StepEstimate best{1e300, "scene", "nothing limits the step"};
  forEachOwnMode([&](const LineSprings& sp, const std::string& object, const char* mechanism) {
    if (2.0 / std::sqrt(sp.k / sp.m) < best.dt) best = {2.0 / std::sqrt(sp.k / sp.m), object, mechanism};
  });
  for (const model::Line& line : lines_) {
    const auto lim = line.stableTimeStep();
    if (lim.dt < best.dt) best = {lim.dt, "line " + line.name(), lim.mechanism};
  }
  // A free point, body or rod as a mass on the axial springs of its lines.
  forEachMassOnLines([&](double mass, const std::vector<int>& points, const std::string& object, const char* mechanism) {
    const LineSprings sp = lineSprings(mass, points);
    if (sp.k > 0.0 && sp.m > 0.0 && 2.0 / std::sqrt(sp.k / sp.m) < best.dt)
      best = {2.0 / std::sqrt(sp.k / sp.m), object, mechanism};
  });
  return best;
}

std::vector<model::SceneMode> System::guardModes() {
  std::vector<model::SceneMode> out;
  std::vector<model::Mode> modes;
  seabed_in_guard_.assign(lines_.size(), 0);
  for (int k : my_lines_) {
    const model::Line& line = lines_[k];
    seabed_in_guard_[k] = line.canReachSeabed();
    modes.clear();
    // A winch hauling in: its segments' modes at the run's shortest length, the fastest.
    const bool winch = k < static_cast<int>(winch_rate_.size()) && winch_rate_[k] < 0.0;
    const double now = line.unstretchedLength();
    if (winch) lines_[k].setUnstretchedLength(winch_length_[k] + winch_rate_[k] * run_duration_);
    line.appendModes(modes, seabed_in_guard_[k] != 0, guard_provisional_);
    if (winch) lines_[k].setUnstretchedLength(now);
    for (const model::Mode& m : modes) out.push_back({m, "line " + line.name()});
  }
  // Failures still to come (timed or by a tension threshold): their lines' modes as they will
  // be once released (slack dashpots, drag at the recoil speed of the line's largest tension
  // now) and the released end's (a massless point with half the end node on the end segment's
  // spring and dashpot), so that a step chosen by solver.cfl holds through a failure of the
  // scene as it stands and the re-check after it need not stop the run. A failure at a higher
  // tension (a threshold reached in a storm), and breaking by strength (every line could), are
  // left to that re-check: it stops the run there with the step that works.
  for (std::size_t f = 0; f < failures_.size(); ++f) {
    if (failed_[f]) continue;
    const FailureSpec& fs = failures_[f];
    LineSprings joined{0.0, 0.0, 0.0};
    for (int r : fs.lines) {
      const int k = pieceAt(r, fs.point);
      if (k < 0) continue;
      const model::Line& line = lines_[k];
      const std::string object = "line " + line.name() + " after its failure at " + points_[fs.point].name;
      if (ownsLine(k)) {
        modes.clear();
        line.appendModes(modes, seabed_in_guard_[k] != 0, guard_provisional_, line.maxTension());
        for (const model::Mode& m : modes) out.push_back({m, object});
      }
      // The released end, from parameters (every rank alike, as the masses below).
      const LineSprings end = addEndSpring({0.0, 0.0, 0.0}, line);
      if (!fs.joined && end.k > 0.0 && end.m > 0.0)
        out.push_back({{springMode(end), "released end on line stiffness"}, object});
      joined = addEndSpring(joined, line);
    }
    if (fs.joined && joined.k > 0.0 && joined.m > 0.0)
      out.push_back({{springMode(joined), "released end on line stiffness"},
                     "the point the failure at " + points_[fs.point].name + " releases"});
  }
  // A mass on springs and dashpots: a free point, a body or a rod against the axial stiffness
  // and damping of the segments attached to it. Every rank adds these (parameters only).
  forEachMassOnLines([&](double mass, const std::vector<int>& points, const std::string& object, const char* mechanism) {
    const LineSprings sp = lineSprings(mass, points);
    if (sp.k > 0.0 && sp.m > 0.0) out.push_back({{springMode(sp), mechanism}, object});
  });
  forEachOwnMode([&](const LineSprings& sp, const std::string& object, const char* mechanism) {
    out.push_back({{springMode(sp), mechanism}, object});
  });
  return out;
}

}  // namespace moorfarm::system
