#pragma once
// The object graph one rank integrates: platforms -> points -> lines, and the layout of the one
// contiguous state vector the integrator owns. rhs() runs kinematics top-down (platforms move
// coupled points, points move line ends) and forces bottom-up (line ends load points).
#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/RigidBody.hpp"
#include "core/Types.hpp"
#include "model/Line.hpp"
#include "model/Mode.hpp"
#include "system/Exchange.hpp"
#include "system/FarmSpec.hpp"

namespace moorfarm::system {

struct Attachment {
  int line;
  bool end_b;
};

/// One line end letting go of its attachment (an entry of the result file's /events table).
struct FailureEvent {
  double time;        ///< [s]
  int failure;        ///< index into FarmSpec::failures; -1 for a break from breaking strength
  int point;          ///< the point the line let go of; -1 for a mid-line split
  int line;           ///< the line as the farm names it (a reported line)
  int node;           ///< the node a mid-line split happened at; -1 at an attachment
  int new_point;      ///< the free point the failed end now hangs from
  double tension;     ///< tension there just before [N]
  const char* cause;  ///< "time", "tension" or "breaking"
};

class System {
 public:
  /// The whole farm, or with `own` the part this rank integrates; `exchange` (kept by
  /// reference, may be null for one rank) brings the rest from the other ranks.
  explicit System(const FarmSpec& spec, const Ownership& own = {}, Exchange* exchange = nullptr);

  // Ownership: which rank integrates (and reports) each object.
  int rank() const { return rank_; }
  int lineOwner(int k) const { return line_rank_.empty() ? rank_ : line_rank_[k]; }
  int pointOwner(int p) const { return point_rank_.empty() ? rank_ : point_rank_[p]; }
  int bodyOwner(int b) const { return body_rank_.empty() ? rank_ : body_rank_[b]; }
  int rodOwner(int r) const { return rod_rank_.empty() ? rank_ : rod_rank_[r]; }
  bool ownsLine(int k) const { return lineOwner(k) == rank_; }
  bool ownsPoint(int p) const { return pointOwner(p) == rank_; }
  bool ownsBody(int b) const { return bodyOwner(b) == rank_; }
  bool ownsRod(int r) const { return rodOwner(r) == rank_; }
  /// Is point p's motion computed by its owner only (free, on a body or a rod end), rather
  /// than by every rank (fixed, or coupled to a prescribed platform)?
  bool pointIsIntegrated(int p) const {
    const auto k = points_[p].kind;
    return k == model::PointKind::Free || k == model::PointKind::Body || k == model::PointKind::Rod;
  }
  int lineEndPoint(int k, bool end_b) const { return end_b ? line_end_b_[k] : line_end_a_[k]; }
  // What the exchange reads (it writes through Exchange's ghost setters, below).
  const Vec3& pointVelocity(int p) const { return point_v_[p]; }
  const Vec3& pointAcceleration(int p) const { return point_a_[p]; }
  /// A rod end point's outward axis direction (+ the rod's axis at end B, - at end A): what a
  /// clamped line end there is held to. Zero for other points.
  const Vec3& pointAxis(int p) const { return point_axis_[p]; }
  /// Has any rank's state gone non-finite or beyond `limit` in norm? (Collective; also agrees
  /// contactOutsideGuard.)
  /// `unstable_here`: this rank's instability monitor found a line unstable, agreed as
  /// unstableSomewhere().
  bool diverged(const VecX& x, double limit, bool unstable_here = false);
  bool unstableSomewhere() const { return unstable_somewhere_; }
  /// The reductions over ranks (one rank: the identity).
  Exchange& exchange() { return *exchange_; }
  /// The message of the lowest rank that has one, on every rank (collective).
  std::string agreeMessage(const std::string& mine) { return exchange_->firstMessage(mine); }

  int stateSize() const { return state_size_; }
  /// dx/dt at time t. Leaves every object's scratch (tensions, end loads) describing (t, x).
  void rhs(double t, const VecX& x, VecX& dxdt);
  /// The state with every line in its catenary (or straight) shape and everything at rest.
  VecX initialState() const;

