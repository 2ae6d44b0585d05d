#include "io/MoorDynDeck.hpp"

#include "io/MoorDynDeckParts.hpp"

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

namespace moorfarm::io::deck {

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
      {Sec::SyropeIC, "SYROPE IC", {"SYROPE IC"}, true, "Line(s) Tmax0 Tmean0"},
      {Sec::Options, "OPTIONS", {"OPTIONS", "SOLVER OPTIONS"}, false, "value name [description]"},
      {Sec::Outputs, "OUTPUTS", {"OUTPUTS", "OUTPUT", "OUTPUT LIST"}, false, "channel names"},
  };
  return kinds;
}

/// Sections of the format that moorfarm does not model: an error, never skipped.
/// Sections moorfarm refuses, each with what it would model.
const std::vector<std::pair<const char*, const char*>>& unsupportedSections() {
  static const std::vector<std::pair<const char*, const char*>> s = {
      {"EXTERNAL LOADS", "external point, rod or body loads from a deck"},
      {"CONTROL", "line length control"},
      {"MOORDYN CONTROL", "line length control"}};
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
        for (const auto& [u, what] : unsupportedSections())
          if (heading == u) fail(n, 1, "the " + heading + " section is not supported by moorfarm (it models no " + what + ")");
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

std::string DeckReader::count(const Row& r, std::size_t i, const char* column, int lowest) const {
  const std::string& t = r.fields[i].text;
  if (t.empty() || !std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
      t.size() > 9 || std::stol(t) < lowest)
    fail(r, i, std::string(column) + " '" + t + "' must be a whole number from " + std::to_string(lowest) +
                   " to 999999999");
  return t;
}

void DeckReader::expectId(const Row& r, std::size_t id_so_far, const char* what) const {
  const std::string& t = r.fields[0].text;
  const std::string want = std::to_string(id_so_far + 1);
  if (t != want)
    fail(r, 0, std::string(what) + " ID '" + t + "': IDs must run 1, 2, 3, ... in order; this row should be " + want);
}

const std::vector<Row>& DeckReader::numberedRows(Sec s, std::initializer_list<std::size_t> allowed, const char* what) const {
  const std::vector<Row>& all = rows(s);
  for (std::size_t k = 0; k < all.size(); ++k) {
    expectFields(all[k], s, allowed);
    expectId(all[k], k, what);
  }
  return all;
}

const std::vector<Row>& DeckReader::namedRows(Sec s, std::initializer_list<std::size_t> allowed, const char* what) const {
  const std::vector<Row>& all = rows(s);
  std::set<std::string> seen;
  for (const Row& r : all) {
    expectFields(r, s, allowed);
    const std::string name = objectName(r, 0, what);
    if (!seen.insert(name).second) fail(r, 0, std::string(what) + " '" + name + "' is defined twice");
  }
  return all;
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
  if (upper(t).rfind("SYROPE:", 0) == 0)
    fail(r, i, std::string(column) + " '" + t + "': a Syrope rope is given in EA as 'SYROPE:file|alphaMBL|beta'");
  if (t.find('|') != std::string::npos)
    fail(r, i, std::string(column) + " '" + t + "': '|'-separated values are a viscoelastic line's, given in EA "
                                                "(then BA may be 'static|dynamic' too)");
  return tableFile(r, i, column, t);
}

Curve DeckReader::tableFile(const Row& r, std::size_t i, const char* column, const std::string& t) const {
  // A table file, as MoorDyn reads it: three header lines, then "x y" rows; its name relative
  // to the deck's folder.
  Curve c;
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
  readSyropeIC();
  readOptions();
  readOutputs();
  return {emit(), warnings_};
}


}  // namespace moorfarm::io::deck

namespace moorfarm::io {

using deck::DeckReader;
using deck::lower;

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
