// The MoorDyn deck importer's writer: what a deck describes, as a moorfarm farm file, through
// yaml-cpp's emitter (io/MoorDynDeckParts.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/Types.hpp"
#include "io/MoorDynDeckParts.hpp"

namespace moorfarm::io::deck {

/// The shortest decimal text that reads back as `v`.
std::string shortest(double v) {
  char buf[40];
  for (int p = 6; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// n strings as a flow sequence: [a, b, c].
void list(YAML::Emitter& y, const std::string* v, int n) {
  y << YAML::Flow << YAML::BeginSeq;
  for (int k = 0; k < n; ++k) y << v[k];
  y << YAML::EndSeq;
}

/// A curve: the deck's number, or its table as [[x, y], ...].
void emitCurve(YAML::Emitter& y, const Curve& c) {
  if (c.rows.empty()) {
    y << c.number;
    return;
  }
  y << YAML::Flow << YAML::BeginSeq;
  for (const auto& [x, v] : c.rows) y << YAML::Flow << YAML::BeginSeq << shortest(x) << shortest(v) << YAML::EndSeq;
  y << YAML::EndSeq;
}

/// KEY: VALUE into the open map.
template <class V>
void put(YAML::Emitter& y, const char* key, const V& value) {
  y << YAML::Key << key << YAML::Value << value;
}

/// KEY: {  (a flow map, opened; the caller writes its keys and closes it)
void openFlowMap(YAML::Emitter& y, const std::string& key) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
}

/// KEY: {PREFIX1: {...}, PREFIX2: {...}, ...}, a flow map for each object of `objects` with
/// the keys `keys` writes; nothing without objects.
template <class T, class F>
void emitNumbered(YAML::Emitter& y, const char* key, const char* prefix, const std::vector<T>& objects, F&& keys) {
  if (objects.empty()) return;
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    openFlowMap(y, prefix + std::to_string(i + 1));
    keys(objects[i]);
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
}

/// rows: [[...], ...], each row a flow list of its numbers' shortest text; the whole list in
/// flow style too (a few rows) or a row a line (many).
template <class Rows>
void emitRows(YAML::Emitter& y, const Rows& rows, bool flow) {
  y << YAML::Key << "rows" << YAML::Value;
  if (flow) y << YAML::Flow;
  y << YAML::BeginSeq;
  for (const auto& row : rows) {
    y << YAML::Flow << YAML::BeginSeq;
    for (double v : row) y << shortest(v);
    y << YAML::EndSeq;
  }
  y << YAML::EndSeq;
}

/// KEY: VALUE for each of `items` (the deck's numbers as its text) into the open map.
void putAll(YAML::Emitter& y, std::initializer_list<std::pair<const char*, std::string>> items) {
  for (const auto& [key, value] : items) put(y, key, value);
}

std::string DeckReader::emit() const {
  // Written through yaml-cpp's emitter (quoting, nesting), the deck's numbers as its own text.
  YAML::Emitter y;
  y.SetIndent(2);
  y << YAML::Comment("Imported by moorfarm import-moordyn from the MoorDyn deck " + name_ + ".") << YAML::Newline;
  for (const std::string& l : front_matter_) {
    const Row r = splitRow(l, 0);
    if (!r.fields.empty()) y << YAML::Comment("  " + l) << YAML::Newline;
  }
  y << YAML::Comment("Deck objects keep their numbers: line 3 is L3, point 5 is P5, rod 2 is R2 (its ends") << YAML::Newline
    << YAML::Comment("R2.A, R2.B), body 1 is B1.") << YAML::Newline;
  const bool vessel = std::any_of(points_.begin(), points_.end(), [](const PointDef& p) { return p.kind == PointDef::kCoupled; }) ||
                      std::any_of(rods_.begin(), rods_.end(), [](const RodDef& r) {
                        return r.kind == RodDef::kCoupled || r.kind == RodDef::kCoupledPinned;
                      });
  if (vessel)
    y << YAML::Comment("The deck's coupled points and rods ride on the body 'vessel', held fixed at the origin;")
      << YAML::Newline
      << YAML::Comment("move it with, e.g., --set 'bodies.vessel.motion={type: harmonic, amplitude: [5, 0, 0, 0, 0, 0],")
      << YAML::Newline << YAML::Comment("period: [20, 0, 0, 0, 0, 0]}'.") << YAML::Newline;
  y << YAML::BeginMap;

  y << YAML::Key << "environment" << YAML::Value << YAML::BeginMap;
  put(y, "depth", shortest(depth_value_));
  put(y, "water_density", rho_);
  put(y, "gravity", g_);
  if (seafloor_rows_.empty()) openFlowMap(y, "seabed");
  else y << YAML::Key << "seabed" << YAML::Value << YAML::BeginMap;
  put(y, "stiffness", kbot_);
  put(y, "damping", cbot_);
  put(y, "friction", friction_);
  // MoorDyn's friction mu min(FricDamp |v|, N): moorfarm's with friction_damping.
  if (std::strtod(friction_.c_str(), nullptr) > 0.0) put(y, "friction_damping", fric_damp_);
  if (!seafloor_rows_.empty()) {
    put(y, "contact", "vertical");
    y << YAML::Key << "bathymetry" << YAML::Value << YAML::BeginMap;
    emitRows(y, seafloor_rows_, false);
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  if (!wave_components_.empty()) {
    openFlowMap(y, "waves");
    put(y, "type", "listed");
    emitRows(y, wave_components_, true);
    putAll(y, {{"stretching", "wheeler"}, {"kinematics", "exact"}, {"ramp", "0"}});
    y << YAML::EndMap;
  }
  if (!current_rows_.empty()) {
    y << YAML::Key << "current_field" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "columns" << YAML::Value << YAML::Flow << current_columns_;
    emitRows(y, current_rows_, false);
    y << YAML::EndMap;
  }
  y << YAML::EndMap;

  if (!line_types_.empty()) y << YAML::Key << "line_types" << YAML::Value << YAML::BeginMap;
  for (const auto& t : line_types_) {
    openFlowMap(y, t.name);
    put(y, "diameter", t.d);
    put(y, "mass_per_length", t.w);
    y << YAML::Key << "EA" << YAML::Value;
    emitCurve(y, t.EA);
    y << YAML::Key << "BA" << YAML::Value;
    emitCurve(y, t.BA);
    putAll(y, {{"EI", t.EI}, {"Cd", t.Cd}, {"Ca", t.Ca}, {"CdAx", t.CdAx}, {"CaAx", t.CaAx}});
    if (!t.ea_dynamic.empty())
      putAll(y, {{"EA_dynamic", t.ea_dynamic}, {"EA_dynamic_slope", t.ea_slope}, {"BA_dynamic", t.ba_dynamic}});
    if (!t.wc_shape.empty()) {
      openFlowMap(y, "working_curve");
      putAll(y, {{"shape", t.wc_shape}, {t.wc_k1_key.c_str(), t.wc_k1}});
      if (!t.wc_k2.empty()) put(y, "curvature", t.wc_k2);
      y << YAML::EndMap;
    }
    if (!t.viv_cl.empty()) {
      openFlowMap(y, "viv");
      put(y, "Cl", t.viv_cl);
      if (!t.viv_df.empty()) putAll(y, {{"dF", t.viv_df}, {"cF", t.viv_cf}});
      // MoorDyn's running mean squares weigh each step 1/500: a window of 500 of its steps.
      if (!dt_.empty()) put(y, "rms_window", shortest(500.0 * std::strtod(dt_.c_str(), nullptr)));
      y << YAML::EndMap;
    }
    y << YAML::EndMap;
  }
  if (!line_types_.empty()) y << YAML::EndMap;
  if (!rod_types_.empty()) {
    y << YAML::Key << "rod_types" << YAML::Value << YAML::BeginMap;
    for (const auto& t : rod_types_) {
      openFlowMap(y, t.name);
      putAll(y, {{"diameter", t.d}, {"mass_per_length", t.w}, {"Cd", t.Cd}, {"Ca", t.Ca}, {"CdEnd", t.CdEnd},
                 {"CaEnd", t.CaEnd}});
      y << YAML::EndMap;
    }
    y << YAML::EndMap;
  }

  const std::string zero[3] = {"0", "0", "0"};
  if (!bodies_.empty() || vessel) {
    y << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap;
    if (vessel) {
      y << YAML::Key << "vessel" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "position" << YAML::Value;
      list(y, zero, 3);
      openFlowMap(y, "motion");
      put(y, "type", "fixed");
      y << YAML::EndMap << YAML::EndMap;
    }
    const double rho = std::strtod(rho_.c_str(), nullptr);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const BodyDef& b = bodies_[i];
      const std::string name = "B" + std::to_string(i + 1);
      if (b.kind == BodyDef::kCoupledPinned) {
        // Its pin: a held body where the deck puts it, which the coupled code moves.
        y << YAML::Key << name + "_pin" << YAML::Value << YAML::BeginMap << YAML::Key << "position" << YAML::Value;
        list(y, b.pos, 3);
        openFlowMap(y, "motion");
        put(y, "type", "fixed");
        y << YAML::EndMap << YAML::Comment("the pin of " + name + ", coupled in the deck: give it a motion to move it")
          << YAML::EndMap;
      }
      y << YAML::Key << name << YAML::Value << YAML::BeginMap << YAML::Key << "position" << YAML::Value;
      list(y, b.pos, 3);
      if (b.kind == BodyDef::kCoupledPinned) put(y, "pin", name + "_pin");
      if (b.kind == BodyDef::kFixed || b.kind == BodyDef::kCoupled) {
        const std::string rot[3] = {"0", "0", b.rot[2]};
        y << YAML::Key << "orientation" << YAML::Value;
        list(y, rot, 3);
        openFlowMap(y, "motion");
        put(y, "type", "fixed");
        y << YAML::EndMap;
        if (b.kind == BodyDef::kCoupled) y << YAML::Comment("coupled in the deck: give it a motion to move it");
        y << YAML::EndMap;
        continue;
      }
      std::string rot_drag[3];
      for (int k = 0; k < 3; ++k) rot_drag[k] = shortest(0.5 * rho * std::strtod(b.CdA[3 + k].c_str(), nullptr));
      y << YAML::Key << "orientation" << YAML::Value;
      list(y, b.rot, 3);
      put(y, "mass", b.mass);
      y << YAML::Key << "cg" << YAML::Value;
      list(y, b.cg, 3);
      put(y, "volume", b.volume);
      y << YAML::Key << "inertia" << YAML::Value;
      list(y, b.inertia, 3);
      y << YAML::Key << "CdA" << YAML::Value;
      list(y, b.CdA, 3);
      y << YAML::Key << "Ca" << YAML::Value;
      list(y, b.Ca, 3);
      y << YAML::Key << "rotational_drag" << YAML::Value;
      list(y, rot_drag, 3);
      y << YAML::Comment("0.5 rho CdA of the rotational DOFs") << YAML::EndMap;
    }
    y << YAML::EndMap;
  }

  emitNumbered(y, "rods", "R", rods_, [&](const RodDef& r) {
    put(y, "type", r.type);
    const bool pinned = r.kind == RodDef::kPinned || r.kind == RodDef::kBodyPinned || r.kind == RodDef::kCoupledPinned;
    switch (r.kind) {
      case RodDef::kFixed: put(y, "attachment", "fixed"); break;
      case RodDef::kFree: put(y, "attachment", "free"); break;
      default: put(y, "attachment", pinned ? "pinned" : "body"); break;
    }
    if (r.kind == RodDef::kBody || r.kind == RodDef::kBodyPinned) put(y, "body", "B" + std::to_string(r.body));
    if (r.kind == RodDef::kCoupled || r.kind == RodDef::kCoupledPinned) put(y, "body", "vessel");
    y << YAML::Key << "end_a" << YAML::Value;
    list(y, r.ends, 3);
    y << YAML::Key << "end_b" << YAML::Value;
    list(y, r.ends + 3, 3);
    put(y, "segments", r.segments);
  });

  emitNumbered(y, "points", "P", points_, [&](const PointDef& p) {
    switch (p.kind) {
      case PointDef::kFixed: put(y, "type", "fixed"); break;
      case PointDef::kFree: put(y, "type", "free"); break;
      case PointDef::kCoupled: put(y, "type", "body"), put(y, "body", "vessel"); break;
      case PointDef::kBody: put(y, "type", "body"), put(y, "body", "B" + std::to_string(p.body)); break;
    }
    y << YAML::Key << "position" << YAML::Value;
    list(y, p.pos, 3);
    if (p.kind == PointDef::kFree || p.kind == PointDef::kBody)
      putAll(y, {{"mass", p.mass}, {"volume", p.volume}, {"CdA", p.CdA}, {"Ca", p.Ca}});
  });

  emitNumbered(y, "lines", "L", lines_, [&](const LineDef& l) {
    putAll(y, {{"type", l.type}, {"length", l.length}, {"segments", l.segments}, {"end_a", l.end[0]},
               {"end_b", l.end[1]}});
    if (!l.tmax0.empty()) putAll(y, {{"initial_largest_mean_tension", l.tmax0}, {"initial_mean_tension", l.tmean0}});
  });

  if (!failures_.empty()) {
    y << YAML::Key << "failures" << YAML::Value << YAML::BeginSeq;
    for (const FailureDef& f : failures_) {
      y << YAML::Flow << YAML::BeginMap;
      put(y, "point", f.point);
      y << YAML::Key << "lines" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const std::string& l : f.lines) y << l;
      y << YAML::EndSeq;
      if (!f.time.empty()) put(y, "time", f.time);
      if (!f.tension.empty()) put(y, "tension", f.tension);
      y << YAML::EndMap;
    }
    y << YAML::EndSeq;
  }

  openFlowMap(y, "solver");
  put(y, "scheme", scheme_);
  if (!local_steps_ && (!dt_.empty() || cfl_)) {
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
    if (std::isfinite(dt)) {
      // MoorDyn's dtM (or CFL step) is the largest step it takes: where moorfarm's guard finds
      // it unstable for the scene, the run takes the guard's stable step instead and says so.
      put(y, "dt", dt_.empty() || dt < std::strtod(dt_.c_str(), nullptr) ? shortest(dt) : dt_);
      put(y, "dt_above_limit", "shorten");
    }
  }
  y << YAML::EndMap;
  openFlowMap(y, "statics");
  if (no_statics_) {
    put(y, "enabled", false);
    y << YAML::EndMap << YAML::Comment("TmaxIC 0: no initial-condition solve");
  } else {
    put(y, "unconverged", "start_there");
    y << YAML::EndMap << YAML::Comment("MoorDyn goes on from its initial solve after TmaxIC, converged or not");
  }
  openFlowMap(y, "output");
  if (!dt_out_.empty() && std::strtod(dt_out_.c_str(), nullptr) > 0.0) put(y, "interval", dt_out_);
  put(y, "node_positions", node_outputs_);
  y << YAML::EndMap << YAML::EndMap;
  if (!y.good()) throw std::logic_error("import-moordyn: the YAML emitter failed: " + y.GetLastError());
  // A blank line before each top-level key but the first, for the reader's eye.
  std::istringstream emitted(y.c_str());
  std::string out, line;
  bool first_key = true;
  while (std::getline(emitted, line)) {
    const bool top_key = !line.empty() && std::islower(static_cast<unsigned char>(line[0]));
    if (top_key && !first_key) out += "\n";
    first_key = first_key && !top_key;
    out += line + "\n";
  }
  return out;
}

}  // namespace moorfarm::io::deck
