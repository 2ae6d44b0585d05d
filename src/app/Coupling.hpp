#pragma once
// Coupling moorfarm to another code (an aero-elastic turbine model, a CFD solver): that code
// owns the platforms' motion and asks for the mooring loads. The platforms with
// `motion: {type: coupled}` (or, if none has it, every platform) are the coupler's: a pose is
// given at the end of each coupling step and taken as linear in time within it; moorfarm steps
// its lines with the farm's own solver settings.
//   Coupling c("farm.yaml");
//   c.init(poses);                       // 6 per platform: surge, sway, heave [m], roll, pitch, yaw [rad]
//   for (...) { c.step(next_poses, 0.1); c.loads(f); }   // 6 per platform: force [N], moment [N m]
// Poses are displacements from each platform's placement in the farm file. The C interface is
// api/moorfarm/moorfarm_c.h.
#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "solve/Integrator.hpp"
#include "system/System.hpp"

namespace moorfarm::app {

class FarmRun;

class Coupling {
 public:
  /// On `comm` (collective): the farm split by mooring cluster over its ranks as a run is, every
  /// rank calling every member with the same poses; MPI_COMM_NULL (the default) runs on the
  /// calling process alone without MPI (no MPI_Init needed).
  explicit Coupling(const std::string& farm_file, const std::vector<std::string>& overrides = {},
                    MPI_Comm comm = MPI_COMM_NULL);
  ~Coupling();

  /// The coupled platforms, numbered 0 .. platforms()-1 in farm order.
  int platforms() const { return static_cast<int>(coupled_.size()); }
  const std::string& platformName(int k) const;
  /// Place every platform at its pose and solve the static equilibrium (if the farm asks for it).
  void init(const double* poses);
  /// Advance by dt (a whole number of the farm's solver.dt) while the platforms move linearly
  /// to `poses`, reached at the end of the step.
  void step(const double* poses, double dt);
  /// Force and moment the lines exert on every platform about its reference point; on several
  /// ranks every rank gets every platform's, as the one rank that integrates it has them.
  void loads(double* out) const;
  /// Keep the coupling's state (lines, bodies, time, the platforms' poses, a multistep
  /// scheme's history), for a host that steps the same interval again (predictor-corrector,
  /// implicit coupling): restore() returns to it, and the steps after it are then those of a
  /// run that never left it, to the bit. One saved state; save() replaces it.
  void save();
  /// Back to the saved state (InputError without one, or when a line failed since: a failure
  /// changes what the state holds, which a restore cannot undo).
  void restore();
  double time() const { return t_; }
  const system::System& system() const;

 private:
  std::unique_ptr<FarmRun> run_;  // the farm's driver: its split, system, step and statics
  std::vector<char> owns_;  // per coupled platform: this rank integrates what hangs from it
  std::unique_ptr<solve::Integrator> integrator_;
  std::vector<int> coupled_;  // platform indices the coupler drives
  std::vector<std::array<double, 6>> pose_;
  std::vector<model::Motion> motion_;  // each coupled platform's motion over the last step
  VecX x_;
  double t_ = 0.0;
  struct Saved {
    VecX x;
    double t = 0.0;
    std::vector<std::array<double, 6>> pose;
    std::vector<model::Motion> motion;
    std::unique_ptr<solve::Integrator> integrator;
    system::System::WaveCaches waves;
    int pending_failures = 0;
  };
  std::unique_ptr<Saved> saved_;
};

}  // namespace moorfarm::app
