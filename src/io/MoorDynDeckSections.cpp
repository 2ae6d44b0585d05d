// The MoorDyn deck importer's section readers: line and rod types, bodies, rods, points, lines,
// failures, options and outputs, each row checked into its definition (io/MoorDynDeckParts.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "io/InputLog.hpp"
#include "io/MoorDynDeckParts.hpp"
#include "io/YamlField.hpp"

namespace moorfarm::io::deck {

namespace {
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

}  // namespace

void DeckReader::readLineTypes() {
  for (const Row& r : namedRows(Sec::LineTypes, {10, 11, 13}, "line type")) {
    LineTypeDef t;
    t.name = objectName(r, 0, "line type");
    // A viscoelastic rope's EA is 'static|dynamic' (a constant dynamic stiffness) or
    // 'static|alphaMBL|beta' (EA_d = alphaMBL + beta x the mean tension), its BA
    // 'static|dynamic' (a single BA: the static branch's).
    const std::string& ea_text = r.fields[3].text;
    if (upper(ea_text).rfind("SYROPE:", 0) == 0) {
      readSyrope(r, t);
    } else if (ea_text.find('|') != std::string::npos) {
      const auto ea = barList(r, 3, "EA", {2, 3});
      t.EA.number = ea[0], t.ea_dynamic = ea[1], t.ea_slope = ea.size() == 3 ? ea[2] : "0";
      const double s = std::strtod(ea[0].c_str(), nullptr), d = std::strtod(ea[1].c_str(), nullptr);
      if (!(s > 0.0) || !(d > s))
        fail(r, 3, "EA '" + ea_text + "': a viscoelastic line needs its static stiffness > 0 and its dynamic one "
                                    "(alphaMBL) above it");
      const auto ba = barList(r, 4, "BA", {1, 2});
      t.BA.number = ba[0], t.ba_dynamic = ba.size() == 2 ? ba[1] : "0";
      if (std::strtod(ba[0].c_str(), nullptr) < 0.0 || std::strtod(t.ba_dynamic.c_str(), nullptr) < 0.0)
        fail(r, 4, "BA '" + r.fields[4].text + "': a viscoelastic line's damping is given in N s (>= 0), not as a "
                                               "damping ratio");
    } else {
      t.EA = curve(r, 3, "EA");
      t.BA = curve(r, 4, "BA/-zeta");
    }
    // The numbers, by column (each >= 0).
    for (auto [value, column, name] : {std::tuple{&t.d, 1, "Diam"}, {&t.w, 2, "Mass/m"},
                                       {&t.EI, 5, "EI (a bending-stiffness table is not supported: give one number)"},
                                       {&t.Cd, 6, "Cd"}, {&t.Ca, 7, "Ca"}, {&t.CdAx, 8, "CdAx"}, {&t.CaAx, 9, "CaAx"}})
      *value = number(r, column, name, true);
    // VIV: the lift coefficient Cl, then (13 columns) the synchronisation range dF and its centre cF.
    if (r.fields.size() > 10 && std::strtod(number(r, 10, "Cl", true).c_str(), nullptr) != 0.0) {
      t.viv_cl = number(r, 10, "Cl", true);
      if (r.fields.size() > 12) t.viv_df = number(r, 11, "dF", true), t.viv_cf = number(r, 12, "cF", true);
      if (!t.viv_cf.empty() && !(std::strtod(t.viv_cf.c_str(), nullptr) > 0.0))
        fail(r, 12, "cF " + t.viv_cf + ": the centre of VIV's synchronisation range (a Strouhal number) must be > 0");
    }
    line_types_.push_back(t);
  }
}

void DeckReader::readSyrope(const Row& r, LineTypeDef& t) {
  // EA 'SYROPE:file|alphaMBL|beta': the file names the original working curve (a table file,
  // relative to the deck's folder) and the working curve (WCType, k1, k2), as "value name" lines.
  std::vector<std::string> parts;
  std::stringstream ss(r.fields[3].text);
  for (std::string p; std::getline(ss, p, '|');) parts.push_back(p);
  if (parts.size() != 3)
    fail(r, 3, "EA '" + r.fields[3].text + "': a Syrope rope is 'SYROPE:file|alphaMBL|beta' (3 '|'-separated values)");
  for (int k = 1; k < 3; ++k) {
    char* end = nullptr;
    const double v = std::strtod(parts[k].c_str(), &end);
    if (parts[k].empty() || *end != '\0' || !(v >= 0.0) || (k == 1 && !(v > 0.0)))
      fail(r, 3, "EA '" + r.fields[3].text + "': " + (k == 1 ? "alphaMBL '" : "beta '") + parts[k] + "' is not a number " +
                     (k == 1 ? "> 0 (the dynamic stiffness at no mean tension, N)" : ">= 0 (its slope on the mean tension)"));
  }
  t.ea_dynamic = parts[1], t.ea_slope = parts[2];
  const std::string file = parts[0].substr(7);
  const std::string path = (std::filesystem::path(base_dir_) / file).string();
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    fail(r, 3, "EA '" + r.fields[3].text + "': the Syrope file '" + file + "' cannot be read (" + path + ": " + problem + ")");
  std::ifstream in(path);
  InputLog::record(path);
  std::map<std::string, std::pair<std::string, int>> given;  // name -> value, line
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    const Row fr = splitRow(text, n);
    if (fr.fields.size() >= 2) given[lower(fr.fields[1].text)] = {fr.fields[0].text, n};
  }
  auto setting = [&](const char* name, const char* meaning) {
    const auto it = given.find(name);
    if (it == given.end())
      fail(r, 3, "EA '" + r.fields[3].text + "': the Syrope file " + path + " gives no " + meaning + " (a line '<value> " +
                     name + "'; it needs OWC, WCType, k1 and k2)");
    return it->second;
  };
  const auto [owc, owc_line] = setting("owc", "original working curve (OWC, a table file)");
  t.EA = tableFile(r, 3, "EA (the Syrope file's OWC)", owc);
  const auto [type, type_line] = setting("wctype", "working curve formula (WCType)");
  const std::string shape = upper(type);
  auto numberAt = [&](const char* name) {
    const auto [value, line] = setting(name, name);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError(path + ":" + std::to_string(line) + ": " + name + " '" + value + "' is not a number (the Syrope file of " +
                       name_ + ":" + std::to_string(r.line) + ")");
    return std::pair{value, v};
  };
  const auto [k1_text, k1] = numberAt("k1");
  const auto [k2_text, k2] = numberAt("k2");
  auto refuse = [&](int line, const std::string& why) {
    throw InputError(path + ":" + std::to_string(line) + ": " + why + " (the Syrope file of " + name_ + ":" +
                     std::to_string(r.line) + ")");
  };
  if (shape == "LINEAR") {
    t.wc_shape = "linear";
    if (k1 < 0.0) refuse(given["k1"].second, "a LINEAR working curve needs k1 >= 0");
    // k1 >= 1 is the curve's slope [N], below 1 the fraction of the way to eps_max where it starts.
    t.wc_k1_key = k1 >= 1.0 ? "stiffness" : "unloaded_fraction";
  } else if (shape == "QUADRATIC" || shape == "EXP") {
    t.wc_shape = shape == "EXP" ? "exponential" : "quadratic";
    if (!(k1 >= 0.0 && k1 < 1.0)) refuse(given["k1"].second, "a " + shape + " working curve needs 0 <= k1 < 1");
    if (shape == "QUADRATIC" && !(std::abs(k2) <= 1.0)) refuse(given["k2"].second, "a QUADRATIC working curve needs -1 <= k2 <= 1");
    if (shape == "EXP" && k2 == 0.0) refuse(given["k2"].second, "an EXP working curve needs k2 != 0");
    t.wc_k1_key = "unloaded_fraction";
    t.wc_k2 = k2_text;
  } else {
    refuse(type_line, "WCType '" + type + "' is no working curve formula; allowed: LINEAR, QUADRATIC, EXP");
  }
  t.wc_k1 = k1_text;
  const auto ba = barList(r, 4, "BA", {1, 2});
  t.BA.number = ba[0], t.ba_dynamic = ba.size() == 2 ? ba[1] : "0";
  if (std::strtod(ba[0].c_str(), nullptr) < 0.0 || std::strtod(t.ba_dynamic.c_str(), nullptr) < 0.0)
    fail(r, 4, "BA '" + r.fields[4].text + "': a Syrope rope's damping is given in N s (>= 0), not as a damping ratio");
}

