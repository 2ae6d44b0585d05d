#pragma once
// The spatial side of solver.accuracy: how far a line's segment count moves its end tensions.
//
// For each line type, every line of that type is given twice its segments and the static
// equilibrium solved again; each line's relative change in its two end tensions at rest,
//   d = || (T_a, T_b)_2N - (T_a, T_b)_N ||_2 / || (T_a, T_b)_2N ||_2,
// gives the error of its N segments by Richardson extrapolation with order 2 (the lumped-mass
// line's static shape converges so: on the OC4 chain at 10, 20 and 40 segments the changes
// fall 4.05-fold per doubling), e = d x 4 / 3. Where e is above the target the segment count
// that the order predicts for 80 % of it is suggested. The largest error per line type is
// reported, with its line.
//
// What it does not see: the dynamic part (the wave-frequency response of a line's shape, which
// more segments resolve too) and the time step the extra segments would need; statics only.
#include <string>
#include <vector>

#include "system/FarmSpec.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

struct SegmentEstimate {
  std::string line_type;
  std::string line;       ///< the line of this type with the largest error
  int segments = 0;       ///< its segment count
  double error = 0.0;     ///< estimated relative error of its static end tensions; NaN: not found
  int suggested = 0;      ///< segments for the target (0 when the count meets it)
  std::string note;       ///< why there is no estimate, or empty
};

/// `base`: the farm's system at its static equilibrium (evaluated there); `target`: the relative
/// error asked (solver.accuracy). One static solve per line type, on this process alone.
std::vector<SegmentEstimate> estimateSegments(const system::FarmSpec& spec, const system::System& base, double target);

/// The estimates as `check` prints them (an indented line per line type).
std::string describeSegments(const std::vector<SegmentEstimate>& estimates, double target);

}  // namespace moorfarm::solve
