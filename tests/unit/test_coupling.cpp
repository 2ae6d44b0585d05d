// The coupling interface: a coupled code's platform poses drive the lines exactly as the same
// motion prescribed in the farm file would.
#include <gtest/gtest.h>

#include <cstdio>

#include <array>
#include <cmath>

#include "TestFarms.hpp"
#include "app/Coupling.hpp"
#include "core/Error.hpp"
#include <moorfarm/moorfarm.hpp>
#include <moorfarm/moorfarm_c.h>
#include "io/FarmReader.hpp"
#include "solve/Simulation.hpp"

using namespace moorfarm;

namespace {
// A steady drift: the pose is linear in time, so the coupled code's piecewise-linear poses and a
// prescribed table are the same motion at every instant, knots included (a motion whose slope
// changes at the knots would be evaluated on either side of them by the two runs).
double surgeAt(double t) { return 0.08 * t; }

struct LoadLog : solve::Observer {
  std::vector<core::Vec6> loads;
  void record(double t, const system::System& sys) override { loads.push_back(sys.platformMooringLoad(0, t)); }
};
}  // namespace

TEST(Coupling, DrivesTheLinesAsTheSamePrescribedMotionWould) {
  const std::string farm = testfarms::sourcePath("farm/oc4_semi.yaml");
  const double dt = 0.1;
  const int steps = 100;
  app::Coupling c(farm);
  ASSERT_EQ(c.platforms(), 1);
  double pose[6] = {0, 0, 0, 0, 0, 0}, f[6];
  c.init(pose);
  std::vector<core::Vec6> coupled;
  for (int i = 1; i <= steps; ++i) {
    pose[0] = surgeAt(i * dt);
    c.step(pose, dt);
    c.loads(f);
    coupled.push_back(Eigen::Map<core::Vec6>(f));
  }
  // The same motion as a table: piecewise linear between the coupling times.
  auto spec = io::readFarm(farm);
  auto& m = spec.platforms[0].motion;
  m.kind = model::Motion::Kind::Table;
  for (int i = 0; i <= steps + 1; ++i) {  // one row past the end: the table holds after its last
    m.times.push_back(i * dt);
    m.values.push_back({i == 0 ? 0.0 : surgeAt(i * dt), 0, 0, 0, 0, 0});
  }
  system::System sys(spec);
  VecX x = sys.initialState();
  ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  auto integ = solve::makeIntegrator(spec.solver.scheme);
  LoadLog log;
  solve::runDynamics(sys, x, *integ, spec.solver.dt, steps * dt, std::lround(dt / spec.solver.dt), log);
  ASSERT_EQ(log.loads.size(), coupled.size() + 1);
  for (int i = 0; i < steps; ++i)
    EXPECT_LT((coupled[i] - log.loads[i + 1]).norm(), 1e-8 * log.loads[i + 1].norm()) << "step " << i;
  EXPECT_GT(std::abs(coupled[steps - 1][0] - coupled[0][0]), 3e4);  // the drift did load it
}

