#pragma once
// Batch statistics over the cases that finished (postproc/README.md, "Batch file reference"): empirical
// exceedance of the largest line tension, the probability of k failed lines, the size of the
// cascades, and how often each line failed. Pure functions of the per-case summaries in case
// order, so they are the same however the batch was run.
#include <vector>

namespace moorfarm::batch {

struct BatchStatistics {
  int done = 0;    ///< cases that finished (the statistics are over these)
  int failed = 0;  ///< cases that did not (diverged, bad input)
  int lines = 0;
  /// Exceedance probability of the i-th smallest value, 1 - i / (done + 1) for i = 1..done
  /// (Weibull plotting positions: unbiased for the exceedance of the i-th order statistic).
  std::vector<double> exceedance;
  /// Per line, the case maxima (over time and both ends) in ascending order: [line][done].
  std::vector<double> line_tension_sorted;
  /// The largest tension of any line in each case, ascending: [done].
  std::vector<double> farm_tension_sorted;
  /// P(exactly k lines failed), k = 0..lines.
  std::vector<double> failures_probability;
  /// Among cases where a line failed: P(k more lines failed after the first), k = 0..lines-1.
  std::vector<double> cascade_probability;
  /// P(line l failed), per line.
  std::vector<double> line_failure_probability;
};

/// `status` per case (1 = finished); `tension_max` [case][line][end]; `line_failed` [case][line]
/// (1 when the line had a failure).
BatchStatistics computeStatistics(const std::vector<int>& status, int lines,
                                  const std::vector<double>& tension_max,
                                  const std::vector<int>& line_failed);

}  // namespace moorfarm::batch