  /// Static mode (the static solve): platforms stand still at their t = 0 pose whatever their
  /// motion, so no fairlead velocity enters the equilibrium.
  void setStatic(bool on) { static_ = on; }
  /// Static solve only: with a step estimate dt > 0, each body's mass matrix is scaled down
  /// (never up) until its modes on its lines' axial stiffness and its hydrostatic stiffness are
  /// no slower than 1 / dt, so a platform reaches its equilibrium in about as many pseudo-time
  /// steps as the nodes of its lines instead of over its real periods of a minute or more. The
  /// equilibrium is the same (the masses only change the path to it); 0 turns it off.
  /// Each body's factor is found at its first evaluation after the estimate changes and then
  /// kept (its orientation hardly changes on the way to rest).
  void setRelaxedMasses(double dt) {
    if (dt > 0.0 && dt != relax_scale_dt_) relax_scale_.assign(bodies_.size(), 0.0), relax_scale_dt_ = dt;
    relax_dt_ = dt;
  }

  /// One semi-implicit Euler step (velocities first, then positions with the new velocities),
  /// given dxdt = f(x). Used by the static solver's pseudo-time stepping.
  void semiImplicitStep(VecX& x, const VecX& dxdt, double dt) const;
  /// Set every velocity in x to zero.
  void zeroVelocities(VecX& x) const;
  /// Viscoelastic lines: set their static-branch strains in x to those of the lines at rest
  /// in the shapes x holds (no flow between the branches), once per System: the dynamics start
  /// from there (solve::runDynamics calls it; later calls, a run going on from a kept state,
  /// leave x alone).
  void settleViscoStates(VecX& x);
  /// After a step of `dt` the run accepts: the memory of every Syrope rope raised to its
  /// segments' static-branch strains, and every VIV line's memory of its nodes' motion
  /// (Line::updateMemory; a discrete update: the right-hand side stays a function of x).
  void updateMemory(VecX& x, double dt) const;
  /// Kinetic energy of the state's own DOFs with their isotropic masses [J], over all ranks
  /// (collective; summed in object order, so the same on any partition).
  double kineticEnergy(const VecX& x);
  /// Largest acceleration of any DOF node in dxdt [m/s^2], over all ranks (collective).
  double maxAcceleration(const VecX& dxdt);
  /// The same over this rank's objects only, and where: the state index of the largest one
  /// (-1 when this rank has none), for messages (describeStateIndex).
  double maxAccelerationHere(const VecX& dxdt, int* index) const;

  /// Check every pending failure at time t against the evaluation rhs(t, x, dxdt) has just
  /// made, and apply those that trigger, in FarmSpec order (breaks from breaking strength
  /// after the listed failures); after each, evaluate again into dxdt and check again, so a
  /// failure it causes at the same instant is caught too. Applying a failure adds the new free
  /// points' states to x and keeps every other state value exactly. Returns the events in the
  /// order applied; dxdt is f(t, x) for the final topology.
  /// `due`: a failure (index in FarmSpec order) applied now whatever its trigger says: the one
  /// locateFailure found (its tension, interpolated, crossed within the step; its time came).
  std::vector<FailureEvent> applyFailures(double t, VecX& x, VecX& dxdt, int due = -1);
  /// What the pending failures watch, at the last evaluation, into `out` (collective while a
  /// tension trigger pends): per failure in FarmSpec order, the largest end tension of its lines
  /// at its point, the same on every rank.
  void watchedTensions(std::vector<double>& out);
  /// Where within the step from t0 to t1 the first pending failure triggers: its time, or the
  /// crossing of its threshold by the watched tension interpolated linearly between `before`
  /// (watchedTensions at t0) and `after` (at t1). The failure's index and the fraction of the
  /// step (0, 1]; index -1 when none triggers within the step. The earliest wins; at the same
  /// instant, the first in FarmSpec order. Breaking strengths are not located (applyFailures
  /// finds them at the step's end).
  struct Crossing {
    int failure = -1;
    double fraction = 1.0;
  };
  Crossing locateFailure(double t0, double t1, const std::vector<double>& before,
                         const std::vector<double>& after) const;
  /// True when some line is checked against its breaking strength (breaking.enabled): a trigger
  /// locateFailure does not see, which applyFailures must look for after every step.
  bool breakingWatched() const { return !breakable_.empty(); }
  /// True while some failure has not happened yet.
  bool failuresPending() const { return pendingFailures() > 0; }
  /// Triggers (timed, tension, breaking) still to fire: falls by one with every failure.
  int pendingFailures() const { return pending_failures_; }
  /// Line indices attached to point p, in order.
  const std::vector<Attachment>& attachments(int p) const { return point_lines_[p]; }

