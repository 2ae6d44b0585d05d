#include "app/Batch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "app/FarmRun.hpp"
#include "batch/BatchFile.hpp"
#include "batch/CaseSummary.hpp"
#include "batch/Job.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "parallel/Partition.hpp"
#include "parallel/WorkQueue.hpp"

namespace moorfarm::app {
namespace {

/// A value as a number, or NaN when it is not one (a wave spectrum, a scheme name).
double numberOrNan(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN();
}

/// The record times runDynamics produces for a farm: t = 0, every `every` steps, and the end.
std::vector<double> recordTimes(FarmRun& run) {
  if (!run.hasDynamics()) return {0.0};
  const double dt = run.step().dt;
  const long n = std::lround(run.spec().solver.duration / dt), every = run.recordEvery();
  std::vector<double> t{0.0};
  for (long s = 1; s <= n; ++s)
    if (s % every == 0 || s == n) t.push_back(s * dt);
  return t;
}

/// The layout of the batch file, from the job and the first case whose input reads.
batch::BatchLayout makeLayout(const batch::Job& job, int* clusters) {
  batch::BatchLayout layout;
  layout.job = job.source;
  layout.farm = job.farm;
  layout.digest = job.digest;
  layout.series = job.series;
  for (const auto& [key, value] : job.cases.front().varied) layout.parameter_names.push_back(key);
  for (const batch::Case& c : job.cases) {
    layout.labels.push_back(c.label);
    std::string joined;
    for (const auto& o : c.overrides) joined += (joined.empty() ? "" : "; ") + o;
    layout.overrides.push_back(joined);
    for (const auto& [key, value] : c.varied) layout.parameters.push_back(numberOrNan(value));
  }
  std::string first_error;
  for (const batch::Case& c : job.cases) {
    system::FarmSpec spec;
    try {
      spec = io::readFarm(job.farm, c.overrides, job.caseOrigin(c.index));
    } catch (const InputError& e) {
      if (first_error.empty()) first_error = e.what();
      continue;
    }
    *clusters = static_cast<int>(parallel::findClusters(spec).size());
    FarmRun run(spec, MPI_COMM_SELF, true);
    system::System& sys = run.system();
    VecX x = sys.initialState(), dxdt(x.size());
    sys.rhs(0.0, x, dxdt);
    for (int r = 0; r < sys.reportedLines(); ++r) {
      layout.line_names.push_back(sys.reportedName(r));
      for (bool end_b : {false, true}) {
        const Vec3 p = sys.pointPosition(sys.lineEndPoint(end_b ? sys.pieces(r).back() : sys.pieces(r).front(), end_b));
        layout.line_ends.insert(layout.line_ends.end(), p.data(), p.data() + 3);
      }
    }
    for (const auto& b : sys.bodies()) layout.body_names.push_back(b.name);
    if (job.series.any()) layout.record_times = recordTimes(run);
    return layout;
  }
  throw InputError(job.source + ": no case of the job has valid input; the first says: " + first_error);
}

/// Does the override KEY=VALUE set something the static solve does not see? The equilibrium
/// is solved in still water (environment.waves), before any failure (failures), and does not
/// depend on how long the dynamics run or how often they record (solver.duration, output).
/// Anything else (a current, a line length, the statics keys, a whole `environment` map) may
/// move it.
bool unseenByStatics(const std::string& override) {
  const std::string key = override.substr(0, override.find('='));
  auto under = [&](const std::string& prefix) {
    return key.compare(0, prefix.size(), prefix) == 0 && (key.size() == prefix.size() || key[prefix.size()] == '.');
  };
  return under("environment.waves") || under("failures") || under("solver.duration") || under("output");
}

/// A group's last static equilibrium, for the next case of the same farm that differs from it
/// only in overrides the static solve does not see. Every rank of the group keeps its own part
/// of the state; all of them decide alike, from the same overrides.
struct Equilibrium {
  std::vector<std::string> key;  ///< the overrides that can move it, in job order
  VecX x;                        ///< this rank's part of the state
  solve::StaticsResult result;
  int from = -1;  ///< the case that solved it; -1 while there is none
};

std::vector<std::string> staticsKey(const batch::Case& c) {
  std::vector<std::string> key;
  for (const std::string& o : c.overrides)
    if (!unseenByStatics(o)) key.push_back(o);
  return key;
}

/// One case on the ranks of `group`: its outcome on every rank, its summary on group rank 0.
struct CaseResult {
  batch::CaseOutcome outcome;
  std::unique_ptr<batch::CaseSummary> summary;
};

CaseResult runCase(const batch::Job& job, const batch::Case& c, const batch::BatchFile& file,
                   const std::vector<std::string>& line_names, const parallel::Comm& group, bool force,
                   const std::function<void()>& on_progress, Equilibrium& last) {
  CaseResult res;
  res.outcome.ranks = group.size();
  const double t0 = parallel::Comm::now();
  try {
    const system::FarmSpec spec = io::readFarm(job.farm, c.overrides, job.caseOrigin(c.index));
    FarmRun run(spec, group.handle(), force);
    system::System& sys = run.system();
    std::vector<std::string> names;
    for (int r = 0; r < sys.reportedLines(); ++r) names.push_back(sys.reportedName(r));
    if (names != line_names)
      throw InputError("its lines differ from the batch's first case (" + std::to_string(names.size()) + " against " +
                       std::to_string(line_names.size()) + "): every case of a batch needs the same lines");
    res.summary = std::make_unique<batch::CaseSummary>(sys, file.series());
    res.summary->on_progress = on_progress;
    VecX x = sys.initialState();
    // The equilibrium is the same to the bit whether solved again or reused (the solve is
    // deterministic and sees the same farm): the batch's numbers do not depend on which group
    // ran which case before.
    std::vector<std::string> key = staticsKey(c);
    solve::StaticsResult st;
    if (run.spec().statics.enabled && last.from >= 0 && key == last.key && last.x.size() == x.size()) {
      run.adoptEquilibrium(x, last.x);
      st = last.result;
      res.outcome.statics_from = last.from;
    } else {
      last.from = -1;  // until this case's solve succeeds
      st = run.statics(x, nullptr);
      res.outcome.statics_from = c.index;
      if (run.spec().statics.enabled) last = Equilibrium{std::move(key), x, st, c.index};
    }
    res.outcome.statics_iterations = st.iterations;
    res.outcome.statics_residual = st.residual;
    if (run.hasDynamics()) {
      const solve::RunResult r = run.dynamics(x, *res.summary);
      res.outcome.steps = r.steps;
      res.outcome.t_end = r.t_end;
      if (const solve::AccuracyChoice* a = run.accuracy()) res.outcome.accuracy_predicted = a->predicted_error;
      if (const solve::AccuracyCheck* checks = run.accuracyChecks())
        if (const solve::AccuracyCheckResult* k = checks->largest()) res.outcome.accuracy_check_error = k->error;
    } else {
      VecX dxdt(x.size());
      sys.rhs(0.0, x, dxdt);
      res.summary->record(0.0, sys);
    }
    if (file.series().any() && res.summary->records != file.records())
      throw InputError("it records " + std::to_string(res.summary->records) + " times, the batch's series " +
                       std::to_string(file.records()) +
                       ": with `series`, every case needs the same solver.duration, dt and output.interval");
    res.summary->gather(group.handle());
    res.outcome.status = batch::BatchFile::kDone;
  } catch (const NumericalError& e) {
    res.outcome.status = batch::BatchFile::kFailed;
    res.outcome.error = std::string("numerical error: ") + e.what();
    res.outcome.t_end = e.time();
    res.summary.reset();
  } catch (const InputError& e) {
    res.outcome.status = batch::BatchFile::kFailed;
    res.outcome.error = std::string("bad input: ") + e.what();
    res.summary.reset();
  }
  res.outcome.wall_time = parallel::Comm::now() - t0;
  return res;
}

std::string duration(double s) {
  char b[32];
  if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 7200) std::snprintf(b, sizeof b, "%.0f min %02.0f s", std::floor(s / 60), std::fmod(s, 60));
  else std::snprintf(b, sizeof b, "%.0f h %02.0f min", std::floor(s / 3600), std::fmod(s / 60, 60));
  return b;
}

}  // namespace

