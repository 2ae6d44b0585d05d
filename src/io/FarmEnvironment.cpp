// The farm file's environment (water, seabed, current, waves, wind), line and rod types, time
// tables and prescribed motions (io/FarmParts.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "core/Error.hpp"
#include "io/FarmParts.hpp"
#include "io/InputLog.hpp"
#include "io/Keys.hpp"
#include "model/Syrope.hpp"
#include "solve/Integrator.hpp"

namespace moorfarm::io::farm {

using model::PointKind;
using system::FarmSpec;
using system::LineSpec;

/// User-given names become parts of dotted names (T12.L3), so they may not contain dots.
std::string objectName(const Field& key_owner, const std::string& name) {
  if (name.empty()) key_owner.fail("an empty name is not allowed");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      key_owner.fail("name '" + name + "' may contain only letters, digits, '_' and '-'");
  return name;
}


env::WaveSpec readWaves(const Field& f, const std::string& base_dir) {
  // Keys (those of the sea's type), ranges and defaults: the key table (io/Keys.cpp).
  const keys::Section& k = keys::section("environment.waves");
  env::WaveSpec w;
  using Kind = env::WaveSpec::Kind;
  const std::string type = f.choice("type", "", k["type"].choices);
  if (type == "still") {
    f.expectMap({"type"});
    return w;
  }
  if (type == "regular") {
    f.expectMap(k.names({"regular"}));
    w.kind = Kind::Regular;
    w.height = f.requiredNumber("height", k["height"].range);
    w.period = f.requiredNumber("period", k["period"].range);
    w.phase = deg2rad(f.number("phase", 0.0, k["phase"].range));
  } else if (type == "listed") {
    f.expectMap(k.names({"listed"}));
    w.kind = Kind::Listed;
    for (const auto& row : readTimeTable(f, 4, base_dir, "wave component table",
                                         "omega [rad/s], amplitude [m], phase [deg], heading [deg]", 1)) {
      if (!(row[0] > 0.0)) f.fail("a wave component's omega must be > 0 rad/s; found " + std::to_string(row[0]));
      if (!(row[1] >= 0.0)) f.fail("a wave component's amplitude must be >= 0 m; found " + std::to_string(row[1]));
      w.listed.push_back({row[0], row[1], deg2rad(row[2]), deg2rad(row[3])});
    }
    if (w.listed.size() > static_cast<std::size_t>(kMaxWaveComponents))
      f.fail(std::to_string(w.listed.size()) + " wave components; at most " + std::to_string(kMaxWaveComponents));
  } else if (type == "elevation") {
    f.expectMap(k.names({"elevation"}));
    w.kind = Kind::Listed;  // the record's Fourier series: listed components
    std::vector<double> t, eta;
    for (const auto& row : readTimeTable(f, 2, base_dir, "elevation record", "t [s], eta [m]")) {
      t.push_back(row[0]);
      eta.push_back(row[1]);
    }
    double shortest = t[1] - t[0];
    for (std::size_t i = 2; i < t.size(); ++i) shortest = std::min(shortest, t[i] - t[i - 1]);
    const double step = f.number("step", shortest, k["step"].range);
    // The samples t0 + n step that fit in the record (a rounding's worth of tolerance, so a
    // record of 15 s sampled every 0.15 s has 100, not 99).
    const double fit = (t.back() - t.front()) / step;
    const auto count = static_cast<long long>(std::floor(fit * (1.0 + 1e-12)));
    if (count < 2) f["step"].fail("the record holds fewer than two samples " + std::to_string(step) + " s apart");
    if (count > 10000000) f["step"].fail(std::to_string(count) + " samples; at most 10000000");
    const double max_omega = f.number("max_omega", std::numeric_limits<double>::infinity(), k["max_omega"].range);
    w.listed = env::recordComponents(t, eta, t.front(), step, static_cast<int>(count), max_omega, 0.0);
    if (w.listed.empty()) f.fail("the elevation record has no wave component (it is constant, or max_omega is below its lowest frequency)");
    if (w.listed.size() > static_cast<std::size_t>(kMaxWaveComponents))
      f.fail(std::to_string(w.listed.size()) + " wave components; at most " + std::to_string(kMaxWaveComponents) +
             ": give a max_omega");
    // Unless given, the ramp lasts two periods of the record's largest component (a listed
    // sea's default, two of its longest, would here be two record lengths).
    const auto peak = std::max_element(w.listed.begin(), w.listed.end(),
                                       [](const auto& a, const auto& b) { return a.amplitude < b.amplitude; });
    w.ramp = 2.0 * 2.0 * kPi / peak->omega;
  } else {
    f.expectMap(k.names({"irregular", "jonswap"}));  // gamma for pierson-moskowitz: refused below, by name
    w.kind = type == "jonswap" ? Kind::Jonswap : Kind::PiersonMoskowitz;
    w.hs = f.requiredNumber("hs", k["hs"].range);
    w.tp = f.requiredNumber("tp", k["tp"].range);
    if (type == "jonswap") w.gamma = f.number("gamma", w.gamma, k["gamma"].range);
    else if (f.has("gamma")) f["gamma"].fail("gamma applies to type jonswap only");
    w.components = keys::readInteger(f, k["components"], w.components);
    w.seed = static_cast<std::uint64_t>(keys::readInteger(f, k["seed"], 1));
    w.spreading = f.number("spreading", 0.0, k["spreading"].range);
    w.directions = keys::readInteger(f, k["directions"], w.spreading > 0.0 ? 9 : 1);
    if (static_cast<long long>(w.components) * w.directions > kMaxWaveComponents)
      f.fail("components x directions = " + std::to_string(static_cast<long long>(w.components) * w.directions) +
             " wave components; at most " + std::to_string(kMaxWaveComponents) + " in all");
    w.w_min_factor = f.number("w_min", w.w_min_factor, k["w_min"].range);
    w.w_max_factor = f.number("w_max", w.w_max_factor, k["w_max"].range);
    if (!(w.w_max_factor > w.w_min_factor)) f["w_max"].fail("w_max must exceed w_min");
  }
  w.heading = deg2rad(f.number("heading", 0.0, k["heading"].range));
  w.cutoff = f.number("cutoff", w.cutoff, k["cutoff"].range);
  const std::string st = f.choice("stretching", "none", k["stretching"].choices);
  w.stretching = st == "wheeler" ? env::WaveSpec::Stretching::Wheeler : env::WaveSpec::Stretching::None;
  const std::string kin = f.choice("kinematics", "cached", k["kinematics"].choices);
  w.kinematics = kin == "exact" ? env::WaveSpec::Kinematics::Exact : env::WaveSpec::Kinematics::Cached;
  w.cache_step = f.number("cache_step", 0.0, k["cache_step"].range);
  w.cache_distance = f.number("cache_distance", 0.0, k["cache_distance"].range);
  w.ramp = f.number("ramp", w.ramp, k["ramp"].range);  // absent: the field's, two peak periods (env/Waves.hpp)
  return w;
}

env::WindSpec readWind(const Field& f) {
  const keys::Section& k = keys::section("environment.wind");
  f.expectMap(k.names());
  env::WindSpec w;
  w.speed = f.requiredNumber("speed", k["speed"].range);
  w.heading = deg2rad(f.number("heading", 0.0, k["heading"].range));
  w.turbulence = f.number("turbulence", 0.0, k["turbulence"].range);
  w.length_scale = f.number("length_scale", 0.0, k["length_scale"].range);
  w.cutoff = f.number("cutoff", w.cutoff, k["cutoff"].range);
  w.period = f.number("period", 0.0, k["period"].range);
  if (w.period > 0.0 && w.period * w.cutoff < 1.0)
    f["period"].fail("period x cutoff must be >= 1 (the series needs at least one harmonic); give a longer period");
  w.ramp = f.number("ramp", w.ramp, k["ramp"].range);
  w.seed = static_cast<std::uint64_t>(keys::readInteger(f, k["seed"], 1));
  return w;
}

namespace {

/// The rectilinear grid that table rows span: along each coordinate (its column in the rows,
/// or -1 where the table leaves it out: one value, 0) the distinct values the rows give, and
/// each row's grid point (the first coordinate slowest). Every grid point must be given once;
/// `where` names the table in the errors, `names` the coordinates.
struct RowGrid {
  std::vector<std::vector<double>> axes;
  std::vector<std::size_t> point;  // per row
};
RowGrid rowGrid(const std::vector<std::vector<double>>& rows, const std::vector<int>& columns,
                const std::vector<std::string>& names, const Field& where) {
  RowGrid g;
  std::string coords, sizes;
  std::size_t points = 1;
  for (std::size_t a = 0; a < columns.size(); ++a) {
    std::set<double> values;
    if (columns[a] < 0) values.insert(0.0);
    for (const auto& r : rows)
      if (columns[a] >= 0) values.insert(r[columns[a]]);
    g.axes.emplace_back(values.begin(), values.end());
    points *= values.size();
    coords += (a ? ", " : "") + names[a];
    sizes += (a ? " x " : "") + std::to_string(values.size());
  }
  if (rows.size() != points)
    where.fail(std::to_string(rows.size()) + " rows for a grid of " + sizes + " = " + std::to_string(points) +
               " points (" + coords + "): every combination of the coordinates given must have one row");
  std::vector<char> given(points, 0);
  for (std::size_t n = 0; n < rows.size(); ++n) {
    std::size_t j = 0;
    for (std::size_t a = 0; a < columns.size(); ++a) {
      const auto& axis = g.axes[a];
      const auto i = columns[a] < 0 ? 0 : std::lower_bound(axis.begin(), axis.end(), rows[n][columns[a]]) - axis.begin();
      j = j * axis.size() + static_cast<std::size_t>(i);
    }
    if (given[j])
      where.fail("row " + std::to_string(n + 1) + " gives a grid point (" + coords + ") another row gave already");
    given[j] = 1;
    g.point.push_back(j);
  }
  return g;
}

/// environment.current_field: rows of grid coordinates and the velocity there, in the order
/// `columns` names them; each coordinate's distinct values are the grid's axis along it (one
/// value, 0, where a coordinate is not a column: uniform along it), and every grid point must be
/// given once.
env::CurrentField readCurrentField(const Field& f, const std::string& base_dir) {
  const keys::Section& k = keys::section("environment.current_field");
  f.expectMap(k.names());
  const std::vector<std::string> allowed = {"x", "y", "z", "t", "ux", "uy", "uz"};
  std::vector<std::string> columns = allowed;
  if (f.has("columns")) {
    columns.clear();
    for (const Field& c : f["columns"].items()) {
      const std::string name = c.text();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        c.fail("'" + name + "' is not a column of a current field; allowed: x, y, z, t, ux, uy, uz");
      if (std::find(columns.begin(), columns.end(), name) != columns.end()) c.fail("column '" + name + "' given twice");
      columns.push_back(name);
    }
    if (std::none_of(columns.begin(), columns.end(), [](const std::string& c) { return c[0] == 'u'; }))
      f["columns"].fail("no velocity column: give at least one of ux, uy, uz");
  }
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ", ") + c;
  const auto rows = readTimeTable(f, static_cast<int>(columns.size()), base_dir, "current field table", header, 1, false);
  auto column = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  };
  const RowGrid g = rowGrid(rows, {column("x"), column("y"), column("z"), column("t")}, {"x", "y", "z", "t"},
                            f.has("rows") ? f["rows"] : f["file"]);
  std::vector<Vec3> u(g.point.size(), Vec3::Zero());
  for (std::size_t n = 0; n < rows.size(); ++n)
    for (int d = 0; d < 3; ++d) {
      const int c = column(allowed[4 + d]);
      if (c >= 0) u[g.point[n]][d] = rows[n][c];
    }
  return env::CurrentField({g.axes[0], g.axes[1], g.axes[2], g.axes[3]}, u);
}

