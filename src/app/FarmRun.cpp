#include "app/FarmRun.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "parallel/WorkQueue.hpp"

namespace moorfarm::app {

FarmSplit splitFarm(const system::FarmSpec& spec, MPI_Comm comm) {
  FarmSplit s;
  if (comm == MPI_COMM_NULL) return s;  // alone, without MPI: everything rank 0's
  const parallel::Comm ranks(comm);
  s.own.rank = ranks.rank();
  const int size = ranks.size();
  // On several ranks: the partition by mooring cluster (the same on every rank, so a bad
  // request fails everywhere alike), and the exchange that links the parts.
  if (size > 1) {
    s.part = parallel::partitionFarm(spec, size);
    s.own.line_rank = s.part.line_rank;
    s.own.point_rank = s.part.point_rank;
    s.own.body_rank = s.part.body_rank;
    s.own.rod_rank = s.part.rod_rank;
    s.exchange = std::make_unique<parallel::MpiExchange>(comm);
  }
  return s;
}

FarmRun::FarmRun(const system::FarmSpec& spec, MPI_Comm comm, FarmRunOptions options)
    : spec_(spec), force_(options.force), coupled_(options.coupled) {
  FarmSplit split = splitFarm(spec_, comm);
  own_ = std::move(split.own);
  part_ = std::move(split.part);
  exchange_ = std::move(split.exchange);
  sys_ = std::make_unique<system::System>(spec_, own_, exchange_.get());
  if (exchange_) exchange_->rebuild(*sys_);
  // The guard on the initial shapes, before anything is written. Without statics they are
  // the run's start and a given dt above the limit is refused here. With statics they are a
  // first guess (catenaries, a free point where it was placed) that can stretch or slacken a
  // line far from where the run starts: the estimate sets the provisional step, and the
  // refusal waits for the equilibrium (checkEquilibrium), so that a dt the run's start allows
  // is never refused for a shape the run never has.
  const VecX x0 = sys_->initialState();
  sys_->setGuardProvisional(spec_.statics.enabled);
  step_ = solve::chooseTimeStep(spec_.solver, *sys_, force_ || !hasDynamics() || spec_.statics.enabled, &x0);
  sys_->setGuardProvisional(false);
  roundToRecords();
  checkStepCount();
}

void FarmRun::checkStepCount() const {
  // A run must be one that can be stepped: at a microsecond a step, 1e11 steps are a day and
  // more of one core for the smallest farm.
  if (!hasDynamics()) return;
  const double steps = spec_.solver.duration / step_.dt;
  constexpr double kMaxSteps = 1e11;
  if (!(steps <= kMaxSteps)) {
    std::ostringstream m;
    m << "solver.duration = " << spec_.solver.duration << " s at a step of " << step_.dt << " s is " << steps
      << " steps; allowed: at most " << kMaxSteps << " (shorten solver.duration, or give a larger solver.dt or cfl)";
    throw InputError(m.str());
  }
}

void FarmRun::roundToRecords() {
  // A step of solver.cfl x the limit is shortened to a whole fraction of output.interval, so
  // that records fall on the interval exactly (a coupled code records at its own steps).
  if (coupled_ || !(step_.dt > 0.0)) return;
  if (spec_.solver.dt > 0.0 && step_.dt >= spec_.solver.dt) return;  // a given dt, as given
  const double n = std::ceil(spec_.output.interval / step_.dt * (1.0 - 1e-12));
  step_.dt = spec_.output.interval / n;
}

long FarmRun::recordEvery() const {
  return std::max(1L, std::lround(spec_.output.interval / step_.dt));
}

long FarmRun::recordCount() const {
  return hasDynamics() ? std::lround(std::floor(spec_.solver.duration / spec_.output.interval)) + 1 : 1;
}

solve::StaticsResult FarmRun::statics(VecX& x, solve::Observer* observer) {
  solve::StaticsResult r;
  if (!spec_.statics.enabled) {
    // A coupled farm starts where the coupler's first poses put it: the guard looks there.
    if (coupled_) checkEquilibrium(x, observer);
    else if (hasDynamics() && spec_.solver.accuracy > 0.0) chooseByAccuracy(x, observer);
    return r;
  }
  r = solve::solveStatics(*sys_, x, spec_.statics, observer);
  if (!r.converged && spec_.statics.start_unconverged) {
    // The dynamics start from the solve's last shapes, at rest (statics.unconverged).
    sys_->zeroVelocities(x);
    if (observer) {
      std::ostringstream w;
      w << "static equilibrium not reached: residual " << r.residual << " m/s^2"
        << (r.where.empty() ? "" : " (" + r.where + ")") << " after " << r.iterations
        << " iterations; the dynamics start from there, at rest (statics.unconverged: start_there)";
      observer->warning(0.0, w.str());
    }
    checkEquilibrium(x, observer);
    return r;
  }
  if (!r.converged) {
    std::ostringstream e;
    e << "static equilibrium not reached: the largest residual node acceleration is " << r.residual << " m/s^2"
      << (r.where.empty() ? "" : " (" + r.where + ")") << " after " << r.iterations
      << " iterations, above statics.tolerance = " << spec_.statics.tolerance
      << " m/s^2; raise statics.max_iterations or statics.tolerance, or check that every "
         "line can hang in equilibrium (lengths, anchors, free points)";
    throw NumericalError(e.str(), "statics", -1, 0.0, 0.0);
  }
  checkEquilibrium(x, observer);
  return r;
}

void FarmRun::adoptEquilibrium(VecX& x, const VecX& equilibrium) {
  if (equilibrium.size() != x.size())
    throw std::invalid_argument("an equilibrium of " + std::to_string(equilibrium.size()) + " states for a farm of " +
                                std::to_string(x.size()));
  x = equilibrium;
  checkEquilibrium(x, nullptr);
}

void FarmRun::checkEquilibrium(const VecX& x, solve::Observer* observer) {
  if (hasDynamics()) {
    // The guard once more on the equilibrium (its tensions and which lines reach the seabed).
    // A step chosen by solver.cfl follows the guard on the equilibrium (records stay on the
    // output interval: the step divides it); a given solver.dt it no longer allows is refused.
    const auto again = solve::chooseTimeStep(spec_.solver, *sys_, true, &x);
    if (!spec_.solver.stepMayShorten() && !force_ && step_.dt > spec_.solver.dt_margin * again.estimate.dt)
      solve::chooseTimeStep(spec_.solver, *sys_, false);  // throws the guard's refusal
    if (spec_.solver.stepMayShorten()) {
      step_.dt = again.dt;
      roundToRecords();
      checkStepCount();
    }
    step_.estimate = again.estimate;
    if (observer) tellShortening(*observer);
    if (spec_.solver.accuracy > 0.0) chooseByAccuracy(x, observer);
  }
}

void FarmRun::chooseByAccuracy(const VecX& x, solve::Observer* observer) {
  // Each pilot run gets a system of its own in the starting topology (a failure in the window
  // changes it); the exchange follows it there and comes back to the run's system after.
  std::string note;
  double split = 0.0;
  const system::FarmSpec pilot = solve::pilotFarm(spec_, &note, &split);
  auto fresh = [&]() -> system::System& {
    pilot_sys_ = std::make_unique<system::System>(pilot, own_, exchange_.get());
    if (exchange_) exchange_->rebuild(*pilot_sys_);
    return *pilot_sys_;
  };
  struct Back {
    FarmRun& run;
    ~Back() {
      run.pilot_sys_.reset();
      if (run.exchange_) run.exchange_->rebuild(*run.sys_);
    }
  } back{*this};
  VecX dxdt(x.size());
  sys_->rhs(0.0, x, dxdt);  // the guard's modes at the start, for every scheme's limit
  int trials = 0;
  auto progress = [&](const solve::AccuracyTrial& t) {
    if (!observer) return;
    std::ostringstream d;
    d << "trial " << ++trials << ": " << t.scheme << " at dt = " << t.dt << " s, error ";
    if (t.unstable) d << "unstable";
    else d << t.error;
    observer->progress("pilot", -1.0, d.str());
  };
  accuracy_ = solve::chooseForAccuracy(spec_.solver, spec_.output.interval, *sys_, x, fresh, split, progress);
  accuracy_->note = note;
  spec_.solver.scheme = accuracy_->scheme;
  // The chosen step is on the output interval already; the guard's estimate is the scheme's.
  const auto scheme = solve::makeIntegrator(accuracy_->scheme);
  step_.estimate = solve::guardLimit(*sys_, *scheme, spec_.solver.duration);
  step_.dt = accuracy_->dt;
  checkStepCount();
}

void FarmRun::tellShortening(solve::Observer& observer) {
  // A given dt above the limit, shortened (solver.dt_above_limit: shorten): said once, where the
  // step is known (after statics, or as the dynamics start without them).
  if (shortening_told_ || !(spec_.solver.dt > 0.0) || !(step_.dt < spec_.solver.dt)) return;
  std::ostringstream why;
  why << "solver.dt " << spec_.solver.dt << " s is above the stable step of this scene with " << spec_.solver.scheme
      << ", " << step_.estimate.dt << " s (" << step_.estimate.what << "); solver.dt_above_limit: shorten";
  observer.stepChanged(0.0, step_.dt, why.str());
  shortening_told_ = true;
}

solve::RunResult FarmRun::dynamics(VecX& x, solve::Observer& observer) {
  tellShortening(observer);
  auto integrator = solve::makeIntegrator(spec_.solver.scheme);
  solve::GuardOptions guard;
  guard.refuse = !force_;
  guard.adapt = spec_.solver.stepMayShorten();  // a step the guard or the pilot chose, or a largest step
  guard.dt_margin = spec_.solver.dt_margin;
  checks_.reset();
  if (accuracy_ && spec_.solver.accuracy_checks > 0.0) {
    checks_ = std::make_unique<solve::AccuracyCheck>(*accuracy_, spec_.solver.duration, spec_.output.interval,
                                                     spec_.solver.accuracy_checks);
    checks_->warn = [&observer, target = accuracy_->target](const solve::AccuracyCheckResult& r) {
      std::ostringstream m;
      m << "accuracy: from t = " << r.t0 << " to " << r.t1 << " s" << (r.after_failure ? " (after a failure)" : "")
        << " the tension error of line " << r.line << " is about " << r.error << ", above the target " << target
        << " (the span run again at half the step); a smaller solver.accuracy, or solver.scheme and solver.dt, "
           "would meet it there";
      observer.warning(r.t1, m.str());
    };
    guard.hook = checks_.get();
  }
  // The warning callback holds the observer, which lives only as long as this run.
  struct Unhook {
    std::unique_ptr<solve::AccuracyCheck>& checks;
    ~Unhook() {
      if (checks) checks->warn = nullptr;
    }
  } unhook{checks_};
  const solve::RunResult r = solve::runDynamics(*sys_, x, *integrator, step_.dt, spec_.solver.duration, recordEvery(),
                                                observer, 0.0, guard);
  for (const std::string& w : sys_->singularBodies()) observer.warning(0.0, w);
  return r;
}

void FarmRun::advance(VecX& x, double t, double span, solve::Integrator& integrator) {
  struct Quiet final : solve::Observer {
    void record(double, const system::System&) override {}
  } quiet;
  solve::GuardOptions guard;
  guard.refuse = !force_;
  guard.dt_margin = spec_.solver.dt_margin;
  guard.run_duration = spec_.solver.duration;
  solve::runDynamics(*sys_, x, integrator, step_.dt, span, 1L << 40, quiet, t, guard);
}

}  // namespace moorfarm::app
