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
// sampled at the records (or, when the window holds fewer than 40, on a finer grid both steps
// land on), give the error of the run at h by Richardson extrapolation with the scheme's
// nominal order p:
//   e(h) = || T_h - T_{h/2} || x 2^p / (2^p - 1).
// A run starts from rest, so its first moments carry more error than what follows (the start of
// the motion excites the lines' fast modes); the window's first half stands for the start and its
// second half for the rest of the run, weighted by their shares of solver.duration:
//   e^2 = (k1 S1 + k2 S2) / (k1 R1 + k2 R2),  k1 = 1, k2 = (duration - W/2) / (W/2),
// with S the squared differences and R the squared tensions of the h/2 run over each half. With
// a timed failure moved into the window (below), the halves stand for the run before the first
// failure (k1 = t_f / (W/2)) and after it (k2 = (duration - t_f) / (W/2)).
//
// The search. Every scheme's cost per simulated second is at least its evaluations per step over
// its largest stable step (the guard's limit, solve/Stability.hpp); the schemes are tried in that
// order. A scheme is tried at its limit, and while the error is above the target at a smaller
// step, predicted from the measured error and the nominal order (from a half to an eighth of
// the step at once; after a halving the finer run of one pair is the coarser of the next, down
// to 1/64 of the limit); it stops as soon as its cost
// exceeds the best found. A scheme whose next step would cost more than the best choice so far
// is not tried, nor, once a choice is made, a trial that costs more than it could save (its
// evaluations against the best's cost per second less its own, times the run's duration): the
// pilot never spends more than it can win back. A 600 s run's 8 s window makes one pair of runs
// 4 % of its cost. What is chosen was measured: its error is the pilot's, never extrapolated.
//
// Failures. A timed failure later in the run is moved into the window's second half (pilotFarm):
// a snap excites exactly the fast modes whose error matters, and the rest of the run is motion
// after it. What the pilot cannot see: a failure that a tension threshold sets off later, a
// storm's peak. The error it predicts is that of a run like its window.
#include <functional>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "system/FarmSpec.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

struct AccuracyTrial {
  std::string scheme;
  double dt = 0.0;                   ///< [s]
  double error = -1.0;               ///< estimated relative L2 tension error of a run at dt; -1: unstable
  double cost = 0.0;                 ///< right-hand-side evaluations per simulated second at dt
  bool unstable = false;             ///< the run at dt or dt/2 went unstable in the window
  bool floor = false;                ///< halving dt no longer reduced the difference: round-off level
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

}  // namespace moorfarm::solve
