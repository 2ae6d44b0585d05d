#pragma once
// What a batch keeps of one case: per line and end the largest, mean and standard deviation of
// the tension over the records, per line the smallest clearance of its nodes to the seabed and
// to the water surface, the failure events, and optionally time series of chosen channels.
// Each rank of a case's group summarises the objects it owns; gather() combines the parts on
// the group's rank 0 exactly (every line has one owner; the others contribute zeros, or +inf
// to a minimum), so a case's numbers do not depend on how many ranks ran it.
#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

#include "solve/Simulation.hpp"
#include "system/System.hpp"

namespace moorfarm::batch {

/// The time series a job can ask to keep (job key `series`).
struct SeriesChoice {
  bool line_tension = false;    ///< both end tensions of every line [N]
  bool body_pose = false;       ///< every body's x, y, z, roll, pitch, yaw [m, rad]
  bool wave_elevation = false;  ///< the wave surface above every body's reference point [m]
  bool any() const { return line_tension || body_pose || wave_elevation; }
};

/// A failure as the batch file keeps it.
struct EventRecord {
  double time = 0.0;     ///< [s]
  int line = -1;         ///< reported line index
  int end = -1;          ///< 0 = end A let go, 1 = end B, -1 = split mid-line
  int node = -1;         ///< the split node, -1 at an attachment
  int cause = 0;         ///< 0 time, 1 tension, 2 breaking
  double tension = 0.0;  ///< just before [N]
};
/// Names of EventRecord::cause codes, in code order.
inline const char* const kCauseNames[] = {"time", "tension", "breaking"};

class CaseSummary final : public solve::Observer {
 public:
  CaseSummary(const system::System& sys, SeriesChoice series);

  void record(double t, const system::System& sys) override;
  void event(const system::FailureEvent& e, const system::System& sys) override;
  /// Progress callbacks are forwarded here (the batch's own display), if set.
  std::function<void()> on_progress;
  void progress(const char*, double, const std::string&) override {
    if (on_progress) on_progress();
  }

  /// Combine every rank's part on rank 0 of `group` (collective over group).
  void gather(MPI_Comm group);

  int lines = 0, bodies = 0;
  long records = 0;
  // Per line, end A then end B: index 2 * line + end.
  std::vector<double> tension_max, tension_mean, tension_std;
  std::vector<double> seabed_clearance, surface_clearance;  ///< per line, smallest over records [m]
  std::vector<EventRecord> events;                          ///< in the order they happened
  std::vector<double> time;                                 ///< record times (with series)
  /// [record][line][end], [record][body][6], [record][body]: filled when chosen.
  std::vector<double> series_tension, series_pose, series_elevation;
  const SeriesChoice series;

 private:
  std::vector<double> m2_;  // Welford's sum of squared deviations, per line end
};

}  // namespace moorfarm::batch
