#include "batch/CaseSummary.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "parallel/WorkQueue.hpp"

namespace moorfarm::batch {

CaseSummary::CaseSummary(const system::System& sys, SeriesChoice choice)
    : lines(sys.reportedLines()), bodies(static_cast<int>(sys.bodies().size())), series(choice) {
  tension_max.assign(2 * lines, 0.0);
  tension_mean.assign(2 * lines, 0.0);
  tension_std.assign(2 * lines, 0.0);
  m2_.assign(2 * lines, 0.0);
  seabed_clearance.assign(lines, std::numeric_limits<double>::infinity());
  surface_clearance.assign(lines, std::numeric_limits<double>::infinity());
}

void CaseSummary::record(double t, const system::System& sys) {
  ++records;
  const double n = static_cast<double>(records);
  const double depth = sys.environment().depth;
  const auto& waves = sys.environment().waves;
  if (series.any()) time.push_back(t);
  if (series.line_tension) series_tension.resize(series_tension.size() + 2 * lines, 0.0);
  if (series.body_pose) series_pose.resize(series_pose.size() + 6 * bodies, 0.0);
  if (series.wave_elevation) series_elevation.resize(series_elevation.size() + bodies, 0.0);
  for (int r = 0; r < lines; ++r) {
    if (!sys.ownsLine(sys.pieces(r).front())) continue;
    for (int end = 0; end < 2; ++end) {
      // Welford's update: the mean and the squared deviations in one pass, without the
      // cancellation of a sum of squares.
      const double v = sys.reportedTension(r, end == 1);
      const int i = 2 * r + end;
      tension_max[i] = std::max(tension_max[i], v);
      const double d = v - tension_mean[i];
      tension_mean[i] += d / n;
      m2_[i] += d * (v - tension_mean[i]);
      if (series.line_tension) series_tension[series_tension.size() - 2 * lines + i] = v;
    }
    // Clearances of the nodes between the ends (the ends sit on anchors and fairleads).
    for (int k : sys.pieces(r)) {
      const auto& line = sys.lines()[k];
      for (int j = 1; j < line.segments(); ++j) {
        const Vec3 p = line.nodePosition(j);
        seabed_clearance[r] = std::min(seabed_clearance[r], p.z() + depth);
        const double surface = waves.active() ? waves.elevation(p.x(), p.y(), t) : 0.0;
        surface_clearance[r] = std::min(surface_clearance[r], surface - p.z());
      }
    }
  }
  for (int b = 0; b < bodies; ++b) {
    if (!sys.ownsBody(b)) continue;
    const model::Pose& pose = sys.bodyPose(b);
    if (series.body_pose) {
      const Vec3 a = pose.rollPitchYaw();
      const double pose6[6] = {pose.position.x(), pose.position.y(), pose.position.z(), a.x(), a.y(), a.z()};
      std::copy(pose6, pose6 + 6, series_pose.end() - 6 * bodies + 6 * b);
    }
    if (series.wave_elevation)
      series_elevation[series_elevation.size() - bodies + b] =
          waves.active() ? waves.elevation(pose.position.x(), pose.position.y(), t) : 0.0;
  }
}

void CaseSummary::event(const system::FailureEvent& e, const system::System& sys) {
  // Failures are agreed over the ranks: every rank of the group sees the same events.
  EventRecord r;
  r.time = e.time;
  r.line = e.line;
  r.node = e.node;
  r.tension = e.tension;
  // The failed end now hangs from the new free point.
  if (e.point >= 0) r.end = sys.lineEndPoint(sys.pieces(e.line).back(), true) == e.new_point ? 1 : 0;
  r.cause = 2;  // breaking, unless named otherwise
  for (int k = 0; k < 3; ++k)
    if (std::strcmp(e.cause, kCauseNames[k]) == 0) r.cause = k;
  events.push_back(r);
}

void CaseSummary::gather(MPI_Comm group) {
  const parallel::Comm ranks(group);
  for (std::size_t i = 0; i < tension_std.size(); ++i)
    tension_std[i] = records > 1 ? std::sqrt(m2_[i] / static_cast<double>(records)) : 0.0;
  if (ranks.size() == 1) return;
  auto sum = [&](std::vector<double>& v) { ranks.sumOnRoot(v); };
  auto min = [&](std::vector<double>& v) { ranks.minOnRoot(v); };
  // Exact: each entry is non-zero on its owner only, and x + 0 = x.
  sum(tension_max);
  sum(tension_mean);
  sum(tension_std);
  sum(series_tension);
  sum(series_pose);
  sum(series_elevation);
  min(seabed_clearance);
  min(surface_clearance);
}

}  // namespace moorfarm::batch
