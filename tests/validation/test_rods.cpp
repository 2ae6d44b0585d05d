// Rods: rigid cylinders lumped to end A (paper eqs. 4-8), held fixed, by a platform, by a body
// (rigidly or pinned) or free; checked against closed-form rigid-body and hydrostatics results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

model::RodType cylinder(double d, double w, double Ca, double CaEnd) {
  model::RodType t;
  t.name = "cyl";
  t.diameter = d;
  t.mass_per_length = w;
  t.Ca = Ca;
  t.CaEnd = CaEnd;
  return t;
}

/// A scene with one rod and nothing else.
system::FarmSpec rodAlone(const model::Rod& rod, double rho) {
  system::FarmSpec s;
  s.environment.depth = 1000.0;
  s.environment.water_density = rho;
  s.environment.gravity = kG;
  s.rods.push_back(rod);
  for (const bool end_b : {false, true}) {
    model::Point p;
    p.name = rod.name + (end_b ? ".B" : ".A");
    p.kind = model::PointKind::Rod;
    p.rod = 0;
    p.rod_end_b = end_b;
    s.points.push_back(p);
  }
  return s;
}

model::Rod horizontalRod(int segments) {
  model::Rod r;
  r.name = "R";
  r.type = cylinder(1.2, 500.0, 0.9, 0.6);
  r.kind = model::RodKind::Free;
  r.end_a = Vec3(-5.0, 2.0, -50.0);
  r.end_b = Vec3(5.0, 2.0, -50.0);
  r.segments = segments;
  return r;
}

/// A 4 m vertical rod (2 m wide, 1500 kg/m, Ca 1, CaEnd 0.7, 4 segments) fixed to a 4000 kg
/// body at 60 m depth, from end_a to end_a + 4 m up in the body's frame.
system::FarmSpec rodOnBody(const Vec3& end_a) {
  model::Rod rod;
  rod.name = "C";
  rod.type = cylinder(2.0, 1500.0, 1.0, 0.7);
  rod.kind = model::RodKind::Body;
  rod.body = 0;
  rod.end_a = end_a;
  rod.end_b = end_a + Vec3(0.0, 0.0, 4.0);
  rod.segments = 4;
  system::FarmSpec s = rodAlone(rod, kRho);
  model::Body b;
  b.name = "W";
  b.position = Vec3(0.0, 0.0, -60.0);
  b.mass = 4000.0;
  b.inertia = Vec3(1e3, 1e3, 1e3);
  s.bodies.push_back(b);
  return s;
}

}  // namespace

TEST(Rod, LumpedNodesGiveTheClosedFormCylinderMassAndAddedMass) {
  // About its centre, a submerged uniform cylinder along x has the diagonal mass matrix
  //   translation: m + 2 e along x (hemisphere end masses e = rho CaEnd pi d^3 / 12),
  //                m + a L across (a = rho Ca pi d^2 / 4 per metre);
  //   rotation:    m d^2 / 8 about x, m (L^2/12 + d^2/16) + a L^3 / 12 across;
  // the slice lumping reproduces it for any number of segments (to round-off), also tilted.
  const model::Rod base = horizontalRod(1);
  const double L = 10.0, d = 1.2, m = 500.0 * L;
  const double a = kRho * 0.9 * M_PI * d * d / 4.0, e = kRho * 0.6 * M_PI * d * d * d / 12.0;
  core::Vec6 diag;
  diag << m + 2.0 * e, m + a * L, m + a * L, m * d * d / 8.0, m * (L * L / 12.0 + d * d / 16.0) + a * L * L * L / 12.0,
      m * (L * L / 12.0 + d * d / 16.0) + a * L * L * L / 12.0;
  env::Environment env;
  env.water_density = kRho;
  for (int n : {1, 2, 7, 40}) {
    model::Rod rod = base;
    rod.segments = n;
    for (const Vec3& axis : {Vec3(1.0, 0.0, 0.0), Vec3(0.6, 0.0, 0.8), Vec3(0.48, 0.6, -0.64)}) {
      core::Vec6 f;
      core::Mat6 mass;
      const Vec3 rA(0.0, 0.0, -100.0);  // deep: fully submerged whatever the tilt
      rod.loads(rA, axis, Vec3::Zero(), Vec3::Zero(), env, f, mass);
      const Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), axis).toRotationMatrix();
      const core::Mat6 expected = core::rotateMass(core::Mat6(diag.asDiagonal()), R);
      const core::Mat6 about_centre = core::translateMass(mass, 0.5 * L * axis);
      EXPECT_LT((about_centre - expected).norm(), 1e-12 * expected.norm()) << n << " segments, axis " << axis.transpose();
      // Net buoyancy at the centre: (rho V - m) g upwards, no moment about the centre.
      const double net = (kRho * M_PI * d * d / 4.0 * L - m) * kG;
      EXPECT_NEAR(f[2], net, 1e-12 * std::abs(net));
      const Vec3 moment_centre = f.tail<3>() - (0.5 * L * axis).cross(Vec3(f.head<3>()));
      EXPECT_LT(moment_centre.norm(), 1e-9 * std::abs(net) * L);
    }
  }
}

TEST(Rod, PartlySubmergedCarriesTheBuoyancyOfItsWetVolumeAtItsCentroid) {
  // A rod at 30 deg from vertical with end A 3 m deep: the axis crosses the surface after
  // h = 3 / cos(30 deg) m. The water plane cuts the cylinder obliquely: the wet volume is still
  // A h (as much longer on the deep side as shorter on the other), but its centroid lies off
  // the axis, towards the deep side, by I0 tan / (A h), and along it at h/2 + I0 tan^2 / (2 A h),
  // I0 = pi d^4 / 64. About end A the buoyancy's moment is then
  //   -rho g [A h^2 sin / 2 + I0 sin (1 + tan^2 / 2)]   (y; the rod leans towards +x),
  // the waterplane's restoring moment included. Exact for slices cut by the plane, hence for
  // any number of segments.
  env::Environment env;
  env.water_density = kRho;
  model::Rod rod = horizontalRod(5);
  const double c = std::cos(deg2rad(30.0)), s = std::sin(deg2rad(30.0)), t = s / c, d = 1.2;
  const Vec3 q(s, 0.0, c), rA(0.0, 0.0, -3.0);
  const double wet = 3.0 / c, area = M_PI * d * d / 4.0, m = 500.0 * 10.0, I0 = M_PI * std::pow(d, 4) / 64.0;
  const double buoyancy = kRho * kG * area * wet;
  const double my = -(0.5 * wet * s) * buoyancy - kRho * kG * I0 * s * (1.0 + 0.5 * t * t) + (5.0 * s) * m * kG;
  for (int n : {1, 3, 8}) {
    rod.segments = n;
    core::Vec6 f;
    core::Mat6 mass;
    rod.loads(rA, q, Vec3::Zero(), Vec3::Zero(), env, f, mass);
    EXPECT_NEAR(f[2], buoyancy - m * kG, 1e-9 * buoyancy) << n;
    EXPECT_NEAR(f[4], my, 1e-9 * buoyancy * 10.0) << n;
  }

  // The same from Archimedes directly: the volume below the plane and its centroid, integrated
  // over the cross-section along generators (generator at offset x = R sin(phi) in the tilt
  // plane, chord 2 R cos(phi): wet length h + x tan), a smooth integrand in phi, midpoint rule.
  const double R = 0.5 * d;
  double vol = 0.0, m_axial = 0.0, m_lateral = 0.0;  // volume, first moments along q and across
  const int k = 4000;
  for (int i = 0; i < k; ++i) {
    const double phi = -0.5 * M_PI + (i + 0.5) * M_PI / k;
    const double x = R * std::sin(phi), l = wet + x * t;
    const double dA = 2.0 * R * R * std::cos(phi) * std::cos(phi) * M_PI / k;  // chord x dx
    vol += l * dA, m_axial += 0.5 * l * l * dA, m_lateral += x * l * dA;
  }
  // Centroid a q + b e with e = (c, 0, -s): moment of the vertical force about end A.
  const double lift = kRho * kG * vol;
  const double my_exact = -lift * (m_axial / vol * s + m_lateral / vol * c) + (5.0 * s) * m * kG;
  // The quadrature converges spectrally: round-off level at 4000 points.
  EXPECT_NEAR(my_exact, my, 1e-9 * std::abs(my_exact));
  EXPECT_NEAR(lift, buoyancy, 1e-12 * buoyancy);
}

