// Line physics in isolation: axial law, tables, tension-only, added mass (paper eq. 5), seabed.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "solve/Stability.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {
system::System relaxed(const system::FarmSpec& spec, VecX& x, double tolerance = 1e-9) {
  system::System sys(spec);
  x = sys.initialState();
  system::StaticsSpec st;
  st.tolerance = tolerance;
  const auto r = solve::solveStatics(sys, x, st, nullptr);
  EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  return sys;
}
}  // namespace

TEST(Line, TautLineAtRestCarriesEAStrain) {
  const auto spec = testfarms::tautLineSpec(100.0, 101.0, 10, 1.0e6, 1.0);
  VecX x;
  const auto sys = relaxed(spec, x);
  // Without gravity or water every segment has strain 0.01 exactly: T = EA * 0.01.
  EXPECT_NEAR(sys.endTension(0, false), 1.0e4, 1e-6);
  EXPECT_NEAR(sys.endTension(0, true), 1.0e4, 1e-6);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(sys.lines()[0].segmentTension(i), 1.0e4, 1e-6);
}

TEST(Line, StrainTableLineReproducesItsTableAtRest) {
  auto spec = testfarms::tautLineSpec(100.0, 101.0, 10, 0.0, 1.0);
  spec.line_types[0].EA_table = core::Curve({0.0, 0.005, 0.02}, {0.0, 2.0e3, 2.0e4});
  VecX x;
  const auto sys = relaxed(spec, x);
  // Strain 0.01 lies on the second table segment: 2e3 + (0.005 / 0.015) * 1.8e4 = 8e3 N.
  EXPECT_NEAR(sys.endTension(0, true), 8.0e3, 1e-6);
}

TEST(Line, SlackLineCarriesNoCompression) {
  const auto spec = testfarms::tautLineSpec(100.0, 99.0, 10, 1.0e6, 1.0);
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());  // straight and 1 % short of its length
  sys.rhs(0.0, x, d);
  EXPECT_EQ(sys.endTension(0, false), 0.0);
  EXPECT_EQ(d.norm(), 0.0);
}

TEST(Line, AddedMassFollowsPaperEquation5) {
  // One internal node pulled sideways in still water: its acceleration must equal
  // (m I + rho V [Ca (I - q q^T) + CaAx q q^T])^-1 F with the full 3x3 matrix.
  auto spec = testfarms::tautLineSpec(2.0, 2.0, 2, 1.0e5, 5.0);
  spec.environment.water_density = 1025.0;
  auto& t = spec.line_types[0];
  t.diameter = 0.1;
  t.Ca = 1.0;
  t.CaAx = 0.2;
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  x.segment<3>(0) += Vec3(0.0, 0.3, 0.1);  // displace the middle node
  sys.rhs(0.0, x, d);
  const Vec3 r1 = x.segment<3>(0);
  const Vec3 ra = spec.points[0].position;
  const Vec3 rb = spec.points[1].position;
  const Vec3 q = ((r1 - ra).normalized() + (rb - r1).normalized()).normalized();
  auto tension = [&](const Vec3& from, const Vec3& to) {
    const double l = (to - from).norm();
    return 1.0e5 * std::max(l / 1.0 - 1.0, 0.0) * (to - from) / l;
  };
  const Vec3 f = tension(r1, rb) - tension(ra, r1);
  const double vol = 0.25 * kPi * 0.01 * 1.0, rho = 1025.0;
  const Mat3 qq = q * q.transpose();
  const Mat3 m = 5.0 * Mat3::Identity() + rho * vol * (1.0 * (Mat3::Identity() - qq) + 0.2 * qq);
  const Vec3 f_net = f + Vec3(0, 0, 0);  // gravity is off in this scene; buoyancy is rho V g = 0
  const Vec3 expected = m.inverse() * f_net;
  EXPECT_LT((d.segment<3>(3) - expected).norm(), 1e-9 * expected.norm());
}

TEST(Line, CriticalDampingGivesTheAxialWaveStep) {
  // BA = -1 damps the highest axial mode critically; its explicit step limit is then l0 / c.
  auto spec = testfarms::tautLineSpec(100.0, 101.0, 10, 1.0e6, 1.0);
  spec.line_types[0].BA = -1.0;
  system::System sys(spec);
  const auto lim = sys.lines()[0].stableTimeStep();
  EXPECT_NEAR(lim.dt, 10.0 / std::sqrt(1.0e6 / 1.0), 1e-12);
}

TEST(Line, RestsOnTheSeabedWherePenetrationCarriesItsWetWeight) {
  // A slack line lying on the seabed between two anchors: each node sinks until
  // kbot d l0 * penetration = wet weight of l0.
  auto spec = testfarms::tautLineSpec(50.0, 49.0, 10, 1.0e8, 20.0);
  spec.environment.depth = 100.0;
  spec.environment.water_density = 1025.0;
  spec.environment.gravity = 9.81;
  spec.environment.seabed.stiffness = 1.0e5;
  spec.environment.seabed.damping = 1.0e4;
  for (auto& p : spec.points) p.position.z() = -100.0;
  VecX x;
  const auto sys = relaxed(spec, x);
  const auto& t = spec.line_types[0];
  const double wet = (t.mass_per_length - 1025.0 * 0.25 * kPi * t.diameter * t.diameter) * 9.81;
  const double penetration = wet / (1.0e5 * t.diameter);
  EXPECT_NEAR(x[2 + 3 * 4], -100.0 - penetration, 1e-6 * penetration);
}

