#pragma once
// The farm file's keys, one table per section: name, type, unit, allowed values, default and a
// one-line description. The reader validates against it (the allowed keys, each number's
// range), `moorfarm keys` prints it as the farm YAML reference's tables (farm/README.md, between
// its `keys:` markers; a test fails when they are stale) and as a JSON Schema that editors use
// to complete and check keys (farm/moorfarm.schema.json). A new key goes into its row
// (io/KeyTable.cpp) first.
//
// Every section is in the table: environment (its seabed, current, waves, wind), line_types,
// rod_types, bodies (their rotor and external loads), templates (their motion and radial
// pattern), rods, points, lines, shared_lines (their entries), layout (placements and grids),
// failures, solver, statics, output, breaking and the top-level keys. The readers
// (io/FarmEnvironment.cpp, io/FarmObjects.cpp, io/FarmBuilder.cpp) take the allowed keys,
// ranges and defaults from it; what a row cannot say (a value checked against another key, a
// table file's columns) stays in the reader, and the row's `allowed` says it.
#include <cmath>
#include <functional>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "io/YamlField.hpp"

namespace moorfarm::io::keys {

enum class Type {
  Number,
  Integer,
  Boolean,
  Choice,
  NumberOrTable,  ///< a number in `range`, or a table [[x, y], ...] of at least two rows
  Map,            ///< a sub-section: its own section "PATH.KEY" when the table has it
  List,           ///< a list, read by its reader
  Text,           ///< a name (of a type, a point ...), checked by its reader
  Vector3,        ///< three numbers [x, y, z], each in `range`
  Vector2,        ///< two numbers [x, y]
  Vector6,        ///< six numbers, one per DOF (surge, sway, heave, roll, pitch, yaw), each in `range`
  Matrix6,        ///< a 6x6 matrix: 6 numbers (its diagonal) or 6 rows of 6
  NameOrList,     ///< a name, or a list of names
  Objects,        ///< a map name -> object, each with the keys of section `of`
};

struct Key {
  std::string name;
  Type type = Type::Number;
  std::string unit;  ///< as the reference shows it: "s", "-" (dimensionless), "" (none)
  /// Numbers and integers (and each number of a vector): the allowed interval; its unit is the
  /// one error messages name.
  Range range;
  std::vector<std::string> choices;  ///< Choice: the allowed values
  /// The default the reader falls back to (booleans 0 or 1, a choice's index); NaN where the
  /// default is not a value (derived from other keys, or none).
  double fallback = 0.0;
  std::string default_text;  ///< the default as the reference shows it ("required" when required)
  bool required = false;
  std::string doc;           ///< markdown, one line
  std::string allowed;       ///< the allowed values as the reference shows them, where the type cannot say
  /// Which kinds of the section's `type` the key belongs to, ", "-separated ("regular",
  /// "free, body"; "" for all): the reader allows a key only for those.
  std::string applies;
  /// Map, List and Objects: the section that describes the value's keys (a list's entries, a
  /// map's objects) when it is not "PATH.KEY" (a map) or "PATH.KEY[]" (a list): a template's
  /// `body` has the keys of "bodies.NAME".
  std::string of;
  bool or_none = false;  ///< a Map that may be the word `none` instead
  /// A number key bound to the member of its section's struct that holds it (`row::bound`):
  /// readBound() reads every bound key of a section into the struct, so the row is the key's
  /// one place in the reader. `owner` is the struct's type; `initial` the member's value in a
  /// default-made struct (KeyTable.* holds it to `fallback`).
  std::function<double&(void*)> member;
  std::type_index owner = typeid(void);
  std::function<double()> initial;

  /// The allowed values as the reference shows them: "> 0", "(0, 10]", "1e-09 .. 1000", a list.
  std::string allowedText() const;
};

struct Section {
  /// Dotted, from the root: "solver"; a map of named objects ends in ".NAME": "line_types.NAME".
  std::string path;
  std::vector<Key> keys;
  const Key& operator[](const std::string& name) const;
  std::set<std::string> names() const;
  /// The keys that apply to `kind` (those with no `applies`, and those whose `applies` is one
  /// of `kinds`).
  std::set<std::string> names(const std::vector<std::string>& kinds) const;
};

/// The farm file's top-level keys with a one-line description each (the reader's allowed keys,
/// the schema's properties).
const std::vector<std::pair<std::string, std::string>>& topLevel();

/// The table's rows, built once (io/KeyTable.cpp); table() holds them.
std::vector<Section> rows();
/// Every section in the table, in the reference's order.
const std::vector<Section>& table();
/// The section at `path` (std::logic_error when the table has none: a reader's bug).
const Section& section(const std::string& path);

/// A number key read from `f` as the table says: required, or `fallback` when absent (the
/// reader's, which KeyTable.* holds equal to the table's); within its range.
double read(const Field& f, const Key& k, double fallback);
/// The same for an integer key (required, or `fallback` when absent), within its bounds.
int readInteger(const Field& f, const Key& k, int fallback);
/// Every key of `s` bound to a member of T (`Key::member`), in the table's order: a required
/// one read, another read when given (else the member keeps its value, the default), each
/// within its range.
template <class T>
void readBound(const Field& f, const Section& s, T& into) {
  for (const Key& k : s.keys)
    if (k.member && k.owner == std::type_index(typeid(T))) {
      double& v = k.member(&into);
      v = read(f, k, v);
    }
}
/// A Vector3 key's value (which must be there), each number within the key's range.
Vec3 readVector3(const Field& f, const Key& k);
/// A Vector6 key's six numbers, each within the key's range.
std::vector<double> readVector6(const Field& f, const Key& k);

/// The reference's rows for the sections whose paths are given, as one markdown table with
/// the columns key, unit, default, allowed, meaning (keys as `section.key`; a named object's or
/// a list entry's keys, "line_types.NAME", "failures[]", as `key`, and those of a section
/// within the first one given as `sub.key`: "templates.NAME.radial.anchor"'s as
/// `anchor.radius` after "templates.NAME.radial").
std::string markdown(const std::vector<std::string>& paths);
/// A number as the reference and the schema write it (%g).
std::string num(double v);
/// A JSON Schema (draft 2020-12) of the farm file: every section in full (unknown keys refused,
/// numbers bounded, choices listed; a key's kinds are not told apart), `include` as any value.
std::string jsonSchema();

}  // namespace moorfarm::io::keys