/// environment.seabed.bathymetry: rows [x, y, z], the seabed's height at every point of the grid
/// the rows' x and y values span (any order).
env::Bathymetry readBathymetry(const Field& f, const std::string& base_dir) {
  f.expectMap(keys::section("environment.seabed.bathymetry").names());
  const auto rows = readTimeTable(f, 3, base_dir, "bathymetry table", "x, y, z", 1, false);
  const RowGrid g = rowGrid(rows, {0, 1}, {"x", "y"}, f.has("rows") ? f["rows"] : f["file"]);
  std::vector<double> z(rows.size());
  for (std::size_t n = 0; n < rows.size(); ++n) z[g.point[n]] = rows[n][2];
  return env::Bathymetry(g.axes[0], g.axes[1], z);
}

}  // namespace

env::Environment readEnvironment(const Field& f, const std::string& base_dir) {
  // Keys, ranges and defaults: the key table (io/Keys.cpp).
  const keys::Section& k = keys::section("environment");
  f.expectMap(k.names());
  env::Environment e;
  e.depth = f.requiredNumber("depth", k["depth"].range);
  e.water_density = f.number("water_density", e.water_density, k["water_density"].range);
  e.gravity = f.number("gravity", e.gravity, k["gravity"].range);
  if (f.has("seabed")) {
    const Field s = f["seabed"];
    const keys::Section& b = keys::section("environment.seabed");
    s.expectMap(b.names());
    keys::readBound(s, b, e.seabed);
    if (s.has("bathymetry")) e.bathymetry = readBathymetry(s["bathymetry"], base_dir);
    e.seabed.vertical_contact = s.choice("contact", "normal", b["contact"].choices) == "vertical";
    if (s.has("contact") && !s.has("bathymetry"))
      s["contact"].fail("contact chooses how a bathymetry's slope acts; a level seabed's contact is vertical either way");
  }
  if (f.has("current")) {
    std::vector<double> z;
    std::vector<Vec3> u;
    const keys::Section& c = keys::section("environment.current[]");
    Range z_range = c["z"].range;
    z_range.lo = -e.depth;  // the table's "[-depth, 0]"
    for (const Field& row : f["current"].items()) {
      row.expectMap(c.names());
      const double zi = row.requiredNumber("z", z_range);
      if (!z.empty() && !(zi < z.back()))
        row["z"].fail("current entries must go strictly downwards (decreasing z); " +
                      std::to_string(zi) + " follows " + std::to_string(z.back()));
      z.push_back(zi);
      u.push_back(keys::readVector3(row, c["velocity"]));
    }
    if (z.empty()) f["current"].fail("an empty current profile; give at least one {z, velocity}");
    e.current = env::CurrentProfile(z, u);
  }
  if (f.has("current_scale")) {
    const Field cs = f["current_scale"];
    if (!f.has("current")) cs.fail("current_scale scales environment.current, which is not given");
    cs.expectMap({"rows", "file"});
    for (const auto& row : readTimeTable(cs, 2, base_dir, "current scale table", "t, factor")) {
      e.current_times.push_back(row[0]);
      e.current_factors.push_back(row[1]);
    }
  }
  if (f.has("current_field")) {
    e.current_field = readCurrentField(f["current_field"], base_dir);
    if (f.has("current")) f["current_field"].fail("give environment.current or environment.current_field, not both");
  }
  if (f.has("waves")) e.waves = env::WaveField(readWaves(f["waves"], base_dir), e.depth, e.gravity);
  if (f.has("wind")) e.wind = readWind(f["wind"]);
  return e;
}

