#pragma once
// The instability monitor: always on, it watches every line and free point for the signature
// of a numerical instability, which the stable-step guard should have prevented but must never
// be trusted blindly to have (a wrong verdict would mark a wrong run `complete`).
//
// An explicit scheme goes unstable at the top of a line's spectrum: the zig-zag modes, where
// neighbouring nodes move against each other. Physical motion (waves, platform motion, a
// slowly drifting line) is smooth along the line; a snap excites the zig-zag for a moment and
// then it decays. So per line (with at least 3 internal nodes) the monitor follows
//   H = sum_i |v_{i+1} - 2 v_i + v_{i-1}|^2   over the internal nodes' velocities,
// the high-wavenumber content, and its share of the line's motion, H / (16 (m - 2) / m sum |v|^2
// + m v_floor^2), 1 for a pure zig-zag of m internal nodes. A line with fewer internal nodes,
// and a free point, have no zig-zag: there H is the velocity content sum |v|^2, and its growth
// alone is watched. Velocities below v_floor = 1e-6 m/s rms are round-off: H never falls
// below m v_floor^2.
//
// H is sampled every 4th step; a window of 32 steps keeps its largest sample. The windows are
// kept at four resolutions, each the maxima of 8 of the one before (32, 256, 2048 and 16384
// steps), the last 128 of each. An object is unstable when
//  - growth: with the share at least kMinShare (lines), H has grown steadily at some
//    resolution: by kFastGrowth over the last 4 windows with every one above the one before
//    (zig-zags only: a wave front arriving along a line raises a point's velocity as steeply),
//    or by kSlowGrowth over the last 16, 32, 64 or 128 with at least 80 % of them above the one
//    before, and in both cases exponentially (the later half of the span growing at least half
//    as fast as the earlier: motion from rest grows like a power of time, quickly and then
//    ever slower), from above twice the round-off floor (a jump from rest is no growth
//    seen) and past the largest level of the span before (a swing back from a turning point,
//    a line snapping a mass taut again, is no growth either). Judged over 128 steps to two
//    million, this catches an instability that takes the whole run to show as well as one that
//    explodes. A zig-zag's free part (across the
//    line in open water, along slack segments) within the amplitude quadratic drag holds a
//    scheme's growth to (1 % of the diameter, which the guard allows) is not judged: while it
//    is, only the held part's growth is;
//  - or a plateau: in a line with internal damping (BA), which damps its axial zig-zag within a
//    few steps, the zig-zag's held part (along the line at every node, across it at nodes on
//    the seabed, whose damping acts there: System::MonitorSignals::held) has held a share of at
//    least kPlateauShare, at least kPlateauLevel times the round-off floor, within a factor 2,
//    for the last 64 windows (2048 steps). That is an instability that saturated before the
//    growth could be seen (a node chattering on a rough seabed, a stiff pennant): only the
//    scheme keeps such a zig-zag going. A zig-zag across a line in open water is not judged
//    so: nothing damps it but drag, and at low tension nothing restores it either, so a slack
//    rope towed through the water keeps kinks physically (farm/shared_mooring_demo.yaml: a
//    rope of 10 m segments left dangling by a failure, whose zig-zag was 99.9 % across it, held
//    at 21 % of its motion at this step and at half of it).
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "solve/Integrator.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

class InstabilityMonitor {
 public:
  /// `min_pace`: growth of motion slower than this w dt gives no verdict (slowestPace);
  /// 0 judges every growth. `dt`: the run's step, which turns a rate into a pace.
  explicit InstabilityMonitor(double min_pace = 0.0, double dt = 0.0) : min_pace_(min_pace), dt_(dt) {}
  /// The gate for `scheme`: kPaceCap when the scheme grows no undamped oscillation with
  /// w dt below it by the monitor's slow-growth factor within the two million steps it watches
  /// (|R(i w dt)|^(2 x 2e6) >= 1e3 in energy needs w dt >= 0.061 for RK2 and Heun, none below
  /// their imaginary-axis limits for RK4 and AB3); 0 (no gate) for a scheme that grows slow
  /// oscillations too: forward Euler, |R|^2 = 1 + (w dt)^2, from w dt = 1.9e-3, as slow as
  /// physical motion (an undamped chain at 7x Euler's step went unnoticed behind a gate).
  static double slowestPace(const Integrator& scheme);
  static constexpr double kPaceCap = 0.05;
  static constexpr int kSampleEvery = 4;   ///< steps between samples
  static constexpr int kWindow = 8;        ///< samples per window
  static constexpr int kLevels = 4;        ///< resolutions: 1, 8, 64, 512 windows per value
  static constexpr int kKeep = 128;        ///< values kept per resolution
  static constexpr double kMinShare = 0.2;
  static constexpr double kFastGrowth = 1e4;
  static constexpr double kSlowGrowth = 1e3;
  static constexpr int kPlateauWindows = 64;
  static constexpr double kPlateauShare = 0.2;
  static constexpr double kPlateauLevel = 1e4;  ///< a zig-zag of 1e-4 m/s rms against 1e-6

  /// Called after every step with the new state. Returns a description of this rank's first
  /// unstable object ("line L1 went numerically unstable: ..."), or "" when none is.
  std::string afterStep(const system::System& sys, const VecX& x, long step, double t);
  /// Forget every object's history: called at a failure, which changes the scene at once (a
  /// released point's velocity jumps; on top of its steady rise as a storm's start-up ramp
  /// brings the sea in, that read as exponential growth: farm/shared_mooring_demo.yaml with its
  /// failure at 10 s was stopped 2 steps after it at three steps down to a quarter). The guard
  /// checks the new scene's step at that moment (solve/Simulation.cpp); the monitor judges its
  /// motion from then on.
  void restart() { objects_.assign(objects_.size(), History{}); }

 private:
  struct Value {
    double h = 0.0, share = 0.0;  // the largest H over its span, and the share at it
    double pace = -1.0;           // the motion's rate x dt at it (-1: not known)
    double held = 0.0;            // the part of h the plateau watches (System::MonitorSignals)
    double harmless = 0.0;        // the level of its free part drag holds (System::MonitorSignals)
  };
  struct History {
    Value window;                       // the window being filled
    int samples = 0;
    std::vector<Value> level[kLevels];  // oldest first
    Value block[kLevels];               // the next value of each coarser level, being filled
    int filled[kLevels] = {0, 0, 0, 0};
  };
  std::vector<History> objects_;
  double min_pace_ = 0.0, dt_ = 0.0;
  system::System::MonitorSignals signals_;
  std::string judge(const system::System& sys, int k, const History& h, int level, bool zigzag, double floor,
                    double t) const;
};

}  // namespace moorfarm::solve
