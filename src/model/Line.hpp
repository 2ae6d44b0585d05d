#pragma once
// The lumped-mass mooring line (MoorDyn v2, paper eq. 1 and 5): N segments, N+1 nodes.
//
// Node 0 is end A, node N end B. The ends move with whatever they are attached to; the N-1
// internal nodes are the line's own degrees of freedom, whose positions and velocities the
// integrator owns and passes in. A Line holds parameters and scratch space only: it evaluates
// accelerations of its internal nodes and the loads its ends put on their attachments.
#include <memory>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "env/Environment.hpp"
#include "model/LineType.hpp"
#include "model/Mode.hpp"
#include "model/Syrope.hpp"

namespace moorfarm::model {

/// What one line end contributes to the object it is attached to.
struct EndLoad {
  /// Sum of the forces on the end node except the attachment's reaction: the end segment's
  /// axial force plus the node's share of weight, buoyancy, drag and seabed contact [N].
  Vec3 force = Vec3::Zero();
  /// The end node's mass matrix a*I + b*q*q^T (own mass plus paper eq. 5 added mass) [kg].
  double mass_iso = 0.0;
  double mass_axial = 0.0;
  Vec3 tangent = Vec3::UnitZ();
  /// Moment on the attachment from a clamped end (a line with EI held at a rod end) [N m].
  Vec3 moment = Vec3::Zero();

  /// Force the line exerts on its attachment when that point accelerates at `accel` [N].
  Vec3 forceOnAttachment(const Vec3& accel) const {
    return force - mass_iso * accel - mass_axial * tangent * tangent.dot(accel);
  }
};

class Line {
 public:
  Line(std::string name, const LineType& type, double unstretched_length, int segments,
       const env::Environment& env);

  const std::string& name() const { return name_; }
  const LineType& type() const { return type_; }
  int segments() const { return n_; }
  int internalNodes() const { return n_ - 1; }
  /// Doubles this line owns in the state vector: positions then velocities of internal nodes.
  /// The line's states: its internal nodes' positions and velocities (nodeStateSize), then a
  /// viscoelastic line's static-branch strain per segment, and a Syrope rope's memory after
  /// them, each segment's largest static-branch strain yet (viscoStates in all).
  int stateSize() const { return nodeStateSize() + viscoStates() + vivStates(); }
  int nodeStateSize() const { return 6 * (n_ - 1); }
  int viscoStates() const { return type_.viscoelastic() ? n_ + memoryStates() : 0; }
  /// A Syrope rope's memory states (the last n of viscoStates): their rate is 0, and
  /// updateMemory() raises them after each step the run accepts.
  int memoryStates() const { return type_.syrope() ? n_ : 0; }
  /// A line with vortex-induced vibration (LineType::viv), after its viscoStates: each internal
  /// node's shedding phase [rad], then each internal node's memory, kVivMemory doubles: its
  /// velocity and its acceleration at the last accepted step (the acceleration the velocity's
  /// change over that step), and the running second moments of both (xx, yy, zz, xy, xz, yz),
  /// from which the RMS across the flow in any direction follows. 0 without VIV.
  static constexpr int kVivMemory = 18;
  int vivStates() const { return type_.hasViv() ? (1 + kVivMemory) * (n_ - 1) : 0; }
  /// Does the line keep states that change between steps (updateMemory): a Syrope rope's
  /// memory, VIV's?
  bool hasMemory() const { return type_.syrope() || type_.hasViv(); }
  /// The VIV states (vivStates() of them) for the next evaluate(), and where it writes their
  /// rates (the phases' rates; the memory's are 0). No rates (the static solve): no lift.
  void setVivState(const double* state, double* rate) { viv_ = state, viv_rate_ = rate; }
  /// A viscoelastic line's states (viscoStates() of them) for the next evaluate(), and where it
  /// writes their rates. No rates (the static solve): the line at rest, every segment on its
  /// static curve (EA; a Syrope rope's working curve of its memory); no states either (the
  /// default): at EA, or on a Syrope rope's original curve.
  void setViscoState(const double* state, double* rate) { visco_ = state, visco_rate_ = rate; }
  /// The static-branch strains of a line at rest in the shape of the last evaluate(): the
  /// share of each segment's strain that leaves no flow between the branches (a Syrope rope:
  /// at its tension on its curve, or at `initial_mean_tension`; its memory raised to them).
  void settleVisco(double* state) const;
  /// The states beyond the nodes' before the static solve (`state`: the line's first): a
  /// Syrope rope's memory at `initial_largest_mean_tension`; VIV's phases spread over the
  /// internal nodes, 2 pi i / N at node i, and its memory at rest.
  void initialMemory(double* state) const;
  /// The memory after an accepted step of `dt` [s] (`state`: the line's first): a Syrope
  /// rope's, each segment's largest strain yet; VIV's, each node's velocity, its change over
  /// the step, and their running second moments (each step weighs dt / rms_window), the
  /// phases brought back to [0, 2 pi).
  void updateMemory(double* state, double dt) const;
  /// A Syrope rope's history before the run: the largest mean tension its segments have known
  /// [N] (0: none, a new rope on its original curve) and their mean tension now (< 0: the
  /// static solve's).
  void setRopeHistory(double largest_mean_tension, double mean_tension) {
    rope_tmax0_ = largest_mean_tension, rope_tmean0_ = mean_tension;
  }
  /// The dynamic spring's stiffness EA_2 [N] with the static branch at strain e1.
  double dynamicEA(double e1) const;
  /// The static branch's spring EA_1 [N] that puts it in series with EA_2 at EA.
  double staticBranchEA(double ea2) const { return ea2 * type_.EA / (ea2 - type_.EA); }
  double unstretchedLength() const { return length_; }
  /// A winch's line at `length` [m]: its segments all alike, every per-node constant (mass,
  /// added mass, weight, buoyancy, drag, contact) with them; BA [N s] as it was.
  void setUnstretchedLength(double length);
  double segmentLength() const { return l0_; }

