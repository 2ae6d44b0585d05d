#pragma once
// A farm after reading, validation and template expansion: plain structs, SI units, every
// reference resolved to an index. The YAML reader (io) produces it; System builds from it.
#include <limits>
#include <string>
#include <vector>

#include "env/Environment.hpp"
#include "model/Body.hpp"
#include "model/LineType.hpp"
#include "model/Platform.hpp"
#include "model/Point.hpp"
#include "model/Rod.hpp"

namespace moorfarm::system {

struct LineSpec {
  std::string name;
  int type = -1;          ///< index into FarmSpec::line_types
  double length = 0.0;    ///< unstretched length [m]
  int segments = 20;
  int end_a = -1;         ///< index into FarmSpec::points (end A: node 0, conventionally the anchor)
  int end_b = -1;         ///< index into FarmSpec::points
  /// With breaking on and a breaking strength for the type: the two dormant free points a
  /// break creates (the first alone for a break at an end; both for a mid-line split).
  std::vector<int> break_points;
  /// With EI, an end on a rod end is clamped to the rod's axis (the bending moment passes into
  /// the rod) unless this is set: then it is pinned like every other end.
  bool rod_ends_pinned = false;
  /// At a joint (a zero-length rod; Point::joint): +1 where the line is at the rod's end B (it
  /// leaves the joint along the joint's axis), -1 at its end A (against it), 0 elsewhere.
  int joint_side_a = 0, joint_side_b = 0;
  /// A Syrope rope's history (model::Line::setRopeHistory): its segments' largest mean tension
  /// before the run [N], and their mean tension at the start (< 0: the static solve's).
  double rope_tmax0 = 0.0, rope_tmean0 = -1.0;
  /// The unstretched length's rate of change from the start [m/s] (a winch; negative hauls in).
  double length_rate = 0.0;
};

/// Failures from the line types' breaking strengths: a line breaks where its tension first
/// exceeds scale x breaking_strength, at an end (it lets go of the attachment) or mid-line
/// (it splits at that node into two lines, the node's mass shared between the new ends).
struct BreakingSpec {
  bool enabled = false;
  double scale = 1.0;
};

/// A line failure (paper, "failure simulation"): the listed lines let go of `point` at `time`
/// or when the tension any of them puts on it exceeds `tension`, whichever comes first. Each
/// failed end carries on attached to a new massless free point created where the end was.
struct FailureSpec {
  int point = -1;                 ///< index into FarmSpec::points
  std::vector<int> lines;         ///< lines attached to `point` that fail together
  double time = std::numeric_limits<double>::infinity();     ///< [s]
  double tension = std::numeric_limits<double>::infinity();  ///< threshold [N]
  bool joined = true;             ///< lines failing together stay joined by one new point
  /// The dormant free points this failure brings to life: one if joined, else one per line.
  std::vector<int> new_points;
};

struct SolverSpec {
  std::string scheme = "rk2";
  double dt = 0.0;          ///< [s]; 0 means "cfl times the estimated stable step"
  double cfl = 0.5;         ///< fraction of the estimated stable step, used when dt is 0
  double dt_margin = 1.0;   ///< a dt above dt_margin x estimate is refused (unless forced)
  /// A given dt above dt_margin x estimate: refused (false), or shortened to it (true; an
  /// imported MoorDyn deck's dtM, the largest step MoorDyn takes).
  bool shorten_above_limit = false;
  /// The step may shorten during the run (when a failure or a new seabed contact lowers the
  /// limit): one the farm did not fix, from cfl or accuracy, or a dt given as a largest step.
  bool stepMayShorten() const { return !(dt > 0.0) || shorten_above_limit; }
  double duration = 60.0;   ///< simulated time [s]
  /// Relative L2 error in line-end tensions the run may have; 0: none asked, scheme and dt as
  /// given. With it the pilot (solve/Accuracy.hpp) chooses the scheme (among all, or only
  /// `scheme` when the farm names one) and dt.
  double accuracy = 0.0;
  double accuracy_window = 0.0;  ///< the pilot's window [s]; 0: solve::defaultAccuracyWindow
  /// With accuracy: the share of the run's evaluations the in-run checks (solve::AccuracyCheck)
  /// may use; 0: none.
  double accuracy_checks = 0.1;
  bool scheme_given = false;     ///< the farm names solver.scheme
};

struct StaticsSpec {
  bool enabled = true;
  double tolerance = 1.0e-4;   ///< largest residual node acceleration accepted [m/s^2]
  int max_iterations = 500000; ///< pseudo-time steps before giving up
  double cfl = 0.3;            ///< pseudo-time step as a fraction of the estimated stable step
  bool relax_masses = true;    ///< bodies relax with scaled-down masses (System::setRelaxedMasses)
  /// Not converged in max_iterations: an error (false), or the dynamics start from the
  /// solve's last shapes at rest, said in the log and the result (true; an imported MoorDyn
  /// deck, whose initial solve stops after TmaxIC and goes on).
  bool start_unconverged = false;
};

struct OutputSpec {
  double interval = 1.0;          ///< [s]
  bool points = true;             ///< /points/position and /points/force
  bool node_positions = false;    ///< /lines/node_position
  bool segment_tensions = false;  ///< /lines/segment_tension
};

struct FarmSpec {
  std::string source;  ///< the file it came from, for messages
  std::vector<std::string> warnings;  ///< what reading it skipped (an imported deck's MoorDyn-only options)
  std::vector<std::string> inputs;    ///< every file it was read from: itself, includes, tables
  env::Environment environment;
  std::vector<model::LineType> line_types;
  std::vector<model::Platform> platforms;
  std::vector<model::Body> bodies;
  int floating_platforms = 0;  ///< of `bodies`, those a layout placed as floating platforms
  std::vector<model::Rod> rods;  ///< each with two points of kind Rod for its ends
  std::vector<model::Point> points;
  std::vector<LineSpec> lines;
  std::vector<FailureSpec> failures;  ///< in the order failures apply within one step
  BreakingSpec breaking;
  SolverSpec solver;
  StaticsSpec statics;
  OutputSpec output;
};

}  // namespace moorfarm::system
