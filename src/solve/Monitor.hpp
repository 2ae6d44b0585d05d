#pragma once
// The instability monitor: always on, it watches every line for the signature of a numerical
// instability, which the stable-step guard should have prevented but must never be trusted
// blindly to have (a wrong verdict would mark a wrong run `complete`).
//
// An explicit scheme goes unstable at the top of a line's spectrum: the zig-zag modes, where
// neighbouring nodes move against each other. Physical motion (waves, platform motion, a
// slowly drifting line) is smooth along the line; a snap excites the zig-zag for a moment and
// then decays. So per line the monitor follows
//   H = sum_i |v_{i+1} - 2 v_i + v_{i-1}|^2   over the internal nodes' velocities,
// the high-wavenumber content (16 |v|^2 for the pure zig-zag), and its share of the line's
// motion, H / (16 sum |v|^2 + n v_floor^2). A line is unstable when, with that share at least
// kMinShare, H has grown steadily: by kFastGrowth over the last 4 windows with every window
// above the one before, or by kSlowGrowth over the last 16, 64 or 128 windows with at least
// 80 % of them above the one before, and in both cases exponentially (the later half of the
// span growing at least half as fast as the earlier: motion from rest grows like a power of
// time, quickly and then ever slower). A window is 32 steps (H sampled every 4th step, its
// largest value kept), so growth is judged over 128 to 4096 steps. A saturating instability
// (segments going slack and taut in turn) is caught while it grows, before it saturates.
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

class InstabilityMonitor {
 public:
  static constexpr int kSampleEvery = 4;   ///< steps between samples
  static constexpr int kWindow = 8;        ///< samples per window
  static constexpr double kMinShare = 0.05;
  static constexpr double kFastGrowth = 1e4;
  static constexpr double kSlowGrowth = 1e3;

  /// Called after every step with the new state. Returns a description of this rank's first
  /// unstable line ("line L1: ..."), or "" when none is.
  std::string afterStep(const system::System& sys, const VecX& x, long step, double t);

 private:
  struct History {
    double window_max = 0.0, share_at_max = 0.0;
    int samples = 0;
    std::vector<double> windows;  // the last 128 window maxima, oldest first
    double last_share = 0.0;
  };
  std::vector<History> lines_;
  std::vector<double> high_, motion_;
};

}  // namespace moorfarm::solve
