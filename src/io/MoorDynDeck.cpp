#include "io/MoorDynDeck.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "io/InputLog.hpp"
#include "io/YamlField.hpp"

namespace moorfarm::io {
namespace {

// ---------------------------------------------------------------------------------------------
// The deck as rows of fields, each field with its column, grouped by section.

struct Token {
  std::string text;
  int col = 1;  ///< 1-based column of its first character
};

struct Row {
  int line = 0;  ///< 1-based line in the deck
  std::vector<Token> fields;
  int end_col = 1;  ///< the column after the last field (where a missing one would be)
};

enum class Sec { LineTypes, RodTypes, Bodies, Rods, Points, Lines, Failure, Options, Outputs };

struct SectionKind {
  Sec sec;
  const char* title;                ///< how messages name it
  std::vector<const char*> names;   ///< headings MoorDyn accepts for it (upper case)
  bool table;                       ///< two lines of column names and units follow the heading
  const char* columns;              ///< for messages about the field count
};

const std::vector<SectionKind>& sectionKinds() {
  static const std::vector<SectionKind> kinds = {
      {Sec::LineTypes, "LINE TYPES", {"LINE TYPES", "LINE DICTIONARY"}, true,
       "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx"},
      {Sec::RodTypes, "ROD TYPES", {"ROD TYPES", "ROD DICTIONARY"}, true, "TypeName Diam Mass/m Cd Ca CdEnd CaEnd"},
      {Sec::Bodies, "BODIES", {"BODIES", "BODY LIST", "BODY PROPERTIES"}, true,
       "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca"},
      {Sec::Rods, "RODS", {"RODS", "ROD LIST", "ROD PROPERTIES"}, true,
       "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs"},
      {Sec::Points, "POINTS",
       {"POINTS", "POINT LIST", "POINT PROPERTIES", "CONNECTION PROPERTIES", "CONNECTIONS", "NODE PROPERTIES"}, true,
       "ID Attachment X Y Z Mass Volume CdA Ca (or Mass Volume FX FY FZ CdA Ca)"},
      {Sec::Lines, "LINES", {"LINES", "LINE LIST", "LINE PROPERTIES"}, true,
       "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs"},
      {Sec::Failure, "FAILURE", {"FAILURE", "FAILURES"}, true, "FailureID Point Line(s) FailTime FailTen"},
      {Sec::Options, "OPTIONS", {"OPTIONS", "SOLVER OPTIONS"}, false, "value name [description]"},
      {Sec::Outputs, "OUTPUTS", {"OUTPUTS", "OUTPUT", "OUTPUT LIST"}, false, "channel names"},
  };
  return kinds;
}

/// Sections of the format that moorfarm does not model: an error, never skipped.
const std::vector<const char*>& unsupportedSections() {
  static const std::vector<const char*> s = {"EXTERNAL LOADS", "CONTROL", "MOORDYN CONTROL"};
  return s;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// A heading's name: dashes and spacing dropped, upper case ("--- LINE TYPES ---" -> "LINE TYPES").
std::string headingName(const std::string& line) {
  std::string out;
  bool space = false;
  for (char c : line) {
    if (c == '-' || std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

/// Fields of one line: separated by spaces or tabs, `#` to the end of the line a comment.
Row splitRow(const std::string& text, int line) {
  Row r;
  r.line = line;
  std::size_t i = 0;
  const std::size_t end = std::min(text.find('#'), text.size());
  while (i < end) {
    while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= end) break;
    const std::size_t start = i;
    while (i < end && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    r.fields.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
    r.end_col = static_cast<int>(i) + 2;
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// What the deck describes, checked, before any YAML is written.

struct Curve {  ///< a number, or a table read from a file
  std::string number;                        ///< the deck's text, when a number
  std::vector<std::pair<double, double>> rows;  ///< x, y when a table
};

struct LineTypeDef {
  std::string name;
  std::string d, w, EI, Cd, Ca, CdAx, CaAx;
  Curve EA, BA;
};

struct RodTypeDef {
  std::string name, d, w, Cd, Ca, CdEnd, CaEnd;
};

struct BodyDef {
  enum Kind { kFree, kFixed, kCoupled } kind = kFree;
  std::string pos[3], rot[3], mass, volume;
  std::string cg[3] = {"0", "0", "0"}, inertia[3];
  std::string CdA[6], Ca[3];
};

struct RodDef {
  enum Kind { kFixed, kFree, kPinned, kBody, kBodyPinned, kCoupled, kCoupledPinned } kind = kFixed;
  std::string type;
  int body = 0;
  std::string ends[6];
  std::string segments;
};

struct PointDef {
  enum Kind { kFixed, kFree, kCoupled, kBody } kind = kFixed;
  int body = 0;
  std::string pos[3], mass, volume, CdA, Ca;
};

struct LineDef {
  std::string type, length, segments;
  std::string end[2];  ///< moorfarm point names
};

struct FailureDef {
  std::string point;
  std::vector<std::string> lines;
  std::string time, tension;  ///< empty when the deck gives 0 (not used)
};

/// The names of line or rod types, ", "-joined, for messages.
template <class Types>
std::string typeNames(const Types& types) {
  std::string names;
  for (const auto& t : types) names += (names.empty() ? "" : ", ") + t.name;
  return names;
}

/// "1 to N", or "none": the IDs a reference may name.
std::string idRange(std::size_t n) { return n == 0 ? "none" : "1 to " + std::to_string(n); }

/// Every heading and keyword of the format is matched in upper case, as MoorDyn does.
bool isOneOf(const std::string& word, std::initializer_list<const char*> options) {
  const std::string u = upper(word);
  return std::any_of(options.begin(), options.end(), [&](const char* o) { return u == o; });
}

/// Splits "Body12Pinned" into "BODY", 12 and "PINNED"; "R3a" into "R", 3, "A". `number` is -1
/// when there is none.
struct Word {
  std::string letters;  ///< upper case, before the number
  long number = -1;
  std::string rest;  ///< upper case, after the number
};
Word decompose(const std::string& text) {
  Word w;
  std::size_t i = 0;
  while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
  w.letters = upper(text.substr(0, i));
  const std::size_t digits = i;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  // More digits than any id: no number (the id is then reported as unknown).
  if (i > digits && i - digits <= 9) w.number = std::stol(text.substr(digits, i - digits));
  w.rest = upper(text.substr(i));
  return w;
}

class DeckReader {
 public:
  DeckReader(std::string name, std::string base_dir) : name_(std::move(name)), base_dir_(std::move(base_dir)) {}

  DeckImport read(const std::string& text);

 private:
  [[noreturn]] void fail(int line, int col, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
  }
  [[noreturn]] void fail(const Row& r, std::size_t field, const std::string& what) const {
    fail(r.line, field < r.fields.size() ? r.fields[field].col : r.end_col, what);
  }

  void splitSections(const std::string& text);
  const std::vector<Row>& rows(Sec s) const {
    static const std::vector<Row> none;
    const auto it = rows_.find(s);
    return it == rows_.end() ? none : it->second;
  }
  const char* title(Sec s) const {
    for (const auto& k : sectionKinds())
      if (k.sec == s) return k.title;
    return "";
  }
  void expectFields(const Row& r, Sec s, std::initializer_list<std::size_t> allowed) const;
  std::string number(const Row& r, std::size_t i, const char* column, bool non_negative = false) const;
  std::string count(const Row& r, std::size_t i, const char* column) const;
  void expectId(const Row& r, std::size_t id_so_far, const char* what) const;
  std::string objectName(const Row& r, std::size_t i, const char* what) const;
  Curve curve(const Row& r, std::size_t i, const char* column) const;
  std::vector<std::string> barList(const Row& r, std::size_t i, const char* column,
                                   std::initializer_list<std::size_t> counts) const;
  std::string pointRef(const Row& r, std::size_t i, const char* column, bool point_prefix) const;

  void readLineTypes();
  void readRodTypes();
  void readBodies();
  void readRods();
  void readPoints();
  void readLines();
  void readFailures();
  void readOptions();
  void readOutputs();
  std::string emit() const;

  std::string name_, base_dir_;
  std::map<Sec, std::vector<Row>> rows_;
  std::map<Sec, int> heading_line_;
  std::vector<std::string> front_matter_;
  int last_line_ = 0;

  std::vector<LineTypeDef> line_types_;
  std::vector<RodTypeDef> rod_types_;
  std::vector<BodyDef> bodies_;
  std::vector<RodDef> rods_;
  std::vector<PointDef> points_;
  std::vector<LineDef> lines_;
  std::vector<FailureDef> failures_;
  std::vector<std::string> warnings_;
  bool node_outputs_ = false;
  bool no_statics_ = false;  // TmaxIC 0

  // Options, in moorfarm's terms.
  std::string depth_, rho_ = "1025", g_ = "9.80665", kbot_ = "3.0e6", cbot_ = "3.0e5", friction_ = "0",
              scheme_ = "rk2", dt_, dt_out_;
  std::optional<double> cfl_;
  double depth_value_ = 0.0;
};

void DeckReader::splitSections(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  std::optional<Sec> current;
  int header_lines_left = 0;
  bool seen_section = false;
  std::set<Sec> seen;
  std::string ignored;  // an unknown heading whose rows would be an error
  int ignored_line = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find("---") != std::string::npos) {
      const std::string heading = headingName(line);
      if (header_lines_left > 0)
        fail(n, 1, std::string(title(*current)) + ": expected two lines of column names and units after the heading, "
                                                  "found the heading '" + heading + "'");
      current.reset();
      ignored.clear();
      bool known = false;
      for (const auto& k : sectionKinds()) {
        if (std::none_of(k.names.begin(), k.names.end(), [&](const char* nm) { return heading == nm; })) continue;
        if (seen.count(k.sec)) fail(n, 1, std::string("a second ") + k.title + " section (the first is at line " +
                                              std::to_string(heading_line_[k.sec]) + ")");
        seen.insert(k.sec);
        current = k.sec;
        heading_line_[k.sec] = n;
        header_lines_left = k.table ? 2 : 0;
        rows_[k.sec];
        known = seen_section = true;
      }
      if (!known) {
        for (const char* u : unsupportedSections())
          if (heading == u)
            fail(n, 1, "the " + heading + " section is not supported by moorfarm (it models no " +
                           (heading == "EXTERNAL LOADS" ? "external point, rod or body loads from a deck"
                                                         : "line length control") + ")");
        if (seen_section) {
          ignored = heading;
          ignored_line = n;
        }
      }
      continue;
    }
    if (!seen_section) {
      front_matter_.push_back(line);
      continue;
    }
    Row r = splitRow(line, n);
    if (header_lines_left > 0) {
      --header_lines_left;
      continue;
    }
    if (r.fields.empty()) continue;
    if (!current) {
      std::string known;
      for (const auto& k : sectionKinds()) known += std::string(known.empty() ? "" : ", ") + k.title;
      fail(r, 0, "'" + r.fields[0].text + "' is under the heading '" + ignored + "' (line " +
                     std::to_string(ignored_line) + "), which is not a section moorfarm reads; known sections: " +
                     known);
    }
    if (*current == Sec::Outputs && r.fields.size() == 1 && upper(r.fields[0].text) == "END") {
      current.reset();
      continue;
    }
    rows_[*current].push_back(std::move(r));
  }
  last_line_ = n;
  if (!seen_section) fail(1, 1, "no MoorDyn section headings (lines with '---' such as '--- LINE TYPES ---') found");
}

void DeckReader::expectFields(const Row& r, Sec s, std::initializer_list<std::size_t> allowed) const {
  if (std::find(allowed.begin(), allowed.end(), r.fields.size()) != allowed.end()) return;
  std::string counts;
  for (auto it = allowed.begin(); it != allowed.end(); ++it)
    counts += (it == allowed.begin() ? "" : (std::next(it) == allowed.end() ? " or " : ", ")) + std::to_string(*it);
  const char* columns = "";
  for (const auto& k : sectionKinds())
    if (k.sec == s) columns = k.columns;
  // Point at the first field beyond the nearest allowed count below this row's, or past the
  // end of a row that has too few.
  std::size_t at = r.fields.size();
  for (std::size_t a : allowed)
    if (a < r.fields.size() && (at == r.fields.size() || a > at)) at = a;
  fail(r, at, std::string(title(s)) + ": this row has " + std::to_string(r.fields.size()) + " fields, the section needs " +
                  counts + " (" + columns + ")");
}

std::string DeckReader::number(const Row& r, std::size_t i, const char* column, bool non_negative) const {
  const std::string& t = r.fields[i].text;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !std::isfinite(v)) fail(r, i, std::string(column) + " '" + t + "' is not a number");
  if (non_negative && v < 0) fail(r, i, std::string(column) + " " + t + " must not be negative");
  return t;
}

std::string DeckReader::count(const Row& r, std::size_t i, const char* column) const {
  const std::string& t = r.fields[i].text;
  if (t.empty() || !std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
      t.size() > 9 || std::stol(t) < 1)
    fail(r, i, std::string(column) + " '" + t + "' must be a whole number from 1 to 999999999");
  return t;
}

void DeckReader::expectId(const Row& r, std::size_t id_so_far, const char* what) const {
  const std::string& t = r.fields[0].text;
  const std::string want = std::to_string(id_so_far + 1);
  if (t != want)
    fail(r, 0, std::string(what) + " ID '" + t + "': IDs must run 1, 2, 3, ... in order; this row should be " + want);
}

std::string DeckReader::objectName(const Row& r, std::size_t i, const char* what) const {
  const std::string& t = r.fields[i].text;
  if (!std::all_of(t.begin(), t.end(),
                   [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }))
    fail(r, i, std::string(what) + " name '" + t + "': moorfarm names may hold letters, digits, '_' and '-' only");
  return t;
}

std::vector<std::string> DeckReader::barList(const Row& r, std::size_t i, const char* column,
                                             std::initializer_list<std::size_t> counts) const {
  std::vector<std::string> parts;
  std::stringstream ss(r.fields[i].text);
  for (std::string p; std::getline(ss, p, '|');) parts.push_back(p);
  if (std::find(counts.begin(), counts.end(), parts.size()) == counts.end()) {
    std::string allowed;
    for (auto it = counts.begin(); it != counts.end(); ++it)
      allowed += (it == counts.begin() ? "" : (std::next(it) == counts.end() ? " or " : ", ")) + std::to_string(*it);
    fail(r, i, std::string(column) + " '" + r.fields[i].text + "' has " + std::to_string(parts.size()) +
                   " '|'-separated values; allowed: " + allowed);
  }
  for (const std::string& p : parts) {
    char* end = nullptr;
    const double v = std::strtod(p.c_str(), &end);
    if (p.empty() || *end != '\0' || !std::isfinite(v))
      fail(r, i, std::string(column) + " '" + r.fields[i].text + "': '" + p + "' is not a number");
  }
  return parts;
}

Curve DeckReader::curve(const Row& r, std::size_t i, const char* column) const {
  const std::string& t = r.fields[i].text;
  Curve c;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() && *end == '\0' && std::isfinite(v)) {
    c.number = t;
    return c;
  }
  if (t.find('|') != std::string::npos || upper(t).rfind("SYROPE:", 0) == 0)
    fail(r, i, std::string(column) + " '" + t + "': viscoelastic ('|'-separated) and Syrope line models are not "
                                                "supported by moorfarm; give one number or a table file");
  // A table file, as MoorDyn reads it: three header lines, then "x y" rows.
  const std::string path = (std::filesystem::path(base_dir_) / t).string();
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    fail(r, i, std::string(column) + " '" + t + "' is neither a number nor a readable table file (" + path + ": " + problem + ")");
  std::ifstream in(path);
  if (!in) fail(r, i, std::string(column) + " '" + t + "' is neither a number nor a readable table file (" + path + ")");
  InputLog::record(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n <= 3) continue;
    const Row tr = splitRow(line, n);
    if (tr.fields.empty()) continue;
    double xy[2];
    for (int k = 0; k < 2; ++k) {
      char* e = nullptr;
      xy[k] = k < static_cast<int>(tr.fields.size()) ? std::strtod(tr.fields[k].text.c_str(), &e) : NAN;
      if (k >= static_cast<int>(tr.fields.size()) || *e != '\0' || !std::isfinite(xy[k]))
        throw InputError(path + ":" + std::to_string(n) + ":" +
                         std::to_string(k < static_cast<int>(tr.fields.size()) ? tr.fields[k].col : tr.end_col) +
                         ": a table row needs two numbers (after three header lines), for the " + column + " of line type '" +
                         r.fields[0].text + "' (" + name_ + ":" + std::to_string(r.line) + ")");
    }
    c.rows.emplace_back(xy[0], xy[1]);
  }
  if (c.rows.size() < 2)
    fail(r, i, std::string(column) + " table '" + path + "' has " + std::to_string(c.rows.size()) +
                   " rows after its three header lines; it needs at least 2");
  return c;
}

void DeckReader::readLineTypes() {
  for (const Row& r : rows(Sec::LineTypes)) {
    expectFields(r, Sec::LineTypes, {10, 11, 13});
    LineTypeDef t;
    t.name = objectName(r, 0, "line type");
    for (const auto& o : line_types_)
      if (o.name == t.name) fail(r, 0, "line type '" + t.name + "' is defined twice");
    t.d = number(r, 1, "Diam", true);
    t.w = number(r, 2, "Mass/m", true);
    t.EA = curve(r, 3, "EA");
    t.BA = curve(r, 4, "BA/-zeta");
    t.EI = number(r, 5, "EI (a bending-stiffness table is not supported: give one number)", true);
    t.Cd = number(r, 6, "Cd", true);
    t.Ca = number(r, 7, "Ca", true);
    t.CdAx = number(r, 8, "CdAx", true);
    t.CaAx = number(r, 9, "CaAx", true);
    if (r.fields.size() > 10 && std::strtod(number(r, 10, "Cl").c_str(), nullptr) != 0.0)
      fail(r, 10, "Cl " + r.fields[10].text + ": vortex-induced vibration (a nonzero lift coefficient) is not "
                                              "supported by moorfarm; set Cl to 0 or drop the VIV columns");
    line_types_.push_back(t);
  }
}

void DeckReader::readRodTypes() {
  for (const Row& r : rows(Sec::RodTypes)) {
    expectFields(r, Sec::RodTypes, {7});
    RodTypeDef t;
    t.name = objectName(r, 0, "rod type");
    for (const auto& o : rod_types_)
      if (o.name == t.name) fail(r, 0, "rod type '" + t.name + "' is defined twice");
    t.d = number(r, 1, "Diam", true);
    t.w = number(r, 2, "Mass/m", true);
    t.Cd = number(r, 3, "Cd", true);
    t.Ca = number(r, 4, "Ca", true);
    t.CdEnd = number(r, 5, "CdEnd", true);
    t.CaEnd = number(r, 6, "CaEnd", true);
    rod_types_.push_back(t);
  }
}

void DeckReader::readBodies() {
  for (const Row& r : rows(Sec::Bodies)) {
    expectFields(r, Sec::Bodies, {14});
    expectId(r, bodies_.size(), "body");
    BodyDef b;
    const std::string& kind = r.fields[1].text;
    if (isOneOf(kind, {"FREE"})) b.kind = BodyDef::kFree;
    else if (isOneOf(kind, {"FIXED", "FIX", "ANCHOR"})) b.kind = BodyDef::kFixed;
    else if (isOneOf(kind, {"COUPLED", "VESSEL", "VES", "CPLD"})) b.kind = BodyDef::kCoupled;
    else if (isOneOf(kind, {"COUPLEDPINNED", "VESSELPINNED", "VESPIN", "CPLDPIN"}))
      fail(r, 1, "body Attachment '" + kind + "': a coupled-pinned body (position given, rotations free) is not "
                                              "supported by moorfarm; allowed: Free, Fixed, Coupled");
    else
      fail(r, 1, "body Attachment '" + kind + "' is not one moorfarm knows; allowed: Free, Fixed (Anchor), Coupled (Vessel)");
    static const char* cols[] = {"X0", "Y0", "Z0", "r0", "p0", "y0"};
    for (int k = 0; k < 3; ++k) b.pos[k] = number(r, 2 + k, cols[k]);
    for (int k = 0; k < 3; ++k) b.rot[k] = number(r, 5 + k, cols[3 + k]);
    if (b.kind != BodyDef::kFree)
      for (int k = 0; k < 2; ++k)
        if (std::strtod(b.rot[k].c_str(), nullptr) != 0.0)
          fail(r, 5 + k, std::string(cols[3 + k]) + " " + b.rot[k] + ": moorfarm holds or moves a body from a pose "
                                                                     "with yaw only; roll and pitch must be 0 here");
    b.mass = number(r, 8, "Mass", true);
    const auto cg = barList(r, 9, "CG", {1, 3});
    if (cg.size() == 1) b.cg[2] = cg[0];
    else for (int k = 0; k < 3; ++k) b.cg[k] = cg[k];
    const auto in = barList(r, 10, "I", {1, 3});
    for (int k = 0; k < 3; ++k) b.inertia[k] = in[in.size() == 1 ? 0 : k];
    b.volume = number(r, 11, "Volume", true);
    const auto cda = barList(r, 12, "CdA", {1, 2, 3, 6});
    for (int k = 0; k < 6; ++k) {
      // 1: all six; 2: translational, rotational; 3: per axis for both; 6: each DOF.
      const std::size_t n = cda.size();
      b.CdA[k] = n == 1 ? cda[0] : n == 2 ? cda[k / 3] : n == 3 ? cda[k % 3] : cda[k];
    }
    const auto ca = barList(r, 13, "Ca", {1, 3});
    for (int k = 0; k < 3; ++k) b.Ca[k] = ca[ca.size() == 1 ? 0 : k];
    if (b.kind == BodyDef::kFree && std::strtod(b.mass.c_str(), nullptr) < 0.0)
      fail(r, 8, "Mass " + b.mass + ": a body's mass must be >= 0 (0: its rods and points carry it)");
    bodies_.push_back(b);
  }
}

void DeckReader::readRods() {
  for (const Row& r : rows(Sec::Rods)) {
    expectFields(r, Sec::Rods, {11});
    expectId(r, rods_.size(), "rod");
    RodDef d;
    d.type = r.fields[1].text;
    if (std::none_of(rod_types_.begin(), rod_types_.end(), [&](const RodTypeDef& t) { return t.name == d.type; })) {
      const std::string names = typeNames(rod_types_);
      fail(r, 1, "RodType '" + d.type + "' is not in ROD TYPES" + (names.empty() ? " (there is none)" : " (" + names + ")"));
    }
    const Word w = decompose(r.fields[2].text);
    const std::string& kind = r.fields[2].text;
    if (isOneOf(kind, {"FIXED", "FIX", "ANCHOR"})) d.kind = RodDef::kFixed;
    else if (isOneOf(kind, {"FREE", "POINT", "CON"})) d.kind = RodDef::kFree;
    else if (isOneOf(kind, {"PINNED", "PIN"})) d.kind = RodDef::kPinned;
    else if (isOneOf(kind, {"COUPLED", "VESSEL", "VES", "CPLD"})) d.kind = RodDef::kCoupled;
    else if (isOneOf(kind, {"COUPLEDPINNED", "VESSELPINNED", "VESPIN", "CPLDPIN"})) d.kind = RodDef::kCoupledPinned;
    else if (w.letters == "BODY" && w.number >= 0 && (w.rest.empty() || w.rest == "PINNED" || w.rest == "PIN")) {
      if (w.number < 1 || w.number > static_cast<long>(bodies_.size()))
        fail(r, 2, "rod Attachment '" + kind + "': there is no body " + std::to_string(w.number) + " (bodies are " +
                       idRange(bodies_.size()) + ")");
      d.kind = w.rest.empty() ? RodDef::kBody : RodDef::kBodyPinned;
      d.body = static_cast<int>(w.number);
    } else {
      fail(r, 2, "rod Attachment '" + kind + "' is not one moorfarm knows; allowed: Fixed, Free, Pinned, Coupled, "
                                             "CoupledPinned, Body<N>, Body<N>Pinned");
    }
    static const char* cols[] = {"Xa", "Ya", "Za", "Xb", "Yb", "Zb"};
    for (int k = 0; k < 6; ++k) d.ends[k] = number(r, 3 + k, cols[k]);
    d.segments = count(r, 9, "NumSegs");
    rods_.push_back(d);
  }
}

void DeckReader::readPoints() {
  for (const Row& r : rows(Sec::Points)) {
    expectFields(r, Sec::Points, {9, 12});
    expectId(r, points_.size(), "point");
    PointDef p;
    const std::string& kind = r.fields[1].text;
    const Word w = decompose(kind);
    if (isOneOf(kind, {"FIXED", "FIX", "ANCHOR"})) p.kind = PointDef::kFixed;
    else if (isOneOf(kind, {"FREE", "POINT", "CONNECT", "CON"})) p.kind = PointDef::kFree;
    else if (isOneOf(kind, {"COUPLED", "VESSEL", "VES", "FAIRLEAD", "CPLD"})) p.kind = PointDef::kCoupled;
    else if (w.letters == "BODY" && w.number >= 0 && w.rest.empty()) {
      if (w.number < 1 || w.number > static_cast<long>(bodies_.size()))
        fail(r, 1, "point Attachment '" + kind + "': there is no body " + std::to_string(w.number) + " (bodies are " +
                       idRange(bodies_.size()) + ")");
      p.kind = PointDef::kBody;
      p.body = static_cast<int>(w.number);
    } else {
      fail(r, 1, "point Attachment '" + kind + "' is not one moorfarm knows; allowed: Fixed (Anchor), Free (Connect), "
                                               "Coupled (Vessel, Fairlead), Body<N>");
    }
    static const char* cols[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) p.pos[k] = number(r, 2 + k, cols[k]);
    p.mass = number(r, 5, "Mass", true);
    p.volume = number(r, 6, "Volume", true);
    std::size_t next = 7;
    if (r.fields.size() == 12) {
      static const char* fcols[] = {"FX", "FY", "FZ"};
      for (int k = 0; k < 3; ++k)
        if (std::strtod(number(r, 7 + k, fcols[k]).c_str(), nullptr) != 0.0)
          fail(r, 7 + k, std::string(fcols[k]) + " " + r.fields[7 + k].text + ": a steady external force on a point "
                                                                              "is not supported by moorfarm; it must be 0");
      next = 10;
    }
    p.CdA = number(r, next, "CdA", true);
    p.Ca = number(r, next + 1, "Ca", true);
    const double z = std::strtod(p.pos[2].c_str(), nullptr);
    if (p.kind == PointDef::kFixed || p.kind == PointDef::kFree) depth_value_ = std::max(depth_value_, -z);
    points_.push_back(p);
  }
}

/// A point number or a rod end R<N>A / R<N>B, as LINES and FAILURE give them; FAILURE may
/// also write a point as P<N>, Point<N>, C<N> or Con<N> (`point_prefix`).
std::string DeckReader::pointRef(const Row& r, std::size_t i, const char* column, bool point_prefix) const {
  const std::string& t = r.fields[i].text;
  const Word w = decompose(t);
  const bool point = w.letters.empty() || (point_prefix && (w.letters == "P" || w.letters == "POINT" ||
                                                             w.letters == "C" || w.letters == "CON"));
  if (point && w.number >= 0 && w.rest.empty()) {
    if (w.number < 1 || w.number > static_cast<long>(points_.size()))
      fail(r, i, std::string(column) + " '" + t + "': there is no point " + std::to_string(w.number) + " (points are " +
                     idRange(points_.size()) + ")");
    return "P" + std::to_string(w.number);
  }
  if ((w.letters == "R" || w.letters == "ROD") && w.number >= 0 && (w.rest == "A" || w.rest == "B")) {
    if (w.number < 1 || w.number > static_cast<long>(rods_.size()))
      fail(r, i, std::string(column) + " '" + t + "': there is no rod " + std::to_string(w.number) + " (rods are " +
                     idRange(rods_.size()) + ")");
    return "R" + std::to_string(w.number) + "." + w.rest;
  }
  fail(r, i, std::string(column) + " '" + t + "' is neither a point number nor a rod end (R<N>A or R<N>B)");
}

void DeckReader::readLines() {
  // Rods and bodies may move alone (MoorDyn's rod tests have no lines); points alone may not.
  if (rows(Sec::Lines).empty() && rods_.empty() && bodies_.empty())
    fail(heading_line_.count(Sec::Lines) ? heading_line_.at(Sec::Lines) : last_line_ + 1, 1,
         heading_line_.count(Sec::Lines) ? "the LINES section lists no line; a deck without rods or bodies needs one"
                                         : "no LINES section: a deck without rods or bodies needs at least one line");
  for (const Row& r : rows(Sec::Lines)) {
    expectFields(r, Sec::Lines, {7});
    expectId(r, lines_.size(), "line");
    LineDef l;
    l.type = r.fields[1].text;
    if (std::none_of(line_types_.begin(), line_types_.end(), [&](const LineTypeDef& t) { return t.name == l.type; })) {
      const std::string names = typeNames(line_types_);
      fail(r, 1, "LineType '" + l.type + "' is not in LINE TYPES" +
                     (names.empty() ? " (there is no LINE TYPES section)" : " (" + names + ")"));
    }
    l.end[0] = pointRef(r, 2, "AttachA", false);
    l.end[1] = pointRef(r, 3, "AttachB", false);
    l.length = number(r, 4, "UnstrLen");
    if (std::strtod(l.length.c_str(), nullptr) <= 0.0) fail(r, 4, "UnstrLen " + l.length + " must be > 0");
    l.segments = count(r, 5, "NumSegs");
    lines_.push_back(l);
  }
}

void DeckReader::readFailures() {
  for (const Row& r : rows(Sec::Failure)) {
    expectFields(r, Sec::Failure, {5});
    expectId(r, failures_.size(), "failure");
    FailureDef f;
    const std::string& at = r.fields[1].text;
    f.point = pointRef(r, 1, "Point", true);
    std::stringstream ss(r.fields[2].text);
    for (std::string id; std::getline(ss, id, ',');) {
      const Word lw = decompose(id);
      if (!lw.letters.empty() || lw.number < 1 || !lw.rest.empty() || lw.number > static_cast<long>(lines_.size()))
        fail(r, 2, "Line(s) '" + r.fields[2].text + "': '" + id + "' is not a line number (lines are 1 to " +
                       std::to_string(lines_.size()) + ")");
      const LineDef& l = lines_[lw.number - 1];
      if (l.end[0] != f.point && l.end[1] != f.point)
        fail(r, 2, "Line(s): line " + id + " is not attached to " + at);
      f.lines.push_back("L" + std::to_string(lw.number));
    }
    const std::string t = number(r, 3, "FailTime", true), ten = number(r, 4, "FailTen", true);
    if (std::strtod(t.c_str(), nullptr) > 0.0) f.time = t;
    if (std::strtod(ten.c_str(), nullptr) > 0.0) f.tension = ten;
    if (f.time.empty() && f.tension.empty())
      fail(r, 3, "FailTime and FailTen are both 0: the failure would never happen (0 means 'not used')");
    failures_.push_back(f);
  }
}

void DeckReader::readOptions() {
  std::optional<std::string> cfl_text;
  for (const Row& r : rows(Sec::Options)) {
    if (r.fields.size() < 2) fail(r, 1, "OPTIONS: a row is 'value name [description]'; this one has no name");
    const std::string value = r.fields[0].text, key = lower(r.fields[1].text);
    auto num = [&](bool non_negative = true) { return number(r, 0, r.fields[1].text.c_str(), non_negative); };
    auto skipped = [&](const std::string& why) {
      warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": option " + r.fields[1].text + " skipped: " + why);
    };
    if (key == "dtm" || key == "dt") dt_ = num();
    else if (key == "cfl") cfl_text = num();
    else if (key == "tscheme") {
      static const std::map<std::string, std::string> schemes = {
          {"EULER", "euler"}, {"HEUN", "heun"}, {"RK2", "rk2"}, {"RK4", "rk4"}, {"AB2", "ab2"}, {"AB3", "ab3"}};
      const auto it = schemes.find(upper(value));
      if (it == schemes.end())
        fail(r, 0, "tScheme '" + value + "' is not one moorfarm has; allowed: Euler, Heun, RK2, RK4, AB2, AB3");
      scheme_ = it->second;
      if (scheme_ == "heun")
        warnings_.push_back(name_ + ":" + std::to_string(r.line) +
                            ": tScheme Heun imported as moorfarm's heun, the classic two-evaluation Heun "
                            "(explicit trapezoidal rule). MoorDyn's Heun predicts with the derivative of the step "
                            "before and corrects once: one evaluation a step, so moorfarm's costs twice the "
                            "evaluations at the same dtM and differs from it by the schemes' error; ab2 is the "
                            "one-evaluation second-order scheme here (solver.scheme)");
    } else if (key == "g" || key == "gravity") g_ = num();
    else if (key == "rho" || key == "wtrdnsty" || key == "rhow") rho_ = num();
    else if (key == "wtrdpth") depth_ = num();
    else if (key == "kbot" || key == "kb") kbot_ = num();
    else if (key == "cbot" || key == "cb") cbot_ = num();
    else if (key == "frictioncoefficient") friction_ = num();
    else if (key == "fricdamp" || key == "cv") {
      num();
      skipped("MoorDyn ramps friction with a slope FricDamp x mu independent of the contact force; moorfarm's "
              "regularised Coulomb friction ramps over seabed.friction_velocity (0.01 m/s unless set), so only "
              "slow sliding differs");
    }
    else if (key == "statdynfricscale" || key == "mc") {
      if (std::strtod(num().c_str(), nullptr) != 1.0)
        fail(r, 0, r.fields[1].text + " " + value + ": a static friction above the dynamic one is not supported by "
                                                    "moorfarm; it must be 1");
    } else if (key == "dtout") dt_out_ = num();
    else if (key == "wavekin" || key == "currents") {
      if (value != "0")
        fail(r, 0, r.fields[1].text + " " + value + ": MoorDyn's water-kinematics inputs are not read by moorfarm; set "
                                                    "it to 0 and give the sea in the farm's environment.waves/current");
    } else if (key == "waterkin" || key == "seafloorfile") {
      fail(r, 0, r.fields[1].text + " '" + value + "': " +
                     (key == "waterkin" ? "MoorDyn water-kinematics files" : "3D seafloor files") +
                     " are not supported by moorfarm");
    } else if (key == "tmaxic" || key == "ictmax") {
      // MoorDyn relaxes to equilibrium for up to TmaxIC seconds; 0 starts the dynamics from
      // the given positions (its catenary first guess), as statics.enabled: false does.
      if (std::strtod(num().c_str(), nullptr) <= 0.0) no_statics_ = true;
      else skipped("it tunes MoorDyn's initial-condition solver; moorfarm's static solve converges to statics.tolerance");
    } else if (key == "dtic" || key == "icdt" || key == "cdscaleic" ||
               key == "icdfac" || key == "threshic" || key == "icthresh" || key == "icgendynamic" ||
               key == "gendynamicic") {
      num();
      skipped("it tunes MoorDyn's initial-condition solver; moorfarm's static solve converges to statics.tolerance");
    } else if (key == "fileic" || key == "icfile") {
      skipped("a saved MoorDyn state only changes where the initial solve starts, not the equilibrium it reaches");
    } else if (key == "writelog" || key == "writeunits" || key == "disableoutput" || key == "disableouttime" ||
               key == "outswitch" || key == "echo") {
      skipped("it only changes MoorDyn's console and text output");
    } else {
      fail(r, 1, "option '" + r.fields[1].text +
                     "' is not one moorfarm reads; known: dtM, CFL, tScheme, g, rho (WtrDnsty), WtrDpth, kBot, cBot, "
                     "FrictionCoefficient, FricDamp, StatDynFricScale, dtOut, WaveKin, Currents (0 only), and the "
                     "initial-condition and log options MoorDyn-only (dtIC, TmaxIC, CdScaleIC, threshIC, "
                     "ICgenDynamic, fileIC, writeLog, WriteUnits, disableOutput, disableOutTime)");
    }
  }
  if (!depth_.empty()) depth_value_ = std::max(depth_value_, std::strtod(depth_.c_str(), nullptr));
  if (depth_value_ <= 0.0)
    fail(heading_line_.count(Sec::Options) ? heading_line_.at(Sec::Options) : last_line_ + 1, 1,
         "no water depth: give WtrDpth in OPTIONS (or put an anchor below the surface)");
  if (cfl_text) cfl_ = std::strtod(cfl_text->c_str(), nullptr);
}

void DeckReader::readOutputs() {
  // Channels are checked for the objects they name; moorfarm's result file holds every end
  // tension and point position anyway, and node channels switch on node positions.
  for (const Row& r : rows(Sec::Outputs)) {
    for (std::size_t i = 0; i < r.fields.size(); ++i) {
      const std::string c = upper(r.fields[i].text);
      // The object number after `prefix` is checked; the rest of the channel name is returned.
      auto object = [&](const std::string& prefix, std::size_t count, const char* what) {
        const std::string digits = c.substr(prefix.size());
        std::size_t k = 0;
        while (k < digits.size() && std::isdigit(static_cast<unsigned char>(digits[k]))) ++k;
        if (k == 0) fail(r, i, "output channel '" + r.fields[i].text + "': no " + what + " number after " + prefix);
        const long id = k <= 9 ? std::stol(digits.substr(0, k)) : -1;
        if (id < 1 || id > static_cast<long>(count))
          fail(r, i, "output channel '" + r.fields[i].text + "': there is no " + what + " " + std::to_string(id));
        return digits.substr(k);
      };
      if (c.rfind("FAIRTEN", 0) == 0 || c.rfind("ANCHTEN", 0) == 0) {
        if (!object(c.substr(0, 7), lines_.size(), "line").empty())
          fail(r, i, "output channel '" + r.fields[i].text + "': expected FairTen<N> or AnchTen<N>");
      } else if (c.rfind("LINE", 0) == 0 || (c[0] == 'L' && c.size() > 1 && std::isdigit(static_cast<unsigned char>(c[1])))) {
        const std::string rest = object(c.rfind("LINE", 0) == 0 ? "LINE" : "L", lines_.size(), "line");
        if (!rest.empty() && rest[0] == 'N') node_outputs_ = true;
      } else if (c.rfind("POINT", 0) == 0 || c.rfind("CON", 0) == 0) {
        object(c.rfind("POINT", 0) == 0 ? "POINT" : "CON", points_.size(), "point");
      } else if (c.rfind("BODY", 0) == 0) {
        object("BODY", bodies_.size(), "body");
      } else if (c.rfind("ROD", 0) == 0) {
        object("ROD", rods_.size(), "rod");
      } else {
        fail(r, i, "output channel '" + r.fields[i].text + "' names no line, point, rod or body (FairTen<N>, "
                                                            "AnchTen<N>, Line<N>..., Point<N>..., Rod<N>..., Body<N>...)");
      }
    }
  }
}

/// The shortest decimal text that reads back as `v`.
std::string shortest(double v) {
  char buf[40];
  for (int p = 6; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string list(const std::string* v, int n) {
  std::string s = "[";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + v[k];
  return s + "]";
}

std::string curveYaml(const Curve& c) {
  if (c.rows.empty()) return c.number;
  std::string s = "[";
  for (std::size_t i = 0; i < c.rows.size(); ++i)
    s += (i ? ", [" : "[") + shortest(c.rows[i].first) + ", " + shortest(c.rows[i].second) + "]";
  return s + "]";
}

std::string DeckReader::emit() const {
  std::ostringstream y;
  y << "# Imported by moorfarm import-moordyn from the MoorDyn deck " << name_ << ".\n";
  for (const std::string& l : front_matter_) {
    const Row r = splitRow(l, 0);
    if (!r.fields.empty()) y << "#   " << l << "\n";
  }
  y << "# Deck objects keep their numbers: line 3 is L3, point 5 is P5, rod 2 is R2 (its ends\n"
       "# R2.A, R2.B), body 1 is B1.\n";
  const bool vessel = std::any_of(points_.begin(), points_.end(), [](const PointDef& p) { return p.kind == PointDef::kCoupled; }) ||
                      std::any_of(rods_.begin(), rods_.end(), [](const RodDef& r) {
                        return r.kind == RodDef::kCoupled || r.kind == RodDef::kCoupledPinned;
                      });
  if (vessel)
    y << "# The deck's coupled points and rods ride on the body 'vessel', held fixed at the origin;\n"
         "# move it with, e.g., --set 'bodies.vessel.motion={type: harmonic, amplitude: [5, 0, 0, 0, 0, 0],\n"
         "# period: [20, 0, 0, 0, 0, 0]}'.\n";
  y << "\nenvironment:\n  depth: " << shortest(depth_value_) << "\n  water_density: " << rho_ << "\n  gravity: " << g_
    << "\n  seabed: {stiffness: " << kbot_ << ", damping: " << cbot_ << ", friction: " << friction_ << "}\n";

  y << "\nline_types:\n";
  for (const auto& t : line_types_)
    y << "  " << t.name << ": {diameter: " << t.d << ", mass_per_length: " << t.w << ", EA: " << curveYaml(t.EA)
      << ", BA: " << curveYaml(t.BA) << ", EI: " << t.EI << ", Cd: " << t.Cd << ", Ca: " << t.Ca << ", CdAx: " << t.CdAx
      << ", CaAx: " << t.CaAx << "}\n";
  if (!rod_types_.empty()) {
    y << "\nrod_types:\n";
    for (const auto& t : rod_types_)
      y << "  " << t.name << ": {diameter: " << t.d << ", mass_per_length: " << t.w << ", Cd: " << t.Cd << ", Ca: " << t.Ca
        << ", CdEnd: " << t.CdEnd << ", CaEnd: " << t.CaEnd << "}\n";
  }

  if (!bodies_.empty() || vessel) {
    y << "\nbodies:\n";
    if (vessel) y << "  vessel: {position: [0, 0, 0], motion: {type: fixed}}\n";
    const double rho = std::strtod(rho_.c_str(), nullptr);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const BodyDef& b = bodies_[i];
      y << "  B" << i + 1 << ":\n    position: " << list(b.pos, 3) << "\n";
      if (b.kind != BodyDef::kFree) {
        y << "    orientation: [0, 0, " << b.rot[2] << "]\n    motion: {type: fixed}"
          << (b.kind == BodyDef::kCoupled ? "   # coupled in the deck: give it a motion to move it" : "") << "\n";
        continue;
      }
      std::string rot_drag[3];
      for (int k = 0; k < 3; ++k) rot_drag[k] = shortest(0.5 * rho * std::strtod(b.CdA[3 + k].c_str(), nullptr));
      y << "    orientation: " << list(b.rot, 3) << "\n    mass: " << b.mass << "\n    cg: " << list(b.cg, 3)
        << "\n    volume: " << b.volume << "\n    inertia: " << list(b.inertia, 3) << "\n    CdA: " << list(b.CdA, 3)
        << "\n    Ca: " << list(b.Ca, 3) << "\n    rotational_drag: " << list(rot_drag, 3)
        << "   # 0.5 rho CdA of the rotational DOFs\n";
    }
  }

  if (!rods_.empty()) {
    y << "\nrods:\n";
    for (std::size_t i = 0; i < rods_.size(); ++i) {
      const RodDef& r = rods_[i];
      y << "  R" << i + 1 << ": {type: " << r.type << ", attachment: ";
      switch (r.kind) {
        case RodDef::kFixed: y << "fixed"; break;
        case RodDef::kFree: y << "free"; break;
        case RodDef::kPinned: y << "pinned"; break;
        case RodDef::kBody: y << "body, body: B" << r.body; break;
        case RodDef::kBodyPinned: y << "pinned, body: B" << r.body; break;
        case RodDef::kCoupled: y << "body, body: vessel"; break;
        case RodDef::kCoupledPinned: y << "pinned, body: vessel"; break;
      }
      y << ", end_a: " << list(r.ends, 3) << ", end_b: " << list(r.ends + 3, 3) << ", segments: " << r.segments << "}\n";
    }
  }

  y << "\npoints:\n";
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const PointDef& p = points_[i];
    y << "  P" << i + 1 << ": {type: ";
    switch (p.kind) {
      case PointDef::kFixed: y << "fixed"; break;
      case PointDef::kFree: y << "free"; break;
      case PointDef::kCoupled: y << "body, body: vessel"; break;
      case PointDef::kBody: y << "body, body: B" << p.body; break;
    }
    y << ", position: " << list(p.pos, 3);
    if (p.kind == PointDef::kFree || p.kind == PointDef::kBody)
      y << ", mass: " << p.mass << ", volume: " << p.volume << ", CdA: " << p.CdA << ", Ca: " << p.Ca;
    y << "}\n";
  }

  if (!lines_.empty()) y << "\nlines:\n";
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const LineDef& l = lines_[i];
    y << "  L" << i + 1 << ": {type: " << l.type << ", length: " << l.length << ", segments: " << l.segments
      << ", end_a: " << l.end[0] << ", end_b: " << l.end[1] << "}\n";
  }

