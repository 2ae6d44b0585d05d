#include "parallel/Partition.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/Error.hpp"

namespace moorfarm::parallel {

using model::PointKind;
using model::RodKind;

namespace {

/// Union-find over the objects that can carry lines: platforms, bodies, points, rods.
struct Groups {
  std::vector<int> parent;
  explicit Groups(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the lower index represents
  }
};

}  // namespace

std::vector<Cluster> findClusters(const system::FarmSpec& spec, std::vector<int>* far_cluster) {
  // Items: platforms [0, P), bodies [P, P + B), points, rods. Seeds are platforms and bodies.
  const int P = static_cast<int>(spec.platforms.size()), B = static_cast<int>(spec.bodies.size());
  const int N = static_cast<int>(spec.points.size()), R = static_cast<int>(spec.rods.size());
  const int point0 = P + B, rod0 = point0 + N;
  auto isSeed = [&](int item) { return item < point0; };
  // The item a point hangs from: its platform, body or rod; a free point itself; none for an anchor.
  auto itemOfPoint = [&](int p) {
    const model::Point& pt = spec.points[p];
    switch (pt.kind) {
      case PointKind::Coupled: return pt.platform;
      case PointKind::Body: return P + pt.body;
      case PointKind::Rod: return rod0 + pt.rod;
      case PointKind::Free: return point0 + p;
      default: return -1;
    }
  };
  Groups g(rod0 + R);
  // A body pinned to a platform belongs to it; a rod held by a platform or a body too.
  for (int b = 0; b < B; ++b)
    if (spec.bodies[b].pin_platform >= 0) g.join(P + b, spec.bodies[b].pin_platform);
  for (int r = 0; r < R; ++r) {
    if (spec.rods[r].body >= 0) g.join(rod0 + r, P + spec.rods[r].body);
    if (spec.rods[r].platform >= 0) g.join(rod0 + r, spec.rods[r].platform);
  }
  // Lines join free objects into assemblies, never two seeds.
  auto rootSeed = [&](int item) { return isSeed(g.find(item)); };
  for (const auto& l : spec.lines) {
    const int a = itemOfPoint(l.end_a), b = itemOfPoint(l.end_b);
    if (a < 0 || b < 0) continue;
    if (rootSeed(a) && rootSeed(b)) continue;  // a shared line between clusters
    if (rootSeed(a) || rootSeed(b)) continue;  // an assembly meets a seed: decided below
    g.join(a, b);
  }
  // Each assembly joins the lowest seed it touches through a line.
  std::vector<int> seed_of(rod0 + R, -1);
  for (const auto& l : spec.lines) {
    const int a = itemOfPoint(l.end_a), b = itemOfPoint(l.end_b);
    if (a < 0 || b < 0) continue;
    const int ra = g.find(a), rb = g.find(b);
    if (isSeed(ra) == isSeed(rb)) continue;
    const int seed = isSeed(ra) ? ra : rb, other = isSeed(ra) ? rb : ra;
    if (seed_of[other] < 0 || seed < seed_of[other]) seed_of[other] = seed;
  }
  // Cluster of every item.
  std::vector<int> cluster_of_root(rod0 + R, -1);
  std::vector<Cluster> clusters;
  auto clusterOf = [&](int item) {
    int root = g.find(item);
    if (!isSeed(root) && seed_of[root] >= 0) root = seed_of[root];
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = static_cast<int>(clusters.size());
      Cluster c;
      if (root < P) {
        c.name = spec.platforms[root].name;
        c.x = spec.platforms[root].origin.x(), c.y = spec.platforms[root].origin.y();
      } else if (root < point0) {
        c.name = spec.bodies[root - P].name;
        c.x = spec.bodies[root - P].position.x(), c.y = spec.bodies[root - P].position.y();
      } else if (root < rod0) {
        c.name = spec.points[root - point0].name;
        c.x = spec.points[root - point0].position.x(), c.y = spec.points[root - point0].position.y();
      } else {
        c.name = spec.rods[root - rod0].name;
        c.x = spec.rods[root - rod0].end_a.x(), c.y = spec.rods[root - rod0].end_a.y();
      }
      clusters.push_back(c);
    }
    return cluster_of_root[root];
  };
  // Seeds first, in order, so cluster numbers follow platforms then bodies.
  for (int s = 0; s < point0; ++s) clusterOf(s);
  for (int b = 0; b < B; ++b) clusters[clusterOf(P + b)].bodies.push_back(b);
  for (int r = 0; r < R; ++r) clusters[clusterOf(rod0 + r)].rods.push_back(r);
  for (int q = 0; q < N; ++q)
    if (spec.points[q].kind == PointKind::Free && !spec.points[q].dormant) clusters[clusterOf(point0 + q)].points.push_back(q);
  if (clusters.empty()) {  // nothing but lines between anchors
    Cluster c;
    c.name = "farm";
    clusters.push_back(c);
  }
  for (int k = 0; k < static_cast<int>(spec.lines.size()); ++k) {
    const auto& l = spec.lines[k];
    const int a = itemOfPoint(l.end_a), b = itemOfPoint(l.end_b);
    const int ca = a >= 0 ? clusterOf(a) : -1, cb = b >= 0 ? clusterOf(b) : -1;
    const int owner = ca >= 0 ? ca : cb >= 0 ? cb : 0;  // a line between two anchors: cluster 0
    clusters.at(owner).lines.push_back(k);
    if (far_cluster) far_cluster->push_back(ca >= 0 && cb >= 0 && ca != cb ? cb : -1);
  }
  for (auto& c : clusters) {
    for (int k : c.lines) c.work += spec.lines[k].segments + 1;
    c.work += kRodWork * c.rods.size() + kBodyWork * c.bodies.size();
  }
  return clusters;
}