TEST(Rod, LevelRodHalfUnderWaterCarriesHalfItsVolume) {
  // A level rod whose axis lies in the surface: half of each disk is wet, the buoyancy is
  // rho g V / 2, at mid-length, 4 R / (3 pi) below the axis (no moment from that: it is
  // vertical under the axis). Lowered by R / 2 the wet part of each disk is the segment
  // below a chord R / 2 above its centre: (2 pi / 3 + sqrt(3) / 4) R^2 of pi R^2.
  env::Environment env;
  env.water_density = kRho;
  model::Rod rod = horizontalRod(4);
  const double R = 0.6, L = 10.0, m = 500.0 * L, V = M_PI * R * R * L;
  const Vec3 q(1.0, 0.0, 0.0);
  for (const double depth : {0.0, 0.5 * R}) {
    core::Vec6 f;
    core::Mat6 mass;
    rod.loads(Vec3(-5.0, 0.0, -depth), q, Vec3::Zero(), Vec3::Zero(), env, f, mass);
    const double fraction = depth == 0.0 ? 0.5 : (2.0 * M_PI / 3.0 + std::sqrt(3.0) / 4.0) / M_PI;
    const double lift = kRho * kG * V * fraction;
    EXPECT_NEAR(f[2], lift - m * kG, 1e-9 * lift) << depth;
    // About end A only the moment of a vertical force at mid-length: nothing about the centre.
    const Vec3 moment_centre = f.tail<3>() - (0.5 * L * q).cross(Vec3(f.head<3>()));
    EXPECT_LT(moment_centre.norm(), 1e-9 * lift * L) << depth;
  }
}

TEST(Rod, FreeHorizontalRodReleasedUnderWaterAcceleratesAsNetBuoyancyOverMassPlusAddedMass) {
  // (B - W) / (m + rho V Ca), without turning; the end added mass acts along the axis only.
  for (int n : {1, 4}) {
    system::System sys(rodAlone(horizontalRod(n), kRho));
    VecX x = sys.initialState(), d(x.size());
    sys.rhs(0.0, x, d);
    const double V = M_PI * 1.2 * 1.2 / 4.0 * 10.0, m = 5000.0;
    const double expected = (kRho * V - m) * kG / (m + kRho * V * 0.9);
    EXPECT_NEAR(d[7 + 2], expected, 1e-6 * std::abs(expected));
    EXPECT_LT(d.segment<2>(7).norm(), 1e-9 * std::abs(expected));
    EXPECT_LT(d.segment<3>(10).norm(), 1e-9 * std::abs(expected));
    // And along the way (no drag): after 2 s of RK4 its velocity is a t.
    auto rk4 = solve::makeIntegrator("rk4");
    const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
    double t = 0.0;
    for (int i = 0; i < 200; ++i) rk4->step(f, t, x, 0.01);
    EXPECT_NEAR(x[7 + 2], expected * t, 1e-6 * std::abs(expected * t));
  }
}

TEST(Rod, AloneWithNoLinesItsHeaveOnTheWaterPlaneBoundsTheStepAndStaticsFloatsItAtItsDraft) {
  // A free rod and nothing else (MoorDyn's rod_tests/AddedMass.txt is one): no line bounds the
  // step, so the static solve once stepped at the 1e300 s "nothing limits" estimate and went
  // to an infinite residual. Its own fastest mode is heave on the water plane it has floating
  // flat, k = rho g d L, over its mass and the added mass of its wet share m / (rho V).
  const model::Rod rod = horizontalRod(4);
  const double R = 0.6, L = 10.0, m = 5000.0, V = M_PI * R * R * L;
  system::System sys(rodAlone(rod, kRho));
  const double wet = m / (kRho * V);
  const double omega = std::sqrt(kRho * kG * 2.0 * R * L / (m + 0.9 * kRho * V * wet));
  const auto est = sys.stableTimeStep();
  EXPECT_EQ(est.object, "rod R");
  EXPECT_NEAR(est.dt, 2.0 / omega, 1e-12 * est.dt);
  // Released 50 m down, it rises and floats level: the wet part of each disk is the segment
  // below a chord at height h under the axis, R^2 acos(h / R) - h sqrt(R^2 - h^2) = wet pi R^2
  // (h solved by bisection; h > 0 as the rod is lighter than half its volume of water).
  VecX x = sys.initialState();
  system::StaticsSpec spec;
  spec.tolerance = 1e-6;
  const auto r = solve::solveStatics(sys, x, spec, nullptr);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  double lo = -R, hi = R;
  for (int i = 0; i < 100; ++i) {
    const double h = 0.5 * (lo + hi);
    const double area = R * R * std::acos(h / R) - h * std::sqrt(R * R - h * h);
    (area > wet * M_PI * R * R ? lo : hi) = h;
  }
  const double h = 0.5 * (lo + hi);
  // x holds end A (3) and the rod's orientation (4) first; both ends at the axis height h.
  const Vec3 a = x.segment<3>(0);
  EXPECT_NEAR(a.z(), h, 1e-6) << "a residual of 1e-6 m/s^2 on the heave stiffness k / (m + a) leaves ~1e-7 m";
  EXPECT_NEAR(a.x(), -5.0, 1e-6);  // no horizontal force on a level floating rod
}

