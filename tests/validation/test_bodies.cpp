// Free rigid Bodies: the 6x6 equation of motion (paper eq. 3) with offsets (eqs. 6-8) and
// rotations (eqs. 9-11), checked against rigid-body mechanics that has closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

/// A scene with one body and nothing else (water of the given density, gravity g).
system::FarmSpec bodyAlone(double rho, double g) {
  system::FarmSpec s;
  s.environment.depth = 1000.0;
  s.environment.water_density = rho;
  s.environment.gravity = g;
  model::Body b;
  b.name = "B";
  b.position = Vec3(0.0, 0.0, -100.0);
  b.mass = 2.0e4;
  b.volume = 30.0;
  b.inertia = Vec3(4.0e4, 6.0e4, 8.0e4);
  s.bodies.push_back(b);
  return s;
}

}  // namespace

TEST(Body, ReleasedUnderWaterAcceleratesAsNetBuoyancyOverMassPlusAddedMass) {
  auto spec = bodyAlone(1025.0, 9.80665);
  spec.bodies[0].Ca = Vec3(0.5, 0.5, 1.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const double net = (1025.0 * 30.0 - 2.0e4) * 9.80665, m = 2.0e4 + 1025.0 * 30.0 * 1.0;
  EXPECT_NEAR(d[7 + 2], net / m, 1e-12 * net / m);  // vertical acceleration of the reference point
  EXPECT_LT(d.segment<2>(7).norm(), 1e-12);
  EXPECT_LT(d.segment<3>(10).norm(), 1e-12);  // no torque: the centre of mass is at the reference
}

TEST(Body, TiltedAddedMassCouplesTheAxesAsTheRotatedMatrixSays) {
  // Rolled by 30 deg, the body-axis added mass diag(0.5, 0.5, 1.0) rho V becomes R A R^T: the
  // net buoyancy then accelerates it along A's rotated principal directions.
  auto spec = bodyAlone(1025.0, 9.80665);
  spec.bodies[0].Ca = Vec3(0.5, 0.5, 1.0);
  spec.bodies[0].orientation = Vec3(deg2rad(30.0), 0.0, 0.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const Mat3 r = rotationRPY(deg2rad(30.0), 0.0, 0.0);
  const Mat3 m = 2.0e4 * Mat3::Identity() + 1025.0 * 30.0 * r * Vec3(0.5, 0.5, 1.0).asDiagonal() * r.transpose();
  const Vec3 expected = m.inverse() * Vec3(0.0, 0.0, (1025.0 * 30.0 - 2.0e4) * 9.80665);
  EXPECT_LT((Vec3(d.segment<3>(7)) - expected).norm(), 1e-12 * expected.norm());
  EXPECT_GT(std::abs(expected.y()), 1e-3);  // the coupling is really there
}

TEST(Body, FreeFallWithOffsetCentreOfMassHasNoSpin) {
  // In uniform gravity nothing turns a free body, wherever its reference point is: with the
  // centre of mass 2 m off the reference point the reference still falls at g, alpha = 0.
  auto spec = bodyAlone(0.0, 9.80665);
  spec.bodies[0].cg = Vec3(2.0, -1.0, 0.5);
  spec.bodies[0].orientation = Vec3(0.2, -0.3, 0.9);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  EXPECT_LT((Vec3(d.segment<3>(7)) - Vec3(0.0, 0.0, -9.80665)).norm(), 1e-12);
  EXPECT_LT(d.segment<3>(10).norm(), 1e-12);
}

TEST(Body, TorqueFreeSpinKeepsAngularMomentumAndEnergy) {
  // Spinning about no principal axis, in air without gravity: the angular velocity wanders
  // (it precesses) but the angular momentum R I R^T w and the kinetic energy are conserved.
  auto spec = bodyAlone(0.0, 0.0);
  system::System sys(spec);
  VecX x = sys.initialState();
  x.segment<3>(10) = Vec3(0.3, 1.0, 0.2);
  const Vec3 inertia = spec.bodies[0].inertia;
  auto momentum = [&](const VecX& s, double& energy) {
    const Mat3 r = Eigen::Quaterniond(s[3], s[4], s[5], s[6]).normalized().toRotationMatrix();
    const Mat3 i = r * inertia.asDiagonal() * r.transpose();
    const Vec3 w = s.segment<3>(10);
    energy = 0.5 * w.dot(i * w);
    return Vec3(i * w);
  };
  double e0, e1;
  const Vec3 l0 = momentum(x, e0);
  auto rk4 = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  double t = 0.0;
  while (t < 20.0) rk4->step(f, t, x, 0.005);
  const Vec3 l1 = momentum(x, e1);
  EXPECT_LT((l1 - l0).norm(), 1e-7 * l0.norm());
  EXPECT_NEAR(e1, e0, 1e-7 * e0);
  EXPECT_GT((Vec3(x.segment<3>(10)) - Vec3(0.3, 1.0, 0.2)).norm(), 0.05);  // it did precess
}

TEST(Body, HangsFromAnOffsetPointWithItsCentreOfMassBelowIt) {
  // A 2 t body on a 20 m line from a fixed point, in air, attached 1.5 m off its centre of
  // mass: at rest it has turned until the centre of mass hangs right below the attachment; the
  // line holds the body's weight at the eye and that plus its own weight at the top.
  const char* text = R"(environment: {depth: 500, water_density: 0, seabed: {stiffness: 0, damping: 0}}
line_types:
  wire: {diameter: 0.02, mass_per_length: 1.0, EA: 2.0e7, BA: -1.0}
bodies:
  box: {position: [0, 0, -121.5], mass: 2000, inertia: [800, 900, 700], cg: [1.0, 0.0, -0.5]}
points:
  top: {type: fixed, position: [0, 0, -100]}
  eye: {type: body, body: box, position: [0, 0, 1.5]}
lines:
  L: {type: wire, length: 20, segments: 10, end_a: top, end_b: eye}
statics: {tolerance: 1.0e-5}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("hanging.yaml", text));
  system::System sys(spec);
  VecX x = sys.initialState();
  const auto r = solve::solveStatics(sys, x, spec.statics, nullptr);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const model::Pose& pose = sys.bodyPose(0);
  const Vec3 cg = pose.position + pose.rotation * spec.bodies[0].cg;
  const Vec3 eye = sys.pointPosition(1);
  EXPECT_LT(Vec3(cg - eye).head<2>().norm(), 1e-4) << "centre of mass " << cg.transpose() << ", eye " << eye.transpose();
  // A residual of 1e-5 m/s^2 on ~2 t leaves at most ~0.02 N of unbalanced force.
  EXPECT_NEAR(sys.endTension(0, true), 2000.0 * 9.80665, 0.05);
  EXPECT_NEAR(sys.endTension(0, false), (2000.0 + 20.0) * 9.80665, 0.05);
  // The mooring load on the body balances its weight, and its moment about the reference
  // point balances the weight's moment there.
  const core::Vec6 load = sys.bodyMooringLoad(0);
  EXPECT_NEAR(load[2], 2000.0 * 9.80665, 0.05);
  const Vec3 weight_moment = (cg - pose.position).cross(Vec3(0.0, 0.0, -2000.0 * 9.80665));
  EXPECT_LT((Vec3(load.tail<3>()) + weight_moment).norm(), 0.1);
}

namespace {

/// Period of a free decay from the upward zero crossings of the velocity (no need to know the
/// equilibrium), averaged over the first `cycles` cycles.
double decayPeriod(system::System& sys, VecX x, int dof, double dt, double duration, int cycles) {
  auto integ = solve::makeIntegrator("rk2");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  std::vector<double> crossings;
  double t = 0.0, prev = 0.0;
  const int o = static_cast<int>(x.size()) - 13;  // the body's block (no free points here)
  while (t < duration && static_cast<int>(crossings.size()) <= cycles) {
    integ->step(f, t, x, dt);
    const double v = x[o + 7 + dof];
    if (prev < 0.0 && v >= 0.0) crossings.push_back(t - dt * v / (v - prev));
    prev = v;
  }
  EXPECT_GT(crossings.size(), 2u);
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

}  // namespace

TEST(FloatingPlatform, OC4FreeDecayPeriodsInSurgeHeaveAndPitch) {
  // The OC4 system of configs/oc4_floating.yaml on its three chains, released from offsets.
  // Closed forms from its own matrices: surge 2 pi sqrt((M + A11) / K11) with the 20-segment
  // mooring's K11 = 7.33e4 N/m (test_oc4.cpp measures it): 105.3 s; heave
  // 2 pi sqrt((M + A33) / (rho g A_wp + K33)): 17.4 s. Pitch is coupled to surge through the
  // mass (the centre of mass 9.9 m and the surge added mass 13 m below the reference) and the
  // fairleads 14 m down: the 2-DOF surge-pitch problem with I55 = I_cg + M z_g^2 + A55,
  // C55 = rho g I_wp + rho g V z_b - M g z_g + K55 (the OC4 definition report's 8.73e7 N m/rad) and
  // K15 ~ K11 z_fairlead gives 25.6 s (27.2 s for pitch alone). The OC4 report's coupled periods
  // 107 s, 17.3 s and 26.8 s are to be met within 5 % (measured 107.29, 17.45, 25.54 s with its
  // members' damping), the closed forms within 3 % / 2 %.
  const auto base = io::readFarm(testfarms::sourcePath("farm/oc4_floating.yaml"));
  const double dt = 0.004, M = 1.40727e7, rho_g = 1025.0 * 9.80665;
  {
    auto spec = base;
    spec.bodies[0].position.x() += 3.0;  // released 3 m off in surge (no surge restoring but the lines)
    system::System sys(spec);
    const double period = decayPeriod(sys, sys.initialState(), 0, dt, 600.0, 3);
    RecordProperty("surge_period", std::to_string(period));
    EXPECT_NEAR(period, 2.0 * kPi * std::sqrt((M + 6.49e6) / 7.33e4), 0.03 * 105.3);
    EXPECT_NEAR(period, 107.0, 0.05 * 107.0);
  }
  {
    auto spec = base;
    spec.bodies[0].position.z() -= 0.5;  // pushed 0.5 m down from its rest pose
    system::System sys(spec);
    const double period = decayPeriod(sys, sys.initialState(), 2, dt, 200.0, 4);
    RecordProperty("heave_period", std::to_string(period));
    EXPECT_NEAR(period, 2.0 * kPi * std::sqrt((M + 1.47e7) / (3.744e6 + 2.02e4)), 0.02 * 17.4);
    EXPECT_NEAR(period, 17.3, 0.05 * 17.3);
  }
  {
    auto spec = base;
    spec.bodies[0].orientation.y() += deg2rad(2.0);  // pitched 2 deg
    system::System sys(spec);
    const double period = decayPeriod(sys, sys.initialState(), 4, dt, 300.0, 4);
    RecordProperty("pitch_period", std::to_string(period));
    const double zg = -9.878, I55 = 1.1325e10 + M * zg * zg + 7.247e9;
    const double C55 = 1.4527e9 - rho_g * 13917.0 * 13.15 - M * 9.80665 * zg + 8.73e7;
    Eigen::Matrix2d mass, stiff;
    mass << M + 6.49e6, M * zg - 8.534e7, M * zg - 8.534e7, I55;
    stiff << 7.33e4, -7.33e4 * 14.0, -7.33e4 * 14.0, C55;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(stiff, mass);
    const double coupled = 2.0 * kPi / std::sqrt(modes.eigenvalues()[1]);
    EXPECT_NEAR(coupled, 25.65, 0.01);  // the 2-DOF closed form itself
    EXPECT_NEAR(period, coupled, 0.02 * coupled);
    EXPECT_NEAR(period, 26.8, 0.05 * 26.8);
  }
}

namespace {

/// Angular momentum R I R^T w of body state s (principal inertia `inertia`).
Vec3 angularMomentum(const VecX& s, const Vec3& inertia) {
  const Mat3 r = Eigen::Quaterniond(s[3], s[4], s[5], s[6]).normalized().toRotationMatrix();
  return r * inertia.asDiagonal() * r.transpose() * Vec3(s.segment<3>(10));
}

}  // namespace

TEST(Body, SpinAboutAPrincipalAxisKeepsItsAngularMomentumFor100s) {
  // The largest and the smallest principal axes are the stable ones; the body starts turned
  // (roll 20, pitch -35, yaw 60 deg) so its axes are not the global ones. RK4 at 10 ms.
  const Vec3 orientation(deg2rad(20.0), deg2rad(-35.0), deg2rad(60.0));
  for (int axis : {0, 2}) {
    auto spec = bodyAlone(0.0, 0.0);
    spec.bodies[0].orientation = orientation;
    system::System sys(spec);
    VecX x = sys.initialState();
    const Mat3 r = rotationRPY(orientation.x(), orientation.y(), orientation.z());
    x.segment<3>(10) = 0.8 * r.col(axis);  // 0.8 rad/s about the body's own axis
    const Vec3 l0 = angularMomentum(x, spec.bodies[0].inertia);
    auto rk4 = solve::makeIntegrator("rk4");
    const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
    double t = 0.0;
    while (t < 100.0 - 1e-9) rk4->step(f, t, x, 0.01);
    const Vec3 l1 = angularMomentum(x, spec.bodies[0].inertia);
    EXPECT_LT((l1 - l0).norm(), 1e-6 * l0.norm()) << "axis " << axis;
  }
}

TEST(Body, TumblingThroughAFullTurnInPitchHasNoSingularity) {
  // Pitching at 0.5 rad/s about its largest principal axis (body y) it passes pitch +-90 deg,
  // where Euler angles are singular, and after 4 pi s is back where it started; the
  // quaternion state does not notice: the rotation is R_y(0.5 t) throughout.
  auto spec = bodyAlone(0.0, 0.0);
  spec.bodies[0].inertia = Vec3(4.0e4, 8.0e4, 6.0e4);
  system::System sys(spec);
  VecX x = sys.initialState();
  x.segment<3>(10) = Vec3(0.0, 0.5, 0.0);
  auto rk4 = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  double t = 0.0, worst = 0.0;
  const int steps = 2513;  // 4 pi / 0.5 rad/s = 25.13 s at 10 ms
  for (int i = 0; i < steps; ++i) {
    rk4->step(f, t, x, 0.01);
    const Mat3 r = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized().toRotationMatrix();
    const Mat3 expected = Eigen::AngleAxisd(0.5 * t, Vec3::UnitY()).toRotationMatrix();
    worst = std::max(worst, (r - expected).norm());
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(0.5 * t, 2.0 * kPi);  // a full turn and more
  EXPECT_LT((Vec3(x.segment<3>(10)) - Vec3(0.0, 0.5, 0.0)).norm(), 1e-10);
}

TEST(FloatingPlatform, OC4MooringStiffnessAsABodyMatchesTheFixedPlatformCheck) {
  // The core check (test_oc4.cpp: 40 segments, K11 = 7.092e4 N/m with the platform held at
  // +-1 m) repeated with the platform a free Body: a constant surge force +-F at the
  // reference point, the static solve finds the offset (about 1.4 m), K11 = 2 F / (x+ - x-).
  // The two differ by the central difference's O(delta^2) term, the statics tolerance and the
  // small pitch the push brings (the fixed platform cannot pitch): 0.5 %.
  std::vector<std::string> fine;
  for (const char* l : {"L1", "L2", "L3"})
    fine.push_back(std::string("templates.oc4_mooring.lines.") + l + ".segments=40");
  const auto base = io::readFarm(testfarms::sourcePath("farm/oc4_floating.yaml"), fine);
  const double F = 1.0e5;
  auto offsetUnder = [&](double force) {
    auto spec = base;
    model::ExternalLoad push;
    push.constant[0] = force;
    spec.bodies[0].external_loads.push_back(push);
    spec.statics.tolerance = 1e-6;
    system::System sys(spec);
    VecX x = sys.initialState();
    const auto r = solve::solveStatics(sys, x, spec.statics, nullptr);
    EXPECT_TRUE(r.converged);
    return x[static_cast<int>(x.size()) - 13];  // the body's block is last (no free points)
  };
  const double k11 = 2.0 * F / (offsetUnder(F) - offsetUnder(-F));
  RecordProperty("K11_body", std::to_string(k11));
  EXPECT_NEAR(k11, 7.092e4, 0.005 * 7.092e4);
  EXPECT_NEAR(k11, 7.08e4, 0.03 * 7.08e4);
}

// Statics with the bodies' masses scaled down (statics.relax_masses, the default) against the
// real masses: four floating platforms joined by shared chains reach the same rest, in under
// half the pseudo-time steps. Both to 1e-6 m/s^2: with real masses that residual leaves up to
// 1e-6 x 2e7 kg / 7e4 N/m ~ 3e-4 m of the bodies' offsets unsettled, so 1e-4 m is a fair bar
// (measured: 3e-7 m).
TEST(FloatingPlatform, RelaxedMassesReachTheSameRestInFewerSteps) {
  auto spec = io::readFarm(testfarms::sourcePath("farm/array_2x2_cascade.yaml"));
  spec.statics.tolerance = 1e-6;
  auto rest = [&](bool relax, int& iterations) {
    spec.statics.relax_masses = relax;
    system::System sys(spec);
    VecX x = sys.initialState();
    const auto r = solve::solveStatics(sys, x, spec.statics, nullptr);
    EXPECT_TRUE(r.converged) << (relax ? "relaxed" : "real masses");
    iterations = r.iterations;
    VecX d(x.size());
    sys.rhs(0.0, x, d);
    std::vector<model::Pose> poses;
    for (int b = 0; b < static_cast<int>(spec.bodies.size()); ++b) poses.push_back(sys.bodyPose(b));
    return poses;
  };
  int fast = 0, slow = 0;
  const auto relaxed = rest(true, fast), real = rest(false, slow);
  ASSERT_EQ(relaxed.size(), 4u);
  for (std::size_t b = 0; b < relaxed.size(); ++b) {
    EXPECT_LT((relaxed[b].position - real[b].position).norm(), 1e-4) << "body " << b;
    EXPECT_LT((relaxed[b].rotation - real[b].rotation).norm(), 1e-6) << "body " << b;
  }
  RecordProperty("iterations_relaxed", fast);
  RecordProperty("iterations_real", slow);
  EXPECT_LT(fast, slow / 2);
}

namespace {

/// A floating body alone, OC4's size: buoyancy balancing weight at its rest pose, the heave
/// stiffness of its water plane, heave added mass, and 20 % of critical damping in heave;
/// held in surge by a critically damped spring (a mooring's stand-in: free in surge, the
/// waves' first push makes it drift, and heave then meets the waves at a Doppler-shifted
/// frequency), pitch and roll critically damped (the surge load at the centre of buoyancy,
/// 13 m down, rings an undamped pitch mode for ever).
model::Body floatingAlone() {
  model::Body b;
  b.name = "B";
  b.volume = 13917.0;
  b.mass = 1025.0 * b.volume;
  b.cb = Vec3(0.0, 0.0, -13.15);
  b.cg = Vec3(0.0, 0.0, -13.15);  // with the centre of buoyancy: no pitch moment from heave
  b.inertia = Vec3(1e10, 1e10, 1e10);
  b.hydrostatic.diagonal() << 0.0, 0.0, 3.744e6, 1e9, 1e9, 0.0;
  b.added_mass(2, 2) = 1.47e7;
  b.damping_linear(2, 2) = 0.4 * std::sqrt(3.744e6 * (b.mass + 1.47e7));
  b.hydrostatic(0, 0) = 1e5;
  b.damping_linear(0, 0) = 2.0 * std::sqrt(1e5 * b.mass);
  b.damping_linear(3, 3) = b.damping_linear(4, 4) = 2.0 * std::sqrt(1e9 * (1e10 + b.mass * 13.15 * 13.15));
  return b;
}

}  // namespace

TEST(FloatingPlatform, WavesPressOnTheWaterPlanePatchesWithRhoGAEtaAndItsMoments) {
  // Two patches 20 m fore and aft of the reference point (the body pitched 0.1 rad about y),
  // elevations 0.5 m and -0.3 m over them: the upward forces rho g A eta at the patches
  // rotated with the body, their sum and its moment about the reference point.
  model::Body b = floatingAlone();
  b.waterplane = {{20.0, 0.0, 100.0}, {-20.0, 0.0, 150.0}};
  env::Environment env;
  const Mat3 R = Eigen::AngleAxisd(0.1, Vec3::UnitY()).toRotationMatrix();
  core::Vec6 with, without;
  core::Mat6 m;
  const std::vector<double> eta{0.5, -0.3};
  b.ownLoads(0.0, Vec3::Zero(), R, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), env, with, m, Vec3::Zero(), 1.0, &eta);
  b.ownLoads(0.0, Vec3::Zero(), R, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), env, without, m);
  const double rho_g = 1025.0 * 9.80665, f1 = rho_g * 100.0 * 0.5, f2 = rho_g * 150.0 * -0.3;
  const Vec3 arm1 = R * Vec3(20.0, 0.0, 0.0), arm2 = R * Vec3(-20.0, 0.0, 0.0);
  const Vec3 force(0.0, 0.0, f1 + f2);
  const Vec3 moment = arm1.cross(Vec3(0.0, 0.0, f1)) + arm2.cross(Vec3(0.0, 0.0, f2));
  const core::Vec6 d = with - without;
  EXPECT_LT((d.head<3>() - force).norm(), 1e-9 * std::abs(f1));
  EXPECT_LT((d.tail<3>() - moment).norm(), 1e-9 * std::abs(f1) * 20.0);
  // With no patches given, one at the reference point with the heave stiffness's area.
  const auto patches = floatingAlone().waterplanePatches(env);
  ASSERT_EQ(patches.size(), 1u);
  EXPECT_NEAR(patches[0].area, 3.744e6 / rho_g, 1e-12 * patches[0].area);
}

TEST(FloatingPlatform, HeaveInRegularWavesMatchesTheClosedFormOfItsModelFrom6To25Seconds) {
  // Heave of the body above in regular waves 2 m high (deep water, 1000 m), steady state:
  //   (m + A33) z'' + B33 z' + K33 z = F cos(w t),
  //   F = [rho g A_wp - (rho V + A33) w^2 e^(k z_b)] H / 2
  // (the water plane's pressure, Froude-Krylov on the volume and the added mass's share, both
  // at the centre of buoyancy). Without the water-plane term F lost rho g A_wp H / 2: the
  // heave came out 2.1x too large at 6 s, 2.3x at 10 s and 5.5x at 17.4 s. RK4 at T / 500 and the exact wave sum: the
  // amplitude over the last five periods, after 30 of them, within 1 % (the transient left
  // after 30 periods at 20 % damping of the 17.4 s mode is below 1e-4 of it). Measured: 0.57 %
  // low at 6 s, 0.17 % at 10 s, 0.01 % at 17.4 s, 0.002 % at 25 s, shrinking with the wave
  // number as the body's own surge (~0.3 m) and pitch, which move the points the waves are
  // read at, matter less; the closed form leaves them out.
  const double rho = 1025.0, g = 9.80665, depth = 1000.0;
  const auto omegaOf = [](double T) { return 2.0 * kPi / T; };
  for (const double T : {6.0, 10.0, 17.4, 25.0}) {
    system::FarmSpec s;
    s.environment.depth = depth;
    env::WaveSpec w;
    w.kind = env::WaveSpec::Kind::Regular;
    w.height = 2.0;
    w.period = T;
    w.ramp = 0.0;
    w.kinematics = env::WaveSpec::Kinematics::Exact;
    s.environment.waves = env::WaveField(w, depth, g);
    const model::Body b = floatingAlone();
    s.bodies.push_back(b);
    system::System sys(s);
    VecX x = sys.initialState();
    auto rk4 = solve::makeIntegrator("rk4");
    const solve::RhsFn f = [&](double t, const VecX& st, VecX& ds) { sys.rhs(t, st, ds); };
    const double dt = T / 500.0;
    // The first harmonic of the heave over the last five periods (a projection: peaks read
    // between steps and harmonics of the small surge-pitch coupling stay out of it).
    double t = 0.0, c = 0.0, sn = 0.0;
    for (int i = 0; i < 35 * 500; ++i) {
      rk4->step(f, t, x, dt);
      if (i >= 30 * 500) c += x[2] * std::cos(omegaOf(T) * t), sn += x[2] * std::sin(omegaOf(T) * t);
    }
    const double omega = omegaOf(T), k = s.environment.waves.waveNumberOf(0);
    const double F = (rho * g * 3.744e6 / (rho * g) - (rho * b.volume + 1.47e7) * omega * omega * std::exp(k * -13.15)) * 1.0;
    const double M = b.mass + 1.47e7, B = b.damping_linear(2, 2), K = 3.744e6;
    const double expected = std::abs(F) / std::hypot(K - omega * omega * M, omega * B);
    const double amplitude = 2.0 * std::hypot(c, sn) / (5 * 500);
    RecordProperty("heave_rao_" + std::to_string(static_cast<int>(T)), std::to_string(amplitude));
    std::printf("heave in 2 m waves of %g s: %.5f m, closed form %.5f m\n", T, amplitude, expected);
    EXPECT_NEAR(amplitude, expected, 0.01 * expected) << "T = " << T << " s";
  }
}

TEST(FloatingPlatform, OC4BuiltOfItsMembersFloatsAtItsDraftAndDecaysAtItsNaturalPeriods) {
  // configs/oc4_members.yaml: the body's mass only; buoyancy, the water plane's restoring and
  // the added mass from its 16 members. At rest on the three chains it floats at the draft the
  // report gives (reference point within 0.15 m of the still water line: the wet volume is
  // 13919 m^3 against the report's 13917, and the chains pull 1.9 MN down, as the matrix model
  // assumes), and released from offsets it swings at the OC4 report's coupled periods, heave
  // 17.3 s and pitch 26.8 s within 5 % (measured 17.29 s, 25.64 s), surge 107 s within 10 %
  // (measured 113.1 s: strip theory's surge added mass, rho Ca V = 8.75e6 kg against the
  // report's 6.49e6, lengthens it by sqrt((M + 8.75e6) / (M + 6.49e6)) = 1.054).
  const std::string text = "include: [" + testfarms::sourcePath("configs/oc4_chain.yaml") + ", " +
                           testfarms::sourcePath("configs/oc4_floating.yaml") + ", " +
                           testfarms::sourcePath("configs/oc4_members.yaml") + R"(]
environment: {depth: 200, seabed: {stiffness: 3.0e6, damping: 3.0e5}}
layout:
  - {name: T1, template: [oc4_members, oc4_mooring], position: [0, 0]}
solver: {scheme: rk2, duration: 60}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("oc4_members.yaml", text));
  system::System sys(spec);
  VecX rest = sys.initialState();
  const auto st = solve::solveStatics(sys, rest, spec.statics, nullptr);
  ASSERT_TRUE(st.converged);
  const int o = static_cast<int>(rest.size()) - 13;
  std::printf("OC4 of members at rest: reference point z %.4f m, x %.4f m\n", rest[o + 2], rest[o]);
  EXPECT_LT(std::abs(rest[o + 2]), 0.15);
  const double dt = 0.005;
  auto released = [&](int dof, double offset) {
    VecX x = rest;
    if (dof < 3) {
      x[o + dof] += offset;
    } else {  // a turn about y by `offset` radians
      const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(offset, Vec3::UnitY())) *
                                   Eigen::Quaterniond(x[o + 3], x[o + 4], x[o + 5], x[o + 6]);
      x[o + 3] = q.w(), x[o + 4] = q.x(), x[o + 5] = q.y(), x[o + 6] = q.z();
    }
    return x;
  };
  const double surge = decayPeriod(sys, released(0, 3.0), 0, dt, 600.0, 3);
  const double heave = decayPeriod(sys, released(2, -0.5), 2, dt, 200.0, 4);
  const double pitch = decayPeriod(sys, released(4, deg2rad(2.0)), 4, dt, 300.0, 4);
  std::printf("OC4 of members: surge %.1f s, heave %.2f s, pitch %.2f s (OC4 report: 107, 17.3, 26.8)\n", surge, heave,
              pitch);
  RecordProperty("members_surge_period", std::to_string(surge));
  RecordProperty("members_heave_period", std::to_string(heave));
  RecordProperty("members_pitch_period", std::to_string(pitch));
  EXPECT_NEAR(surge, 107.0, 0.10 * 107.0);
  EXPECT_NEAR(heave, 17.3, 0.05 * 17.3);
  EXPECT_NEAR(pitch, 26.8, 0.05 * 26.8);
}

