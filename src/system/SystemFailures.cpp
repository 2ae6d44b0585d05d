// System: failures (timed, by tension, by breaking strength), located within the step, and
// what they do to the object graph and the state (a line let go of, a line split at a node).
#include "system/System.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moorfarm::system {

using model::PointKind;

int System::pieceAt(int reported, int point) const {
  for (int k : pieces_[reported])
    if (line_end_a_[k] == point || line_end_b_[k] == point) return k;
  return -1;  // it let go of the point already (a break got there first)
}

void System::detach(int line, int from, int to) {
  auto& list = point_lines_[from];
  const bool end_b = line_end_b_[line] == from;
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const Attachment& a) { return a.line == line && a.end_b == end_b; }),
             list.end());
  (end_b ? line_end_b_ : line_end_a_)[line] = to;
  auto& dest = point_lines_[to];
  dest.push_back({line, end_b});
  std::sort(dest.begin(), dest.end(), [](const Attachment& p, const Attachment& q) {
    return p.line != q.line ? p.line < q.line : (!p.end_b && q.end_b);
  });
}

namespace {

/// How far before a failure's time a step's clock (start + steps x dt) may read and the time
/// count as come: its last-bit rounding.
double clockSlack(double time) { return 1e-9 * std::max(1.0, std::abs(time)); }

}  // namespace

void System::watchedTensions(std::vector<double>& out) {
  // One value per (failure, line) from that line's owner, then the largest per failure.
  std::vector<double>& v = watch_scratch_;
  v.clear();
  for (std::size_t f = 0; f < failures_.size(); ++f) {
    const FailureSpec& fs = failures_[f];
    if (failed_[f] || !std::isfinite(fs.tension)) continue;
    for (int r : fs.lines) {
      const int k = pieceAt(r, fs.point);
      v.push_back(k >= 0 && ownsLine(k) ? endTension(k, line_end_b_[k] == fs.point) : 0.0);
    }
  }
  if (!v.empty()) exchange_->fromOwners(v);
  out.assign(failures_.size(), -std::numeric_limits<double>::infinity());
  std::size_t i = 0;
  for (std::size_t f = 0; f < failures_.size(); ++f) {
    const FailureSpec& fs = failures_[f];
    if (failed_[f] || !std::isfinite(fs.tension)) continue;
    for (std::size_t j = 0; j < fs.lines.size(); ++j) out[f] = std::max(out[f], v[i++]);
  }
}

System::Crossing System::locateFailure(double t0, double t1, const std::vector<double>& before,
                                       const std::vector<double>& after) const {
  Crossing c;
  c.fraction = std::numeric_limits<double>::infinity();
  const double dt = t1 - t0;
  if (!(dt > 0.0) || before.size() != failures_.size() || after.size() != failures_.size()) return Crossing{};
  for (std::size_t f = 0; f < failures_.size(); ++f) {
    if (failed_[f]) continue;
    const FailureSpec& fs = failures_[f];
    double theta = std::numeric_limits<double>::infinity();
    const double slack = clockSlack(fs.time);
    if (fs.time > t0 + slack && fs.time <= t1 + slack) theta = std::min(1.0, (fs.time - t0) / dt);
    if (std::isfinite(fs.tension) && before[f] <= fs.tension && after[f] > fs.tension)
      theta = std::min(theta, (fs.tension - before[f]) / (after[f] - before[f]));
    if (theta < c.fraction) c.fraction = theta, c.failure = static_cast<int>(f);
  }
  if (c.failure < 0) return Crossing{};
  c.fraction = std::clamp(c.fraction, 0.0, 1.0);
  return c;
}