  /// Evaluate the line at one instant. `pos`/`vel` point at the 3*(N-1) internal-node
  /// positions/velocities (x0,y0,z0,x1,...), `acc` receives their accelerations. The end
  /// kinematics are those of the attachments; `endA()`/`endB()` hold the end loads afterwards.
  void evaluate(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                const double* pos, const double* vel, double* acc);

  /// How the ends are held for bending (lines with EI): null pinned (no end moment), else
  /// clamped to the unit direction the end segment should leave the attachment in (end A: the
  /// direction of segment 0, from node 0 to 1; end B: of the last segment, towards node N).
  /// The clamp is the discrete bending energy (2 EI / l0)(1 - cos angle) of the end's half
  /// node; its moment on the attachment is EndLoad::moment. Set before every evaluate().
  void setClamps(const Vec3* dir_a, const Vec3* dir_b) {
    clamp_a_ = dir_a != nullptr, clamp_b_ = dir_b != nullptr;
    if (dir_a) clamp_dir_a_ = *dir_a;
    if (dir_b) clamp_dir_b_ = *dir_b;
  }
  /// The time of the next evaluate() and whether waves act (the static solve turns them off).
  void setClock(double t, bool waves) { time_ = t, waves_on_ = waves; }

  const EndLoad& endA() const { return end_a_; }
  const EndLoad& endB() const { return end_b_; }
  /// The end load of a line another rank evaluates, as that rank sent it.
  void setEndLoad(bool end_b, const EndLoad& e) { (end_b ? end_b_ : end_a_) = e; }
  /// Axial force (elastic + damping) in segment i after the last evaluate() [N].
  double segmentTension(int i) const { return ten_[i]; }
  /// Node i position after the last evaluate() [m].
  Vec3 nodePosition(int i) const { return Vec3(px_[i], py_[i], pz_[i]); }