  /// Lines as the farm description names them (the result file's /lines). A line split by a
  /// mid-line break stays one reported line made of pieces, end A's piece first.
  int reportedLines() const { return static_cast<int>(pieces_.size()); }
  const std::string& reportedName(int r) const { return reported_names_[r]; }
  const std::vector<int>& pieces(int r) const { return pieces_[r]; }
  /// Force reported line r exerts on its end A / end B attachment [N].
  double reportedTension(int r, bool end_b) const {
    return endTension(end_b ? pieces_[r].back() : pieces_[r].front(), end_b);
  }

  /// Which object and node state index i belongs to (for error messages).
  std::string describeStateIndex(int i, int* node) const;

  struct StepEstimate {
    double dt;
    std::string object;
    std::string mechanism;
  };
  /// The scene's characteristic explicit time step: the smallest over lines and free points.
  /// (The static solve's pseudo-time step; the dynamics' guard uses guardModes.)
  StepEstimate stableTimeStep() const;
  /// What the instability monitor watches (solve/Monitor.hpp), one entry per line (index k)
  /// then per point (index lines + p).
  struct MonitorSignals {
    /// A line with m >= 3 internal nodes: the high-wavenumber content of its internal nodes'
    /// velocities, sum |v_{i+1} - 2 v_i + v_{i-1}|^2; a shorter line or a free point: its
    /// velocity content sum |v|^2 [m^2/s^2].
    std::vector<double> high;
    /// 16 (m - 2) / m sum |v|^2 + floor for a line with a zig-zag (a pure zig-zag is all of
    /// it); 0 for a shorter line or a free point (its growth alone is watched); -1 for what this
    /// rank does not integrate and for fixed or attached points.
    std::vector<double> scale;
    std::vector<double> floor;  ///< round-off, m (1e-6 m/s)^2 (1 node for a point) [m^2/s^2]
    /// How fast the watched motion changes [1/s], from the last evaluation's accelerations: for
    /// a free point |a| / |v|; for a line with a zig-zag, the square root of its accelerations'
    /// high-wavenumber content over its velocities' (the zig-zag's rate, whatever else the line
    /// does); -1 for everything else.
    std::vector<double> pace;
    /// A line with a zig-zag: the part of `high` something stiff and damped acts on, which
    /// the plateau verdict watches (solve/Monitor.hpp): along the line (the segments' EA and
    /// BA) at every node, and across it at nodes on or within a diameter of the seabed (its
    /// stiffness and damping); 0 for everything else. Across a line in open water nothing holds
    /// a zig-zag: at low tension its kinks are free to keep their shape (a slack rope towed
    /// through the water).
    std::vector<double> held;
    /// A line with a zig-zag: the level its free part (high - held: across the line in open
    /// water, along slack segments) reaches at the amplitude quadratic drag holds a scheme's
    /// growth to, which the guard allows (Line::harmlessZigzagSpeed); 0 for everything else.
    std::vector<double> harmless;
  };
  void monitorSignals(const VecX& x, MonitorSignals& out) const;
  /// The monitored object of index k: "line L1", "point M".
  std::string monitoredName(int k) const;
  /// Has line k internal (BA) damping, so that its zig-zag dies out unless a scheme feeds it?
  bool lineDamped(int k) const { return lines_[k].segmentDamping() > 0.0; }
  /// Is nothing driving the scene (no waves, no current, every platform fixed, no bodies, no
  /// rod with motion of its own) and its energy a potential (no viscoelastic line)? Then its
  /// mechanical energy can only fall, and the monitor holds it to that (solve/Monitor.hpp).
  bool unforced() const;
  /// The scene's mechanical energy [J] from the last evaluation (collective, summed in object
  /// order: the same on every partition), and through `scale` what a real increase is measured
  /// against: the lines' elastic energy plus the work of lifting every wet weight by 1 mm, and
  /// through `kinetic` the kinetic energy of the lines' nodes and the free points.
  /// NaN when a line pierces the surface (its buoyancy is then not a potential of z alone).
  double mechanicalEnergy(double* scale, double* kinetic);
  /// The modes the stable-step guard holds against the scheme (solve/Stability.hpp): those of
  /// the lines this rank integrates (from their last evaluation: tensions, shape, whether they
  /// can reach the seabed, which is remembered for contactOutsideGuard), and of every free
  /// point, body and rod as a mass on the axial springs and dampers of its lines.
  std::vector<model::SceneMode> guardModes();
  /// The state the guard sees next is a first guess the static solve will settle (lines
  /// straight at their length are not taken for slack).
  void setGuardProvisional(bool on) { guard_provisional_ = on; }
  /// Had a line the last guardModes() found unable to reach the seabed touched it in the
  /// evaluation before the last diverged() call, on any rank? Then the guard must look again.
  bool contactOutsideGuard() const { return contact_outside_guard_; }

