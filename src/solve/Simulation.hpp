#pragma once
// The driver loop: static equilibrium, then time stepping with output on a schedule. Output is
// handed to an Observer (the HDF5 recorder lives in io); this layer does no I/O itself.
#include <string>

#include "core/Types.hpp"
#include "solve/Integrator.hpp"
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
};

/// Chooses dt from the solver settings and the scene's stable-step estimate. Throws InputError
/// (giving the estimate) if the requested dt exceeds dt_margin x estimate and `force` is false.
struct TimeStepChoice {
  double dt;
  system::System::StepEstimate estimate;
};
TimeStepChoice chooseTimeStep(const system::SolverSpec& solver, const system::System& sys,
                              bool force);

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
};
/// Step from t = 0 to duration with a fixed dt, calling observer.record every output_every
/// steps (and at t = 0). After every step pending failures are checked and applied (the
/// integrator then restarts: its history belongs to the old topology). Throws NumericalError
/// naming object, node and time on divergence.
RunResult runDynamics(system::System& sys, VecX& x, Integrator& integrator, double dt,
                      double duration, long output_every, Observer& observer, double t_start = 0.0);

}  // namespace moorfarm::solve