namespace {

/// Successive velocity maxima of a free decay in surge: time and value.
std::vector<std::pair<double, double>> surgePeaks(system::System& sys, VecX x, double dt, double duration) {
  auto integ = solve::makeIntegrator("rk4");
  const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
  std::vector<std::pair<double, double>> peaks;
  double t = 0.0, v1 = 0.0, v2 = 0.0;
  const int o = static_cast<int>(x.size()) - 13;
  while (t < duration) {
    integ->step(f, t, x, dt);
    const double v = x[o + 7];
    if (v2 < v1 && v1 > v && v1 > 0.0) peaks.push_back({t - dt, v1});
    v2 = v1;
    v1 = v;
  }
  return peaks;
}

}  // namespace

TEST(Rotor, ThrustOnTheRelativeWindDampsSurgeByTheCurvesSlope) {
  // A body on a surge spring k (no gravity, no water, nothing else), a rotor at its reference
  // point in a steady 8.5 m/s wind, the thrust curve one piece from 8 to 9 m/s (478 kN to
  // 579.2 kN, the NREL 5 MW turbine's there). With the relative wind U - v the thrust is
  // T(8.5) - c v, c = dT/dU = 101.2 kN s/m: a damped oscillator about x = T(8.5) / k with
  // zeta = c / (2 sqrt(k m)) = 0.16, so successive velocity peaks fall by
  // exp(-2 pi zeta / sqrt(1 - zeta^2)). Released 1 m off, |v| < 0.32 m/s keeps the relative
  // wind inside the piece. Without relative velocity the thrust is constant: no decay.
  // Tolerance 1e-3 on zeta: rk4 at 10 ms on a 20 s period errs by ~1e-9.
  const double k = 1.0e5, m = 1.0e6, c = 101.2e3;
  auto scene = [&](bool relative) {
    system::FarmSpec s = bodyAlone(0.0, 0.0);
    model::Body& b = s.bodies[0];
    b.position = Vec3::Zero();
    b.volume = 0.0;
    b.mass = m;
    b.hydrostatic(0, 0) = k;
    b.rest_position = Vec3::Zero();
    model::Rotor r;
    r.curve = core::Curve({8.0, 9.0}, {478.0e3, 579.2e3});
    r.relative = relative;
    b.rotors.push_back(r);
    s.environment.wind.speed = 8.5;
    return s;
  };
  const double x_eq = 528.6e3 / k, zeta = c / (2.0 * std::sqrt(k * m));
  for (bool relative : {true, false}) {
    system::FarmSpec spec = scene(relative);
    spec.bodies[0].position.x() = x_eq + 1.0;
    system::System sys(spec);
    const auto peaks = surgePeaks(sys, sys.initialState(), 0.01, 80.0);
    ASSERT_GE(peaks.size(), 3u);
    const double ratio = peaks[2].second / peaks[1].second;
    if (relative) {
      const double delta = -std::log(ratio), measured = delta / std::sqrt(4.0 * kPi * kPi + delta * delta);
      RecordProperty("zeta", std::to_string(measured));
      EXPECT_NEAR(measured, zeta, 1e-3 * zeta);
      EXPECT_NEAR(sys.rotorState(0)[1], 528.6e3 - c * peaks.back().second, 0.05 * c);  // thrust near the last peak: T(8.5) - c v
    } else {
      EXPECT_NEAR(ratio, 1.0, 1e-6);
    }
  }
  // The static solve finds the offset the mean thrust holds.
  system::FarmSpec spec = scene(true);
  system::System sys(spec);
  VecX x = sys.initialState();
  // Equilibrium by the rhs: at x_eq, at rest, the acceleration is zero.
  const int o = static_cast<int>(x.size()) - 13;
  x[o] = x_eq;
  VecX dx(x.size());
  sys.rhs(0.0, x, dx);
  EXPECT_NEAR(dx[o + 7], 0.0, 1e-12);
}