TEST(Line, MorisonDragAgainstACurrentNormalAndTangential) {
  // A straight, unstretched 2-segment line at rest in a uniform current: its middle node feels
  // only drag, 0.5 rho Cd d l |U| U across and 0.5 rho CdAx pi d l |U| U along the line.
  for (bool along : {false, true}) {
    auto spec = testfarms::tautLineSpec(2.0, 2.0, 2, 1.0e5, 5.0);
    spec.environment.water_density = 1025.0;
    auto& t = spec.line_types[0];
    t.diameter = 0.1;
    t.Cd = 1.2;
    t.CdAx = 0.4;
    t.Ca = 1.0;
    t.CaAx = 0.5;
    const Vec3 u = along ? Vec3(0.7, 0.0, 0.0) : Vec3(0.0, 0.7, 0.0);
    spec.environment.current = env::CurrentProfile({0.0, -1000.0}, {u, u});
    system::System sys(spec);
    VecX x = sys.initialState(), d(x.size());
    sys.rhs(0.0, x, d);
    const double rho = 1025.0, dia = 0.1, l = 1.0, vol = 0.25 * kPi * dia * dia * l;
    const double force = along ? 0.5 * rho * 0.4 * kPi * dia * l * 0.7 * 0.7
                               : 0.5 * rho * 1.2 * dia * l * 0.7 * 0.7;
    const double mass = 5.0 * l + rho * vol * (along ? 0.5 : 1.0);
    EXPECT_NEAR(d[3 + (along ? 0 : 1)], force / mass, 1e-12) << (along ? "along" : "across");
    EXPECT_NEAR(d.segment<3>(3).norm(), force / mass, 1e-12);
  }
}

TEST(Point, BuoyHoldsItsLineWithItsNetBuoyancy) {
  // A free buoy (2 m^3, 500 kg) on a 30 m vertical line from an anchor in 100 m of water: at
  // rest the line pulls on the buoy with exactly rho V g - m g.
  auto spec = testfarms::tautLineSpec(30.0, 0.0, 10, 1.0e7, 10.0);
  spec.environment.depth = 100.0;
  spec.environment.water_density = 1025.0;
  spec.environment.gravity = 9.81;
  spec.line_types[0].Cd = 1.0;
  spec.line_types[0].Ca = 1.0;
  spec.points[0].position = Vec3(0.0, 0.0, -100.0);
  spec.points[1].kind = model::PointKind::Free;
  spec.points[1].position = Vec3(0.0, 0.0, -70.0);
  spec.points[1].mass = 500.0;
  spec.points[1].volume = 2.0;
  spec.points[1].CdA = 1.0;
  spec.points[1].Ca = 0.5;
  VecX x;
  // A residual of 1e-6 m/s^2 on masses of ~1500 kg is a force error of ~1e-3 N: 1e-7 of the
  // 15 kN checked below.
  const auto sys = relaxed(spec, x, 1e-6);
  const double net = (1025.0 * 2.0 - 500.0) * 9.81;
  EXPECT_NEAR(sys.endTension(0, true), net, 1e-6 * net);
  EXPECT_NEAR(sys.pointForce(1).z(), -net, 1e-6 * net);
  EXPECT_GT(sys.pointPosition(1).z(), -70.0);  // it rose as the line stretched
}

TEST(Line, DampingTableGivesItsForceAtTheStrainRate) {
  // A 1-segment line whose end B moves away at 0.5 m/s: strain rate 0.5 / 10 = 0.05 1/s, and
  // the table gives 2e3 + (0.05 - 0.02) / 0.08 * 6e3 = 4250 N on top of the elastic 1e4 N.
  auto spec = testfarms::tautLineSpec(10.0, 10.1, 1, 1.0e6, 1.0);
  spec.line_types[0].BA_table = core::Curve({-0.1, 0.02, 0.1}, {-5.0e3, 2.0e3, 8.0e3});
  spec.platforms.push_back(model::Platform{});
  spec.platforms[0].motion.kind = model::Motion::Kind::Table;
  spec.platforms[0].motion.times = {0.0, 1.0};
  spec.platforms[0].motion.values = {{0, 0, 0, 0, 0, 0}, {0.5, 0, 0, 0, 0, 0}};
  spec.points[1].kind = model::PointKind::Coupled;
  spec.points[1].platform = 0;
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.5, x, d);
  const double stretch = 10.1 + 0.25;  // end B has moved 0.25 m by t = 0.5 s
  EXPECT_NEAR(sys.lines()[0].segmentTension(0), 1.0e6 * (stretch / 10.0 - 1.0) + 4250.0, 1e-6);
}

