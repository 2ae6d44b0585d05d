#include "solve/Monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace moorfarm::solve {
namespace {

/// Has h grown by `factor` over its last k values, with at least `fraction` of the value to
/// value changes upwards, and exponentially: the later half of the span growing at least half
/// as much (in log) as the earlier half. Motion starting from rest (the statics' residual, a
/// load switched on) grows like a power of time, fast at first and then slower: that is not an
/// instability. The span must start above twice the round-off floor: a jump from rest to a
/// snap's level (a line taking up a failed neighbour's load) is no growth seen. And the growth
/// counts from the largest level of the k values before the span too: motion that only comes
/// back from a dip (a turning point, a lull between snaps) to where it was has not grown, while
/// an instability grows past any level its object had.
/// `of` reads the watched quantity from a value.
template <class V, class Of>
bool grewSteadily(const std::vector<V>& h, Of of, int k, double factor, double fraction, double floor) {
  const int n = static_cast<int>(h.size());
  if (n < k) return false;
  const double first = of(h[n - k]), mid = of(h[n - k / 2 - 1]), last = of(h[n - 1]);
  double before = first;
  for (int i = std::max(0, n - 2 * k); i < n - k; ++i) before = std::max(before, of(h[i]));
  if (!(last > factor * before) || !(first > 2.0 * floor) || !(mid > 0.0)) return false;
  if (std::log(last / mid) < 0.5 * std::log(mid / first)) return false;
  int up = 0;
  for (int i = n - k + 1; i < n; ++i) up += of(h[i]) > of(h[i - 1]);
  return up >= fraction * (k - 1);
}

}  // namespace

std::string InstabilityMonitor::judge(const system::System& sys, int k, const History& hist, int level, bool zigzag,
                                      double floor, double t) const {
  const std::vector<Value>& h = hist.level[level];
  const long steps_per_value = long(kWindow) * kSampleEvery << (3 * level);
  const int n = static_cast<int>(h.size());
  // The verdict's text, written only when there is one.
  auto unstable = [&](const std::string& what) {
    std::ostringstream m;
    m << sys.monitoredName(k) << " went numerically unstable: " << what << ", by t = " << t << " s";
    return m.str();
  };
  // Motion counts as growing unstably only when it changes at a pace the scheme can grow
  // (min_pace_, slowestPace: for RK2 an undamped mode grows (w dt)^4 / 8 a step, too slow below
  // w dt = 0.06 to reach the growth factors below within the two million steps watched), while
  // physical motion, however it grows, changes over wave periods and body modes, w dt ~ 1e-3.
  // Without it, a floating pair starting in a storm (farm/shared_mooring_demo.yaml) was stopped
  // at 2.5 s for a massless point riding smoothly with its float; and a 10-segment chain in waves twice its segments long, whose
  // nodes the waves move against each other (a physical zig-zag of 20-28 % of its motion),
  // was stopped as the start-up ramp brought the sea in (jobs/sea_states.yaml). The pace counts
  // anywhere in the span judged: an instability that saturates (a line whose nodes fly apart
  // on slack segments at a steady velocity) keeps its grown zig-zag after its pace has fallen.
  // Growth only: a plateau (below) is a zig-zag the scheme holds at a steady level, and such a
  // state can change slowly (nodes chattering against seabed friction at 1.18x the step's
  // limit held a pace of 5.6e-3), so it is judged without it.
  // A point's velocity (or a short line's) is judged on the span's later half: from rest a
  // smooth motion has |a| / |v| far above its frequency while |v| is small (a free point at the
  // end of a hanging chain, the sea switched on at full height: 1e-4 m/s against 0.5 m/s^2, a
  // pace of 1.8 at 0.36 ms, so its wave-driven swing, growing from rest as a resonant pendulum's
  // does, was stopped at 1.8 s; MoorDyn's 3D_seafloor/hanging_lines.txt), while the mode of an
  // instability dominates the motion it has grown, so its pace is there at the end.
  auto paced = [&](int span) {
    for (int i = std::max(0, n - (zigzag ? span : span / 2)); i < n; ++i)
      if (h[i].pace < 0.0 || h[i].pace >= min_pace_) return true;
    return false;
  };
  // The free part of a zig-zag (across the line in open water, along slack segments) grows
  // under a scheme that grows undamped modes until quadratic drag holds it, at an amplitude
  // that changes no tension (model::Line::kDragHeldAmplitude); the guard allows that growth.
  // While the latest free part is within that level only the held part's growth is judged:
  // from round-off to there is a growth of far more than kSlowGrowth (a nylon tether with
  // forward Euler at the guard's step, its tensions right to 1e-6, was stopped at 110 s for
  // it). Beyond it the whole zig-zag is judged as ever, its history included.
  const Value& last = h.back();
  const bool free_held_by_drag = zigzag && last.h - last.held <= last.harmless;
  auto watched = [&](const Value& v) { return free_held_by_drag ? std::max(v.held, floor) : v.h; };
  if (!zigzag || last.share >= kMinShare) {
    int span = 0;
    // A point's velocity or a short line's is no zig-zag: a wave front arriving along a line
    // raises it as steeply as an instability for a few windows, so only steady growth counts.
    if (level == 0 && zigzag && grewSteadily(h, watched, 4, kFastGrowth, 1.0, floor) && paced(4))
      span = 4;
    else
      for (int s : {16, 32, 64, 128})
        if (grewSteadily(h, watched, s, kSlowGrowth, 0.8, floor) && paced(s)) {
          span = s;
          break;
        }
    if (span > 0) {
      std::ostringstream m;
      if (zigzag)
        m << "its zig-zag (highest-wavenumber) motion" << (free_held_by_drag ? " along the line or against the seabed" : "")
          << " grew " << watched(h[n - 1]) / watched(h[n - span]) << "-fold in energy over the last "
          << span * steps_per_value << " steps, to " << 100.0 * last.share << " % of the line's motion";
      else
        m << "its velocity grew " << std::sqrt(h[n - 1].h / h[n - span].h)
          << "-fold, steadily and exponentially, over the last " << span * steps_per_value << " steps";
      return unstable(m.str());
    }
  }
  if (level == 0 && zigzag && n >= kPlateauWindows && sys.lineDamped(k)) {
    // Only the part of the zig-zag that something stiff and damped acts on (System::
    // MonitorSignals::held): along the line, and against the seabed.
    auto held = [&](const Value& v) { return v.h > 0.0 ? v.held / v.h : 0.0; };
    double lo = h[n - 1].held, hi = lo, share = 1.0;
    for (int i = n - kPlateauWindows; i < n; ++i) {
      lo = std::min(lo, h[i].held), hi = std::max(hi, h[i].held);
      share = std::min(share, h[i].share * held(h[i]));
    }
    if (share >= kPlateauShare && lo >= kPlateauLevel * floor && hi <= 2.0 * lo) {
      std::ostringstream m;
      m << "its zig-zag (highest-wavenumber) motion along the line or against the seabed has held at least "
        << 100.0 * std::min(share, 1.0) << " % of the line's motion, at a steady level, for the last "
        << kPlateauWindows * steps_per_value << " steps";
      return unstable(m.str()) +
             " (the line's internal damping and the seabed's damping remove such a zig-zag within a few steps: "
             "only the scheme keeps one going)";
    }
  }
  return "";
}