  if (!failures_.empty()) {
    y << "\nfailures:\n";
    for (const FailureDef& f : failures_) {
      y << "  - {point: " << f.point << ", lines: [";
      for (std::size_t k = 0; k < f.lines.size(); ++k) y << (k ? ", " : "") << f.lines[k];
      y << "]";
      if (!f.time.empty()) y << ", time: " << f.time;
      if (!f.tension.empty()) y << ", tension: " << f.tension;
      y << "}\n";
    }
  }

  y << "\nsolver: {scheme: " << scheme_;
  if (!dt_.empty() || cfl_) {
    // MoorDyn's CFL is dt over the natural period 2 pi sqrt(m / k) of a line segment (mass
    // w l, stiffness EA / l); with both dtM and CFL the smaller step wins.
    double dt = dt_.empty() ? std::numeric_limits<double>::infinity() : std::strtod(dt_.c_str(), nullptr);
    if (cfl_) {
      for (const LineDef& l : lines_) {
        const auto& t = *std::find_if(line_types_.begin(), line_types_.end(), [&](const LineTypeDef& lt) { return lt.name == l.type; });
        double ea = 0.0;
        if (t.EA.rows.empty()) ea = std::strtod(t.EA.number.c_str(), nullptr);
        else ea = t.EA.rows[1].second / t.EA.rows[1].first;  // the table's secant at its second row
        const double seg = std::strtod(l.length.c_str(), nullptr) / std::strtod(l.segments.c_str(), nullptr);
        const double w = std::strtod(t.w.c_str(), nullptr);
        if (std::isfinite(ea) && ea > 0.0 && w > 0.0) dt = std::min(dt, *cfl_ * 2.0 * kPi * seg * std::sqrt(w / ea));
      }
    }
    if (std::isfinite(dt)) y << ", dt: " << (dt_.empty() || dt < std::strtod(dt_.c_str(), nullptr) ? shortest(dt) : dt_);
  }
  y << "}\n";
  if (no_statics_) y << "statics: {enabled: false}  # TmaxIC 0: no initial-condition solve\n";
  y << "output: {";
  if (!dt_out_.empty() && std::strtod(dt_out_.c_str(), nullptr) > 0.0) y << "interval: " << dt_out_ << ", ";
  y << "node_positions: " << (node_outputs_ ? "true" : "false") << "}\n";
  return y.str();
}

DeckImport DeckReader::read(const std::string& text) {
  splitSections(text);
  if (rows(Sec::LineTypes).empty() && !rows(Sec::Lines).empty())
    fail(rows(Sec::Lines).front(), 1,
         "LineType '" + rows(Sec::Lines).front().fields[std::min<std::size_t>(1, rows(Sec::Lines).front().fields.size() - 1)].text +
             "': there is no LINE TYPES section before LINES");
  readLineTypes();
  readRodTypes();
  readBodies();
  readRods();
  readPoints();
  readLines();
  readFailures();
  readOptions();
  readOutputs();
  return {emit(), warnings_};
}

}  // namespace

DeckImport importMoorDynText(const std::string& text, const std::string& name, const std::string& base_dir) {
  return DeckReader(name, base_dir).read(text);
}

DeckImport importMoorDyn(const std::string& path) {
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    throw InputError(path + ": cannot open the MoorDyn deck: " + problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the MoorDyn deck");
  InputLog::record(path);
  std::ostringstream text;
  text << in.rdbuf();
  return importMoorDynText(text.str(), path, std::filesystem::path(path).parent_path().string());
}

bool isMoorDynDeck(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  return ext != ".yaml" && ext != ".yml";
}

}  // namespace moorfarm::io
