// The farm description reader: template expansion, overrides, and one test per class of error,
// each asserting that the message names the location and the key (file:line:column, then the dotted key).
#include <gtest/gtest.h>

#include <algorithm>

#include <regex>
#include <sstream>

#include "TestFarms.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "io/Keys.hpp"
#include "solve/Integrator.hpp"

using namespace moorfarm;

namespace {

const char* kBase = R"(environment:
  depth: 200
line_types:
  chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1, Cd: 2.0, Ca: 0.8}
templates:
  oc4:
    points:
      F1: {type: coupled, position: [20.434, 35.393, -14]}
      A1: {type: fixed, position: [418.8, 725.383, -200]}
      F2: {type: coupled, position: [-40.868, 0, -14]}
      A2: {type: fixed, position: [-837.6, 0, -200]}
    lines:
      L1: {type: chain, length: 835.35, segments: 10, end_a: A1, end_b: F1}
      L2: {type: chain, length: 835.35, segments: 10, end_a: A2, end_b: F2}
layout:
  - grid: {template: oc4, rows: 2, columns: 3, spacing: [2000, 1500], origin: [0, 0]}
lines:
  S1: {type: chain, length: 1500, segments: 30, end_a: T1.F1, end_b: T2.F2}
solver: {scheme: rk2, dt: 0.002, duration: 10}
)";

/// Reads `text` as a farm file and returns the InputError message (fails if none is thrown).
std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const std::string path = testfarms::writeTmp("yaml_case.yaml", text);
  try {
    io::readFarm(path, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// file:line:column at the start of the message.
const std::regex kLocated(R"(^.*yaml_case\.yaml:\d+:\d+: )");

}  // namespace

TEST(FarmYaml, GridLayoutExpandsTemplatesWithStableNames) {
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase));
  ASSERT_EQ(spec.platforms.size(), 6u);
  EXPECT_EQ(spec.platforms[4].name, "T5");
  EXPECT_DOUBLE_EQ(spec.platforms[4].origin.x(), 2000.0);  // row 1, column 1
  EXPECT_DOUBLE_EQ(spec.platforms[4].origin.y(), 1500.0);
  ASSERT_EQ(spec.lines.size(), 13u);
  EXPECT_EQ(spec.lines[5].name, "T3.L2");
  EXPECT_EQ(spec.lines.back().name, "S1");
  EXPECT_EQ(spec.points[spec.lines.back().end_b].name, "T2.F2");
  // Anchors move with their platform; coupled points stay in the platform frame.
  const auto& a1 = spec.points[spec.lines[2].end_a];  // T2.L1 end A = T2.A1
  EXPECT_EQ(a1.name, "T2.A1");
  EXPECT_DOUBLE_EQ(a1.position.x(), 2000.0 + 418.8);
  EXPECT_DOUBLE_EQ(a1.position.z(), -200.0);
}

TEST(FarmYaml, HeadingTurnsTheAnchorPattern) {
  const std::string text = replaced(kBase, "  - grid: {template: oc4, rows: 2, columns: 3, spacing: [2000, 1500], origin: [0, 0]}",
                                    "  - {name: T1, template: oc4, position: [100, 0], heading: 90}\n  - {name: T2, template: oc4, position: [5000, 0]}");
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  const auto& a = spec.points[spec.lines[0].end_a];  // (418.8, 725.383) turned by 90 deg
  EXPECT_NEAR(a.position.x(), 100.0 - 725.383, 1e-9);
  EXPECT_NEAR(a.position.y(), 418.8, 1e-9);
}

TEST(FarmYaml, PlatformTypeAndMooringPatternCompose) {
  // A platform type (fairleads, motion) and a mooring pattern (anchors, lines naming the
  // fairleads) placed together as one platform.
  const char* text = R"(environment: {depth: 100}
line_types:
  rope: {diameter: 0.1, mass_per_length: 10, EA: 1e7}
templates:
  spar:
    motion: {type: harmonic, amplitude: [1, 0, 0, 0, 0, 0], period: [30, 0, 0, 0, 0, 0]}
    points:
      F1: {type: coupled, position: [5, 0, -10]}
      F2: {type: coupled, position: [-5, 0, -10]}
  two_leg:
    points:
      A1: {type: fixed, position: [300, 0, -100]}
      A2: {type: fixed, position: [-300, 0, -100]}
    lines:
      L1: {type: rope, length: 320, end_a: A1, end_b: F1}
      L2: {type: rope, length: 320, end_a: A2, end_b: F2}
layout:
  - {name: P1, template: [spar, two_leg], position: [1000, 0]}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("compose.yaml", text));
  ASSERT_EQ(spec.platforms.size(), 1u);
  EXPECT_EQ(spec.platforms[0].motion.kind, model::Motion::Kind::Harmonic);
  ASSERT_EQ(spec.lines.size(), 2u);
  EXPECT_EQ(spec.lines[1].name, "P1.L2");
  EXPECT_EQ(spec.points[spec.lines[1].end_b].name, "P1.F2");
  EXPECT_DOUBLE_EQ(spec.points[spec.lines[1].end_a].position.x(), 700.0);
  // Placed alone, the mooring pattern has no fairleads to hang from.
  std::string alone = text;
  alone.replace(alone.find("[spar, two_leg]"), 15, "two_leg");
  const std::string m = errorOf(alone);
  EXPECT_NE(m.find("templates.two_leg.lines.L1.end_b: 'F1' is not a point of template 'two_leg' (placed as P1); allowed: A1, A2"), std::string::npos) << m;
  // Two templates that both move the platform are ambiguous.
  std::string twice = text;
  twice.replace(twice.find("  two_leg:\n"), 11, "  two_leg:\n    motion: {type: fixed}\n");
  const std::string m2 = errorOf(twice);
  EXPECT_NE(m2.find("templates 'spar' and 'two_leg' both give a motion"), std::string::npos) << m2;
}

TEST(FarmYaml, MotionTableFromAFile) {
  testfarms::writeTmp("motion.csv", "# t, surge, sway, heave, roll, pitch, yaw\n0, 0, 0, 0, 0, 0, 0\n10, 2, 0, 0, 0, 0, 90\n");
  std::string text = kBase;
  text = replaced(text, "  - grid: {template: oc4, rows: 2, columns: 3, spacing: [2000, 1500], origin: [0, 0]}",
                  "  - {name: T1, template: oc4, motion: {type: table, file: FILE}}\n  - {name: T2, template: oc4, position: [3000, 0]}");
  text = replaced(text, "FILE", testfarms::tmpPath("motion.csv"));
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  const auto& m = spec.platforms[0].motion;
  ASSERT_EQ(m.kind, model::Motion::Kind::Table);
  ASSERT_EQ(m.times.size(), 2u);
  EXPECT_DOUBLE_EQ(m.values[1][0], 2.0);
  EXPECT_DOUBLE_EQ(m.values[1][5], kPi / 2);  // degrees in the file, radians inside
  // A bad row names the file and its line.
  testfarms::writeTmp("motion.csv", "0 0 0 0 0 0 0\n10 2 0 0 0 0\n");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("motion.csv:2: expected 7 columns"), std::string::npos) << msg;
}

TEST(FarmYaml, OverridesReplaceValues) {
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                 {"solver.dt=0.001", "templates.oc4.lines.L1.segments=7"});
  EXPECT_DOUBLE_EQ(spec.solver.dt, 0.001);
  EXPECT_EQ(spec.lines[0].segments, 7);
}

TEST(FarmYaml, OverridesReachIntoIncludedFiles) {
  // farm/oc4_semi.yaml takes its template from configs/oc4_chain.yaml.
  const auto spec = io::readFarm(testfarms::sourcePath("farm/oc4_semi.yaml"),
                                 {"templates.oc4.lines.L2.segments=33", "solver.dt=0.001"});
  EXPECT_EQ(spec.lines[0].segments, 20);
  EXPECT_EQ(spec.lines[1].segments, 33);
  EXPECT_DOUBLE_EQ(spec.solver.dt, 0.001);
}

