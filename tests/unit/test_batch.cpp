// Batch jobs: expansion of a load-case matrix and of Monte Carlo samples into cases, each a
// farm with overrides, drawn from streams that depend on the case alone.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFarms.hpp"
#include "batch/Job.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"

using namespace moorfarm;

TEST(BatchJob, MatrixExpandsToEveryCombinationInOrderAndEachCaseReads) {
  const auto job = batch::readJob(testfarms::sourcePath("jobs/sea_states.yaml"));
  ASSERT_EQ(job.cases.size(), 32u);  // 4 sea states x 4 seeds x 2 failure scenarios
  EXPECT_EQ(job.cases[0].label, "environment.waves.hs=2.0 environment.waves.seed=1 failures.0.time=5.0");
  EXPECT_EQ(job.cases[31].label, "environment.waves.hs=8.0 environment.waves.seed=4 failures.0.time=1.0e9");
  for (int c : {0, 13, 31}) {
    const auto spec = io::readFarm(job.farm, job.cases[c].overrides);
    double m0 = 0.0;
    for (int i = 0; i < spec.environment.waves.components(); ++i)
      m0 += 0.5 * std::pow(spec.environment.waves.amplitude(i), 2);
    EXPECT_NEAR(4.0 * std::sqrt(m0), 2.0 * (1 + c / 8), 1e-9) << "case " << c;  // hs 2, 4, 6, 8 by eights
    EXPECT_EQ(spec.failures[0].time, c % 2 == 0 ? 5.0 : 1.0e9);
    EXPECT_EQ(spec.solver.duration, 60.0);
  }
}

TEST(BatchJob, MonteCarloDrawsDependOnTheCaseAloneAndStayInTheirRanges) {
  const char* job = R"(farm: FARM
monte_carlo:
  samples: SAMPLES
  seed: 7
  vary:
    environment.waves.tp: {uniform: [8.0, 12.0]}
    environment.waves.heading: {normal: [0.0, 15.0]}
    environment.waves.seed: {integer: [1, 6]}
    solver.scheme: {choice: [rk2, rk4]}
)";
  auto write = [&](int samples) {
    std::string t = job;
    t.replace(t.find("FARM"), 4, testfarms::sourcePath("farm/array_2x2_cascade.yaml"));
    t.replace(t.find("SAMPLES"), 7, std::to_string(samples));
    return batch::readJob(testfarms::writeTmp("mc_" + std::to_string(samples) + ".yaml", t));
  };
  const auto small = write(20), large = write(400);
  for (int c = 0; c < 20; ++c) EXPECT_EQ(small.cases[c].overrides, large.cases[c].overrides) << c;
  double mean_heading = 0.0;
  int rk4 = 0;
  for (const auto& c : large.cases) {
    const double tp = std::stod(c.overrides[0].substr(c.overrides[0].find('=') + 1));
    const double heading = std::stod(c.overrides[1].substr(c.overrides[1].find('=') + 1));
    const double seed = std::stod(c.overrides[2].substr(c.overrides[2].find('=') + 1));
    EXPECT_GE(tp, 8.0);
    EXPECT_LT(tp, 12.0);
    EXPECT_GE(seed, 1.0);
    EXPECT_LE(seed, 6.0);
    EXPECT_EQ(seed, std::floor(seed));
    mean_heading += heading / large.cases.size();
    rk4 += c.overrides[3] == "solver.scheme=rk4";
  }
  // 400 normal draws with sigma 15: the mean is within 4 sigma / sqrt(400) = 3 deg of 0; the
  // choice splits near half (binomial sd 10).
  EXPECT_LT(std::abs(mean_heading), 3.0);
  EXPECT_NEAR(rk4, 200, 40);
}

TEST(BatchJobError, UnknownDistributionNamesFileLineAndKey) {
  const std::string text = "farm: " + testfarms::sourcePath("farm/array_2x2_cascade.yaml") +
                           "\nmonte_carlo:\n  samples: 3\n  vary:\n    solver.dt: {lognormal: [1, 2]}\n";
  try {
    batch::readJob(testfarms::writeTmp("bad_job.yaml", text));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_job.yaml:5:16: "), std::string::npos) << m;  // the distribution map
    EXPECT_NE(m.find("monte_carlo.vary.solver.dt: unknown distribution 'lognormal'; allowed: uniform, normal, integer, choice"),
              std::string::npos) << m;
  }
}