  /// Characteristic explicit time step of the line's fastest mechanisms [s] and which one it is.
  struct StepLimit {
    double dt;
    const char* mechanism;
  };
  StepLimit stableTimeStep() const;
  /// The line's fastest modes for the stable-step guard (model/Mode.hpp), from the last
  /// evaluate() (its tensions and shape): axial waves with their internal damping (the whole
  /// branch of the lumped chain's spectrum, whose low modes are the least damped), the
  /// transverse string mode under the largest tension, bending, and, with `seabed`, contact
  /// (spring, damper and friction of a node resting on the seabed).
  /// `provisional`: the shape is a first guess the static solve will settle (a catenary drawn
  /// at zero strain, its chords a little short), so a segment's strain is no sign that it can
  /// go slack; only its tension against the line's largest is.
  /// `release_tension` > 0: the modes as they will be once the line lets go of an end under
  /// that tension (a failure still to come): its slack dashpots, and drag at the recoil speed.
  void appendModes(std::vector<Mode>& out, bool seabed, bool provisional = false, double release_tension = 0.0) const;
  /// The recoil speed T / sqrt(EA m') of the line released under tension T [m/s].
  double recoilSpeed(double tension) const;
  /// The largest segment tension of the last evaluation [N].
  double maxTension() const { return n_ > 0 ? ten_.maxCoeff() : 0.0; }
  /// Whether the line can reach the seabed from where the last evaluate() left it: an internal
  /// node is on or below it, or, for a line heavier than water, the ellipsoid that holds every
  /// shape of the line between its two ends (stretched 1 % or twice its largest strain,
  /// whichever is more) dips below it. Without an evaluation yet, true.
  bool canReachSeabed() const;
  /// Mechanical energy of the line as the last evaluate() left it [J]: its nodes' kinetic
  /// energy (the end nodes' halves too, which move with their attachments), the potential of
  /// their wet weight, the elastic energy of its segments, bending and the seabed springs.
  /// Only a potential while every moving node is wholly wet or wholly dry (wetFraction).
  double energy() const;
  /// The nodes' kinetic energy with their isotropic mass (energy() adds the axial added
  /// mass's share) [J].
  double kineticEnergy() const;
  /// The wet fraction of node i (0..N) in the last evaluate().
  double wetFraction(int i) const { return surfaced_ ? wet_[i] : 1.0; }
  /// The line let go of an attachment under `tension` [N]: the unloading wave sets its nodes
  /// moving at up to T / sqrt(EA m') (strain times the axial wave speed), and the guard counts
  /// quadratic drag at that speed from now on.
  void noteRelease(double tension);
  /// Did an internal node touch the seabed in the last evaluate()?
  bool touchedSeabed() const { return grounded_; }
  /// The high-wavenumber content of the internal nodes' accelerations at the last evaluation,
  /// sum |a_{i+1} - 2 a_i + a_{i-1}|^2 [m^2/s^4] (0 with fewer than 3 internal nodes): with the
  /// velocities' it tells how fast a zig-zag changes (the instability monitor).
  double accelerationZigzag() const {
    const int m = n_ - 1;
    double h = 0.0;
    if (!evaluated_ || m < 3 || fx_.size() < m) return 0.0;
    for (int i = 1; i + 1 < m; ++i) {
      const double dx = fx_[i + 1] - 2.0 * fx_[i] + fx_[i - 1], dy = fy_[i + 1] - 2.0 * fy_[i] + fy_[i - 1],
                   dz = fz_[i + 1] - 2.0 * fz_[i] + fz_[i - 1];
      h += dx * dx + dy * dy + dz * dz;
    }
    return h;
  }
  /// A zig-zag across a line in water grows under a scheme that grows undamped modes until
  /// quadratic drag holds it, at an amplitude of this share of the diameter: the guard allows
  /// that growth (Mode::bounded_growth) and the instability monitor does not count a zig-zag
  /// within it (harmlessZigzagSpeed). Transversely 1 % of the diameter changes a segment's
  /// length by (0.02 d)^2 / 2 l0, a strain of 2e-4 (d / l0)^2: nothing a tension shows.
  static constexpr double kDragHeldAmplitude = 0.01;
  /// The fastest zig-zag frequencies across the line at its last evaluation [rad/s], on its
  /// lightest node: the string mode 2 sqrt(T_max / (m l0)) (0 before an evaluation or without
  /// tension) and, with EI, the bending zig-zag 4 sqrt(EI / m') / l0^2 (0 without).
  struct AcrossZigzag {
    double string = 0.0, bending = 0.0;
  };
  AcrossZigzag acrossZigzag() const;
  /// The velocity amplitude [m/s] of the fastest zig-zag across the line at kDragHeldAmplitude
  /// of the diameter, where quadratic drag holds what a scheme grows (0 in air or without
  /// drag: nothing holds it there).
  double harmlessZigzagSpeed() const;
  /// The damping [N s/m] seabed friction puts on a node resting on the seabed while it slides
  /// slower than friction_velocity (0 without friction or for a line that floats).
  double frictionDamping() const;

  /// The damping coefficient of one segment's dashpot, BA / l0 (a table's steepest slope) [N s/m].
  double segmentDamping() const {
    return (type_.BA_table.empty() ? damping_ba_ : std::abs(type_.BA_table.maxSlope())) * inv_l0_;
  }
  /// Wet weight per unit length (weight minus buoyancy) [N/m].
  double wetWeightPerLength() const;

  /// Each node's cached wave kinematics, as a value (a coupling's saved state keeps it).
  const env::WaveSites& waveSites() const { return waves_; }
  void setWaveSites(const env::WaveSites& sites) { waves_ = sites; }

