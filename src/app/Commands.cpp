#include "app/Commands.hpp"

#include "core/BuildInfo.hpp"
#include "solve/Integrator.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "io/MoorDynDeck.hpp"
#include "io/Hdf5.hpp"
#include "io/Keys.hpp"
#include "io/ResultWriter.hpp"
#include "solve/Segments.hpp"
#include "app/FarmRun.hpp"
#include "batch/Job.hpp"
#include "parallel/MpiExchange.hpp"
#include "parallel/Partition.hpp"
#include "parallel/WorkQueue.hpp"
#include "system/System.hpp"

namespace moorfarm::app {
namespace {

/// InputError when `output` names one of the files the farm was read from (the farm file, an
/// include, a table): the result would replace the user's input with HDF5.
void refuseOutputOverInput(const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const auto out = std::filesystem::weakly_canonical(output, ec);
  if (ec) return;  // reported when the file is created
  for (const std::string& in : inputs) {
    std::error_code e2;
    if (std::filesystem::weakly_canonical(in, e2) == out && !e2)
      throw InputError("-o " + output + " is one of the files the farm is read from (" + in +
                       "); the result would replace it: choose another output file");
  }
}

/// What stands at `output` now: nothing (or what the file's creation refuses: a directory, a
/// device), an earlier moorfarm result (`format` "moorfarm results ..."), or any other file.
enum class ExistingOutput : int { None = 0, Result = 1, Other = 2 };
ExistingOutput existingOutput(const std::string& output) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(output, ec)) return ExistingOutput::None;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(output.c_str()) <= 0) return ExistingOutput::Other;
  const io::h5::Handle f(H5Fopen(output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.valid()) return ExistingOutput::Other;
  const bool result = io::h5::readStringAttribute(f, "format").rfind("moorfarm results", 0) == 0;
  return result ? ExistingOutput::Result : ExistingOutput::Other;
}