namespace {

/// A 10 m can (50 t) hanging from a massless body pinned to a cart that accelerates at a
/// along y, in vacuum (MoorDyn's body_tests/pinnedBody.txt, as a farm of ours).
std::string pinnedCart(double a, double roll_deg) {
  auto text = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  return R"(environment: {depth: 100, water_density: 0}
rod_types:
  can: {diameter: 2, mass_per_length: 5000}
bodies:
  cart: {position: [0, 0, -5], motion: {type: tow, acceleration: [0, )" +
         text(a) + R"(, 0, 0, 0, 0]}}
  pendulum: {position: [0, 0, -5], orientation: [)" +
         text(roll_deg) + R"(, 0, 0], pin: cart, mass: 0, inertia: [0, 0, 0]}
rods:
  can: {type: can, attachment: body, body: pendulum, end_a: [0, 0, 0], end_b: [0, 0, -10], segments: 3}
solver: {scheme: rk4, dt: 0.001, duration: 12}
statics: {enabled: false}
)";
}

/// The pendulum's roll [rad] and the cart's load from it at every record.
struct PinnedPath : solve::Observer {
  std::vector<double> roll;
  std::vector<core::Vec6> load;
  void record(double t, const system::System& sys) override {
    const Mat3& R = sys.bodyPose(0).rotation;
    roll.push_back(std::atan2(R(2, 1), R(2, 2)));
    load.push_back(sys.platformMooringLoad(0, t));
  }
};

PinnedPath runPinned(double a, double roll_deg) {
  const auto spec = io::readFarm(testfarms::writeTmp("pinned_cart.yaml", pinnedCart(a, roll_deg)));
  system::System sys(spec);
  VecX x = sys.initialState();
  PinnedPath path;
  auto rk4 = solve::makeIntegrator("rk4");
  solve::runDynamics(sys, x, *rk4, spec.solver.dt, spec.solver.duration, 10, path);
  return path;
}

}  // namespace

TEST(Body, PinnedToAnAcceleratingCartItSwingsAboutTheTiltOfGravityAndTheAcceleration) {
  // bodies.NAME.pin: the pendulum's reference point rides on the cart, and it turns freely
  // about it. On a cart accelerating at a = 0.5 m/s^2 it swings from hanging straight down
  // about the tilt atan(-a / g) of the apparent gravity, between 0 and twice that (a pendulum
  // swings symmetrically about its rest, whatever its inertia): MoorDyn's pinned-body check,
  // the mean roll within 0.001 rad of atan(-a / g).
  const double a = 0.5, tilt = std::atan(-a / 9.80665);
  const PinnedPath swing = runPinned(a, 0.0);
  const auto [lo, hi] = std::minmax_element(swing.roll.begin(), swing.roll.end());
  EXPECT_NEAR(0.5 * (*lo + *hi), tilt, 1e-3);  // RK4 at 1 ms: the swing's two ends to 1e-6 rad
  EXPECT_NEAR(*hi, 0.0, 1e-6);
  EXPECT_NEAR(*lo, 2.0 * tilt, 1e-5);
  // Started at that tilt it stays there, and the cart carries the can's weight and pushes it
  // along: its load from the pin is -m (0, a, g), m = 50 t (the body's reference point is the
  // pin, so no moment).
  const PinnedPath rest = runPinned(a, tilt * 180.0 / kPi);
  const double m = 5000.0 * 10.0;
  for (std::size_t i = 0; i < rest.roll.size(); ++i) {
    ASSERT_NEAR(rest.roll[i], tilt, 1e-9) << "record " << i;
    const core::Vec6& f = rest.load[i];
    ASSERT_NEAR(f[0], 0.0, 1e-6 * m);
    ASSERT_NEAR(f[1], -m * a, 1e-6 * m) << "record " << i;
    ASSERT_NEAR(f[2], -m * 9.80665, 1e-6 * m) << "record " << i;
    ASSERT_NEAR(f.tail<3>().norm(), 0.0, 1e-6 * m);
  }
}

TEST(BodyError, APinNamesABodyOnAPrescribedMotionDefinedBeforeIt) {
  std::string farm = pinnedCart(0.5, 0.0);
  farm.replace(farm.find("pin: cart"), 9, "pin: carts");
  try {
    io::readFarm(testfarms::writeTmp("pinned_cart.yaml", farm));
    FAIL() << "a pin naming no body was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bodies.pendulum.pin: 'carts' names no body on a prescribed motion defined before this one; "
                     "allowed: cart"),
              std::string::npos)
        << m;
  }
}

