#pragma once
// The driver loop: static equilibrium, then time stepping with output on a schedule. Output is
// handed to an Observer (the HDF5 recorder lives in io); this layer does no I/O itself.
#include <string>

#include "core/Types.hpp"
#include "solve/Integrator.hpp"
#include "solve/Stability.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

/// Receives the system at output times and progress updates; implemented by io and app.
class Observer {
 public:
  virtual ~Observer() = default;
  /// Called at t = 0 and every output interval, with the system's scratch describing (t, x).
  virtual void record(double t, const system::System& sys) = 0;
  /// Called now and then during long loops; `fraction` in [0, 1].
  virtual void progress(const char* phase, double fraction, const std::string& detail) {}
  /// Called for every line end that fails, in the order the failures are applied.
  virtual void event(const system::FailureEvent& e, const system::System& sys) {}
  /// Called when the run shortens its step (GuardOptions::adapt): from time t on, steps of dt;
  /// `why` names the change in the scene and the mode that now sets the limit.
  virtual void stepChanged(double t, double dt, const std::string& why) {}
  /// Something the user should know at time t that does not stop the run (an accuracy check
  /// above its target).
  virtual void warning(double t, const std::string& text) {}
};

/// Chooses dt from the solver settings and the stable-step guard (solve/Stability.hpp) for the
/// scheme over solver.duration: the step solver.dt, or solver.cfl x the limit. Throws
/// InputError, naming the mode that sets the limit and what to change, when dt exceeds
/// dt_margin x the limit and `force` is false. With `state`, the system is evaluated there
/// first, so the guard sees its tensions and shape (collective); otherwise the guard uses the
/// last evaluation (none: no transverse modes, every line able to reach the seabed).
struct TimeStepChoice {
  double dt;
  StepLimit estimate;  ///< the scheme's limit for this scene
};
TimeStepChoice chooseTimeStep(const system::SolverSpec& solver, system::System& sys, bool force,
                              const VecX* state = nullptr);
/// What a refused step is told: the step, the limit and its mode, and what to do instead.
std::string stepRefusal(const system::SolverSpec& solver, const TimeStepChoice& choice);

/// How runDynamics re-checks the step when the scene changes under it (a failure, a line
/// reaching the seabed the guard had not counted on): with `refuse` (what `run`, a batch case
/// and the coupling API ask for unless forced), a dt above dt_margin x the new limit stops the
/// run there with a NumericalError giving the step that works; without, the run goes on and
/// the instability monitor, always on, still watches.
/// With `adapt` (a step the farm did not fix: solver.cfl or solver.accuracy), the run instead
/// divides its step by the smallest whole number that brings it under the new limit and goes
/// on (records stay on the output interval: the new step divides the old one), telling the
/// observer (Observer::stepChanged).
/// Something that looks at the run at every record besides the observer, and may integrate
/// the same system elsewhere in between (the in-run accuracy check, solve/Accuracy.hpp).
class RecordHook {
 public:
  virtual ~RecordHook() = default;
  /// At every record (t = t_start too), before the observer's record, with the system evaluated
  /// at (t, x); `dt` is the step now, `changed` says that a failure or a change of step happened
  /// since the previous record. Returns true when it evaluated the system at other states:
  /// runDynamics then evaluates it at (t, x) again before going on. Collective when the system
  /// is partitioned: every rank is called at the same records.
  virtual bool atRecord(double t, const VecX& x, double dt, bool changed, system::System& sys) = 0;
};

struct GuardOptions {
  bool refuse = false;
  bool adapt = false;
  double dt_margin = 1.0;
  double run_duration = 0.0;  ///< the whole run's length for the growth allowance; 0: this call's
  /// false: pending failures are not looked at (a run beside the real one, which must not
  /// change the system's topology: the accuracy check's run at half the step).
  bool failures = true;
  RecordHook* hook = nullptr;  ///< called at every record, when given
};

struct StaticsResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  ///< largest node acceleration at the end [m/s^2]
  std::string where;      ///< when not converged: the object and node with that residual
};
/// Relax x to static equilibrium at t = 0 by pseudo-time stepping with kinetic damping (every
/// velocity is zeroed when the kinetic energy passes a peak). Converged when the largest
/// residual acceleration with all velocities zero is below the tolerance.
StaticsResult solveStatics(system::System& sys, VecX& x, const system::StaticsSpec& spec,
                           Observer* observer);

struct RunResult {
  long steps = 0;
  double t_end = 0.0;
  double dt_end = 0.0;  ///< the step at the end (below the first one after GuardOptions::adapt)
};
/// Step from t = 0 to duration with a fixed dt, calling observer.record every output_every
/// steps (and at t = 0). After every step pending failures are checked and applied (the
/// integrator then restarts: its history belongs to the old topology), and the guard re-checks
/// the step (GuardOptions). The instability monitor (solve/Monitor.hpp) watches every step.
/// Throws NumericalError naming object, node, time and a step to try on divergence or
/// instability.
RunResult runDynamics(system::System& sys, VecX& x, Integrator& integrator, double dt,
                      double duration, long output_every, Observer& observer, double t_start = 0.0,
                      const GuardOptions& guard = {});

}  // namespace moorfarm::solve
