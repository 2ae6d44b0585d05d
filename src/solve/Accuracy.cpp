#include "solve/Accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"

namespace moorfarm::solve {

namespace {

/// Samples of the end tensions of the lines this rank reports, record by record.
class TensionSampler : public Observer {
 public:
  std::vector<double> values;
  void record(double, const system::System& sys) override {
    for (int r = 0; r < sys.reportedLines(); ++r) {
      if (!sys.ownsLine(sys.pieces(r).front())) continue;
      values.push_back(sys.reportedTension(r, false));
      values.push_back(sys.reportedTension(r, true));
    }
  }
};

struct PilotRun {
  std::vector<double> tensions;
  bool unstable = false;
  double seconds = 0.0;
  double evaluations = 0.0;
};

struct Candidate {
  std::string scheme;
  int evaluations = 1, order = 1;
  double dt_max = 0.0;       ///< the largest step tried: the guard's limit on the grid
  double lowest_cost = 0.0;  ///< evaluations per simulated second at dt_max
};

}  // namespace

double defaultAccuracyWindow(double duration) {
  // 8 s holds the start of the motion and most of a wave period; a long run gets a longer
  // window (a 75th of it), which keeps a pilot of one pair of runs near 4 % of the run's cost.
  return std::min(duration, std::max(8.0, duration / 75.0));
}

double accuracyWindow(const system::SolverSpec& solver) {
  return std::min(solver.duration,
                  solver.accuracy_window > 0.0 ? solver.accuracy_window : defaultAccuracyWindow(solver.duration));
}

system::FarmSpec pilotFarm(const system::FarmSpec& spec, std::string* note, double* split) {
  system::FarmSpec pilot = spec;
  const double window = accuracyWindow(spec.solver), duration = spec.solver.duration, middle = 0.5 * window;
  std::ostringstream m;
  // The sea's start-up ramp, when longer, is done by the window's middle: the second half has
  // the sea the rest of the run has.
  const double ramp = spec.environment.waves.rampDuration();
  if (spec.environment.waves.active() && ramp > middle) {
    pilot.environment.waves.setRampDuration(middle);
    m << "the waves' ramp of " << ramp << " s shortened to " << middle << " s";
  }
  double first = std::numeric_limits<double>::infinity();
  for (const auto& f : spec.failures)
    if (f.time > middle && f.time <= duration) first = std::min(first, f.time);
  if (split) *split = first <= duration ? first : middle;
  if (first <= duration) {
    m << (m.tellp() > 0 ? "; " : "") << "timed failures moved into the window:";
    for (auto& f : pilot.failures) {
      if (!(f.time >= first && f.time <= duration)) continue;
      const double moved = duration > first ? middle + (f.time - first) / (duration - first) * middle : middle;
      m << " " << f.time << " s -> " << moved << " s";
      f.time = moved;
    }
  }
  if (note) *note = m.str();
  return pilot;
}

std::string AccuracyChoice::report() const {
  std::ostringstream m;
  m << "accuracy pilot: " << window << " s window from the start, tensions every " << sample_interval
    << " s" << (note.empty() ? "" : " (" + note + ")")
    << "; estimated relative L2 error of line-end tensions over the run (target " << target << "):\n";
  for (const AccuracyTrial& t : trials) {
    char line[200];
    if (t.unstable)
      std::snprintf(line, sizeof line, "  %-6s dt %-11.5g unstable in the window\n", t.scheme.c_str(), t.dt);
    else
      std::snprintf(line, sizeof line, "  %-6s dt %-11.5g error %-10.3g %s %.4g evaluations/s%s\n", t.scheme.c_str(),
                    t.dt, t.error, t.error <= target ? "meets it, " : "above it, ", t.cost,
                    t.floor ? " (no better at half the step: round-off level)" : "");
    m << line;
  }
  if (!skipped.empty()) m << "  " << skipped << "\n";
  m << "accuracy: chose " << scheme << " at dt = " << dt << " s, predicted error " << predicted_error
    << " (target " << target << "), " << run_evaluations << " evaluations, about " << run_seconds
    << " s of dynamics; the pilot took " << pilot_seconds << " s (" << pilot_evaluations << " evaluations)";
  return m.str();
}

AccuracyChoice chooseForAccuracy(const system::SolverSpec& solver, double output_interval, system::System& sys,
                                 const VecX& x0, const PilotSystem& fresh, double split,
                                 const std::function<void(const AccuracyTrial&)>& progress) {
  AccuracyChoice choice;
  choice.target = solver.accuracy;
  const double duration = solver.duration;
  const double window = accuracyWindow(solver);
  choice.window = window;
  // Samples: the records themselves when the window holds 40 or more, else 40 on a finer grid
  // that divides the output interval; every step tried (a whole fraction of the grid, and its
  // halves) lands on them, and the chosen one records on the output interval.
  const double want = window / 40.0;
  const double ds = want >= output_interval ? output_interval * std::floor(want / output_interval)
                                            : output_interval / std::ceil(output_interval / want);
  choice.sample_interval = ds;
  const double grid = std::min(ds, output_interval);
  auto onGrid = [&](double h) { return grid / std::ceil(grid / h * (1.0 - 1e-12)); };

  auto run = [&](const std::string& scheme, double h) {
    PilotRun r;
    system::System& s = fresh();
    VecX x = x0;
    const auto integrator = makeIntegrator(scheme);
    TensionSampler sampler;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      GuardOptions guard;  // not refused: the pilot learns what is unstable
      guard.run_duration = duration;
      runDynamics(s, x, *integrator, h, window, std::lround(ds / h), sampler, 0.0, guard);
    } catch (const NumericalError&) {
      r.unstable = true;  // the same on every rank: divergence and the monitor are agreed
    }
    r.seconds = sys.exchange().maxOf(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    r.evaluations = std::round(window / h) * integrator->evaluationsPerStep();
    r.tensions = std::move(sampler.values);
    choice.pilot_seconds += r.seconds;
    choice.pilot_evaluations += r.evaluations;
    return r;
  };
  // The Richardson difference of two runs (module comment), the largest over the lines.
  if (!(split > 0.0)) split = 0.5 * window;
  const double k1 = split / (0.5 * window), k2 = (duration - split) / (0.5 * window);
  auto difference = [&](const PilotRun& a, const PilotRun& b) {
    double worst = 0.0;
    const size_t n = a.tensions.size();
    const long samples = std::lround(window / ds) + 1;
    const size_t per = samples > 0 ? n / samples : 0;
    if (per > 0 && b.tensions.size() == n && per * samples == n) {
      for (size_t l = 0; l + 1 < per; l += 2) {
        double s1 = 0.0, s2 = 0.0, r1 = 0.0, r2 = 0.0;
        for (long j = 0; j < samples; ++j) {
          const bool first = j * ds <= 0.5 * window + 1e-9 * ds;
          for (size_t e = 0; e < 2; ++e) {
            const size_t i = j * per + l + e;
            const double d = a.tensions[i] - b.tensions[i], t = b.tensions[i];
            (first ? s1 : s2) += d * d;
            (first ? r1 : r2) += t * t;
          }
        }
        const double ref = k1 * r1 + k2 * r2;
        if (ref > 0.0) worst = std::max(worst, std::sqrt((k1 * s1 + k2 * s2) / ref));
      }
    }
    return sys.exchange().maxOf(worst);
  };

  // Candidates by their lowest possible cost (at the guard's limit), the fewest evaluations a
  // step first among equals, then by name: the same order on every rank.
  std::vector<Candidate> candidates;
  const std::vector<std::string> names = solver.scheme_given ? std::vector<std::string>{solver.scheme}
                                                             : integratorNames();
  for (const std::string& name : names) {
    const auto scheme = makeIntegrator(name);
    const double limit = guardLimit(sys, *scheme, duration).dt;
    if (!(limit > 0.0)) continue;
    Candidate c;
    c.scheme = name;
    c.evaluations = scheme->evaluationsPerStep();
    c.order = scheme->order();
    c.dt_max = onGrid(std::min(limit, grid));
    c.lowest_cost = c.evaluations / c.dt_max;
    candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.lowest_cost != b.lowest_cost) return a.lowest_cost < b.lowest_cost;
    if (a.evaluations != b.evaluations) return a.evaluations < b.evaluations;
    return a.scheme < b.scheme;
  });

  int best = -1;              // index into choice.trials
  double best_seconds = 0.0;  // the chosen step's own pilot run, for the predicted wall time
  AccuracyTrial closest;      // the smallest error found, for the refusal
  auto bestCost = [&] { return best < 0 ? std::numeric_limits<double>::infinity() : choice.trials[best].cost; };
  // Once a choice is made, the pilot looks further only where it can save more than it spends:
  // a trial of `evaluations` that could bring the run's cost per second down to `cost`.
  auto worthIt = [&](double evaluations, double cost) {
    return best < 0 || evaluations < (bestCost() - cost) * duration;
  };
  std::vector<std::string> unaffordable;
  for (const Candidate& c : candidates) {
    if (c.lowest_cost >= bestCost()) break;
    if (!worthIt(3.0 * window * c.lowest_cost, c.lowest_cost)) {
      unaffordable.push_back(c.scheme);
      continue;
    }
    const double factor = std::pow(2.0, c.order) / (std::pow(2.0, c.order) - 1.0);
    double h = c.dt_max, previous = std::numeric_limits<double>::infinity();
    PilotRun coarse = run(c.scheme, h);
    // A scheme ends at the target, at round-off, above the best's cost, unstable at two steps
    // in a row (the guard's limit is stable, so that is a scene it cannot judge), or at 1/64
    // of its limit (a scheme that needs a smaller step is not the cheapest: the pilot's own
    // cost there would be a large share of the run's).
    int unstable_in_a_row = 0;
    for (int level = 0; level < 40 && h >= c.dt_max / 64.0 * (1.0 - 1e-9); ++level) {
      const double cost = c.evaluations / h;
      if (cost >= bestCost() || !worthIt(2.0 * window * cost, cost)) break;
      PilotRun fine = run(c.scheme, 0.5 * h);
      AccuracyTrial t;
      t.scheme = c.scheme;
      t.dt = h;
      t.cost = cost;
      t.unstable = coarse.unstable || fine.unstable;
      double d = 0.0;
      if (!t.unstable) {
        d = difference(coarse, fine);
        t.error = d * factor;
        t.floor = d > previous / 1.5;
      }
      choice.trials.push_back(t);
      if (progress) progress(t);
      if (!t.unstable && (closest.error < 0.0 || t.error < closest.error)) closest = t;
      if (!t.unstable && t.error <= choice.target) {
        best = static_cast<int>(choice.trials.size()) - 1;
        best_seconds = coarse.seconds;
        break;
      }
      unstable_in_a_row = t.unstable ? unstable_in_a_row + 1 : 0;
      if (t.floor || unstable_in_a_row == 2) break;
      // Next: the step the nominal order predicts for 80 % of the target, at most half this one
      // and at least an eighth.
      double next = 0.5 * h;
      if (!t.unstable && t.error > 0.0)
        next = std::clamp(h * std::pow(0.8 * choice.target / t.error, 1.0 / c.order), 0.125 * h, next);
      next = onGrid(next);
      previous = next == 0.5 * h && !t.unstable ? d : std::numeric_limits<double>::infinity();
      if (next == 0.5 * h) {
        coarse = std::move(fine);
      } else {
        if (c.evaluations / next >= bestCost() || !worthIt(3.0 * window * c.evaluations / next, c.evaluations / next)) break;
        coarse = run(c.scheme, next);
      }
      h = next;
    }
  }
  if (best < 0) {
    std::ostringstream m;
    m << "solver.accuracy: no scheme reached a relative tension error of " << choice.target << " in the "
      << window << " s pilot";
    if (closest.error >= 0.0)
      m << "; the smallest error found was " << closest.error << " (" << closest.scheme << " at dt = " << closest.dt
        << " s)" << (closest.floor ? ", at the level of round-off and the static solve's tolerance" : "");
    else
      m << "; every step tried went unstable";
    m << ": ask for a larger solver.accuracy, or give solver.scheme and solver.dt instead";
    throw InputError(m.str());
  }
  if (!unaffordable.empty()) {
    std::ostringstream m;
    m << "not tried, as the trial would cost more than it could save:";
    for (const auto& n : unaffordable) m << " " << n;
    choice.skipped = m.str();
  }
  const AccuracyTrial& chosen = choice.trials[best];
  choice.scheme = chosen.scheme;
  choice.dt = chosen.dt;
  choice.predicted_error = chosen.error;
  choice.run_evaluations = chosen.cost * duration;
  choice.run_seconds = best_seconds * duration / window;
  return choice;
}

}  // namespace moorfarm::solve
