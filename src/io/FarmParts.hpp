#pragma once
// The farm reader's parts, for io/FarmReader.cpp (its one entry, io/FarmReader.hpp): the
// environment and the types (FarmEnvironment.cpp), the objects as written, bodies and
// templates (FarmObjects.cpp), and the builder that places them into a FarmSpec
// (FarmBuilder.cpp). Each reader validates its section and fails with file:line:column and the
// dotted key (io/YamlField.hpp); farm/README.md documents every key.
#include <set>
#include <string>
#include <vector>

#include "io/YamlField.hpp"
#include "system/FarmSpec.hpp"

namespace moorfarm::io::farm {

// What a farm file may ask for (README.md, "Command line": bounds): each refused with its key and the bound.
constexpr long long kMaxPlatforms = 100000;       // platforms and bodies
constexpr long long kMaxNodes = 50000000;         // line nodes in all (some 5 GB of state and copies)
constexpr long long kMaxWaveComponents = 100000;  // components x directions

// FarmEnvironment.cpp
/// User-given names become parts of dotted names (T12.L3), so they may not contain dots.
std::string objectName(const Field& key_owner, const std::string& name);
/// A time table given inline (`rows: [[t, v1, ...], ...]`) or as a text file (`file: PATH`):
/// `columns` numbers a row, the first column strictly increasing (unless `increasing` is
/// false), at least `min_rows` rows.
std::vector<std::vector<double>> readTimeTable(const Field& f, int columns, const std::string& base_dir,
                                               const std::string& what, const std::string& header,
                                               std::size_t min_rows = 2, bool increasing = true);
env::Environment readEnvironment(const Field& f, const std::string& base_dir);
model::LineType readLineType(const Field& f, const std::string& name);
model::RodType readRodType(const Field& f, const std::string& name);
model::Motion readMotion(const Field& f, const std::string& base_dir);

// FarmObjects.cpp
/// A point as written: local coordinates until a template is placed.
struct PointDef {
  model::Point point;
  Field where;
};

struct LineDef {
  std::string name, type, end_a, end_b;
  double length;
  int segments;
  Field where;
  bool rod_ends_pinned = false;
  bool generated = false;  // by a pattern (`radial`): `where` is the pattern's, with no such keys
  double rope_tmax0 = 0.0, rope_tmean0 = -1.0;  // a Syrope rope's history (-1: not given)
  double length_rate = 0.0;                     // [m/s]
  /// Where a key of the line is written, for messages.
  Field at(const char* key) const { return generated ? where : where[key]; }
};

/// A rod as written: its type is resolved when it is added (types may come from includes).
struct RodDef {
  model::Rod rod;
  std::string type;
  std::string body;  // farm level: the body a body or pinned rod is held by ("" for none)
  Field where;
};

struct TemplateDef {
  std::string name;
  model::Motion motion;
  bool has_motion = false;
  bool floating = false;  // motion type free: the platform is a Body
  model::Body body;
  std::vector<PointDef> points;
  std::vector<RodDef> rods;
  std::vector<LineDef> lines;
  std::vector<Field> failures;  // read when placed: they name the placed objects
  Field where;
};

RodDef readRod(const Field& f, const std::string& name, bool in_template);
PointDef readPoint(const Field& f, const std::string& name, bool in_template);
LineDef readLine(const Field& f, const std::string& name);
/// A body's properties; `placed` bodies (farm level) also give their position and orientation;
/// `base`, for a template that extends another, is the body it starts from.
model::Body readBody(const Field& f, const std::string& name, bool placed, const std::string& base_dir,
                     const model::Body* base = nullptr);
TemplateDef readTemplate(const Field& f, const std::string& name, const std::string& base_dir,
                         const TemplateDef* base = nullptr);
void readSolver(const Field& f, system::SolverSpec& s);
void readStatics(const Field& f, system::StaticsSpec& s);
void readOutput(const Field& f, system::OutputSpec& o);

// FarmBuilder.cpp
/// The farm's objects from its sections: line and rod types and templates from `sources` (the
/// included files, then the farm file `root`), the layout, bodies, rods, points, shared lines,
/// lines, failures and breaking of `root`, into `spec` (whose environment is read already).
void buildFarm(const Field& root, const std::vector<Field>& sources, const std::string& base_dir,
               system::FarmSpec& spec);

}  // namespace moorfarm::io::farm
