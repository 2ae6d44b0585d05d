#pragma once
// `moorfarm batch JOB.yaml -o OUT.h5`: the cases of a job on groups of ranks, handed out one
// at a time as groups become free, every result in one batch file (batch/BatchFile.hpp).
#include <mpi.h>

#include <cstdio>
#include <iosfwd>
#include <string>
#include <vector>

namespace moorfarm::app {

struct BatchOptions {
  std::string job;                     ///< job description (YAML)
  std::string output;                  ///< batch file (HDF5)
  std::vector<std::string> overrides;  ///< --set KEY=VALUE, applied to every case
  int ranks_per_case = 0;              ///< 0: the job's ranks_per_case, else chosen
  bool resume = false;                 ///< finish the cases an interrupted batch left
  bool force = false;                  ///< run cases whose dt exceeds the stable estimate
  /// Where rank 0 keeps a live status line, or null for a line per finished case. Under
  /// mpirun only stdout reaches a terminal (stderr is a pipe), so main picks the stream that
  /// is one.
  std::FILE* progress = nullptr;
  bool quiet = false;                  ///< no line per finished case
};

struct BatchSummary {
  int cases = 0;     ///< in the job
  int ran = 0;       ///< by this invocation
  int done = 0;      ///< finished, over the whole batch file
  int failed = 0;    ///< failed, over the whole batch file
  int groups = 0;
  int ranks_per_case = 0;
  double wall = 0.0;             ///< this invocation's case loop [s]
  double seconds_writing = 0.0;  ///< the busiest rank's time writing case rows [s]
};

/// Collective over `world`. Throws InputError (on every rank) for a bad job or an output file
/// that exists without `resume`; a case that fails is recorded as failed and the batch goes on.
BatchSummary runBatch(const BatchOptions& options, MPI_Comm world, std::ostream& log);

/// Ranks per case when the user gives none: one, unless there are fewer cases than ranks; then
/// the ranks are shared out over the cases, at most `clusters` to a case.
int chooseRanksPerCase(int world, int pending, int clusters);

}  // namespace moorfarm::app
