// solver.accuracy (solve/Accuracy.hpp): the pilot's predicted error against the error the run
// it chooses actually has, measured against a converged reference; the reader's keys; a target
// no scheme reaches. The study over seven scenes and three targets is
// tests/bench/accuracy_study.py (tests/README.md, "Speed or accuracy by a number").
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "solve/Accuracy.hpp"
#include "solve/Simulation.hpp"

using namespace moorfarm;

namespace {

const char* kSurge = "templates.oc4.motion={type: harmonic, amplitude: [5, 0, 1, 0, 2, 0], period: [20, 0, 10, 0, 25, 0]}";

/// Every line's two end tensions at every record.
struct Tensions : solve::Observer {
  std::vector<std::vector<double>> rows;
  void record(double, const system::System& sys) override {
    std::vector<double> row;
    for (int r = 0; r < sys.reportedLines(); ++r)
      for (bool b : {false, true}) row.push_back(sys.reportedTension(r, b));
    rows.push_back(row);
  }
};

/// The pilot's measure (solve/Accuracy.hpp) over whole histories: the largest over the lines of
/// the relative L2 error of the line's two end tensions.
double relativeError(const Tensions& a, const Tensions& ref) {
  EXPECT_EQ(a.rows.size(), ref.rows.size());
  double worst = 0.0;
  for (std::size_t l = 0; l + 1 < ref.rows[0].size(); l += 2) {
    double d = 0.0, r = 0.0;
    for (std::size_t j = 0; j < ref.rows.size() && j < a.rows.size(); ++j)
      for (std::size_t e = l; e < l + 2; ++e) {
        d += (a.rows[j][e] - ref.rows[j][e]) * (a.rows[j][e] - ref.rows[j][e]);
        r += ref.rows[j][e] * ref.rows[j][e];
      }
    worst = std::max(worst, std::sqrt(d / r));
  }
  return worst;
}

/// The OC4 mooring with its platform surging, heaving and pitching, from its equilibrium.
struct Surging {
  system::FarmSpec spec;
  std::unique_ptr<system::System> sys, pilot;
  VecX x;
  explicit Surging(const std::string& solver) {
    spec = io::readFarm(testfarms::sourcePath("farm/oc4_semi.yaml"), {kSurge, "solver=" + solver, "output.interval=0.05"});
    sys = std::make_unique<system::System>(spec);
    x = sys->initialState();
    EXPECT_TRUE(solve::solveStatics(*sys, x, spec.statics, nullptr).converged);
    VecX d(x.size());
    sys->rhs(0.0, x, d);
  }
  solve::AccuracyChoice choose() {
    return solve::chooseForAccuracy(
        spec.solver, spec.output.interval, *sys, x,
        [this]() -> system::System& {
          pilot = std::make_unique<system::System>(spec);
          return *pilot;
        },
        0.0);
  }
  Tensions run(const std::string& scheme, double dt) {
    system::System s(spec);
    VecX y = x;
    Tensions t;
    auto integ = solve::makeIntegrator(scheme);
    solve::runDynamics(s, y, *integ, dt, spec.solver.duration, std::lround(spec.output.interval / dt), t);
    return t;
  }
};

/// The pilot of `spec` from its static equilibrium (returned through `start`), as a run has it:
/// the farm as pilotFarm changes it, and the split that goes with it.
solve::AccuracyChoice pilotOf(const system::FarmSpec& spec, VecX* start = nullptr) {
  system::System sys(spec);
  VecX x = sys.initialState();
  EXPECT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  std::string note;
  double split = 0.0;
  const system::FarmSpec pilot_spec = solve::pilotFarm(spec, &note, &split);
  std::unique_ptr<system::System> pilot;
  solve::AccuracyChoice c = solve::chooseForAccuracy(
      spec.solver, spec.output.interval, sys, x,
      [&]() -> system::System& {
        pilot = std::make_unique<system::System>(pilot_spec);
        return *pilot;
      },
      split);
  if (start) *start = x;
  return c;
}

}  // namespace