TEST(Rod, WaveLoadsAlongTheAxisAreTheDynamicPressureOnTheEnds) {
  // Froude-Krylov along a rod's axis comes from the incident wave's pressure on its end faces
  // (the slices carry it across the axis). Regular waves 2 m high, 12 s, 200 m of water; no
  // drag, CaEnd 0 (so the end hemispheres add nothing).
  env::WaveSpec w;
  w.kind = env::WaveSpec::Kind::Regular;
  w.height = 2.0, w.period = 12.0, w.ramp = 0.0, w.kinematics = env::WaveSpec::Kinematics::Exact;
  env::Environment env;
  env.depth = 200.0;
  env.water_density = kRho;
  env.waves = env::WaveField(w, env.depth, kG);
  const double a = 1.0, omega = 2 * M_PI / 12.0, k = env.waves.waveNumberOf(0), h = env.depth;
  // 1. A vertical column (d 6 m, draft 20 m) through the surface: the vertical force is
  //    rho g A (T + a cosh(k (h - T)) / cosh(k h) cos(w t)) minus its weight, the bottom's
  //    pressure. (Before, its buoyancy measured to the wave surface and a hemisphere's
  //    Froude-Krylov gave about rho g A (T + eta): 1.75x the wave load, e^(k T) = 1.75 at 12 s.)
  model::Rod column;
  column.name = "C";
  column.type = cylinder(6.0, 1000.0, 1.0, 0.0);
  column.kind = model::RodKind::Fixed;
  column.end_a = Vec3(0.0, 0.0, -20.0);
  column.end_b = Vec3(0.0, 0.0, 10.0);
  column.segments = 30;
  const double A = M_PI * 9.0, T = 20.0;
  for (const double t : {0.0, 2.0, 3.0, 5.5, 9.0}) {
    core::Vec6 f;
    core::Mat6 m;
    column.loads(column.end_a, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), env, f, m, t, true);
    const double expected = kRho * kG * A * (T + a * std::cosh(k * (h - T)) / std::cosh(k * h) * std::cos(omega * t)) -
                            1000.0 * 30.0 * kG;
    EXPECT_NEAR(f[2], expected, 1e-9 * kRho * kG * A * T) << "t " << t;
  }
  // 2. A horizontal rod 10 m long, 40 m down, along the waves: the end faces' pressure
  //    difference is rho V a_x at its centre times sin(k L / 2) / (k L / 2) (0.9968 here: the
  //    long-wave limit rho V a_x is (k L)^2 / 24 off), exactly.
  model::Rod bar = horizontalRod(4);
  bar.type.CaEnd = 0.0;
  bar.end_a = Vec3(-5.0, 0.0, -40.0), bar.end_b = Vec3(5.0, 0.0, -40.0);
  const double V = M_PI * 0.36 * 10.0;
  for (const double t : {0.0, 2.0, 3.0, 5.5}) {
    core::Vec6 f, still;
    core::Mat6 m;
    bar.loads(bar.end_a, Vec3::UnitX(), Vec3::Zero(), Vec3::Zero(), env, f, m, t, true);
    bar.loads(bar.end_a, Vec3::UnitX(), Vec3::Zero(), Vec3::Zero(), env, still, m, t, false);
    Vec3 u, acc;
    env.waves.kinematics(Vec3(0.0, 0.0, -40.0), t, u, acc);
    const double amp = kRho * V * a * omega * omega * std::exp(-k * 40.0);
    const double finite = std::sin(5.0 * k) / (5.0 * k);
    EXPECT_NEAR(f[0] - still[0], kRho * V * acc.x() * finite, 1e-9 * amp) << "t " << t;
  }
}

TEST(Rod, PinnedRodHangsAtTheAngleOfAConstantAcceleration) {
  // A rod pinned to a platform towed with constant acceleration a hangs, in the platform's
  // frame, along g_eff = (-a, 0, -g): at atan(-a/g) from the vertical (air: no water loads).
  const double a = 2.5, L = 6.0;
  const double theta = std::atan(-a / kG);  // rotation about y from hanging straight down
  auto scene = [&](double start_angle) {
    model::Rod rod;
    rod.name = "P";
    rod.type = cylinder(0.3, 80.0, 0.0, 0.0);
    rod.kind = model::RodKind::Pinned;
    rod.platform = 0;
    rod.end_a = Vec3(0.0, 0.0, 10.0);
    // Hanging down is (0, 0, -1); turned about y by `start_angle` it is (-sin, 0, -cos).
    rod.end_b = rod.end_a + L * Vec3(-std::sin(start_angle), 0.0, -std::cos(start_angle));
    rod.segments = 4;
    system::FarmSpec s = rodAlone(rod, 0.0);
    model::Platform pf;
    pf.name = "tug";
    pf.motion.kind = model::Motion::Kind::Tow;
    pf.motion.acceleration[0] = a;
    s.platforms.push_back(pf);
    return s;
  };
  auto angleOf = [](const system::System& sys) {
    const Vec3 q = sys.rodPose(0).rotation.col(2);
    return std::atan2(-q.x(), -q.z());
  };
  auto rk4 = solve::makeIntegrator("rk4");
  {
    // Started at the angle it stays there (a relative equilibrium).
    system::System sys(scene(-theta));
    VecX x = sys.initialState(), d(x.size());
    const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
    double t = 0.0, worst = 0.0;
    while (t < 20.0) {
      rk4->step(f, t, x, 0.005);
      sys.rhs(t, x, d);
      worst = std::max(worst, std::abs(angleOf(sys) - (-theta)));
    }
    EXPECT_LT(worst, 1e-3);
    // The tug carries the rod through its pin: -m (a, 0, g) at the pin, no moment of its own
    // (to 1e-3 of the weight: the angle's own drift above).
    const double m = 80.0 * L;
    const core::Vec6 expected = core::wrench(Vec3(-m * a, 0.0, -m * kG), sys.rodPose(0).position - sys.platforms()[0].pose(t).position);
    EXPECT_NEAR((sys.platformMooringLoad(0, t) - expected).norm(), 0.0, 1e-3 * m * kG)
        << sys.platformMooringLoad(0, t).transpose() << " against " << expected.transpose();
  }
  {
    // Started hanging straight down it swings about the angle: the mean of its extremes is it.
    system::System sys(scene(0.0));
    VecX x = sys.initialState(), d(x.size());
    const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { sys.rhs(t, s, ds); };
    double t = 0.0, lo = 1e9, hi = -1e9;
    while (t < 20.0) {
      rk4->step(f, t, x, 0.005);
      sys.rhs(t, x, d);
      lo = std::min(lo, angleOf(sys));
      hi = std::max(hi, angleOf(sys));
    }
    EXPECT_NEAR(0.5 * (lo + hi), -theta, 1e-3);
    EXPECT_NEAR(hi - lo, 2.0 * std::abs(theta), 2e-3);  // it really swings, over twice the angle
  }
}

TEST(Rod, PinnedToAFreeBodyPassesEqualAndOppositeForces) {
  // A free body with a rod pinned to it, spinning and swinging in empty space: no external
  // force, so the total momentum rate m_b a_b + m_r a_c(rod) is zero, whatever the pin does.
  model::Rod rod;
  rod.name = "P";
  rod.type = cylinder(0.4, 120.0, 0.0, 0.0);
  rod.kind = model::RodKind::Pinned;
  rod.body = 0;
  rod.end_a = Vec3(1.0, 0.5, -0.5);
  rod.end_b = Vec3(4.0, 1.0, -3.0);
  rod.segments = 3;
  system::FarmSpec s = rodAlone(rod, 0.0);
  s.environment.gravity = 0.0;
  model::Body b;
  b.name = "B";
  b.mass = 900.0;
  b.cg = Vec3(0.2, -0.1, 0.3);
  b.inertia = Vec3(300.0, 500.0, 400.0);
  s.bodies.push_back(b);
  system::System sys(s);
  VecX x = sys.initialState(), d(x.size());
  x.segment<3>(7) = Vec3(0.1, -0.2, 0.3);
  x.segment<3>(10) = Vec3(0.3, -0.5, 0.2);    // body spin
  x.segment<3>(13 + 4) = Vec3(-0.8, 0.4, 1.1);  // rod spin about the pin
  sys.rhs(0.0, x, d);
  const model::Pose& pb = sys.bodyPose(0);
  const model::Pose& pr = sys.rodPose(0);
  const Vec3 cb = pb.rotation * b.cg;
  const Vec3 ab = pb.accel + pb.alpha.cross(cb) + pb.omega.cross(pb.omega.cross(cb));
  const Vec3 cr = 0.5 * rod.length() * pr.rotation.col(2);
  const Vec3 ar = pr.accel + pr.alpha.cross(cr) + pr.omega.cross(pr.omega.cross(cr));
  const Vec3 rate = b.mass * ab + rod.mass() * ar;
  EXPECT_LT(rate.norm(), 1e-9 * rod.mass() * ar.norm());
  EXPECT_GT(ar.norm(), 0.1);  // the rod does accelerate
}

