#include "solve/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "solve/Monitor.hpp"

namespace moorfarm::solve {

std::string stepRefusal(const system::SolverSpec& solver, const TimeStepChoice& c) {
  std::ostringstream m;
  m << "solver.dt: " << c.dt << " s exceeds the stable step of this scene with scheme " << solver.scheme
    << ", " << c.estimate.dt << " s (" << c.estimate.what << "), times solver.dt_margin = " << solver.dt_margin
    << "; allowed: dt <= " << solver.dt_margin * c.estimate.dt << " s. ";
  if (c.estimate.undamped)
    m << "That mode has no damping and " << solver.scheme << " amplifies such a mode at every step (the limit "
      << "keeps its growth under " << kAllowedGrowth << "x over the " << solver.duration << " s run): "
      << c.estimate.advice << ". ";
  m << "Use a smaller solver.dt or set solver.cfl instead (--force starts it anyway; the instability "
       "monitor still stops it if it goes unstable).";
  return m.str();
}

TimeStepChoice chooseTimeStep(const system::SolverSpec& solver, system::System& sys, bool force,
                              const VecX* state) {
  if (state) {
    VecX dxdt(state->size());
    sys.rhs(0.0, *state, dxdt);
  }
  const auto scheme = makeIntegrator(solver.scheme);
  TimeStepChoice c{0.0, guardLimit(sys, *scheme, solver.duration)};
  c.dt = solver.dt > 0.0 ? solver.dt : solver.cfl * c.estimate.dt;
  if (solver.dt > 0.0 && solver.shorten_above_limit) c.dt = std::min(c.dt, solver.dt_margin * c.estimate.dt);
  if (c.dt > solver.dt_margin * c.estimate.dt && !force) throw InputError(stepRefusal(solver, c));
  return c;
}

StaticsResult solveStatics(system::System& sys, VecX& x, const system::StaticsSpec& spec,
                           Observer* observer) {
  StaticsResult res;
  // Semi-implicit Euler with the damping evaluated explicitly is stable for a critically
  // damped mode only while omega dt < 2 (sqrt 2 - 1), i.e. about 0.41 of the estimate: the
  // default cfl of 0.3 leaves a margin. Internal damping stays on: it is what removes the
  // highest axial modes, which kinetic damping alone can leave ringing.
  const double dt_estimate = sys.stableTimeStep().dt, dt = spec.cfl * dt_estimate;
  sys.setStatic(true);  // platforms at rest at their t = 0 pose
  struct Restore {
    system::System& s;
    ~Restore() { s.setStatic(false), s.setRelaxedMasses(0.0); }
  } restore{sys};
  const int check_every = 20;
  VecX dxdt(x.size()), probe(x.size());
  sys.zeroVelocities(x);
  double ke_prev = 0.0;
  for (int it = 0;; ++it) {
    if (it % check_every == 0) {
      // The residual with the bodies' real masses: the tolerance means what it always has.
      probe = x;
      sys.zeroVelocities(probe);
      sys.setRelaxedMasses(0.0);
      sys.rhs(0.0, probe, dxdt);
      sys.setRelaxedMasses(spec.relax_masses ? dt_estimate : 0.0);
      res.residual = sys.maxAcceleration(dxdt);
      res.iterations = it;
      if (!std::isfinite(res.residual)) return res;
      if (res.residual < spec.tolerance) {
        res.converged = true;
        x = probe;
        return res;
      }
      if (it == 0 && !(dt_estimate < 1e299)) {
        // Something moves and nothing gives it a stiffness (no line, no hydrostatics): no
        // pseudo-time step exists, and no equilibrium it could relax to.
        int index = -1, node = -1;
        std::string mine;
        if (sys.maxAccelerationHere(dxdt, &index) == res.residual && index >= 0) mine = sys.describeStateIndex(index, &node);
        throw InputError("statics: " + sys.agreeMessage(mine) + " accelerates at " + std::to_string(res.residual) +
                         " m/s^2 with nothing to hold it (no line, no hydrostatic stiffness), so there is no static "
                         "equilibrium to relax to; set statics.enabled: false to start the dynamics from the given positions");
      }
      if (it >= spec.max_iterations) {
        // Where it fails to settle: the rank that holds the largest residual names it.
        int index = -1, node = -1;
        std::string mine;
        if (sys.maxAccelerationHere(dxdt, &index) == res.residual && index >= 0) {
          mine = sys.describeStateIndex(index, &node);
          if (node > 0) mine += ", node " + std::to_string(node);
        }
        res.where = sys.agreeMessage(mine);
        return res;
      }
      if (observer && it % (check_every * 500) == 0) {
        std::ostringstream d;
        d << "residual " << res.residual << " m/s^2 (tolerance " << spec.tolerance << ")";
        // Progress on a log scale: from a residual of ~g down to the tolerance.
        const double f = std::log(9.81 / res.residual) / std::log(9.81 / spec.tolerance);
        observer->progress("statics", std::clamp(f, 0.0, 1.0), d.str());
      }
    }
    sys.rhs(0.0, x, dxdt);
    sys.semiImplicitStep(x, dxdt, dt);
    // Kinetic damping: at a peak of kinetic energy the system is passing through its
    // equilibrium configuration along the dominant mode; stopping there removes that energy.
    const double ke = sys.kineticEnergy(x);
    if (ke < ke_prev) {
      sys.zeroVelocities(x);
      ke_prev = 0.0;
    } else {
      ke_prev = ke;
    }
  }
}

RunResult runDynamics(system::System& sys, VecX& x, Integrator& integrator, double dt0,
                      double duration, long output_every, Observer& observer, double t_start,
                      const GuardOptions& guard) {
  RunResult r;
  sys.settleViscoStates(x);  // a viscoelastic line starts at rest in its shape (once per System)
  // The step, and the clock and record schedule kept in whole steps of it: a change of step
  // (GuardOptions::adapt) starts a new stretch at the time it happens.
  double dt = dt0, t_stretch = t_start;
  long stretch_steps = 0, remaining = std::lround(duration / dt), to_record = output_every, every = output_every;
  const double run_duration = guard.run_duration > 0.0 ? guard.run_duration : duration;
  const RhsFn f = [&sys](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  InstabilityMonitor monitor(InstabilityMonitor::slowestPace(integrator), dt);
  bool changed = false;  // a failure or a change of step since the last record (RecordHook)
  // The guard again, on the scene as it is now (after a failure, or a line reaching the
  // seabed): stop here if dt is no longer stable, unless the run was forced, or shorten the
  // step when it may.
  // The guard's limit on the scene as it is at time t, over what is left of the run (collective).
  auto limitNow = [&](double t) { return guardLimit(sys, integrator, std::max(1.0, t_start + run_duration - t)); };
  auto recheck = [&](double t, const std::string& why) {
    if (!guard.refuse && !guard.adapt) return;  // the same on every rank: guardLimit is collective
    const StepLimit lim = limitNow(t);
    const double allowed = guard.dt_margin * lim.dt;
    if (dt <= allowed) return;
    const double q = std::ceil(dt / allowed * (1.0 + 1e-12));
    if (guard.adapt && q <= 1e6) {
      const long n = static_cast<long>(q);
      dt /= n;
      t_stretch = t, stretch_steps = 0;
      remaining *= n, to_record *= n, every *= n;
      changed = true;
      integrator.reset();  // its history holds the old step
      monitor = InstabilityMonitor(InstabilityMonitor::slowestPace(integrator), dt);
      std::ostringstream m;
      m << why << ": the stable step is now " << lim.dt << " s (" << lim.what << ")";
      observer.stepChanged(t, dt, m.str());
      return;
    }
    std::ostringstream m;
    m << why << " at t = " << t << " s: the stable step is now " << lim.dt << " s (" << lim.what
      << "), below dt = " << dt << " s; rerun with solver.dt <= " << allowed << " s";
    if (lim.undamped) m << ", or " << lim.advice;
    throw NumericalError(m.str(), lim.what, -1, t, lim.dt);
  };
  // f(t, x) at the start of every step, evaluated here once and used three times: by the
  // failure triggers, by the recorder, and as the integrator's first stage.
  VecX start(x.size());
  double t = t_start;
  // Failures are located within the step (System::locateFailure): the step is taken again up to
  // the instant the failure's time comes or its watched tension crosses the threshold, the
  // failure applied there, and the rest of the step taken after it. A failure's time is then as
  // accurate as the interpolation (second order in dt), not the step (first order: a cascade's
  // next failure, and everything after it, would be off by up to a step at every scheme).
  VecX previous;                         // x at the start of the step, while failures pend
  std::vector<double> watch, watch_now;  // the watched tensions at the start and end of the step
  auto apply = [&](int due) {
    const auto events = sys.applyFailures(t, x, start, due);
    if (events.empty()) return false;
    changed = true;
    integrator.reset();  // its history belongs to the old topology
    monitor.restart();   // and so does the monitor's
    for (const auto& e : events) observer.event(e, sys);
    return true;
  };
  auto evaluate = [&](bool stepped) {
    sys.rhs(t, x, start);
    if (!guard.failures || !sys.failuresPending()) return;
    bool failed = false, due = !stepped || sys.breakingWatched();
    if (stepped) {
      sys.watchedTensions(watch_now);
      const auto c = sys.locateFailure(t - dt, t, watch, watch_now);
      // Nothing crossed and nothing timed within the step: no failure is due at its end either
      // (the watched tensions are agreed by every rank), and the per-step look of applyFailures
      // (a collective) is skipped unless breaking strengths are watched.
      due = due || c.failure >= 0;
      if (c.failure >= 0 && c.fraction < 1.0 - 1e-9) {
        const double t_end = t, t0 = t - dt, h = c.fraction * dt;
        x = previous;
        integrator.reset();
        double clock = t0;
        if (h > 0.0) {
          integrator.step(f, clock, x, h);
          sys.updateMemory(x, h);
        }
        t = t0 + h;
        sys.rhs(t, x, start);
        apply(c.failure);
        // The rest of the step, in pieces the guard allows the scene the failure left.
        const double rest = t_end - t;
        long pieces = 1;
        if (guard.refuse || guard.adapt)
          pieces = std::max(1L, static_cast<long>(std::ceil(rest / (guard.dt_margin * limitNow(t).dt) * (1.0 - 1e-12))));
        for (long i = 1; i <= pieces; ++i) {
          clock = t;
          integrator.step(f, clock, x, rest / pieces, i == 1 ? &start : nullptr);
          sys.updateMemory(x, rest / pieces);
          t = i == pieces ? t_end : t + rest / pieces;
        }
        integrator.reset();
        sys.rhs(t, x, start);
        failed = true;
      }
    }
    if (due) failed = apply(-1) || failed;  // what is due at the step's end (or left of it)
    if (failed) recheck(t, "after the failure");
    if (sys.failuresPending()) {
      if (failed) sys.watchedTensions(watch);
      else std::swap(watch, watch_now);
    }
  };
  // A record: the hook first (it may step the system elsewhere and then asks for (t, x) again).
  auto record = [&]() {
    if (guard.hook && guard.hook->atRecord(t, x, dt, changed, sys)) sys.rhs(t, x, start);
    changed = false;
    observer.record(t, sys);
  };
  evaluate(false);
  if (guard.failures && sys.failuresPending()) sys.watchedTensions(watch);
  record();
  // With nothing driving the scene its mechanical energy can only fall (drag, damping and the
  // seabed dissipate; a failure turns elastic energy into motion): every 32 steps it is held to
  // its start plus 1 % of the scale: the lines' elastic energy at the start, the largest
  // kinetic energy seen (a stable scheme's error on motion that is there is a small part of
  // it) and the work of lifting every wet weight by 1 mm. Only a numerical instability adds
  // energy; held to that, one that grows a point's swing on a single stiff segment is seen once
  // the swing holds a few per cent of the elastic energy.
  const bool unforced = sys.unforced();
  double energy0 = std::nan(""), energy_scale = 0.0, kinetic_max = 0.0;
  if (unforced) {
    double kinetic = 0.0;
    energy0 = sys.mechanicalEnergy(&energy_scale, &kinetic);
    kinetic_max = kinetic;
  }
  const long progress_every = std::max(1L, remaining / 200);
  // Anything beyond 1e7 m or m/s is a run that has blown up, even before it turns into NaN.
  const double blowup = 1e7;
  while (remaining > 0) {
    if (guard.failures && sys.failuresPending()) previous = x;
    integrator.step(f, t, x, dt, &start);
    sys.updateMemory(x, dt);  // a Syrope rope's memory, VIV's: between steps, not within them
    --remaining, ++r.steps, --to_record;
    t = t_stretch + double(++stretch_steps) * dt;  // no accumulated round-off in the clock
    const long step = r.steps;
    // One vectorised reduction per step (and one flag over the ranks): false for NaN,
    // infinity or a runaway value. The lowest rank that has it names the object.
    const std::string unstable = monitor.afterStep(sys, x, stretch_steps, t);
    if (sys.diverged(x, blowup, !unstable.empty())) {
      std::string message, object;
      int node = -1;
      const double suggested = 0.5 * dt;
      if (!(x.squaredNorm() < blowup * blowup)) {
        int bad = 0;
        while (bad + 1 < x.size() && std::abs(x[bad]) < blowup) ++bad;
        object = sys.describeStateIndex(bad, &node);
        std::ostringstream m;
        m << "the simulation diverged at t = " << t << " s in " << object << ", node " << node
          << " (a state value became " << x[bad] << ") with dt = " << dt
          << " s; try solver.dt = " << suggested << " s or a smaller solver.cfl";
        message = m.str();
      }
      message = sys.agreeMessage(message);
      throw NumericalError(message, object, node, t, suggested);
    }
    if (sys.unstableSomewhere()) {
      std::ostringstream m;
      if (!unstable.empty())
        m << unstable << " with dt = " << dt << " s; try solver.dt = " << 0.5 * dt << " s";
      const std::string message = sys.agreeMessage(m.str());
      throw NumericalError(message, message.substr(0, message.find(" went")), -1, t, 0.5 * dt);
    }
    if (sys.contactOutsideGuard()) recheck(t, "a line the guard found clear of the seabed touched it");
    evaluate(true);
    if (unforced && step % 32 == 0) {
      double scale = 0.0, kinetic = 0.0;
      const double e = sys.mechanicalEnergy(&scale, &kinetic);
      kinetic_max = std::max(kinetic_max, kinetic);
      const double allowed = 0.01 * (energy_scale + kinetic_max);
      if (std::isnan(energy0)) {
        energy0 = e, energy_scale = scale;
      } else if (e > energy0 + allowed) {
        std::ostringstream m;
        m << "the run went numerically unstable: with nothing driving the scene its mechanical energy grew by "
          << e - energy0 << " J (" << 100.0 * (e - energy0) / (energy_scale + kinetic_max)
          << " % of its elastic energy, largest kinetic energy and weight x 1 mm) by t = " << t << " s with dt = " << dt
          << " s; try solver.dt = " << 0.5 * dt << " s";
        throw NumericalError(m.str(), "scene", -1, t, 0.5 * dt);
      }
    }
    if (to_record == 0 || remaining == 0) record(), to_record = every;
    if (step % progress_every == 0) {
      std::ostringstream d;
      d << "t = " << t << " of " << duration << " s";
      observer.progress("dynamics", (t - t_start) / duration, d.str());
    }
  }
  r.t_end = t;
  r.dt_end = dt;
  return r;
}

}  // namespace moorfarm::solve
