#include "solve/Accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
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
  bool drift = false;        ///< first order where free bodies move: three runs, the drift grown
};

/// Both end tensions of every reported line, NaN for the lines another rank integrates: what
/// an in-run check keeps of the run and of its run at half the step, record by record.
std::vector<double> endTensions(const system::System& sys) {
  std::vector<double> row(2 * sys.reportedLines(), std::numeric_limits<double>::quiet_NaN());
  for (int r = 0; r < sys.reportedLines(); ++r) {
    if (!sys.ownsLine(sys.pieces(r).front())) continue;
    row[2 * r] = sys.reportedTension(r, false);
    row[2 * r + 1] = sys.reportedTension(r, true);
  }
  return row;
}

class SpanSampler : public Observer {
 public:
  std::vector<std::vector<double>> rows;
  void record(double, const system::System& sys) override { rows.push_back(endTensions(sys)); }
};

/// Richardson's factor for a scheme of order p: the error of the run at h is its difference
/// from the run at h / 2 times 2^p / (2^p - 1).
double richardson(int order) { return std::pow(2.0, order) / (std::pow(2.0, order) - 1.0); }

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
      std::snprintf(line, sizeof line, "  %-6s dt %-11.5g error %-10.3g %s %.4g evaluations/s%s", t.scheme.c_str(),
                    t.dt, t.error, t.error <= target ? "meets it, " : "above it, ", t.cost,
                    t.floor ? " (no better at half the step: round-off level)" : "");
    m << line;
    if (t.drift > 0.0)
      m << " (three runs; of it " << t.drift << " the first-order part, grown through the run: free bodies drift)";
    else if (t.three)
      m << " (three runs: against the finest pair's extrapolation)";
    m << "\n";
  }
  if (!skipped.empty()) m << "  " << skipped << "\n";
  m << "accuracy: chose " << scheme << " at dt = " << dt << " s, predicted error ";
  if (predicted_error < kSmallestAccuracy)
    m << "below " << kSmallestAccuracy << " (the window's estimate " << predicted_error << ")";
  else
    m << predicted_error;
  m << " (target " << target << "), " << run_evaluations << " evaluations, about " << run_seconds
    << " s of dynamics; the pilot took " << pilot_seconds << " s (" << pilot_evaluations << " evaluations)";
  // Below 1e-6 (the smallest target solver.accuracy takes) the estimate is a difference of two
  // runs at the level of the static solve's tolerance, and an error that grows slowly through
  // the run (a chain lying on a frictionless seabed, which nothing holds along it) is far
  // beyond what the window shows: the step is then the stable limit's, not the target's.
  if (predicted_error < kSmallestAccuracy)
    m << "; below " << kSmallestAccuracy << " the pilot stands by the bound, not the estimate (the step is set by "
         "stability, far inside the target)";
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
  // Samples: every record the window holds when that is 40 or more, else 40 on a finer grid
  // that divides the output interval; every step tried (a whole fraction of the grid, and its
  // halves) lands on them, and the chosen one records on the output interval. Every record,
  // not every other: the error of a shock (a motion that starts at full speed, a snap) lives in
  // a few records, and a pilot that sampled every second one measured a stiff pennant's error
  // at 4.2e-4 where the run's records have 1.4e-3.
  const double want = window / 40.0;
  const double ds = want >= output_interval ? output_interval : output_interval / std::ceil(output_interval / want);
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
  // The Richardson difference of two runs (module comment), the largest over the lines. The
  // window is cut into parts, each standing for a stretch of the run; a part's first half is
  // the stretch's start (counted once), its second half the rest of it (counted as often as
  // it fits). Without a failure in the window: one part, the whole window, for the whole run.
  // With one: the first half of the window for the run before the failure, the second half
  // for the run after it.
  if (!(split > 0.0)) split = 0.5 * window;
  const bool failure = split > 0.5 * window * (1.0 + 1e-12);
  struct Piece {
    double from, to, weight;  // [s] in the window, and how often it counts
    double grow;              // a drift growing linearly from t = 0: its mean t^2 over the stretch / over the piece
  };
  std::vector<Piece> pieces;
  auto meanSquare = [](double a, double b) { return b > a ? (b * b * b - a * a * a) / (3.0 * (b - a)) : a * a; };
  // `run_from`: where in the run the stretch starts; the piece's second half stands for the
  // rest of the stretch, [run_from + half, run_from + stretch] of the run.
  auto part = [&](double from, double length, double stretch, double run_from) {
    const double half = 0.5 * length;
    pieces.push_back({from, from + half, std::min(1.0, stretch / half), 1.0});
    const double rest = std::max(0.0, (stretch - half) / half);
    const double grow = rest > 1.0 ? meanSquare(run_from + half, run_from + stretch) / meanSquare(from + half, from + length) : 1.0;
    pieces.push_back({from + half, from + length, rest, std::max(1.0, grow)});
  };
  if (failure) {
    part(0.0, 0.5 * window, split, 0.0);
    part(0.5 * window, 0.5 * window, duration - split, split);
  } else {
    part(0.0, window, duration, 0.0);
  }
  // The estimate of the error at h, the largest over the lines. Two runs (a at h, b at h / 2):
  // their difference (the caller applies Richardson's factor). Three (c at h / 4): a against the reference the
  // finest pair extrapolates to, T* = c + (c - b) / (2^p - 1); with `drift`, the part of the
  // scheme's order, 2^p (b - T*), counts as grown through the run (piece.grow) and the rest as
  // it is (module comment). `*drifting` is set to the grown part's share alone.
  auto estimate = [&](const PilotRun& a, const PilotRun& b, const PilotRun* c, int order, bool drift,
                      double* drifting) {
    double worst = 0.0, worst_drift = 0.0;
    const size_t n = a.tensions.size();
    const long samples = std::lround(window / ds) + 1;
    const size_t per = samples > 0 ? n / samples : 0;
    const double q = std::pow(2.0, order);
    if (per > 0 && b.tensions.size() == n && (!c || c->tensions.size() == n) && per * samples == n) {
      for (size_t l = 0; l + 1 < per; l += 2) {
        double sum = 0.0, ref = 0.0, grown = 0.0;
        for (long j = 0; j < samples; ++j) {
          // The piece a sample is in: a sample on a boundary belongs to the earlier one.
          const double t = j * ds;
          std::size_t k = 0;
          while (k + 1 < pieces.size() && t > pieces[k].to + 1e-9 * ds) ++k;
          const double w = pieces[k].weight;
          for (size_t e = 0; e < 2; ++e) {
            const size_t i = j * per + l + e;
            if (!c) {
              const double d = a.tensions[i] - b.tensions[i], v = b.tensions[i];
              sum += w * d * d;
              ref += w * v * v;
              continue;
            }
            const double exact = c->tensions[i] + (c->tensions[i] - b.tensions[i]) / (q - 1.0);
            const double error = a.tensions[i] - exact;
            ref += w * exact * exact;
            if (!drift) {
              sum += w * error * error;
              continue;
            }
            const double ordered = q * (b.tensions[i] - exact), rest = error - ordered;
            sum += w * (rest * rest + pieces[k].grow * ordered * ordered);
            grown += w * pieces[k].grow * ordered * ordered;
          }
        }
        if (ref > 0.0) {
          const double e = std::sqrt(sum / ref);
          if (e > worst) worst = e, worst_drift = std::sqrt(grown / ref);
        }
      }
    }
    const double scene = sys.exchange().maxOf(worst);
    if (drifting) *drifting = sys.exchange().maxOf(worst == scene ? worst_drift : 0.0);
    return scene;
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
    // A first-order scheme's O(h) error in the mean loads drives the slow motion of free bodies
    // (a floating platform's surge, periods of a minute and more), which builds it up over far
    // more than any window (module comment): its trials take three runs and grow that part.
    c.drift = c.order == 1 && !sys.bodies().empty();
    c.dt_max = onGrid(std::min(limit, grid));
    c.lowest_cost = c.evaluations / c.dt_max;
    candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.lowest_cost != b.lowest_cost) return a.lowest_cost < b.lowest_cost;
    if (a.evaluations != b.evaluations) return a.evaluations < b.evaluations;
    return a.scheme < b.scheme;
  });

  // The search, best first: every scheme has a next step to try (its limit, then what its
  // measured error and order predict), and the cheapest of them per simulated second is tried
  // next. The first that meets the target is the choice: every other step still to try costs
  // more. A scheme ends at round-off, unstable at two steps in a row (the guard's limit is
  // stable, so that is a scene it cannot judge), or at 1/64 of its limit (a scheme that needs
  // a smaller step is not the cheapest: the pilot's own cost there would be a large share of
  // the run's).
  //
  // What the pilot spends. Once a scheme has been measured, the cheapest step predicted for a
  // measured scheme is the fallback F (its cost per second c_F). A scheme not yet tried is
  // tried at its limit only where that can pay: on a run long enough that one pair of runs is
  // within kShare of it (3 W <= kShare x duration), only while the pilot, with the trial and
  // a pair at F to follow, stays within kShare of a run at F (four trials that each could have
  // paid for themselves, and did not, once took a 600 s run's pilot to 17 %); on a shorter
  // run, whose pilot cannot be that small, when the trial costs less than it could save
  // against F over the run (what earlier trials spent is spent: counting it against this one
  // once kept a slack chain from ab3 at its limit and chose a run 1.6x as costly).
  constexpr double kShare = 0.05;
  const bool long_run = 3.0 * window <= kShare * duration;
  struct Search {
    const Candidate* c = nullptr;
    double h = 0.0;
    bool measured = false, done = false;
    std::map<double, PilotRun> runs;  // by step: a halving reuses the finer runs of the trial before
    double previous = std::numeric_limits<double>::infinity();
    int unstable_in_a_row = 0;
    double cost() const { return c->evaluations / h; }
  };
  std::vector<Search> searches;
  for (const Candidate& c : candidates) {
    Search s;
    s.c = &c;
    s.h = c.dt_max;
    searches.push_back(std::move(s));
  }
  int best = -1;              // index into choice.trials
  double best_seconds = 0.0;  // the chosen step's own pilot run, for the predicted wall time
  AccuracyTrial closest;      // the smallest error found, for the refusal
  std::vector<std::string> unaffordable;
  // The pilot runs a trial needs at its step h, by their steps (h, h / 2, and h / 4 with three).
  auto cached = [](const Search& s, double h) { return s.runs.count(h) > 0; };
  auto pilotRun = [&](Search& s, double h) -> const PilotRun& {
    auto it = s.runs.find(h);
    if (it == s.runs.end()) it = s.runs.emplace(h, run(s.c->scheme, h)).first;
    return it->second;
  };
  // What the runs still to make for a trial at h cost [evaluations].
  auto toRun = [&](const Search& s, double h, bool three) {
    double e = 0.0;
    for (double f : {1.0, 0.5, 0.25})
      if ((f > 0.3 || three) && !cached(s, f * h)) e += window * s.c->evaluations / (f * h);
    return e;
  };
  while (best < 0) {
    Search* next = nullptr;
    for (Search& s : searches)
      if (!s.done && (!next || s.cost() < next->cost())) next = &s;
    if (!next) break;
    Search& s = *next;
    const double cost = s.cost();
    const double trial = toRun(s, s.h, s.c->drift);
    if (!s.measured) {
      const Search* fallback = nullptr;
      for (const Search& f : searches)
        if (&f != &s && f.measured && !f.done && (!fallback || f.cost() < fallback->cost())) fallback = &f;
      if (fallback) {
        const double cf = fallback->cost();
        const bool pays = long_run ? choice.pilot_evaluations + trial + 3.0 * window * cf <= kShare * cf * duration
                                   : trial < (cf - cost) * duration;
        if (!pays) {
          s.done = true;
          unaffordable.push_back(s.c->scheme);
          continue;
        }
      }
    }
    const PilotRun& coarse = pilotRun(s, s.h);
    const PilotRun& fine = pilotRun(s, 0.5 * s.h);
    s.measured = true;
    AccuracyTrial t;
    t.scheme = s.c->scheme;
    t.dt = s.h;
    t.cost = cost;
    t.unstable = coarse.unstable || fine.unstable;
    double d = 0.0;
    if (!t.unstable) {
      d = estimate(coarse, fine, nullptr, s.c->order, false, nullptr);
      t.error = d * richardson(s.c->order);
      t.floor = d > s.previous / 1.5;
      // Three runs: always for a drift, else where the factor alone decides the verdict.
      if (s.c->drift || (d <= choice.target && t.error > choice.target && !t.floor)) {
        const PilotRun& finest = pilotRun(s, 0.25 * s.h);
        t.three = true;
        if (finest.unstable) {
          t.unstable = true;
        } else {
          t.error = estimate(coarse, fine, &finest, s.c->order, s.c->drift, &t.drift);
          if (!s.c->drift) t.drift = 0.0;
        }
      }
    }
    choice.trials.push_back(t);
    if (progress) progress(t);
    if (!t.unstable && (closest.error < 0.0 || t.error < closest.error)) closest = t;
    if (!t.unstable && t.error <= choice.target) {
      best = static_cast<int>(choice.trials.size()) - 1;
      best_seconds = coarse.seconds;
      break;
    }
    s.unstable_in_a_row = t.unstable ? s.unstable_in_a_row + 1 : 0;
    if (t.floor || s.unstable_in_a_row == 2) {
      s.done = true;
      continue;
    }
    // Next: the step the nominal order predicts for 80 % of the target, at most half this one
    // and at least an eighth; after a halving the finer run is the coarser of the next pair.
    double h = 0.5 * s.h;
    if (!t.unstable && t.error > 0.0)
      h = std::clamp(s.h * std::pow(0.8 * choice.target / t.error, 1.0 / s.c->order), 0.125 * s.h, h);
    h = onGrid(h);
    s.previous = h == 0.5 * s.h && !t.unstable ? d : std::numeric_limits<double>::infinity();
    for (auto it = s.runs.begin(); it != s.runs.end();)  // steps above the next one are done with
      it = it->first > h * (1.0 + 1e-12) ? s.runs.erase(it) : std::next(it);
    s.h = h;
    if (h < s.c->dt_max / 64.0 * (1.0 - 1e-9)) s.done = true;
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
    m << "not tried, as the trial would cost more than it could save or take the pilot above 5 % of the run:";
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

AccuracyCheck::AccuracyCheck(const AccuracyChoice& choice, double duration, double record_interval, double share)
    : scheme_(choice.scheme), target_(choice.target), predicted_(choice.predicted_error), interval_(record_interval) {
  const auto scheme = makeIntegrator(scheme_);
  order_ = scheme->order();
  evaluations_per_step_ = scheme->evaluationsPerStep();
  // A quarter of the pilot's window, in whole records: long enough for the burst of error a
  // snap makes (its first seconds), short enough that a check costs half a window's pair.
  span_ = record_interval * std::max(1.0, std::ceil(0.25 * choice.window / record_interval - 1e-9));
  duration_ = duration;
  budget_ = share * choice.run_evaluations;
  // Periodic checks from the window's middle, spread over the run, with half the budget.
  const double cost = 2.0 * span_ / choice.dt * evaluations_per_step_;
  const double periodic = std::floor(0.5 * budget_ / cost);
  next_periodic_ = 0.5 * choice.window;
  period_ = periodic >= 1.0 ? std::max(span_, (duration - next_periodic_) / periodic)
                            : std::numeric_limits<double>::infinity();
  if (!(periodic >= 1.0)) next_periodic_ = std::numeric_limits<double>::infinity();
}

void AccuracyCheck::start(double t, const VecX& x, double dt, bool after_failure) {
  active_ = true;
  after_failure_ = after_failure;
  t0_ = t;
  dt_ = dt;
  x0_ = x;
  main_.clear();
}

bool AccuracyCheck::atRecord(double t, const VecX& x, double dt, bool changed, system::System& sys) {
  const double eps = 1e-9 * interval_;
  if (changed) {
    active_ = false;  // the span no longer holds one topology and one step: dropped
    failure_waiting_ = true;
  }
  if (active_) {
    main_.push_back(endTensions(sys));
    if (t >= t0_ + span_ - eps) {
      finish(t, sys);
      return true;
    }
    return false;
  }
  const bool periodic = t >= next_periodic_ - eps;
  if (!failure_waiting_ && !periodic) return false;
  while (next_periodic_ <= t + eps) next_periodic_ += period_;
  const bool after_failure = failure_waiting_;
  failure_waiting_ = false;
  const double cost = 2.0 * span_ / dt * evaluations_per_step_;
  if (t + span_ > duration_ + eps || spent_ + cost > budget_ * (1.0 + 1e-9)) return false;
  start(t, x, dt, after_failure);
  main_.push_back(endTensions(sys));
  return false;
}

void AccuracyCheck::finish(double t, system::System& sys) {
  active_ = false;
  AccuracyCheckResult r;
  r.t0 = t0_;
  r.t1 = t;
  r.after_failure = after_failure_;
  SpanSampler shadow;
  VecX y = x0_;
  const auto integrator = makeIntegrator(scheme_);
  GuardOptions quiet;  // no refusal, no change of step, no failure: the system stays as it is
  quiet.failures = false;
  const double h = 0.5 * dt_;
  const long every = 2 * std::max(1L, std::lround(interval_ / dt_));
  try {
    runDynamics(sys, y, *integrator, h, t - t0_, every, shadow, t0_, quiet);
  } catch (const NumericalError&) {
    r.failed = true;  // agreed by every rank, as the run's own divergence is
  }
  spent_ += std::round((t - t0_) / h) * evaluations_per_step_;
  const double factor = richardson(order_);
  double worst = 0.0;
  int line = std::numeric_limits<int>::max();
  if (!r.failed && shadow.rows.size() == main_.size()) {
    for (int l = 0; l < sys.reportedLines(); ++l) {
      double d = 0.0, ref = 0.0;
      for (std::size_t j = 0; j < main_.size(); ++j)
        for (int e = 0; e < 2; ++e) {
          const double a = main_[j][2 * l + e], b = shadow.rows[j][2 * l + e];
          if (std::isnan(a) || std::isnan(b)) continue;
          d += (a - b) * (a - b);
          ref += b * b;
        }
      if (!(ref > 0.0)) continue;
      const double e = std::sqrt(d / ref) * factor;
      if (e > worst) worst = e, line = l;
    }
  } else {
    r.failed = true;
  }
  r.error = sys.exchange().maxOf(worst);
  line = sys.exchange().minOf(worst == r.error && line < sys.reportedLines() ? line : std::numeric_limits<int>::max());
  if (line < sys.reportedLines()) r.line = sys.reportedName(line);
  results_.push_back(r);
  if (!r.failed && r.error > target_ && warn) warn(r);
}

const AccuracyCheckResult* AccuracyCheck::largest() const {
  const AccuracyCheckResult* worst = nullptr;
  for (const AccuracyCheckResult& r : results_)
    if (!r.failed && (!worst || r.error > worst->error)) worst = &r;
  return worst;
}

std::string AccuracyCheck::table() const {
  std::ostringstream m;
  m << "accuracy checks (each span run again at half the step; target " << target_ << ", the pilot predicted "
    << predicted_ << "):";
  for (const AccuracyCheckResult& r : results_) {
    m << "\n  t " << r.t0 << " - " << r.t1 << " s" << (r.after_failure ? " (after a failure)" : "") << ": ";
    if (r.failed) m << "no estimate (the run at half the step went unstable)";
    else m << "error " << r.error << (r.line.empty() ? "" : " (line " + r.line + ")") << (r.error > target_ ? ", above the target" : "");
  }
  if (results_.empty()) m << " none in this run";
  return m.str();
}

}  // namespace moorfarm::solve
