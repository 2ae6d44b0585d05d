#include "app/FarmRun.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace moorfarm::app {

FarmRun::FarmRun(const system::FarmSpec& spec, MPI_Comm comm, bool force) : spec_(spec) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // On several ranks: the partition by mooring cluster (the same on every rank, so a bad
  // request fails everywhere alike), and the exchange that links the parts.
  system::Ownership own;
  own.rank = rank;
  if (size > 1) {
    part_ = parallel::partitionFarm(spec_, size);
    own.line_rank = part_.line_rank;
    own.point_rank = part_.point_rank;
    own.body_rank = part_.body_rank;
    own.rod_rank = part_.rod_rank;
    exchange_ = std::make_unique<parallel::MpiExchange>(comm);
  }
  sys_ = std::make_unique<system::System>(spec_, own, exchange_.get());
  if (exchange_) exchange_->rebuild(*sys_);
  step_ = solve::TimeStepChoice{0.0, sys_->stableTimeStep()};
  if (hasDynamics()) step_ = solve::chooseTimeStep(spec_.solver, *sys_, force);
}

long FarmRun::recordEvery() const {
  return std::max(1L, std::lround(spec_.output.interval / step_.dt));
}

solve::StaticsResult FarmRun::statics(VecX& x, solve::Observer* observer) {
  solve::StaticsResult r;
  if (!spec_.statics.enabled) return r;
  r = solve::solveStatics(*sys_, x, spec_.statics, observer);
  if (!r.converged) {
    std::ostringstream e;
    e << "static equilibrium not reached: the largest residual node acceleration is " << r.residual << " m/s^2"
      << (r.where.empty() ? "" : " (" + r.where + ")") << " after " << r.iterations
      << " iterations, above statics.tolerance = " << spec_.statics.tolerance
      << " m/s^2; raise statics.max_iterations or statics.tolerance, or check that every "
         "line can hang in equilibrium (lengths, anchors, free points)";
    throw NumericalError(e.str(), "statics", -1, 0.0, 0.0);
  }
  return r;
}

solve::RunResult FarmRun::dynamics(VecX& x, solve::Observer& observer) {
  auto integrator = solve::makeIntegrator(spec_.solver.scheme);
  return solve::runDynamics(*sys_, x, *integrator, step_.dt, spec_.solver.duration, recordEvery(), observer);
}

}  // namespace moorfarm::app