TEST(Line, BuoyantLineStartsFromItsUpsideDownCatenary) {
  // A slack line lighter than the water it displaces floats up between its anchors: its
  // starting shape is the catenary of a line of the same |wet weight| turned upside down.
  // Same ends, same |w|, same EA: the buoyant line's node heights are the sinking one's
  // mirrored about the ends' depth.
  auto scene = [](double mass_per_length, double drop_b) {
    auto spec = testfarms::tautLineSpec(50.0, 40.0, 20, 1.0e8, mass_per_length);
    spec.environment.water_density = 1025.0;
    spec.environment.gravity = 9.81;
    spec.line_types[0].diameter = 0.26;
    spec.points[1].position.z() -= drop_b;
    return spec;
  };
  const double displaced = 1025.0 * 0.25 * kPi * 0.26 * 0.26;  // kg/m, 54.4
  const double excess = 14.0;                                  // |wet mass| per metre, kg/m
  system::System buoyant(scene(displaced - excess, 0.0)), sinking(scene(displaced + excess, 0.0));
  ASSERT_LT(buoyant.lines()[0].wetWeightPerLength(), 0.0);
  const VecX up = buoyant.initialState(), down = sinking.initialState();
  const double z_ends = -500.0;
  for (int i = 0; i < 19; ++i) {
    EXPECT_NEAR(up[3 * i], down[3 * i], 1e-9) << "node " << i + 1;
    EXPECT_NEAR(up[3 * i + 2] - z_ends, -(down[3 * i + 2] - z_ends), 1e-9) << "node " << i + 1;
  }
  EXPECT_GT(up[3 * 9 + 2] - z_ends, 10.0);  // the middle well above the ends (a 50 m line on a 40 m span)
  // Neutrally buoyant up to rounding (wet weight 1e-7 of the weight in air, either sign): no
  // side to hang to, it starts straight between its ends.
  for (double sign : {-1.0, 1.0}) {
    const VecX flat = system::System(scene(displaced * (1.0 + sign * 1e-7), 0.0)).initialState();
    for (int i = 0; i < 19; ++i) EXPECT_EQ(flat[3 * i + 2], z_ends) << "node " << i + 1;
  }

  // With the ends at the same or at different depths the starting shape is within 1 % of the
  // sag of the static solution (the lumped line's rest shape differs from the continuous
  // catenary by that little at 20 segments; the straight start it replaces is off by the
  // whole sag).
  for (double drop_b : {0.0, 12.0}) {
    const auto spec = scene(displaced - excess, drop_b);
    const VecX start = system::System(spec).initialState();
    VecX rest;
    relaxed(spec, rest, 1e-6);  // m/s^2: positions settled to well under a millimetre
    const double sag = rest[3 * 9 + 2] - z_ends;
    double worst = 0.0;
    for (int i = 0; i < 19; ++i) worst = std::max(worst, (start.segment<3>(3 * i) - rest.segment<3>(3 * i)).norm());
    EXPECT_GT(sag, 5.0) << "end B " << drop_b << " m lower";
    EXPECT_LT(worst, 0.01 * sag) << "end B " << drop_b << " m lower";
  }
}

TEST(Line, SeabedFrictionAlongTheLineIsItsAxialCoefficient) {
  // A slack straight line lying on the seabed along y in still water, without drag, every
  // node sliding alike at 0.5 m/s (above friction_velocity) 30 degrees off the line's
  // direction: each node's horizontal load is the friction alone, -N (mu v_across +
  // mu_axial v_along) / |v|, N the seabed's push (its vertical load less its weight). With
  // friction_axial unset the friction opposes the velocity (mu both ways), with it the part
  // along the line takes mu_axial. The end nodes carry half a node's (one definition).
  model::LineType type;
  type.diameter = 0.2;
  type.mass_per_length = 60.0;
  type.EA = 1.0e8;
  type.Ca = type.CaAx = 1.0;  // an isotropic added mass: the node's mass is a number
  const int segments = 5;
  const double l0 = 10.0 / segments, angle = deg2rad(30.0), speed = 0.5;
  const Vec3 v(speed * std::sin(angle), speed * std::cos(angle), 0.0);  // the line runs along y
  for (const double axial : {std::numeric_limits<double>::quiet_NaN(), 1.1, 0.2}) {
    env::Environment env;
    env.depth = 100.0;
    env.seabed.friction = 0.6;
    env.seabed.friction_axial = axial;
    const double mu_along = std::isnan(axial) ? 0.6 : axial;
    model::Line line("L", type, 10.0, segments, env);
    auto node = [&](int i) { return Vec3(2.0, 9.9 * i / segments, -100.02); };  // 2 cm into the seabed, slack
    std::vector<double> pos, vel, acc(3 * (segments - 1));
    for (int i = 1; i < segments; ++i)
      for (int c = 0; c < 3; ++c) pos.push_back(node(i)[c]), vel.push_back(v[c]);
    line.setClock(0.0, true);
    line.evaluate(node(0), v, node(segments), v, pos.data(), vel.data(), acc.data());
    const double mass = 2.0 * line.endA().mass_iso;  // an internal node's
    const double weight = (env.water_density * kPi * 0.25 * type.diameter * type.diameter - type.mass_per_length) *
                          env.gravity * l0;  // buoyancy less weight [N]
    for (int j = 0; j < segments - 1; ++j) {
      const Vec3 f = mass * Vec3(acc[3 * j], acc[3 * j + 1], acc[3 * j + 2]);
      const double normal = f.z() - weight;
      ASSERT_GT(normal, 0.0) << "the seabed does not hold the line";
      const Vec3 expected(-normal * 0.6 * v.x() / speed, -normal * mu_along * v.y() / speed, 0.0);
      // Rounding of a few terms (1e-12 of the friction).
      EXPECT_LT(std::hypot(f.x() - expected.x(), f.y() - expected.y()), 1e-12 * normal) << "axial " << axial << ", node " << j + 1;
    }
    const Vec3 a0(acc[0], acc[1], acc[2]);
    EXPECT_LT((line.endA().force - line.endA().mass_iso * a0).norm(), 1e-12 * mass * a0.norm()) << "axial " << axial;
  }
}