TEST(Bodies, ABodyTurnedByALinePulledRoundItTurnsAsMoorDynsTestSays) {
  // MoorDyn's body_tests/rotatingBody check (tests/bodies.cpp), on a farm of ours with its
  // numbers: a free body (10 kg, inertia 5 kg m^2, no gravity) held at its centre by six taut
  // nylon lines to fixed points 1 m away, and turned by a seventh line from a point 1 m out on
  // it to a moving point 2 m out. The moving point goes round a quarter circle about the
  // centre in 2 s three times (x to z, z to y, y to x, each then held 5 cm further out for
  // 0.5 s); after each the body's point is where the line pulled it, within MoorDyn's
  // tolerances (numpy's allclose, rtol 0.1, atol 0.15), and at the end the body has turned 90
  // deg about x (axis within 0.85 of x, angle within 10 deg): 87.5 deg here, 89.9 deg with 5 s
  // quarters (the geometric phase of the octant's path, less the body's swing). The path is
  // smooth: in 20 straight pieces a quarter (MoorDyn's test moves its point in 0.1 s steps, and
  // jumps it at each) the kinks set the undamped body swinging, and it ends at 73 deg.
  const Vec3 c(0.0, 0.0, 5.0);
  struct Row {
    double t;
    Vec3 p;  // the moving point from the centre
  };
  const double T = 2.0;  // each quarter circle [s], in 200 straight pieces
  std::vector<Row> rows{{0.0, {2, 0, 0}}, {0.1, {2, 0, 0}}};
  auto quarter = [&](double from, auto at) {
    for (int k = 1; k <= 200; ++k) rows.push_back({from + T * k / 200, at(0.5 * kPi * k / 200)});
  };
  const double t1 = 0.1 + T, t2 = t1 + 0.5 + T, t3 = t2 + 0.5 + T;
  quarter(0.1, [](double a) { return Vec3(2 * std::cos(a), 0, 2 * std::sin(a)); });
  rows.push_back({t1 + 0.1, {0, 0, 2.05}}), rows.push_back({t1 + 0.5, {0, 0, 2.05}});
  quarter(t1 + 0.5, [](double a) { return Vec3(0, 2 * std::sin(a), 2 * std::cos(a)); });
  rows.push_back({t2 + 0.1, {0, 2.05, 0}}), rows.push_back({t2 + 0.5, {0, 2.05, 0}});
  quarter(t2 + 0.5, [](double a) { return Vec3(2 * std::sin(a), 2 * std::cos(a), 0); });
  rows.push_back({t3 + 0.1, {2.05, 0, 0}}), rows.push_back({t3 + 0.5, {2.05, 0, 0}});
  std::string table;
  for (const Row& r : rows) {
    const Vec3 w = c + r.p - Vec3(2, 0, 5);  // the mover's displacement from its placement
    table += (table.empty() ? "[" : ", [") + std::to_string(r.t) + ", " + std::to_string(w.x()) + ", " +
             std::to_string(w.y()) + ", " + std::to_string(w.z()) + ", 0, 0, 0]";
  }
  const std::string farm = R"(
environment: {depth: 70, water_density: 1025, gravity: 0}
line_types:
  nylon: {diameter: 0.124, mass_per_length: 13.76, EA: 25152.0, BA: -0.4, Ca: 1.0, CaAx: 1.6}
bodies:
  mover: {position: [0, 0, 0], motion: {type: table, rows: [)" + table + R"(]}}
  B1: {position: [0, 0, 5], mass: 10, volume: 0, inertia: [5, 5, 5]}
points:
  P1: {type: body, body: B1, position: [0, 0, 0]}
  P2: {type: fixed, position: [1, 0, 5]}
  P3: {type: fixed, position: [-1, 0, 5]}
  P4: {type: fixed, position: [0, 1, 5]}
  P5: {type: fixed, position: [0, -1, 5]}
  P6: {type: fixed, position: [0, 0, 6]}
  P7: {type: fixed, position: [0, 0, 4]}
  P8: {type: body, body: B1, position: [1, 0, 0]}
  P9: {type: body, body: mover, position: [2, 0, 5]}
lines:
  L1: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P2}
  L2: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P3}
  L3: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P4}
  L4: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P5}
  L5: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P6}
  L6: {type: nylon, length: 0.9, segments: 1, end_a: P1, end_b: P7}
  L7: {type: nylon, length: 1.0, segments: 1, end_a: P8, end_b: P9}
