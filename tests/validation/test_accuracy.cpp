// solver.accuracy (solve/Accuracy.hpp): the pilot's predicted error against the error the run
// it chooses actually has, measured against a converged reference; the reader's keys; a target
// no scheme reaches. The study over seven scenes and three targets is
// tests/bench/accuracy_study.py (README, "Speed or accuracy by a number").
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
