// Batch jobs: expansion of a load-case matrix and of Monte Carlo samples into cases, each a
// farm with overrides, drawn from streams that depend on the case alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestFarms.hpp"
#include "app/Batch.hpp"
#include "app/FarmRun.hpp"
#include "batch/CaseSummary.hpp"
#include "batch/Job.hpp"
#include "batch/Statistics.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"

using namespace moorfarm;

TEST(BatchJob, MatrixExpandsToEveryCombinationInOrderAndEachCaseReads) {
  const auto job = batch::readJob(testfarms::sourcePath("jobs/sea_states.yaml"));
  ASSERT_EQ(job.cases.size(), 32u);  // 4 sea states x 4 seeds x 2 failure scenarios
  EXPECT_EQ(job.cases[0].label,
            "environment.waves.hs=2.0 environment.waves.tp=7.0 environment.waves.seed=1 failures.0.time=5.0");
  EXPECT_EQ(job.cases[31].label,
            "environment.waves.hs=8.0 environment.waves.tp=13.0 environment.waves.seed=4 failures.0.time=1.0e9");
  ASSERT_EQ(job.cases[13].varied.size(), 4u);  // hs and tp together, the seed, the failure time
  EXPECT_EQ(job.cases[13].varied[1], std::make_pair(std::string("environment.waves.tp"), std::string("9.0")));
  for (int c : {0, 13, 31}) {
    const auto spec = io::readFarm(job.farm, job.cases[c].overrides);
    double m0 = 0.0;
    for (int i = 0; i < spec.environment.waves.components(); ++i)
      m0 += 0.5 * std::pow(spec.environment.waves.amplitude(i), 2);
    EXPECT_NEAR(4.0 * std::sqrt(m0), 2.0 * (1 + c / 8), 1e-9) << "case " << c;  // hs 2, 4, 6, 8 by eights
    EXPECT_EQ(spec.failures[0].time, c % 2 == 0 ? 5.0 : 1.0e9);
    EXPECT_EQ(spec.failures[2].tension, 1.5e6);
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

TEST(BatchJob, DigestCoversTheFilesTheFarmIsReadFrom) {
  // --resume refuses a batch file whose digest differs from the job's: a change to a file the
  // farm includes, or to a table it reads, must change the digest as one to the farm does.
  const std::string types = testfarms::writeTmp("digest_types.yaml", "line_types:\n  wire: {diameter: 0.05, mass_per_length: 2.0, EA: 1.0e6}\n");
  const std::string table = testfarms::writeTmp("digest_motion.txt", "0 0 0 0 0 0 0\n10 1 0 0 0 0 0\n");
  auto name = [](const std::string& path) { return std::filesystem::path(path).filename().string(); };
  std::string farm = R"(include: [TYPES]
environment: {depth: 100}
bodies:
  V: {position: [0, 0, 0], motion: {type: table, file: TABLE}}
points:
  A: {type: fixed, position: [0, 0, -100]}
  F: {type: body, body: V, position: [20, 0, -10]}
lines:
  L: {type: wire, length: 100, segments: 10, end_a: A, end_b: F}
)";
  farm.replace(farm.find("TYPES"), 5, name(types));
  farm.replace(farm.find("TABLE"), 5, name(table));
  const std::string farm_path = testfarms::writeTmp("digest_farm.yaml", farm);
  const std::string job = testfarms::writeTmp("digest_job.yaml", "farm: " + name(farm_path) + "\n");
  const auto spec = io::readFarm(farm_path);
  EXPECT_EQ(spec.inputs.size(), 3u);  // the farm, its include, its motion table
  const std::string base = batch::readJob(job).digest;
  EXPECT_EQ(batch::readJob(job).digest, base);  // the same files, the same digest
  testfarms::writeTmp("digest_types.yaml", "line_types:\n  wire: {diameter: 0.05, mass_per_length: 2.0, EA: 2.0e6}\n");
  EXPECT_NE(batch::readJob(job).digest, base) << "changed include";
  testfarms::writeTmp("digest_types.yaml", "line_types:\n  wire: {diameter: 0.05, mass_per_length: 2.0, EA: 1.0e6}\n");
  EXPECT_EQ(batch::readJob(job).digest, base);
  testfarms::writeTmp("digest_motion.txt", "0 0 0 0 0 0 0\n10 2 0 0 0 0 0\n");
  EXPECT_NE(batch::readJob(job).digest, base) << "changed table";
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

TEST(BatchJobError, KeysVariedTogetherNeedOneValuePerKey) {
  const std::string text = "farm: " + testfarms::sourcePath("farm/array_2x2_cascade.yaml") +
                           "\nmatrix:\n  environment.waves.hs, environment.waves.tp: [[2, 7], [4]]\n";
  try {
    batch::readJob(testfarms::writeTmp("bad_zip_job.yaml", text));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_zip_job.yaml:3:"), std::string::npos) << m;
    EXPECT_NE(m.find("varies 2 keys together: each value must be a list of 2 values"), std::string::npos) << m;
  }
}

// Statistics on a hand-made batch of four cases (one failed) and two lines.
TEST(BatchStatistics, ExceedanceFailureCountsAndCascadesFromTheFinishedCases) {
  const std::vector<int> status = {1, 1, 2, 1};
  // [case][line][end]: line maxima are max over the ends.
  const std::vector<double> tmax = {3, 5, 1, 2,   // case 0: line 0 max 5, line 1 max 2
                                    9, 4, 7, 8,   // case 1: 9, 8
                                    0, 0, 0, 0,   // case 2 failed: ignored
                                    1, 2, 6, 3};  // case 3: 2, 6
  const std::vector<int> failed = {0, 0, 1, 1, 1, 1, 1, 0};
  const auto s = batch::computeStatistics(status, 2, tmax, failed);
  EXPECT_EQ(s.done, 3);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.exceedance, (std::vector<double>{0.75, 0.5, 0.25}));  // 1 - i/4
  EXPECT_EQ(s.line_tension_sorted, (std::vector<double>{2, 5, 9, 2, 6, 8}));
  EXPECT_EQ(s.farm_tension_sorted, (std::vector<double>{5, 6, 9}));
  // Failed lines: case 0 none, case 1 both, case 3 one (case 2 is not counted).
  EXPECT_EQ(s.failures_probability, (std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  EXPECT_EQ(s.cascade_probability, (std::vector<double>{0.5, 0.5}));  // of the two cases with failures
  EXPECT_EQ(s.line_failure_probability, (std::vector<double>{2.0 / 3, 1.0 / 3}));
}

TEST(BatchRanks, OneRankPerCaseUnlessCasesAreFewerThanRanks) {
  EXPECT_EQ(app::chooseRanksPerCase(2, 32, 4), 1);
  EXPECT_EQ(app::chooseRanksPerCase(8, 2, 4), 4);   // two cases share eight ranks
  EXPECT_EQ(app::chooseRanksPerCase(8, 2, 3), 3);   // no more than the farm's clusters
  EXPECT_EQ(app::chooseRanksPerCase(8, 3, 64), 2);  // 3 groups of 2 (and the rest a group)
  EXPECT_EQ(app::chooseRanksPerCase(4, 0, 4), 1);   // nothing left to run
}

// The per-case summary's running (one-pass) statistics against a two-pass computation over the
// tension series the same summary kept: the largest, mean and standard deviation of every end
// tension over the records.
TEST(BatchSummary, TensionStatisticsMatchTheRecordedSeries) {
  const std::string farm = testfarms::sourcePath("farm/array_2x2_cascade.yaml");
  const std::vector<std::string> ov = {"solver.duration=4", "output.interval=0.1", "statics.tolerance=1e-3"};
  const auto spec = io::readFarm(farm, ov);
  app::FarmRun run(spec, MPI_COMM_SELF, false);
  system::System& sys = run.system();
  batch::CaseSummary summary(sys, batch::SeriesChoice{true, true, true});
  VecX x = sys.initialState();
  run.statics(x, nullptr);
  run.dynamics(x, summary);
  summary.gather(MPI_COMM_SELF);
  ASSERT_EQ(summary.records, 41);
  ASSERT_EQ(summary.series_tension.size(), 41u * 2 * summary.lines);
  for (int i = 0; i < 2 * summary.lines; ++i) {
    double mx = 0, mean = 0, var = 0;
    for (long r = 0; r < summary.records; ++r) {
      const double v = summary.series_tension[r * 2 * summary.lines + i];
      mx = std::max(mx, v);
      mean += v / summary.records;
    }
    for (long r = 0; r < summary.records; ++r)
      var += std::pow(summary.series_tension[r * 2 * summary.lines + i] - mean, 2) / summary.records;
    EXPECT_EQ(summary.tension_max[i], mx);
    // Welford against two passes: both accurate to a few ulp of the mean (~1e6 N).
    EXPECT_NEAR(summary.tension_mean[i], mean, 1e-9 * mean);
    EXPECT_NEAR(summary.tension_std[i], std::sqrt(var), 1e-6 * std::sqrt(var) + 1e-6);
  }
  // T1 loses both anchor chains at 5 s: after the run ends at 4 s, no events yet; the seabed
  // clearance of a chain lying on the bottom is its contact penetration (a few mm, negative).
  EXPECT_TRUE(summary.events.empty());
  EXPECT_LT(summary.seabed_clearance[0], 0.0);
  EXPECT_GT(summary.seabed_clearance[0], -0.05);
  EXPECT_GT(summary.surface_clearance[0], 10.0);  // fairleads are 14 m down
}
