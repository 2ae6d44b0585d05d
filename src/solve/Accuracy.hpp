#pragma once
// solver.accuracy: the cheapest scheme and step whose time-discretization error in the line-end
// tensions stays below a target, found by a short pilot run of the scene itself.
//
// The error measure. For each line, over the run's records,
//   e_line = || T - T_exact ||_2 / || T_exact ||_2
// with both end tensions of the line in one vector (a relative L2 error of its tension history);
// the scene's error is the largest e_line. A line that never carries tension is left out.
//
// The pilot. From the run's starting state (the static equilibrium) the scene runs for a window
// of W seconds (solver.accuracy_window) at a candidate step h and at h / 2. The tension histories,
// sampled at every record (or, when the window holds fewer than 40, on a finer grid both steps
// land on), give the error of the run at h by Richardson extrapolation with the scheme's
// nominal order p:
//   e(h) = || T_h - T_{h/2} || x 2^p / (2^p - 1).
// A run starts from rest, so its first moments carry more error than what follows (the start of
// the motion excites the lines' fast modes); the window's first half stands for the start and its
// second half for the rest of the run, weighted by their shares of solver.duration:
//   e^2 = (k1 S1 + k2 S2) / (k1 R1 + k2 R2),  k1 = 1, k2 = (duration - W/2) / (W/2),
// with S the squared differences and R the squared tensions of the h/2 run over each half. With
// a timed failure moved into the window (below), each half stands for a stretch of the run, the
// one before the first failure (t_f long) and the one after it (duration - t_f), and is cut the
// same way: its first quarter of the window is the stretch's start, counted once (the start of
// the motion, the snap of the failure), its second quarter the rest of the stretch, counted
// (stretch - W/4) / (W/4) times. A snap's error is a burst: on the floating row 98 % of the
// released line's error over the run is in the 2 s after its failure; counted for the whole
// 40 s after it, the pilot predicted 3x the error the run had (now 1.06x).
//
// The search. Every scheme's cost per simulated second is at least its evaluations per step over
// its largest stable step (the guard's limit, solve/Stability.hpp). Best first: each scheme has
// a next step to try (its limit, then the step its measured error and nominal order predict
// for the target: from a half to an eighth of the step at once, down to 1/64 of the limit;
// after a halving the finer run of one pair is the coarser of the next), and the cheapest of
// them per simulated second is tried next; the first that meets the target is the choice, as
// every step still untried costs more. What is chosen was measured: its error is the pilot's,
// never extrapolated. A scheme not yet tried is tried only where that can pay against the
// cheapest step predicted for the schemes measured (the fallback): on a run long enough that
// a pair of runs is within 5 % of it, while the pilot with the trial and a pair at the
// fallback stays within 5 % of the run; on a shorter one, when the trial costs less than it
// could save against the fallback over the run.
//
// Three runs. Near a scheme's stable limit the run at h carries an error of the fast modes that
// is not of the scheme's order (forward Euler at its limit on four floating platforms: the
// difference from h / 2 fell 32-fold to h / 4 where the order says 2-fold), and the nominal
// factor 2^p / (2^p - 1) then overstates it (2x there). Where the verdict hangs on that factor
// (the difference meets the target, the factor takes it above), the pilot runs h / 4 as well and
// measures the run at h against the reference the finest pair extrapolates to,
//   T* = T_{h/4} + (T_{h/4} - T_{h/2}) / (2^p - 1),   e(h) = || T_h - T* || / || T* ||,
// which is the two-run estimate where the pairs are of the scheme's order.
//
// A first-order scheme where free bodies move: its O(h) error in the mean loads (the drag of the
// lines' wave-driven motion) drives the bodies' slow motion, whose error then grows through the
// run far beyond the window (forward Euler on four floating platforms: 60 s spans of a 300 s run
// 1.3e-3 to 3.6e-3, the window's estimate 2.2e-4). Its trial always takes the three runs, and the
// error at h is split into the part of the scheme's order, 2^p (T_{h/2} - T*) (the error at h / 2
// scaled to h), and the rest (what the run at h has beyond the order, near the limit: the fast
// modes' response to the sea, which does not grow). The part of the scheme's order grows
// linearly in time from the start of the run, the envelope of a drift driven by a steady load
// error (conservative once the bodies' slow modes turn it back): each stretch the window's part
// stands for counts its mean of t^2 over the stretch's mean of t^2 in the window times as much.
//
// Failures. A timed failure later in the run is moved into the window's second half (pilotFarm):
// a snap excites exactly the fast modes whose error matters, and the rest of the run is motion
// after it. What the pilot cannot see: a failure that a tension threshold sets off later, a
// storm's peak. The error it predicts is that of a run like its window.
#include <functional>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "solve/Simulation.hpp"
#include "system/FarmSpec.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

/// The smallest target solver.accuracy takes. Below it a pilot's estimate is a difference of
/// two runs near the static solve's tolerance, and the pilot stands by this bound instead.
constexpr double kSmallestAccuracy = 1e-6;

struct AccuracyTrial {
  std::string scheme;
  double dt = 0.0;                   ///< [s]
  double error = -1.0;               ///< estimated relative L2 tension error of a run at dt; -1: unstable
  double cost = 0.0;                 ///< right-hand-side evaluations per simulated second at dt
  bool unstable = false;             ///< the run at dt or dt/2 went unstable in the window
  bool floor = false;                ///< halving dt no longer reduced the difference: round-off level
  bool three = false;                ///< measured with a third run at dt / 4 (module comment)
  double drift = 0.0;                ///< the part of the error grown through the run (first order with free bodies), or 0
};