TEST(Line, SeabedFrictionWithADampingIsMuTimesTheLesserOfCVAndN) {
  // environment.seabed.friction_damping c (MoorDyn's FricDamp): a sliding node's friction is
  // mu min(c |v|, N) against its velocity, so full friction from |v| = N / c on. The same slack
  // line on the seabed as above, sliding at speeds below, near and above N / c.
  model::LineType type;
  type.diameter = 0.2;
  type.mass_per_length = 60.0;
  type.EA = 1.0e8;
  type.Ca = type.CaAx = 1.0;
  const int segments = 5;
  const double mu = 0.6, c = 2000.0;
  for (const double speed : {0.05, 0.3, 2.0}) {
    env::Environment env;
    env.depth = 100.0;
    env.seabed.friction = mu;
    env.seabed.friction_damping = c;
    const Vec3 v(0.6 * speed, 0.8 * speed, 0.0);
    model::Line line("L", type, 10.0, segments, env);
    auto node = [&](int i) { return Vec3(2.0, 9.9 * i / segments, -100.02); };
    std::vector<double> pos, vel, acc(3 * (segments - 1));
    for (int i = 1; i < segments; ++i)
      for (int k = 0; k < 3; ++k) pos.push_back(node(i)[k]), vel.push_back(v[k]);
    line.setClock(0.0, true);
    line.evaluate(node(0), v, node(segments), v, pos.data(), vel.data(), acc.data());
    const double mass = 2.0 * line.endA().mass_iso;
    const double weight = (env.water_density * kPi * 0.25 * type.diameter * type.diameter - type.mass_per_length) *
                          env.gravity * 10.0 / segments;
    for (int j = 0; j < segments - 1; ++j) {
      const Vec3 f = mass * Vec3(acc[3 * j], acc[3 * j + 1], acc[3 * j + 2]);
      const double normal = f.z() - weight;  // about 900 N: full friction from 0.45 m/s on
      ASSERT_GT(normal, 0.0);
      const double friction = mu * std::min(c * speed, normal);
      // The 1e-12 m/s floor of the ramp and rounding: 1e-12 of the friction.
      EXPECT_NEAR(f.x(), -friction * 0.6, 1e-12 * normal) << "speed " << speed << ", node " << j + 1;
      EXPECT_NEAR(f.y(), -friction * 0.8, 1e-12 * normal) << "speed " << speed << ", node " << j + 1;
    }
  }
}

TEST(Line, OnASlopingSeabedALineSlidesWithGravityAlongTheSlopeLessFriction) {
  // environment.seabed.bathymetry: the seabed the plane z = -50 + x tan(theta), tilted by
  // theta = atan 0.3. A slack line rests on it with every node as deep below it as the contact
  // spring needs for the normal part of its wet weight W (kbot d l0 depth cos(theta) =
  // W cos(theta)) and slides straight downhill at 1 m/s (full friction): each internal node's
  // load is then W (sin(theta) - mu cos(theta)) downhill and nothing across the plane. Laid
  // along the contour it slides across itself (friction mu); laid down the slope it slides
  // along itself (friction_axial). Contact taken vertical holds it on the slope. A level
  // bathymetry is the level seabed's contact.
  model::LineType type;
  type.diameter = 0.2;
  type.mass_per_length = 60.0;
  type.EA = 1.0e8;
  type.Ca = type.CaAx = 1.0;  // isotropic added mass: a node's mass is a number
  const int segments = 5;
  const double slope = 0.3, theta = std::atan(slope), mu = 0.4, mu_axial = 0.15;
  const Vec3 downhill(-std::cos(theta), 0.0, -std::sin(theta)), across(0.0, 1.0, 0.0);
  env::Environment env;
  env.depth = 60.0;
  env.seabed.friction = mu;
  env.seabed.friction_axial = mu_axial;
  env.bathymetry = env::Bathymetry({-100.0, 100.0}, {0.0}, {-50.0 - 100.0 * slope, -50.0 + 100.0 * slope});
  const double l0 = 2.0, weight = (env.water_density * kPi * 0.25 * type.diameter * type.diameter - type.mass_per_length) *
                                     env.gravity * l0;
  ASSERT_LT(weight, 0.0);  // sinks
  const double depth = -weight / (env.seabed.stiffness * type.diameter * l0);
  // The line laid along `lay` from (2, 0) on the slope, every node moving at v: each internal
  // node's load (mass times acceleration) against `expected`.
  auto slides = [&](const env::Environment& e, const Vec3& lay, const Vec3& v, const Vec3& expected, const char* what) {
    model::Line line("L", type, l0 * segments, segments, e);
    auto node = [&](int i) {
      const Vec3 p = Vec3(2.0, 0.0, 0.0) + 0.999 * l0 * i * lay;  // slack: no axial force
      return Vec3(p.x(), p.y(), -50.0 + slope * p.x() - depth);
    };
    std::vector<double> pos, vel, acc(3 * (segments - 1));
    for (int i = 1; i < segments; ++i)
      for (int k = 0; k < 3; ++k) pos.push_back(node(i)[k]), vel.push_back(v[k]);
    line.setClock(0.0, true);
    line.evaluate(node(0), v, node(segments), v, pos.data(), vel.data(), acc.data());
    EXPECT_TRUE(line.touchedSeabed()) << what;
    const double mass = 2.0 * line.endA().mass_iso;
    for (int j = 0; j < segments - 1; ++j) {
      const Vec3 f = mass * Vec3(acc[3 * j], acc[3 * j + 1], acc[3 * j + 2]);
      // Rounding of the spring's 1e3 N against the weight's: 1e-9 of the weight.
      EXPECT_NEAR((f - expected).norm(), 0.0, 1e-9 * -weight)
          << what << ", node " << j + 1 << ": " << f.transpose() << " against " << expected.transpose();
    }
  };
  slides(env, across, downhill, -weight * (std::sin(theta) - mu * std::cos(theta)) * downhill, "along the contour");
  slides(env, downhill, downhill, -weight * (std::sin(theta) - mu_axial * std::cos(theta)) * downhill, "down the slope");
  // The same line down the slope sliding along the contour (across itself, friction mu), with
  // contact along the normal and vertical (environment.seabed.contact: vertical, MoorDyn's):
  // there the slope holds the line (the spring carries W upwards), and friction is horizontal.
  slides(env, downhill, across, -weight * std::sin(theta) * downhill + weight * mu * std::cos(theta) * across,
         "normal, sliding across");
  env::Environment vertical = env;
  vertical.seabed.vertical_contact = true;
  slides(vertical, downhill, across, weight * mu * across, "vertical, sliding across");
  // Level: the bathymetry at -100 m everywhere against the plane z = -100, a chain sliding with
  // friction across and along it, nodes half a diameter deep or a little above.
  env::Environment level = env, plane = env;
  level.bathymetry = env::Bathymetry({-10.0, 10.0}, {-10.0, 30.0}, {-100.0, -100.0, -100.0, -100.0});
  plane.bathymetry = env::Bathymetry();
  plane.depth = 100.0;
  std::vector<double> acc_level(3 * (segments - 1)), acc_plane(acc_level.size()), pos, vel;
  auto node = [&](int i) { return Vec3(2.0 + 0.3 * i, 1.9 * i, -100.0 + (i % 2 ? -0.1 : 0.01)); };
  for (int i = 1; i < segments; ++i)
    for (int k = 0; k < 3; ++k) pos.push_back(node(i)[k]), vel.push_back(Vec3(0.2, -0.1 * i, 0.05)[k]);
  model::Line on_level("L", type, 10.0, segments, level), on_plane("L", type, 10.0, segments, plane);
  const Vec3 va(0.1, 0.0, 0.0), vb(0.0, 0.1, -0.02);
  on_level.setClock(0.0, true);
  on_plane.setClock(0.0, true);
  on_level.evaluate(node(0), va, node(segments), vb, pos.data(), vel.data(), acc_level.data());
  on_plane.evaluate(node(0), va, node(segments), vb, pos.data(), vel.data(), acc_plane.data());
  for (std::size_t j = 0; j < acc_level.size(); ++j) EXPECT_NEAR(acc_level[j], acc_plane[j], 1e-12 * 10.0) << j;
  EXPECT_NEAR((on_level.endA().force - on_plane.endA().force).norm(), 0.0, 1e-9);
  EXPECT_NEAR((on_level.endB().force - on_plane.endB().force).norm(), 0.0, 1e-9);
  EXPECT_NEAR(on_level.energy(), on_plane.energy(), 1e-12 * std::abs(on_plane.energy()));
}

