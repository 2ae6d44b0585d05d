#pragma once
// One farm on the ranks of a communicator: the driver of `moorfarm run`, of every case of a
// batch and of the coupling API (app/Coupling.hpp). The farm is split by mooring cluster when
// there are several ranks, the system built, and the time step chosen (an unstable dt
// refused) before anything runs; then the static equilibrium and the guard on it, and the
// dynamics: the whole run with its records, or a coupled code's steps one by one.
#include <mpi.h>

#include <iosfwd>
#include <memory>
#include <optional>

#include "parallel/MpiExchange.hpp"
#include "parallel/Partition.hpp"
#include "solve/Accuracy.hpp"
#include "solve/Simulation.hpp"
#include "system/FarmSpec.hpp"
#include "system/System.hpp"

namespace moorfarm::app {

/// A farm split over the ranks of comm (collective): the partition by mooring cluster, each
/// object's rank, and the exchange that links the parts; on one rank everything is its own and
/// there is no exchange, and MPI_COMM_NULL is one rank without MPI (no MPI call is made).
/// Throws InputError, alike on every rank, for a partition that cannot be made (more ranks
/// than clusters).
struct FarmSplit {
  system::Ownership own;
  parallel::Partition part;
  std::unique_ptr<parallel::MpiExchange> exchange;
};
FarmSplit splitFarm(const system::FarmSpec& spec, MPI_Comm comm);

struct FarmRunOptions {
  bool force = false;  ///< run a dt above the stable estimate instead of refusing it
  /// The steps are a coupled code's (app/Coupling.hpp), taken with advance(): a step chosen by
  /// solver.cfl is not shortened to fall on output.interval (the coupler's step must be a
  /// whole number of it), and the guard chooses it again at the equilibrium whatever
  /// solver.duration says.
  bool coupled = false;
};

class FarmRun {
 public:
  /// Collective over comm (MPI_COMM_NULL: this process alone, without MPI). Throws
  /// InputError (the same on every rank) for a partition that cannot be made or a dt above
  /// the stable estimate without `force`.
  FarmRun(const system::FarmSpec& spec, MPI_Comm comm, FarmRunOptions options);
  FarmRun(const system::FarmSpec& spec, MPI_Comm comm, bool force) : FarmRun(spec, comm, FarmRunOptions{force, false}) {}

  system::System& system() { return *sys_; }
  const system::System& system() const { return *sys_; }
  /// This process's rank in the communicator (0 alone).
  int rank() const { return own_.rank; }
  const system::FarmSpec& spec() const { return spec_; }
  const solve::TimeStepChoice& step() const { return step_; }
  /// The partition (empty on one rank).
  const parallel::Partition& partition() const { return part_; }
  /// The exchange between ranks (null on one rank).
  parallel::MpiExchange* exchange() { return exchange_.get(); }
  bool hasDynamics() const { return coupled_ || spec_.solver.duration > 0.0; }
  /// Steps between records: output.interval / dt, rounded (at least 1).
  long recordEvery() const;
  /// Records the result file will hold: one every output.interval, t = 0 included (1 for statics only).
  long recordCount() const;

  /// The static equilibrium from x (when statics are enabled). Throws NumericalError, with
  /// what to change, when it is not reached. Then the guard looks again at the equilibrium:
  /// a step chosen by solver.cfl follows it, a given solver.dt it no longer allows is refused
  /// (InputError) unless forced. With solver.accuracy the pilot then chooses scheme and step
  /// from the equilibrium (or from x, statics disabled): accuracy().
  /// A coupled farm (FarmRunOptions::coupled) without statics: the guard looks at x as it is.
  /// `observer` hears progress (statics, the pilot).
  solve::StaticsResult statics(VecX& x, solve::Observer* observer);
  /// Take x as the equilibrium without solving: one that statics() found for a farm differing
  /// from this one only in what the static solve does not see (the sea, failures, how long the
  /// dynamics run and how often they record; batches reuse it so). The guard looks at it as
  /// statics() does. A state of another size is a logic error (std::invalid_argument).
  void adoptEquilibrium(VecX& x, const VecX& equilibrium);
  /// What the solver.accuracy pilot chose (null without solver.accuracy, or before statics()).
  const solve::AccuracyChoice* accuracy() const { return accuracy_ ? &*accuracy_ : nullptr; }
  /// The dynamic run from x over solver.duration, recording every recordEvery() steps, with
  /// spec().solver.scheme (the pilot's choice with solver.accuracy).
  solve::RunResult dynamics(VecX& x, solve::Observer& observer);
  /// The in-run accuracy checks of the last dynamics() (null without solver.accuracy or with
  /// solver.accuracy_checks 0).
  const solve::AccuracyCheck* accuracyChecks() const { return checks_.get(); }
  /// A coupled code's step: x from time t over `span` (a whole number of step()) with
  /// `integrator` (the coupling's own, whose history a restore returns to), no records; the
  /// guard refuses a step that has become unstable (a failure, new seabed contact) unless
  /// forced.
  void advance(VecX& x, double t, double span, solve::Integrator& integrator);

 private:
  system::FarmSpec spec_;
  parallel::Partition part_;
  std::unique_ptr<parallel::MpiExchange> exchange_;
  std::unique_ptr<system::System> sys_;
  solve::TimeStepChoice step_{0.0, {}};
  bool force_ = false;
  bool coupled_ = false;
  system::Ownership own_;
  std::unique_ptr<system::System> pilot_sys_;  // the system of the pilot run under way
  std::optional<solve::AccuracyChoice> accuracy_;
  std::unique_ptr<solve::AccuracyCheck> checks_;
  /// solver.accuracy: the pilot from x (the run's starting state), then scheme and step.
  void chooseByAccuracy(const VecX& x, solve::Observer* observer);
  void roundToRecords();
  /// Says once that a given dt above the limit was shortened (solver.dt_above_limit).
  void tellShortening(solve::Observer& observer);
  bool shortening_told_ = false;
  /// InputError when solver.duration at the chosen step is more steps than can be run.
  void checkStepCount() const;
  /// After an equilibrium is reached: the guard on it (see statics()).
  void checkEquilibrium(const VecX& x, solve::Observer* observer);
};

}  // namespace moorfarm::app
