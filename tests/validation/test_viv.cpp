// Vortex-induced vibration across the flow (line_types.NAME.viv, the synchronisation model):
// the lift and the shedding phase's rate at a node against their formulas, and a riser in a
// current locking onto its cross-flow mode (the published case MoorDyn's tests check).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "TestFarms.hpp"
#include "core/Types.hpp"
#include "io/FarmReader.hpp"
#include "model/Line.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

// One internal node midway on a straight, horizontal line along x, in a current across it.
std::string twoSegments(const std::string& viv) {
  return R"(
environment: {depth: 100.0, water_density: 1025.0, current: [{z: 0, velocity: [0, 0.5, 0]}, {z: -100, velocity: [0, 0.5, 0]}]}
line_types: {rope: {diameter: 0.1, mass_per_length: 10.0, EA: 1.0e7, BA: -0.5, Cd: 1.2, Ca: 1.0)" +
         viv + R"(}}
points: {A: {type: fixed, position: [0, 0, -50]}, B: {type: fixed, position: [20, 0, -50]}}
lines: {L1: {type: rope, length: 19.9, segments: 2, end_a: A, end_b: B}}
statics: {enabled: false}
)";
}

}  // namespace

TEST(Viv, TheLiftAndThePhaseRateAtANodeAreTheModelsFormulas) {
  const double d = 0.1, rho = 1025.0, cl = 0.7, cf = 0.2, df = 0.1, l0 = 19.9 / 2.0;
  auto accelerationOf = [&](bool viv, double phase, VecX* rate_out) {
    const auto spec = io::readFarm(testfarms::writeTmp(
        "viv.yaml", twoSegments(viv ? ", viv: {Cl: 0.7, cF: 0.2, dF: 0.1}" : "")));
    system::System sys(spec);
    VecX x = sys.initialState();
    EXPECT_EQ(x.size(), viv ? 6 + 1 + model::Line::kVivMemory : 6);
    x.head<3>() = Vec3(10.0, 0.0, -50.0);   // on the chord: the tangent is x
    x.segment<3>(3) = Vec3(0.0, 0.0, 0.1);  // moving up across the current
    if (viv) {
      x[6] = phase;
      double* k = x.data() + 7;  // the memory: velocity, acceleration, their second moments
      const double mem[18] = {0, 0, 0.1, 0, 0, -0.3, 0, 0, 0.04, 0, 0, 0, 0, 0, 0.25, 0, 0, 0};
      std::copy(mem, mem + 18, k);
    }
    VecX dxdt(x.size());
    sys.rhs(0.0, x, dxdt);
    if (rate_out) *rate_out = dxdt;
    return Vec3(dxdt.segment<3>(3));
  };
  const double phase = 0.4;
  VecX rate;
  const Vec3 lifted = accelerationOf(true, phase, &rate), plain = accelerationOf(false, 0.0, nullptr);
  // The flow relative to the node: u - v = (0, 0.5, -0.1), all normal to the line; across it
  // c = x x u_n / |u_n| = (0, 0.1, 0.5) / |u_n|. The node's velocity along c: 0.05 / |u_n|;
  // its last acceleration (0, 0, -0.3) along c: -0.15 / |u_n|; their RMS along c from the
  // moments (zz only): 0.2 * 0.5 / |u_n| and 0.5 * 0.5 / |u_n|.
  const double un = std::sqrt(0.5 * 0.5 + 0.1 * 0.1);
  const Vec3 c = Vec3(0.0, 0.1, 0.5) / un;
  const double vy = 0.05 / un, ay = -0.15 / un, v_rms = 0.2 * 0.5 / un, a_rms = 0.5 * 0.5 / un;
  const double phi_y = std::atan2(-ay / a_rms, vy / v_rms);
  const double expected_rate = 2.0 * kPi * (cf + df * std::sin(phi_y - phase)) * un / d;
  const Vec3 expected_lift = 0.5 * rho * d * cl * l0 * un * un * std::cos(phase) * c;
  // The lift is across the line: the node's transverse mass, w l0 + rho V Ca.
  const double mass = 10.0 * l0 + rho * 0.25 * kPi * d * d * l0 * 1.0;
  // Round-off of the two evaluations' sums (accelerations ~10 m/s^2): 1e-12 relative.
  EXPECT_NEAR((lifted - plain).x(), 0.0, 1e-12);
  EXPECT_NEAR((lifted - plain).y(), expected_lift.y() / mass, 1e-12 * mass);
  EXPECT_NEAR((lifted - plain).z(), expected_lift.z() / mass, 1e-12 * mass);
  EXPECT_NEAR(rate[6], expected_rate, 1e-12 * expected_rate);
  for (int i = 7; i < 7 + model::Line::kVivMemory; ++i) EXPECT_EQ(rate[i], 0.0) << "the memory changes between steps only";
}