TEST(FarmYamlError, UnknownKeyNamesKeyAndAllowedKeys) {
  const std::string m = errorOf(replaced(kBase, "duration: 10", "duration: 10, dtt: 3"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("yaml_case.yaml:19:"), std::string::npos) << m;  // the solver line
  EXPECT_NE(m.find("solver.dtt"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'dtt'"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed keys here: accuracy, accuracy_checks, accuracy_window, cfl, dt, dt_above_limit, dt_margin, duration, scheme"), std::string::npos) << m;
}

TEST(FarmYamlError, WrongTypeNamesValueAndExpectation) {
  const std::string m = errorOf(replaced(kBase, "depth: 200", "depth: deep"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("yaml_case.yaml:2:10: environment.depth: 'deep' is not a number"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0 [m]"), std::string::npos) << m;
}

TEST(FarmYamlError, OutOfRangeNamesValueAndRange) {
  const std::string m = errorOf(replaced(kBase, "mass_per_length: 113.35", "mass_per_length: -1"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("line_types.chain.mass_per_length: -1 is out of range; allowed: > 0 [kg/m]"), std::string::npos) << m;
}

TEST(FarmYamlError, DanglingPointReference) {
  const std::string m = errorOf(replaced(kBase, "end_b: T2.F2", "end_b: T2.F9"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("lines.S1.end_b: 'T2.F9' names no point"), std::string::npos) << m;
}

TEST(FarmYamlError, DanglingLineTypeListsTheTypes) {
  const std::string m = errorOf(replaced(kBase, "S1: {type: chain", "S1: {type: rope"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("lines.S1.type: unknown line type 'rope'; allowed: chain"), std::string::npos) << m;
}

TEST(FarmYamlError, DanglingTemplatePoint) {
  const std::string m = errorOf(replaced(kBase, "end_a: A1, end_b: F1", "end_a: A7, end_b: F1"));
  EXPECT_NE(m.find("templates.oc4.lines.L1.end_a: 'A7' is not a point of template 'oc4' (placed as T1); allowed: A1, A2, F1, F2"), std::string::npos) << m;
}

TEST(FarmYamlError, DuplicateIdInAMapping) {
  const std::string text = replaced(kBase, "lines:\n  S1:", "lines:\n  S2: {type: chain, length: 10, end_a: T1.F1, end_b: T2.F2}\n  S2:");
  const std::string m = errorOf(text);
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("yaml_case.yaml:19:3: lines.S2: duplicate key 'S2'"), std::string::npos) << m;
}

TEST(FarmYamlError, DuplicatePlatformName) {
  const std::string text = replaced(kBase, "  - grid: {template: oc4, rows: 2, columns: 3, spacing: [2000, 1500], origin: [0, 0]}",
                                    "  - {name: T1, template: oc4}\n  - {name: T2, template: oc4, position: [3000, 0]}\n  - {name: T1, template: oc4, position: [6000, 0]}");
  const std::string m = errorOf(text);
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("exists already"), std::string::npos) << m;
  EXPECT_NE(m.find("T1."), std::string::npos) << m;
}

TEST(FarmYamlError, MissingRequiredKey) {
  const std::string m = errorOf(replaced(kBase, "length: 1500, ", ""));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("lines.S1: missing required key 'length'"), std::string::npos) << m;
}

TEST(FarmYamlError, BadChoiceListsTheChoices) {
  const std::string m = errorOf(replaced(kBase, "scheme: rk2", "scheme: rk9"));
  EXPECT_NE(m.find("solver.scheme: 'rk9' is not allowed; allowed: ab2, ab3, euler, heun, rk2, rk4"), std::string::npos) << m;
}

TEST(FarmYamlError, BadTableNamesTheRow) {
  const std::string m = errorOf(replaced(kBase, "EA: 7.536e8", "EA: [[0, 0], [0.02, 1e6], [0.01, 2e6]]"));
  EXPECT_NE(m.find("line_types.chain.EA[2]: the first column must increase strictly"), std::string::npos) << m;
}

TEST(FarmYamlError, BadOverrideNamesTheCommandLine) {
  const std::string m = errorOf(kBase, {"solver.dt=-1"});
  EXPECT_NE(m.find("command line (--set solver.dt=-1): solver.dt: -1 is out of range"), std::string::npos) << m;
  const std::string m2 = errorOf(kBase, {"solver.dtt=1"});
  EXPECT_NE(m2.find("unknown key 'dtt'"), std::string::npos) << m2;
}

TEST(FarmYamlError, SyntaxErrorGivesLineAndColumn) {
  const std::string m = errorOf("environment:\n  depth: [200\nsolver: {}\n");
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
}

TEST(FarmYamlError, StepsThatCannotBeTakenAreRefused) {
  // Once: zero steps and a run marked complete.
  const std::string m = errorOf(kBase, {"solver.duration=1.0e18"});
  EXPECT_NE(m.find("solver.duration: 1e+18 is out of range"), std::string::npos) << m;
  const std::string m2 = errorOf(kBase, {"solver.dt=1e-300"});
  EXPECT_NE(m2.find("solver.dt: 1e-300 is out of range"), std::string::npos) << m2;
}

TEST(FarmYamlError, DtTogetherWithCflIsAmbiguous) {
  const std::string m = errorOf(replaced(kBase, "dt: 0.002", "dt: 0.002, cfl: 0.5"));
  EXPECT_NE(m.find("solver.cfl: give either solver.dt or solver.cfl"), std::string::npos) << m;
}

TEST(FarmYamlError, FailureOfALineNotAttachedToThePoint) {
  const std::string text = std::string(kBase) + "failures:\n  - {point: T1.F1, lines: [T2.L1], time: 10}\n";
  const std::string m = errorOf(text);
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("failures[0].lines[0]: line 'T2.L1' is not attached to point 'T1.F1'"), std::string::npos) << m;
}

TEST(FarmYamlError, FailureWithoutATrigger) {
  const std::string m = errorOf(std::string(kBase) + "failures:\n  - {point: T1.F1, lines: [T1.L1]}\n");
  EXPECT_NE(m.find("failures[0]: a failure needs a trigger"), std::string::npos) << m;
}

TEST(FarmYaml, TemplateFailuresArePlacedWithEveryPlatform) {
  std::string text = replaced(kBase, "    lines:\n      L1:", "    failures:\n      - {point: F1, lines: [L1], tension: 3.0e6, joined: false}\n    lines:\n      L1:");
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  ASSERT_EQ(spec.failures.size(), 6u);  // one per placed platform
  const auto& f = spec.failures[4];
  EXPECT_EQ(spec.points[f.point].name, "T5.F1");
  EXPECT_EQ(spec.lines[f.lines[0]].name, "T5.L1");
  EXPECT_EQ(f.tension, 3.0e6);
  EXPECT_FALSE(f.joined);
  ASSERT_EQ(f.new_points.size(), 1u);
  EXPECT_EQ(spec.points[f.new_points[0]].name, "fail5@T5.F1/T5.L1");
  EXPECT_TRUE(spec.points[f.new_points[0]].dormant);
}

TEST(FarmYaml, BreakingDeclaresTwoBreakPointsPerBreakableLine) {
  std::string text = replaced(kBase, "EA: 7.536e8, BA: -1", "EA: 7.536e8, BA: -1, breaking_strength: 6.0e6");
  text += "breaking: {enabled: true, scale: 0.8}\n";
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  EXPECT_TRUE(spec.breaking.enabled);
  EXPECT_DOUBLE_EQ(spec.breaking.scale, 0.8);
  const auto& s1 = spec.lines.back();
  ASSERT_EQ(s1.break_points.size(), 2u);
  EXPECT_EQ(spec.points[s1.break_points[0]].name, "break1@S1");
  EXPECT_EQ(spec.points[s1.break_points[1]].name, "break2@S1");
  EXPECT_TRUE(spec.points[s1.break_points[1]].dormant);
  const std::string m = errorOf(text + "", {"breaking.scale=0"});
  EXPECT_NE(m.find("breaking.scale: 0 is out of range"), std::string::npos) << m;
}

TEST(FarmYaml, OverridesIndexLists) {
  const std::string text = std::string(kBase) + "failures:\n  - {point: T1.F1, lines: [T1.L1], time: 10}\n";
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text), {"failures.0.time=250", "failures.0.lines.0=T1.L1"});
  EXPECT_DOUBLE_EQ(spec.failures[0].time, 250.0);
  const std::string m = errorOf(text, {"failures.3.time=1"});
  EXPECT_NE(m.find("'3' is not an index of the list (0 to 0)"), std::string::npos) << m;
  const std::string m2 = errorOf(text, {"failures.0.time=-5"});
  EXPECT_NE(m2.find("command line (--set failures.0.time=-5): failures[0].time: -5 is out of range"), std::string::npos) << m2;
}

namespace {
const std::string kRods = std::string(kBase) + R"(rod_types:
  tube: {diameter: 1.0, mass_per_length: 300}
bodies:
  W: {position: [0, 0, -50], mass: 1000, inertia: [1, 1, 1]}
  H: {position: [100, 0, -20], orientation: [0, 0, 30], motion: {type: harmonic, amplitude: [1, 0, 0, 0, 0, 0], period: [10, 0, 0, 0, 0, 0]}}
rods:
  R1: {type: tube, attachment: body, body: W, end_a: [0, 0, 0], end_b: [0, 0, 5], segments: 2}
  R2: {type: tube, attachment: body, body: H, end_a: [0, 0, 0], end_b: [3, 0, 0]}
points:
  P: {type: body, body: H, position: [1, 0, 0]}
)";
}  // namespace