TEST(Accuracy, ThePilotPredictsTheErrorOfTheRunItChooses) {
  // OC4 surging for 30 s (the pilot's window is 8 s of it). For each target: the choice meets
  // it by the pilot's own estimate, and the run's actual error against rk4 at a tenth of the
  // step is within a factor 2 of that estimate (the claim of the issue; measured here 1.1-1.4).
  for (double target : {1e-3, 1e-4}) {
    Surging s("{accuracy: " + std::to_string(target) + ", duration: 30}");
    const solve::AccuracyChoice c = s.choose();
    ASSERT_FALSE(c.trials.empty());
    EXPECT_LE(c.predicted_error, target);
    EXPECT_DOUBLE_EQ(c.window, 8.0);
    // The step lands on the records: a whole fraction of the output interval.
    EXPECT_NEAR(std::fmod(0.05 / c.dt + 0.5, 1.0), 0.5, 1e-6) << c.dt;
    const Tensions run = s.run(c.scheme, c.dt);
    const Tensions ref = s.run("rk4", 0.05 / std::ceil(0.05 / (c.dt / 10.0)));
    const double actual = relativeError(run, ref);
    EXPECT_GT(c.predicted_error / actual, 0.5) << c.report() << "\nactual " << actual;
    EXPECT_LT(c.predicted_error / actual, 2.0) << c.report() << "\nactual " << actual;
    // The predicted cost is the run's: evaluations a step x steps.
    EXPECT_NEAR(c.run_evaluations, solve::makeIntegrator(c.scheme)->evaluationsPerStep() * 30.0 / c.dt, 1.0);
  }
}

TEST(Accuracy, ATighterTargetCostsMoreAndIsMetByTheChoice) {
  // The cheapest choice for 1e-2 is at some scheme's stable limit; 1e-4 needs a smaller step
  // or a higher order, at a higher cost per simulated second.
  Surging loose("{accuracy: 1.0e-2, duration: 30}"), tight("{accuracy: 1.0e-4, duration: 30}");
  const auto a = loose.choose(), b = tight.choose();
  EXPECT_LT(a.run_evaluations, b.run_evaluations) << a.report() << "\n" << b.report();
  EXPECT_LE(b.predicted_error, 1e-4);
  // A scheme named in the farm is the only one tried.
  Surging named("{scheme: rk4, accuracy: 1.0e-3, duration: 30}");
  const auto c = named.choose();
  EXPECT_EQ(c.scheme, "rk4");
  for (const auto& t : c.trials) EXPECT_EQ(t.scheme, "rk4");
}

TEST(Accuracy, ATargetNoSchemeReachesIsRefusedWithTheBestFound) {
  // Forward Euler, first order, needs about 1/2000 of its stable step for 1e-6 here: beyond the
  // 1/64 the pilot tries. The refusal names the smallest error found and what to do.
  Surging s("{scheme: euler, accuracy: 1.0e-6, accuracy_window: 0.5, duration: 30}");
  try {
    s.choose();
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no scheme reached a relative tension error of 1e-06"), std::string::npos) << m;
    EXPECT_NE(m.find("the smallest error found was"), std::string::npos) << m;
    EXPECT_NE(m.find("euler at dt = "), std::string::npos) << m;
  }
}