  // Read-outs valid after rhs().
  const std::vector<model::Line>& lines() const { return lines_; }
  const std::vector<model::Point>& points() const { return points_; }
  const std::vector<model::Platform>& platforms() const { return platforms_; }
  const std::vector<model::Body>& bodies() const { return bodies_; }
  /// A body's structural mass with that of the rods fixed to it [kg].
  double bodyMass(int b) const;
  /// The free bodies evaluated so far that have no rotational inertia about some line through
  /// their centre of mass (their mass all on it): a warning each, naming them.
  std::vector<std::string> singularBodies() const;
  const std::vector<model::Rod>& rods() const { return rods_; }
  /// Rod r's end A (position, velocity, ...) and orientation: its axis is rotation.col(2).
  const model::Pose& rodPose(int r) const { return rod_pose_[r]; }
  Vec3 rodEnd(int r, bool end_b) const {
    return rod_pose_[r].position + (end_b ? rods_[r].length() : 0.0) * rod_pose_[r].rotation.col(2);
  }
  /// The load on rod r from gravity, the water and its lines: force and moment about end A
  /// [N, N m] (valid after rhs()).
  const core::Vec6& rodLoad(int r) const { return rod_load_[r]; }
  /// Body b's reference point, rotation, velocity and angular velocity after rhs().
  const model::Pose& bodyPose(int b) const { return body_pose_[b]; }
  /// Net force and moment (about the reference point) that the lines exert on body b [N, N m].
  core::Vec6 bodyMooringLoad(int b) const;
  /// A body's rotor at the last evaluation: the wind speed at its hub [m/s] and its thrust
  /// [N] (zeros for a body without one).
  std::array<double, 2> rotorState(int b) const { return rotor_state_[b]; }
  /// The wave kinematics cached at every site (line nodes, rod slices, points, bodies, water
  /// planes): each is sampled where its site was when it first needed it, so a run that goes
  /// back in time (a coupling's restore) keeps them with the state to sample the sea as before.
  struct WaveCaches {
    std::vector<env::WaveSites> lines;
    std::vector<std::vector<env::WaveProbe>> rods, waterplanes;
    std::vector<env::WaveProbe> points, bodies, buoyancy;
  };
  WaveCaches waveCaches() const;
  void setWaveCaches(const WaveCaches& c);
  bool anyRotor() const;
  /// Net force and moment that the lines exert on platform k about its reference point at
  /// time t, through its coupled points, plus the loads on its coupled rods [N, N m] (valid
  /// after rhs at t).
  core::Vec6 platformMooringLoad(int k, double t) const;
  /// Replace platform k's motion (a coupled code moving it); the kind must stay non-fixed if
  /// it was so at construction.
  void setPlatformMotion(int k, const model::Motion& m) { platforms_[k].motion = m; }
  /// Magnitude of the force line k exerts on its end A / end B attachment [N].
  double endTension(int line, bool end_b) const;
  Vec3 endForce(int line, bool end_b) const;
  const Vec3& pointPosition(int p) const { return point_r_[p]; }
  /// Net force all attached lines exert on point p [N].
  Vec3 pointForce(int p) const;
  /// Net moment the lines clamped at point p (a rod end) exert on its rod [N m], in line order.
  Vec3 pointMoment(int p) const;
  int totalNodes() const { return total_nodes_; }
  const env::Environment& environment() const { return *env_; }