TEST(Line, TheGuardCountsContactWhereTheSeabedRisesWithinTheLinesReach) {
  // Line::canReachSeabed on a bathymetry: a 20 m chain hanging 10 m across between two points
  // at -40 m can reach down to about -48.7 m. Over a seabed at -100 m it cannot touch; where the
  // seabed rises to -45 m within its reach (a cell whose corners go up to -45 m under it) the
  // guard must count contact; beyond its reach it must not.
  model::LineType type;
  type.diameter = 0.1;
  type.mass_per_length = 20.0;
  type.EA = 1.0e8;
  const int segments = 10;
  env::Environment env;
  env.depth = 100.0;
  env.bathymetry = env::Bathymetry({-100.0, 20.0, 60.0, 200.0}, {0.0}, {-100.0, -100.0, -45.0, -45.0});
  auto reaches = [&](double x0) {
    model::Line line("L", type, 20.0, segments, env);
    std::vector<double> pos, vel(3 * (segments - 1), 0.0), acc(vel.size());
    for (int i = 1; i < segments; ++i) {
      const double s = double(i) / segments;
      for (const double v : {x0 + 10.0 * s, 0.0, -40.0 - 5.0 * std::sin(kPi * s)}) pos.push_back(v);  // slack
    }
    line.setClock(0.0, true);
    line.evaluate(Vec3(x0, 0, -40), Vec3::Zero(), Vec3(x0 + 10.0, 0, -40), Vec3::Zero(), pos.data(), vel.data(), acc.data());
    return line.canReachSeabed();
  };
  EXPECT_FALSE(reaches(-60.0));  // over the deep part, cell [-100, 20] (its reach: x -65.1..-44.9)
  EXPECT_TRUE(reaches(30.0));    // over the cell [20, 60] that rises to -45 m
  EXPECT_TRUE(reaches(100.0));   // over the shelf at -45 m
  env.bathymetry = env::Bathymetry({-100.0, 200.0}, {0.0}, {-49.0, -49.0});
  EXPECT_FALSE(reaches(30.0));  // a level seabed at -49 m: just below its reach
  env.bathymetry = env::Bathymetry({-100.0, 200.0}, {0.0}, {-48.0, -48.0});
  EXPECT_TRUE(reaches(30.0));   // at -48 m: within it
}