std::vector<FailureEvent> System::applyFailures(double t, VecX& x, VecX& dxdt, int due) {
  // The scratch describes (t, x): rhs() has just run. Find the first pending failure, in
  // order, that triggers; apply it, evaluate again (the topology changed) and look again from
  // the start, so a failure it causes at this same instant is caught too. Timed triggers every
  // rank sees; a tension trigger the owners of the lines see: one logical OR over all ranks
  // (plus a flag for breaking) decides, so every rank applies the same failures in the same
  // order.
  std::vector<FailureEvent> events;
  const int nf = static_cast<int>(failures_.size());
  std::vector<char>& hit = flags_;  // reused: this runs after every step while failures pend
  while (pending_failures_ > 0) {
    hit.assign(nf + 1, 0);
    auto timedAt = [&](const FailureSpec& fs) {
      return t >= fs.time - clockSlack(fs.time);
    };
    auto pieceEnd = [&](const FailureSpec& fs, int r, int* k) {
      *k = pieceAt(r, fs.point);
      return *k >= 0 && line_end_b_[*k] == fs.point;
    };
    for (int f = 0; f < nf; ++f) {
      if (failed_[f]) continue;
      const FailureSpec& fs = failures_[f];
      hit[f] = timedAt(fs) || f == due;
      if (!hit[f] && std::isfinite(fs.tension))
        for (int r : fs.lines) {
          int k;
          const bool end_b = pieceEnd(fs, r, &k);
          if (k >= 0 && ownsLine(k) && endTension(k, end_b) > fs.tension) hit[f] = 1;
        }
    }
    hit[nf] = !breakable_.empty() && firstBreak() >= 0;
    exchange_->anyOf(hit);
    const int f = static_cast<int>(std::find(hit.begin(), hit.begin() + nf, 1) - hit.begin());
    if (f < nf) {
      const FailureSpec& fs = failures_[f];
      std::vector<double> tensions;  // from the lines' owners: the same on every rank
      for (int r : fs.lines) {
        int k;
        const bool end_b = pieceEnd(fs, r, &k);
        tensions.push_back(k >= 0 && ownsLine(k) ? endTension(k, end_b) : 0.0);
      }
      exchange_->fromOwners(tensions);
      const bool timed = timedAt(fs);
      failed_[f] = true;
      --pending_failures_;
      for (std::size_t j = 0; j < fs.lines.size(); ++j) {
        // A line that let go of the point already (it broke there) fails no second time.
        if (pieceAt(fs.lines[j], fs.point) < 0) continue;
        const int np = fs.joined ? fs.new_points.front() : fs.new_points[j];
        if (points_[np].dormant) activatePoint(np, point_r_[fs.point], point_v_[fs.point], x);
        detach(pieceAt(fs.lines[j], fs.point), fs.point, np);
        events.push_back({t, f, fs.point, fs.lines[j], -1, np, tensions[j], timed ? "time" : "tension"});
      }
    } else if (!hit[nf] || !applyBreak(t, x, events)) {
      break;
    }
    exchange_->rebuild(*this);
    dxdt.resize(x.size());
    rhs(t, x, dxdt);
  }
  // A released line recoils: the guard counts its drag at the recoil speed from now on.
  for (const FailureEvent& e : events)
    for (int k : pieces_[e.line]) lines_[k].noteRelease(e.tension);
  return events;
}

void System::activatePoint(int p, const Vec3& r, const Vec3& v, VecX& x) {
  // Bring a dormant free point to life at r, moving at v; on its owner, its state goes after
  // all others (every other rank only learns that it exists).
  points_[p].dormant = false;
  if (!ownsPoint(p)) return;
  point_offset_[p] = state_size_;
  state_size_ += 6;
  free_points_.push_back(p);
  x.conservativeResize(state_size_);
  x.segment<3>(point_offset_[p]) = r;
  x.segment<3>(point_offset_[p] + 3) = v;
  point_r_[p] = r;
  point_v_[p] = v;
}

double System::nodePeak(int k, int* node) const {
  // Node tensions from the scratch of the last evaluation: the forces on the two attachments
  // at the ends, the mean of the two adjacent segments' axial forces inside.
  const model::Line& line = lines_[k];
  const int n = line.segments();
  const double ta = endTension(k, false), tb = endTension(k, true);
  *node = ta >= tb ? 0 : n;
  double peak = std::max(ta, tb);
  for (int i = 1; i < n; ++i) {
    const double ti = 0.5 * (line.segmentTension(i - 1) + line.segmentTension(i));
    if (ti > peak) peak = ti, *node = i;
  }
  return peak;
}