 private:
  // The kinematics and end loads of objects another rank integrates: written by the exchange
  // alone (Exchange's protected setters), so that nothing else can put state into a system.
  friend class Exchange;
  void setGhostKinematics(int p, const Vec3& r, const Vec3& v) { point_r_[p] = r, point_v_[p] = v; }
  void setGhostAxis(int p, const Vec3& axis) { point_axis_[p] = axis; }
  void setGhostAcceleration(int p, const Vec3& a) { point_a_[p] = a; }
  void setGhostEndLoad(int k, bool end_b, const model::EndLoad& e) { lines_[k].setEndLoad(end_b, e); }
  int rank_ = 0;
  std::vector<int> line_rank_, point_rank_, body_rank_, rod_rank_;
  std::vector<int> my_lines_, my_bodies_, my_rods_;  // what this rank integrates, in index order
  Exchange serial_;           // one rank: nothing to exchange
  Exchange* exchange_ = &serial_;
  std::unique_ptr<env::Environment> env_;  // stable address: lines keep a pointer to it
  std::vector<model::Line> lines_;
  std::vector<model::Point> points_;
  std::vector<model::Platform> platforms_;
  std::vector<model::Body> bodies_;
  std::vector<int> body_offset_;
  std::vector<std::vector<int>> body_points_;  // points fixed to each body, in index order
  std::vector<model::Pose> body_pose_;
  std::vector<std::vector<int>> body_rods_;    // rods fixed or pinned to each body, in index order
  // Pinned bodies: the pin's acceleration (its platform's motion there) and the force the pin
  // puts on the body, from the last evaluation.
  std::vector<Vec3> pin_accel_, pin_force_;
  bool visco_settled_ = false;  // settleViscoStates has run
  bool has_memory_ = false;     // some line has memory states (a Syrope rope)

  // Rods: state offset (-1 for fixed, coupled and body rods), pose of end A, the rotation of
  // the rod in its parent's frame (rigidly held rods), its end points, and per-evaluation
  // scratch: loads, the right-hand side (loads less velocity terms) and mass about end A.
  std::vector<model::Rod> rods_;
  std::vector<int> rod_offset_;
  std::vector<model::Pose> rod_pose_;
  std::vector<Mat3> rod_frame_;
  std::vector<std::array<int, 2>> rod_points_;
  std::vector<core::Vec6> rod_load_, rod_rhs_;
  std::vector<core::Mat6> rod_mass_;
  // Wave caches (env::WaveProbe), one per site: each rod slice (two: Rod::loads), each point, each body's
  // reference point and centre of buoyancy. Mutable: const queries of a load fill them, and
  // what they return depends only on the site's own trajectory.
  std::vector<std::vector<env::WaveProbe>> rod_probes_;
  mutable std::vector<env::WaveProbe> point_probes_, body_probes_, buoyancy_probes_;
  // Per body: its water-plane patches, a wave cache over each and the elevations there.
  std::vector<std::vector<model::Body::WaterplanePatch>> waterplane_;
  mutable std::vector<std::vector<env::WaveProbe>> waterplane_probes_;
  mutable std::vector<std::vector<double>> waterplane_eta_;
  // Per body with a wave excitation table: its coefficients at every wave component's frequency.
  std::vector<model::WaveExcitation::Sampled> excitation_;
  // Per body with a rotor: its hub's wind series, and at the last evaluation the wind speed
  // there and the thrust (what the results record).
  std::vector<env::WindSeries> wind_;
  mutable std::vector<std::array<double, 2>> rotor_state_;
  static int rodStateSize(const model::Rod& r);
  /// The pose of the parent a rod's end A rides on (platform, body, or the fixed world).
  model::Pose rodParentPose(int r) const;
  void rodKinematics(int r, const VecX& x);
  /// Each joint's axis (a zero-length rod, Point::joint), into point_axis_: q = normalise(sum
  /// over the lines with bending stiffness at it of s (EI / l0) u), u a line's end segment
  /// leaving the joint, s its side (+1 at the rod's end B, -1 at A). The lines are clamped to
  /// s q (their clamp energy (2 EI / l0)(1 - s q . u) is least there), so the clamps' moments
  /// about the joint cancel and the joint needs no rotation of its own.
  void jointAxes(const VecX& x);
  void rodLoads(int r);
  void pinnedRodAcceleration(int r, const VecX& x, VecX& dxdt);
  void pointLoadOnRigid(int p, const model::Pose& pose, core::Vec6& f, core::Mat6& m,
                        double inertial_scale = 1.0) const;
  /// The factor on body b's velocity-only inertial terms: in the static solve with relaxed
  /// masses, the factor its mass matrix is scaled by (so that the pseudo-time dynamics stay
  /// those of a rigid body, only lighter: with the full terms on the scaled mass, a turning
  /// platform's gyroscopic moment grew without bound); 1 otherwise.
  double inertialScale(int b) const {
    return static_ && relax_dt_ > 0.0 && relax_scale_[b] > 0.0 ? relax_scale_[b] : 1.0;
  }
  std::vector<int> line_end_a_, line_end_b_;
  std::vector<std::vector<Attachment>> point_lines_;  // ordered by line index, A before B
  std::vector<int> line_offset_, point_offset_;       // -1 for points with no state
  std::vector<int> free_points_;
  std::vector<int> moving_platforms_;  // non-fixed platforms with at least one coupled point
  int state_size_ = 0;
  int total_nodes_ = 0;
  bool static_ = false;
  double relax_dt_ = 0.0, relax_scale_dt_ = 0.0;  // setRelaxedMasses
  std::vector<double> relax_scale_;               // each body's factor, 0 until found
  std::vector<signed char> body_rank_deficient_;  // per body: its mass matrix singular (-1: not yet known)
  std::vector<double> winch_rate_, winch_length_;  // per line: LineSpec::length_rate and its starting length
  double run_duration_ = 0.0;                      // solver.duration: a winch's shortest length is at its end
  /// The factor (<= 1) setRelaxedMasses applies to body b's assembled mass matrix m.
  double relaxedMassScale(int b, const core::Mat6& m) const;
  double time_ = 0.0;  // of the evaluation under way
  bool contact_outside_guard_ = false, unstable_somewhere_ = false, guard_provisional_ = false;
  std::vector<char> seabed_in_guard_;  // per line: its seabed modes were in the last guard
  std::vector<char> flags_;  // scratch for the flags agreed over ranks (no allocation per step)
  Vec3 waterVelocity(const Vec3& r, env::WaveProbe& probe) const;
  // A free point, body or rod as a mass on its lines' axial springs (the step estimates).
  struct LineSprings {
    double k, c, m;  // [N/m], [N s/m], [kg]
  };
  LineSprings lineSprings(double mass, const std::vector<int>& points) const;
  /// sp with one more segment attached: its axial spring, dashpot and half its structural mass.
  static LineSprings addEndSpring(LineSprings sp, const model::Line& line);
  /// The fastest eigenvalue of the mass on those springs and dashpots.
  static std::complex<double> springMode(const LineSprings& sp);
  void forEachMassOnLines(
      const std::function<void(double mass, const std::vector<int>& points, const std::string& object,
                               const char* mechanism)>& f) const;
  /// The modes a free body or a free or pinned rod has on its own, lines or none: a body's
  /// hydrostatic stiffness per degree of freedom, a rod's heave on the water plane it has
  /// floating flat. Parameters only, alike on every rank. They matter where nothing faster
  /// bounds the step: a rod or body with no lines.
  void forEachOwnMode(const std::function<void(const LineSprings& sp, const std::string& object, const char* mechanism)>& f) const;