void DeckReader::readSyropeIC() {
  const bool any = std::any_of(line_types_.begin(), line_types_.end(), [](const LineTypeDef& t) { return !t.wc_shape.empty(); });
  for (const Row& r : rows(Sec::SyropeIC)) {
    if (!any)
      fail(r, 0, "the SYROPE IC section gives Syrope lines' histories, and no line type is a Syrope rope (EA "
                 "'SYROPE:file|alphaMBL|beta')");
    if (r.fields.size() < 3) fail(r, r.fields.size(), "a SYROPE IC row is 'Line(s) Tmax0 Tmean0'");
    const std::string tmax0 = number(r, 1, "Tmax0", true), tmean0 = number(r, 2, "Tmean0", true);
    std::stringstream ss(r.fields[0].text);
    for (std::string id; std::getline(ss, id, ',');) {
      const Word lw = decompose(id);
      if (!lw.letters.empty() || lw.number < 1 || !lw.rest.empty() || lw.number > static_cast<long>(lines_.size()))
        fail(r, 0, "Line(s) '" + r.fields[0].text + "': '" + id + "' is not a line number (lines are " + idRange(lines_.size()) + ")");
      LineDef& l = lines_[lw.number - 1];
      const auto type = std::find_if(line_types_.begin(), line_types_.end(), [&](const LineTypeDef& t) { return t.name == l.type; });
      if (type == line_types_.end() || type->wc_shape.empty()) {
        warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": line " + id + " is not a Syrope rope; its SYROPE IC row is ignored");
        continue;
      }
      l.tmax0 = tmax0, l.tmean0 = tmean0;
    }
  }
}