TEST(Rod, FixedToABodyAddsItsBuoyancyWeightAndMass) {
  // A vertical rod fixed to a body, released under water: the pair heaves as one rigid body,
  // (rho V - m_b - m_r) g / (m_b + m_r + end added mass), the rod's transverse added mass not
  // entering a vertical motion.
  const system::FarmSpec s = rodOnBody(Vec3(0.0, 0.0, -2.0));
  system::System sys(s);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const double V = M_PI * 4.0 / 4.0 * 4.0, mr = 1500.0 * 4.0;
  const double ends = 2.0 * kRho * 0.7 * M_PI * 8.0 / 12.0;
  const double expected = (kRho * V - 4000.0 - mr) * kG / (4000.0 + mr + ends);
  EXPECT_NEAR(d[7 + 2], expected, 1e-9 * std::abs(expected));
  EXPECT_LT(d.segment<3>(10).norm(), 1e-9);
  EXPECT_NEAR(sys.rodLoad(0)[2], (kRho * V - mr) * kG, 1e-6);  // what the rod itself carries
}

TEST(Rod, ABodyWithNoMassOfItsOwnTakesItFromItsRods) {
  // The body above with mass 0 and inertia 0 (MoorDyn's decks give `Mass 0` when the rods
  // carry everything; moorfarm once refused them): it heaves as its rod alone,
  // (rho V - m_r) g / (m_r + end added mass), and does not turn. With no rod to carry them the
  // zeros are refused, naming the body.
  system::FarmSpec s = rodOnBody(Vec3(0.0, 0.0, -2.0));
  s.bodies[0].mass = 0.0;
  s.bodies[0].inertia = Vec3::Zero();
  system::System sys(s);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const double V = M_PI * 4.0 / 4.0 * 4.0, mr = 1500.0 * 4.0;
  const double ends = 2.0 * kRho * 0.7 * M_PI * 8.0 / 12.0;
  const double expected = (kRho * V - mr) * kG / (mr + ends);
  EXPECT_NEAR(d[7 + 2], expected, 1e-9 * std::abs(expected));
  EXPECT_LT(d.segment<3>(10).norm(), 1e-9);
  EXPECT_EQ(sys.bodyMass(0), mr);
  s.rods.clear();
  s.points.clear();
  try {
    system::System empty(s);
    ADD_FAILURE() << "a body with no mass and nothing to carry it was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body W: its mass and inertia are zero"), std::string::npos) << e.what();
  }
}

TEST(Rod, AFreeRodWithNoMassIsRefused) {
  // mass_per_length 0 is for members whose body carries the structure (configs/oc4_members);
  // a free rod with none would have a singular mass matrix in air.
  model::Rod r = horizontalRod(2);
  r.type.mass_per_length = 0.0;
  try {
    system::System sys(rodAlone(r, kRho));
    ADD_FAILURE() << "a free rod with no mass was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rod R: a free or pinned rod needs a mass"), std::string::npos) << e.what();
  }
}

TEST(Rod, TurningWithItsBodyCarriesItsAddedMassRoundTheCircle) {
  // A vertical rod fixed to a body at 3 m from its reference, the pair spinning about the
  // vertical at w, under water without gravity or drag. The water reacts to every slice's whole
  // acceleration, its centripetal part included, so the rod swings round with its mass plus its
  // transverse added mass a L = rho Ca V; with nothing outside, the pair turns about its
  // centre of that mass and the reference accelerates towards it:
  //   a_x = w^2 R (m_r + a L) / (m_b + m_r + a L).
  // Counting only the structural mass would give m_r in the numerator: a third of it here.
  // The rod stands centred on the reference's level: no moment arm in z.
  system::FarmSpec s = rodOnBody(Vec3(3.0, 0.0, -2.0));
  s.environment.gravity = 0.0;
  system::System sys(s);
  VecX x = sys.initialState(), d(x.size());
  const double w = 0.4, R = 3.0;
  x[10 + 2] = w;  // body angular velocity about z
  sys.rhs(0.0, x, d);
  const double mr = 1500.0 * 4.0, aL = kRho * 1.0 * M_PI * 4.0 / 4.0 * 4.0;
  const double expected = w * w * R * (mr + aL) / (4000.0 + mr + aL);
  EXPECT_NEAR(d[7], expected, 1e-12 * expected);
  EXPECT_LT(d.segment<2>(8).norm(), 1e-12 * expected);   // no y or z acceleration
  EXPECT_LT(d.segment<3>(10).norm(), 1e-12 * expected);  // nor angular
}

namespace {

/// A buoyant horizontal rod held at 20 m depth by two vertical taut lines from its ends.
const char* kTetheredRod = R"(environment: {depth: 60, water_density: 1025, seabed: {stiffness: 0, damping: 0}}
rod_types:
  buoy: {diameter: 1.0, mass_per_length: 300, Ca: 1.0}
line_types:
  tether: {diameter: 0.02, mass_per_length: 1.0, EA: 1.0e6}
rods:
  R: {type: buoy, attachment: free, end_a: [-5, 0, -20.0], end_b: [5, 0, -20.0], segments: 5}
points:
  AA: {type: fixed, position: [-5, 0, -60]}
  AB: {type: fixed, position: [5, 0, -60]}
lines:
  LA: {type: tether, length: 39.5, segments: 10, end_a: AA, end_b: R.A}
  LB: {type: tether, length: 39.5, segments: 10, end_a: AB, end_b: R.B}
solver: {scheme: rk4, duration: 0}
statics: {tolerance: 1.0e-7}
)";

/// Times of upward zero crossings of s(t) - mean, by linear interpolation.
double meanPeriod(const std::vector<double>& t, const std::vector<double>& s) {
  double mean = 0.0;
  for (double v : s) mean += v / s.size();
  std::vector<double> up;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i - 1] - mean < 0.0 && s[i] - mean >= 0.0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (mean - s[i - 1]) / (s[i] - s[i - 1]));
  return up.size() < 2 ? NAN : (up.back() - up.front()) / (up.size() - 1);
}

}  // namespace