  // Failures: definitions, which have happened, and the lines whose end tensions they watch.
  std::vector<FailureSpec> failures_;
  std::vector<bool> failed_;
  int pending_failures_ = 0;
  std::vector<double> watch_scratch_;  // watchedTensions' values per (failure, line)
  void pointLoad(int p, Vec3& f, Mat3& m) const;
  void detach(int line, int from, int to);
  int pieceAt(int reported, int point) const;
  void activatePoint(int p, const Vec3& r, const Vec3& v, VecX& x);
  void splitLine(int line, int node, VecX& x);
  double nodePeak(int k, int* node) const;
  int firstBreak() const;
  bool applyBreak(double t, VecX& x, std::vector<FailureEvent>& events);

  std::vector<std::string> reported_names_;
  std::vector<std::vector<int>> pieces_;  // reported line -> its line pieces
  std::vector<int> reported_of_;          // line piece -> reported line
  BreakingSpec breaking_;
  std::vector<int> breakable_;            // reported lines still watched for breaking
  std::vector<std::vector<int>> break_points_;  // reported line -> its dormant break points

  // Scratch per point.
  std::vector<Vec3> point_r_, point_v_, point_a_, point_axis_;
  std::vector<char> rod_ends_pinned_;  // per reported line
  std::vector<signed char> joint_side_a_, joint_side_b_;  // per line piece: LineSpec::joint_side_*
  std::vector<int> joint_points_;                          // points that are joints
  std::vector<model::Pose> poses_;
};

}  // namespace moorfarm::system