statics: {enabled: false}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("rotating.yaml", farm));
  system::System sys(spec);
  int p8 = -1, b1 = -1;
  for (std::size_t i = 0; i < spec.points.size(); ++i)
    if (spec.points[i].name == "P8") p8 = static_cast<int>(i);
  for (std::size_t i = 0; i < sys.bodies().size(); ++i)
    if (sys.bodies()[i].name == "B1") b1 = static_cast<int>(i);
  ASSERT_GE(p8, 0);
  ASSERT_GE(b1, 0);
  VecX x = sys.initialState();
  auto rk2 = solve::makeIntegrator("rk2");
  auto allclose = [](const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(a[i] - b[i]) <= 0.15 + 0.1 * std::abs(b[i]))) return false;
    return true;
  };
  struct Nothing : solve::Observer {
    void record(double, const system::System&) override {}
  } none;
  double t = 0.0;
  for (const auto& [until, expected] : {std::pair{t1 + 0.5, Vec3(0, 0, 1)}, {t2 + 0.5, Vec3(0, 1, 0)}, {t3 + 0.5, Vec3(1, 0, 0)}}) {
    // The deck's step, 0.5 ms, with rk2; the clock goes on from where it stopped.
    solve::runDynamics(sys, x, *rk2, 5e-4, until - t, 1000000, none, t);
    t = until;
    VecX d(x.size());
    sys.rhs(t, x, d);
    const Vec3 rel = sys.pointPosition(p8) - c;
    EXPECT_TRUE(allclose(rel, expected)) << "t = " << t << ": " << rel.transpose() << " against " << expected.transpose();
  }
  const Eigen::AngleAxisd turned(sys.bodyPose(b1).rotation);
  EXPECT_GT(std::abs(turned.axis().x()), 0.85) << turned.axis().transpose();
  EXPECT_LT(std::abs(turned.axis().y()), 0.2) << turned.axis().transpose();
  EXPECT_LT(std::abs(turned.axis().z()), 0.2) << turned.axis().transpose();
  std::printf("rotating body: turned %.4g deg about (%.3g, %.3g, %.3g)\n", turned.angle() * 180.0 / kPi,
              turned.axis().x(), turned.axis().y(), turned.axis().z());
  EXPECT_NEAR(turned.angle() * 180.0 / kPi, 90.0, 10.0);
}

