#pragma once
// A batch's ranks in groups and the queue of items (cases) they take from, and the few
// collectives the drivers and writers need besides the Exchange: MPI calls stay in parallel/
// (HDF5's MPI-IO calls take the communicator's handle), and app/Batch.cpp reads as the batch's
// logic (which case, which file, what to log).
#include <mpi.h>

#include <vector>

namespace moorfarm::parallel {

/// A communicator seen from one rank, with the collectives the batch uses. Owns (frees) a
/// communicator it made by split(); a wrapped one stays the caller's.
class Comm {
 public:
  explicit Comm(MPI_Comm comm) : comm_(comm) {}
  ~Comm();
  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;
  Comm(Comm&& other) noexcept : comm_(other.comm_), owned_(other.owned_) { other.owned_ = false; }

  MPI_Comm handle() const { return comm_; }
  int rank() const;
  int size() const;
  /// Consecutive ranks in groups of `per` (the last one smaller when `per` does not divide the
  /// size): this rank's group. Collective.
  Comm split(int per) const;
  /// Root's value on every rank. Collective.
  int broadcast(int value, int root = 0) const;
  long broadcast(long value, int root = 0) const;
  double broadcast(double value, int root = 0) const;
  void broadcast(int* values, int n, int root = 0) const;
  /// The sum or the largest of every rank's value, on every rank. Collective.
  int sum(int value) const;
  double max(double value) const;
  /// Element by element over the ranks, the result on rank 0 only (the others' values are
  /// left as they were). Collective.
  void maxOnRoot(double* values, int n) const;
  void sumOnRoot(long* values, int n) const;
  void sumOnRoot(std::vector<double>& values) const;
  void minOnRoot(std::vector<double>& values) const;
  void barrier() const;
  /// Seconds on this rank's wall clock (MPI_Wtime).
  static double now();

 private:
  MPI_Comm comm_;
  bool owned_ = false;
};

/// The items 0, 1, 2 ... handed out one at a time to groups of ranks, and the counts of those
/// finished and failed: three counters on rank 0 of `world`, read and advanced with one-sided
/// fetch-and-add, so a group takes its next item without waiting for rank 0 to be free.
/// Built and destroyed collectively over `world` (destroy it only when every group is done).
class WorkQueue {
 public:
  explicit WorkQueue(const Comm& world);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  /// The next item for `group`: taken by its rank 0, the same number on every rank of it.
  /// Collective over `group`. Items run past any bound: the caller stops at its own count.
  long next(const Comm& group);
  /// One item finished, well or not (called once per item, by one rank of its group).
  void finished(bool ok) { add(ok ? kDone : kFailed, 1); }
  long done() { return read(kDone); }
  long failed() { return read(kFailed); }

 private:
  enum { kNext = 0, kDone = 1, kFailed = 2 };
  long add(int which, long v);
  long read(int which);
  long* base_ = nullptr;
  MPI_Win win_;
};

}  // namespace moorfarm::parallel