TEST(Rod, TetheredBuoySettlesWhereBuoyancyWeightAndTensionBalanceAndOscillatesAtTheoreticalPeriods) {
  const auto spec = io::readFarm(testfarms::writeTmp("tethered.yaml", kTetheredRod));
  system::System sys(spec);
  VecX x = sys.initialState();
  solve::solveStatics(sys, x, spec.statics, nullptr);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double L = 10.0, dia = 1.0, m = 300.0 * L, V = M_PI * dia * dia / 4.0 * L;
  const double net = (kRho * V - m) * kG;  // what the two tethers hold
  const int la = 0, lb = 1;
  EXPECT_NEAR(sys.endTension(la, true) + sys.endTension(lb, true), net, 1e-5 * net);
  // Each tether stretches by (T_top L0 - w_wet L0^2 / 2) / EA below the rod.
  const double L0 = 39.5, EA = 1.0e6, w_wet = (1.0 - kRho * M_PI * 0.0001) * kG;
  const double z = -60.0 + L0 + (0.5 * net * L0 - 0.5 * w_wet * L0 * L0) / EA;
  EXPECT_NEAR(sys.rodPose(0).position.z(), z, 1e-4);  // lumped vs continuous stretch: ~3e-5 m
  EXPECT_NEAR(sys.rodPose(0).rotation.col(2).z(), 0.0, 1e-6);  // level

  // Free oscillations: heave (both ends up 5 cm) and pitch (ends +-5 cm), from rest.
  const double k = EA / L0, ml = 1.0 * L0;  // each tether: stiffness and mass (a third moves)
  const double heave = 2.0 * M_PI * std::sqrt((m + kRho * V * 1.0 + 2.0 * ml / 3.0) / (2.0 * k));
  const double J = m * (L * L / 12.0 + dia * dia / 16.0) + kRho * V * L * L / 12.0 + 2.0 * ml / 3.0 * 0.25 * L * L;
  const double pitch = 2.0 * M_PI * std::sqrt(J / (2.0 * k * 0.25 * L * L));
  auto rk4 = solve::makeIntegrator("rk4");
  for (const bool pitching : {false, true}) {
    system::System s2(spec);
    VecX y = x;
    const int o = 2 * 3 * 9 * 2;  // after the two lines' internal nodes (9 each, pos + vel)
    const Vec3 rA = y.segment<3>(o);
    const Mat3 R = Eigen::Quaterniond(y[o + 3], y[o + 4], y[o + 5], y[o + 6]).toRotationMatrix();
    const Vec3 centre = rA + 0.5 * L * R.col(2);
    if (pitching) {
      const Mat3 tilt = Eigen::AngleAxisd(0.01, Vec3::UnitY()).toRotationMatrix();  // 5 cm at the ends
      const Mat3 R2 = tilt * R;
      y.segment<3>(o) = centre - 0.5 * L * R2.col(2);
      const Eigen::Quaterniond q(R2);
      y[o + 3] = q.w(), y[o + 4] = q.x(), y[o + 5] = q.y(), y[o + 6] = q.z();
    } else {
      y[o + 2] += 0.05;
    }
    const solve::RhsFn f = [&](double t, const VecX& s, VecX& ds) { s2.rhs(t, s, ds); };
    std::vector<double> ts, sig;
    double t = 0.0;
    while (t < 12.0) {
      rk4->step(f, t, y, 0.002);
      const Mat3 Rt = Eigen::Quaterniond(y[o + 3], y[o + 4], y[o + 5], y[o + 6]).normalized().toRotationMatrix();
      ts.push_back(t);
      sig.push_back(pitching ? Rt.col(2).z() : y[o + 2]);
    }
    const double measured = meanPeriod(ts, sig), theory = pitching ? pitch : heave;
    EXPECT_NEAR(measured, theory, 0.02 * theory) << (pitching ? "pitch" : "heave");
    std::printf("tethered rod %s period: %.4f s (theory %.4f s)\n", pitching ? "pitch" : "heave", measured, theory);
  }
}

TEST(Rod, YamlRodsInTemplatesAndAtFarmLevelBuildAndRun) {
  const char* text = R"(environment: {depth: 100}
rod_types:
  col: {diameter: 2.0, mass_per_length: 2000, Cd: 0.8, Ca: 1.0, CdEnd: 0.6, CaEnd: 0.6}
line_types:
  wire: {diameter: 0.05, mass_per_length: 10, EA: 1.0e8, BA: -0.5, Cd: 1.2, Ca: 1.0}
templates:
  spar:
    motion: {type: harmonic, amplitude: [1, 0, 0, 0, 0, 0], period: [20, 0, 0, 0, 0, 0]}
    rods:
      C: {type: col, attachment: coupled, end_a: [0, 0, -10], end_b: [0, 0, 0], segments: 4}
      P: {type: col, attachment: pinned, end_a: [0, 0, -10], end_b: [0, 5, -14], segments: 2}
    points:
      A: {type: fixed, position: [60, 0, -100]}
    lines:
      L: {type: wire, length: 110, segments: 10, end_a: A, end_b: C.A}
layout:
  - {name: S1, template: spar}
rods:
  F: {type: col, attachment: free, end_a: [20, 20, -30], end_b: [20, 24, -30], segments: 3}
points:
  A2: {type: fixed, position: [20, 20, -100]}
lines:
  L2: {type: wire, length: 71, segments: 8, end_a: A2, end_b: F.A}
solver: {duration: 2}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("rods.yaml", text));
  ASSERT_EQ(spec.rods.size(), 3u);
  EXPECT_EQ(spec.rods[0].name, "S1.C");
  EXPECT_EQ(spec.rods[0].kind, model::RodKind::Coupled);
  EXPECT_EQ(spec.rods[1].kind, model::RodKind::Pinned);
  EXPECT_EQ(spec.rods[1].platform, 0);
  EXPECT_EQ(spec.rods[2].kind, model::RodKind::Free);
  system::System sys(spec);
  VecX x = sys.initialState();
  auto integ = solve::makeIntegrator("rk2");
  const double dt = solve::chooseTimeStep(spec.solver, sys, false).dt;
  struct : solve::Observer {
    void record(double, const system::System&) override {}
  } quiet;
  solve::runDynamics(sys, x, *integ, dt, 2.0, 100, quiet);
  EXPECT_TRUE(x.allFinite());
  EXPECT_GT(sys.endTension(0, true), 0.0);
}

namespace {

// A cantilever (finding 6 of "Trust at the extremes"): a 10 m line with EI = 1e7 N m^2 and
// 100 kg/m, in air, clamped to the end of a fixed horizontal rod and free at its tip (a
// massless free point). Small-deflection closed form of the tip: w L^4 / (8 EI) = 122.58 mm.
const char* kCantilever = R"(
environment: {depth: 50.0, water_density: 0}
rod_types: {stub: {diameter: 0.2, mass_per_length: 10.0}}
line_types: {beam: {diameter: 0.05, mass_per_length: 100.0, EA: 1.0e10, EI: 1.0e7, BA: -1.0}}
rods: {R: {type: stub, attachment: fixed, end_a: [-1, 0, 0], end_b: [0, 0, 0], segments: 1}}
points: {tip: {type: free, position: [10, 0, 0]}}
lines: {L: {type: beam, length: 10.0, segments: 20, end_a: R.B, end_b: tip}}
solver: {duration: 0}
statics: {tolerance: 1.0e-6, max_iterations: 4000000}
)";

/// The cantilever at rest (statics, then one evaluation for the read-outs).
struct Cantilever {
  system::FarmSpec spec;
  std::unique_ptr<system::System> sys;
  explicit Cantilever(const std::vector<std::string>& overrides = {}) {
    spec = io::readFarm(testfarms::writeTmp("cantilever.yaml", kCantilever), overrides);
    sys = std::make_unique<system::System>(spec);
    VecX x = sys->initialState();
    EXPECT_TRUE(solve::solveStatics(*sys, x, spec.statics, nullptr).converged);
    VecX d(x.size());
    sys->rhs(0.0, x, d);
  }
  double tipDrop() const { return -sys->pointPosition(static_cast<int>(spec.points.size()) - 1).z(); }
};

}  // namespace

TEST(Rod, LineWithBendingStiffnessIsClampedToARodEnd) {
  // The clamp holds the end segment along the rod's axis: the tip sags as the closed form, to
  // the lumped beam's discretisation (20 segments: 0.3 % measured against 40 and 80) and the
  // geometric nonlinearity of a 1.2 % deflection (1e-4): 1 % is the test.
  const double closed = 100.0 * 9.80665 * std::pow(10.0, 4) / (8.0 * 1.0e7);
  EXPECT_NEAR(Cantilever().tipDrop(), closed, 0.01 * closed);
  // Pinned instead, the line hangs from the rod end (the finding: tip 9.9 m down, not 0.12 m).
  EXPECT_GT(Cantilever({"lines.L.rod_ends=pinned"}).tipDrop(), 9.0);
}

