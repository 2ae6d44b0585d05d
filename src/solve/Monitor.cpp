#include "solve/Monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace moorfarm::solve {
namespace {

/// Has h grown by `factor` over its last k windows, with at least `fraction` of the window
/// to window changes upwards, and exponentially: the later half of the span growing at least
/// half as much (in log) as the earlier half. Motion starting from rest (the statics'
/// residual, a load switched on) grows like a power of time, fast at first and then slower:
/// that is not an instability.
bool grewSteadily(const std::vector<double>& h, int k, double factor, double fraction) {
  const int n = static_cast<int>(h.size());
  if (n < k) return false;
  const double first = h[n - k], mid = h[n - k / 2 - 1], last = h[n - 1];
  if (!(last > factor * first) || !(first > 0.0) || !(mid > 0.0)) return false;
  if (std::log(last / mid) < 0.5 * std::log(mid / first)) return false;
  int up = 0;
  for (int i = n - k + 1; i < n; ++i) up += h[i] > h[i - 1];
  return up >= fraction * (k - 1);
}

}  // namespace

std::string InstabilityMonitor::afterStep(const system::System& sys, const VecX& x, long step, double t) {
  if (step % kSampleEvery != 0) return "";
  sys.lineRoughness(x, high_, motion_);
  if (lines_.size() < high_.size()) lines_.resize(high_.size());
  for (std::size_t k = 0; k < high_.size(); ++k) {
    if (motion_[k] < 0.0) continue;  // not integrated here, or too few nodes
    History& h = lines_[k];
    const double share = high_[k] / motion_[k];
    if (high_[k] >= h.window_max) h.window_max = high_[k], h.share_at_max = share;
    if (++h.samples < kWindow) continue;
    h.windows.push_back(h.window_max);
    if (h.windows.size() > 128) h.windows.erase(h.windows.begin());
    h.last_share = h.share_at_max;
    h.window_max = 0.0;
    h.samples = 0;
    if (h.last_share < kMinShare) continue;
    int span = 0;
    if (grewSteadily(h.windows, 4, kFastGrowth, 1.0))
      span = 4;
    else
      for (int k2 : {16, 64, 128})
        if (grewSteadily(h.windows, k2, kSlowGrowth, 0.8)) {
          span = k2;
          break;
        }
    if (span == 0) continue;
    const auto n = h.windows.size();
    std::ostringstream m;
    m << "line " << sys.lines()[k].name() << " went numerically unstable: its zig-zag (highest-wavenumber) "
      << "motion grew " << h.windows[n - 1] / h.windows[n - span] << "-fold in energy over the last "
      << span * kWindow * kSampleEvery << " steps, to " << 100.0 * h.last_share
      << " % of the line's motion, by t = " << t << " s";
    return m.str();
  }
  return "";
}

}  // namespace moorfarm::solve
