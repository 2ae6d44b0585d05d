// The farm file's objects as written: rods, points, lines, bodies, templates, and the solver,
// statics and output sections (io/FarmParts.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include <Eigen/Eigenvalues>
#include <sstream>

#include "core/Error.hpp"
#include "io/FarmParts.hpp"
#include "io/Keys.hpp"
#include "solve/Integrator.hpp"

namespace moorfarm::io::farm {

using model::PointKind;
using system::FarmSpec;
using system::LineSpec;

RodDef readRod(const Field& f, const std::string& name, bool in_template) {
  // Keys, attachments and ranges: the key table (io/Keys.cpp). A template's rods may be
  // coupled to its platform (and name no body), a farm's may ride a body.
  const keys::Section& k = keys::section("rods.NAME");
  std::set<std::string> allowed = k.names();
  if (in_template) allowed.erase("body");
  f.expectMap(allowed);
  RodDef d{{}, f["type"].text(), "", f};
  d.rod.name = name;
  std::vector<std::string> kinds;
  for (const std::string& kind : k["attachment"].choices)
    if (kind != (in_template ? "body" : "coupled")) kinds.push_back(kind);
  const std::string kind = f.choice("attachment", "", kinds);
  using model::RodKind;
  d.rod.kind = kind == "fixed" ? RodKind::Fixed : kind == "coupled" ? RodKind::Coupled
             : kind == "body" ? RodKind::Body : kind == "pinned" ? RodKind::Pinned : RodKind::Free;
  if (!in_template) {
    if (kind == "body" && !f.has("body")) f.fail("a rod with attachment 'body' needs 'body: NAME'");
    if (f.has("body") && kind != "body" && kind != "pinned")
      f["body"].fail("'body' applies to rods with attachment 'body' or 'pinned' only");
    d.body = f.text("body", "");
  }
  d.rod.end_a = f["end_a"].vec3("m");
  d.rod.end_b = f["end_b"].vec3("m");
  d.rod.segments = keys::readInteger(f, k["segments"], static_cast<int>(k["segments"].fallback));
  if (d.rod.segments == 0) {  // a joint: FarmBuilder::addRod
    if (d.rod.end_b != d.rod.end_a) f["end_b"].fail("a rod of 0 segments is a joint: end_b must be end_a");
    if (kind != "free") f["attachment"].fail("a rod of 0 segments is a joint between lines: its attachment must be free");
  } else if (!((d.rod.end_b - d.rod.end_a).norm() > 0.0)) {
    f["end_b"].fail("a rod needs end_b apart from end_a");
  }
  return d;
}

PointDef readPoint(const Field& f, const std::string& name, bool in_template) {
  // Keys (those of the point's type), ranges and defaults: the key table (io/Keys.cpp). A
  // template's points may be coupled to its platform, a farm's may ride a body.
  const keys::Section& k = keys::section("points.NAME");
  model::Point p;
  p.name = name;
  std::vector<std::string> kinds;
  for (const std::string& kind : k["type"].choices)
    if (kind != (in_template ? "body" : "coupled")) kinds.push_back(kind);
  const std::string kind = f.choice("type", "", kinds);
  f.expectMap(k.names({kind}));
  if (kind == "free" || kind == "body") {
    p.kind = kind == "free" ? PointKind::Free : PointKind::Body;
    keys::readBound(f, k, p);
  } else {
    p.kind = kind == "fixed" ? PointKind::Fixed : PointKind::Coupled;
  }
  p.position = f["position"].vec3("m");
  return {p, f};
}

LineDef readLine(const Field& f, const std::string& name) {
  // Keys, ranges and defaults: the key table (io/Keys.cpp), the same in a template.
  const keys::Section& k = keys::section("lines.NAME");
  f.expectMap(k.names());
  LineDef d{name,
            f["type"].text(),
            f["end_a"].text(),
            f["end_b"].text(),
            f.requiredNumber("length", k["length"].range),
            keys::readInteger(f, k["segments"], static_cast<int>(k["segments"].fallback)),
            f,
            f.choice("rod_ends", k["rod_ends"].default_text, k["rod_ends"].choices) == "pinned"};
  d.rope_tmax0 = keys::read(f, k["initial_largest_mean_tension"], 0.0);
  if (f.has("initial_mean_tension")) d.rope_tmean0 = keys::read(f, k["initial_mean_tension"], 0.0);
  d.length_rate = keys::read(f, k["length_rate"], 0.0);
  return d;
}


/// A 6x6 matrix given as 6 numbers (its diagonal) or 6 rows of 6, each number within `r`.
core::Mat6 readMatrix6(const Field& f, const Range& r) {
  core::Mat6 m = core::Mat6::Zero();
  const auto items = f.items();
  if (items.size() != 6) f.fail("expected 6 numbers (a diagonal) or 6 rows of 6 numbers");
  if (items[0].isSequence()) {
    for (int i = 0; i < 6; ++i) {
      const auto row = items[i].numbers(6, r);
      for (int j = 0; j < 6; ++j) m(i, j) = row[j];
    }
  } else {
    const auto d = f.numbers(6, r);
    for (int i = 0; i < 6; ++i) m(i, i) = d[i];
  }
  return m;
}

core::Vec6 readVec6(const Field& f, const keys::Key& k) {
  const auto v = keys::readVector6(f, k);
  core::Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = v[i];
  return out;
}

/// A body's properties; `placed` bodies (farm level) also give their position and orientation.
model::Body readBody(const Field& f, const std::string& name, bool placed, const std::string& base_dir,
                     const model::Body* base) {
  // Keys (a farm-level body's pose and motion too), ranges and units: the key table
  // (io/Keys.cpp).
  const keys::Section& k = keys::section("bodies.NAME");
  const std::vector<std::string> kinds = placed ? std::vector<std::string>{"farm level"} : std::vector<std::string>{};
  f.expectMap(k.names(kinds));
  // A template that extends another starts from its body: every key given overrides.
  model::Body b = base != nullptr ? *base : model::Body{};
  b.name = name;
  if (placed) {
    b.position = keys::readVector3(f, k["position"]);
    if (f.has("orientation")) {
      const Vec3 rpy = keys::readVector3(f, k["orientation"]);
      b.orientation = Vec3(deg2rad(rpy.x()), deg2rad(rpy.y()), deg2rad(rpy.z()));
    }
    b.rest_position = b.position;
    b.rest_orientation = b.orientation;
  }
  // 0 (mass, inertia): carried by the rods fixed to the body (checked when the system is built).
  if (base == nullptr || f.has("mass")) b.mass = f.requiredNumber("mass", k["mass"].range);
  if (base == nullptr || f.has("inertia")) b.inertia = keys::readVector3(f, k["inertia"]);
  b.volume = f.number("volume", b.volume, k["volume"].range);
  for (auto [key, value] : {std::pair{"cg", &b.cg}, {"cb", &b.cb}, {"CdA", &b.CdA}, {"Ca", &b.Ca},
                            {"rotational_drag", &b.rotational_drag}, {"added_inertia", &b.added_inertia}})
    if (f.has(key)) *value = keys::readVector3(f, k[key]);
  if (f.has("external_loads")) {
    b.external_loads.clear();  // given: they replace an extended template's
    for (const Field& e : f["external_loads"].items()) {
      const keys::Section& lk = keys::section("bodies.NAME.external_loads[]");
      e.expectMap(lk.names());
      model::ExternalLoad load;
      if (e.has("at")) load.at = keys::readVector3(e, lk["at"]);
      if (e.has("rows") || e.has("file")) {
        if (e.has("force") || e.has("moment"))
          e.fail("an external load is either constant ('force', 'moment') or a table ('rows' or 'file'), not both");
        for (const auto& row : readTimeTable(e, 7, base_dir, "load table", "t, Fx, Fy, Fz, Mx, My, Mz")) {
          load.times.push_back(row[0]);
          core::Vec6 v;
          for (int i = 0; i < 6; ++i) v[i] = row[i + 1];
          load.values.push_back(v);
        }
      } else {
        if (!e.has("force") && !e.has("moment")) e.fail("an external load needs 'force', 'moment', 'rows' or 'file'");
        if (e.has("force")) load.constant.head<3>() = keys::readVector3(e, lk["force"]);
        if (e.has("moment")) load.constant.tail<3>() = keys::readVector3(e, lk["moment"]);
      }
      b.external_loads.push_back(load);
    }
  }
  if (f.has("rotor")) {
    // Given: it replaces an extended template's; `rotor: none` removes it.
    b.rotors.clear();
    const Field r = f["rotor"];
    if (!(r.isScalar() && r.text() == "none")) {
      const keys::Section& rk = keys::section("bodies.NAME.rotor");
      r.expectMap(rk.names());
      model::Rotor rotor;
      rotor.hub = keys::readVector3(r, rk["hub"]);
      const Field t = r["thrust"];
      t.expectMap({"rows", "file"});
      std::vector<double> speeds, thrusts;
      for (const auto& row : readTimeTable(t, 2, base_dir, "thrust curve", "wind speed [m/s], thrust [N]")) {
        if (!(row[0] >= 0.0)) t.fail("a thrust curve's wind speeds must be >= 0 m/s; found " + std::to_string(row[0]));
        if (!(row[1] >= 0.0)) t.fail("a thrust curve's thrusts must be >= 0 N; found " + std::to_string(row[1]));
        speeds.push_back(row[0]);
        thrusts.push_back(row[1]);
      }
      rotor.curve = core::Curve(std::move(speeds), std::move(thrusts));
      rotor.relative = r.boolean("relative_velocity", rk["relative_velocity"].fallback != 0.0);
      b.rotors.push_back(rotor);
    }
  }
  if (f.has("excitation")) {
    // Given: it replaces an extended template's; `excitation: none` goes back to the long-wave model.
    b.excitation = model::WaveExcitation{};
    const Field e = f["excitation"];
    if (!(e.isScalar() && e.text() == "none")) {
      e.expectMap({"rows", "file"});
      const auto rows = readTimeTable(e, 7, base_dir, "wave excitation table",
                                      "period [s], surge [N/m], its phase [deg], heave [N/m], its phase [deg], "
                                      "pitch [N m/m], its phase [deg]");
      // Rows by increasing period: frequencies decreasing, stored increasing.
      for (auto row = rows.rbegin(); row != rows.rend(); ++row) {
        if (!((*row)[0] > 0.0)) e.fail("a wave excitation table's periods must be > 0 s; found " + std::to_string((*row)[0]));
        std::array<std::complex<double>, 3> X;
        for (int d = 0; d < 3; ++d) {
          if (!((*row)[1 + 2 * d] >= 0.0)) e.fail("a wave excitation table's amplitudes must be >= 0; found " + std::to_string((*row)[1 + 2 * d]));
          X[d] = std::polar((*row)[1 + 2 * d], deg2rad((*row)[2 + 2 * d]));
        }
        b.excitation.omega.push_back(2.0 * kPi / (*row)[0]);
        b.excitation.X.push_back(X);
      }
    }
  }
  if (f.has("hydrostatic")) b.hydrostatic = readMatrix6(f["hydrostatic"], k["hydrostatic"].range);
  if (f.has("added_mass")) b.added_mass = readMatrix6(f["added_mass"], k["added_mass"].range);
  if (f.has("damping_linear")) {
    // A diagonal or a full matrix (radiation damping couples surge and pitch, say): it may
    // not add energy, so its symmetric part has no negative eigenvalue.
    b.damping_linear = readMatrix6(f["damping_linear"], k["damping_linear"].range);
    const core::Mat6 sym = 0.5 * (b.damping_linear + b.damping_linear.transpose());
    const double scale = std::max(sym.cwiseAbs().maxCoeff(), 1e-300);
    const double lowest = Eigen::SelfAdjointEigenSolver<core::Mat6>(sym).eigenvalues().minCoeff();
    if (lowest < -1e-12 * scale)
      f["damping_linear"].fail("a damping matrix must not add energy: its symmetric part has the eigenvalue " +
                               std::to_string(lowest) + " < 0");
  }
  if (f.has("damping_quadratic")) b.damping_quadratic = readVec6(f, k["damping_quadratic"]);
  if (f.has("external")) b.external = readVec6(f, k["external"]);
  if (f.has("waterplane")) {
    b.waterplane.clear();
    const auto patches = f["waterplane"].items();
    if (patches.empty()) f["waterplane"].fail("give at least one patch [x, y, area], or leave the key out");
    if (patches.size() > 10000) f["waterplane"].fail(std::to_string(patches.size()) + " patches; allowed: at most 10000");
    for (const Field& p : patches) {
      const auto xy = p.numbers(3, any("m, m, m^2"));
      if (!(xy[2] > 0.0)) p.fail("a patch's area (its third number) must be > 0 m^2");
      b.waterplane.push_back({xy[0], xy[1], xy[2]});
    }
  }
  return b;
}

/// `base`, for a template that `extends` another: its definition, which this one starts from.
/// The motion and each key of the body given here override; points, rods and lines replace
/// the base's of the same name and add the others; failures, given, replace the base's.
TemplateDef readTemplate(const Field& f, const std::string& name, const std::string& base_dir,
                         const TemplateDef* base) {
  // Keys, and those of its motion and radial pattern: the key table (io/Keys.cpp).
  f.expectMap(keys::section("templates.NAME").names());
  TemplateDef t = base != nullptr ? *base : TemplateDef{name, {}, false, false, {}, {}, {}, {}, {}, f};
  t.name = name, t.where = f;
  if (f.has("failures")) t.failures = f["failures"].items();
  if (f.has("motion")) {
    t.has_motion = true;
    const Field m = f["motion"];
    if (m.text("type", "") == "free") {
      m.expectMap({"type"});  // nothing but its type: it floats on its body's dynamics
      t.floating = true;
      if (!f.has("body") && !(base != nullptr && base->floating))
        f.fail("a template with motion type 'free' needs a 'body' with its mass, inertia and hydrodynamics");
    } else {
      t.floating = false;
      t.motion = readMotion(m, base_dir);
    }
  }
  if (f.has("body")) {
    if (!t.floating) f["body"].fail("'body' describes a floating platform: give it with motion {type: free}");
    t.body = readBody(f["body"], name, false, base_dir, base != nullptr && base->floating ? &base->body : nullptr);
  } else if (base != nullptr) {
    t.body.name = name;
  }
  // Same name: replaced in place; new: added.
  auto upsert = [](auto& list, auto item, auto nameOf) {
    for (auto& old : list)
      if (nameOf(old) == nameOf(item)) return void(old = std::move(item));
    list.push_back(std::move(item));
  };
  if (f.has("points")) {
    const Field pts = f["points"];
    for (const std::string& key : pts.mapKeys())
      upsert(t.points, readPoint(pts[key], objectName(pts[key], key), true), [](const PointDef& d) { return d.point.name; });
  }
  if (f.has("rods")) {
    const Field rs = f["rods"];
    for (const std::string& key : rs.mapKeys())
      upsert(t.rods, readRod(rs[key], objectName(rs[key], key), true), [](const RodDef& d) { return d.rod.name; });
  }
  // Line ends are resolved when the template is placed, since a mooring-pattern template may
  // name the fairleads of the platform template it is placed with.
  if (f.has("lines")) {
    const Field ls = f["lines"];
    for (const std::string& key : ls.mapKeys())
      upsert(t.lines, readLine(ls[key], objectName(ls[key], key)), [](const LineDef& d) { return d.name; });
  }
  if (f.has("radial")) {
    // A spread mooring by count and angle: line i (1..count) at first_angle + (i - 1) 360 /
    // count degrees, from anchor A<i> at the anchor radius to fairlead F<i> (at the fairlead
    // radius, or the point of that name the platform template placed with it gives).
    const Field r = f["radial"];
    const std::string at = "templates.NAME.radial";
    const keys::Section& k = keys::section(at);
    r.expectMap(k.names());
    const int count = keys::readInteger(r, k["count"], 0);
    const double first = deg2rad(r.number("first_angle", 0.0, k["first_angle"].range));
    const Field anchor = r["anchor"], line = r["line"];
    const keys::Section& ak = keys::section(at + ".anchor");
    const keys::Section& lk = keys::section(at + ".line");
    anchor.expectMap(ak.names());
    line.expectMap(lk.names());
    const double anchor_radius = keys::read(anchor, ak["radius"], 0.0), anchor_z = keys::read(anchor, ak["z"], 0.0);
    std::string fairlead_name = "F", anchor_name = "A", line_name = "L";
    if (r.has("names")) {
      const Field n = r["names"];
      const keys::Section& nk = keys::section(at + ".names");
      n.expectMap(nk.names());
      fairlead_name = n.text("fairlead", nk["fairlead"].default_text);
      anchor_name = n.text("anchor", nk["anchor"].default_text);
      line_name = n.text("line", nk["line"].default_text);
    }
    std::optional<std::pair<double, double>> fairlead;  // radius, z; none: the platform's points
    if (r.has("fairlead")) {
      const Field fl = r["fairlead"];
      const keys::Section& fk = keys::section(at + ".fairlead");
      fl.expectMap(fk.names());
      fairlead = std::pair{keys::read(fl, fk["radius"], 0.0), keys::read(fl, fk["z"], 0.0)};
    }
    const std::string type = line["type"].text();
    const double length = keys::read(line, lk["length"], 0.0);
    const int segments = keys::readInteger(line, lk["segments"], static_cast<int>(lk["segments"].fallback));
    for (int i = 1; i <= count; ++i) {
      const double angle = first + 2.0 * kPi * (i - 1) / count;
      const Vec3 dir(std::cos(angle), std::sin(angle), 0.0);
      const std::string a = anchor_name + std::to_string(i), fl = fairlead_name + std::to_string(i);
      model::Point pa;
      pa.name = a, pa.kind = PointKind::Fixed, pa.position = anchor_radius * dir + Vec3(0.0, 0.0, anchor_z);
      upsert(t.points, PointDef{pa, r}, [](const PointDef& d) { return d.point.name; });
      if (fairlead) {
        model::Point pf;
        pf.name = fl, pf.kind = PointKind::Coupled, pf.position = fairlead->first * dir + Vec3(0.0, 0.0, fairlead->second);
        upsert(t.points, PointDef{pf, r}, [](const PointDef& d) { return d.point.name; });
      }
      upsert(t.lines, LineDef{line_name + std::to_string(i), type, a, fl, length, segments, line, false, true},
             [](const LineDef& d) { return d.name; });
    }
  }
  return t;
}

void readSolver(const Field& f, system::SolverSpec& s) {
  // Keys, ranges and defaults: the key table (io/Keys.cpp).
  const keys::Section& k = keys::section("solver");
  f.expectMap(k.names());
  s.scheme = f.choice("scheme", s.scheme, k["scheme"].choices);
  s.scheme_given = f.has("scheme");
  if (f.has("dt") && f.has("cfl")) f["cfl"].fail("give either solver.dt or solver.cfl, not both");
  // solver.accuracy chooses the step itself (solve/Accuracy.hpp). Below 1e-6 the pilot's
  // estimate itself (a difference of two runs at 1e-7 and less of the tensions) is not to be
  // trusted; above 0.5 nothing is being asked.
  s.accuracy = f.number("accuracy", 0.0, k["accuracy"].range);
  for (const char* key : {"dt", "cfl"})
    if (f.has("accuracy") && f.has(key))
      f[key].fail(std::string("give either solver.accuracy (the pilot chooses the step) or solver.") + key + ", not both");
  if (f.has("accuracy_window") && !f.has("accuracy"))
    f["accuracy_window"].fail("solver.accuracy_window is the window of the solver.accuracy pilot: give solver.accuracy too");
  s.accuracy_window = f.number("accuracy_window", 0.0, k["accuracy_window"].range);
  if (f.has("accuracy_checks") && !f.has("accuracy"))
    f["accuracy_checks"].fail("solver.accuracy_checks is the share of the run the checks of solver.accuracy may use: give solver.accuracy too");
  s.accuracy_checks = f.number("accuracy_checks", s.accuracy_checks, k["accuracy_checks"].range);
  // Bounds a run can be stepped within: the stiffest scenes need steps of 1e-5 s, none 1e-9 s;
  // 1e9 s is 32 years of simulated time (a duration of 1e18 s once made zero steps, `complete`).
  s.dt = f.number("dt", 0.0, k["dt"].range);
  s.cfl = f.number("cfl", s.cfl, k["cfl"].range);
  s.dt_margin = f.number("dt_margin", s.dt_margin, k["dt_margin"].range);
  s.shorten_above_limit = f.choice("dt_above_limit", "refuse", k["dt_above_limit"].choices) == "shorten";
  if (f.has("dt_above_limit") && !f.has("dt"))
    f["dt_above_limit"].fail("solver.dt_above_limit is what a given solver.dt above the stable step does: give solver.dt too");
  s.duration = f.number("duration", s.duration, k["duration"].range);
}

void readStatics(const Field& f, system::StaticsSpec& s) {
  const keys::Section& k = keys::section("statics");
  f.expectMap(k.names());
  s.enabled = f.boolean("enabled", s.enabled);
  s.relax_masses = f.boolean("relax_masses", s.relax_masses);
  s.start_unconverged = f.choice("unconverged", "refuse", k["unconverged"].choices) == "start_there";
  keys::readBound(f, k, s);  // tolerance, cfl
  s.max_iterations = keys::readInteger(f, k["max_iterations"], s.max_iterations);
}

void readOutput(const Field& f, system::OutputSpec& o) {
  const keys::Section& k = keys::section("output");
  f.expectMap(k.names());
  keys::readBound(f, k, o);  // interval
  o.points = f.boolean("points", o.points);
  o.node_positions = f.boolean("node_positions", o.node_positions);
  o.segment_tensions = f.boolean("segment_tensions", o.segment_tensions);
}

}  // namespace moorfarm::io::farm