TEST(FarmYaml, RodsGetEndPointsAndBodiesOnAPathBecomePlatforms) {
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kRods));
  ASSERT_EQ(spec.rods.size(), 2u);
  EXPECT_EQ(spec.rods[0].kind, model::RodKind::Body);
  EXPECT_EQ(spec.rods[0].body, 0);
  // H moves on a path: it is a platform, and what rides on it is coupled to it.
  ASSERT_EQ(spec.bodies.size(), 1u);
  EXPECT_EQ(spec.platforms.back().name, "H");
  EXPECT_NEAR(spec.platforms.back().heading, deg2rad(30.0), 1e-15);
  EXPECT_EQ(spec.rods[1].kind, model::RodKind::Coupled);
  EXPECT_EQ(spec.rods[1].platform, static_cast<int>(spec.platforms.size()) - 1);
  int ends = 0;
  for (const auto& p : spec.points) {
    if (p.name == "R1.A" || p.name == "R1.B") {
      EXPECT_EQ(p.kind, model::PointKind::Rod);
      EXPECT_EQ(p.rod, 0);
      EXPECT_EQ(p.rod_end_b, p.name == "R1.B");
      ++ends;
    }
    if (p.name == "P") EXPECT_EQ(p.kind, model::PointKind::Coupled);
  }
  EXPECT_EQ(ends, 2);
}

TEST(FarmYamlError, UnknownRodType) {
  const std::string m = errorOf(replaced(kRods, "R2: {type: tube", "R2: {type: pipe"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("rods.R2.type: unknown rod type 'pipe'; allowed: tube"), std::string::npos) << m;
}

TEST(FarmYamlError, RodAttachmentNotAllowed) {
  const std::string m = errorOf(replaced(kRods, "attachment: body, body: W", "attachment: glued, body: W"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("rods.R1.attachment"), std::string::npos) << m;
  EXPECT_NE(m.find("fixed, body, pinned, free"), std::string::npos) << m;
}

TEST(FarmYamlError, RodOfZeroLength) {
  const std::string m = errorOf(replaced(kRods, "end_b: [0, 0, 5]", "end_b: [0, 0, 0]"));
  EXPECT_NE(m.find("rods.R1.end_b: a rod needs end_b apart from end_a"), std::string::npos) << m;
}

TEST(FarmYamlError, BodyOnAPathStartsLevel) {
  const std::string m = errorOf(replaced(kRods, "orientation: [0, 0, 30]", "orientation: [5, 0, 30]"));
  EXPECT_NE(m.find("bodies.H.orientation: a body on a prescribed motion starts level"), std::string::npos) << m;
}

TEST(FarmYaml, WavesAreReadIntoOneFieldForTheFarm) {
  const std::string text = replaced(kBase, "environment:\n  depth: 200\n",
                                    "environment:\n  depth: 200\n  waves: {type: jonswap, hs: 6, tp: 10, gamma: 2.0, "
                                    "heading: 30, components: 50, seed: 9, spreading: 2, directions: 3}\n");
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  const auto& w = spec.environment.waves;
  ASSERT_TRUE(w.active());
  EXPECT_EQ(w.components(), 150);  // 50 frequencies x 3 directions
  double m0 = 0.0;
  for (int i = 0; i < w.components(); ++i) m0 += 0.5 * w.amplitude(i) * w.amplitude(i);
  EXPECT_NEAR(4.0 * std::sqrt(m0), 6.0, 1e-12);
}

TEST(FarmYamlError, WaveTypeNotAllowed) {
  const std::string m = errorOf(replaced(kBase, "environment:\n  depth: 200\n",
                                         "environment:\n  depth: 200\n  waves: {type: stokes5, height: 3, period: 9}\n"));
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
  EXPECT_NE(m.find("environment.waves.type"), std::string::npos) << m;
  EXPECT_NE(m.find("still, regular, jonswap, pierson-moskowitz"), std::string::npos) << m;
}

TEST(FarmYamlError, RegularWaveWithoutPeriod) {
  const std::string m = errorOf(replaced(kBase, "environment:\n  depth: 200\n",
                                         "environment:\n  depth: 200\n  waves: {type: regular, height: 3}\n"));
  EXPECT_NE(m.find("environment.waves: missing required key 'period'"), std::string::npos) << m;
}

TEST(FarmYaml, CurrentScaledInTimeByATable) {
  const std::string text = replaced(kBase, "environment:\n  depth: 200\n",
                                    "environment:\n  depth: 200\n  current: [{z: 0, velocity: [1.5, 0, 0]}, {z: -200, velocity: [0.5, 0, 0]}]\n"
                                    "  current_scale: {rows: [[0, 0.0], [100, 1.0], [200, 0.5]]}\n");
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  const auto& e = spec.environment;
  EXPECT_DOUBLE_EQ(e.currentAt(0.0, 0.0, 0.0, -5.0).x(), 0.0);            // held before the table
  EXPECT_DOUBLE_EQ(e.currentAt(0.0, 0.0, 0.0, 50.0).x(), 0.75);           // half way up the ramp
  EXPECT_DOUBLE_EQ(e.currentAt(0.0, 0.0, -100.0, 150.0).x(), 0.75 * 1.0);  // profile 1.0 at -100 m, factor 0.75
  EXPECT_DOUBLE_EQ(e.currentAt(0.0, 0.0, 0.0, 1e6).x(), 0.75);            // held after it
}

TEST(FarmYaml, ACurrentFieldIsItsRowsOnTheirGrid) {
  // environment.current_field: rows of (x, z, t, ux, uz) on a 2 x 3 x 2 grid, in any order; at
  // a grid point the current is its row, between points multilinear (here the rows are a field
  // linear in x, z and t, which multilinear interpolation reproduces exactly), beyond the grid
  // held, and y (not a column) uniform.
  auto u = [](double x, double z, double t) { return Vec3(0.5 + 0.001 * x - 0.01 * z + 0.02 * t, 0.0, 0.003 * z); };
  std::string rows;
  for (double t : {10.0, 0.0})
    for (double z : {-200.0, 0.0, -50.0})
      for (double x : {100.0, -100.0}) {
        const Vec3 v = u(x, z, t);
        rows += std::string(rows.empty() ? "" : ", ") + "[" + std::to_string(x) + ", " + std::to_string(z) + ", " +
                std::to_string(t) + ", " + std::to_string(v.x()) + ", " + std::to_string(v.z()) + "]";
      }
  const std::string field = "environment.current_field={columns: [x, z, t, ux, uz], rows: [" + rows + "]}";
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase), {field});
  const auto& e = spec.environment;
  ASSERT_TRUE(e.current_field.active());
  EXPECT_TRUE(e.hasCurrent());
  for (double y : {-1e3, 0.0, 7.0})
    for (const Vec3& p : {Vec3(-100, y, -200), Vec3(30, y, -120), Vec3(99, y, -1)})
      for (double t : {0.0, 2.5, 9.0}) {
        // std::to_string keeps 6 decimals: the rows are u to 5e-7 m/s, interpolated as such.
        EXPECT_NEAR((e.currentAt(p.x(), p.y(), p.z(), t) - u(p.x(), p.z(), t)).norm(), 0.0, 1e-6) << p.transpose() << " " << t;
      }
  // Held beyond the grid in every coordinate.
  EXPECT_NEAR((e.currentAt(500, 0, 20, 50) - u(100, 0, 10)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((e.currentAt(-500, 0, -300, -5) - u(-100, -200, 0)).norm(), 0.0, 1e-6);
  // The guard's bound at a point is the largest speed there over the whole run.
  EXPECT_NEAR(e.maxCurrentSpeedAt(30, 0, -120), u(30, -120, 10).norm(), 1e-6);
  EXPECT_GE(e.maxCurrentSpeedAt(30, 0, -120), e.currentAt(30, 0, -120, 3.7).norm());

  // The same rows in a file, the default columns: x, y, z, t, ux, uy, uz.
  const std::string file = testfarms::writeTmp("current_rows.txt", "# x y z t ux uy uz\n0 0 0 0 1.0 0 0\n0 0 -200 0 0.2 0 0\n");
  const auto from_file = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                      {"environment.current_field={file: " + file + "}"});
  EXPECT_DOUBLE_EQ(from_file.environment.currentAt(55, -3, -100, 17).x(), 0.6);
}

TEST(FarmYaml, ABathymetryIsItsRowsOnTheirGrid) {
  // environment.seabed.bathymetry: rows (x, y, z) on a 3 x 2 grid, in any order, in a file; the
  // seabed's height between them bilinear (here the rows are bilinear, reproduced exactly),
  // beyond the grid held; the waves and the depth key keep the farm's depth.
  auto z = [](double x, double y) { return -120.0 + 0.1 * x + 0.02 * y; };
  std::string rows;
  for (double y : {50.0, -50.0})
    for (double x : {0.0, 300.0, -300.0}) rows += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z(x, y)) + "\n";
  const std::string file = testfarms::writeTmp("yaml_bathymetry.txt", "# x y z\n" + rows);
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                 {"environment.seabed={friction: 0.5, bathymetry: {file: " + file + "}}"});
  const auto& e = spec.environment;
  ASSERT_TRUE(e.bathymetry.active());
  EXPECT_EQ(e.seabed.friction, 0.5);
  for (const double x : {-300.0, -20.0, 250.0})
    for (const double y : {-50.0, 10.0}) EXPECT_NEAR(e.seabedAt(x, y), z(x, y), 1e-9) << x << " " << y;
  EXPECT_NEAR(e.seabedAt(900, -80), z(300, -50), 1e-9);
  const auto flat = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase), {});
  EXPECT_FALSE(flat.environment.bathymetry.active());
  EXPECT_EQ(flat.environment.seabedAt(1e3, -4e2), -flat.environment.depth);
  EXPECT_TRUE(flat.warnings.empty());
  // Anchors below the seabed are said: the seabed here rises to -190 m at x >= 0 (T1.A1 at
  // x = 418.8 m, and the anchors of the grid's other columns), the farm's anchors are at -200 m.
  const auto buried = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                   {"environment.seabed={bathymetry: {rows: [[-10, 0, -200], [0, 0, -190]]}}"});
  ASSERT_FALSE(buried.warnings.empty());
  EXPECT_NE(buried.warnings[0].find("point T1.A1 at z = -200 m is 10 m below the seabed there"), std::string::npos)
      << buried.warnings[0];
  for (const auto& w : buried.warnings)  // the first column's A2 at x = -837.6 m: on the seabed
    EXPECT_TRUE(w.find("T1.A2 ") == std::string::npos && w.find("T4.A2 ") == std::string::npos) << w;
  EXPECT_EQ(buried.warnings.size(), 10u);  // A1 of all six platforms, A2 of the four at x >= 2000 - 837.6
}

