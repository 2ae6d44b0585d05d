#pragma once
// The batch file (postproc/README.md, "Batch file reference"): one HDF5 file for a whole batch, opened by
// every rank through MPI-IO. Its layout is fixed when the batch starts: a case table, per-case
// summaries, failure events, optional time series, all sized for every case. A case's rows
// are written by the rank that leads its group with independent I/O, its status last; so a
// batch killed at any moment leaves a file that opens, where every case marked finished is
// complete, and `--resume` runs exactly the others. The statistics over the cases and the
// status "complete" are written when the last case is in.
#include <mpi.h>

#include <string>
#include <vector>

#include "batch/CaseSummary.hpp"

namespace moorfarm::batch {

/// What the file holds, fixed when the batch starts.
struct BatchLayout {
  std::string job, farm, digest;
  std::vector<std::string> labels;           ///< per case: what it varies
  std::vector<std::string> overrides;        ///< per case: its overrides, "; "-joined
  std::vector<std::string> parameter_names;  ///< the varied keys
  std::vector<double> parameters;            ///< [case][parameter]; NaN where not a number
  std::vector<std::string> line_names, body_names;
  std::vector<double> line_ends;             ///< [line][end][xyz], as placed before statics [m]
  SeriesChoice series;
  std::vector<double> record_times;          ///< the series' times [s] (empty without series)
};

/// How one case ended, for the case table.
struct CaseOutcome {
  int status = 1;  ///< BatchFile::kDone or kFailed
  std::string error;
  double wall_time = 0.0;  ///< [s]
  int ranks = 1;           ///< the size of the group that ran it
  long steps = 0;
  double t_end = 0.0;      ///< simulated time reached [s]
  int statics_iterations = 0;
  double statics_residual = 0.0;  ///< [m/s^2]
  /// The case whose static solve gave this case's equilibrium: its own index, or an earlier
  /// case of the same group that differs from it only in what statics does not see; -1 when
  /// it had no statics (disabled, or the case failed before them).
  int statics_from = -1;
  /// With solver.accuracy: the pilot's predicted error and the largest error of the in-run
  /// checks (solve::AccuracyCheck; 0 when none ran); both 0 without it.
  double accuracy_predicted = 0.0;
  double accuracy_check_error = 0.0;
};

class BatchFile {
 public:
  static constexpr int kPending = 0, kDone = 1, kFailed = 2;

  /// Start a batch file at `path` (collective). It is built as path + ".partial" and renamed
  /// once its tables are in place, so a batch killed while starting leaves no file at `path`.
  BatchFile(const std::string& path, MPI_Comm comm, const BatchLayout& layout);
  /// Reopen a batch file to resume it (collective). InputError, on every rank, when it is not
  /// a batch file or was written for a different job (`digest`) or number of cases.
  BatchFile(const std::string& path, MPI_Comm comm, const std::string& digest, int cases);
  ~BatchFile();
  BatchFile(const BatchFile&) = delete;
  BatchFile& operator=(const BatchFile&) = delete;

  /// Every case's status as found when the file was opened.
  const std::vector<int>& statusAtOpen() const { return status_; }
  int lines() const { return lines_; }
  int bodies() const { return bodies_; }
  long records() const { return records_; }
  int eventCapacity() const { return event_capacity_; }
  const SeriesChoice& series() const { return series_; }

  /// One case's rows (`summary` null for a failed case), status last. Called by one rank.
  void write(int c, const CaseOutcome& outcome, const CaseSummary* summary);
  /// Time spent in write() on this rank [s].
  double secondsWriting() const { return seconds_; }

  /// Close (collective); then rank 0 writes /statistics and the status ("complete" when every
  /// case is in) into a copy of the file, PATH.statistics.partial, renamed over it once
  /// closed: a batch killed at any moment of it leaves the file as it was, every finished case
  /// in, or the finished one. Returns the statistics' case counts (done, failed) on every rank.
  std::pair<int, int> finish();
  /// Has a batch file been left that HDF5 could not close (its writes failed)? See
  /// io::ResultWriter::abandonedFile.
  static bool abandonedFile() { return abandoned_; }

 private:
  void openDatasets();
  void closeAll();
  void writeLayout(const BatchLayout& layout, bool writer);  // the new file's tables, then closed
  static inline bool abandoned_ = false;
  void writeRow(const char* name, int c, const void* data, long long memtype);

  std::string path_;
  MPI_Comm comm_;
  int rank_ = 0;
  long long file_ = -1;  // hid_t
  int cases_ = 0, lines_ = 0, bodies_ = 0, event_capacity_ = 0;
  long records_ = 0;
  SeriesChoice series_;
  std::vector<int> status_;
  std::vector<std::pair<std::string, long long>> dsets_;  // name, hid_t
  double seconds_ = 0.0;
};

}  // namespace moorfarm::batch