double InstabilityMonitor::slowestPace(const Integrator& scheme) {
  // log|R(i y)| per step against the growth needed: ln(1e3) / 2 in amplitude over 2e6 steps.
  const double needed = 0.5 * std::log(kSlowGrowth) / 2e6;
  for (double y = 1e-5; y < 4.0; y *= 1.01)
    if (std::log(scheme.amplification(std::complex<double>(0.0, y))) >= needed) return y < kPaceCap ? 0.0 : kPaceCap;
  return kPaceCap;  // no slow growth on the imaginary axis (RK4, AB3)
}

std::string InstabilityMonitor::afterStep(const system::System& sys, const VecX& x, long step, double t) {
  if (step % kSampleEvery != 0) return "";
  sys.monitorSignals(x, signals_);
  const auto& sig = signals_;
  if (objects_.size() < sig.high.size()) objects_.resize(sig.high.size());
  for (std::size_t k = 0; k < sig.high.size(); ++k) {
    if (sig.scale[k] < 0.0) continue;  // not integrated here, or not free
    const bool zigzag = sig.scale[k] > 0.0;
    const double floor = sig.floor[k];
    History& h = objects_[k];
    const double value = std::max(sig.high[k], floor);  // round-off counts as the floor
    // The share (a line's zig-zag share; 1 for a point or a short line) and the pace: how much
    // the watched motion changes in one step (-1 where it is not known).
    const double share = zigzag ? value / sig.scale[k] : 1.0;
    const double pace = sig.pace[k] >= 0.0 && dt_ > 0.0 ? sig.pace[k] * dt_ : -1.0;
    if (value >= h.window.h) h.window = {value, share, pace, sig.held[k], sig.harmless[k]};
    if (++h.samples < kWindow) continue;
    Value v = h.window;
    h.window = Value{};
    h.samples = 0;
    // The window enters the finest resolution; every 8 values of one make a value of the next.
    for (int level = 0; level < kLevels; ++level) {
      std::vector<Value>& series = h.level[level];
      series.push_back(v);
      if (static_cast<int>(series.size()) > kKeep) series.erase(series.begin());
      const std::string verdict = judge(sys, static_cast<int>(k), h, level, zigzag, floor, t);
      if (!verdict.empty()) return verdict;
      if (level + 1 == kLevels) break;
      Value& b = h.block[level + 1];
      if (v.h >= b.h) b = v;
      if (++h.filled[level + 1] < 8) break;
      v = b;
      b = Value{};
      h.filled[level + 1] = 0;
    }
  }
  return "";
}

}  // namespace moorfarm::solve