TEST(Coupling, APoseTurnsTheBodyByRollPitchYawAboutXYZ) {
  // The conventions MoorDyn's rotations test checks (its rotations/nwu.txt, a deck of our own
  // here): x the bow, y the port side, z up; +roll puts the starboard side down, +pitch the bow
  // down, +yaw the bow to port. A coupled body with nothing but points one metre out along its
  // axes, no gravity: each pose the coupler gives places the points by R = Rz(yaw) Ry(pitch)
  // Rx(roll), moorfarm's order (MoorDyn's is Rx Ry Rz: the same for one angle at a time).
  const char* deck = R"(points on a coupled body
---------------------- BODIES ----------------------
ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca
(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1 coupled 0 0 0 0 0 0 0 0 0 0 0 0
---------------------- POINTS ----------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Body1 1 0 0 0 0 0 0
2 Body1 0 1 0 0 0 0 0
3 Body1 0 0 1 0 0 0 0
---------------------- OPTIONS ----------------------
0.0 g
1.0 dtM
100 WtrDpth
0.0 TmaxIC
euler tScheme
------------------------- need this line --------------
)";
  app::Coupling c(testfarms::writeTmp("nwu.dat", deck));
  ASSERT_EQ(c.platforms(), 1);
  const double a = 5.0 * kPi / 180.0;
  double pose[6] = {0, 0, 0, 0, 0, 0};
  c.init(pose);
  auto turnedTo = [&](double roll, double pitch, double yaw) {
    const double next[6] = {0, 0, 0, roll, pitch, yaw};
    c.step(next, 1.0);
    const Mat3 R = rotationRPY(roll, pitch, yaw);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((c.system().pointPosition(k) - R.col(k)).norm(), 0.0, 1e-12)
          << "point " << k + 1 << " at roll " << roll << ", pitch " << pitch << ", yaw " << yaw;
    return std::array<Vec3, 3>{c.system().pointPosition(0), c.system().pointPosition(1), c.system().pointPosition(2)};
  };
  for (int k = 0; k < 3; ++k) EXPECT_NEAR((c.system().pointPosition(k) - Vec3::Unit(k)).norm(), 0.0, 1e-15);
  EXPECT_GT(turnedTo(a, 0, 0)[1].z(), 0.0);  // roll: the port side up, the starboard side down
  EXPECT_NEAR(turnedTo(a, 0, 0)[1].z(), std::sin(a), 1e-12);
  turnedTo(0, 0, 0);
  EXPECT_LT(turnedTo(0, a, 0)[0].z(), 0.0);  // pitch: the bow down
  turnedTo(0, 0, 0);
  EXPECT_GT(turnedTo(0, 0, a)[0].y(), 0.0);  // yaw: the bow to port
  turnedTo(0, 0, 0);
  // All three at once, and twice as far: yaw, pitch and roll about the fixed z, y and x.
  const auto once = turnedTo(a, a, a);
  turnedTo(2 * a, 2 * a, 2 * a);
  // MoorDyn's order puts the bow 11.2 mm elsewhere at 5 deg each (second order in the angles):
  // a host that gives MoorDyn's angles for several at once must convert them.
  const Mat3 moordyn = (Eigen::AngleAxisd(a, Vec3::UnitX()) * Eigen::AngleAxisd(a, Vec3::UnitY()) *
                        Eigen::AngleAxisd(a, Vec3::UnitZ())).toRotationMatrix();
  EXPECT_GT((once[0] - moordyn.col(0)).norm(), 0.01);
}

TEST(Coupling, CInterfaceReportsErrors) {
  EXPECT_EQ(moorfarm_create("/nonexistent/farm.yaml"), nullptr);
  EXPECT_NE(std::string(moorfarm_last_error()).find("cannot open"), std::string::npos) << moorfarm_last_error();
  moorfarm_coupling* c = moorfarm_create(testfarms::sourcePath("farm/oc4_semi.yaml").c_str());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(moorfarm_platform_count(c), 1);
  EXPECT_STREQ(moorfarm_platform_name(c, 0), "T1");
  double pose[6] = {0}, loads[6];
  EXPECT_EQ(moorfarm_init(c, pose), 0);
  EXPECT_NE(moorfarm_step(c, pose, 0.0031), 0);  // not a whole number of 2 ms steps
  EXPECT_NE(std::string(moorfarm_last_error()).find("not a whole number"), std::string::npos);
  EXPECT_EQ(moorfarm_step(c, pose, 0.1), 0);
  EXPECT_EQ(moorfarm_loads(c, loads), 0);
  EXPECT_NEAR(-loads[2], 3 * 631e3, 0.01 * 3 * 631e3);  // the vertical mooring load at rest
  EXPECT_NEAR(moorfarm_time(c), 0.1, 1e-12);
  moorfarm_destroy(c);
}