namespace {

/// Recursive coordinate bisection: split `ids` (clusters) over ranks [first, first + count),
/// along the longer extent, where the cumulative work reaches the share of the first half.
void bisect(const std::vector<Cluster>& cs, std::vector<int> ids, int first, int count, std::vector<int>& rank) {
  if (count == 1) {
    for (int i : ids) rank[i] = first;
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, total = 0.0;
  for (int i : ids) {
    x0 = std::min(x0, cs[i].x), x1 = std::max(x1, cs[i].x);
    y0 = std::min(y0, cs[i].y), y1 = std::max(y1, cs[i].y);
    total += cs[i].work;
  }
  const bool along_x = x1 - x0 >= y1 - y0;
  std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
    const double pa = along_x ? cs[a].x : cs[a].y, pb = along_x ? cs[b].x : cs[b].y;
    return pa < pb;  // stable: equal positions keep cluster order
  });
  const int left = count / 2;
  const double target = total * left / count;
  // Cut after the cluster that brings the running work closest to the target, leaving at
  // least `left` clusters on the left and count - left on the right.
  std::size_t cut = left;
  double run = 0.0, best = 1e300;
  for (std::size_t j = 0; j + 1 < ids.size(); ++j) {
    run += cs[ids[j]].work;
    const std::size_t n_left = j + 1;
    if (n_left < static_cast<std::size_t>(left) || ids.size() - n_left < static_cast<std::size_t>(count - left)) continue;
    if (std::abs(run - target) < best) best = std::abs(run - target), cut = n_left;
  }
  bisect(cs, std::vector<int>(ids.begin(), ids.begin() + cut), first, left, rank);
  bisect(cs, std::vector<int>(ids.begin() + cut, ids.end()), first + left, count - left, rank);
}

}  // namespace