TEST(Bodies, ABodySpinningAboutItsCentreOfMassAwayFromItsOriginOrbitsAsMoorDynsTestSays) {
  // MoorDyn's body_tests/orbitalBody check (tests/bodies.cpp, "Excentric body"), on a farm of
  // ours with its numbers: two bodies of no mass of their own, their origin at (0, 10, 20)
  // and their centre of mass 10 m from it at (0, 0, 20), the one's mass two 20 kg points 2 m
  // either side of the centre, the other's a 4 m rod of 10 kg/m there; no gravity. Each starts
  // spinning at 0.2 rad/s about x through its centre of mass (its origin moving at 2 m/s): every
  // 0.25 s for 10 s its origin is 10 m from the centre to 1e-6 of it, and has gone round at
  // 0.2 rad/s on average to 1e-6 of it (MoorDyn's tolerances).
  const char* farm = R"(
environment: {depth: 70, water_density: 1025, gravity: 0.0}
rod_types:
  buoy: {diameter: 1, mass_per_length: 1.0e1}
bodies:
  B1: {position: [0, 10, 20], mass: 0, cg: [0, -10, 0], volume: 0, inertia: [0, 0, 0]}
  B2: {position: [0, 10, 20], mass: 0, cg: [0, -10, 0], volume: 0, inertia: [0, 0, 0]}
rods:
  R1: {type: buoy, attachment: body, body: B2, end_a: [0, -10, -2], end_b: [0, -10.0, 2], segments: 10}
points:
  P1: {type: body, body: B1, position: [0.0, -10, -2], mass: 20.0}
  P2: {type: body, body: B1, position: [0.0, -10, 2], mass: 20.0}
statics: {enabled: false}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("orbital.yaml", farm));
  system::System sys(spec);
  VecX x = sys.initialState();
  constexpr int kBody = model::Body::kStateSize, kVel = model::Body::kPositionPart;
  ASSERT_EQ(x.size(), 2 * kBody);  // the two bodies: nothing else moves
  const double radius = 10.0, omega = 0.2;
  const Vec3 r0(0.0, 0.0, 20.0);
  for (int b = 0; b < 2; ++b) {
    x.segment<3>(b * kBody + kVel) = Vec3(0.0, 0.0, radius * omega);
    x.segment<3>(b * kBody + kVel + 3) = Vec3(omega, 0.0, 0.0);
  }
  struct Orbit : solve::Observer {
    Vec3 r0;
    double radius = 0.0, omega = 0.0, worst_r = 0.0, worst_w = 0.0;
    int checks = 0;
    void record(double t, const system::System& s) override {
      if (t <= 0.0) return;
      for (int b = 0; b < 2; ++b) {
        const Vec3 q = (s.bodyPose(b).position - r0) / radius;
        worst_r = std::max(worst_r, std::abs((s.bodyPose(b).position - r0).norm() - radius));
        worst_w = std::max(worst_w, std::abs(std::atan2(q.z(), q.y()) / t - omega));
      }
      ++checks;
    }
  } orbit;
  orbit.r0 = r0, orbit.radius = radius, orbit.omega = omega;
  auto rk2 = solve::makeIntegrator("rk2");  // the deck's scheme and step
  solve::runDynamics(sys, x, *rk2, 1e-3, 10.0, 250, orbit);
  EXPECT_EQ(orbit.checks, 40);
  EXPECT_LE(orbit.worst_r, 1e-6 * radius);
  EXPECT_LE(orbit.worst_w, 1e-6 * omega);
  std::printf("orbit: radius within %.3g m, rate within %.3g rad/s\n", orbit.worst_r, orbit.worst_w);
}