void DeckReader::readRodTypes() {
  for (const Row& r : namedRows(Sec::RodTypes, {7}, "rod type")) {
    RodTypeDef t;
    t.name = objectName(r, 0, "rod type");
    for (auto [value, column, name] : {std::tuple{&t.d, 1, "Diam"}, {&t.w, 2, "Mass/m"}, {&t.Cd, 3, "Cd"},
                                       {&t.Ca, 4, "Ca"}, {&t.CdEnd, 5, "CdEnd"}, {&t.CaEnd, 6, "CaEnd"}})
      *value = number(r, column, name, true);  // by column, each >= 0
    rod_types_.push_back(t);
  }
}

void DeckReader::readBodies() {
  for (const Row& r : numberedRows(Sec::Bodies, {14}, "body")) {
    BodyDef b;
    const std::string& kind = r.fields[1].text;
    if (isOneOf(kind, {"FREE"})) b.kind = BodyDef::kFree;
    else if (isOneOf(kind, {"FIXED", "FIX", "ANCHOR"})) b.kind = BodyDef::kFixed;
    else if (isOneOf(kind, {"COUPLED", "VESSEL", "VES", "CPLD"})) b.kind = BodyDef::kCoupled;
    else if (isOneOf(kind, {"COUPLEDPINNED", "VESSELPINNED", "VESPIN", "CPLDPIN"})) b.kind = BodyDef::kCoupledPinned;
    else
      fail(r, 1, "body Attachment '" + kind + "' is not one moorfarm knows; allowed: Free, Fixed (Anchor), Coupled "
                                              "(Vessel), CoupledPinned (VesselPinned)");
    static const char* cols[] = {"X0", "Y0", "Z0", "r0", "p0", "y0"};
    for (int k = 0; k < 3; ++k) b.pos[k] = number(r, 2 + k, cols[k]);
    for (int k = 0; k < 3; ++k) b.rot[k] = number(r, 5 + k, cols[3 + k]);
    if (b.kind == BodyDef::kFixed || b.kind == BodyDef::kCoupled)
      for (int k = 0; k < 2; ++k)
        if (std::strtod(b.rot[k].c_str(), nullptr) != 0.0)
          fail(r, 5 + k, std::string(cols[3 + k]) + " " + b.rot[k] + ": moorfarm holds or moves a body from a pose "
                                                                     "with yaw only; roll and pitch must be 0 here");
    // MoorDyn turns a body by roll about x, then pitch about the turned y, then yaw about the
    // twice-turned z (R = Rx Ry Rz); moorfarm's orientation is R = Rz(yaw) Ry(pitch) Rx(roll).
    // The same for one angle alone; for more, the deck's attitude in moorfarm's angles.
    int turned = 0;
    for (int k = 0; k < 3; ++k) turned += std::strtod(b.rot[k].c_str(), nullptr) != 0.0;
    if (turned > 1) {
      double a[3];
      for (int k = 0; k < 3; ++k) a[k] = std::strtod(b.rot[k].c_str(), nullptr) * kPi / 180.0;
      const Mat3 R = (Eigen::AngleAxisd(a[0], Vec3::UnitX()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
                      Eigen::AngleAxisd(a[2], Vec3::UnitZ())).toRotationMatrix();
      const Vec3 rpy = rollPitchYawOf(R) * (180.0 / kPi);
      const std::string given = b.rot[0] + " " + b.rot[1] + " " + b.rot[2];
      for (int k = 0; k < 3; ++k) b.rot[k] = shortest(rpy[k]);
      warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": body B" + std::to_string(bodies_.size() + 1) + " r0 p0 y0 " + given +
                          " deg (MoorDyn's order: roll about x, then pitch about the turned y, then yaw about the "
                          "turned z) imported as orientation [" + b.rot[0] + ", " + b.rot[1] + ", " + b.rot[2] +
                          "], the same attitude in moorfarm's order (yaw, pitch, roll about the fixed z, y, x)");
    }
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
    if ((b.kind == BodyDef::kFree || b.kind == BodyDef::kCoupledPinned) && std::strtod(b.mass.c_str(), nullptr) < 0.0)
      fail(r, 8, "Mass " + b.mass + ": a body's mass must be >= 0 (0: its rods and points carry it)");
    bodies_.push_back(b);
  }
}