 private:
  double axialTension(double strain) const;
  double surfaceAt(int i);  // the wave elevation over node i, through its cache
  /// The wet fraction of every node (wet_) when the line reaches the surface (surfaced_).
  void updateWetFractions();
  /// The segments alone (axial force and direction, node positions); evaluate() starts here.
  void evaluateSegments(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                        const double* pos, const double* vel);
  void addBendingForces();

  std::string name_;
  LineType type_;
  const env::Environment* env_;
  int n_;
  double length_, l0_, inv_l0_;

  // Per-internal-node constants (end nodes carry half of each).
  double weight_z_;     // net vertical force from weight and buoyancy [N]
  double buoyancy_z_, dry_mass_;  // rho A g l0 [N], w l0 [kg]
  double drag_n_;       // 0.5 rho Cd d l0 [kg/m]
  double drag_t_;       // 0.5 rho CdAx pi d l0 [kg/m]
  double mass_iso_;     // w l0 + rho V Ca [kg]
  double mass_axial_;   // rho V (CaAx - Ca) [kg]
  double bed_k_, bed_c_;  // kbot d l0 [N/m], cbot d l0 [N s/m]
  double damping_ba_;   // effective BA [N s] when constant
  double inertia_n_, inertia_t_;  // rho V (1 + Ca), rho V (1 + CaAx): Froude-Krylov + added mass [kg]
  double time_ = 0.0;
  bool waves_on_ = true;
  bool has_drag_, has_added_axial_, has_seabed_, has_current_, has_bending_;
  bool on_bathymetry_ = false;  // the seabed is a bathymetry's surface: contact in addBathymetryContact
  const double* visco_ = nullptr;  // setViscoState
  double* visco_rate_ = nullptr;
  const double* viv_ = nullptr;  // setVivState
  double* viv_rate_ = nullptr;
  double lift_;  // VIV: 0.5 rho Cl d l0 [kg/m]
  /// VIV: each internal node's lift (and phase rate into viv_rate_), added to `given` (the
  /// node's other given forces, 0..N) into viv_x_ ...: the node kernel's given forces then.
  void addVivLift(const double* given_x, const double* given_y, const double* given_z, bool flow);
  Eigen::ArrayXd viv_x_, viv_y_, viv_z_;  // VIV: the given forces with the lift (0..N)
  // A Syrope rope: its curves (shared by copies), its history, and each segment's working
  // curve for the memory it was last computed from (a cache: a function of the memory alone).
  std::shared_ptr<const SyropeCurves> syrope_;
  double rope_tmax0_ = 0.0, rope_tmean0_ = -1.0;
  mutable std::vector<double> wc_memory_;
  mutable std::vector<SyropeCurves::Working> wc_;
  const SyropeCurves::Working& workingOf(int i, double z_max) const;
  /// The (EA_1, EA_2) pairs of a viscoelastic line's branches the guard samples [N].
  std::vector<std::pair<double, double>> viscoelasticPairs() const;
  bool evaluated_ = false, grounded_ = false;
  bool surfaced_ = false;  // some node was not wholly wet in the last evaluation
  double min_wet_ = 1.0;   // the smallest node wet fraction then
  double recoil_speed_ = 0.0;
  bool clamp_a_ = false, clamp_b_ = false;
  Vec3 clamp_dir_a_ = Vec3::Zero(), clamp_dir_b_ = Vec3::Zero();  // the speed a release can give the nodes (noteRelease) [m/s]

  // Scratch, sized once: node positions and velocities (N+1); segment unit directions, strain,
  // strain rate and axial force (N); internal-node accelerations and current velocity (N-1).
  Eigen::ArrayXd px_, py_, pz_, vx_, vy_, vz_;
  Eigen::ArrayXd sx_, sy_, sz_, len_, rate_, ten_;
  Eigen::ArrayXd fx_, fy_, fz_, ux_, uy_, uz_;
  Eigen::ArrayXd wx_, wy_, wz_;  // the water's velocity (ux_, with current) and acceleration per node (0..N)
  Eigen::ArrayXd bend_x_, bend_y_, bend_z_;  // bending forces per node, only when EI > 0
  Eigen::ArrayXd bed_x_, bed_y_, bed_z_;     // on a bathymetry: contact (and bending) forces per node
  Eigen::ArrayXd wz_bed_;  // node heights for the waves: none below the waves' seabed (-depth) nor above the surface
  Eigen::ArrayXd wet_;  // wet fraction per node (0..N), valid while surfaced_
  Eigen::ArrayXd eta_;  // the surface's height over each node (0..N; +inf: wholly wet), valid while surfaced_
  env::WaveSites waves_;  // each node's cached wave kinematics (0..N)
  EndLoad end_a_, end_b_;
};

}  // namespace moorfarm::model