TEST(Viv, TheMemoryKeepsTheStepsVelocityItsChangeAndTheirRunningMoments) {
  const auto spec = io::readFarm(testfarms::writeTmp("viv.yaml", twoSegments(", viv: {Cl: 0.7, rms_window: 0.5}")));
  system::System sys(spec);
  VecX x = sys.initialState();
  EXPECT_NEAR(x[6], kPi, 1e-15) << "node 1 of 2: the phase starts at 2 pi / 2";
  x[6] = 7.0;  // beyond 2 pi
  x.segment<3>(3) = Vec3(0.0, 0.2, 0.0);
  sys.updateMemory(x, 0.1);
  const double* k = x.data() + 7;
  EXPECT_NEAR(x[6], 7.0 - 2.0 * kPi, 1e-15);
  EXPECT_EQ(k[1], 0.2);                              // the velocity
  EXPECT_NEAR(k[4], 2.0, 1e-15);                     // its change over the step, 0.2 / 0.1
  EXPECT_NEAR(k[7], 0.2 * 0.04, 1e-15);              // vy^2 weighed dt / window = 0.2
  EXPECT_NEAR(k[12 + 1], 0.2 * 4.0, 1e-14);          // ay^2
  x.segment<3>(3) = Vec3(0.0, 0.2, 0.0);
  sys.updateMemory(x, 0.1);
  EXPECT_NEAR(k[4], 0.0, 1e-15);
  EXPECT_NEAR(k[7], 0.8 * 0.2 * 0.04 + 0.2 * 0.04, 1e-15);
  EXPECT_NEAR(k[13], 0.8 * 0.2 * 4.0, 1e-14);
}

TEST(Viv, ARiserInACurrentLocksOntoItsCrossFlowMode) {
  // The catenary riser in a uniform 0.2 m/s current of Thorsen et al.'s validation (MoorDyn's
  // viv test case): 23.71 m of 24 mm cable between an anchor at -10 m and a point at -1 m, 100
  // segments, Cl 0.7. Locked in, it vibrates across the flow at 1.04 Hz, and the fairlead's
  // tension at twice that. The check MoorDyn's test makes: every period of the tension after
  // 10 s within 0.01 s of 1 / (2 x 1.04 Hz) (its largest error was 0.008 s). Here the periods
  // are read between the tension's upward crossings of its mean (MoorDyn's test reads them
  // between peaks, which a flat top's wiggle splits). Without the lift the tension holds still.
  std::string farm = R"(
environment:
  depth: 10
  water_density: 1000
  seabed: {stiffness: 1.5e5, damping: 1e4, friction: 0.5, friction_damping: 20000}
  current: [{z: 0, velocity: [0.2, 0, 0]}, {z: -10, velocity: [0.2, 0, 0]}]
line_types:
  cable: {diameter: 0.024, mass_per_length: 0.69, EA: 6.66e5, BA: -1, EI: 10.5, Cd: 1.2, Ca: 2.0, CdAx: 0.08, CaAx: 0.08VIV}
points:
  P1: {type: fixed, position: [-21.0425, 0, -10]}
  P2: {type: fixed, position: [0, 0, -1]}
lines:
  L1: {type: cable, length: 23.71, segments: 100, end_a: P1, end_b: P2}
statics: {unconverged: start_there, max_iterations: 100000}
)";
  for (const bool viv : {true, false}) {
    std::string yaml = farm;
    yaml.replace(yaml.find("VIV"), 3, viv ? ", viv: {Cl: 0.7}" : "");
    const auto spec = io::readFarm(testfarms::writeTmp("riser.yaml", yaml));
    system::System sys(spec);
    VecX x = sys.initialState();
    solve::solveStatics(sys, x, spec.statics, nullptr);
    struct Fairlead : solve::Observer {
      std::vector<double> t, tension;
      void record(double time, const system::System& s) override {
        t.push_back(time);
        tension.push_back(s.reportedTension(0, true));
      }
    } rec;
    // MoorDyn's step, 1e-4 s with rk4, recorded every 1 ms. The guard's step is 2.6x shorter,
    // for the seabed friction's damper: at 1e-4 s the anchor's tension is 2 % off the converged
    // run's, the fairlead's 0.2 % (tests/README.md); the periods are the same.
    auto rk4 = solve::makeIntegrator("rk4");
    solve::runDynamics(sys, x, *rk4, 1e-4, 15.0, 10, rec);
    double mean = 0.0, lo = 1e300, hi = -1e300;
    int count = 0;
    for (std::size_t i = 0; i < rec.t.size(); ++i)
      if (rec.t[i] > 10.0) mean += rec.tension[i], ++count, lo = std::min(lo, rec.tension[i]), hi = std::max(hi, rec.tension[i]);
    mean /= count;
    if (!viv) {
      // Drag alone: the tension after 10 s varies by under a tenth of the VIV run's swing (3 N).
      EXPECT_LT(hi - lo, 0.3) << "without the lift";
      continue;
    }
    EXPECT_GT(hi - lo, 2.0) << "the lift sets the riser vibrating";
    std::vector<double> ups;
    for (std::size_t i = 1; i < rec.t.size(); ++i)
      if (rec.t[i - 1] > 10.0 && rec.tension[i - 1] < mean && rec.tension[i] >= mean) {
        const double f = (mean - rec.tension[i - 1]) / (rec.tension[i] - rec.tension[i - 1]);
        ups.push_back(rec.t[i - 1] + f * (rec.t[i] - rec.t[i - 1]));
      }
    ASSERT_GE(ups.size(), 8u);
    const double target = 1.0 / (2.0 * 1.04);
    for (std::size_t i = 1; i < ups.size(); ++i) EXPECT_NEAR(ups[i] - ups[i - 1], target, 0.01) << "at t = " << ups[i];
  }
}
