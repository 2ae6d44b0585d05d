// parallel/WorkQueue in process, on every rank of an mpirun (ctest runs it at 3 ranks; any
// count works): the batch's groups, its work queue and the collectives of Comm.
#include <gtest/gtest.h>

#include <vector>

#include "parallel/WorkQueue.hpp"

using moorfarm::parallel::Comm;
using moorfarm::parallel::WorkQueue;

TEST(Comm, SplitsIntoGroupsOfConsecutiveRanksTheLastOneSmaller) {
  const Comm world(MPI_COMM_WORLD);
  for (int per = 1; per <= world.size(); ++per) {
    const Comm group = world.split(per);
    const int first = world.rank() / per * per;
    const int expected = std::min(per, world.size() - first);
    EXPECT_EQ(group.size(), expected) << "groups of " << per;
    EXPECT_EQ(group.rank(), world.rank() - first) << "groups of " << per;
    // The group's rank 0 is the first world rank of the group: its broadcast says so.
    EXPECT_EQ(group.broadcast(world.rank()), first) << "groups of " << per;
  }
}

TEST(Comm, ReducesAndBroadcastsEveryRanksValue) {
  const Comm world(MPI_COMM_WORLD);
  const int n = world.size(), r = world.rank();
  EXPECT_EQ(world.sum(r + 1), n * (n + 1) / 2);
  EXPECT_EQ(world.max(-1.5 * r), 0.0);
  EXPECT_EQ(world.max(2.0 * r), 2.0 * (n - 1));
  EXPECT_EQ(world.broadcast(r == 0 ? 7L : -1L), 7L);
  EXPECT_EQ(world.broadcast(r == 0 ? 0.25 : -1.0), 0.25);
  int values[3] = {r, 2 * r, 3 * r};
  if (r == 0) values[0] = 11, values[1] = 12, values[2] = 13;
  world.broadcast(values, 3);
  EXPECT_EQ(values[0] + values[1] + values[2], 36);
  // Onto rank 0: element by element; the others keep their own values.
  double worst[2] = {1.0 * r, -1.0 * r};
  long total[2] = {r, 1};
  std::vector<double> sum{1.0, 0.5 * r}, low{10.0 - r, 3.0};
  world.maxOnRoot(worst, 2);
  world.sumOnRoot(total, 2);
  world.sumOnRoot(sum);
  world.minOnRoot(low);
  if (r == 0) {
    EXPECT_EQ(worst[0], n - 1.0);
    EXPECT_EQ(worst[1], 0.0);
    EXPECT_EQ(total[0], n * (n - 1) / 2);
    EXPECT_EQ(total[1], n);
    EXPECT_EQ(sum[0], 1.0 * n);
    EXPECT_EQ(sum[1], 0.25 * n * (n - 1));
    EXPECT_EQ(low[0], 10.0 - (n - 1));
    EXPECT_EQ(low[1], 3.0);
  } else {
    EXPECT_EQ(worst[0], 1.0 * r);
    EXPECT_EQ(total[0], r);
    EXPECT_EQ(low[0], 10.0 - r);
  }
}

TEST(WorkQueue, HandsEachItemToExactlyOneGroupAndCountsTheOutcomes) {
  // As the batch uses it: groups take items until past the count; an item is "failed" when
  // it is a multiple of 3. Every rank of a group must see the same items, every item must be
  // taken once over all groups, and the counts must add up.
  const Comm world(MPI_COMM_WORLD);
  const long items = 25;
  for (int per = 1; per <= world.size(); ++per) {
    const Comm group = world.split(per);
    std::vector<double> taken(items, 0.0);  // by this rank's group, counted on its rank 0
    long seen_sum = 0;
    {
      WorkQueue queue(world);
      for (;;) {
        const long k = queue.next(group);
        if (k >= items) break;
        seen_sum += k;
        if (group.rank() == 0) {
          taken[k] += 1.0;
          queue.finished(k % 3 != 0);
        }
      }
      world.barrier();  // every group done before the counts are read
      EXPECT_EQ(queue.done() + queue.failed(), items) << "groups of " << per;
      EXPECT_EQ(queue.failed(), (items + 2) / 3) << "groups of " << per;
    }
    // The same items on every rank of a group.
    EXPECT_EQ(group.broadcast(seen_sum), seen_sum) << "groups of " << per;
    world.sumOnRoot(taken);
    if (world.rank() == 0)
      for (long k = 0; k < items; ++k) EXPECT_EQ(taken[k], 1.0) << "item " << k << ", groups of " << per;
  }
}
