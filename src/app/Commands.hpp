#pragma once
// What the CLI's subcommands do, as functions the tests can call in-process.
#include <mpi.h>

#include <iosfwd>
#include <string>
#include <vector>

#include "app/Generate.hpp"
#include "solve/Simulation.hpp"

namespace moorfarm::app {

struct RunOptions {
  std::string farm;                    ///< farm description (YAML)
  std::string output;                  ///< result file (HDF5)
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  bool force = false;                  ///< run even if dt exceeds the stable-step estimate
  bool statics_only = false;           ///< stop after the static equilibrium
  bool progress = false;               ///< show progress (on a terminal)
  bool quick = false;                  ///< check: the guard on the first-guess shapes only, no statics
};

struct RunSummary {
  solve::StaticsResult statics;
  double dt = 0.0;
  double dt_estimate = 0.0;
  long steps = 0;
  long nodes = 0;
  double wall_dynamics = 0.0;  ///< [s]
  double wall_statics = 0.0;   ///< [s]
};

/// `moorfarm run` / `moorfarm statics` on the ranks of `comm` (collective): the farm is split
/// by mooring cluster when there are several. Writes the result file and, on rank 0, a short
/// report to `log`. Throws InputError or NumericalError (on every rank alike); the result file
/// then says status "failed: ...".
RunSummary runFarm(const RunOptions& options, MPI_Comm comm, std::ostream& log);

/// `moorfarm check`: validate and describe the farm (objects, nodes, stable time step).
void checkFarm(const RunOptions& options, std::ostream& out);

/// `moorfarm generate`: write the array to `path` (via a temporary file: a failed write leaves
/// nothing that looks complete).
void generateFarm(const ArrayOptions& options, const std::string& path);

/// `moorfarm import-moordyn DECK -o FARM.yaml`: the deck as a farm description, checked by the
/// farm reader before it is written (through a temporary file); skipped options go to `log`.
void importMoorDyn(const std::string& deck, const std::string& path, std::ostream& log);

/// `moorfarm batch JOB.yaml --dry-run`: the cases the job expands to, each checked against the
/// farm reader (a case whose input is bad says why). Returns the number of bad cases.
int describeBatch(const std::string& job, const std::vector<std::string>& overrides, std::ostream& out);

/// `moorfarm partition -n N`: the mooring clusters, their assignment to N ranks, balance and cut.
void describePartition(const RunOptions& options, int ranks, std::ostream& out);

/// `moorfarm keys [SECTION...] [--schema]`: the key table's rows for those sections (all in the
/// table when none is given) as farm/README.md shows them, or the farm file's JSON Schema.
/// An unknown section is an InputError naming the sections the table has.
void printKeys(const std::vector<std::string>& sections, bool schema, std::ostream& out);

}  // namespace moorfarm::app