int System::firstBreak() const {
  // The first breakable line (in order) of this rank's over its limit, as a position in
  // breakable_; -1 if none.
  for (std::size_t b = 0; b < breakable_.size(); ++b) {
    const int k = pieces_[breakable_[b]].front();  // still one piece: a line breaks once
    if (!ownsLine(k)) continue;
    int node;
    if (nodePeak(k, &node) > breaking_.scale * lines_[k].type().breaking_strength) return static_cast<int>(b);
  }
  return -1;
}

bool System::applyBreak(double t, VecX& x, std::vector<FailureEvent>& events) {
  // The first line over its limit on any rank breaks (where its node tension peaks); the
  // caller evaluates again before looking further.
  const int mine = firstBreak();
  const int b = exchange_->minOf(mine < 0 ? std::numeric_limits<int>::max() : mine);
  if (b == std::numeric_limits<int>::max()) return false;
  const int r = breakable_[b];
  const int k = pieces_[r].front();
  std::vector<double> where{0.0, 0.0};  // peak tension and node, from the line's owner
  if (ownsLine(k)) {
    int node;
    where[0] = nodePeak(k, &node);
    where[1] = node;
  }
  exchange_->fromOwners(where);
  const double peak = where[0];
  const int node = static_cast<int>(where[1]), n = lines_[k].segments();
  breakable_.erase(breakable_.begin() + b);
  --pending_failures_;
  const int np = break_points_[r][0];
  if (node == 0 || node == n) {
    const int at = node == 0 ? line_end_a_[k] : line_end_b_[k];
    activatePoint(np, point_r_[at], point_v_[at], x);
    detach(k, at, np);
    events.push_back({t, -1, at, r, -1, np, peak, "breaking"});
  } else {
    splitLine(k, node, x);
    events.push_back({t, -1, -1, r, node, np, peak, "breaking"});
  }
  return true;
}