struct AccuracyChoice {
  double target = 0.0;
  std::string scheme;
  double dt = 0.0;
  double predicted_error = 0.0;
  double window = 0.0;           ///< pilot window [s]
  double sample_interval = 0.0;  ///< tension samples in the window [s]
  double run_evaluations = 0.0;  ///< of the whole run at the choice
  double run_seconds = 0.0;      ///< predicted wall time of the dynamics, from the pilot's own speed
  double pilot_evaluations = 0.0;
  double pilot_seconds = 0.0;
  std::vector<AccuracyTrial> trials;  ///< in the order run
  std::string note;                   ///< what the pilot's farm changed (pilotFarm), or empty
  std::string skipped;                ///< the schemes not worth a trial, or empty
  /// The pilot's table and the choice, for the log.
  std::string report() const;
};

/// A system in the starting topology for each pilot run (a failure in the window changes it):
/// the caller builds it; it stays valid until the next call.
using PilotSystem = std::function<system::System&()>;

/// The pilot window for a run of `duration` seconds when solver.accuracy_window is not given.
double defaultAccuracyWindow(double duration);
/// The pilot window of these settings: solver.accuracy_window or the default, at most the run.
double accuracyWindow(const system::SolverSpec& solver);
/// The farm as the pilot runs it: the timed failures the run would see after the window's
/// middle happen in the window's second half instead, in their order and spaced as in the run
/// (scaled), so that the half that stands for the rest of the run holds a failure and the
/// motion after it; a waves' start-up ramp longer than half the window ends at its middle.
/// `note` says what changed. The rest of the farm is unchanged.
/// `split`, when given, is set to the time of the run the window's middle stands for: the
/// first moved failure's time, or W/2.
system::FarmSpec pilotFarm(const system::FarmSpec& spec, std::string* note, double* split = nullptr);

/// Runs the pilot and chooses (collective over the ranks: every rank makes the same choice).
/// `sys` is the run's own system, evaluated at x0 (its guard modes give each scheme's limit);
/// `fresh` gives the system each pilot run integrates. Schemes: solver.scheme when the farm
/// names one (solver.scheme_given), else every scheme. The chosen dt divides output_interval. Throws InputError
/// when no scheme reaches the target, naming the smallest error found. `progress`, when given,
/// hears each trial as it is measured. `split`: pilotFarm's (0: W/2).
AccuracyChoice chooseForAccuracy(const system::SolverSpec& solver, double output_interval,
                                 system::System& sys, const VecX& x0, const PilotSystem& fresh, double split,
                                 const std::function<void(const AccuracyTrial&)>& progress = {});

/// The in-run accuracy check: spans of the run itself taken again at half the step.
///
/// At the start of a check (time t0) the state is kept; the run goes on at its step h and its
/// line-end tensions are kept at each record; when the span (t0, t0 + L] is done, the same system
/// is run from the kept state over it at h / 2 (failures not looked at: it must not change the
/// system's topology), and each line's error over the span is estimated as in the pilot,
//   e = || T_h - T_{h/2} ||_2 / || T_{h/2} ||_2 x 2^p / (2^p - 1),
/// over the span's records. What it measures is the error the run makes within the span (the
/// two runs share its start: an error carried in from before is not counted), where it is made:
/// the moments after a failure, the peak of a storm, which the pilot's window may not have had.
/// A check whose estimate is above the target is reported (AccuracyCheck::warn) with its span
/// and its line. The run itself is unchanged: the check integrates beside it, and the run's
/// system is evaluated again at the run's state before the run goes on.
///
/// When: after every failure (a check under way when a failure or a change of step happens is
/// dropped, and one starts at the next record), and periodically from the pilot window's middle
/// (the time its second half stands for) at intervals that use half the budget; a check starts
/// only while the checks' evaluations stay within `share` of the run's.
struct AccuracyCheckResult {
  double t0 = 0.0, t1 = 0.0;  ///< the span [s]
  double error = 0.0;         ///< the largest over the lines of the estimated error over the span
  std::string line;           ///< the line with that error
  bool after_failure = false;
  bool failed = false;  ///< the run at half the step went unstable: no estimate
};

class AccuracyCheck : public RecordHook {
 public:
  /// `choice`: the pilot's; `duration`: the run's; `record_interval` [s]; `share`: of the
  /// run's evaluations the checks may use (solver.accuracy_checks).
  AccuracyCheck(const AccuracyChoice& choice, double duration, double record_interval, double share);
  bool atRecord(double t, const VecX& x, double dt, bool changed, system::System& sys) override;

  const std::vector<AccuracyCheckResult>& results() const { return results_; }
  double span() const { return span_; }
  double evaluations() const { return spent_; }
  double target() const { return target_; }
  /// The check with the largest estimate (null when none gave one).
  const AccuracyCheckResult* largest() const;
  /// Heard at each check's end whose estimate is above the target (every rank alike).
  std::function<void(const AccuracyCheckResult&)> warn;
  /// A line per check, for the log and the result file.
  std::string table() const;

 private:
  void start(double t, const VecX& x, double dt, bool after_failure);
  void finish(double t, system::System& sys);

  std::string scheme_;
  int order_ = 1, evaluations_per_step_ = 1;
  double target_ = 0.0, predicted_ = 0.0, span_ = 0.0, period_ = 0.0, next_periodic_ = 0.0;
  double budget_ = 0.0, spent_ = 0.0, interval_ = 0.0, duration_ = 0.0;
  // The check under way.
  bool active_ = false, after_failure_ = false, failure_waiting_ = false;
  double t0_ = 0.0, dt_ = 0.0;
  VecX x0_;
  std::vector<std::vector<double>> main_;  ///< the run's tensions at the span's records
  std::vector<AccuracyCheckResult> results_;
};

}  // namespace moorfarm::solve