TEST(Coupling, CppWrapperThrowsWhatTheCInterfaceSays) {
  try {
    moorfarm::Farm missing("/nonexistent/farm.yaml");
    ADD_FAILURE() << "no exception for a missing farm file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
  moorfarm::Farm farm(testfarms::sourcePath("farm/oc4_semi.yaml"));
  EXPECT_EQ(farm.platforms(), 1);
  EXPECT_EQ(farm.name(0), "T1");
  EXPECT_THROW(farm.init(std::vector<double>(5, 0.0)), std::invalid_argument);  // 6 per platform
  farm.init(std::vector<double>(6, 0.0));
  EXPECT_THROW(farm.step(std::vector<double>(6, 0.0), 0.0031), std::runtime_error);  // not whole steps
  farm.step(std::vector<double>(6, 0.0), 0.1);
  EXPECT_NEAR(-farm.loads()[2], 3 * 631e3, 0.01 * 3 * 631e3);  // as the C interface gives it
  EXPECT_NEAR(farm.time(), 0.1, 1e-12);
  // The number and the text tell the same version: "MAJOR.MINOR.PATCH (commit ...)".
  int major = -1, minor = -1, patch = -1;
  ASSERT_EQ(std::sscanf(moorfarm::Farm::version().c_str(), "%d.%d.%d (commit ", &major, &minor, &patch), 3)
      << moorfarm::Farm::version();
  EXPECT_EQ(moorfarm_version(), major * 10000 + minor * 100 + patch);
}

namespace {

/// The surge of the coupling tests: 4 m over 60 s, as pose i of steps of 0.1 s.
std::vector<double> surge(int i) {
  std::vector<double> p(6, 0.0);
  p[0] = 4.0 * std::sin(2.0 * kPi * i * 0.1 / 60.0);
  return p;
}

}  // namespace

TEST(Coupling, ARestoredStateStepsOnAsIfItHadNeverBeenLeft) {
  // A predictor-corrector host: save at t = 1 s, step 0.5 s ahead with a predicted motion
  // (another surge), restore, and step again with the real one. Its loads must be those of a
  // run that stepped the real motion straight through, to the bit: the state, time, poses and
  // the multistep scheme's history (ab3) and the wave caches of every site (a JONSWAP sea;
  // without them the restored run differed in the 6th digit) all come back. The loads right after restore() are the saved time's.
  const std::vector<std::string> over = {"solver.scheme=ab3", "solver.dt=0.002",
                                         "environment.waves={type: jonswap, hs: 4, tp: 9, components: 40, seed: 2}"};
  const std::string farm = testfarms::sourcePath("farm/oc4_semi.yaml");
  app::Coupling straight(farm, over), host(farm, over);
  std::vector<double> zero(6, 0.0), loads(6), expected(6), at_save(6), after_restore(6);
  straight.init(zero.data());
  host.init(zero.data());
  for (int i = 1; i <= 10; ++i) {
    straight.step(surge(i).data(), 0.1);
    host.step(surge(i).data(), 0.1);
  }
  host.save();
  host.loads(at_save.data());
  for (int i = 11; i <= 15; ++i) {
    std::vector<double> predicted = surge(i);
    predicted[0] += 0.3;  // the predictor's guess is off
    host.step(predicted.data(), 0.1);
  }
  host.restore();
  EXPECT_DOUBLE_EQ(host.time(), 1.0);
  host.loads(after_restore.data());
  for (int j = 0; j < 6; ++j) EXPECT_EQ(after_restore[j], at_save[j]) << j;
  for (int i = 11; i <= 20; ++i) {
    straight.step(surge(i).data(), 0.1);
    host.step(surge(i).data(), 0.1);
    straight.loads(expected.data());
    host.loads(loads.data());
    for (int j = 0; j < 6; ++j) ASSERT_EQ(loads[j], expected[j]) << "step " << i << ", load " << j;
  }
  host.restore();  // the saved state stays for another restore
  EXPECT_DOUBLE_EQ(host.time(), 1.0);
}

TEST(Coupling, ARestoreCannotUndoAFailure) {
  app::Coupling c(testfarms::sourcePath("farm/oc4_semi.yaml"), {"failures=[{point: T1.F1, lines: [T1.L1], time: 1.5}]"});
  std::vector<double> zero(6, 0.0);
  EXPECT_THROW(c.restore(), InputError);  // nothing saved yet
  c.init(zero.data());
  c.step(zero.data(), 1.0);
  c.save();
  c.step(zero.data(), 1.0);  // T1.L1 lets go at 1.5 s
  try {
    c.restore();
    ADD_FAILURE() << "restored across a failure";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a line failed after the state was saved at t = 1"), std::string::npos) << e.what();
  }
}
