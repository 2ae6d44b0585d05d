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

/// The farm as the coupling runs it: the platforms marked `motion: {type: coupled}` (with
/// none marked, all) moved by the coupler (`coupled` their indices), at their placements until
/// init().
system::FarmSpec coupledFarm(const std::string& farm_file, const std::vector<std::string>& overrides,
                             std::vector<int>& coupled) {
  system::FarmSpec spec = io::readFarm(farm_file, overrides);
  if (spec.solver.accuracy > 0.0)
    throw InputError(farm_file + ": solver.accuracy chooses the step from a pilot of the whole run, which a coupled "
                     "code steps as it goes: give solver.scheme and solver.dt (or solver.cfl) for coupling");
  if (spec.platforms.empty()) throw InputError(farm_file + ": the farm has no platforms for a coupled code to move");
  for (int k = 0; k < static_cast<int>(spec.platforms.size()); ++k)
    if (spec.platforms[k].motion.kind == model::Motion::Kind::External) coupled.push_back(k);
  if (coupled.empty())
    for (int k = 0; k < static_cast<int>(spec.platforms.size()); ++k) coupled.push_back(k);
  for (int k : coupled) {
    spec.platforms[k].motion = model::Motion{};
    spec.platforms[k].motion.kind = model::Motion::Kind::External;
  }
  return spec;
}

}  // namespace

Coupling::Coupling(const std::string& farm_file, const std::vector<std::string>& overrides, MPI_Comm comm) {
  // Split, built and its step chosen as a run is (app/FarmRun.hpp): a dt above the limit of
  // the shapes the coupling starts from is refused, and with statics those are the
  // equilibrium init() solves (the first-guess shapes only set a provisional step here).
  FarmRunOptions options;
  options.coupled = true;
  run_ = std::make_unique<FarmRun>(coupledFarm(farm_file, overrides, coupled_), comm, options);
  const system::FarmSpec& spec = run_->spec();
  const system::System& sys = run_->system();
  // A platform's loads come from the rank that integrates its cluster: the one that owns its
  // points and rods (a cluster is never split).
  for (int k : coupled_) {
    int mine = -1;  // whether this rank owns its first coupled point or rod (-1: it has none)
    for (int p = 0; p < static_cast<int>(spec.points.size()) && mine < 0; ++p)
      if (spec.points[p].kind == model::PointKind::Coupled && spec.points[p].platform == k) mine = sys.ownsPoint(p);
    for (int r = 0; r < static_cast<int>(spec.rods.size()) && mine < 0; ++r)
      if (spec.rods[r].kind == model::RodKind::Coupled && spec.rods[r].platform == k) mine = sys.ownsRod(r);
    owns_.push_back(mine < 0 ? run_->rank() == 0 : mine == 1);  // nothing hangs from it: rank 0 reports its zeros
  }
  integrator_ = solve::makeIntegrator(spec.solver.scheme);
  pose_.assign(coupled_.size(), {});
  motion_.assign(coupled_.size(), model::Motion{});
}

Coupling::~Coupling() = default;

const std::string& Coupling::platformName(int k) const { return run_->spec().platforms[coupled_[k]].name; }

const system::System& Coupling::system() const { return run_->system(); }

void Coupling::init(const double* poses) {
  system::System& sys = run_->system();
  for (int k = 0; k < platforms(); ++k) {
    std::copy(poses + 6 * k, poses + 6 * k + 6, pose_[k].begin());
    model::Motion m = run_->spec().platforms[coupled_[k]].motion;
    m.t0 = 0.0;
    m.t1 = 1.0;
    m.q0 = m.q1 = pose_[k];
    sys.setPlatformMotion(coupled_[k], m);
    motion_[k] = m;
  }
  t_ = 0.0;
  x_ = sys.initialState();
  run_->statics(x_, nullptr);  // then the guard where the coupling starts
}

void Coupling::step(const double* poses, double dt) {
  const double farm_dt = run_->step().dt;
  const long n = std::lround(dt / farm_dt);
  if (n < 1 || std::abs(n * farm_dt - dt) > 1e-9 * dt) {
    std::ostringstream m;
    m << "coupling: a coupling step of " << dt << " s is not a whole number of the farm's time "
      << "step " << farm_dt << " s (solver.dt)";
    throw InputError(m.str());
  }
  system::System& sys = run_->system();
  for (int k = 0; k < platforms(); ++k) {
    model::Motion m = run_->spec().platforms[coupled_[k]].motion;
    m.t0 = t_;
    m.t1 = t_ + dt;
    m.q0 = pose_[k];
    std::copy(poses + 6 * k, poses + 6 * k + 6, m.q1.begin());
    pose_[k] = m.q1;
    sys.setPlatformMotion(coupled_[k], m);
    motion_[k] = m;
  }
  run_->advance(x_, t_, n * farm_dt, *integrator_);
  // The coupling's clock, t + n dt rounded once (as a fused multiply-add: the same on every
  // build, with or without FMA instructions, and as it was when the compiler fused it).
  t_ = std::fma(static_cast<double>(n), farm_dt, t_);
}

void Coupling::save() {
  auto s = std::make_unique<Saved>();
  s->x = x_;
  s->t = t_;
  s->pose = pose_;
  s->motion = motion_;
  s->integrator = integrator_->clone();
  s->waves = run_->system().waveCaches();
  s->pending_failures = run_->system().pendingFailures();
  saved_ = std::move(s);
}

void Coupling::restore() {
  if (!saved_) throw InputError("coupling: restore without a saved state (call save first)");
  system::System& sys = run_->system();
  if (sys.pendingFailures() != saved_->pending_failures) {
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
  sys.setWaveCaches(saved_->waves);
  // The platforms moving as they were at the saved time, and the system evaluated there, so
  // loads() reads the loads it read then.
  for (int k = 0; k < platforms(); ++k) sys.setPlatformMotion(coupled_[k], motion_[k]);
  VecX dx(x_.size());
  sys.rhs(t_, x_, dx);
}

void Coupling::loads(double* out) const {
  std::vector<double> all(6 * static_cast<std::size_t>(platforms()), 0.0);
  for (int k = 0; k < platforms(); ++k) {
    if (!owns_[k]) continue;
    const core::Vec6 f = run_->system().platformMooringLoad(coupled_[k], t_);
    std::copy(f.data(), f.data() + 6, all.begin() + 6 * k);
  }
  if (parallel::MpiExchange* exchange = run_->exchange())
    exchange->fromOwners(all);  // the owner's values, bit for bit, on every rank
  std::copy(all.begin(), all.end(), out);
}

}  // namespace moorfarm::app
