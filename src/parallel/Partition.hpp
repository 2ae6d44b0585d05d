#pragma once
// The farm's object graph split into mooring clusters and the clusters assigned to ranks.
//
// A cluster is a platform or a free body (a "seed") with everything that hangs only from it:
// its anchor lines, its points and rods. Free points and free rods that lines join together
// (a buoy, a clump weight, the assembly on a shared line) go with the lowest-numbered seed they
// are linked to, or form a cluster of their own when they reach no seed. A line between two
// clusters is a shared line: the cluster of its end A owns it (of end B when end A is an
// anchor), and the other cluster's owner sees it as a ghost.
//
// Clusters go to ranks by recursive coordinate bisection over their positions, weighted by
// their work (line nodes, rods, bodies), which keeps neighbours together and cuts few shared
// lines. Pure computation: no MPI here; every rank computes the same partition.
#include <string>
#include <vector>

#include "system/FarmSpec.hpp"

namespace moorfarm::parallel {

struct Cluster {
  std::string name;  ///< the seed's name, or the first free object's for a seedless cluster
  double x = 0.0, y = 0.0;  ///< where it is [m]
  double work = 0.0;        ///< line nodes, plus a node-equivalent per rod and body
  std::vector<int> lines, points, bodies, rods;  ///< what it owns (indices into the FarmSpec)
};

struct Partition {
  int ranks = 1;
  std::vector<Cluster> clusters;
  std::vector<int> cluster_rank;
  /// Owner rank of every object; -1 for points nobody integrates (fixed points and points
  /// coupled to a prescribed platform, whose kinematics every rank computes itself).
  std::vector<int> line_rank, point_rank, body_rank, rod_rank;
  std::vector<double> rank_work;  ///< summed cluster work per rank
  int shared_lines = 0;           ///< lines between two clusters
  int cut_lines = 0;              ///< shared lines whose two clusters sit on different ranks

  double imbalance() const;  ///< largest rank work over the mean (1 = perfect)
};

/// Node-equivalent work of a rod and a body in the balance (measured by bench_rigid_cost: a
/// body with four rods costs about as much as 150 line nodes).
constexpr double kRodWork = 25.0, kBodyWork = 50.0;

/// The clusters; with `far_cluster`, per line the cluster at its far end when it is shared
/// (its ends in two clusters), else -1.
std::vector<Cluster> findClusters(const system::FarmSpec& spec, std::vector<int>* far_cluster = nullptr);

/// Throws InputError when there are more ranks than clusters.
Partition partitionFarm(const system::FarmSpec& spec, int ranks);

/// The partition as text: per rank its clusters, work and share; the balance and the cut.
std::string describe(const Partition& p, const system::FarmSpec& spec);

}  // namespace moorfarm::parallel