TEST(FarmYamlError, ABathymetryMustFillItsGrid) {
  std::string m = errorOf(kBase, {"environment.seabed={bathymetry: {rows: [[0, 0, -100], [10, 0, -99], [0, 5, -100]]}}"});
  EXPECT_NE(m.find("3 rows for a grid of 2 x 2 = 4 points (x, y)"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.seabed={bathymetry: {rows: [[0, 0, -100], [10, 0, -99], [0, 5, -1], [0, 0, -2]]}}"});
  EXPECT_NE(m.find("row 4 gives a grid point (x, y) another row gave already"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.seabed={bathymetry: {rows: [[0, 0]]}}"});
  EXPECT_NE(m.find("bathymetry.rows[0]: expected a list of 3 numbers"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.seabed={bathymetry: {grid: 1}}"});
  EXPECT_NE(m.find("rows"), std::string::npos) << m;
}

TEST(FarmYamlError, ACurrentFieldMustFillItsGrid) {
  const std::string two = "environment.current_field={columns: [z, t, ux], rows: [[0, 0, 1], [-10, 0, 1], [0, 5, 1]";
  std::string m = errorOf(kBase, {two + "]}"});
  EXPECT_NE(m.find("3 rows for a grid of 1 x 1 x 2 x 2 = 4 points"), std::string::npos) << m;
  m = errorOf(kBase, {two + ", [0, 5, 2]]}"});
  EXPECT_NE(m.find("row 4 gives a grid point (x, y, z, t) another row gave already"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.current_field={columns: [z, w], rows: [[0, 1]]}"});
  EXPECT_NE(m.find("'w' is not a column of a current field; allowed: x, y, z, t, ux, uy, uz"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.current_field={columns: [z, t], rows: [[0, 1]]}"});
  EXPECT_NE(m.find("no velocity column"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.current_field={rows: [[0, 0, 0, 0, 1, 0, 0]]}",
                      "environment.current=[{z: 0, velocity: [1, 0, 0]}]"});
  EXPECT_NE(m.find("give environment.current or environment.current_field, not both"), std::string::npos) << m;
}

TEST(FarmYaml, AnElevationRecordIsTheSeaOfItsFourierSeries) {
  // environment.waves type elevation: a record of the elevation at the origin, sampled every
  // `step` over its length and taken as one period. A record of a mean level plus two harmonics
  // of its 12 s length and one above max_omega: the sea's elevation at the origin is the record
  // at every sample without the mean and the cut term, and each term travels as a linear wave.
  const double T = 12.0, w1 = 2 * kPi / T, w3 = 3 * w1, w_hi = 25 * w1;
  auto record = [&](double t) {
    return 0.3 + 0.5 * std::sin(w1 * t) + 0.2 * std::cos(w3 * t + 0.4) + 0.05 * std::sin(w_hi * t);
  };
  std::string text;
  for (int n = 0; n <= 120; ++n) text += std::to_string(0.1 * n) + " " + std::to_string(record(0.1 * n)) + "\n";
  const std::string file = testfarms::writeTmp("record.txt", text);
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                 {"environment.waves={type: elevation, file: " + file + ", step: 0.1, max_omega: 5, ramp: 0}"});
  const env::WaveField& sea = spec.environment.waves;
  const double depth = spec.environment.depth, g = spec.environment.gravity;
  const double k1 = env::waveNumber(w1, depth, g), k3 = env::waveNumber(w3, depth, g);
  for (int n = 0; n < 120; n += 7)
    for (double x : {0.0, 80.0}) {
      const double t = 0.1 * n;
      // std::to_string rounds the record to 5e-7 m; the series of those samples holds the
      // rounding as tiny terms of every frequency: 1e-5 m covers their sum.
      const double expected = 0.5 * std::sin(w1 * t - k1 * x) + 0.2 * std::cos(w3 * t - k3 * x + 0.4);
      EXPECT_NEAR(sea.elevation(x, 0.0, t), expected, 1e-5) << "t " << t << " x " << x;
    }
  // The default ramp: two periods of the largest component (the 12 s one).
  const auto ramped = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                   {"environment.waves={type: elevation, file: " + file + ", max_omega: 5}"});
  EXPECT_NEAR(ramped.environment.waves.rampDuration(), 2 * T, 1e-9);
  std::string m = errorOf(kBase, {"environment.waves={type: elevation, rows: [[0, 1], [1, 2]], step: 5}"});
  EXPECT_NE(m.find("fewer than two samples"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.waves={type: elevation, rows: [[0, 1], [1, 1], [2, 1]]}"});
  EXPECT_NE(m.find("has no wave component"), std::string::npos) << m;
}

TEST(FarmYamlError, CurrentScaleWithoutACurrent) {
  const std::string m = errorOf(replaced(kBase, "environment:\n  depth: 200\n",
                                         "environment:\n  depth: 200\n  current_scale: {rows: [[0, 1], [10, 2]]}\n"));
  EXPECT_NE(m.find("environment.current_scale: current_scale scales environment.current, which is not given"),
            std::string::npos) << m;
}

// Inputs that once hung or escaped as exit 1 (the issue "Reliability you can prove"): each is
// now bad input, exit 2, with a location.
TEST(FarmYamlError, SizesAFarmCanAskForAreBounded) {
  // A 100000 x 100000 grid: 1e10 platforms, an int counter overflowed and the expansion hung.
  std::string m = errorOf(kBase, {"layout.0.grid.rows=100000", "layout.0.grid.columns=100000"});
  EXPECT_NE(m.find("rows x columns = 10000000000 platforms; a farm holds at most 100000"), std::string::npos) << m;
  // 100000 components in 1000 directions each: 1e8 wave components, a sea that never built.
  m = errorOf(kBase, {"environment.waves={type: jonswap, hs: 6, tp: 10, components: 100000, spreading: 2, directions: 1000}"});
  EXPECT_NE(m.find("components x directions = 100000000 wave components; at most 100000"), std::string::npos) << m;
  // Line nodes in all: 60 lines of 1e6 segments.
  m = errorOf(replaced(kBase, "segments: 30,", "segments: 100000,"), {"layout.0.grid.rows=100", "layout.0.grid.columns=10",
                                                                      "templates.oc4.lines.L1.segments=100000"});
  EXPECT_NE(m.find("line nodes in all; a farm holds at most 50000000"), std::string::npos) << m;
}

TEST(FarmYamlError, NamedFilesMustBeRegularFilesOfBoundedSize) {
  // A directory, a device read without end, a name beyond the file system's limit.
  for (const auto& [include, expected] :
       std::vector<std::pair<std::string, std::string>>{{".", "it is a directory, not a file"},
                                                        {"/dev/zero", "it is not a regular file"},
                                                        {std::string(5000, 'a') + ".yaml", "the name is too long"}}) {
    const std::string m = errorOf("include: [" + include + "]\n" + kBase);
    EXPECT_NE(m.find(":1:11: include[0]: included file"), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

TEST(FarmYamlError, MalformedFlowMapsAndHugeIndicesAreBadInput) {
  // yaml-cpp takes a flow map with a double comma and fails only when it is walked.
  std::string m = errorOf(replaced(kBase, "depth: 200", "{depth: 200,, water_density: 1025}"));
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
  // An index beyond any integer type: "stoul" escaped as exit 1.
  m = errorOf(kBase, {"layout.99999999999999999999.name=x"});
  EXPECT_NE(m.find("'99999999999999999999' is not an index of the list"), std::string::npos) << m;
}

TEST(FarmYamlError, AnOverrideWithoutAValueIsRefused) {
  // `solver.dt=` and `solver=~` once left the defaults in place without a word.
  for (const std::string ov : {"solver.dt=", "solver=~"}) {
    const std::string m = errorOf(kBase, {ov});
    EXPECT_NE(m.find("--set '" + ov + "': no value (empty or null)"), std::string::npos) << m;
  }
}

TEST(FarmYaml, TemplateExtendsAnotherAndOverridesItsKeys) {
  // configs/oc4_floating.yaml's platform with damping and a thrust added, one fairlead moved
  // and one added, without copying the body (the paper's demonstration needed the copy).
  const std::string text = "include: [" + testfarms::sourcePath("configs/oc4_chain.yaml") + ", " +
                           testfarms::sourcePath("configs/oc4_floating.yaml") + R"(]
environment: {depth: 200}
templates:
  oc4_damped:
    extends: oc4_float
    body:
      damping_linear: [1e5, 1e5, 2e5, 0, 0, 0]
      external: [8e5, 0, 0, 0, 0, 0]
    points:
      F2: {type: coupled, position: [-40.0, 0.0, -15.0]}
      F4: {type: coupled, position: [0.0, 0.0, -14.0]}
  oc4_damped_light:
    extends: oc4_damped
    body: {mass: 1.4e7}
layout:
  - {name: P, template: [oc4_damped_light, oc4_mooring], position: [0, 0]}
)";
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", text));
  ASSERT_EQ(spec.bodies.size(), 1u);
  const model::Body& b = spec.bodies[0];
  EXPECT_EQ(b.mass, 1.4e7);                        // the last override
  EXPECT_EQ(b.volume, 13917.0);                    // from oc4_float
  EXPECT_EQ(b.hydrostatic(2, 2), 3.744e6);         // from oc4_float
  EXPECT_EQ(b.added_mass(2, 2), 1.47e7);           // from oc4_float
  EXPECT_EQ(b.damping_linear(2, 2), 2e5);             // from oc4_damped
  EXPECT_EQ(b.external[0], 8e5);                   // from oc4_damped
  int fairleads = 0;
  for (const model::Point& p : spec.points) {
    if (p.name == "P.F2") EXPECT_NEAR(p.position.z(), -15.0, 1e-12);
    fairleads += p.name == "P.F1" || p.name == "P.F2" || p.name == "P.F3" || p.name == "P.F4";
  }
  EXPECT_EQ(fairleads, 4);  // F1, F3 inherited, F2 replaced, F4 added
  EXPECT_EQ(spec.lines.size(), 3u);
}

TEST(FarmYamlError, TemplateExtendingAnUnknownOrItselfInACircle) {
  const std::string unknown = errorOf(replaced(kBase, "  oc4:\n", "  oc4:\n    extends: oc5\n"));
  EXPECT_NE(unknown.find("extends 'oc5', which is not a template; allowed: oc4"), std::string::npos) << unknown;
  EXPECT_TRUE(std::regex_search(unknown, kLocated)) << unknown;
  const std::string circle = errorOf(replaced(kBase, "  oc4:\n", "  a:\n    extends: b\n  b:\n    extends: a\n  oc4:\n"));
  EXPECT_NE(circle.find("extend each other in a circle: a -> b -> a"), std::string::npos) << circle;
}

TEST(FarmYaml, RadialMooringPatternByCountAndAngle) {
  // configs/oc4_floating.yaml's oc4_mooring typed point by point, and the same by count and
  // angle: anchors at 837.6 m, 60 + 120 i degrees, on oc4_float's fairleads. The config's
  // coordinates are rounded to the millimetre (725.383 for 837.6 sin 60 = 725.3826).
  const std::string include = "include: [" + testfarms::sourcePath("configs/oc4_chain.yaml") + ", " +
                              testfarms::sourcePath("configs/oc4_floating.yaml") + "]\nenvironment: {depth: 200}\n";
  const auto typed = io::readFarm(testfarms::writeTmp("typed.yaml", include + R"(
layout:
  - {name: P, template: [oc4_float, oc4_mooring], position: [0, 0]}
)"));
  const auto radial = io::readFarm(testfarms::writeTmp("radial.yaml", include + R"(
templates:
  three_legs:
    radial: {count: 3, first_angle: 60, anchor: {radius: 837.6, z: -200},
             line: {type: oc4_chain, length: 835.35, segments: 20}}
layout:
  - {name: P, template: [oc4_float, three_legs], position: [0, 0]}
)"));
  ASSERT_EQ(radial.points.size(), typed.points.size());
  ASSERT_EQ(radial.lines.size(), typed.lines.size());
  for (const model::Point& p : typed.points) {
    const auto it = std::find_if(radial.points.begin(), radial.points.end(), [&](const model::Point& q) { return q.name == p.name; });
    ASSERT_NE(it, radial.points.end()) << p.name;
    EXPECT_LT((it->position - p.position).norm(), 1e-3) << p.name;
    EXPECT_EQ(it->kind, p.kind) << p.name;
  }
  for (std::size_t k = 0; k < typed.lines.size(); ++k) {
    EXPECT_EQ(radial.lines[k].name, typed.lines[k].name);
    EXPECT_EQ(radial.lines[k].length, typed.lines[k].length);
  }
  // With its own fairleads (radius and depth) it is a whole mooring on a fixed platform.
  const auto own = io::readFarm(testfarms::writeTmp("own.yaml", include + R"(
templates:
  six_legs:
    radial: {count: 6, anchor: {radius: 800, z: -200}, fairlead: {radius: 40, z: -14},
             line: {type: oc4_chain, length: 770, segments: 10}, names: {line: M}}
layout:
  - {name: Q, template: six_legs, position: [0, 0]}
)"));
  ASSERT_EQ(own.lines.size(), 6u);
  EXPECT_EQ(own.lines[5].name, "Q.M6");
  const auto f4 = std::find_if(own.points.begin(), own.points.end(), [](const model::Point& q) { return q.name == "Q.F4"; });
  ASSERT_NE(f4, own.points.end());
  EXPECT_LT((f4->position - Vec3(-40.0, 0.0, -14.0)).norm(), 1e-9);  // 180 degrees
}

TEST(FarmYamlError, RadialPatternWithoutFairleadsToHangFrom) {
  // No `fairlead` and no platform template with F1..F3 placed with it: the generated lines'
  // ends are refused at the pattern's line, naming the missing point.
  const std::string m = errorOf(replaced(kBase, "layout:\n", R"(  legs:
    radial: {count: 3, anchor: {radius: 800, z: -200}, line: {type: chain, length: 800}}
layout:
  - {name: X, template: legs, position: [9000, 9000]}
)"));
  EXPECT_NE(m.find("'F1' is not a point of template"), std::string::npos) << m;
  EXPECT_TRUE(std::regex_search(m, kLocated)) << m;
}

TEST(FarmYaml, WindAndARotorFromTheTurbineTemplate) {
  // farm/oc4_floating_wind.yaml: the rotor comes from configs/nrel5mw_rotor.yaml's template,
  // which extends oc4_float; --set reaches both the farm's wind and the included template.
  const auto spec = io::readFarm(testfarms::sourcePath("farm/oc4_floating_wind.yaml"),
                                 {"environment.wind.heading=90", "templates.oc4_turbine.body.rotor.relative_velocity=false"});
  EXPECT_DOUBLE_EQ(spec.environment.wind.speed, 10.0);
  EXPECT_DOUBLE_EQ(spec.environment.wind.turbulence, 0.15);
  EXPECT_NEAR(spec.environment.wind.direction().y(), 1.0, 1e-15);
  ASSERT_EQ(spec.bodies.size(), 1u);
  ASSERT_EQ(spec.bodies[0].rotors.size(), 1u);
  const model::Rotor& r = spec.bodies[0].rotors[0];
  EXPECT_FALSE(r.relative);
  EXPECT_DOUBLE_EQ(r.hub.z(), 90.0);
  EXPECT_DOUBLE_EQ(r.thrust(10.0), 691.496e3);
  EXPECT_DOUBLE_EQ(r.thrust(1.0), 171.7e3);   // held below cut-in
  EXPECT_DOUBLE_EQ(r.thrust(30.0), 369.3e3);  // and above cut-out
  EXPECT_DOUBLE_EQ(spec.bodies[0].mass, 1.40727e7);  // the rest of oc4_float's body stays
  const auto bare = io::readFarm(testfarms::sourcePath("farm/oc4_floating_wind.yaml"), {"templates.oc4_turbine.body.rotor=none"});
  EXPECT_TRUE(bare.bodies[0].rotors.empty());
}

TEST(FarmYamlError, WindAndRotorKeysAreChecked) {
  const std::string farm = testfarms::sourcePath("farm/oc4_floating_wind.yaml");
  auto error = [&](const std::vector<std::string>& overrides) {
    try {
      io::readFarm(farm, overrides);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no InputError";
    return std::string();
  };
  std::string m = error({"environment.wind.speed=0"});
  EXPECT_NE(m.find("environment.wind.speed: 0 is out of range; allowed: 0 < x <= 100 [m/s]"), std::string::npos) << m;
  m = error({"environment.wind.turbulance=0.1"});
  EXPECT_NE(m.find("unknown key 'turbulance'"), std::string::npos) << m;
  EXPECT_NE(m.find("length_scale"), std::string::npos) << m;
  m = error({"environment.wind.period=1"});
  EXPECT_NE(m.find("period x cutoff must be >= 1"), std::string::npos) << m;
  m = error({"templates.oc4_turbine.body.rotor.thrust.rows=[[5, 1.0e5], [4, 2.0e5]]"});
  EXPECT_NE(m.find("the first column must increase strictly"), std::string::npos) << m;
  m = error({"templates.oc4_turbine.body.rotor.thrust.rows=[[4, -1.0e5], [5, 2.0e5]]"});
  EXPECT_NE(m.find("thrusts must be >= 0 N"), std::string::npos) << m;
  m = error({"templates.oc4_turbine.body.rotor.hubb=[0, 0, 90]"});
  EXPECT_NE(m.find("allowed keys here: hub, relative_velocity, thrust"), std::string::npos) << m;
  EXPECT_NE(m.find("command line (--set templates.oc4_turbine.body.rotor.hubb"), std::string::npos) << m;  // where it came from
}

TEST(FarmYaml, AListedSeaReadsItsComponentsInlineOrFromAFile) {
  // environment.waves type listed: rows [omega, amplitude, phase, heading] (rad/s, m, deg, deg),
  // or the same table in a file; a component is the regular wave of its numbers.
  const std::string inline_sea = "environment.waves={type: listed, rows: [[0.6981317007977318, 1.5, 30, 10], "
                                 "[1.1, 0.4, 0, 0]], ramp: 0}";
  const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase), {inline_sea});
  const std::string table = testfarms::writeTmp("components.txt", "# omega amplitude phase heading\n"
                                                                  "0.6981317007977318, 1.5, 30, 10\n1.1 0.4 0 0\n");
  const auto from_file = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                      {"environment.waves={type: listed, file: " + table + ", ramp: 0}"});
  env::WaveSpec one;
  one.kind = env::WaveSpec::Kind::Regular;
  one.height = 3.0, one.period = 9.0, one.phase = deg2rad(30.0), one.heading = deg2rad(10.0), one.ramp = 0.0;
  env::WaveSpec two = one;
  two.height = 0.8, two.period = 2.0 * kPi / 1.1, two.phase = 0.0, two.heading = 0.0;
  const env::WaveField a(one, 200.0, 9.80665), b(two, 200.0, 9.80665);
  for (double t : {0.0, 4.0, 31.0})
    for (double x : {0.0, 150.0}) {
      const double eta = a.elevation(x, 20.0, t) + b.elevation(x, 20.0, t);
      EXPECT_NEAR(spec.environment.waves.elevation(x, 20.0, t), eta, 1e-12);  // the same sum, in another order
      EXPECT_EQ(from_file.environment.waves.elevation(x, 20.0, t), spec.environment.waves.elevation(x, 20.0, t));
    }
  // One component is a sea too: the regular wave of its numbers.
  const auto one_row = io::readFarm(testfarms::writeTmp("yaml_case.yaml", kBase),
                                    {"environment.waves={type: listed, rows: [[0.6981317007977318, 1.5, 30, 10]], ramp: 0}"});
  for (double t : {0.0, 4.0, 31.0}) EXPECT_NEAR(one_row.environment.waves.elevation(150.0, 20.0, t), a.elevation(150.0, 20.0, t), 1e-12);
  std::string m = errorOf(kBase, {"environment.waves={type: listed, rows: [[0, 1, 0, 0], [1, 1, 0, 0]]}"});
  EXPECT_NE(m.find("omega must be > 0 rad/s"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.waves={type: listed, rows: [[0.5, 1, 0], [1, 1, 0]]}"});
  EXPECT_NE(m.find("rows[0]: expected a list of 4 numbers, found 3"), std::string::npos) << m;
  m = errorOf(kBase, {"environment.waves={type: listed, rows: [[0.5, 1, 0, 0], [1, 1, 0, 0]], hs: 2}"});
  EXPECT_NE(m.find("unknown key 'hs'"), std::string::npos) << m;
}

TEST(FarmYamlError, ADampingMatrixThatAddsEnergyIsRefused) {
  // damping_linear as 6 rows: a coupled matrix is read; one whose symmetric part has a
  // negative eigenvalue (here B15 larger than sqrt(B11 B55)) is refused, naming the key.
  const std::string farm = testfarms::sourcePath("farm/oc4_floating.yaml");
  const std::string rows = "[[1e5, 0, 0, 0, B15, 0], [0, 1e5, 0, 0, 0, 0], [0, 0, 1e5, 0, 0, 0], "
                           "[0, 0, 0, 1e8, 0, 0], [B15, 0, 0, 0, 1e8, 0], [0, 0, 0, 0, 0, 1e8]]";
  auto with = [&](const std::string& b15) {
    std::string r = rows;
    for (std::size_t at; (at = r.find("B15")) != std::string::npos;) r.replace(at, 3, b15);
    return std::vector<std::string>{"templates.oc4_float.body.damping_linear=" + r};
  };
  const auto spec = io::readFarm(farm, with("-2e6"));  // sqrt(1e5 x 1e8) = 3.16e6: fine
  EXPECT_EQ(spec.bodies[0].damping_linear(0, 4), -2e6);
  EXPECT_EQ(spec.bodies[0].damping_linear(4, 0), -2e6);
  try {
    io::readFarm(farm, with("-5e6"));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("damping_linear: a damping matrix must not add energy"), std::string::npos) << m;
  }
}

// The key table (io/Keys.cpp) is what the reader checks: each section's keys, each number's
// range, each default; farm/README.md and farm/moorfarm.schema.json are generated from it
// (tests/scripts/farm_keys.py, ctest docs.farm_keys_current).
TEST(KeyTable, DefaultsAreTheSpecsDefaultsAndSchemesAreTheIntegrators) {
  const system::SolverSpec solver;
  const system::StaticsSpec statics;
  const system::OutputSpec output;
  const system::BreakingSpec breaking;
  auto fallback = [](const char* section, const char* key) { return io::keys::section(section)[key].fallback; };
  const auto& scheme = io::keys::section("solver")["scheme"];
  EXPECT_EQ(scheme.choices, solve::integratorNames());
  EXPECT_EQ(scheme.choices.at(static_cast<int>(scheme.fallback)), solver.scheme);
  EXPECT_EQ(fallback("solver", "dt"), solver.dt);
  EXPECT_EQ(fallback("solver", "cfl"), solver.cfl);
  EXPECT_EQ(fallback("solver", "dt_margin"), solver.dt_margin);
  EXPECT_EQ(fallback("solver", "duration"), solver.duration);
  EXPECT_EQ(fallback("solver", "accuracy"), solver.accuracy);
  EXPECT_EQ(fallback("solver", "accuracy_window"), solver.accuracy_window);
  EXPECT_EQ(fallback("solver", "accuracy_checks"), solver.accuracy_checks);
  EXPECT_EQ(fallback("statics", "enabled"), statics.enabled ? 1.0 : 0.0);
  EXPECT_EQ(fallback("statics", "tolerance"), statics.tolerance);
  EXPECT_EQ(fallback("statics", "max_iterations"), statics.max_iterations);
  EXPECT_EQ(fallback("statics", "cfl"), statics.cfl);
  EXPECT_EQ(fallback("statics", "relax_masses"), statics.relax_masses ? 1.0 : 0.0);
  EXPECT_EQ(fallback("output", "interval"), output.interval);
  EXPECT_EQ(fallback("output", "points"), output.points ? 1.0 : 0.0);
  EXPECT_EQ(fallback("output", "node_positions"), output.node_positions ? 1.0 : 0.0);
  EXPECT_EQ(fallback("output", "segment_tensions"), output.segment_tensions ? 1.0 : 0.0);
  EXPECT_EQ(fallback("breaking", "enabled"), breaking.enabled ? 1.0 : 0.0);
  EXPECT_EQ(fallback("breaking", "scale"), breaking.scale);
  const env::Environment environment;
  EXPECT_TRUE(io::keys::section("environment")["depth"].required);
  EXPECT_EQ(fallback("environment", "water_density"), environment.water_density);
  EXPECT_EQ(fallback("environment", "gravity"), environment.gravity);
  EXPECT_EQ(fallback("environment.seabed", "stiffness"), environment.seabed.stiffness);
  EXPECT_EQ(fallback("environment.seabed", "damping"), environment.seabed.damping);
  EXPECT_EQ(fallback("environment.seabed", "friction"), environment.seabed.friction);
  EXPECT_EQ(fallback("environment.seabed", "friction_velocity"), environment.seabed.friction_velocity);
  const env::WaveSpec waves;
  for (const char* key : {"type", "height", "period", "hs", "tp"}) EXPECT_TRUE(io::keys::section("environment.waves")[key].required);
  EXPECT_EQ(fallback("environment.waves", "gamma"), waves.gamma);
  EXPECT_EQ(fallback("environment.waves", "components"), waves.components);
  EXPECT_EQ(fallback("environment.waves", "seed"), static_cast<double>(waves.seed));
  EXPECT_EQ(fallback("environment.waves", "w_min"), waves.w_min_factor);
  EXPECT_EQ(fallback("environment.waves", "w_max"), waves.w_max_factor);
  EXPECT_EQ(fallback("environment.waves", "cutoff"), waves.cutoff);
  EXPECT_EQ(fallback("environment.waves", "spreading"), waves.spreading);
  EXPECT_EQ(fallback("environment.waves", "cache_step"), waves.cache_step);
  EXPECT_EQ(fallback("environment.waves", "cache_distance"), waves.cache_distance);
  const env::WindSpec wind;
  EXPECT_TRUE(io::keys::section("environment.wind")["speed"].required);
  EXPECT_EQ(fallback("environment.wind", "cutoff"), wind.cutoff);
  EXPECT_EQ(fallback("environment.wind", "ramp"), wind.ramp);
  EXPECT_EQ(fallback("environment.wind", "turbulence"), wind.turbulence);
  EXPECT_EQ(fallback("environment.wind", "seed"), static_cast<double>(wind.seed));
  const system::FailureSpec failure;
  EXPECT_EQ(fallback("failures[]", "time"), failure.time);
  EXPECT_EQ(fallback("failures[]", "tension"), failure.tension);
  EXPECT_EQ(fallback("failures[]", "joined"), failure.joined ? 1.0 : 0.0);
  const model::LineType line;
  const model::RodType rod;
  for (const char* key : {"diameter", "mass_per_length", "EA"}) EXPECT_TRUE(io::keys::section("line_types.NAME")[key].required);
  EXPECT_EQ(fallback("line_types.NAME", "BA"), line.BA);
  EXPECT_EQ(fallback("line_types.NAME", "Cd"), line.Cd);
  EXPECT_EQ(fallback("line_types.NAME", "Ca"), line.Ca);
  EXPECT_EQ(fallback("line_types.NAME", "CdAx"), line.CdAx);
  EXPECT_EQ(fallback("line_types.NAME", "CaAx"), line.CaAx);
  EXPECT_EQ(fallback("line_types.NAME", "EI"), line.EI);
  EXPECT_EQ(fallback("line_types.NAME", "breaking_strength"), line.breaking_strength);
  for (const char* key : {"diameter", "mass_per_length"}) EXPECT_TRUE(io::keys::section("rod_types.NAME")[key].required);
  EXPECT_EQ(fallback("rod_types.NAME", "Cd"), rod.Cd);
  EXPECT_EQ(fallback("rod_types.NAME", "Ca"), rod.Ca);
  EXPECT_EQ(fallback("rod_types.NAME", "CdAx"), rod.CdAx);
  EXPECT_EQ(fallback("rod_types.NAME", "CdEnd"), rod.CdEnd);
  EXPECT_EQ(fallback("rod_types.NAME", "CaEnd"), rod.CaEnd);
}

TEST(KeyTable, EveryBoundKeysDefaultIsItsStructsAndReadsIntoItsMember) {
  // A key bound to a struct's member (readBound) has the member's default-made value as its
  // table default (both "derived", NaN, for a default the reader works out), and a farm
  // that sets it changes that member and no other bound one.
  int bound = 0;
  for (const io::keys::Section& section : io::keys::table())
    for (const io::keys::Key& key : section.keys) {
      if (!key.member) continue;
      ++bound;
      ASSERT_TRUE(key.initial) << section.path << "." << key.name;
      const double initial = key.initial();
      if (key.required) continue;
      if (std::isnan(key.fallback)) EXPECT_TRUE(std::isnan(initial)) << section.path << "." << key.name;
      else EXPECT_EQ(key.fallback, initial) << section.path << "." << key.name;
    }
  EXPECT_GE(bound, 27);  // seabed 4, line types 8, rod types 7, points 4, shared-line points 4, ...
  // Read into its own member: each bound number of a line type, set to a value in its range
  // that no default has, lands there.
  const std::string farm = std::string(kBase);
  const io::keys::Section& lt = io::keys::section("line_types.NAME");
  for (const io::keys::Key& key : lt.keys) {
    if (!key.member) continue;
    // A viscoelastic key needs a viscoelastic line: BA a number, a dynamic stiffness above EA.
    const bool visco = key.name.find("_dynamic") != std::string::npos;
    std::vector<std::string> context;
    if (visco) context.push_back("line_types.chain.BA=1.0e6");
    if (visco && key.name != "EA_dynamic") context.push_back("line_types.chain.EA_dynamic=1.0e9");
    const double v = key.name == "diameter" ? 0.0777 : key.name == "EA_dynamic" ? 1.23456e9 : 0.123456;
    std::vector<std::string> set = context;
    set.push_back("line_types.chain." + key.name + "=" + std::to_string(v));
    const auto spec = io::readFarm(testfarms::writeTmp("yaml_case.yaml", farm), set);
    model::LineType t = spec.line_types.at(0);
    EXPECT_EQ(key.member(&t), std::stod(std::to_string(v))) << key.name;
    // Every other bound member keeps the file's value.
    const auto base = io::readFarm(testfarms::writeTmp("yaml_case.yaml", farm), context).line_types.at(0);
    for (const io::keys::Key& other : lt.keys)
      if (other.member && other.name != key.name) {
        model::LineType b = base;
        EXPECT_EQ(other.member(&t), other.member(&b)) << key.name << " moved " << other.name;
      }
  }
}

TEST(KeyTable, TheReaderHoldsEveryNumberToItsRangeAndEverySectionToItsKeys) {
  // Every number of every section in the table, set just outside its range (at an open end,
  // the end itself), is refused naming the dotted key; at the range's closed end, or just
  // inside an open one, it reads. An unknown key in each section is refused listing the
  // table's keys.
  // A named object's section ("line_types.NAME") is tried on one object of the base farm.
  const std::string base_farm = std::regex_replace(std::string(kBase), std::regex("origin: \\[0, 0\\]\\}\n"),
                                                   "origin: [0, 0]}\n  - {name: P1, template: oc4, position: [9000, 9000]}\n") + "rod_types:\n  tube: {diameter: 1.0, mass_per_length: 10}\n" +
                                "points:\n  P9: {type: free, position: [0, 0, -50], mass: 1}\n" +
                                "rods:\n  R9: {type: tube, attachment: free, end_a: [0, 0, -50], end_b: [0, 0, -40]}\n" +
                                "failures:\n  - {point: T1.F1, lines: [T1.L1], time: 100}\n" +
                                // A farm-level body with a rotor and a load, a shared line with
                                // a point; below, a current profile, a radial pattern placed and
                                // the template oc4 on a harmonic motion.
                                "bodies:\n  B9: {position: [0, 5000, -50], mass: 1000, inertia: [1, 1, 1], volume: 0.5, "
                                "rotor: {hub: [0, 0, 1], thrust: {rows: [[0, 0], [10, 1]]}}, "
                                "external_loads: [{at: [0, 0, 0], force: [1, 0, 0]}]}\n" +
                                "shared_lines:\n  SL: {from: P1.F1, to: P1.F2, type: chain, along: [{length: 700, "
                                "segments: 5}, {point: X, mass: 10}, {length: 700, segments: 5}]}\n";
  std::string with_objects = replaced(base_farm, "environment:\n  depth: 200\n",
                                      "environment:\n  depth: 200\n  current: [{z: 0, velocity: [0.5, 0, 0]}]\n");
  with_objects = replaced(with_objects, "templates:\n  oc4:\n",
                          "templates:\n  spread:\n    radial: {count: 3, anchor: {radius: 800, z: -200}, fairlead: "
                          "{radius: 40, z: -14}, line: {type: chain, length: 790, segments: 5}, names: {anchor: AA}}\n"
                          "  oc4:\n    motion: {type: harmonic, amplitude: [1, 0, 0, 0, 0, 0], period: [100, 0, 0, 0, 0, 0]}\n");
  with_objects = replaced(with_objects, "  - {name: P1, template: oc4, position: [9000, 9000]}\n",
                          "  - {name: P1, template: oc4, position: [9000, 9000]}\n"
                          "  - {name: P2, template: spread, position: [20000, 20000]}\n");
  auto object = [](const std::string& path, const io::keys::Key* key = nullptr) {
    if (path.rfind("line_types.NAME", 0) == 0) return "line_types.chain" + path.substr(15);
    if (path == "rod_types.NAME") return std::string("rod_types.tube");
    if (path == "lines.NAME") return std::string("lines.S1");
    if (path == "points.NAME") return std::string("points.P9");
    if (path == "rods.NAME") return std::string("rods.R9");
    if (path == "failures[]") return std::string("failures.0");
    if (path == "layout[]") return std::string("layout.1");  // the placement after the grid
    if (path == "layout[].grid") return std::string("layout.0.grid");
    if (path == "environment.current[]") return std::string("environment.current.0");
    if (path == "bodies.NAME.external_loads[]") return std::string("bodies.B9.external_loads.0");
    if (path.rfind("bodies.NAME", 0) == 0) return "bodies.B9" + path.substr(11);
    if (path.rfind("templates.NAME.radial", 0) == 0) return "templates.spread" + path.substr(14);
    if (path.rfind("templates.NAME", 0) == 0) return "templates.oc4" + path.substr(14);
    if (path == "shared_lines.NAME") return std::string("shared_lines.SL");
    // A section entry, or the point between the two (its keys).
    if (path == "shared_lines.NAME.along[]")
      return std::string(key != nullptr && key->applies == "point" ? "shared_lines.SL.along.1" : "shared_lines.SL.along.0");
    return path;
  };
  for (const io::keys::Section& section : io::keys::table()) {
    for (const io::keys::Key& key : section.keys) {
      if (key.type != io::keys::Type::Number && key.type != io::keys::Type::Integer &&
          key.type != io::keys::Type::NumberOrTable)
        continue;
      const std::string dotted = object(section.path, &key) + "." + key.name;
      std::vector<std::string> extra;
      if (section.path == "solver" && key.name.rfind("accuracy_", 0) == 0) extra.push_back("solver.accuracy=1.0e-3");
      // A sea of the key's kind, a wind to set a key of.
      if (section.path == "environment.waves")
        extra.push_back(key.applies.empty() || key.applies == "regular"
                            ? "environment.waves={type: regular, height: 2, period: 10}"
                        : key.applies == "elevation" ? "environment.waves={type: elevation, rows: [[0, 0], [1, 1], [2, 0]]}"
                                                     : "environment.waves={type: jonswap, hs: 2, tp: 10}");
      if (section.path == "environment.wind") extra.push_back("environment.wind={speed: 10}");
      // Keys the reader holds against another: few components for many directions, w_max above w_min.
      if (dotted == "environment.waves.directions") extra.push_back("environment.waves.components=10");
      if (dotted == "environment.waves.w_max") extra.push_back("environment.waves.w_min=1e-30");
      // A viscoelastic line's other keys: BA a number, a dynamic stiffness above EA.
      if (dotted == "line_types.chain.EA_dynamic_slope" || dotted == "line_types.chain.BA_dynamic")
        extra.insert(extra.end(), {"line_types.chain.BA=1.0e6", "line_types.chain.EA_dynamic=1.0e9"});
      // A Syrope rope's keys: the chain made one (its lines then have a history to give).
      if (section.path == "line_types.NAME.working_curve" ||
          (section.path == "lines.NAME" && key.name.rfind("initial_", 0) == 0))
        extra.push_back("line_types.chain={diameter: 0.2, mass_per_length: 40, EA: [[0, 0], [0.01, 8.0e5], [0.02, "
                        "1.5e6]], BA: 1.0e6, EA_dynamic: 1.53e8, working_curve: {shape: linear}}");
      // VIV's keys besides Cl: a lift coefficient with them.
      if (section.path == "line_types.NAME.viv" && key.name != "Cl") extra.push_back("line_types.chain.viv.Cl=0.7");
      // kBase gives solver.dt, which cfl and accuracy may not be given with.
      std::string base = with_objects;
      if (section.path == "solver") base = std::regex_replace(base, std::regex("dt: 0.002, "), "");
      for (bool low : {true, false}) {
        const double end = low ? key.range.lo : key.range.hi;
        if (!std::isfinite(end)) continue;
        const bool open = low ? key.range.lo_open : key.range.hi_open;
        const double step = key.type == io::keys::Type::Integer ? 1.0 : std::max(std::abs(end), 1e-12) * 1e-6;
        const double outside = open ? end : (low ? end - step : end + step);
        const double inside = open ? (low ? end + step : end - step) : end;
        auto with = [&](double v) {
          std::ostringstream value;
          value.precision(17);
          if (key.type == io::keys::Type::Integer) value << static_cast<long>(v);
          else value << v;
          std::vector<std::string> o = extra;
          o.push_back(dotted + "=" + value.str());
          return o;
        };
        const std::string refused = errorOf(base, with(outside));
        EXPECT_NE(refused.find(dotted), std::string::npos) << dotted << " = " << outside << ": " << refused;
        // A grid of 100000 rows (or columns) takes too long to build here; its bound's refusal
        // above is the check.
        if (section.path == "layout[].grid" && !low) continue;
        // An elevation record's step and cut the reader holds against the record: at most 1e7
        // samples, and a cut above its lowest frequency (both refused, naming the key, below).
        if ((dotted == "environment.waves.step" || dotted == "environment.waves.max_omega") && low) continue;
        // A rod of 0 segments is a joint, which the reader holds to equal ends and a free
        // attachment (Rod.AJointOfZeroLengthCarriesBendingAsTheLineWould has one).
        if (dotted.rfind("rods.", 0) == 0 && key.name == "segments" && low) continue;
        // A working curve that starts within 1e-6 of its top is steeper than any dynamic branch
        // (refused, naming the line's type: Syrope.TheStaticBranchsTensionIsTheInverseOfItsCurves*).
        if (key.name == "unloaded_fraction" && !low) continue;
        EXPECT_NO_THROW(io::readFarm(testfarms::writeTmp("yaml_case.yaml", base), with(inside)))
            << dotted << " = " << inside;
      }
    }
    std::vector<std::string> with_unknown;
    if (section.path == "environment.waves") with_unknown.push_back("environment.waves={type: regular, height: 2, period: 10}");
    if (section.path == "environment.wind") with_unknown.push_back("environment.wind={speed: 10}");
    with_unknown.push_back(object(section.path) + ".no_such_key=1");
    const std::string unknown = errorOf(with_objects, with_unknown);
    const std::set<std::string> names = section.path == "environment.waves"           ? section.names({"regular"})
                                        : section.path == "points.NAME"               ? section.names({"free"})
                                        : section.path == "bodies.NAME"               ? section.names({"farm level"})
                                        : section.path == "templates.NAME.motion"     ? section.names({"harmonic"})
                                        : section.path == "shared_lines.NAME.along[]" ? section.names({"section"})
                                                                                      : section.names();
    for (const std::string& name : names)
      EXPECT_NE(unknown.find(name), std::string::npos) << section.path << ": " << unknown;
  }
}

TEST(FarmYamlError, AWinchMustLeaveItsLineALengthAndItCannotBreak) {
  const std::string farm = R"(
environment: {depth: 500}
line_types: {main: {diameter: 0.1, mass_per_length: 10, EA: 1.0e9, breaking_strength: 1.0e7}}
points:
  P1: {type: fixed, position: [0, 0, 0]}
  P2: {type: free, position: [0, 0, -100], mass: 1000}
lines:
  L1: {type: main, length: 100.5, segments: 20, end_a: P1, end_b: P2, length_rate: -1.0}
solver: {duration: DURATION}
)";
  auto with = [&](const char* duration) { return replaced(farm, "DURATION", duration); };
  EXPECT_NO_THROW(io::readFarm(testfarms::writeTmp("winch.yaml", with("100"))));
  const std::string out = errorOf(with("101"));
  EXPECT_NE(out.find(".yaml:8:84: lines.L1.length_rate: "), std::string::npos) << out;  // file, line, key
  EXPECT_NE(out.find("line L1: length 100.5 m at length_rate -1 m/s reaches 0 at t = 100.5 s, within solver.duration = 101 s"),
            std::string::npos) << out;
  const std::string breaks = errorOf(with("10") + "breaking: {enabled: true}\n");
  EXPECT_NE(breaks.find("line L1 has a length_rate and can break"), std::string::npos) << breaks;
}