int chooseRanksPerCase(int world, int pending, int clusters) {
  if (pending >= world || pending <= 0) return 1;
  return std::max(1, std::min(clusters, world / pending));
}

BatchSummary runBatch(const BatchOptions& options, MPI_Comm world_comm, std::ostream& log) {
  const parallel::Comm world(world_comm);
  const int rank = world.rank(), size = world.size();
  const batch::Job job = batch::readJob(options.job, options.overrides);
  int clusters = 1;
  const batch::BatchLayout layout = makeLayout(job, &clusters);
  const int n = static_cast<int>(job.cases.size());

  // Ranks per case asked for: refused before any file is made (a refused batch once left an
  // empty batch file behind, and the corrected rerun was told to --resume it).
  const int g_asked = options.ranks_per_case > 0 ? options.ranks_per_case : job.ranks_per_case;
  if (g_asked > size)
    throw InputError(options.job + ": ranks_per_case = " + std::to_string(g_asked) + " but the batch runs on " +
                     std::to_string(size) + " ranks; allowed: 1 to " + std::to_string(std::min(size, clusters)));
  if (g_asked > clusters)
    throw InputError(options.job + ": ranks_per_case = " + std::to_string(g_asked) + " but the farm has " +
                     std::to_string(clusters) + " mooring clusters; allowed: 1 to " + std::to_string(std::min(size, clusters)));

  // The batch file: new, or the interrupted one to finish.
  const int exists = world.broadcast(rank == 0 ? static_cast<int>(std::filesystem::exists(options.output)) : 0);
  if (exists && !options.resume)
    throw InputError(options.output + " already exists: pass --resume to finish the batch it holds, or remove it "
                                      "(or choose another -o) to start again");
  std::unique_ptr<batch::BatchFile> file;
  if (exists) file = std::make_unique<batch::BatchFile>(options.output, world_comm, job.digest, n);
  else file = std::make_unique<batch::BatchFile>(options.output, world_comm, layout);
  std::vector<int> pending;
  for (int c = 0; c < n; ++c)
    if (file->statusAtOpen()[c] == batch::BatchFile::kPending) pending.push_back(c);
  const int finished_before = n - static_cast<int>(pending.size());

  // Groups: consecutive ranks; the last one smaller when the size does not divide.
  int g = g_asked;
  const char* origin = g > 0 ? "asked for" : "chosen";
  if (g <= 0) g = chooseRanksPerCase(size, static_cast<int>(pending.size()), clusters);
  const int groups = (size + g - 1) / g;
  const parallel::Comm group = world.split(g);
  const bool leader = group.rank() == 0;
  if (rank == 0) {
    log << "moorfarm: batch: " << n << " cases of " << job.farm << "; " << pending.size() << " to run"
        << (finished_before ? " (" + std::to_string(finished_before) + " already in " + options.output + ")" : "")
        << " on " << groups << " group" << (groups > 1 ? "s" : "") << " of " << g << " rank" << (g > 1 ? "s" : "")
        << (size % g ? " (the last of " + std::to_string(size % g) + ")" : "") << ", ranks per case " << origin << "\n";
  }

  // Who shows what: a live line on rank 0's terminal, or one line per case from its leader.
  std::FILE* const live_stream = rank == 0 ? options.progress : nullptr;
  const int live = world.broadcast(static_cast<int>(live_stream != nullptr));
  BatchSummary summary;
  summary.cases = n;
  summary.groups = groups;
  summary.ranks_per_case = g;
  const double start = parallel::Comm::now();
  {
    parallel::WorkQueue queue(world);
    auto show = [&] {
      const long done = queue.done(), failed = queue.failed();
      const long finished = done + failed, total = static_cast<long>(pending.size());
      const double elapsed = parallel::Comm::now() - start;
      std::fprintf(live_stream, "\rbatch: %ld of %ld cases done, %ld failed", finished, total, failed);
      if (finished > 0 && finished < total)
        std::fprintf(live_stream, "; ETA %s   ", duration(elapsed * double(total - finished) / double(finished)).c_str());
      std::fflush(live_stream);
    };
    std::function<void()> on_progress;
    if (live && rank == 0) {
      // At most a few updates a second; reading the counters also drives MPI's progress here.
      on_progress = [&, last = 0.0]() mutable {
        if (parallel::Comm::now() - last < 0.25) return;
        last = parallel::Comm::now();
        show();
      };
    }
    Equilibrium last;
    for (;;) {
      const long k = queue.next(group);
      if (k >= static_cast<long>(pending.size())) break;
      const int c = pending[k];
      CaseResult r = runCase(job, job.cases[c], *file, layout.line_names, group, options.force, on_progress, last);
      if (leader) {
        file->write(c, r.outcome, r.summary.get());
        queue.finished(r.outcome.status == batch::BatchFile::kDone);
        ++summary.ran;
        std::ostringstream m;
        if (r.outcome.status == batch::BatchFile::kFailed)
          m << "moorfarm: case " << c << " (" << job.cases[c].label << ") failed: " << r.outcome.error << "\n";
        else if (!live && !options.quiet)
          m << "moorfarm: case " << c << " (" << job.cases[c].label << ") done in " << std::setprecision(3)
            << r.outcome.wall_time << " s, " << r.summary->events.size() << " failure events\n";
        if (!m.str().empty()) {
          if (live_stream) std::fprintf(live_stream, "\n");
          std::cerr << m.str() << std::flush;
        }
      }
      if (on_progress) show();
    }
    world.barrier();  // every group done before the queue goes
    if (live_stream) {   // the final counts: other groups may have finished after this one
      show();
      std::fprintf(live_stream, "\n");
    }
  }
  summary.wall = parallel::Comm::now() - start;
  summary.ran = world.sum(leader ? summary.ran : 0);
  summary.seconds_writing = world.max(file->secondsWriting());
  const auto [done, failed] = file->finish();
  summary.done = done;
  summary.failed = failed;
  if (rank == 0) {
    char m[256];
    std::snprintf(m, sizeof m, "%d cases ran in %.3g s (%.3g cases/min), %.3g s of it writing case rows", summary.ran,
                  summary.wall, summary.wall > 0 ? 60.0 * summary.ran / summary.wall : 0.0, summary.seconds_writing);
    log << "moorfarm: batch: " << m << "\n"
        << "moorfarm: batch: " << done << " of " << n << " cases finished, " << failed << " failed"
        << (failed ? " (see /cases/error)" : "") << "; wrote " << options.output << "\n";
  }
  return summary;
}

}  // namespace moorfarm::app