core::Curve readCurve(const Field& f) {
  const auto rows = f.table(2, 2);
  std::vector<double> x, y;
  for (const auto& r : rows) {
    x.push_back(r[0]);
    y.push_back(r[1]);
  }
  return core::Curve(x, y);
}

/// line_types.NAME.working_curve: a Syrope rope's working curves, checked against its table
/// (the original curve) and its dynamic stiffness; `t` has its other keys read.
void readWorkingCurve(const Field& f, model::LineType& t) {
  const Field w = f["working_curve"];
  const keys::Section& k = keys::section("line_types.NAME.working_curve");
  w.expectMap(k.names());
  keys::readBound(w, k, t.working_curve);
  model::WorkingCurve& wc = t.working_curve;
  const std::string shape = w["shape"].text();
  if (shape == "linear") wc.shape = model::WorkingCurve::Shape::kLinear;
  else if (shape == "quadratic") wc.shape = model::WorkingCurve::Shape::kQuadratic;
  else if (shape == "exponential") wc.shape = model::WorkingCurve::Shape::kExponential;
  else w["shape"].fail("'" + shape + "' is no working curve shape; allowed: linear, quadratic, exponential");
  if (w.has("stiffness") && shape != "linear") w["stiffness"].fail("only a linear working curve is given by its stiffness");
  if (w.has("stiffness") && w.has("unloaded_fraction"))
    w["stiffness"].fail("give a linear working curve's `stiffness` or its `unloaded_fraction`, not both");
  if (shape == "quadratic" && !(std::abs(wc.curvature) <= 1.0))
    w["curvature"].fail("a quadratic working curve falls somewhere unless its curvature is in [-1, 1]");
  if (shape == "exponential" && wc.curvature == 0.0)
    w[w.has("curvature") ? "curvature" : "shape"].fail("an exponential working curve needs a curvature k2 != 0 (k2 = 0 "
                                                       "is the linear curve)");
  if (t.EA_table.empty())
    f["EA"].fail("a Syrope rope's EA is its original working curve: a table [[strain, tension], ...]");
  const auto& x = t.EA_table.x();
  const auto& y = t.EA_table.y();
  if (y.front() < 0.0) f["EA"].fail("a Syrope rope's original working curve carries no compression: its first row's tension is " + keys::num(y.front()));
  for (std::size_t i = 1; i < y.size(); ++i)
    if (!(y[i] > y[i - 1]))
      f["EA"].fail("a Syrope rope's original working curve rises throughout: row " + std::to_string(i + 1) + " (strain " +
                   keys::num(x[i]) + ") does not");
  if (!(t.EA_dynamic > 0.0))
    f["working_curve"].fail("a Syrope rope is viscoelastic: give its dynamic stiffness `EA_dynamic` (alpha, with "
                            "`EA_dynamic_slope` beta: EA_d = alpha + beta T_mean)");
}