TEST(Rod, ClampedBeamPutsItsWeightAndMomentOnTheRod) {
  // At rest the beam's whole weight W = w g L hangs on the rod end B, with the moment W L / 2
  // (its centre of weight half a length out, less the tip's 1 % sag): about the rod's end A,
  // 1 m behind B, the lines' moment is W (1 + L / 2 - ...) about -y. The rod's own weight adds
  // w_rod g (1 m)(0.5 m). Checked to 1 % (the sag shortens the lever by ~0.1 %).
  const Cantilever c;
  const double g = 9.80665, W = 100.0 * g * 10.0, own = 10.0 * g * 1.0;
  const core::Vec6 load = c.sys->rodLoad(0);
  EXPECT_NEAR(load[2], -(W + own), 1e-3 * W);
  const double expected_my = W * (1.0 + 5.0) + own * 0.5;  // -z force at +x arms: +y moment
  EXPECT_NEAR(load[4], expected_my, 0.01 * expected_my);
}

namespace {

// A simply supported 10 m beam (EI 1e7 N m^2, 100 kg/m, in air, pinned at both ends at the same
// height), as one line of 20 segments, or as two of 10 joined at mid-span by a joint: a rod of
// 0 segments (MoorDyn's zero-length rod).
const char* kJointBeam = R"(
environment: {depth: 50.0, water_density: 0}
rod_types: {conn: {diameter: 0.1, mass_per_length: 1.0}}
line_types: {beam: {diameter: 0.05, mass_per_length: 100.0, EA: 1.0e8, EI: 1.0e7, BA: -1.0}}
points: {P1: {type: fixed, position: [0, 0, 0]}, P2: {type: fixed, position: [10, 0, 0]}}
rods: {J: {type: conn, attachment: free, end_a: [5, 0, 0], end_b: [5, 0, 0], segments: 0}}
lines:
  L1: {type: beam, length: 5.0, segments: 10, end_a: P1, end_b: J.A}
  L2: {type: beam, length: 5.0, segments: 10, end_a: J.B, end_b: P2}
solver: {duration: 0}
statics: {tolerance: 1.0e-6, max_iterations: 4000000}
)";

const char* kWholeBeam = R"(
environment: {depth: 50.0, water_density: 0}
line_types: {beam: {diameter: 0.05, mass_per_length: 100.0, EA: 1.0e8, EI: 1.0e7, BA: -1.0}}
points: {P1: {type: fixed, position: [0, 0, 0]}, P2: {type: fixed, position: [10, 0, 0]}}
lines: {L: {type: beam, length: 10.0, segments: 20, end_a: P1, end_b: P2}}
solver: {duration: 0}
statics: {tolerance: 1.0e-6, max_iterations: 4000000}
)";

/// The beam at rest: its node positions, ends included, in order along it (the joint once).
std::vector<Vec3> beamAtRest(const char* yaml, const std::vector<std::string>& overrides = {}) {
  const auto spec = io::readFarm(testfarms::writeTmp("beam.yaml", yaml), overrides);
  system::System sys(spec);
  VecX x = sys.initialState();
  EXPECT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  std::vector<Vec3> nodes;  // as the last evaluation left them
  for (std::size_t k = 0; k < sys.lines().size(); ++k)
    for (int i = k > 0 ? 1 : 0; i <= sys.lines()[k].segments(); ++i) nodes.push_back(sys.lines()[k].nodePosition(i));
  return nodes;
}

}  // namespace

namespace {

// MoorDyn's beam checks (its tests/beam.cpp on BeamSimplySupported.txt and BeamCantilevered.txt),
// on farms of ours with those decks' numbers: a 10 m pipe of 19 segments, EI 1e7 N m^2,
// 100 kg/m, 10 m above 10 m of water (in air), at rest. Every node against the closed form of
// the small-deflection beam under its uniform weight p = w g.
constexpr double kBeamL = 10.0, kBeamEI = 1.0e7, kBeamP = 100.0 * 9.80665;

const char* kSimplySupported = R"(
environment: {depth: 10.0}
line_types: {beam: {diameter: 0.25, mass_per_length: 100.0, EA: 1.5e9, EI: 1.0e7, BA: -1.0, Cd: 0.0, Ca: 0.0, CdAx: 0.1, CaAx: 0.0}}
points: {P1: {type: fixed, position: [0, 0, 10]}, P2: {type: fixed, position: [10, 0, 10]}}
lines: {L: {type: beam, length: 10.0, segments: 19, end_a: P1, end_b: P2}}
solver: {duration: 0}
statics: {tolerance: 1.0e-6, max_iterations: 4000000}
)";

const char* kCantileverDeck = R"(
environment: {depth: 10.0}
rod_types: {cantilever: {diameter: 0.25, mass_per_length: 100.0, Cd: 0.0, Ca: 0.0, CdEnd: 0.0, CaEnd: 0.0}}
line_types: {beam: {diameter: 0.05, mass_per_length: 100.0, EA: 1.5e9, EI: 1.0e7, BA: -1.0, Cd: 0.0, Ca: 0.0, CdAx: 0.1, CaAx: 0.0}}
rods: {R: {type: cantilever, attachment: fixed, end_a: [-10, 0, 10], end_b: [0, 0, 10], segments: 1}}
points: {tip: {type: free, position: [10, 0, 9.9]}}
lines: {L: {type: beam, length: 10.0, segments: 19, end_a: R.B, end_b: tip}}
solver: {duration: 0}
statics: {tolerance: 1.0e-6, max_iterations: 4000000}
)";

/// The worst error of the nodes' heights against a closed-form deflection w(x) (downward
/// positive), relative to the largest deflection, printed node by node.
double worstProfileError(const std::vector<Vec3>& nodes, double (*w)(double), const char* what) {
  double w_max = 0.0, worst = 0.0;
  for (const Vec3& n : nodes) w_max = std::max(w_max, std::abs(w(n.x())));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double drop = 10.0 - nodes[i].z(), exact = w(nodes[i].x());
    worst = std::max(worst, std::abs(drop - exact) / w_max);
    std::printf("%s node %2zu: x %.4f m, drop %.4f mm, closed form %.4f mm\n", what, i, nodes[i].x(), 1e3 * drop,
                1e3 * exact);
  }
  return worst;
}

double simplySupported(double x) {
  const double L = kBeamL;
  return kBeamP * x * (L * L * L - 2.0 * x * x * L + x * x * x) / (24.0 * kBeamEI);
}

double cantilevered(double x) {
  const double L = kBeamL;
  return kBeamP * x * x * (6.0 * L * L - 4.0 * x * L + x * x) / (24.0 * kBeamEI);
}

}  // namespace

TEST(Rod, MoorDynsSimplySupportedBeamMatchesItsClosedFormNodeByNode) {
  // MoorDyn checks each node within 50 % of the closed form (its TOL). Here every node is
  // within 0.39 % of the largest deflection (measured; 0.22 % with an EA 1000 times lower: the
  // lumped beam's discretisation alone, ~ (pi / 19)^2 / 12 = 0.23 %, the rest the cable action
  // of a beam whose ends are held 10 m apart), and the ends exactly: 1 % is the test.
  const auto nodes = beamAtRest(kSimplySupported);
  EXPECT_EQ(nodes.front().z(), 10.0);
  EXPECT_EQ(nodes.back().z(), 10.0);
  EXPECT_LT(worstProfileError(nodes, simplySupported, "simply supported"), 0.01);
}