TEST(Line, EndAndInternalNodesCarryOneLoadDefinition) {
  // An internal node's load and an end node's come from one definition (addNodeLoad in
  // Line.cpp) over their share of a segment (1 and 1/2). A slack straight line laid across the
  // waves (every node at the same x and depth, so the same water) with every node moving alike
  // carries no axial force: each internal node's mass times its acceleration is then its load,
  // and each end's load must be half of it. Three places: mid-water in waves and a current,
  // on the seabed sliding with friction, and across the free surface (wet part about 0.6).
  model::LineType type;
  type.diameter = 0.2;
  type.mass_per_length = 60.0;
  type.EA = 1.0e8;
  type.Cd = 1.2;
  type.CdAx = 0.4;
  type.Ca = type.CaAx = 1.0;  // an isotropic added mass: the internal node's mass is a number
  env::Environment env;
  env.depth = 100.0;
  env.seabed.friction = 0.6;
  env.current = env::CurrentProfile({0.0, -100.0}, {Vec3(0.3, 0.2, 0.0), Vec3(0.1, 0.05, 0.0)});
  env::WaveSpec waves;
  waves.kind = env::WaveSpec::Kind::Regular;
  waves.height = 4.0;
  waves.period = 9.0;
  waves.ramp = 0.0;
  waves.kinematics = env::WaveSpec::Kinematics::Exact;
  env.waves = env::WaveField(waves, env.depth, env.gravity);
  const int segments = 5;
  struct Place {
    const char* name;
    double z;
    Vec3 v;
  };
  for (const Place& place : {Place{"mid-water", -30.0, Vec3(0.1, -0.4, 0.2)},
                             Place{"seabed", -100.02, Vec3(0.05, 0.3, -0.01)},
                             Place{"free surface", 0.02, Vec3(-0.2, 0.1, 0.05)}}) {
    model::Line line("L", type, 10.0, segments, env);
    // At the free surface: 2 cm above the wave's elevation there (the same along y).
    const double z = std::string(place.name) == "free surface" ? env.waves.elevation(2.0, 0.0, 3.7) + place.z : place.z;
    auto node = [&](int i) { return Vec3(2.0, 9.9 * i / segments, z); };  // slack: 9.9 m of 10
    std::vector<double> pos, vel, acc(3 * (segments - 1));
    for (int i = 1; i < segments; ++i)
      for (int c = 0; c < 3; ++c) pos.push_back(node(i)[c]), vel.push_back(place.v[c]);
    line.setClock(3.7, true);
    line.evaluate(node(0), place.v, node(segments), place.v, pos.data(), vel.data(), acc.data());
    for (int i = 0; i < segments; ++i) ASSERT_EQ(line.segmentTension(i), 0.0) << place.name;
    const double wet = line.wetFraction(0);
    if (std::string(place.name) == "free surface") EXPECT_GT(wet, 0.3) << "the line is not across the surface";
    if (std::string(place.name) == "free surface") EXPECT_LT(wet, 0.9) << "the line is not across the surface";
    for (const model::EndLoad* end : {&line.endA(), &line.endB()}) {
      // The end node's mass is half an internal node's, so its load is its mass times the
      // internal nodes' acceleration.
      for (int j = 0; j < segments - 1; ++j) {
        const Vec3 a(acc[3 * j], acc[3 * j + 1], acc[3 * j + 2]);
        const Vec3 expected = end->mass_iso * a;
        // Rounding: the same few terms summed in a different order at most (1e-12 of the load).
        EXPECT_LT((end->force - expected).norm(), 1e-12 * expected.norm())
            << place.name << ": end " << (end == &line.endA() ? "A" : "B") << " against node " << j + 1 << ": "
            << end->force.transpose() << " vs " << expected.transpose();
      }
    }
    // Every term is in the load (so the comparison is not between two zeros): drag and the
    // water's inertia move it off the weight's vertical, and on the seabed friction opposes
    // the sliding.
    const Vec3 f = line.endA().force;
    EXPECT_GT(std::hypot(f.x(), f.y()), 1.0) << place.name;
    if (std::string(place.name) == "seabed") EXPECT_GT(f.z(), 0.0) << "the seabed holds the line up";
  }
}