Partition partitionFarm(const system::FarmSpec& spec, int ranks) {
  Partition p;
  p.ranks = ranks;
  std::vector<int> far_cluster;
  p.clusters = findClusters(spec, &far_cluster);
  const int nc = static_cast<int>(p.clusters.size());
  if (ranks < 1) throw InputError("partition: the number of ranks must be at least 1, not " + std::to_string(ranks));
  if (ranks > nc) {
    throw InputError(spec.source + ": the farm has " + std::to_string(nc) + " mooring cluster" + (nc == 1 ? "" : "s") +
                     " (a platform or body with what hangs only from it); it cannot be split over " +
                     std::to_string(ranks) + " ranks: use at most " + std::to_string(nc));
  }
  p.cluster_rank.assign(nc, 0);
  std::vector<int> all(nc);
  std::iota(all.begin(), all.end(), 0);
  bisect(p.clusters, all, 0, ranks, p.cluster_rank);

  p.line_rank.assign(spec.lines.size(), -1);
  p.body_rank.assign(spec.bodies.size(), -1);
  p.rod_rank.assign(spec.rods.size(), -1);
  p.point_rank.assign(spec.points.size(), -1);
  p.rank_work.assign(ranks, 0.0);
  for (int c = 0; c < nc; ++c) {
    const int r = p.cluster_rank[c];
    p.rank_work[r] += p.clusters[c].work;
    for (int k : p.clusters[c].lines) p.line_rank[k] = r;
    for (int b : p.clusters[c].bodies) p.body_rank[b] = r;
    for (int k : p.clusters[c].rods) p.rod_rank[k] = r;
  }
  // Points: a free point with its cluster; a body or rod point with its body or rod; an anchor
  // or a coupled fairlead with the owner of its first line (it reports their loads). Points
  // of failures and breaks: with the failing point, or the line.
  std::vector<std::vector<int>> lines_at(spec.points.size());
  for (int k = 0; k < static_cast<int>(spec.lines.size()); ++k) {
    lines_at[spec.lines[k].end_a].push_back(k);
    lines_at[spec.lines[k].end_b].push_back(k);
  }
  for (int c = 0; c < nc; ++c)
    for (int q : p.clusters[c].points) p.point_rank[q] = p.cluster_rank[c];
  for (int q = 0; q < static_cast<int>(spec.points.size()); ++q) {
    const model::Point& pt = spec.points[q];
    int r = p.point_rank[q];
    if (pt.kind == PointKind::Body) r = p.body_rank[pt.body];
    else if (pt.kind == PointKind::Rod) r = p.rod_rank[pt.rod];
    if (r < 0 && !lines_at[q].empty()) r = p.line_rank[lines_at[q].front()];
    p.point_rank[q] = r;
  }
  for (const auto& f : spec.failures) {
    for (std::size_t j = 0; j < f.new_points.size(); ++j)
      p.point_rank[f.new_points[j]] = f.joined ? p.point_rank[f.point] : p.line_rank[f.lines[j]];
  }
  for (int k = 0; k < static_cast<int>(spec.lines.size()); ++k)
    for (int q : spec.lines[k].break_points) p.point_rank[q] = p.line_rank[k];
  for (int& r : p.point_rank)
    if (r < 0) r = 0;  // a point with no lines: reported by rank 0
  // Shared lines and the cut.
  for (int k = 0; k < static_cast<int>(spec.lines.size()); ++k) {
    if (far_cluster[k] < 0) continue;
    ++p.shared_lines;
    if (p.cluster_rank[far_cluster[k]] != p.line_rank[k]) ++p.cut_lines;
  }
  return p;
}

double Partition::imbalance() const {
  double mean = 0.0, peak = 0.0;
  for (double w : rank_work) mean += w / rank_work.size(), peak = std::max(peak, w);
  return mean > 0.0 ? peak / mean : 1.0;
}

std::string describe(const Partition& p, const system::FarmSpec& spec) {
  std::ostringstream o;
  o << spec.source << ": " << p.clusters.size() << " clusters, " << spec.lines.size() << " lines ("
    << p.shared_lines << " shared), " << p.ranks << " ranks\n";
  double total = 0.0;
  for (double w : p.rank_work) total += w;
  const int shown = p.ranks <= 16 ? p.ranks : 8;  // a long list: the first few, then the summary
  for (int r = 0; r < shown; ++r) {
    std::string names;
    int count = 0;
    for (std::size_t c = 0; c < p.clusters.size(); ++c)
      if (p.cluster_rank[c] == r) {
        ++count;
        if (count <= 8) names += (names.empty() ? "" : " ") + p.clusters[c].name;
      }
    if (count > 8) names += " ...";
    char share[96];
    std::snprintf(share, sizeof share, "work %.0f (%.1f %%)", p.rank_work[r], 100.0 * p.rank_work[r] / total);
    o << "  rank " << r << ": " << count << (count == 1 ? " cluster, " : " clusters, ") << share << ": " << names << "\n";
  }
  if (shown < p.ranks) {
    const auto [lo, hi] = std::minmax_element(p.rank_work.begin(), p.rank_work.end());
    char more[128];
    std::snprintf(more, sizeof more, "  ... %d more ranks; work per rank from %.0f to %.0f\n", p.ranks - shown, *lo, *hi);
    o << more;
  }
  char balance[64];
  std::snprintf(balance, sizeof balance, "%.3f", p.imbalance());
  o << "  balance: largest rank work / mean = " << balance << "\n";
  o << "  cut: " << p.cut_lines << " of " << p.shared_lines << " shared lines join clusters on different ranks\n";
  return o.str();
}

}  // namespace moorfarm::parallel