/// Forwards records to the result file and shows progress on a terminal (one updating line).
class Reporter final : public solve::Observer {
 public:
  Reporter(io::ResultWriter* writer, bool show, std::ostream& log)
      : writer_(writer), show_(show), log_(log) {}
  ~Reporter() override { endLine(); }
  void record(double t, const system::System& sys) override {
    if (writer_) writer_->record(t, sys);
  }
  void event(const system::FailureEvent& e, const system::System& sys) override {
    if (writer_) writer_->event(e, sys);
    endLine();
    const std::string where =
        e.point >= 0 ? "let go of " + sys.points()[e.point].name : "split at node " + std::to_string(e.node);
    std::ostringstream m;
    m << "moorfarm: t = " << e.time << " s: line " << sys.reportedName(e.line) << " " << where
      << " (" << e.cause << ", tension " << e.tension << " N)\n";
    log_ << m.str();
    failed_.push_back(sys.reportedName(e.line) + " " + where + " (" + std::to_string(e.time) + " s)");
  }
  void stepChanged(double t, double dt, const std::string& why) override {
    endLine();
    std::ostringstream m;
    m << "t = " << t << " s: step shortened to " << dt << " s (" << why << ")";
    log_ << "moorfarm: " << m.str() << "\n";
    if (writer_) writer_->setAttribute("dt_changes", (changes_.empty() ? "" : changes_ + "; ") + m.str());
    changes_ += (changes_.empty() ? "" : "; ") + m.str();
  }
  void warning(double, const std::string& text) override {
    endLine();
    log_ << "moorfarm: warning: " << text << "\n";
  }
  /// The farm summary: lines failed, in order.
  std::string failureSummary() const {
    if (failed_.empty()) return "no line failed";
    std::string s = std::to_string(failed_.size()) + " line end(s) failed, in order: ";
    for (std::size_t i = 0; i < failed_.size(); ++i) s += (i ? ", " : "") + failed_[i];
    return s;
  }
  void progress(const char* phase, double fraction, const std::string& detail) override {
    if (!show_) return;
    const double elapsed = seconds();
    // A fraction below 0: a phase of unknown length (the accuracy pilot), shown without one.
    if (fraction >= 0.0) std::fprintf(stderr, "\r%-9s %5.1f %%", phase, 100.0 * fraction);
    else std::fprintf(stderr, "\r%-9s", phase);
    if (fraction > 0.01 && fraction < 1.0)
      std::fprintf(stderr, "  ETA %6.1f s", elapsed * (1.0 - fraction) / fraction);
    if (!detail.empty()) std::fprintf(stderr, "  %s", detail.c_str());
    std::fprintf(stderr, "   ");
    std::fflush(stderr);
    dirty_ = true;
  }
  void restartClock() { start_ = std::chrono::steady_clock::now(); }
  void endLine() {
    if (dirty_) std::fprintf(stderr, "\n");
    dirty_ = false;
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  io::ResultWriter* writer_;
  bool show_;
  std::ostream& log_;
  bool dirty_ = false;
  std::vector<std::string> failed_;
  std::string changes_;  // the step changes so far, for the result file
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// A stream that drops everything: what ranks other than 0 log to.
struct NullStream : std::ostream {
  NullStream() : std::ostream(nullptr) {}
};

/// The in-run accuracy checks: a line in the log, the table and the largest error in the file.
void recordChecks(io::ResultWriter& writer, const solve::AccuracyCheck& c, std::ostream& log) {
  const auto& results = c.results();
  const solve::AccuracyCheckResult* worst = c.largest();
  int above = 0, after = 0;
  for (const auto& r : results) {
    if (r.failed) continue;
    above += r.error > c.target();
    after += r.after_failure;
  }
  std::ostringstream m;
  m << "accuracy checks: " << results.size() << " span(s) of " << c.span() << " s run again at half the step ("
    << after << " after failures), " << c.evaluations() << " evaluations";
  if (worst)
    m << "; the largest error " << worst->error << " (line " << worst->line << ", t " << worst->t0 << " - " << worst->t1
      << " s), " << above << " above the target " << c.target();
  log << "moorfarm: " << m.str() << "\n";
  writer.setAttribute("accuracy_checks", c.table());
  writer.setAttribute("accuracy_check_largest_error", worst ? worst->error : 0.0);
  writer.setAttribute("accuracy_checks_above_target", static_cast<double>(above));
  writer.setAttribute("accuracy_check_evaluations", c.evaluations());
}

/// The accuracy pilot's choice and table in the result file's root attributes.
void recordAccuracy(io::ResultWriter& writer, const solve::AccuracyChoice& a) {
  writer.setAttribute("accuracy_target", a.target);
  writer.setAttribute("accuracy_predicted_error", a.predicted_error);
  writer.setAttribute("accuracy_window", a.window);
  writer.setAttribute("accuracy_predicted_evaluations", a.run_evaluations);
  writer.setAttribute("accuracy_predicted_seconds", a.run_seconds);
  writer.setAttribute("accuracy_pilot_seconds", a.pilot_seconds);
  writer.setAttribute("accuracy_pilot_evaluations", a.pilot_evaluations);
  writer.setAttribute("accuracy_pilot", a.report());
}

}  // namespace

RunSummary runFarm(const RunOptions& options, MPI_Comm comm, std::ostream& rank0_log) {
  const parallel::Comm ranks(comm);
  const int rank = ranks.rank(), size = ranks.size();
  NullStream quiet;
  std::ostream& log = rank == 0 ? rank0_log : quiet;
  system::FarmSpec spec = io::readFarm(options.farm, options.overrides);
  refuseOutputOverInput(options.output, spec.inputs);
  // Rank 0 looks; every rank learns (the refusal is collective). Anything but an earlier
  // result is refused: the run would replace it.
  const int existing = ranks.broadcast(rank == 0 ? static_cast<int>(existingOutput(options.output)) : 0);
  if (existing == static_cast<int>(ExistingOutput::Other))
    throw InputError("-o " + options.output + " exists and is not a moorfarm result file; the run would replace it: choose "
                     "another output file, or remove it first");
  if (existing == static_cast<int>(ExistingOutput::Result))
    log << "moorfarm: warning: " << options.output << " holds an earlier result; this run replaces it when it starts\n";
  for (const std::string& w : spec.warnings) log << "moorfarm: warning: " << w << "\n";
  if (options.statics_only) spec.solver.duration = 0.0;
  FarmRun run(spec, comm, options.force);  // refuses an unstable dt before anything is written
  system::System& sys = run.system();
  parallel::MpiExchange* exchange = run.exchange();
  if (size > 1) {
    const parallel::Partition& part = run.partition();
    char m[160];
    std::snprintf(m, sizeof m, "%d ranks, %zu clusters, work balance %.3f, %d of %d shared lines cut", size,
                  part.clusters.size(), part.imbalance(), part.cut_lines, part.shared_lines);
    log << "moorfarm: partition: " << m << "\n";
  }
  RunSummary summary;
  summary.nodes = sys.totalNodes();
  solve::TimeStepChoice step = run.step();  // the guard looks again after statics

  const long records = run.recordCount();
  io::ResultWriter::requireSpace(options.output, io::ResultWriter::estimateBytes(sys, spec.output, records), records, comm);
  io::ResultWriter writer(options.output, comm, sys, spec.output);
  writer.setAttribute("farm", options.farm);
  writer.setAttribute("wave_ramp", spec.environment.waves.rampDuration());  // s; 0: none
  if (spec.environment.wind.active()) {
    const env::WindSpec& w = spec.environment.wind;
    writer.setAttribute("wind_speed", w.speed);             // m/s at hub height
    writer.setAttribute("wind_turbulence", w.turbulence);   // sigma / mean
    writer.setAttribute("wind_ramp", w.turbulence > 0.0 ? w.ramp : 0.0);  // s; 0: none
    writer.setAttribute("wind_seed", static_cast<double>(w.seed));
  }
  Reporter reporter(&writer, options.progress, log);
  try {
    VecX x = sys.initialState();
    if (spec.statics.enabled) {
      reporter.restartClock();
      try {
        summary.statics = run.statics(x, &reporter);
      } catch (const NumericalError&) {
        reporter.endLine();
        throw;
      }
      summary.wall_statics = reporter.seconds();
      reporter.endLine();
      std::ostringstream m;
      m << "statics: residual " << summary.statics.residual << " m/s^2 after "
        << summary.statics.iterations << " iterations";
      if (!summary.statics.converged) m << ", not converged: the dynamics start from there, at rest";
      log << "moorfarm: " << m.str() << (summary.statics.converged ? " (converged)\n" : "\n");
      writer.setAttribute("statics", m.str());
      writer.checkpoint();
    } else if (run.hasDynamics() && spec.solver.accuracy > 0.0) {
      reporter.restartClock();
      run.statics(x, &reporter);  // no equilibrium to solve: the accuracy pilot from the given state
    }
    reporter.endLine();
    if (const solve::AccuracyChoice* a = run.accuracy()) {
      log << "moorfarm: " << a->report() << "\n";
      recordAccuracy(writer, *a);
    }
    spec.solver.scheme = run.spec().solver.scheme;  // the pilot's choice with solver.accuracy
    writer.setAttribute("scheme", spec.solver.scheme);
    step = run.step();
    summary.dt = step.dt;
    summary.dt_estimate = step.estimate.dt;
    writer.setAttribute("dt", step.dt);
    writer.setAttribute("dt_estimate", step.estimate.dt);
    writer.setAttribute("dt_limited_by", step.estimate.what);
    if (!run.hasDynamics()) {
      VecX dxdt(x.size());
      sys.rhs(0.0, x, dxdt);
      reporter.record(0.0, sys);
    } else {
      const long every = run.recordEvery();
      if (std::abs(every * step.dt - spec.output.interval) > 1e-9 * spec.output.interval)
        log << "moorfarm: warning: output.interval = " << spec.output.interval
            << " s is not a whole number of steps of " << step.dt << " s; recording every "
            << every * step.dt << " s\n";
      reporter.restartClock();
      const double exchange_before = exchange ? exchange->secondsExchanging() : 0.0;
      const double output_before = writer.secondsWriting();
      const auto r = run.dynamics(x, reporter);
      summary.wall_dynamics = reporter.seconds();
      if (const solve::AccuracyCheck* c = run.accuracyChecks()) recordChecks(writer, *c, log);
      if (exchange) {
        // Traffic and time in the exchange, over the ranks (statistics, not physics).
        double worst[2] = {exchange->secondsExchanging() - exchange_before, writer.secondsWriting() - output_before};
        long total[2] = {exchange->messagesPerEvaluation(), exchange->bytesPerEvaluation()};
        ranks.maxOnRoot(worst, 2);
        ranks.sumOnRoot(total, 2);
        const int stages = solve::makeIntegrator(spec.solver.scheme)->evaluationsPerStep();
        char m[320];
        std::snprintf(m, sizeof m,
                      "exchange: %ld messages, %ld bytes per evaluation over all ranks (%d evaluations a "
                      "step); the busiest rank spent %.3g s (%.1f %% of the dynamics) exchanging and %.3g s "
                      "writing results",
                      total[0], total[1], stages, worst[0], 100.0 * worst[0] / std::max(summary.wall_dynamics, 1e-9),
                      worst[1]);
        log << "moorfarm: " << m << "\n";
      } else {
        char m[128];
        std::snprintf(m, sizeof m, "writing results took %.3g s of the dynamics", writer.secondsWriting() - output_before);
        log << "moorfarm: " << m << "\n";
      }
      summary.steps = r.steps;
      reporter.endLine();
      log << "moorfarm: " << r.steps << " steps of " << step.dt << " s"
          << (r.dt_end != step.dt ? " (" + std::to_string(r.dt_end) + " s from the last change)" : "") << " ("
          << spec.solver.scheme
          << ", estimate " << step.estimate.dt << " s) in " << summary.wall_dynamics << " s, "
          << std::setprecision(3)
          << double(r.steps) * summary.nodes / std::max(summary.wall_dynamics, 1e-9)
          << " node-steps/s\n";
      if (!spec.failures.empty() || spec.breaking.enabled)
        log << "moorfarm: " << reporter.failureSummary() << "\n";
    }
    writer.finish("complete");
  } catch (const std::exception& e) {
    reporter.endLine();
    try {
      writer.finish(std::string("failed: ") + e.what());
    } catch (const OutputError& w) {
      // The run's own failure is the one to report; the file could not say it too.
      if (dynamic_cast<const OutputError*>(&e) == nullptr) log << "moorfarm: error: " << w.what() << "\n";
    }
    throw;
  }
  log << "moorfarm: wrote " << options.output << "\n";
  return summary;
}

void checkFarm(const RunOptions& options, std::ostream& out) {
  const system::FarmSpec spec = io::readFarm(options.farm, options.overrides);
  for (const std::string& w : spec.warnings) out << "moorfarm: warning: " << w << "\n";
  // As `run` does it on one rank: the guard on the first-guess shapes, then (unless --quick)
  // the static equilibrium and the guard on it, which is the step a run uses and holds to.
  FarmRun run(spec, MPI_COMM_SELF, true);
  const system::System& sys = run.system();
  const solve::TimeStepChoice first = run.step();
  out << options.farm << ": valid\n"
      << "  platforms " << spec.platforms.size() + spec.floating_platforms << " (" << spec.floating_platforms
      << " floating), other bodies " << spec.bodies.size() - spec.floating_platforms << ", rods " << spec.rods.size()
      << ", points " << spec.points.size()
      << ", lines " << spec.lines.size() << ", nodes " << sys.totalNodes() << ", state size "
      << sys.stateSize() << "\n"
      << "  build " << core::buildLine() << ", on " << core::cpuModel() << "\n";
  int rotors = 0;
  for (const model::Body& b : spec.bodies) rotors += static_cast<int>(b.rotors.size());
  if (const env::WindSpec& w = spec.environment.wind; w.active() || rotors > 0) {
    out << "  wind: ";
    if (w.active())
      out << w.speed << " m/s towards " << w.heading * 180.0 / kPi << " deg, "
          << (w.turbulence > 0.0 ? std::to_string(std::lround(100.0 * w.turbulence)) + " % turbulence (Kaimal, seed " +
                                       std::to_string(w.seed) + ")"
                                 : std::string("steady"));
    else
      out << "none (environment.wind not given: the rotors give no thrust)";
    out << "; rotors " << rotors << "\n";
  }
  auto stableStep = [&](const solve::StepLimit& limit, const char* where) {
    out << "  stable time step with " << run.spec().solver.scheme << " over " << spec.solver.duration << " s: " << limit.dt
        << " s (" << limit.what << ")" << where << "\n";
  };
  const bool equilibrium = !options.quick && spec.statics.enabled && run.hasDynamics();
  bool converged = true;  // or the dynamics start from an unconverged solve (statics.unconverged)
  if (equilibrium) {
    VecX x = run.system().initialState();
    try {
      const auto r = run.statics(x, nullptr);
      converged = r.converged;
      if (r.converged)
        out << "  static equilibrium: reached in " << r.iterations << " iterations (residual " << r.residual << " m/s^2)\n";
      else
        out << "  static equilibrium: not reached in " << r.iterations << " iterations (residual " << r.residual
            << " m/s^2" << (r.where.empty() ? "" : ", " + r.where)
            << "): the dynamics start from there, at rest (statics.unconverged: start_there)\n";
    } catch (const NumericalError&) {
      // What is known without it, then the reason (exit 3, as the run would).
      stableStep(first.estimate, " on the first-guess shapes");
      out << "  static equilibrium: not reached\n";
      throw;
    }
  }
  if (spec.solver.accuracy > 0.0 && run.hasDynamics()) {
    if (!options.quick && !spec.statics.enabled) {
      VecX x = run.system().initialState();
      run.statics(x, nullptr);  // no equilibrium to solve: the pilot from the given state
    }
    if (const solve::AccuracyChoice* a = run.accuracy()) {
      std::string report = a->report();
      for (std::size_t i = 0; (i = report.find('\n', i)) != std::string::npos; i += 3) report.replace(i, 1, "\n  ");
      out << "  " << report << "\n";
      // The spatial side, from the equilibrium the run starts at (statics at twice the segments).
      if (equilibrium)
        out << "  " << solve::describeSegments(solve::estimateSegments(spec, run.system(), spec.solver.accuracy),
                                              spec.solver.accuracy)
            << "\n";
    } else {
      out << "  accuracy: the pilot runs at the start of the run (--quick skips it here); until then, "
          << spec.solver.scheme << " at solver.cfl\n";
    }
  }
  const solve::TimeStepChoice& step = run.step();
  stableStep(step.estimate, equilibrium && !converged ? " on the static solve's last shapes"
                            : equilibrium            ? " at the static equilibrium"
                            : spec.statics.enabled ? " on the first-guess shapes (--quick)"
                                                   : "");
  if (equilibrium && first.estimate.dt != step.estimate.dt && !run.accuracy())  // first: the provisional scheme's
    out << "    on the first-guess shapes: " << first.estimate.dt << " s (" << first.estimate.what << ")\n";
  if (step.estimate.undamped) out << "  that mode has no damping: " << step.estimate.advice << "\n";
  // As FarmRun refuses: a given solver.dt above the limit where the run starts (the static
  // equilibrium, or the given shapes without statics); a step chosen by solver.cfl follows it.
  // With --quick and statics on, the equilibrium is not known: a dt above the first-guess
  // shapes' limit is reported, and the run decides.
  const double margin = spec.solver.dt_margin;
  const bool unknown_start = spec.statics.enabled && !equilibrium && run.hasDynamics();
  const bool above = step.dt > margin * step.estimate.dt;
  out << "  solver: " << run.spec().solver.scheme << ", dt " << step.dt << " s, duration " << spec.solver.duration << " s"
      << (spec.solver.dt > 0.0 && step.dt < spec.solver.dt
              ? "  (solver.dt " + (std::ostringstream() << spec.solver.dt).str() +
                    " s is above the stable step: shortened, solver.dt_above_limit: shorten)"
          : !above              ? ""
          : unknown_start       ? "  (above the limit on the first-guess shapes: the run checks it at the static equilibrium)"
          : options.force       ? "  (dt above the limit: --force starts it anyway)"
                                : "  (dt above the limit: run refuses it)")
      << "\n";
  const long records = run.recordCount();
  out << "  results: " << records << " records every " << spec.output.interval << " s, about "
      << std::setprecision(3) << io::ResultWriter::estimateBytes(sys, spec.output, records) / 1e6 << " MB\n";
  // The XDMF beside the result (io/Xdmf.hpp): what ParaView will show, and what it will not.
  {
    const bool lines = spec.output.node_positions && sys.totalNodes() > 0;
    const bool others = (spec.output.points && !spec.points.empty()) || !sys.bodies().empty() || !sys.rods().empty();
    out << "  3-D (OUT.xdmf beside the result, for ParaView): ";
    if (!lines && !others)
      out << "not written: nothing it can draw is recorded; set output.node_positions: true for the lines\n";
    else if (!lines)
      out << "points, bodies and rods only; the lines need output.node_positions: true\n";
    else
      out << "lines" << (spec.output.segment_tensions ? " coloured by segment tension" : " (their tension needs output.segment_tensions: true)")
          << (others ? ", points, bodies and rods" : "") << "\n";
  }
  // Memory: what this process holds now, measured (the model with its line and wave caches,
  // and statics), and what a run adds: the integrator's copies of the state and the result
  // writer's block of records. Per rank a run holds about its share of the model.
  {
    const auto scheme = solve::makeIntegrator(run.spec().solver.scheme);
    const double state_bytes = 8.0 * static_cast<double>(sys.stateSize()) * (scheme->evaluationsPerStep() + 3);
    const double buffer_bytes = io::ResultWriter::estimateBytes(sys, spec.output, std::min<long>(records, 64));
    out << "  memory: " << std::setprecision(3) << core::peakResidentBytes() / 1e6
        << " MB peak resident here (the model, its caches" << (equilibrium ? ", statics" : "")
        << "); a run adds about " << (state_bytes + buffer_bytes) / 1e6 << " MB (" << run.spec().solver.scheme
        << " stages of the state, a block of records)\n";
  }
  // check refuses what run refuses, with the same message (exit 2).
  if (above && !unknown_start && !options.force) throw InputError(solve::stepRefusal(spec.solver, step));
}

void describePartition(const RunOptions& options, int ranks, std::ostream& out) {
  const system::FarmSpec spec = io::readFarm(options.farm, options.overrides);
  out << parallel::describe(parallel::partitionFarm(spec, ranks), spec);
}

namespace {

/// Writes `text` to `path` through PATH.partial and a rename: a failed write leaves nothing
/// that looks complete.
void writeAtomically(const std::string& path, const std::string& text, const char* command) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f.good()) throw InputError(std::string(command) + ": cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(std::string(command) + ": cannot write '" + path + "'");
}

}  // namespace

