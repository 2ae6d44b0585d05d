#pragma once
// The stable-step guard: every mode of the scene (model/Mode.hpp) held against a scheme's
// stability region in the complex plane (Integrator::amplification).
//
// A mode with damping sits inside the left half-plane and is stable while lambda dt stays in
// the region. A mode with no damping sits on the imaginary axis, where euler, rk2, heun and
// ab2 amplify it at every dt (rk2 by sqrt(1 + (omega dt)^4 / 4) a step): no step is stable in
// the strict sense, and the guard asks instead that no mode grow by more than
// kAllowedGrowth over the run. The step that keeps every mode below that is the limit.
#include <complex>
#include <string>
#include <vector>

#include "model/Mode.hpp"
#include "solve/Integrator.hpp"
#include "system/System.hpp"

namespace moorfarm::solve {

/// The largest factor by which the scheme may amplify a mode over a whole run. 10 leaves
/// statics residuals and round-off (1e-9 of the tensions and below) invisible, and a mode
/// excited physically (a snap) wrong by at most that factor before drag or damping act.
constexpr double kAllowedGrowth = 10.0;

using model::SceneMode;

/// Largest step dt at which a mode of eigenvalue lambda grows by at most exp(growth_rate dt)
/// a step under the scheme (growth_rate in 1/s). 0 for a mode no step can hold; infinity for
/// lambda = 0.
double stableStep(const Integrator& scheme, std::complex<double> lambda, double growth_rate);

struct StepLimit {
  double dt = 1e300;   ///< the largest stable step [s]
  std::string object;  ///< the object of the mode that sets it
  std::string mechanism;
  std::complex<double> lambda;  ///< that mode's eigenvalue [1/s]
  /// That mode has no damping of its own and the scheme no reach along the imaginary axis:
  /// dt only keeps its growth under kAllowedGrowth over the run.
  bool undamped = false;
  /// "line L1, axial stiffness, undamped": what sets the limit, for messages.
  std::string what = "nothing limits the step";
  /// When undamped: what to change (undampedAdvice), else empty.
  std::string advice;
};

/// The smallest stable step over the modes for a run of `duration` seconds.
StepLimit stepLimit(const std::vector<SceneMode>& modes, const Integrator& scheme, double duration);

/// The scene's limit over every rank (collective): each rank holds the modes of the objects it
/// integrates (System::guardModes, from the last evaluation), the smallest step wins, and the
/// lowest rank that has it describes it. The same on every rank and every partition.
StepLimit guardLimit(system::System& sys, const Integrator& scheme, double duration);

/// What to change when a limit is set by an undamped mode the scheme cannot hold: one
/// sentence naming damping (BA for line axial modes) and the schemes that reach along the
/// imaginary axis (rk4, ab3), with their limits for this mode.
std::string undampedAdvice(const StepLimit& limit, double duration);

}  // namespace moorfarm::solve