namespace {

/// A one-segment viscoelastic rope (MoorDyn's polyester/visco.txt numbers, constant dynamic
/// stiffness: EA 1.424e8 N static, 1.586e8 N dynamic, BA 4e9 N s, BA_dynamic 1.1e7 N s)
/// from a fixed point to a ship's point 1.01 m away, stretched 1 % at rest; the ship surges
/// by `amplitude` m over `period` s.
std::string viscoRope(double amplitude, double period, const std::string& extra = "") {
  return R"(environment: {depth: 100, water_density: 0}
line_types:
  rope: {diameter: 0.1438, mass_per_length: 22.42, EA: 1.424e8, BA: 4.0e9, EA_dynamic: 1.586e8, BA_dynamic: 1.1e7)" +
         extra + R"(}
bodies:
  ship: {position: [0, 0, 0], motion: {type: harmonic, amplitude: [)" +
         std::to_string(amplitude) + R"(, 0, 0, 0, 0, 0], period: [)" + std::to_string(period) + R"(, 0, 0, 0, 0, 0]}}
points:
  A: {type: fixed, position: [0, 0, -10]}
  F: {type: body, body: ship, position: [1.01, 0, -10]}
lines:
  L: {type: rope, length: 1.0, segments: 1, end_a: A, end_b: F}
statics: {enabled: false}
)";
}

struct SegmentTension : solve::Observer {
  std::vector<double> t, tension;
  void record(double time, const system::System& sys) override {
    t.push_back(time);
    tension.push_back(sys.lines()[0].segmentTension(0));
  }
};

SegmentTension runVisco(const std::string& farm, double duration, double dt) {
  const auto spec = io::readFarm(testfarms::writeTmp("visco.yaml", farm));
  system::System sys(spec);
  VecX x = sys.initialState();
  SegmentTension log;
  auto rk4 = solve::makeIntegrator("rk4");
  solve::runDynamics(sys, x, *rk4, dt, duration, 10, log);
  return log;
}

}  // namespace

TEST(Line, AViscoelasticSegmentAnswersAHarmonicStretchWithItsComplexStiffness) {
  // The static branch (EA_1 with BA) in series with the dynamic one (EA_2 with BA_dynamic):
  // under a strain e_m + e_a sin(w t) the tension settles (time constant (BA + BA_d) / (EA_1 +
  // EA_2) = 2.6 s) to EA e_m + |E*| e_a sin(w t + arg E*), E* = E1 E2 / (E1 + E2) with E1 =
  // EA_1 + i w BA, E2 = EA_2 + i w BA_d, EA_1 = EA_2 EA / (EA_2 - EA). It starts settled at e_m (at rest
  // there, its tension EA e_m, the static stiffness's).
  const double ea = 1.424e8, ea2 = 1.586e8, ba = 4.0e9, bad = 1.1e7, ea1 = ea2 * ea / (ea2 - ea);
  for (const double period : {5.0, 200.0}) {
    const double w = 2.0 * kPi / period, e_m = 0.01, e_a = 0.002;
    const std::complex<double> E1(ea1, w * ba), E2(ea2, w * bad), E = E1 * E2 / (E1 + E2);
    const auto log = runVisco(viscoRope(e_a, period), 60.0 + 3.0 * period, 1e-3);
    // At t = 0 the branches are settled at e_m and the ship already moves (e' = e_a w): the
    // two dashpots in series add BA BA_d / (BA + BA_d) e'.
    const double start = ea * e_m + ba * bad / (ba + bad) * e_a * w;
    EXPECT_NEAR(log.tension.front(), start, 1e-9 * start);
    double worst = 0.0;
    for (std::size_t i = 0; i < log.t.size(); ++i) {
      if (log.t[i] < 60.0) continue;  // e^(-60 / 2.6): the start's transient is gone
      const double expected = ea * e_m + std::abs(E) * e_a * std::sin(w * log.t[i] + std::arg(E));
      worst = std::max(worst, std::abs(log.tension[i] - expected));
    }
    // RK4 at 1 ms against a 2.6 s time constant: 2.3e-12 of the 3e5 N swing (measured) is
    // RK4's error and rounding; 1e-9 leaves room for another compiler's.
    EXPECT_LT(worst, 1e-9 * std::abs(E) * e_a) << "period " << period << ": |E*| " << std::abs(E) << " N, arg "
                                                << std::arg(E);
  }
  // A fast stretch sees up to the dynamic branch, a slow one the static stiffness: |E*| at 5 s
  // is within 1 % of EA_2 (the static branch's dashpot locks it), at 200 s above EA by more.
  const std::complex<double> fast = [&] {
    const double w = 2.0 * kPi / 5.0;
    const std::complex<double> E1(ea1, w * ba), E2(ea2, w * bad);
    return E1 * E2 / (E1 + E2);
  }();
  EXPECT_NEAR(std::abs(fast), ea2, 0.01 * ea2);
}

TEST(Line, AViscoelasticSegmentStiffensWithItsMeanTensionAsItsEquationSays) {
  // EA_dynamic_slope: the dynamic spring is EA_d + slope x the static branch's tension T_m =
  // EA_1 e1, EA_1 = EA_2 EA / (EA_2 - EA) (MoorDyn's mean-load model, visco.txt's numbers:
  // EA_d 1.586e8 N, slope 0.4). The segment's tension against the same equations integrated
  // here on their own, EA_2 found by iterating its definition (the line solves the quadratic):
  // (BA + BA_d) e1' = EA_2 e - (EA_1 + EA_2) e1 + BA_d e', T = EA_1 e1 + BA e1', the strain
  // the ship's surge makes, e = 0.01 + 0.004 sin(w t) over a 5 s period.
  const double ea = 1.424e8, ead = 1.586e8, slope = 0.4, ba = 4.0e9, bad = 1.1e7;
  const double w = 2.0 * kPi / 5.0, e_m = 0.01, e_a = 0.004;
  auto dynamic = [&](double e1) {
    double ea2 = ead;
    for (int i = 0; i < 200 && e1 > 0.0; ++i) ea2 = ead + slope * (ea2 * ea / (ea2 - ea)) * e1;
    return ea2;
  };
  auto flow = [&](double t, double e1, double& tension) {
    const double e = e_m + e_a * std::sin(w * t), de = e_a * w * std::cos(w * t);
    const double ea2 = dynamic(e1), ea1 = ea2 * ea / (ea2 - ea);
    const double r = (ea2 * e - (ea1 + ea2) * e1 + bad * de) / (ba + bad);
    tension = ea1 * e1 + ba * r;
    return r;
  };
  // Settled at e_m: e1 = (EA / EA_1(e1)) e_m, by iteration.
  double e1 = e_m;
  for (int i = 0; i < 200; ++i) e1 = ea / (dynamic(e1) * ea / (dynamic(e1) - ea)) * e_m;
  const auto log = runVisco(viscoRope(e_a, 5.0, ", EA_dynamic_slope: 0.4"), 20.0, 1e-3);
  const double h = 1e-4;
  double t = 0.0, tension = 0.0, worst = 0.0, swing = 0.0;
  flow(0.0, e1, tension);
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    while (t < log.t[i] - 0.5 * h) {  // classic RK4 on e1
      double dummy;
      const double k1 = flow(t, e1, dummy), k2 = flow(t + 0.5 * h, e1 + 0.5 * h * k1, dummy);
      const double k3 = flow(t + 0.5 * h, e1 + 0.5 * h * k2, dummy), k4 = flow(t + h, e1 + h * k3, dummy);
      e1 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      t += h;
    }
    flow(t, e1, tension);
    worst = std::max(worst, std::abs(log.tension[i] - tension));
    swing = std::max(swing, std::abs(tension - ea * e_m));
  }
  EXPECT_GT(swing, 0.5e6);  // the tension swings by half a meganewton
  // Both RK4, at 1 ms and 0.1 ms: 1e-9 of the swing.
  EXPECT_LT(worst, 1e-9 * swing);
}