void System::splitLine(int k, int s, VecX& x) {
  // Line k (N segments) becomes piece A (nodes 0..s) in its place and piece B (nodes s..N)
  // appended as a new line; the two new ends are the line's break points, both starting at
  // node s's position and velocity, each carrying half of node s's mass as its piece's end
  // node. Every rank changes the topology; the line's owner keeps every state value (the
  // vector is rebuilt object by object) and gives the new points theirs.
  const model::Line old = lines_[k];
  const int n = old.segments();
  const int r = reported_of_[k];
  const int pa = break_points_[r][0], pb = break_points_[r][1];
  const bool mine = ownsLine(k);
  const int o = line_offset_[k], half = old.nodeStateSize() / 2;
  Vec3 rs = Vec3::Constant(std::nan("")), vs = rs;
  if (mine) rs = x.segment<3>(o + 3 * (s - 1)), vs = x.segment<3>(o + half + 3 * (s - 1));

  const VecX prev = x;
  const std::vector<int> prev_line_offset = line_offset_, prev_point_offset = point_offset_;
  lines_[k] = model::Line(old.name(), old.type(), s * old.segmentLength(), s, *env_);
  lines_.emplace_back(old.name() + "/b", old.type(), (n - s) * old.segmentLength(), n - s, *env_);
  const int kb = static_cast<int>(lines_.size()) - 1;
  if (!line_rank_.empty()) line_rank_.push_back(line_rank_[k]);
  if (mine) my_lines_.push_back(kb);  // still in index order: kb is the largest
  const int end_b = line_end_b_[k];
  line_end_a_.push_back(pb);
  line_end_b_.push_back(end_b);
  line_end_b_[k] = pa;
  joint_side_a_.push_back(0);  // the new piece starts at the split; it keeps k's end B
  joint_side_b_.push_back(joint_side_b_[k]);
  joint_side_b_[k] = 0;
  for (Attachment& at : point_lines_[end_b])
    if (at.line == k && at.end_b) at.line = kb;
  std::sort(point_lines_[end_b].begin(), point_lines_[end_b].end(),
            [](const Attachment& p, const Attachment& q) {
              return p.line != q.line ? p.line < q.line : (!p.end_b && q.end_b);
            });
  point_lines_[pa].push_back({k, true});
  point_lines_[pb].push_back({kb, false});
  pieces_[r].push_back(kb);
  reported_of_.push_back(r);
  ++total_nodes_;

  // New layout of this rank's objects: lines in order, bodies, rods, then free points in
  // activation order, then the two new points.
  state_size_ = 0;
  line_offset_.assign(lines_.size(), -1);
  for (int j : my_lines_) {
    line_offset_[j] = state_size_;
    state_size_ += lines_[j].stateSize();
  }
  const std::vector<int> prev_body_offset = body_offset_;
  for (int b : my_bodies_) {
    body_offset_[b] = state_size_;
    state_size_ += model::Body::kStateSize;
  }
  const std::vector<int> prev_rod_offset = rod_offset_;
  for (int j : my_rods_) {
    if (rod_offset_[j] < 0) continue;
    rod_offset_[j] = state_size_;
    state_size_ += rodStateSize(rods_[j]);
  }
  for (int p : free_points_) {
    point_offset_[p] = state_size_;
    state_size_ += 6;
  }
  x.setZero(state_size_);
  for (int b : my_bodies_)
    x.segment<model::Body::kStateSize>(body_offset_[b]) = prev.segment<model::Body::kStateSize>(prev_body_offset[b]);
  for (int j : my_rods_)
    if (rod_offset_[j] >= 0)
      x.segment(rod_offset_[j], rodStateSize(rods_[j])) = prev.segment(prev_rod_offset[j], rodStateSize(rods_[j]));
  auto copyNodes = [&](int dst_line, int src_first, int count) {  // internal nodes, pos and vel
    const int dst = line_offset_[dst_line], dhalf = lines_[dst_line].nodeStateSize() / 2;
    x.segment(dst, 3 * count) = prev.segment(o + 3 * src_first, 3 * count);
    x.segment(dst + dhalf, 3 * count) = prev.segment(o + half + 3 * src_first, 3 * count);
  };
  for (int j : my_lines_) {
    if (j == k || j == kb) continue;
    const int size = lines_[j].stateSize();
    x.segment(line_offset_[j], size) = prev.segment(prev_line_offset[j], size);
  }
  if (mine) {
    copyNodes(k, 0, s - 1);       // old internal nodes 1 .. s-1
    copyNodes(kb, s, n - s - 1);  // old internal nodes s+1 .. N-1
    if (old.viscoStates() > 0) {  // segments 0 .. s-1 and s .. N-1 keep their states
      const int from = o + old.nodeStateSize();
      x.segment(line_offset_[k] + lines_[k].nodeStateSize(), s) = prev.segment(from, s);
      x.segment(line_offset_[kb] + lines_[kb].nodeStateSize(), n - s) = prev.segment(from + s, n - s);
      if (old.memoryStates() > 0) {  // and a Syrope rope's memory after them
        x.segment(line_offset_[k] + lines_[k].nodeStateSize() + s, s) = prev.segment(from + n, s);
        x.segment(line_offset_[kb] + lines_[kb].nodeStateSize() + n - s, n - s) = prev.segment(from + n + s, n - s);
      }
    }
    if (old.vivStates() > 0) {  // VIV: each internal node's phase, then its memory
      const int from = o + old.nodeStateSize() + old.viscoStates(), om = n - 1;
      constexpr int kMem = model::Line::kVivMemory;
      auto copyViv = [&](int dst_line, int src_first, int count) {
        const model::Line& l = lines_[dst_line];
        const int dst = line_offset_[dst_line] + l.nodeStateSize() + l.viscoStates(), m = l.internalNodes();
        x.segment(dst, count) = prev.segment(from + src_first, count);
        x.segment(dst + m, kMem * count) = prev.segment(from + om + kMem * src_first, kMem * count);
      };
      copyViv(k, 0, s - 1);       // old internal nodes 1 .. s-1
      copyViv(kb, s, n - s - 1);  // old internal nodes s+1 .. N-1
    }
  }
  for (int p : free_points_) x.segment<6>(point_offset_[p]) = prev.segment<6>(prev_point_offset[p]);
  activatePoint(pa, rs, vs, x);
  activatePoint(pb, rs, vs, x);
}

}  // namespace moorfarm::system
