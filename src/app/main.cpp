// moorfarm: the command line. Parses arguments and hands over to app/Commands.
#include <mpi.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <iostream>

#include "app/Batch.hpp"
#include "app/Commands.hpp"
#include "core/BuildInfo.hpp"
#include "core/Error.hpp"
#include "io/ResultWriter.hpp"
#include "batch/BatchFile.hpp"

namespace {
/// How a command's error is reported: the message's prefix and the exit code (bad input 2, a
/// diverged run 3, a result not written 4, anything else 1).
struct Failure {
  const char* prefix;
  int code;
};
Failure failureOf(const std::exception& e) {
  if (dynamic_cast<const moorfarm::InputError*>(&e)) return {"error", 2};
  if (dynamic_cast<const moorfarm::NumericalError*>(&e)) return {"numerical error", 3};
  if (dynamic_cast<const moorfarm::OutputError*>(&e)) return {"error", 4};
  return {"error", 1};
}
}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) reached makes a write fail with EFBIG, reported as such
  // (OutputError), instead of killing the process with the file half written.
  std::signal(SIGXFSZ, SIG_IGN);
  // A rank started by mpirun dies with it. Killed, mpirun leaves its ranks running for a
  // second or more, still stepping and writing: a file they share could change under a
  // --resume started then. The kernel's parent-death signal stops them at once, as a kill of
  // the whole job would (the file is as the last flush left it). A run started on its own
  // (a singleton, or under nohup) does not depend on its parent.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr) {
    const pid_t launcher = getppid();
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != launcher) return 1;  // the launcher died before that took effect
  }
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  CLI::App cli{"moorfarm: lumped-mass mooring dynamics for floating wind farms"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", moorfarm::core::buildDescription(), "version, commit, build options, SIMD path, CPU");
  moorfarm::app::RunOptions opt;
  bool quiet = false;
  auto addCommon = [&](CLI::App* sub) {
    sub->add_option("farm", opt.farm, "farm description (YAML), or a MoorDyn v2 deck (any other extension)")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("--set", opt.overrides, "override a key, e.g. --set solver.dt=0.002 (repeatable)")
        ->allow_extra_args(false);  // one KEY=VALUE per --set
  };
  CLI::App* run = cli.add_subcommand("run", "static equilibrium, then the dynamic run");
  addCommon(run);
  run->add_option("-o,--output", opt.output, "result file (HDF5)")->required();
  run->add_flag("--force", opt.force, "run even when dt exceeds the stable-step estimate");
  run->add_flag("-q,--quiet", quiet, "no progress display");
  CLI::App* statics = cli.add_subcommand("statics", "static equilibrium only");
  addCommon(statics);
  statics->add_option("-o,--output", opt.output, "result file (HDF5)")->required();
  statics->add_flag("-q,--quiet", quiet, "no progress display");
  CLI::App* check = cli.add_subcommand("check", "validate a farm description and describe it");
  addCommon(check);
  check->add_flag("--quick", opt.quick,
                  "the stable step on the first-guess shapes only (no static equilibrium: faster, and the run may "
                  "find a smaller step at the equilibrium)");
  check->add_flag("--force", opt.force, "report a dt above the stable-step estimate instead of refusing it, as run --force runs it");
  int ranks = 1;
  CLI::App* part = cli.add_subcommand("partition", "how the farm splits into mooring clusters over N ranks");
  addCommon(part);
  part->add_option("-n,--ranks", ranks, "number of ranks")->required()->check(CLI::PositiveNumber);

  moorfarm::app::ArrayOptions gen;
  std::string gen_output;
  bool gen_fixed = false;
  CLI::App* generate = cli.add_subcommand("generate", "write a rows x columns OC4 array with shared mooring");
  generate->add_option("--rows", gen.rows, "platform rows (y)")->required()->check(CLI::Range(1, 1000));
  generate->add_option("--columns", gen.columns, "platform columns (x)")->required()->check(CLI::Range(1, 1000));
  generate->add_option("--spacing", gen.spacing, "distance between neighbours [m] (default 1000)");
  generate->add_option("--segments", gen.segments, "segments per anchor chain (default 20)");
  generate->add_option("--duration", gen.duration, "solver.duration written to the file [s] (default 60)");
  generate->add_flag("--fixed", gen_fixed, "platforms held fixed instead of floating");
  generate->add_option("-o,--output", gen_output, "farm file to write (YAML)")->required();

  std::string deck, deck_output;
  CLI::App* import = cli.add_subcommand("import-moordyn", "write the farm description a MoorDyn v2 deck describes");
  import->add_option("deck", deck, "MoorDyn v2 input deck")->required()->check(CLI::ExistingFile);
  import->add_option("-o,--output", deck_output, "farm file to write (YAML)")->required();

  moorfarm::app::BatchOptions bopt;
  bool dry_run = false;
  CLI::App* batch = cli.add_subcommand("batch", "a batch of load cases on groups of ranks, into one HDF5 file");
  batch->add_option("job", bopt.job, "job description (YAML)")->required()->check(CLI::ExistingFile);
  batch->add_flag("--dry-run", dry_run, "list the cases and check each one's input; run nothing");
  batch->add_option("-o,--output", bopt.output, "batch file (HDF5)");
  batch->add_option("--set", bopt.overrides, "override a key in every case, e.g. --set solver.duration=10 (repeatable)")
      ->allow_extra_args(false);
  batch->add_option("--ranks-per-case", bopt.ranks_per_case, "ranks that run one case (default: the job's, or chosen)")
      ->check(CLI::PositiveNumber);
  batch->add_flag("--resume", bopt.resume, "finish the cases an interrupted batch left in the output file");
  batch->add_flag("--force", bopt.force, "run cases whose dt exceeds the stable-step estimate");
  batch->add_flag("-q,--quiet", bopt.quiet, "no line per finished case, no live status line");

  std::vector<std::string> key_sections;
  bool key_schema = false;
  CLI::App* keys = cli.add_subcommand("keys", "the farm file's key table: markdown rows (farm/README.md) or a JSON Schema");
  keys->add_option("sections", key_sections, "sections, e.g. solver statics (default: every section in the table)");
  keys->add_flag("--schema", key_schema, "a JSON Schema of the farm file (farm/moorfarm.schema.json) instead");

  int code = 0;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; a usage error is bad input like any other: exit code 2.
    const int rc = rank == 0 ? cli.exit(e) : e.get_exit_code();
    MPI_Finalize();
    return rc == 0 ? 0 : 2;
  }
  try {
    opt.progress = !quiet && rank == 0 && isatty(fileno(stderr));
    if (keys->parsed()) {
      if (rank == 0) moorfarm::app::printKeys(key_sections, key_schema, std::cout);
    } else if (check->parsed()) {
      moorfarm::app::checkFarm(opt, std::cout);
    } else if (batch->parsed()) {
      if (dry_run) {
        int bad = 0;
        if (rank == 0) bad = moorfarm::app::describeBatch(bopt.job, bopt.overrides, std::cout);
        code = bad > 0 ? 2 : 0;
      } else {
        if (bopt.output.empty()) throw moorfarm::InputError("moorfarm batch: give the batch file with -o OUT.h5 (or --dry-run)");
        if (!bopt.quiet && rank == 0) bopt.progress = isatty(fileno(stderr)) ? stderr : isatty(fileno(stdout)) ? stdout : nullptr;
        moorfarm::app::runBatch(bopt, MPI_COMM_WORLD, std::cerr);
      }
    } else if (import->parsed()) {
      if (rank == 0) moorfarm::app::importMoorDyn(deck, deck_output, std::cerr);
    } else if (generate->parsed()) {
      gen.floating = !gen_fixed;
      if (rank == 0) moorfarm::app::generateFarm(gen, gen_output);
    } else if (part->parsed()) {
      if (rank == 0) moorfarm::app::describePartition(opt, ranks, std::cout);
    } else {
      opt.statics_only = statics->parsed();
      moorfarm::app::runFarm(opt, MPI_COMM_WORLD, std::cerr);
    }
  } catch (const std::exception& e) {
    const Failure failure = failureOf(e);
    if (rank == 0) std::cerr << "moorfarm: " << failure.prefix << ": " << e.what() << "\n";
    code = failure.code;
  }
  if (moorfarm::io::ResultWriter::abandonedFile() || moorfarm::batch::BatchFile::abandonedFile()) {
    // HDF5 (1.10) cannot close a file whose writes failed (no space): its shutdown in
    // MPI_Finalize would crash on it. The file is as the failure left it; leave without it.
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(code);
  }
  MPI_Finalize();
  return code;
}