namespace {

/// The eigenvalues of the Jacobian of the system's right-hand side at x (central differences,
/// steps of 1e-6 of each state or 1e-6): the scene's own modes, for the guard's to be held to.
Eigen::VectorXcd rhsEigenvalues(system::System& sys, const VecX& x) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd J(n, n);
  VecX up(n), down(n);
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    VecX a = x, b = x;
    a[i] += h, b[i] -= h;
    sys.rhs(0.0, a, up);
    sys.rhs(0.0, b, down);
    J.col(i) = (up - down) / (2.0 * h);
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
}

}  // namespace

TEST(Line, TheGuardsViscoelasticModesAreTheLinearisedChains) {
  // The guard's modes of a viscoelastic line (roots of (m l^2)(E1 + E2) + 4 s^2 E1 E2 / l0 =
  // 0) against the eigenvalues of the lumped chain itself: the Jacobian of the right-hand side
  // of a taut 10-segment rope (its node states and segment states), by central differences.
  // The guard samples the branch up to s = 1, the chain's top mode is s = sin(9 pi / 20):
  // its fastest root, here the overdamped branch's, which grows as s^2, must be at least the
  // chain's and at most 1 / sin^2(9 pi / 20) = 1.0251 of it (measured: 1.0251).
  const std::string farm = R"(environment: {depth: 100, water_density: 0}
line_types:
  rope: {diameter: 0.1438, mass_per_length: 22.42, EA: 1.424e8, BA: 4.0e7, EA_dynamic: 1.586e8, BA_dynamic: 1.1e6}
points:
  A: {type: fixed, position: [0, 0, -10]}
  B: {type: fixed, position: [10.1, 0, -10]}
lines:
  L: {type: rope, length: 10, segments: 10, end_a: A, end_b: B}
statics: {enabled: false}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("visco_chain.yaml", farm));
  system::System sys(spec);
  VecX x = sys.initialState();
  sys.settleViscoStates(x);
  const int n = static_cast<int>(x.size());
  ASSERT_EQ(n, 6 * 9 + 10);
  const Eigen::VectorXcd chain = rhsEigenvalues(sys, x);
  double fastest_chain = 0.0;
  for (int i = 0; i < n; ++i) fastest_chain = std::max(fastest_chain, std::abs(chain[i]));
  VecX d(n);
  sys.rhs(0.0, x, d);
  std::vector<model::Mode> modes;
  sys.lines()[0].appendModes(modes, false);
  double fastest_guard = 0.0;
  for (const auto& md : modes) fastest_guard = std::max(fastest_guard, std::abs(md.lambda));
  const double top = std::sin(0.45 * kPi);
  EXPECT_GE(fastest_guard, fastest_chain);
  // The Jacobian's differences: 1e-6 of the root.
  EXPECT_NEAR(fastest_guard * top * top, fastest_chain, 1e-4 * fastest_chain) << fastest_guard << " against " << fastest_chain;
}

TEST(Line, TheGuardsViscoelasticStepHoldsTheChainWithEitherDashpotAlone) {
  // At the extremes of a viscoelastic rope's damping, no dashpot in one branch (BA 0: the
  // static branch a bare spring, BA_d 0: the dynamic one): the guard's rk2 step for a taut
  // 10-segment rope against the chain's own, the smallest stable rk2 step over the eigenvalues
  // of the Jacobian of its right-hand side (central differences). Never above it, and within
  // 10 % of it (its samples reach s = 1, the chain's top mode is s = sin(9 pi / 20); measured:
  // 0.976, 0.983 and 0.984 of it).
  for (const auto& [ba, bad] : std::vector<std::pair<double, double>>{{4.0e7, 1.1e6}, {0.0, 1.1e6}, {4.0e7, 0.0}}) {
    const std::string farm = "environment: {depth: 100, water_density: 0}\nline_types:\n  rope: {diameter: 0.1438, "
                             "mass_per_length: 22.42, EA: 1.424e8, BA: " + std::to_string(ba) +
                             ", EA_dynamic: 1.586e8, BA_dynamic: " + std::to_string(bad) +
                             "}\npoints:\n  A: {type: fixed, position: [0, 0, -10]}\n  B: {type: fixed, position: "
                             "[10.1, 0, -10]}\nlines:\n  L: {type: rope, length: 10, segments: 10, end_a: A, end_b: B}\n"
                             "statics: {enabled: false}\n";
    system::System sys(io::readFarm(testfarms::writeTmp("visco_extremes.yaml", farm)));
    VecX x = sys.initialState();
    sys.settleViscoStates(x);
    const int n = static_cast<int>(x.size());
    VecX d(n);
    const Eigen::VectorXcd chain = rhsEigenvalues(sys, x);
    auto rk2 = solve::makeIntegrator("rk2");
    double chain_dt = 1e300;
    // Every mode with the guard's allowance, growth by kAllowedGrowth over the 60 s run (the
    // transverse string modes have no damping here; with BA_d 0 neither have the top axial
    // ones, the static branch locked by its dashpot: the dynamic spring alone).
    const double growth = std::log(solve::kAllowedGrowth) / 60.0;
    for (int i = 0; i < n; ++i)
      if (std::abs(chain[i]) > 1e-3) chain_dt = std::min(chain_dt, solve::stableStep(*rk2, chain[i], growth));
    sys.rhs(0.0, x, d);
    const solve::StepLimit guard = solve::guardLimit(sys, *rk2, 60.0);
    EXPECT_LE(guard.dt, chain_dt * (1.0 + 1e-3)) << "BA " << ba << ", BA_d " << bad << ": " << guard.what;
    EXPECT_GE(guard.dt, 0.9 * chain_dt) << "BA " << ba << ", BA_d " << bad << ": " << guard.what;
  }
}