model::LineType readLineType(const Field& f, const std::string& name) {
  // Keys, ranges and defaults: the key table (io/Keys.cpp).
  const keys::Section& k = keys::section("line_types.NAME");
  f.expectMap(k.names());
  model::LineType t;
  t.name = name;
  keys::readBound(f, k, t);  // the plain numbers; EA and BA may be tables
  const Field ea = f["EA"];
  if (ea.isSequence()) {
    t.EA_table = readCurve(ea);
    if (t.EA_table.x().front() < 0.0 || t.EA_table.maxSlope() <= 0.0)
      ea.fail("a strain->tension table needs strains >= 0 and tension rising somewhere");
  } else {
    t.EA = ea.number(k["EA"].range);
  }
  if (f.has("BA")) {
    const Field ba = f["BA"];
    if (ba.isSequence())
      t.BA_table = readCurve(ba);
    else
      t.BA = ba.number(k["BA"].range);
  }
  if (f.has("working_curve")) readWorkingCurve(f, t);
  if (f.has("viv")) {
    const Field v = f["viv"];
    const keys::Section& kv = keys::section("line_types.NAME.viv");
    v.expectMap(kv.names());
    keys::readBound(v, kv, t.viv);
  }
  if (t.viscoelastic()) {
    if (!t.EA_table.empty() && !t.syrope())
      f["EA"].fail("a viscoelastic line (EA_dynamic given) needs EA as a number, its static stiffness (a table: "
                   "the original working curve of a Syrope rope, with `working_curve`)");
    if (!(t.EA_dynamic > t.EA))
      f["EA_dynamic"].fail("the dynamic stiffness must be above the static one, EA = " + keys::num(t.EA) + " N");
    if (!t.BA_table.empty() || t.BA < 0.0)
      f["BA"].fail("a viscoelastic line needs BA as a number >= 0 [N s] (the static branch's damping), not a table "
                   "or a damping ratio");
    if (!(t.BA + t.BA_dynamic > 0.0))
      f["BA_dynamic"].fail("a viscoelastic line needs damping in a branch: BA + BA_dynamic > 0");
  } else if (f.has("EA_dynamic_slope") || f.has("BA_dynamic")) {
    f[f.has("BA_dynamic") ? "BA_dynamic" : "EA_dynamic_slope"].fail("only a viscoelastic line (EA_dynamic > 0) has it");
  }
  return t;
}

