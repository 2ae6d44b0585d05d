#include "app/Coupling.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "app/FarmRun.hpp"
#include "parallel/MpiExchange.hpp"
#include "solve/Simulation.hpp"

namespace moorfarm::app {
namespace {
struct Quiet final : solve::Observer {
  void record(double, const system::System&) override {}
};
}  // namespace

Coupling::Coupling(const std::string& farm_file, const std::vector<std::string>& overrides, MPI_Comm comm)
    : spec_(io::readFarm(farm_file, overrides)) {
  if (spec_.solver.accuracy > 0.0)
    throw InputError(farm_file + ": solver.accuracy chooses the step from a pilot of the whole run, which a coupled "
                     "code steps as it goes: give solver.scheme and solver.dt (or solver.cfl) for coupling");
  if (spec_.platforms.empty())
    throw InputError(farm_file + ": the farm has no platforms for a coupled code to move");
  // The platforms marked `motion: {type: coupled}` are the coupler's; with none marked, all are.
  for (int k = 0; k < static_cast<int>(spec_.platforms.size()); ++k)
    if (spec_.platforms[k].motion.kind == model::Motion::Kind::External) coupled_.push_back(k);
  if (coupled_.empty())
    for (int k = 0; k < static_cast<int>(spec_.platforms.size()); ++k) coupled_.push_back(k);
  for (int k : coupled_) {
    spec_.platforms[k].motion = model::Motion{};
    spec_.platforms[k].motion.kind = model::Motion::Kind::External;
  }
  // Across ranks as a run is split (app/FarmRun.hpp); alone, no MPI at all.
  system::Ownership own;
  if (comm != MPI_COMM_NULL) {
    FarmSplit split = splitFarm(spec_, comm);
    own = std::move(split.own);
    exchange_ = std::move(split.exchange);
  }
  sys_ = std::make_unique<system::System>(spec_, own, exchange_.get());
  if (exchange_) exchange_->rebuild(*sys_);
  // A platform's loads come from the rank that integrates its cluster: the one that owns its
  // points and rods (a cluster is never split).
  for (int k : coupled_) {
    int mine = -1;  // whether this rank owns its first coupled point or rod (-1: it has none)
    for (int p = 0; p < static_cast<int>(spec_.points.size()) && mine < 0; ++p)
      if (spec_.points[p].kind == model::PointKind::Coupled && spec_.points[p].platform == k) mine = sys_->ownsPoint(p);
    for (int r = 0; r < static_cast<int>(spec_.rods.size()) && mine < 0; ++r)
      if (spec_.rods[r].kind == model::RodKind::Coupled && spec_.rods[r].platform == k) mine = sys_->ownsRod(r);
    owns_.push_back(mine < 0 ? own.rank == 0 : mine == 1);  // nothing hangs from it: rank 0 reports its zeros
  }
  integrator_ = solve::makeIntegrator(spec_.solver.scheme);
  const VecX x0 = sys_->initialState();
  // As a run: a dt above the limit of the shapes the coupling starts from is refused, and
  // with statics those are the equilibrium init() solves (the first-guess shapes only set a
  // provisional step here).
  sys_->setGuardProvisional(spec_.statics.enabled);
  dt_ = solve::chooseTimeStep(spec_.solver, *sys_, spec_.statics.enabled, &x0).dt;
  sys_->setGuardProvisional(false);
  pose_.assign(coupled_.size(), {});
  motion_.assign(coupled_.size(), model::Motion{});
}

void Coupling::init(const double* poses) {
  for (int k = 0; k < platforms(); ++k) {
    std::copy(poses + 6 * k, poses + 6 * k + 6, pose_[k].begin());
    model::Motion m = spec_.platforms[coupled_[k]].motion;
    m.t0 = 0.0;
    m.t1 = 1.0;
    m.q0 = m.q1 = pose_[k];
    sys_->setPlatformMotion(coupled_[k], m);
    motion_[k] = m;
  }
  t_ = 0.0;
  x_ = sys_->initialState();
  if (spec_.statics.enabled) {
    const auto r = solve::solveStatics(*sys_, x_, spec_.statics, nullptr);
    if (!r.converged)
      throw NumericalError("coupling: static equilibrium not reached (residual " +
                               std::to_string(r.residual) + " m/s^2)",
                           "statics", -1, 0.0, 0.0);
  }
  // The guard where the coupling starts (it evaluates the system at x_).
  dt_ = solve::chooseTimeStep(spec_.solver, *sys_, false, &x_).dt;
}

void Coupling::step(const double* poses, double dt) {
  const long n = std::lround(dt / dt_);
  if (n < 1 || std::abs(n * dt_ - dt) > 1e-9 * dt) {
    std::ostringstream m;
    m << "coupling: a coupling step of " << dt << " s is not a whole number of the farm's time "
      << "step " << dt_ << " s (solver.dt)";
    throw InputError(m.str());
  }
  for (int k = 0; k < platforms(); ++k) {
    model::Motion m = spec_.platforms[coupled_[k]].motion;
    m.t0 = t_;
    m.t1 = t_ + dt;
    m.q0 = pose_[k];
    std::copy(poses + 6 * k, poses + 6 * k + 6, m.q1.begin());
    pose_[k] = m.q1;
    sys_->setPlatformMotion(coupled_[k], m);
    motion_[k] = m;
  }
  Quiet quiet;
  solve::GuardOptions guard;
  guard.refuse = true;
  guard.dt_margin = spec_.solver.dt_margin;
  guard.run_duration = spec_.solver.duration;
  solve::runDynamics(*sys_, x_, *integrator_, dt_, n * dt_, 1L << 40, quiet, t_, guard);
  t_ += n * dt_;
}

void Coupling::save() {
  auto s = std::make_unique<Saved>();
  s->x = x_;
  s->t = t_;
  s->pose = pose_;
  s->motion = motion_;
  s->integrator = integrator_->clone();
  s->waves = sys_->waveCaches();
  s->pending_failures = sys_->pendingFailures();
  saved_ = std::move(s);
}

void Coupling::restore() {
  if (!saved_) throw InputError("coupling: restore without a saved state (call save first)");
  if (sys_->pendingFailures() != saved_->pending_failures) {
    std::ostringstream m;
    m << "coupling: a line failed after the state was saved at t = " << saved_->t
      << " s; a restore cannot undo a failure (save again after it)";
    throw InputError(m.str());
  }
  x_ = saved_->x;
  t_ = saved_->t;
  pose_ = saved_->pose;
  motion_ = saved_->motion;
  integrator_ = saved_->integrator->clone();  // the saved one stays for another restore
  sys_->setWaveCaches(saved_->waves);
  // The platforms moving as they were at the saved time, and the system evaluated there, so
  // loads() reads the loads it read then.
  for (int k = 0; k < platforms(); ++k) sys_->setPlatformMotion(coupled_[k], motion_[k]);
  VecX dx(x_.size());
  sys_->rhs(t_, x_, dx);
}

void Coupling::loads(double* out) const {
  std::vector<double> all(6 * static_cast<std::size_t>(platforms()), 0.0);
  for (int k = 0; k < platforms(); ++k) {
    if (!owns_[k]) continue;
    const core::Vec6 f = sys_->platformMooringLoad(coupled_[k], t_);
    std::copy(f.data(), f.data() + 6, all.begin() + 6 * k);
  }
  if (exchange_) exchange_->fromOwners(all);  // the owner's values, bit for bit, on every rank
  std::copy(all.begin(), all.end(), out);
}

}  // namespace moorfarm::app