void DeckReader::readRods() {
  for (const Row& r : numberedRows(Sec::Rods, {11}, "rod")) {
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
    d.segments = count(r, 9, "NumSegs", 0);  // 0: a zero-length rod, a joint (rods.NAME.segments)
    rods_.push_back(d);
  }
}

void DeckReader::readPoints() {
  for (const Row& r : numberedRows(Sec::Points, {9, 12}, "point")) {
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
  for (const Row& r : numberedRows(Sec::Lines, {7}, "line")) {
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
  for (const Row& r : numberedRows(Sec::Failure, {5}, "failure")) {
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

namespace {

/// The moorfarm scheme a MoorDyn tScheme is imported as, and what the user should know when it
/// is not the same algorithm (empty: the same); no scheme: not one moorfarm imports. moorfarm's
/// schemes are explicit, each with its stability region in the stable-step guard; MoorDyn's
/// implicit ones (N fixed-point iterations a step) become the explicit scheme of their order.
std::pair<std::string, std::string> importedScheme(const std::string& value) {
  const std::string v = upper(value);
  auto iterated = [&](const std::string& prefix) {  // PREFIX followed by a whole number of iterations
    return v.size() > prefix.size() && v.compare(0, prefix.size(), prefix) == 0 &&
           v.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
  };
  const std::string implicit =
      " iterations of an implicit rule a step, N evaluations) becomes the explicit scheme of its order at the "
      "same dtM: the two agree to that order's error where the explicit scheme is stable, and the guard refuses "
      "a dtM where it is not";
  if (v == "EULER" || v == "RK2" || v == "RK4" || v == "AB2" || v == "AB3") return {lower(v), ""};
  if (v == "HEUN")
    return {"heun",
            "the classic two-evaluation Heun (explicit trapezoidal rule). MoorDyn's Heun predicts with the "
            "derivative of the step before and corrects once: one evaluation a step, so moorfarm's costs twice the "
            "evaluations at the same dtM and differs from it by the schemes' error; ab2 is the one-evaluation "
            "second-order scheme here"};
  const std::string local =
      "MoorDyn's local-timestep scheme evaluates each line only every ceil(its own CFL step / dt) steps and holds "
      "its derivative in between, so the deck's dtM or CFL is the step of its stiffest line alone; moorfarm "
      "evaluates every line at every step, at the stable step its guard gives the scene (solver.cfl), the deck's "
      "step left out";
  if (v == "LEULER") return {"euler", local};
  if (v == "AB4") return {"ab3", "moorfarm's Adams-Bashforth goes to third order; ab3 at the same dtM (its stability "
                                  "region is larger than AB4's)"};
  if (v == "LAB4") return {"ab3", "moorfarm's Adams-Bashforth goes to third order; " + local};
  if (v == "LAB2" || v == "LAB3") return {lower(v.substr(1)), local};
  if (iterated("MIDPOINT")) return {"rk2", "MoorDyn's implicit midpoint (" + v.substr(8) + implicit};
  if (iterated("ACA")) return {"rk2", "MoorDyn's average-acceleration Newmark (" + v.substr(3) + implicit};
  if (iterated("WILSON")) return {"rk2", "MoorDyn's Wilson-theta (" + v.substr(6) + implicit};
  if (iterated("BEULER"))
    return {"euler", "MoorDyn's backward Euler (" + v.substr(6) + implicit +
                         "; backward Euler's numerical damping of fast modes is not in it"};
  return {"", ""};
}

}  // namespace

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
      const auto [scheme, note] = importedScheme(value);
      if (scheme.empty())
        fail(r, 0, "tScheme '" + value + "' is not one moorfarm has or imports; allowed: Euler, LEuler, Heun, RK2, "
                   "RK4, AB2, AB3, AB4, LAB2, LAB3, LAB4, BEulerN, MidpointN, ACAN, WilsonN (N iterations)");
      scheme_ = scheme;
      local_steps_ = upper(value) == "LEULER" || upper(value).rfind("LAB", 0) == 0;
      if (!note.empty())
        warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": tScheme " + value + " imported as moorfarm's " +
                            scheme + ": " + note + " (solver.scheme; farm/README.md, \"MoorDyn decks\")");
    } else if (key == "g" || key == "gravity") g_ = num();
    else if (key == "rho" || key == "wtrdnsty" || key == "rhow") rho_ = num();
    else if (key == "wtrdpth") depth_ = num();
    else if (key == "kbot" || key == "kb") kbot_ = num();
    else if (key == "cbot" || key == "cb") cbot_ = num();
    else if (key == "frictioncoefficient") friction_ = num();
    else if (key == "fricdamp" || key == "cv") {
      fric_damp_ = num();  // MoorDyn's ramp of friction: environment.seabed.friction_damping
      if (!(std::strtod(fric_damp_.c_str(), nullptr) > 0.0)) fail(r, 0, r.fields[1].text + " must be > 0 N s/m");
    }
    else if (key == "statdynfricscale" || key == "mc") {
      if (std::strtod(num().c_str(), nullptr) != 1.0)
        fail(r, 0, r.fields[1].text + " " + value + ": a static friction above the dynamic one is not supported by "
                                                    "moorfarm; it must be 1");
    } else if (key == "dtout") dt_out_ = num();
    else if (key == "wavekin") {  // read with the files it names, after OPTIONS (readWaterKinematics)
      if (value != "0") wave_kin_row_ = r;
    } else if (key == "currents") {
      if (value != "0") currents_row_ = r;
    } else if (key == "seafloorfile") {
      seafloor_row_ = r;  // read once OPTIONS is (readSeafloor)
    } else if (key == "waterkin") {
      fail(r, 0, r.fields[1].text + " '" + value + "': MoorDyn water-kinematics files are not supported by moorfarm");
    } else if (key == "tmaxic" || key == "ictmax") {
      // MoorDyn relaxes to equilibrium for up to TmaxIC seconds; 0 starts the dynamics from
      // the given positions (its catenary first guess), as statics.enabled: false does.
      if (std::strtod(num().c_str(), nullptr) <= 0.0) no_statics_ = true;
      else skipped("it tunes MoorDyn's initial-condition solver; moorfarm's static solve converges to statics.tolerance "
                   "or, after statics.max_iterations, the dynamics start where it stopped, as MoorDyn's after TmaxIC");
    } else if (key == "dtic" || key == "icdt" || key == "cdscaleic" ||
               key == "icdfac" || key == "threshic" || key == "icthresh" || key == "icgendynamic" ||
               key == "gendynamicic") {
      num();
      skipped("it tunes MoorDyn's initial-condition solver; moorfarm's static solve converges to statics.tolerance");
    } else if (key == "fileic" || key == "icfile") {
      skipped("a saved MoorDyn state only changes where the initial solve starts, not the equilibrium it reaches");
    } else if (key == "dtwave") {
      dt_wave_ = std::strtod(num().c_str(), nullptr);
      if (!(dt_wave_ > 0.0)) fail(r, 0, "dtWave must be > 0 s");
    } else if (key == "unifycurrentgrid") {
      skipped("MoorDyn interpolates a grid current onto its wave grid with it; moorfarm keeps the current on its own "
              "grid (environment.current_field)");
    } else if (key == "writelog" || key == "writeunits" || key == "disableoutput" || key == "disableouttime" ||
               key == "outswitch" || key == "echo") {
      skipped("it only changes MoorDyn's console and text output");
    } else {
      fail(r, 1, "option '" + r.fields[1].text +
                     "' is not one moorfarm reads; known: dtM, CFL, tScheme, g, rho (WtrDnsty), WtrDpth, kBot, cBot, "
                     "FrictionCoefficient, FricDamp, StatDynFricScale, dtOut, WaveKin (0-3, 7), dtWave, Currents (0-5), "
                     "UnifyCurrentGrid, "
                     "and the "
                     "initial-condition and log options MoorDyn-only (dtIC, TmaxIC, CdScaleIC, threshIC, "
                     "ICgenDynamic, fileIC, writeLog, WriteUnits, disableOutput, disableOutTime)");
    }
  }
  if (!depth_.empty()) depth_value_ = std::max(depth_value_, std::strtod(depth_.c_str(), nullptr));
  if (depth_value_ <= 0.0)
    fail(heading_line_.count(Sec::Options) ? heading_line_.at(Sec::Options) : last_line_ + 1, 1,
         "no water depth: give WtrDpth in OPTIONS (or put an anchor below the surface)");
  if (cfl_text) cfl_ = std::strtod(cfl_text->c_str(), nullptr);
  if (seafloor_row_) readSeafloor(*seafloor_row_);
  readWaterKinematics();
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

}  // namespace moorfarm::io::deck
