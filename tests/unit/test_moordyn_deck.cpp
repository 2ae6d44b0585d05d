// MoorDyn v2 decks read into farm descriptions (io/MoorDynDeck): what a good deck becomes, and
// one test per class of malformed deck, each asserting the message names the deck's line and
// column. The decks are written here and in tests/decks/ (none is MoorDyn's own).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "TestFarms.hpp"
#include "app/FarmRun.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"
#include "io/MoorDynDeck.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

namespace moorfarm {
namespace {

// Line numbers matter: the error tests below name them. Fields are separated by single spaces
// so that columns are easy to count.
const std::string kDeck =
    "small deck for the import tests\n"                                       // 1
    "---------------- LINE TYPES ----------------\n"                         // 2
    "Name Diam MassDen EA BA EI Cd Ca CdAx CaAx\n"                            // 3
    "(-) (m) (kg/m) (N) (Ns) (-) (-) (-) (-) (-)\n"                           // 4
    "chain 0.1 100.0 1e9 -1 0 1.2 1.0 0.2 0.0\n"                              // 5
    "rope 0.2 20.0 rope_ea.txt 0 0 1.2 1.0 0.2 0.0\n"                         // 6
    "---------------- POINTS ----------------\n"                             // 7
    "ID Type X Y Z M V CdA Ca\n"                                              // 8
    "() () () () () () () () ()\n"                                            // 9
    "1 Fixed 400 0 -100 0 0 0 0\n"                                            // 10
    "2 Vessel 10 0 -10 0 0 0 0\n"                                             // 11
    "3 Free 200 0 -60 50 0.1 0.5 1.0\n"                                       // 12
    "---------------- LINES ----------------\n"                              // 13
    "ID Type A B L N Out\n"                                                   // 14
    "() () () () () () ()\n"                                                  // 15
    "1 chain 1 3 250 10 -\n"                                                  // 16
    "2 rope 3 2 200 10 -\n"                                                   // 17
    "---------------- OPTIONS ----------------\n"                            // 18
    "0.001 dtM\n"                                                             // 19
    "RK4 tScheme\n"                                                           // 20
    "100 WtrDpth\n"                                                           // 21
    "deck.ic fileIC\n"                                                        // 22
    "---------------- need this line -----\n";                               // 23

// The rope's tabulated stiffness, as MoorDyn reads it: three header lines, then strain, tension.
const std::string kRopeTable = "rope stiffness\nStrain Tension\n(-) (N)\n0.0 0.0\n0.01 1.0e6\n0.02 3.0e6\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Writes the deck (and the rope table beside it) and imports it. The table gets a name of this
/// test's own: ctest runs the tests as parallel processes in one folder, and a shared table name
/// let one test read the table while another was rewriting it (seen as "0 rows").
io::DeckImport importDeck(std::string text) {
  const std::string table = testfarms::writeTmp("rope_ea.txt", kRopeTable);
  const auto at = text.find("rope_ea.txt");
  if (at != std::string::npos)  // absent where a test names a missing table instead
    text.replace(at, std::string("rope_ea.txt").size(), std::filesystem::path(table).filename().string());
  return io::importMoorDyn(testfarms::writeTmp("deck.dat", text));
}

/// The message the import of `text` fails with ("" if it does not fail).
std::string errorOf(const std::string& text) {
  try {
    importDeck(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Expects "deck.dat:LINE:COL: " followed somewhere by `what`.
void expectAt(const std::string& message, int line, int col, const std::string& what) {
  const std::string at = "deck.dat:" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  EXPECT_NE(message.find(at), std::string::npos) << "expected " << at << " in: " << message;
  EXPECT_NE(message.find(what), std::string::npos) << "expected '" << what << "' in: " << message;
}

TEST(MoorDynDeck, BecomesTheEquivalentFarm) {
  const io::DeckImport imported = importDeck(kDeck);
  const YAML::Node farm = YAML::Load(imported.yaml);
  EXPECT_DOUBLE_EQ(farm["environment"]["depth"].as<double>(), 100.0);
  EXPECT_DOUBLE_EQ(farm["environment"]["gravity"].as<double>(), 9.80665);  // MoorDyn-C v2.7.1's default
  EXPECT_DOUBLE_EQ(farm["line_types"]["chain"]["BA"].as<double>(), -1.0);
  // The table file is inlined: the farm stands on its own.
  const YAML::Node ea = farm["line_types"]["rope"]["EA"];
  ASSERT_TRUE(ea.IsSequence());
  ASSERT_EQ(ea.size(), 3u);
  EXPECT_DOUBLE_EQ(ea[2][0].as<double>(), 0.02);
  EXPECT_DOUBLE_EQ(ea[2][1].as<double>(), 3.0e6);
  // The coupled fairlead rides on the held 'vessel'; the free point keeps its mass and drag.
  EXPECT_EQ(farm["points"]["P2"]["type"].as<std::string>(), "body");
  EXPECT_EQ(farm["points"]["P2"]["body"].as<std::string>(), "vessel");
  EXPECT_EQ(farm["bodies"]["vessel"]["motion"]["type"].as<std::string>(), "fixed");
  EXPECT_EQ(farm["points"]["P3"]["type"].as<std::string>(), "free");
  EXPECT_DOUBLE_EQ(farm["points"]["P3"]["mass"].as<double>(), 50.0);
  EXPECT_EQ(farm["lines"]["L2"]["end_a"].as<std::string>(), "P3");
  EXPECT_EQ(farm["lines"]["L2"]["end_b"].as<std::string>(), "P2");
  EXPECT_EQ(farm["solver"]["scheme"].as<std::string>(), "rk4");
  EXPECT_DOUBLE_EQ(farm["solver"]["dt"].as<double>(), 0.001);
  // fileIC is skipped with a warning naming the deck line.
  ASSERT_EQ(imported.warnings.size(), 1u);
  EXPECT_NE(imported.warnings[0].find("deck.dat:22: option fileIC skipped"), std::string::npos) << imported.warnings[0];

  // The farm reader takes the deck directly, as `moorfarm run deck.dat` does.
  const system::FarmSpec spec = io::readFarm(testfarms::tmpPath("deck.dat"));
  EXPECT_EQ(spec.lines.size(), 2u);
  EXPECT_EQ(spec.platforms.size(), 1u);  // the held vessel
  EXPECT_EQ(spec.bodies.size(), 0u);
  EXPECT_EQ(spec.warnings.size(), 1u);
  EXPECT_EQ(spec.solver.scheme, "rk4");
}

TEST(MoorDynDeck, TabsAndSpacesBothSeparateFields) {
  const std::string tabbed = replaced(replaced(kDeck, "1 chain 1 3 250 10 -", "1\tchain \t1\t3  250\t10\t-"),
                                      "3 Free 200 0 -60 50 0.1 0.5 1.0", "3\tFree\t200\t0\t-60\t50\t0.1\t0.5\t1.0");
  EXPECT_EQ(importDeck(tabbed).yaml, importDeck(kDeck).yaml);
}

TEST(MoorDynDeck, CflAloneSetsTheStepAsMoorDynWould) {
  // MoorDyn: dt = CFL x the natural period 2 pi l sqrt(w / EA) of the stiffest segment (here
  // the chain's: l = 25 m, w = 100 kg/m, EA = 1e9 N; the rope's table gives a longer period).
  const YAML::Node farm = YAML::Load(importDeck(replaced(kDeck, "0.001 dtM", "0.2 CFL")).yaml);
  EXPECT_NEAR(farm["solver"]["dt"].as<double>(), 0.2 * 2.0 * M_PI * 25.0 * std::sqrt(100.0 / 1e9), 1e-15);
}

TEST(MoorDynDeck, ARodAloneNeedsNoLines) {
  // MoorDyn runs decks of rods without lines (its rod tests); so does moorfarm. A buoyant rod
  // released under water rises as (B - W) / (m + added mass) across its axis.
  const char* deck = R"(a free rod and nothing else
---------------------- ROD TYPES ----------------------
TypeName Diam Mass/m Cd Ca CdEnd CaEnd
(name) (m) (kg/m) (-) (-) (-) (-)
float 0.5 100.0 0.0 1.0 0.0 0.0
---------------------- RODS ----------------------
ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs
(#) (name) (#/key) (m) (m) (m) (m) (m) (m) (-) (-)
1 float free 0 -1 -10 0 1 -10 4 -
---------------------- OPTIONS ----------------------
0.001 dtM
16 WtrDpth
------------------------- need this line --------------
)";
  importDeck(deck);  // writes deck.dat
  const system::FarmSpec spec = io::readFarm(testfarms::tmpPath("deck.dat"));
  ASSERT_EQ(spec.rods.size(), 1u);
  EXPECT_TRUE(spec.lines.empty());
  system::System sys(spec);
  VecX x = sys.initialState(), d(x.size());
  sys.rhs(0.0, x, d);
  const double V = M_PI * 0.25 * 0.25 * 2.0, m = 200.0, rho = 1025.0;
  const double expected = (rho * V - m) * 9.80665 / (m + rho * V);
  EXPECT_NEAR(d[7 + 2], expected, 1e-9 * expected);
  // Points alone are not a scene: with no rods or bodies a deck needs a line.
  expectAt(errorOf(replaced(replaced(deck, "1 float free 0 -1 -10 0 1 -10 4 -\n", ""), "float 0.5 100.0 0.0 1.0 0.0 0.0\n", "")),
           12, 1, "a deck without rods or bodies needs at least one line");  // after the last line
}

TEST(MoorDynDeck, AViscoelasticRopeImportsItsTwoBranches) {
  // EA 'static|alphaMBL|beta' and BA 'static|dynamic' (MoorDyn's mean-load viscoelastic
  // rope), and EA 'static|dynamic' with one BA (a constant dynamic stiffness).
  auto chainOf = [](const std::string& columns) {
    importDeck(replaced(kDeck, "chain 0.1 100.0 1e9 -1", "chain 0.1 100.0 " + columns));
    for (const model::LineType& t : io::readFarm(testfarms::tmpPath("deck.dat")).line_types)
      if (t.name == "chain") return t;
    ADD_FAILURE() << "no line type chain";
    return model::LineType{};
  };
  const model::LineType mean = chainOf("1.424e8|1.586e8|0.4 4e9|1.1e7");
  EXPECT_EQ(mean.EA, 1.424e8);
  EXPECT_EQ(mean.EA_dynamic, 1.586e8);
  EXPECT_EQ(mean.EA_dynamic_slope, 0.4);
  EXPECT_EQ(mean.BA, 4e9);
  EXPECT_EQ(mean.BA_dynamic, 1.1e7);
  const model::LineType constant = chainOf("1e9|2e9 3e8");
  EXPECT_EQ(constant.EA_dynamic, 2e9);
  EXPECT_EQ(constant.EA_dynamic_slope, 0.0);
  EXPECT_EQ(constant.BA, 3e8);
  EXPECT_EQ(constant.BA_dynamic, 0.0);
}

TEST(MoorDynDeck, ABodyIsTurnedAsMoorDynTurnsIt) {
  // MoorDyn turns a body by r0 about x, then p0 about the turned y, then y0 about the turned z
  // (R = Rx Ry Rz); moorfarm's orientation is R = Rz Ry Rx. A free body at r0 10, p0 20, y0
  // 30 deg: its point 1 m out along each body axis lands where MoorDyn's rotation puts it.
  const char* deck = R"(a free body turned about all three axes
---------------------- BODIES ----------------------
ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca
(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1 free 5 -2 -20 10 20 30 1000 0 100 0.5 0 0
---------------------- POINTS ----------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Body1 1 0 0 0 0 0 0
2 Body1 0 1 0 0 0 0 0
3 Body1 0 0 1 0 0 0 0
---------------------- OPTIONS ----------------------
0.001 dtM
50 WtrDpth
------------------------- need this line --------------
)";
  const io::DeckImport imported = importDeck(deck);
  const system::FarmSpec spec = io::readFarm(testfarms::tmpPath("deck.dat"));
  ASSERT_EQ(spec.bodies.size(), 1u);
  const double d = kPi / 180.0;
  const Mat3 moordyn = (Eigen::AngleAxisd(10 * d, Vec3::UnitX()) * Eigen::AngleAxisd(20 * d, Vec3::UnitY()) *
                        Eigen::AngleAxisd(30 * d, Vec3::UnitZ())).toRotationMatrix();
  system::System sys(spec);
  VecX x = sys.initialState(), dx(x.size());
  sys.rhs(0.0, x, dx);  // places the body's points
  for (int k = 0; k < 3; ++k) {
    const Vec3 expected = Vec3(5, -2, -20) + moordyn.col(k);
    EXPECT_NEAR((sys.pointPosition(k) - expected).norm(), 0.0, 1e-12) << "point " << k + 1;
  }
  // Said, with the angles it became.
  const bool said = std::any_of(imported.warnings.begin(), imported.warnings.end(), [](const std::string& w) {
    return w.find("body B1 r0 p0 y0 10 20 30 deg") != std::string::npos;
  });
  EXPECT_TRUE(said);
  // CoupledPinned: the same body turning freely about its reference point, which rides on a
  // held body B1_pin where the deck puts it (the coupled code's to move).
  importDeck(replaced(deck, "1 free 5 -2 -20", "1 CoupledPinned 5 -2 -20"));
  const system::FarmSpec pinned = io::readFarm(testfarms::tmpPath("deck.dat"));
  ASSERT_EQ(pinned.bodies.size(), 1u);
  ASSERT_EQ(pinned.platforms.size(), 1u);
  EXPECT_EQ(pinned.platforms[0].name, "B1_pin");
  EXPECT_EQ(pinned.bodies[0].pin_platform, 0);
  EXPECT_NEAR((pinned.platforms[0].origin - Vec3(5, -2, -20)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(pinned.bodies[0].pin_local.norm(), 0.0, 1e-15);
}

TEST(MoorDynDeckError, MissingLineTypesSection) {
  std::string deck = kDeck;
  deck.erase(deck.find("---------------- LINE TYPES"), deck.find("---------------- POINTS") - deck.find("---------------- LINE TYPES"));
  expectAt(errorOf(deck), 11, 3, "LineType 'chain': there is no LINE TYPES section before LINES");
}

TEST(MoorDynDeckError, MissingLinesSection) {
  std::string deck = kDeck;
  deck.erase(deck.find("---------------- LINES"), deck.find("---------------- OPTIONS") - deck.find("---------------- LINES"));
  expectAt(errorOf(deck), 19, 1, "no LINES section: a deck without rods or bodies needs at least one line");  // after the last line
}

TEST(MoorDynDeckError, WrongColumnCountNamesTheColumns) {
  const std::string m = errorOf(replaced(kDeck, "1 chain 1 3 250 10 -", "1 chain 1 3 250 10"));
  expectAt(m, 16, 20, "LINES: this row has 6 fields, the section needs 7");
  EXPECT_NE(m.find("ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs"), std::string::npos) << m;
  expectAt(errorOf(replaced(kDeck, "3 Free 200 0 -60 50 0.1 0.5 1.0", "3 Free 200 0 -60 50 0.1 0.5 1.0 7")), 12, 33,
           "POINTS: this row has 10 fields, the section needs 9 or 12");
}

TEST(MoorDynDeckError, BadPointReference) {
  expectAt(errorOf(replaced(kDeck, "1 chain 1 3 250", "1 chain 1 9 250")), 16, 11,
           "AttachB '9': there is no point 9 (points are 1 to 3)");
  expectAt(errorOf(replaced(kDeck, "1 chain 1 3 250", "1 chain R1A 3 250")), 16, 9,
           "AttachA 'R1A': there is no rod 1 (rods are none)");
}

TEST(MoorDynDeckError, BadLineTypeReferenceListsTheTypes) {
  expectAt(errorOf(replaced(kDeck, "1 chain 1 3", "1 chains 1 3")), 16, 3,
           "LineType 'chains' is not in LINE TYPES (chain, rope)");
}

TEST(MoorDynDeckError, BadBodyReference) {
  expectAt(errorOf(replaced(kDeck, "2 Vessel 10", "2 Body2 10")), 11, 3,
           "point Attachment 'Body2': there is no body 2 (bodies are none)");
}

TEST(MoorDynDeckError, UnknownAttachmentListsTheAllowedOnes) {
  // MoorDyn itself would turn an unknown body type into a free body; here it is an error.
  expectAt(errorOf(replaced(kDeck, "2 Vessel 10", "2 Turbine1 10")), 11, 3,
           "point Attachment 'Turbine1' is not one moorfarm knows; allowed: Fixed (Anchor), Free (Connect)");
}

TEST(MoorDynDeckError, NotANumber) {
  expectAt(errorOf(replaced(kDeck, "1 chain 1 3 250 10", "1 chain 1 3 25O 10")), 16, 13, "UnstrLen '25O' is not a number");
}

TEST(MoorDynDeckError, IdsOutOfOrder) {
  expectAt(errorOf(replaced(kDeck, "2 rope 3 2", "3 rope 3 2")), 17, 1,
           "line ID '3': IDs must run 1, 2, 3, ... in order; this row should be 2");
}

TEST(MoorDynDeckError, UnsupportedFeaturesAreNamedNotDropped) {
  expectAt(errorOf(replaced(kDeck, "chain 0.1 100.0 1e9 -1 0 1.2 1.0 0.2 0.0", "chain 0.1 100.0 1e9 -1 0 1.2 1.0 0.2 0.0 0.8 0.08 0")),
           5, 51, "cF 0: the centre of VIV's synchronisation range (a Strouhal number) must be > 0");
  // A viscoelastic EA with a damping ratio for BA; a Syrope EA whose file is not there.
  expectAt(errorOf(replaced(kDeck, "chain 0.1 100.0 1e9", "chain 0.1 100.0 1e9|2e9")), 5, 25,
           "BA '-1': a viscoelastic line's damping is given in N s (>= 0), not as a damping ratio");
  expectAt(errorOf(replaced(kDeck, "chain 0.1 100.0 1e9", "chain 0.1 100.0 SYROPE:owc.dat|1e8|20")), 5, 17,
           "EA 'SYROPE:owc.dat|1e8|20': the Syrope file 'owc.dat' cannot be read (");
  expectAt(errorOf(replaced(kDeck, "RK4 tScheme", "BEulerX tScheme")), 20, 1,
           "tScheme 'BEulerX' is not one moorfarm has or imports; allowed: Euler, LEuler, Heun, RK2, RK4, AB2, AB3, "
           "AB4, LAB2, LAB3, LAB4, BEulerN, MidpointN, ACAN, WilsonN (N iterations)");
  // A file the option reads that is not beside the deck: the option's row, and the file.
  expectAt(errorOf(replaced(kDeck, "RK4 tScheme", "3 WaveKin")), 20, 1, "WaveKin 3 reads ");
  EXPECT_NE(errorOf(replaced(kDeck, "RK4 tScheme", "3 WaveKin")).find("wave_elevation.txt: no such file"), std::string::npos);
  expectAt(errorOf(replaced(kDeck, "---------------- need this line", "------ EXTERNAL LOADS ------\n-----")), 23, 1,
           "the EXTERNAL LOADS section is not supported by moorfarm");
  // A SYROPE IC section where no line type is a Syrope rope: its first row.
  expectAt(errorOf(replaced(kDeck, "---------------- need this line", "------ SYROPE IC ------\nLine(s) Tmax0 Tmean0\n(-) (N) (N)\n1 1e6 4e5\n-----")),
           26, 1, "the SYROPE IC section gives Syrope lines' histories, and no line type is a Syrope rope");
}

TEST(MoorDynDeckError, UnknownOptionListsTheKnownOnes) {
  expectAt(errorOf(replaced(kDeck, "100 WtrDpth", "100 WaterDepth")), 21, 5,
           "option 'WaterDepth' is not one moorfarm reads; known: dtM, CFL, tScheme");
}

TEST(MoorDynDeckError, MissingTableFile) {
  expectAt(errorOf(replaced(kDeck, "rope_ea.txt", "no_such_table.txt")), 6, 15,
           "EA 'no_such_table.txt' is neither a number nor a readable table file");
}

TEST(MoorDynDeckError, RowsUnderAnUnknownHeading) {
  expectAt(errorOf(replaced(kDeck, "---------------- need this line -----\n", "------ MY NOTES ------\nsome text\n")), 24, 1,
           "'some' is under the heading 'MY NOTES' (line 23), which is not a section moorfarm reads");
}

/// Every line's end tensions at every record of a run (statics, then the farm's duration),
/// and the final state.
struct Recorder : solve::Observer {
  std::vector<double> values;
  void record(double, const system::System& sys) override {
    for (int r = 0; r < sys.reportedLines(); ++r)
      for (bool end_b : {false, true}) values.push_back(sys.reportedTension(r, end_b));
  }
};
std::vector<double> shortRun(const system::FarmSpec& spec) {
  app::FarmRun run(spec, MPI_COMM_SELF, false);
  VecX x = run.system().initialState();
  run.statics(x, nullptr);
  Recorder rec;
  run.dynamics(x, rec);
  rec.values.insert(rec.values.end(), x.data(), x.data() + x.size());
  return rec.values;
}

// tests/decks/buoy_assembly.dat is farm/buoy_assembly.yaml written as a MoorDyn deck (a free
// body with four rods, body points, rod-end lines): imported, it is the same scene, to the
// bit, through statics and a second of motion.
TEST(MoorDynDeck, BuoyAssemblyDeckRunsAsItsYamlFarm) {
  const std::vector<std::string> ov = {"solver.duration=1"};
  const system::FarmSpec deck = io::readFarm(testfarms::sourcePath("tests/decks/buoy_assembly.dat"), ov);
  const system::FarmSpec yaml = io::readFarm(testfarms::sourcePath("farm/buoy_assembly.yaml"), ov);
  const auto a = shortRun(deck), b = shortRun(yaml);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "entry " << i;
}

}  // namespace
// Once a hang and an escape as exit 1 (the issue "Reliability you can prove"): an EA table
// that is /dev/zero was read without end; a NumSegs past any integer type threw "stol".
TEST(MoorDynDeckError, TableFilesMustBeRegularAndCountsBounded) {
  expectAt(errorOf(replaced(kDeck, "rope 0.2 20.0 rope_ea.txt", "rope 0.2 20.0 /dev/zero")), 6, 15,
           "/dev/zero: it is not a regular file");
  expectAt(errorOf(replaced(kDeck, "1 chain 1 3 250 10 -", "1 chain 1 3 250 99999999999999999999 -")), 16, 17,
           "NumSegs '99999999999999999999' must be a whole number from 1 to 999999999");
}

TEST(MoorDynDeck, HeunIsImportedAsTheClassicHeunWithAWarningNamingTheLine) {
  // MoorDyn's Heun takes one evaluation a step (a predictor from the step before's derivative);
  // moorfarm's heun takes two: the same name for two schemes, so the import says so.
  const io::DeckImport imported = importDeck(replaced(kDeck, "RK4 tScheme", "Heun tScheme"));
  EXPECT_EQ(YAML::Load(imported.yaml)["solver"]["scheme"].as<std::string>(), "heun");
  ASSERT_EQ(imported.warnings.size(), 2u);
  EXPECT_NE(imported.warnings[0].find("deck.dat:20: tScheme Heun imported as moorfarm's heun"), std::string::npos)
      << imported.warnings[0];
  EXPECT_NE(imported.warnings[0].find("one evaluation a step"), std::string::npos) << imported.warnings[0];
}

TEST(MoorDynDeck, EveryMoorDynSchemeIsImportedAsOneOfMoorfarmsSayingWhereItDiffers) {
  // MoorDyn's own explicit schemes come across as they are; the others (its local-timestep,
  // implicit and fourth-order Adams-Bashforth schemes) as the explicit scheme of their order,
  // with a warning naming the deck line and the algorithm's difference.
  struct Case {
    const char* deck;
    const char* scheme;
    const char* warning;  // "" for none
  };
  for (const Case& c : {Case{"Euler", "euler", ""}, Case{"rk2", "rk2", ""}, Case{"AB3", "ab3", ""},
                        Case{"LEuler", "euler", "the deck's step left out"}, Case{"Midpoint5", "rk2", "implicit midpoint (5 iterations"},
                        Case{"BEuler3", "euler", "numerical damping"}, Case{"ACA7", "rk2", "Newmark (7 iterations"},
                        Case{"Wilson2", "rk2", "Wilson-theta"}, Case{"AB4", "ab3", "third order"},
                        Case{"LAB2", "ab2", "local-timestep"}}) {
    // A local-timestep scheme's dtM is its stiffest line's alone: moorfarm's own step instead.
    const bool local = c.deck[0] == 'L';
    const io::DeckImport imported = importDeck(replaced(kDeck, "RK4 tScheme", std::string(c.deck) + " tScheme"));
    EXPECT_EQ(YAML::Load(imported.yaml)["solver"]["scheme"].as<std::string>(), c.scheme) << c.deck;
    EXPECT_EQ(YAML::Load(imported.yaml)["solver"]["dt"].IsDefined(), !local) << c.deck;
    bool warned = false;
    for (const std::string& w : imported.warnings)
      if (w.find("deck.dat:20: tScheme " + std::string(c.deck) + " imported as moorfarm's " + c.scheme) != std::string::npos) {
        warned = true;
        EXPECT_NE(w.find(c.warning), std::string::npos) << w;
      }
    EXPECT_EQ(warned, *c.warning != '\0') << c.deck;
  }
  // A number of iterations is a whole number.
  EXPECT_NE(errorOf(replaced(kDeck, "RK4 tScheme", "Midpoint tScheme")).find("tScheme 'Midpoint'"), std::string::npos);
}

TEST(MoorDynDeck, WaveKin7ComponentsAreMoorDynsSeaInMoorfarmsConvention) {
  // WaveKin 7 sums the components of wave_frequencies.txt beside the deck: omega, the complex
  // amplitude A, a heading beta [rad]; the elevation is sum |A| sin(omega t - k x' + arg A).
  // Imported as listed components, the farm's sea has that elevation everywhere, at every time.
  std::string text = replaced(kDeck, "RK4 tScheme", "7 WaveKin");
  const std::string table = testfarms::writeTmp("rope_ea.txt", kRopeTable);
  text.replace(text.find("rope_ea.txt"), std::string("rope_ea.txt").size(), std::filesystem::path(table).filename().string());
  const std::string deck = testfarms::writeTmp("deck.dat", text);
  const auto dir = std::filesystem::path(deck).parent_path();
  {
    std::ofstream f(dir / "wave_frequencies.txt");
    f << "0.0 0.0 0.0\n0.35 1.0 0.0\n0.4 0.3 -0.8 1.2\n0.6 0.0 0.0\n";  // the mean level and a zero dropped
  }
  const io::DeckImport imported = io::importMoorDyn(deck);
  std::filesystem::remove(dir / "wave_frequencies.txt");
  const YAML::Node waves = YAML::Load(imported.yaml)["environment"]["waves"];
  ASSERT_TRUE(waves.IsDefined()) << imported.yaml;
  EXPECT_EQ(waves["type"].as<std::string>(), "listed");
  EXPECT_EQ(waves["rows"].size(), 2u);
  EXPECT_EQ(waves["stretching"].as<std::string>(), "wheeler");
  const system::FarmSpec spec = io::readFarm(testfarms::writeTmp("imported.yaml", imported.yaml));
  const env::WaveField& field = spec.environment.waves;
  struct C {
    double w, re, im, beta;
  };
  for (const Vec3 r : {Vec3(0, 0, 0), Vec3(120, -40, 0), Vec3(-300, 250, 0)})
    for (double t : {0.0, 3.3, 17.0, 61.5}) {
      double eta = 0.0;
      for (const C& c : {C{0.35, 1.0, 0.0, 0.0}, C{0.4, 0.3, -0.8, 1.2}}) {
        const double k = env::waveNumber(c.w, spec.environment.depth, spec.environment.gravity);
        eta += std::hypot(c.re, c.im) *
               std::sin(c.w * t - k * (r.x() * std::cos(c.beta) + r.y() * std::sin(c.beta)) + std::atan2(c.im, c.re));
      }
      // The deck's numbers pass through their shortest decimal text (17 digits): 1e-12 m.
      EXPECT_NEAR(field.elevation(r.x(), r.y(), t), eta, 1e-12) << r.transpose() << " t " << t;
    }
}

TEST(MoorDynDeck, WaveKin1IsStillWaterWithAWarning) {
  // WaveKin 1: the host gives the waves through MoorDyn's API. moorfarm's sea is its own, so
  // the deck imports in still water and says so; the other water-kinematics modes are refused.
  const io::DeckImport imported = importDeck(replaced(kDeck, "RK4 tScheme", "1 WaveKin"));
  EXPECT_FALSE(YAML::Load(imported.yaml)["environment"]["waves"].IsDefined());
  bool warned = false;
  for (const std::string& w : imported.warnings) warned |= w.find("deck.dat:20: WaveKin 1") != std::string::npos;
  EXPECT_TRUE(warned);
  expectAt(errorOf(replaced(kDeck, "RK4 tScheme", "5 WaveKin")), 20, 1, "WaveKin 5: allowed: 0 (still water)");
  expectAt(errorOf(replaced(kDeck, "RK4 tScheme", "6 Currents")), 20, 1, "Currents 6: allowed: 0 (none)");
}

/// Imports kDeck with `option` in place of its tScheme row and `files` (name, text) beside it.
io::DeckImport importWithFiles(const std::string& option, const std::vector<std::pair<std::string, std::string>>& files) {
  std::string text = replaced(kDeck, "RK4 tScheme", option);
  const std::string table = testfarms::writeTmp("rope_ea.txt", kRopeTable);
  text.replace(text.find("rope_ea.txt"), std::string("rope_ea.txt").size(), std::filesystem::path(table).filename().string());
  const std::string deck = testfarms::writeTmp("deck.dat", text);
  const auto dir = std::filesystem::path(deck).parent_path();
  for (const auto& [name, body] : files) std::ofstream(dir / name) << body;
  const io::DeckImport imported = io::importMoorDyn(deck);
  for (const auto& file : files) std::filesystem::remove(dir / file.first);
  return imported;
}

TEST(MoorDynDeck, ASeafloorFileIsTheBathymetryWithMoorDynsContact) {
  // SeafloorFile: the grid's sizes, its x and y values, then rows x y z (here z = -50 + 0.1 x
  // on a 3 x 2 grid). Imported as environment.seabed.bathymetry with contact: vertical and
  // the grid's mean depth as environment.depth. MoorDyn opens the path from where it runs: it
  // is found from the deck's folder or one above it, or by its name beside the deck.
  const std::string floor = "3 2\n-100 0 100\n-10 10\n-100 -10 -60\n-100 10 -60\n0 -10 -50\n0 10 -50\n100 -10 -40\n100 10 -40\n";
  for (const bool beside : {true, false}) {
    const std::filesystem::path above = std::filesystem::path(testfarms::tmpPath("x")).parent_path().parent_path();
    if (!beside) {
      std::filesystem::create_directories(above / "seafloor_test");
      std::ofstream(above / "seafloor_test" / "floor.txt") << floor;
    }
    const io::DeckImport imported =
        beside ? importWithFiles("RK4 tScheme\nMooring/3D/floor.txt SeafloorFile", {{"floor.txt", floor}})
               : importWithFiles("RK4 tScheme\nseafloor_test/floor.txt SeafloorFile", {});
    if (!beside) std::filesystem::remove_all(above / "seafloor_test");
    EXPECT_NE(imported.yaml.find("contact: vertical"), std::string::npos) << imported.yaml;
    const auto spec = io::readFarm(testfarms::writeTmp("imported.yaml", imported.yaml));
    const auto& e = spec.environment;
    ASSERT_TRUE(e.bathymetry.active()) << (beside ? "beside" : "above");
    EXPECT_TRUE(e.seabed.vertical_contact);
    EXPECT_NEAR(e.depth, 50.0, 1e-12);  // the mean of the grid's heights
    for (const double x : {-100.0, -37.0, 0.0, 64.0}) EXPECT_NEAR(e.seabedAt(x, 3.0), -50.0 + 0.1 * x, 1e-12) << x;
    EXPECT_NEAR(e.seabedAt(250.0, -30.0), -40.0, 1e-12);  // held beyond
    const bool said = std::any_of(imported.warnings.begin(), imported.warnings.end(), [](const std::string& w) {
      return w.find("SeafloorFile imported as environment.seabed.bathymetry") != std::string::npos;
    });
    EXPECT_TRUE(said);
  }
  const std::string m = [&] {
    try {
      importWithFiles("RK4 tScheme\nfloor.txt SeafloorFile", {{"floor.txt", "3 2\n-100 0 100\n-10 10\n-100 -10\n"}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(m.find("floor.txt:4: expected 3 numbers: x, y [m] and the seabed's height z [m] (SeafloorFile"), std::string::npos) << m;
}

TEST(MoorDynDeck, WaveKin2IsTheSeaMoorDynsGridHoldsAtItsPoints) {
  // WaveKin 2 interpolates wave_frequencies.txt's complex amplitudes A onto frequencies i dw
  // (dw its smallest spacing) and fills its grid at times n dt (dt = 2 pi / dw / N, N = 2 (nw -
  // 1)) by an inverse real FFT of X_i = A_i (nw - 1) e^{-i k_i x'}. That sum, written out here
  // at grid points and times, is the imported sea's elevation there.
  const std::string freqs = "0.0 0.0 0.0\n0.2 0.5 0.0\n0.3 0.0 0.4 0.5\n0.5 0.0 0.0\n";
  const io::DeckImport imported = importWithFiles("2 WaveKin", {{"wave_frequencies.txt", freqs}});
  const system::FarmSpec spec = io::readFarm(testfarms::writeTmp("imported.yaml", imported.yaml));
  const env::WaveField& field = spec.environment.waves;
  // dw 0.1: frequencies 0, 0.1, ..., 0.5 (nw 6), A interpolated: 0.25, 0.5, 0.4i (heading 0.5),
  // 0.2i (heading 0.25, half way to the last row's 0), 0.
  struct C {
    double w;
    std::complex<double> a;
    double beta;
  };
  const std::vector<C> spectrum = {{0.0, 0.0, 0.0}, {0.1, 0.25, 0.0}, {0.2, 0.5, 0.0}, {0.3, {0.0, 0.4}, 0.5},
                                   {0.4, {0.0, 0.2}, 0.25}, {0.5, 0.0, 0.0}};
  const int nw = 6, N = 2 * (nw - 1);
  const double dt = 2 * kPi / 0.1 / N;
  for (const Vec3 r : {Vec3(0, 0, 0), Vec3(-150, 20, 0)})
    for (int n : {0, 3, 7}) {
      double x = 0.0;  // (1/N) (X_0 + X_{N/2} (-1)^n + 2 sum_{0<i<N/2} Re X_i e^{2 pi i i n / N})
      for (int i = 1; i < nw - 1; ++i) {
        const C& c = spectrum[i];
        const double k = env::waveNumber(c.w, spec.environment.depth, spec.environment.gravity);
        const std::complex<double> X =
            c.a * double(nw - 1) * std::exp(std::complex<double>(0.0, -k * (r.x() * std::cos(c.beta) + r.y() * std::sin(c.beta))));
        x += 2.0 * std::real(X * std::exp(std::complex<double>(0.0, 2 * kPi * i * n / N))) / N;
      }
      // The frequencies i dw round differently from the rows' (0.1 x 3 against 0.3): 1e-12 m.
      EXPECT_NEAR(field.elevation(r.x(), r.y(), n * dt), x, 1e-12) << r.transpose() << " n " << n;
    }
  EXPECT_EQ(YAML::Load(imported.yaml)["environment"]["waves"]["rows"].size(), 4u);
}

TEST(MoorDynDeck, WaveKin3IsTheFourierSeriesOfTheRecordAtDtWave) {
  // WaveKin 3 samples wave_elevation.txt every dtWave from 0 to its last time (an odd count
  // loses its last), FFTs the samples and keeps the frequencies up to 0.5 Hz. A 6 s record of
  // two harmonics and a mean, sampled every 0.1 s: the imported sea repeats the samples.
  const double w1 = 2 * kPi / 6.0;
  auto record = [&](double t) { return 0.25 + 0.4 * std::sin(w1 * t) + 0.1 * std::cos(2 * w1 * t - 1.0); };
  std::ostringstream text;
  text.precision(17);
  for (int n = 0; n <= 120; ++n) text << 0.05 * n << " " << record(0.05 * n) << "\n";
  const io::DeckImport imported =
      importWithFiles("3 WaveKin\n0.1 dtWave", {{"wave_elevation.txt", text.str()}});
  const system::FarmSpec spec = io::readFarm(testfarms::writeTmp("imported.yaml", imported.yaml));
  for (int n = 0; n < 60; n += 5)  // 61 samples, 60 kept: 6 s, one period
    // A 60-term series of the 17-digit samples, through degrees and back: 1e-12 m.
    EXPECT_NEAR(spec.environment.waves.elevation(0, 0, 0.1 * n), record(0.1 * n) - 0.25, 1e-12) << n;
  bool mean_warned = false;
  for (const std::string& w : imported.warnings) mean_warned |= w.find("the record's mean, 0.25") != std::string::npos;
  EXPECT_TRUE(mean_warned);
}

TEST(MoorDynDeck, CurrentsFilesBecomeACurrentField) {
  // Currents 1: current_profile.txt (three heading lines, rows z, ux, uy, uz); 2: the
  // profile in time (four heading lines, the depths, a line, rows t, ux at each depth, uy at
  // each); 5: the 4D grid (sizes, four axes, rows x, y, z, t, ux, uy, uz). At the files'
  // points the imported current is the files' value, the 4D file's first row included.
  const io::DeckImport steady = importWithFiles(
      "1 Currents", {{"current_profile.txt", "steady\nz ux uy uz\n(m) (m/s)\n-100 0.1 0 0\n0 1.1 0.2 0.05\n"}});
  const auto s1 = io::readFarm(testfarms::writeTmp("imported.yaml", steady.yaml));
  EXPECT_NEAR((s1.environment.currentAt(3, 4, -50, 9) - Vec3(0.6, 0.1, 0.025)).norm(), 0.0, 1e-15);
  const io::DeckImport dynamic = importWithFiles(
      "2 Currents", {{"current_profile_dynamic.txt", "dynamic\nprofile\n2\n3\n-50 0\n\n0 0.1 0.2 0 0\n10 0.3 0.6 0 -0.2\n"}});
  const auto s2 = io::readFarm(testfarms::writeTmp("imported.yaml", dynamic.yaml));
  EXPECT_NEAR((s2.environment.currentAt(0, 0, 0, 10) - Vec3(0.6, -0.2, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s2.environment.currentAt(0, 0, -25, 5) - Vec3(0.3, -0.05, 0)).norm(), 0.0, 1e-15);
  std::string grid = "2 1 2 1\n-10 10\n0\n-20 0\n0\n";
  for (double x : {-10.0, 10.0})
    for (double z : {-20.0, 0.0})
      grid += std::to_string(x) + " 0 " + std::to_string(z) + " 0 " + std::to_string(0.01 * x - 0.1 * z) + " 0 0.5\n";
  const io::DeckImport grid4d = importWithFiles("5 Currents", {{"current_profile_4d.txt", grid}});
  const auto s5 = io::readFarm(testfarms::writeTmp("imported.yaml", grid4d.yaml));
  EXPECT_NEAR(s5.environment.currentAt(-10, 0, -20, 0).x(), 1.9, 1e-12);  // the file's first row
  EXPECT_NEAR(s5.environment.currentAt(0, 0, -10, 0).x(), 1.0, 1e-12);
  EXPECT_NEAR(s5.environment.currentAt(0, 0, -10, 0).z(), 0.5, 1e-12);
  const std::string m = [&] {
    try {
      importWithFiles("2 Currents", {{"current_profile_dynamic.txt", "a\nb\n2\n3\n-50 0\n\n0 0.1\n"}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(m.find("current_profile_dynamic.txt:7: expected t [s] and ux at each of the 2 depths"), std::string::npos) << m;
}


TEST(MoorDynDeck, ASyropeRopeImportsItsCurvesAndItsHistory) {
  // EA 'SYROPE:FILE|alphaMBL|beta': FILE (beside the deck) names the original working curve,
  // a table file read as MoorDyn reads tables (three header lines), and the working curve (a
  // LINEAR one with k1 >= 1 is given by its stiffness); BA 'static|dynamic'. The SYROPE IC
  // section gives each listed line its largest and its mean tension; a line that is not a Syrope
  // rope is warned of and skipped, as MoorDyn does.
  const std::string owc = testfarms::writeTmp("syrope_deck_owc.txt", "Strain Tension\n(-) (N)\n0 0\n0.01 8e5\n0.02 1.5e6\n0.04 3e6\n");
  const std::string settings = std::filesystem::path(owc).filename().string() + " OWC\nLINEAR WCType\n1.25e8 k1\n0.0 k2\n";
  const std::string file = std::filesystem::path(testfarms::writeTmp("syrope_deck.dat", settings)).filename().string();
  const std::string ic = "---------------- SYROPE IC ----------------\nLine(s) Tmax0 Tmean0\n(-) (N) (N)\n1,2 1.3e6 4.3e5\n";
  std::string deck = replaced(kDeck, "chain 0.1 100.0 1e9 -1", "chain 0.203 40 SYROPE:" + file + "|1.53e8|23.12 5e10|1e5");
  deck = replaced(deck, "---------------- OPTIONS", ic + "---------------- OPTIONS");
  const io::DeckImport imported = importDeck(deck);
  bool warned = false;
  for (const std::string& w : imported.warnings) warned = warned || w.find("line 2 is not a Syrope rope") != std::string::npos;
  EXPECT_TRUE(warned);
  const auto spec = io::readFarm(testfarms::tmpPath("deck.dat"));
  const model::LineType* chain = nullptr;
  for (const model::LineType& t : spec.line_types)
    if (t.name == "chain") chain = &t;
  ASSERT_NE(chain, nullptr);
  EXPECT_TRUE(chain->syrope());
  EXPECT_EQ(chain->working_curve.shape, model::WorkingCurve::Shape::kLinear);
  EXPECT_EQ(chain->working_curve.stiffness, 1.25e8);
  EXPECT_EQ(chain->EA_dynamic, 1.53e8);
  EXPECT_EQ(chain->EA_dynamic_slope, 23.12);
  EXPECT_EQ(chain->BA, 5e10);
  EXPECT_EQ(chain->BA_dynamic, 1e5);
  ASSERT_EQ(chain->EA_table.x().size(), 3u);  // the header's three lines hold the first row, as in MoorDyn
  EXPECT_EQ(chain->EA_table.x().front(), 0.01);
  ASSERT_GE(spec.lines.size(), 2u);
  EXPECT_EQ(spec.lines[0].rope_tmax0, 1.3e6);
  EXPECT_EQ(spec.lines[0].rope_tmean0, 4.3e5);
  EXPECT_EQ(spec.lines[1].rope_tmean0, -1.0);  // the skipped line: none
  // A working curve moorfarm does not know, named in the Syrope file; a SYROPE IC section with no
  // Syrope rope, at the deck's row.
  testfarms::writeTmp("syrope_deck.dat", replaced(settings, "LINEAR WCType", "CUBIC WCType"));
  const std::string bad = errorOf(deck);
  EXPECT_NE(bad.find("syrope_deck.dat:2: WCType 'CUBIC' is no working curve formula; allowed: LINEAR, QUADRATIC, EXP"),
            std::string::npos) << bad;
  const std::string lonely = errorOf(replaced(kDeck, "---------------- OPTIONS", ic + "---------------- OPTIONS"));
  expectAt(lonely, 21, 1, "no line type is a Syrope rope");
}

}  // namespace moorfarm
