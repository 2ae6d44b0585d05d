#pragma once
// The result file (postproc/README.md, "Result file reference"): one HDF5 file written through MPI-IO, with
// time-major global datasets that every rank fills by hyperslab. Records are buffered in memory
// and written in blocks of 64 records or every 30 s of wall time, whichever comes first; the
// file is built as PATH.partial, flushed and renamed to PATH before statics, and flushed after
// each block, so a run that dies
// leaves a file that opens, whose `status` attribute says it did not finish. A write that fails
// throws OutputError naming what it ran into, and every HDF5 handle is closed on every path.
#include <mpi.h>

#include <string>
#include <vector>

#include "io/Xdmf.hpp"
#include "solve/Simulation.hpp"
#include "system/FarmSpec.hpp"

namespace moorfarm::io {

class ResultWriter final : public solve::Observer {
 public:
  /// Creates (truncates) `path`; status is "running" until finish(). Collective over comm.
  ResultWriter(const std::string& path, MPI_Comm comm, const system::System& sys,
               const system::OutputSpec& output, int records_per_block = 64);
  ~ResultWriter() override;
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  void record(double t, const system::System& sys) override;
  /// Queue a failure for /events (written with the next block).
  void event(const system::FailureEvent& e, const system::System& sys) override;
  /// A root attribute (string), e.g. the input file or the scheme. Collective.
  void setAttribute(const std::string& name, const std::string& value);
  void setAttribute(const std::string& name, double value);
  /// Write what is buffered, set `status` (e.g. "complete", or "failed: reason") and close.
  /// Closed even when a write fails (then OutputError; the status set to say so if it can be).
  void finish(const std::string& status);
  /// Write the attributes set so far to the file now (collective): after statics.
  void checkpoint();
  /// Wall time between flushes of the records at most [s] (besides every block of records).
  static constexpr double kFlushSeconds = 30.0;
  long recordsWritten() const { return written_ + static_cast<long>(time_.size()); }
  /// The bytes `records` records of `sys` take in the file, with what `output` asks for (the
  /// names, attributes and chunk indices add some kilobytes more). `run` refuses to start when
  /// the output's file system has less free space than this; `check` prints it.
  static double estimateBytes(const system::System& sys, const system::OutputSpec& output, long records);
  /// Has a writer left a file HDF5 could not close (its writes failed)? HDF5 1.10 crashes
  /// closing such a file when MPI_Finalize shuts it down: main then leaves without finalizing.
  static bool abandonedFile() { return abandoned_; }
  /// Refuse (OutputError) a run whose `bytes` of results the file system of `path` cannot hold
  /// (rank 0's view of it; collective over comm).
  static void requireSpace(const std::string& path, double bytes, long records, MPI_Comm comm);
  /// Time spent recording and writing so far [s].
  double secondsWriting() const { return seconds_; }

 private:
  /// Runs (first index, count) along a dataset's object axis that this rank writes.
  using Runs = std::vector<std::pair<unsigned long long, unsigned long long>>;
  struct Channel {
    long long dset = -1;         // hid_t
    std::vector<unsigned long long> shape;  // per-record shape (without the time axis)
    std::size_t per_row = 1;     // values per object row
    Runs runs;                   // this rank's rows; for /time (no object axis) one run = rank 0 writes
    std::vector<double> buffer;
  };
  void addChannel(Channel& ch, const std::string& name, std::vector<unsigned long long> shape,
                  const char* units, const char* description, Runs runs);
  void layout(const system::System& sys);  // the constructor's groups, datasets and names
  void flush();
  void closeAll() noexcept;  // every HDF5 handle still open, once
  /// Rethrows the HDF5 failure being handled as OutputError naming the file and what the
  /// write ran into (errno, else the file system's state).
  [[noreturn]] void writeFailed(const std::exception& e, int err) const;
  void writeNames(const std::string& name, const std::vector<std::string>& names);
  /// An integer dataset written at layout: `columns` > 1 makes it [values / columns, columns].
  void writeIndex(const std::string& name, const std::vector<long long>& values, const char* description,
                  int columns = 1);

  MPI_Comm comm_;
  std::string path_;
  unsigned long long inode_ = 0, device_ = 0;  // the file created (a removed or replaced file is reported)
  int rank_ = 0;
  double last_flush_ = 0.0;  // MPI_Wtime of the last flush (rank 0 decides when the next is due)
  long long file_ = -1;  // hid_t
  long long xfer_ = -1;
  const system::OutputSpec output_;
  int block_;
  long written_ = 0;
  double seconds_ = 0.0;
  bool open_ = false;
  bool broken_ = false;
  XdmfContent xdmf_;  // rank 0: what the XDMF beside the file describes  // a write failed: nothing more is written but the status
  static inline bool abandoned_ = false;
  std::vector<double> time_;
  struct EventRow {
    double time;
    char cause[16];
    char point[64];
    char line[64];
    char new_point[128];
    double tension;
  };
  std::vector<EventRow> events_;
  long events_written_ = 0;
  long long events_dset_ = -1, events_type_ = -1;
  Channel time_ch_, tension_a_, tension_b_, point_pos_, point_force_, node_pos_, seg_tension_;
  Channel body_pose_, body_velocity_, body_force_, body_rotor_;
  Channel rod_ends_, rod_velocity_, rod_load_, wave_elevation_;
};

}  // namespace moorfarm::io
