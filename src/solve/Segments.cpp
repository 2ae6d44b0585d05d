#include "solve/Segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solve/Simulation.hpp"

namespace moorfarm::solve {

std::vector<SegmentEstimate> estimateSegments(const system::FarmSpec& spec, const system::System& base, double target) {
  std::vector<SegmentEstimate> out;
  const int lines = static_cast<int>(spec.lines.size());
  for (int type = 0; type < static_cast<int>(spec.line_types.size()); ++type) {
    system::FarmSpec fine = spec;
    bool used = false;
    for (auto& l : fine.lines)
      if (l.type == type) l.segments *= 2, used = true;
    if (!used) continue;
    SegmentEstimate e;
    e.line_type = spec.line_types[type].name;
    e.error = std::numeric_limits<double>::quiet_NaN();
    system::System sys(fine);
    VecX x = sys.initialState();
    const StaticsResult r = solveStatics(sys, x, fine.statics, nullptr);
    if (!r.converged) {
      e.note = "no equilibrium at twice the segments (residual " + std::to_string(r.residual) + " m/s^2)";
      out.push_back(e);
      continue;
    }
    VecX d(x.size());
    sys.rhs(0.0, x, d);
    for (int k = 0; k < lines; ++k) {
      if (spec.lines[k].type != type) continue;
      const double a = sys.reportedTension(k, false), b = sys.reportedTension(k, true);
      const double da = a - base.reportedTension(k, false), db = b - base.reportedTension(k, true);
      const double ref = std::hypot(a, b);
      if (!(ref > 0.0)) continue;
      const double err = std::hypot(da, db) / ref * 4.0 / 3.0;  // Richardson, order 2
      if (e.line.empty() || err > e.error) {
        e.error = err;
        e.line = spec.lines[k].name;
        e.segments = spec.lines[k].segments;
      }
    }
    if (e.line.empty()) e.note = "no line of this type carries tension at rest";
    else if (e.error > target)
      e.suggested = static_cast<int>(std::ceil(e.segments * std::sqrt(e.error / (0.8 * target)) - 1e-9));
    out.push_back(e);
  }
  return out;
}

std::string describeSegments(const std::vector<SegmentEstimate>& estimates, double target) {
  std::ostringstream m;
  m << "segments: static end tensions at twice each line type's segments (order 2; statics only, the "
       "dynamic response not counted):";
  for (const SegmentEstimate& e : estimates) {
    m << "\n    " << e.line_type << ": ";
    if (!e.note.empty()) {
      m << e.note;
      continue;
    }
    m << e.segments << " segments, error " << e.error << " (line " << e.line << ")";
    if (e.suggested > 0) m << ", above the target " << target << ": about " << e.suggested << " segments would meet it";
    else m << ", meets the target " << target;
  }
  return m.str();
}

}  // namespace moorfarm::solve
