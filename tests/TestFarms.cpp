#include "TestFarms.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace moorfarm::testfarms {

std::string tmpPath(const std::string& name) {
  // ctest runs tests in parallel processes: every test gets its own file names.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string prefix = info ? std::string(info->test_suite_name()) + "." + info->name() + "." : "";
  for (char& c : prefix)
    if (c == '/') c = '_';
  return (std::filesystem::path(MOORFARM_TEST_TMP) / (prefix + name)).string();
}

std::string writeTmp(const std::string& name, const std::string& text) {
  const std::string path = tmpPath(name);
  std::ofstream(path) << text;
  return path;
}

std::string sourcePath(const std::string& rel) {
  return (std::filesystem::path(MOORFARM_SOURCE_DIR) / rel).string();
}

system::FarmSpec oc4Spec(int segments) {
  system::FarmSpec s;
  s.environment.depth = 200.0;
  s.environment.water_density = 1025.0;
  s.environment.gravity = 9.80665;
  s.environment.seabed.stiffness = 3.0e6;
  s.environment.seabed.damping = 3.0e5;
  model::LineType chain;
  chain.name = "chain";
  chain.diameter = 0.0766;
  chain.mass_per_length = 113.35;
  chain.EA = 7.536e8;
  chain.BA = -1.0;
  chain.Cd = 2.0;
  chain.Ca = 0.8;
  chain.CdAx = 0.4;
  chain.CaAx = 0.25;
  s.line_types.push_back(chain);
  model::Platform p;
  p.name = "T1";
  s.platforms.push_back(p);
  const double fair[3][2] = {{20.434, 35.393}, {-40.868, 0.0}, {20.434, -35.393}};
  const double anch[3][2] = {{418.8, 725.383}, {-837.6, 0.0}, {418.8, -725.383}};
  for (int k = 0; k < 3; ++k) {
    model::Point a;
    a.name = "T1.A" + std::to_string(k + 1);
    a.kind = model::PointKind::Fixed;
    a.position = Vec3(anch[k][0], anch[k][1], -200.0);
    model::Point f;
    f.name = "T1.F" + std::to_string(k + 1);
    f.kind = model::PointKind::Coupled;
    f.platform = 0;
    f.position = Vec3(fair[k][0], fair[k][1], -14.0);
    s.points.push_back(a);
    s.points.push_back(f);
    system::LineSpec l;
    l.name = "T1.L" + std::to_string(k + 1);
    l.type = 0;
    l.length = 835.35;
    l.segments = segments;
    l.end_a = 2 * k;
    l.end_b = 2 * k + 1;
    s.lines.push_back(l);
  }
  return s;
}

system::FarmSpec tautLineSpec(double length, double span, int segments, double EA, double w) {
  system::FarmSpec s;
  s.environment.depth = 1000.0;
  s.environment.water_density = 0.0;  // in air: no buoyancy, drag or added mass
  s.environment.gravity = 0.0;
  s.environment.seabed.stiffness = 0.0;
  s.environment.seabed.damping = 0.0;
  model::LineType t;
  t.name = "wire";
  t.diameter = 0.05;
  t.mass_per_length = w;
  t.EA = EA;
  s.line_types.push_back(t);
  model::Point a, b;
  a.name = "A";
  a.position = Vec3(0.0, 0.0, -500.0);
  b.name = "B";
  b.position = Vec3(span, 0.0, -500.0);
  s.points = {a, b};
  system::LineSpec l;
  l.name = "L";
  l.type = 0;
  l.length = length;
  l.segments = segments;
  l.end_a = 0;
  l.end_b = 1;
  s.lines.push_back(l);
  return s;
}

}  // namespace moorfarm::testfarms
