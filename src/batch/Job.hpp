#pragma once
// A batch job (jobs/*.yaml): a base farm and what varies, expanded into cases. Each case is
// the farm with a list of `--set` overrides: the job's common ones, one entry of the matrix
// (the product of its lists, the first key varying slowest), and, for Monte Carlo, values
// drawn from stated distributions. A case's random draws come from a stream seeded by the
// master seed and the case's own number, so they do not depend on how many ranks run the
// batch, in which order cases run, or how many cases follow.
#include <cstdint>
#include <string>
#include <vector>

namespace moorfarm::batch {

struct Case {
  int index = 0;                       ///< 0-based, in job order
  std::vector<std::string> overrides;  ///< KEY=VALUE, the job's common ones first
  std::string label;                   ///< what this case varies, for tables and messages
};

struct Job {
  std::string source;  ///< the job file
  std::string farm;    ///< the base farm, as a path relative to the working directory
  std::vector<Case> cases;
};

/// Read and expand a job file; InputError names file, line, key and what is allowed.
Job readJob(const std::string& path);

/// The uniform number in [0, 1) that draw `k` of case `c` uses under `seed` (splitmix64 of a
/// key made of the three; the top 53 bits).
double uniformDraw(std::uint64_t seed, int c, int k);

}  // namespace moorfarm::batch
