#pragma once
// The object graph one rank integrates: platforms -> points -> lines, and the layout of the one
// contiguous state vector the integrator owns. rhs() runs kinematics top-down (platforms move
// coupled points, points move line ends) and forces bottom-up (line ends load points).
#include <memory>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "model/Line.hpp"
#include "system/FarmSpec.hpp"

namespace moorfarm::system {

struct Attachment {
  int line;
  bool end_b;
};

/// One line end letting go of its attachment (an entry of the result file's /events table).
struct FailureEvent {
  double time;        ///< [s]
  int failure;        ///< index into FarmSpec::failures
  int point;          ///< the point the line let go of
  int line;
  int new_point;      ///< the free point the line end now hangs from
  double tension;     ///< force the line exerted on `point` just before [N]
  const char* cause;  ///< "time" or "tension"
};

class System {
 public:
  explicit System(const FarmSpec& spec);

  int stateSize() const { return state_size_; }
  /// dx/dt at time t. Leaves every object's scratch (tensions, end loads) describing (t, x).
  void rhs(double t, const VecX& x, VecX& dxdt);
  /// The state with every line in its catenary (or straight) shape and everything at rest.
  VecX initialState() const;

  /// One semi-implicit Euler step (velocities first, then positions with the new velocities),
  /// given dxdt = f(x). Used by the static solver's pseudo-time stepping.
  void semiImplicitStep(VecX& x, const VecX& dxdt, double dt) const;
  /// Set every velocity in x to zero.
  void zeroVelocities(VecX& x) const;
  /// Kinetic energy of the state's own DOFs with their isotropic masses [J].
  double kineticEnergy(const VecX& x) const;
  /// Largest acceleration of any DOF node in dxdt [m/s^2].
  double maxAcceleration(const VecX& dxdt) const;

  /// Check every pending failure at the end of a step (time t, state x) and apply those that
  /// trigger, in FarmSpec order; then check again, so a failure that the first one causes at
  /// the same instant is caught too. Applying a failure appends the new free points' states to
  /// x and keeps every other state value exactly. Returns the events in the order applied.
  std::vector<FailureEvent> applyFailures(double t, VecX& x);
  /// True while some failure has not happened yet.
  bool failuresPending() const { return pending_failures_ > 0; }
  /// Line indices attached to point p, in order.
  const std::vector<Attachment>& attachments(int p) const { return point_lines_[p]; }

  /// Which object and node state index i belongs to (for error messages).
  std::string describeStateIndex(int i, int* node) const;

  struct StepEstimate {
    double dt;
    std::string object;
    std::string mechanism;
  };
  /// The scene's characteristic explicit time step: the smallest over lines and free points.
  StepEstimate stableTimeStep() const;

  // Read-outs valid after rhs().
  const std::vector<model::Line>& lines() const { return lines_; }
  const std::vector<model::Point>& points() const { return points_; }
  const std::vector<model::Platform>& platforms() const { return platforms_; }
  /// Magnitude of the force line k exerts on its end A / end B attachment [N].
  double endTension(int line, bool end_b) const;
  Vec3 endForce(int line, bool end_b) const;
  const Vec3& pointPosition(int p) const { return point_r_[p]; }
  /// Net force all attached lines exert on point p [N].
  Vec3 pointForce(int p) const;
  int totalNodes() const { return total_nodes_; }
  const env::Environment& environment() const { return *env_; }

 private:
  std::unique_ptr<env::Environment> env_;  // stable address: lines keep a pointer to it
  std::vector<model::Line> lines_;
  std::vector<model::Point> points_;
  std::vector<model::Platform> platforms_;
  std::vector<int> line_end_a_, line_end_b_;
  std::vector<std::vector<Attachment>> point_lines_;  // ordered by line index, A before B
  std::vector<int> line_offset_, point_offset_;       // -1 for points with no state
  std::vector<int> free_points_;
  std::vector<int> moving_platforms_;  // non-fixed platforms with at least one coupled point
  int state_size_ = 0;
  int total_nodes_ = 0;

  // Failures: definitions, which have happened, and the lines whose end tensions they watch.
  std::vector<FailureSpec> failures_;
  std::vector<bool> failed_;
  int pending_failures_ = 0;
  void setPointKinematics(double t, const VecX& x, int p);
  double attachmentTension(double t, const VecX& x, int point, int line);
  void detach(int line, int from, int to);

  // Scratch per point.
  std::vector<Vec3> point_r_, point_v_, point_a_;
  std::vector<model::Pose> poses_;
};

}  // namespace moorfarm::system