model::RodType readRodType(const Field& f, const std::string& name) {
  const keys::Section& k = keys::section("rod_types.NAME");
  f.expectMap(k.names());
  model::RodType t;
  t.name = name;
  // mass_per_length 0: a member of a body or platform whose structure the body carries (a free
  // rod needs mass).
  keys::readBound(f, k, t);
  return t;
}

/// A time table given inline (`rows: [[t, v1, ...], ...]`) or as a text file (`file: PATH`,
/// whitespace or comma separated, '#' comments): `columns` numbers a row, times strictly
/// increasing (unless `increasing` is false), at least `min_rows` rows. `what` names the table
/// in messages.
std::vector<std::vector<double>> readTimeTable(const Field& f, int columns, const std::string& base_dir,
                                               const std::string& what, const std::string& header,
                                               std::size_t min_rows, bool increasing) {
  std::vector<std::vector<double>> rows;
  if (f.has("rows") == f.has("file")) f.fail("a " + what + " needs exactly one of 'rows' or 'file'");
  if (f.has("rows")) return f["rows"].table(columns, min_rows, increasing);
  const Field ff = f["file"];
  const std::string path = (std::filesystem::path(base_dir) / ff.text()).string();
  if (const std::string problem = inputFileProblem(path); !problem.empty()) ff.fail(what + " '" + path + "': " + problem);
  std::ifstream in(path);
  if (!in) ff.fail("cannot open " + what + " '" + path + "'");
  InputLog::record(path);
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream ls(line);
    std::vector<double> row;
    for (double v; ls >> v;) row.push_back(v);
    if (!ls.eof()) ff.fail(path + ":" + std::to_string(lineno) + ": not a number in the " + what);
    if (row.empty()) continue;
    if (static_cast<int>(row.size()) != columns)
      ff.fail(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(columns) + " columns (" +
              header + "), found " + std::to_string(row.size()));
    if (increasing && !rows.empty() && !(row[0] > rows.back()[0]))
      ff.fail(path + ":" + std::to_string(lineno) + ": the first column (" + header.substr(0, header.find(',')) +
              ") must increase strictly from row to row");
    rows.push_back(row);
  }
  if (rows.size() < min_rows)
    ff.fail("a " + what + " needs at least " + std::to_string(min_rows) + " row" + (min_rows == 1 ? "" : "s"));
  return rows;
}

