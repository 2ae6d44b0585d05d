#include "parallel/WorkQueue.hpp"

#include <algorithm>

namespace moorfarm::parallel {

Comm::~Comm() {
  if (owned_) MPI_Comm_free(&comm_);
}

int Comm::rank() const {
  int r = 0;
  MPI_Comm_rank(comm_, &r);
  return r;
}

int Comm::size() const {
  int s = 1;
  MPI_Comm_size(comm_, &s);
  return s;
}

Comm Comm::split(int per) const {
  MPI_Comm group;
  MPI_Comm_split(comm_, rank() / per, rank(), &group);
  Comm c(group);
  c.owned_ = true;
  return c;
}

int Comm::broadcast(int value, int root) const {
  MPI_Bcast(&value, 1, MPI_INT, root, comm_);
  return value;
}

long Comm::broadcast(long value, int root) const {
  MPI_Bcast(&value, 1, MPI_LONG, root, comm_);
  return value;
}

double Comm::broadcast(double value, int root) const {
  MPI_Bcast(&value, 1, MPI_DOUBLE, root, comm_);
  return value;
}

void Comm::broadcast(int* values, int n, int root) const { MPI_Bcast(values, n, MPI_INT, root, comm_); }

void Comm::maxOnRoot(double* values, int n) const {
  const bool root = rank() == 0;
  MPI_Reduce(root ? MPI_IN_PLACE : values, values, n, MPI_DOUBLE, MPI_MAX, 0, comm_);
}

void Comm::sumOnRoot(long* values, int n) const {
  const bool root = rank() == 0;
  MPI_Reduce(root ? MPI_IN_PLACE : values, values, n, MPI_LONG, MPI_SUM, 0, comm_);
}

void Comm::sumOnRoot(std::vector<double>& values) const {
  if (values.empty()) return;
  const bool root = rank() == 0;
  MPI_Reduce(root ? MPI_IN_PLACE : values.data(), values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
             0, comm_);
}

void Comm::minOnRoot(std::vector<double>& values) const {
  if (values.empty()) return;
  const bool root = rank() == 0;
  MPI_Reduce(root ? MPI_IN_PLACE : values.data(), values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MIN,
             0, comm_);
}

int Comm::sum(int value) const {
  int total = 0;
  MPI_Allreduce(&value, &total, 1, MPI_INT, MPI_SUM, comm_);
  return total;
}

double Comm::max(double value) const {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return value;
}

void Comm::barrier() const { MPI_Barrier(comm_); }

double Comm::now() { return MPI_Wtime(); }

WorkQueue::WorkQueue(const Comm& world) {
  const int rank = world.rank();
  MPI_Win_allocate(rank == 0 ? 3 * sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, world.handle(), &base_, &win_);
  if (rank == 0) std::fill(base_, base_ + 3, 0L);
  world.barrier();
  MPI_Win_lock_all(0, win_);
}

WorkQueue::~WorkQueue() {
  MPI_Win_unlock_all(win_);
  MPI_Win_free(&win_);
}

long WorkQueue::next(const Comm& group) {
  long k = 0;
  if (group.rank() == 0) k = add(kNext, 1);
  return group.broadcast(k);
}

long WorkQueue::add(int which, long v) {
  long old = 0;
  MPI_Fetch_and_op(&v, &old, MPI_LONG, 0, which, MPI_SUM, win_);
  MPI_Win_flush(0, win_);
  return old;
}

long WorkQueue::read(int which) {
  long v = 0, dummy = 0;
  MPI_Fetch_and_op(&dummy, &v, MPI_LONG, 0, which, MPI_NO_OP, win_);
  MPI_Win_flush(0, win_);
  return v;
}

}  // namespace moorfarm::parallel