TEST(Rod, MoorDynsCantileverMatchesItsClosedFormNodeByNode) {
  // The same pipe clamped to the end of a fixed rod, its tip free: every node as the closed
  // form (MoorDyn's bound 50 %), within 0.28 % of the tip's deflection (measured: the lumped
  // beam's discretisation, a free tip has no cable action): 1 % is the test.
  const auto nodes = beamAtRest(kCantileverDeck);
  EXPECT_LT(worstProfileError(nodes, cantilevered, "cantilever"), 0.01);
}

TEST(Rod, AJointOfZeroLengthCarriesBendingAsTheLineWould) {
  // The joint's axis balances the clamps of the two halves at it, so the bending passes
  // through: the beam sags as the whole line does (both 21 nodes along it, at the same places),
  // to the difference of the discrete bending energy at the middle node, (EI / l0)(1 - cos phi)
  // against two clamps (2 EI / l0)(1 - cos phi / 2), equal to order phi^4: at a 13 mm sag
  // over 0.5 m segments, 1e-6 of the sag is the test (measured: within it). Pinned at the joint
  // (rod_ends: pinned), the halves meet at a hinge held up only by their stretch: the middle
  // sinks 14 times as far (0.18 m).
  const auto joined = beamAtRest(kJointBeam), whole = beamAtRest(kWholeBeam);
  ASSERT_EQ(joined.size(), whole.size());
  const double sag = -whole[10].z();
  // The closed form 5 w L^4 / (384 EI) = 12.77 mm, less what the line's stretch carries as a
  // string between the pins (EA 1e8: a few per cent).
  const double closed = 5.0 * 100.0 * 9.80665 * std::pow(10.0, 4) / (384.0 * 1.0e7);
  EXPECT_GT(sag, 0.8 * closed);
  EXPECT_LT(sag, 1.01 * closed);
  for (std::size_t i = 0; i < whole.size(); ++i)
    EXPECT_NEAR((joined[i] - whole[i]).norm(), 0.0, 1e-6 * sag) << "node " << i;
  const auto folded = beamAtRest(kJointBeam, {"lines.L1.rod_ends=pinned", "lines.L2.rod_ends=pinned"});
  EXPECT_GT(-folded[10].z(), 10.0 * sag);
  // One segment a side: the joint's axis from the far ends of the two one-segment lines (no
  // internal node), against the whole line of two segments, its one internal node bending.
  const auto joined1 = beamAtRest(kJointBeam, {"lines.L1.segments=1", "lines.L2.segments=1"});
  const auto whole1 = beamAtRest(kWholeBeam, {"lines.L.segments=2"});
  ASSERT_EQ(joined1.size(), 3u);
  ASSERT_EQ(whole1.size(), 3u);
  const double sag1 = -whole1[1].z();
  EXPECT_GT(sag1, 0.0);
  // The segments meet at phi = 6.1e-3 rad here, where the two bending energies differ by
  // phi^2 / 16 = 2.3e-6 of themselves: 1e-5 of the 15 mm sag (measured 4.8e-6).
  EXPECT_NEAR((joined1[1] - whole1[1]).norm(), 0.0, 1e-5 * sag1);
}

TEST(Rod, AJointLeftWithOneLineAfterAFailureLetsItSwingFree) {
  // The beam's right half lets go of the joint at 0.5 s: the left half, stiff (EI 1e7 over
  // 5 m), is a bar pinned at P1 whose other end, the joint, is free. The joint's axis is then
  // the left half's own end segment, so it passes no moment: the bar swings down about P1 at
  // its length and, in vacuum with little damping, up to nearly level on the other side
  // (a stale axis or a clamp to the lost half would hold it or twist it).
  const auto spec = io::readFarm(testfarms::writeTmp("beam.yaml", kJointBeam),
                                 {"failures=[{point: J, lines: [L2], time: 0.5}]", "solver.duration=3"});
  system::System sys(spec);
  VecX x = sys.initialState();
  ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  struct JointPath : solve::Observer {
    double far = 0.0, lowest = 0.0, highest_far = -1e9, radius_off = 0.0;
    void record(double, const system::System& sys) override {
      const Vec3 j = sys.pointPosition(0);  // J, the joint (the farm's first point)
      radius_off = std::max(radius_off, std::abs(j.norm() - 5.0));
      lowest = std::min(lowest, j.z());
      if (j.x() < -4.0) highest_far = std::max(highest_far, j.z());
      far = std::min(far, j.x());
    }
  } path;
  auto rk2 = solve::makeIntegrator("rk2");
  const double dt = solve::chooseTimeStep(spec.solver, sys, false, &x).dt;
  solve::runDynamics(sys, x, *rk2, dt, 3.0, 1000, path);
  ASSERT_EQ(sys.points()[0].name, "J");
  EXPECT_LT(path.radius_off, 0.01);  // the bar keeps its 5 m (its sag and stretch: millimetres)
  EXPECT_LT(path.lowest, -4.9);      // through the bottom
  EXPECT_LT(path.far, -4.9);         // to the far side
  EXPECT_GT(path.highest_far, -0.5);  // nearly level there: no moment held it back
}