void importMoorDyn(const std::string& deck, const std::string& path, std::ostream& log) {
  const io::DeckImport imported = io::importMoorDyn(deck);
  io::readFarm(deck);  // what the deck became must read as a farm before anything is written
  writeAtomically(path, imported.yaml, "import-moordyn");
  for (const std::string& w : imported.warnings) log << "moorfarm: warning: " << w << "\n";
  log << "moorfarm: wrote " << path << " from the MoorDyn deck " << deck << "\n";
}

void generateFarm(const ArrayOptions& options, const std::string& path) {
  std::ostringstream text;
  writeArrayFarm(options, text);
  writeAtomically(path, text.str(), "generate");
}

int describeBatch(const std::string& path, const std::vector<std::string>& overrides, std::ostream& out) {
  const batch::Job job = batch::readJob(path, overrides);
  out << path << ": " << job.cases.size() << " cases on " << job.farm << "\n";
  int bad = 0;
  for (const batch::Case& c : job.cases) {
    std::string status = "ok";
    try {
      io::readFarm(job.farm, c.overrides, job.caseOrigin(c.index));
    } catch (const InputError& e) {
      status = std::string("bad input: ") + e.what();
      ++bad;
    }
    out << "  case " << c.index << ": " << c.label << "  [" << status << "]\n";
  }
  if (bad) out << bad << " of " << job.cases.size() << " cases have bad input\n";
  return bad;
}

void printKeys(const std::vector<std::string>& sections, bool schema, std::ostream& out) {
  if (schema) {
    if (!sections.empty()) throw InputError("moorfarm keys --schema: the schema covers the whole file; give no sections");
    out << io::keys::jsonSchema();
    return;
  }
  std::vector<std::string> paths = sections;
  std::string known;
  for (const io::keys::Section& s : io::keys::table()) {
    known += (known.empty() ? "" : ", ") + s.path;
    if (sections.empty()) paths.push_back(s.path);
  }
  for (const std::string& p : paths) {
    bool found = false;
    for (const io::keys::Section& s : io::keys::table()) found |= s.path == p;
    if (!found) throw InputError("moorfarm keys: no section " + p + " in the key table; it has: " + known);
  }
  out << io::keys::markdown(paths);
}

}  // namespace moorfarm::app
