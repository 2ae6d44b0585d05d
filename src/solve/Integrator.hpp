#pragma once
// Explicit time integrators over one contiguous state vector (one layout for every object, so a scheme is a few vector operations). The integrator
// owns the state's history (Adams-Bashforth derivatives); the model only evaluates f(t, x).
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::solve {

/// dx/dt = f(t, x). Writes into dxdt, which has x's size.
using RhsFn = std::function<void(double t, const VecX& x, VecX& dxdt)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advance x from t to t + dt in place; t is advanced too. `start`, when given, is
  /// f(t, x) already evaluated by the caller: the first stage then costs nothing.
  virtual void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start = nullptr) = 0;
  /// Forget any history (after a topology change or a change of dt).
  virtual void reset() {}
  /// A copy with this one's history (a multistep scheme's past derivatives), so that a run
  /// saved and restored goes on as if it had not been (the coupling's save and restore).
  virtual std::unique_ptr<Integrator> clone() const = 0;
  /// Right-hand-side evaluations per step, once started.
  virtual int evaluationsPerStep() const = 0;
  /// Nominal order of accuracy.
  virtual int order() const = 0;
  /// How far the scheme reaches along the negative real axis (lambda dt) before it turns
  /// unstable, relative to forward Euler's 2: the scene's stable-step estimate (2 / |lambda|)
  /// times this is the scheme's own limit.
  virtual double stabilityScale() const = 0;
  /// Spectral radius of one step applied to y' = lambda y, as a function of z = lambda dt:
  /// |R(z)| for a Runge-Kutta scheme, the largest root modulus of the characteristic
  /// polynomial for a multistep one. A mode grows by this factor every step; the stability
  /// region is where it is at most 1 (solve/Stability.hpp holds modes against it).
  virtual double amplification(std::complex<double> z) const = 0;
};

/// Build an integrator by name. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name);
/// The names makeIntegrator accepts, for messages and docs.
std::vector<std::string> integratorNames();

}  // namespace moorfarm::solve