TEST(Accuracy, TheReaderTakesTheKeysAndRefusesWhatContradictsThem) {
  const std::string farm = testfarms::sourcePath("farm/oc4_semi.yaml");
  const auto spec = io::readFarm(farm, {"solver={accuracy: 1.0e-3, accuracy_window: 5, duration: 30}"});
  EXPECT_DOUBLE_EQ(spec.solver.accuracy, 1e-3);
  EXPECT_DOUBLE_EQ(spec.solver.accuracy_window, 5.0);
  EXPECT_FALSE(spec.solver.scheme_given);
  EXPECT_DOUBLE_EQ(solve::accuracyWindow(spec.solver), 5.0);
  // Defaults: 8 s, a 75th of a long run, never more than the run.
  EXPECT_DOUBLE_EQ(solve::defaultAccuracyWindow(60.0), 8.0);
  EXPECT_DOUBLE_EQ(solve::defaultAccuracyWindow(1200.0), 16.0);
  EXPECT_DOUBLE_EQ(solve::defaultAccuracyWindow(5.0), 5.0);
  auto refused = [&](const std::string& solver, const std::string& words) {
    try {
      io::readFarm(farm, {"solver=" + solver});
      ADD_FAILURE() << solver << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("{accuracy: 1.0e-3, dt: 0.001}", "give either solver.accuracy (the pilot chooses the step) or solver.dt");
  refused("{accuracy: 1.0e-3, cfl: 0.5}", "or solver.cfl, not both");
  refused("{accuracy_window: 5}", "give solver.accuracy too");
  refused("{accuracy: 1.0e-9}", "accuracy");
  refused("{accuracy: 2}", "accuracy");
  refused("{accuracy_checks: 0.2}", "give solver.accuracy too");
  refused("{accuracy: 1.0e-3, accuracy_checks: 1.5}", "accuracy_checks");
  EXPECT_DOUBLE_EQ(spec.solver.accuracy_checks, 0.1);
  EXPECT_DOUBLE_EQ(io::readFarm(farm, {"solver={accuracy: 1.0e-3, accuracy_checks: 0}"}).solver.accuracy_checks, 0.0);
}

TEST(Accuracy, ATimedFailureLaterInTheRunHappensInThePilotsWindow) {
  // A failure at 20 s of a 60 s run is moved to the middle of the 8 s window (4 s), a second at
  // 40 s to where it falls when the rest of the run is squeezed into the second half.
  system::FarmSpec spec;
  spec.solver.duration = 60.0;
  spec.failures.resize(3);
  spec.failures[0].time = 20.0;
  spec.failures[1].time = 40.0;
  spec.failures[2].time = 2.0;  // inside the first half: kept
  std::string note;
  double split = 0.0;
  const auto pilot = solve::pilotFarm(spec, &note, &split);
  EXPECT_DOUBLE_EQ(split, 20.0);  // the window's halves stand for the run before and after 20 s
  EXPECT_DOUBLE_EQ(pilot.failures[0].time, 4.0);
  EXPECT_DOUBLE_EQ(pilot.failures[1].time, 4.0 + 20.0 / 40.0 * 4.0);
  EXPECT_DOUBLE_EQ(pilot.failures[2].time, 2.0);
  EXPECT_NE(note.find("20 s -> 4 s"), std::string::npos) << note;
  EXPECT_TRUE(std::isinf(pilot.failures[0].tension));
  // A sea's start-up ramp (two peak periods, 20 s here) ends at the window's middle.
  const auto sea = io::readFarm(testfarms::sourcePath("farm/oc4_semi_jonswap.yaml"), {"solver={accuracy: 1.0e-3, duration: 60}"});
  ASSERT_DOUBLE_EQ(sea.environment.waves.rampDuration(), 20.0);
  const auto calm = solve::pilotFarm(sea, &note);
  EXPECT_DOUBLE_EQ(calm.environment.waves.rampDuration(), 4.0);
  EXPECT_NE(note.find("ramp of 20 s shortened to 4 s"), std::string::npos) << note;
}

TEST(Accuracy, AShockAtTheStartIsMeasuredOnEveryRecord) {
  // The stiff pennant with its clump (tests/bench/scenes/pennant_clump.yaml): the platform's
  // surge starts at full speed, a shock whose error lives in a few records of the first
  // seconds. heun at its stable step for a 20 s run: the pilot's prediction against the run's
  // actual error over its records, against rk4 at a tenth of the step. Sampling every other
  // record the pilot predicted 0.3x of it; the claim is within 2x (measured 0.9x).
  const std::string farm = testfarms::sourcePath("tests/bench/scenes/pennant_clump.yaml");
  const system::FarmSpec spec =
      io::readFarm(farm, {"solver={scheme: heun, accuracy: 1.0e-2, duration: 20}", "output.interval=0.1"});
  VecX x;
  const solve::AccuracyChoice c = pilotOf(spec, &x);
  EXPECT_DOUBLE_EQ(c.sample_interval, 0.1);
  auto run = [&](const std::string& scheme, double dt) {
    system::System s(spec);
    VecX y = x;
    Tensions t;
    auto integ = solve::makeIntegrator(scheme);
    solve::runDynamics(s, y, *integ, dt, spec.solver.duration, std::lround(0.1 / dt), t);
    return t;
  };
  const double actual = relativeError(run(c.scheme, c.dt), run("rk4", 0.1 / std::ceil(0.1 / (c.dt / 10.0))));
  EXPECT_GT(c.predicted_error / actual, 0.5) << c.report() << "\nactual " << actual;
  EXPECT_LT(c.predicted_error / actual, 2.0) << c.report() << "\nactual " << actual;
}

namespace {

/// The OC4 mooring surging, one fairlead letting go of its chain at 20 s of a 30 s run (or
/// `duration`), from
/// its equilibrium, with the pilot's choice for `target`.
struct SurgingFailure {
  system::FarmSpec spec;
  VecX x;
  solve::AccuracyChoice choice;
  explicit SurgingFailure(double target, double duration = 30.0) {
    spec = io::readFarm(testfarms::sourcePath("farm/oc4_semi.yaml"),
                        {kSurge, "solver={accuracy: " + std::to_string(target) + ", duration: " + std::to_string(duration) + "}",
                         "output.interval=0.05",
                         "failures=[{point: T1.F1, lines: [T1.L1], time: 20}]"});
    choice = pilotOf(spec, &x);
  }
  /// The run at (scheme, dt), with `check` looking at it when given.
  Tensions run(const std::string& scheme, double dt, solve::AccuracyCheck* check = nullptr) const {
    system::System s(spec);
    VecX y = x;
    Tensions t;
    solve::GuardOptions guard;
    guard.hook = check;
    auto integ = solve::makeIntegrator(scheme);
    solve::runDynamics(s, y, *integ, dt, spec.solver.duration, std::lround(spec.output.interval / dt), t, 0.0, guard);
    return t;
  }
};

/// relativeError over the records in [t0, t1] and for line `l` alone.
double spanError(const Tensions& a, const Tensions& ref, double t0, double t1, double interval, int l) {
  double d = 0.0, r = 0.0;
  for (std::size_t j = 0; j < ref.rows.size(); ++j) {
    const double t = j * interval;
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    for (int e = 0; e < 2; ++e) {
      const double v = a.rows[j][2 * l + e], w = ref.rows[j][2 * l + e];
      d += (v - w) * (v - w);
      r += w * w;
    }
  }
  return std::sqrt(d / r);
}

}  // namespace

TEST(Accuracy, TheInRunCheckLeavesTheRunAsItIsAndMeasuresTheSpanAfterAFailure) {
  // The check (solve::AccuracyCheck) runs spans again at half the step on the run's own system:
  // the run's records must be the same to the bit with and without it. After the failure its
  // estimate for the span is set against that span's actual error (rk4 at a tenth of the step):
  // the two runs of a check share the span's start, so the error is the one made in the span;
  // right after a failure that is nearly all of it (the error before is far smaller), and the
  // claim is the pilot's, within 2x (measured 1.00 here: 2.28e-3 for the released chain's
  // recoil, above the 1e-3 the run meets over its whole length, so the check warns; 1.00 on
  // the floating row's snap too).
  SurgingFailure s(1e-3);
  const std::string scheme = s.choice.scheme;
  const double dt = s.choice.dt;
  solve::AccuracyCheck check(s.choice, s.spec.solver.duration, s.spec.output.interval, 0.5);
  std::vector<solve::AccuracyCheckResult> warned;
  check.warn = [&](const solve::AccuracyCheckResult& r) { warned.push_back(r); };
  const Tensions checked = s.run(scheme, dt, &check);
  const Tensions plain = s.run(scheme, dt);
  ASSERT_EQ(checked.rows.size(), plain.rows.size());
  for (std::size_t j = 0; j < plain.rows.size(); ++j) ASSERT_EQ(checked.rows[j], plain.rows[j]) << "record " << j;
  // A check starts at the failure, periodic ones from the window's middle (4 s).
  const auto& results = check.results();
  ASSERT_FALSE(results.empty()) << check.table();
  EXPECT_DOUBLE_EQ(results.front().t0, 4.0) << check.table();
  const solve::AccuracyCheckResult* after = nullptr;
  for (const auto& r : results)
    if (r.after_failure) after = &r;
  ASSERT_NE(after, nullptr) << check.table();
  EXPECT_NEAR(after->t0, 20.0, 1e-9) << check.table();
  EXPECT_NEAR(after->t1 - after->t0, 2.0, 1e-9);  // a quarter of the 8 s window
  EXPECT_FALSE(after->failed);
  const Tensions ref = s.run("rk4", 0.05 / std::ceil(0.05 / (dt / 10.0)));
  int line = -1;
  {
    system::System names(s.spec);
    for (int r = 0; r < names.reportedLines(); ++r)
      if (names.reportedName(r) == after->line) line = r;
  }
  ASSERT_GE(line, 0) << after->line;
  const double actual = spanError(plain, ref, after->t0, after->t1, 0.05, line);
  EXPECT_GT(after->error / actual, 0.5) << check.table() << "\nactual " << actual;
  EXPECT_LT(after->error / actual, 2.0) << check.table() << "\nactual " << actual;
  // Warned exactly for the spans above the target; within its budget.
  std::size_t above = 0;
  for (const auto& r : results) above += !r.failed && r.error > 1e-3;
  EXPECT_EQ(warned.size(), above);
  EXPECT_LE(check.evaluations(), 0.5 * s.choice.run_evaluations * (1.0 + 1e-9));
}

TEST(Accuracy, AFailuresSnapCountsOnceAndTheMotionAfterItForTheRestOfTheRun) {
  // OC4 surging, a chain let go of at 20 s of 60: the pilot moves the failure into its window;
  // the snap's error is a burst (2.3e-3 over the 2 s after it, 1e-8 after 40 s), so the
  // window's quarter after the failure counts once and the quarter after that for the rest of
  // the run. Counting the whole half after the failure for the 40 s after it predicted 3.1x the
  // run's error; now 1.16x (the claim: within 2x).
  SurgingFailure s(1e-3, 60.0);
  const Tensions run = s.run(s.choice.scheme, s.choice.dt);
  const Tensions ref = s.run("rk4", 0.05 / std::ceil(0.05 / (s.choice.dt / 10.0)));
  const double actual = relativeError(run, ref);
  EXPECT_GT(s.choice.predicted_error / actual, 0.5) << s.choice.report() << "\nactual " << actual;
  EXPECT_LT(s.choice.predicted_error / actual, 2.0) << s.choice.report() << "\nactual " << actual;
}

TEST(Accuracy, TheInRunChecksStayWithinTheirShare) {
  // A check of 2 s at half the step costs as much as 4 s of the run. With the default share
  // (a tenth) a 60 s run has room for one: the one after the failure, which goes first (the
  // periodic ones get half the share, too little here); a 30 s run has room for none, nor a
  // share of 0.
  SurgingFailure s(1e-3, 60.0);
  solve::AccuracyCheck check(s.choice, s.spec.solver.duration, s.spec.output.interval, 0.1);
  s.run(s.choice.scheme, s.choice.dt, &check);
  EXPECT_LE(check.evaluations(), 0.1 * s.choice.run_evaluations * (1.0 + 1e-9));
  ASSERT_EQ(check.results().size(), 1u) << check.table();
  EXPECT_TRUE(check.results()[0].after_failure) << check.table();
  solve::AccuracyCheck none(s.choice, s.spec.solver.duration, s.spec.output.interval, 0.0);
  s.run(s.choice.scheme, s.choice.dt, &none);
  EXPECT_TRUE(none.results().empty()) << none.table();
  SurgingFailure shorter(1e-3);
  solve::AccuracyCheck few(shorter.choice, shorter.spec.solver.duration, shorter.spec.output.interval, 0.1);
  shorter.run(shorter.choice.scheme, shorter.choice.dt, &few);
  EXPECT_TRUE(few.results().empty()) << few.table();
}

TEST(Accuracy, AFirstOrderSchemeWhereFreeBodiesMoveIsMeasuredWithThreeRunsAndItsDriftGrown) {
  // farm/buoy_assembly.yaml: a free body on six tethers. Forward Euler's O(h) error in the mean
  // loads builds up through a free body's slow motion beyond any window (on four floating
  // platforms in a JONSWAP sea: 60 s spans of a 300 s run 1.3e-3 to 3.6e-3 at 2.5 ms, the two-run
  // estimate 2.2e-4), so its trials take a third run at a quarter of the step, and the part of
  // its error of the scheme's order is grown through the run (solve/Accuracy.hpp); the report
  // says so. Named by the farm, euler is tried; otherwise it is a candidate like any scheme (here
  // heun meets the target first), and wherever it is tried it takes the three runs.
  const std::string farm = testfarms::sourcePath("farm/buoy_assembly.yaml");
  for (const std::string solver : {"{accuracy: 1.0e-2, duration: 20}", "{scheme: euler, accuracy: 1.0e-2, duration: 20}"}) {
    const system::FarmSpec spec = io::readFarm(farm, {"solver=" + solver});
    ASSERT_FALSE(spec.bodies.empty());
    solve::AccuracyChoice c;
    try {
      c = pilotOf(spec);
    } catch (const InputError& e) {
      ADD_FAILURE() << solver << ": " << e.what();
      continue;
    }
    int euler = 0;
    for (const auto& t : c.trials) {
      if (t.scheme != "euler") continue;
      ++euler;
      EXPECT_TRUE(t.three) << c.report();
      if (!t.unstable && t.error > 0.0) {
        EXPECT_GT(t.drift, 0.0) << c.report();
        EXPECT_LE(t.drift, t.error * (1.0 + 1e-12)) << c.report();
      }
    }
    if (spec.solver.scheme_given) EXPECT_GT(euler, 0) << c.report();
    if (euler > 0) EXPECT_NE(c.report().find("grown through the run"), std::string::npos) << c.report();
  }
}
