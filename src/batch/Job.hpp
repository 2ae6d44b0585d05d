#pragma once
// A batch job (jobs/*.yaml): a base farm and what varies, expanded into cases. Each case is
// the farm with a list of `--set` overrides: the job's common ones, one entry of the matrix
// (the product of its lists, the first key varying slowest), and, for Monte Carlo, values
// drawn from stated distributions. A case's random draws come from a stream seeded by the
// master seed and the case's own number, so they do not depend on how many ranks run the
// batch, in which order cases run, or how many cases follow.
#include <cstdint>
#include <utility>
#include <string>
#include <vector>

#include "batch/CaseSummary.hpp"

namespace moorfarm::batch {

struct Case {
  int index = 0;                       ///< 0-based, in job order
  std::vector<std::string> overrides;  ///< KEY=VALUE, the job's common ones first
  std::string label;                   ///< what this case varies, for tables and messages
  /// The matrix and Monte Carlo keys with this case's values, in job order.
  std::vector<std::pair<std::string, std::string>> varied;
};

struct Job {
  std::string source;  ///< the job file
  std::string farm;    ///< the base farm, as a path relative to the working directory
  std::vector<Case> cases;
  /// The time series every case keeps (job key `series`; none by default).
  SeriesChoice series;
  /// Ranks that run one case (job key `ranks_per_case`); 0 = chosen from the farm and the ranks.
  int ranks_per_case = 0;
  /// A digest of the job file, the farm file and every case's overrides (16 hex digits): a
  /// batch file is resumed only by the job that wrote it.
  std::string digest;
  /// Where case c's overrides come from, for messages: "JOB.yaml, case c".
  std::string caseOrigin(int c) const { return source + ", case " + std::to_string(c); }
};

/// Read and expand a job file; InputError names file, line, key and what is allowed.
/// `extra` (`moorfarm batch --set`) applies to every case, after the job's `set` and before
/// the matrix and Monte Carlo values.
Job readJob(const std::string& path, const std::vector<std::string>& extra = {});

/// The uniform number in [0, 1) that draw `k` of case `c` uses under `seed` (splitmix64 of a
/// key made of the three; the top 53 bits).
double uniformDraw(std::uint64_t seed, int c, int k);

}  // namespace moorfarm::batch