model::Motion readMotion(const Field& f, const std::string& base_dir) {
  // Kinds, their keys, ranges and units: the key table's "templates.NAME.motion" (io/Keys.cpp);
  // `free` is the template's or the body's to handle (it floats on its own dynamics).
  const keys::Section& k = keys::section("templates.NAME.motion");
  std::vector<std::string> kinds = k["type"].choices;
  kinds.erase(std::find(kinds.begin(), kinds.end(), "free"));
  model::Motion m;
  const std::string type = f.choice("type", "", kinds);
  f.expectMap(k.names({type}));
  auto dof = [](int i, double v) { return i < 3 ? v : deg2rad(v); };  // m or m/s, or deg -> rad
  if (type == "coupled") {
    m.kind = model::Motion::Kind::External;  // at its placement until a coupled code moves it
  } else if (type == "harmonic") {
    m.kind = model::Motion::Kind::Harmonic;
    m.ramp = f.number("ramp", 0.0, k["ramp"].range);
    const auto amp = keys::readVector6(f, k["amplitude"]);
    const auto per = keys::readVector6(f, k["period"]);
    const auto ph = f.has("phase") ? keys::readVector6(f, k["phase"]) : std::vector<double>(6, 0.0);
    for (int i = 0; i < 6; ++i) {
      m.amplitude[i] = dof(i, amp[i]);
      m.period[i] = per[i];
      m.phase[i] = deg2rad(ph[i]);
    }
  } else if (type == "tow") {
    m.kind = model::Motion::Kind::Tow;
    const auto v = f.has("velocity") ? keys::readVector6(f, k["velocity"]) : std::vector<double>(6, 0.0);
    const auto a = f.has("acceleration") ? keys::readVector6(f, k["acceleration"]) : std::vector<double>(6, 0.0);
    for (int i = 0; i < 6; ++i) {
      m.velocity[i] = dof(i, v[i]);
      m.acceleration[i] = dof(i, a[i]);
    }
  } else if (type == "table") {
    m.kind = model::Motion::Kind::Table;
    const auto rows = readTimeTable(f, 7, base_dir, "motion table", "t, surge, sway, heave, roll, pitch, yaw");
    for (const auto& r : rows) {
      m.times.push_back(r[0]);
      m.values.push_back({r[1], r[2], r[3], deg2rad(r[4]), deg2rad(r[5]), deg2rad(r[6])});
    }
  }
  return m;
}

}  // namespace moorfarm::io::farm