TEST(RodError, AJointHasItsEndsAtOnePlaceAndIsFree) {
  auto error = [](const std::vector<std::string>& o) {
    try {
      io::readFarm(testfarms::writeTmp("beam.yaml", kJointBeam), o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string m = error({"rods.J.end_b=[5, 0, 1]"});
  EXPECT_NE(m.find("rods.J.end_b: a rod of 0 segments is a joint: end_b must be end_a"), std::string::npos) << m;
  m = error({"rods.J.attachment=fixed"});
  EXPECT_NE(m.find("rods.J.attachment: a rod of 0 segments is a joint between lines: its attachment must be free"),
            std::string::npos) << m;
  m = error({"points.J={type: free, position: [0, 0, -1]}"});
  EXPECT_NE(m.find("a point named 'J' exists already"), std::string::npos) << m;
}

TEST(Rod, PinnedBuoyantRodsSwingUpAsInvertedPendulums) {
  // MoorDyn's RodPinnedFloating check (tests/rods.cpp), on a farm of ours with its numbers:
  // two 1 m rods (0.25 m wide, 10 kg/m, 49.1 kg/m of water displaced, no drag or added mass)
  // pinned at one end 5 m down, lying level along x and along y. Buoyancy swings each up like
  // an inverted pendulum from rest, over the vertical to level on the other side and back:
  // after 10 s their far end is above the pinned one (MoorDyn's check), and more: it stays at
  // or above it throughout, rises to straight above it, and passes there at the angular speed
  // the energy gives, sqrt(2 (rho A - w) g L (L / 2) / I), I = w L (L^2 / 3 + d^2 / 16) about
  // the pin (a solid cylinder).
  const char* farm = R"(
environment: {depth: 10, water_density: 1000}
rod_types:
  rod: {diameter: 0.25, mass_per_length: 10.0}
rods:
  R1: {type: rod, attachment: pinned, end_a: [0, 0, -5], end_b: [1, 0, -5], segments: 1}
  R2: {type: rod, attachment: pinned, end_a: [0, 0, -5], end_b: [0, 1, -5], segments: 1}
statics: {enabled: false}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("pinned_floating.yaml", farm));
  system::System sys(spec);
  VecX x = sys.initialState();
  const double d = 0.25, w = 10.0, L = 1.0, g = 9.80665;
  const double lift = (1000.0 * 0.25 * kPi * d * d - w) * g * L, inertia = w * L * (L * L / 3.0 + d * d / 16.0);
  const double omega_top = std::sqrt(2.0 * lift * 0.5 * L / inertia);
  struct Swing : solve::Observer {
    double lowest[2] = {1e9, 1e9}, highest[2] = {-1e9, -1e9}, fastest[2] = {0, 0}, last[2] = {0, 0};
    void record(double, const system::System& s) override {
      for (int r = 0; r < 2; ++r) {
        const double rise = s.rodEnd(r, true).z() - s.rodEnd(r, false).z();
        lowest[r] = std::min(lowest[r], rise), highest[r] = std::max(highest[r], rise), last[r] = rise;
        fastest[r] = std::max(fastest[r], s.rodPose(r).omega.norm());
      }
    }
  } swing;
  auto rk2 = solve::makeIntegrator("rk2");  // the deck's scheme; 0.1 ms (its dtM is 10 us): w dt = 1e-3
  solve::runDynamics(sys, x, *rk2, 1e-4, 10.0, 1, swing);
  for (int r = 0; r < 2; ++r) {
    EXPECT_GT(swing.last[r], 0.0) << "rod " << r + 1 << ": the far end above the pinned one after 10 s";
    // Never below level: at its turning points the rod is level, rk2's energy error over the
    // ten swings takes it 5e-9 m under; 1e-6 m is far above that and far below a sinking rod.
    EXPECT_GT(swing.lowest[r], -1e-6) << "never below level";
    EXPECT_NEAR(swing.highest[r], L, 1e-6) << "straight up at the top of its swing";
    // Recorded every step (w dt = 1e-3 from the top): the largest speed seen within 1e-6.
    EXPECT_NEAR(swing.fastest[r], omega_top, 1e-5 * omega_top);
  }
  std::printf("pinned rods: top speed %.8g and %.8g rad/s, energy's %.8g\n", swing.fastest[0], swing.fastest[1], omega_top);
}

TEST(Rod, MoorDynsBuoyantRodRisesAtNetBuoyancyOverMassAndAddedMassAtEveryNode) {
  // MoorDyn's added_mass check (tests/rods.cpp on its rod_tests/AddedMass.txt), on a farm of
  // ours with its numbers: a free 2 m rod (0.5 m wide, 100 kg/m, Ca 1, no drag) lying level
  // 10 m down rises from rest; every 0.1 s until it nears the surface each of its ends is at
  // z = -10 + a t^2 / 2, a = (B - W) / (m + rho V Ca), to MoorDyn's rtol 1e-8 (atol 1e-10):
  // no drag, so a constant acceleration, which rk4 integrates exactly.
  const auto spec = io::readFarm(testfarms::writeTmp("added_mass.yaml", R"(
environment: {depth: 16, water_density: 1025}
rod_types:
  floatRod: {diameter: 0.5, mass_per_length: 100.0, Ca: 1.0}
rods:
  R1: {type: floatRod, attachment: free, end_a: [0, -1, -10], end_b: [0, 1, -10], segments: 4}
statics: {enabled: false}
)"));
  system::System sys(spec);
  VecX x = sys.initialState();
  const double L = 2.0, m = 100.0 * L, V = L * kPi * 0.25 * 0.25, rho = 1025.0, g = 9.80665;
  const double a = (rho * V - m) * g / (m + rho * V);
  struct Rise : solve::Observer {
    double a = 0.0, worst = 0.0;
    int checks = 0;
    void record(double t, const system::System& s) override {
      if (t > 2.3 + 1e-9) return;  // z = -1 at 2.3 s: the surface is near
      const double expected = -10.0 + 0.5 * a * t * t;
      for (bool b : {false, true}) {
        const double z = s.rodEnd(0, b).z();
        worst = std::max(worst, std::abs(z - expected) / (1e-10 + 1e-8 * std::abs(expected)));
      }
      ++checks;
    }
  } rise;
  rise.a = a;
  auto rk4 = solve::makeIntegrator("rk4");
  solve::runDynamics(sys, x, *rk4, 5e-4, 2.5, 200, rise);  // the deck's scheme and step
  EXPECT_EQ(rise.checks, 24);  // t = 0, 0.1, ..., 2.3
  EXPECT_LE(rise.worst, 1.0) << "the largest error over MoorDyn's allowance (1 = at it)";
  std::printf("rising rod: the largest error %.3g of MoorDyn's allowance\n", rise.worst);
}

TEST(Rod, MoorDynsRodHungFromTwoEqualRopesHangsLevelAndDoesNotTurn) {
  // MoorDyn's hanging check (tests/rods.cpp on its RodHanging.txt), on a farm of ours with its
  // numbers: a free 20 m rod (0.25 m wide, 77.7 kg/m) 75 m down, hung by its ends from two
  // equal 450 m ropes (0.09 m, 77.7 kg/m, EA 384 MN, 45 segments) to points 900 m apart at the
  // surface; from those first shapes, 10 s of the deck's rk2: its ends within 1 % of the length
  // of x = -10 and 10 m, of y = 0, and of each other's height (MoorDyn's tolerance).
  const auto spec = io::readFarm(testfarms::writeTmp("rod_hanging.yaml", R"(
environment: {depth: 150, water_density: 1025}
line_types:
  rope: {diameter: 0.09, mass_per_length: 77.7066, EA: 384.243e6, BA: -0.3, Cd: 1.6, Ca: 1.0, CdAx: 0.1}
rod_types:
  rod: {diameter: 0.25, mass_per_length: 77.7066, Cd: 1.6, Ca: 1.0, CdEnd: 1.6, CaEnd: 1.0}
rods:
  R1: {type: rod, attachment: free, end_a: [-10, 0, -75], end_b: [10, 0, -75], segments: 1}
points:
  P1: {type: fixed, position: [-450, 0, 0]}
  P2: {type: fixed, position: [450, 0, 0]}
lines:
  L1: {type: rope, length: 450, segments: 45, end_a: P1, end_b: R1.A}
  L2: {type: rope, length: 450, segments: 45, end_a: P2, end_b: R1.B}
statics: {enabled: false}
)"));
  system::System sys(spec);
  VecX x = sys.initialState();
  auto rk2 = solve::makeIntegrator("rk2");
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const double dt = 10.0 / std::ceil(10.0 / std::min(2e-3, 0.9 * solve::guardLimit(sys, *rk2, 10.0).dt));
  struct Nothing : solve::Observer {
    void record(double, const system::System&) override {}
  } none;
  solve::runDynamics(sys, x, *rk2, dt, 10.0, 1L << 40, none);
  sys.rhs(10.0, x, d);
  const Vec3 a = sys.rodEnd(0, false), b = sys.rodEnd(0, true);
  const double tol = 0.01 * 20.0;
  EXPECT_NEAR(a.x(), -10.0, tol);
  EXPECT_NEAR(b.x(), 10.0, tol);
  EXPECT_NEAR(a.y(), 0.0, tol);
  EXPECT_NEAR(b.y(), 0.0, tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
  std::printf("hanging rod after 10 s (dt %.3g s): ends at x %.4g, %.4g, heights %.4g, %.4g m\n", dt, a.x(), b.x(),
              a.z(), b.z());
}
