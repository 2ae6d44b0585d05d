// The farm builder: templates resolved (`extends`) and placed (layout, grids), farm-level
// bodies, rods, points, shared lines, lines, failures and breaking, into a FarmSpec
// (io/FarmParts.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/Error.hpp"
#include "io/FarmBuilder.hpp"
#include "io/Keys.hpp"
#include "model/Syrope.hpp"
#include "solve/Integrator.hpp"

namespace moorfarm::io::farm {

using model::PointKind;
using system::FarmSpec;
using system::LineSpec;

void FarmBuilder::addLineType(const Field& f, const std::string& name) {
  if (type_index_.count(name)) f.fail("line type '" + name + "' is defined twice");
  type_index_[name] = static_cast<int>(spec_.line_types.size());
  spec_.line_types.push_back(readLineType(f, name));
}

void FarmBuilder::addRodType(const Field& f, const std::string& name) {
  if (rod_type_index_.count(name)) f.fail("rod type '" + name + "' is defined twice");
  rod_type_index_[name] = static_cast<int>(rod_types_.size());
  rod_types_.push_back(readRodType(f, name));
}

/// A rod and its two end points NAME.A and NAME.B, which lines attach to.
void FarmBuilder::addRod(RodDef d, const std::string& name) {
  const auto t = rod_type_index_.find(d.type);
  if (t == rod_type_index_.end()) {
    std::string list;
    for (const auto& [n, i] : rod_type_index_) list += (list.empty() ? "" : ", ") + n;
    d.where["type"].fail("unknown rod type '" + d.type + "'; allowed: " +
                         (list.empty() ? "(no rod_types defined)" : list));
  }
  d.rod.type = rod_types_[t->second];
  d.rod.name = name;
  if (d.rod.segments == 0) {
    // A joint: one free point NAME, which NAME.A and NAME.B both name (the side each line
    // attaches on sets how it bends through it). Its mass is its lines' end nodes'.
    model::Point p;
    p.name = name;
    p.kind = PointKind::Free;
    p.position = d.rod.end_a;
    p.joint = true;
    const int j = addPoint(p, d.where);
    for (const bool end_b : {false, true}) {
      const std::string end = name + (end_b ? ".B" : ".A");
      if (point_index_.count(end)) d.where.fail("a point named '" + end + "' exists already");
      point_index_[end] = j;
      joint_side_[end] = end_b ? 1 : -1;
    }
    return;
  }
  const int r = static_cast<int>(spec_.rods.size());
  spec_.rods.push_back(d.rod);
  for (const bool end_b : {false, true}) {
    model::Point p;
    p.name = name + (end_b ? ".B" : ".A");
    p.kind = PointKind::Rod;
    p.rod = r;
    p.rod_end_b = end_b;
    addPoint(p, d.where);
  }
}

/// A farm-level body: free (its own 6 DOFs) unless its `motion` holds it fixed, moves it
/// on a path or leaves it to a coupled code; then it is a platform its points and rods ride.
void FarmBuilder::addBody(const Field& f, const std::string& name, const std::string& base_dir) {
  if (body_index_.count(name) || prescribed_index_.count(name))
    f.fail("a body named '" + name + "' exists already");
  if (f.has("motion") && f["motion"].text("type", "") != "free") {
    // Held, moved or coupled: a platform its points and rods ride, of the farm-level keys
    // alone (the key table's "farm level" rows: pose and motion).
    const keys::Section& k = keys::section("bodies.NAME");
    std::set<std::string> pose;
    for (const keys::Key& key : k.keys)
      if (key.applies == "farm level") pose.insert(key.name);
    f.expectMap(pose);
    model::Platform pf;
    pf.name = name;
    pf.origin = keys::readVector3(f, k["position"]);
    if (f.has("orientation")) {
      const Vec3 rpy = keys::readVector3(f, k["orientation"]);
      if (rpy.x() != 0.0 || rpy.y() != 0.0)
        f["orientation"].fail("a body on a prescribed motion starts level: give its yaw only, [0, 0, yaw]");
      pf.heading = deg2rad(rpy.z());
    }
    pf.motion = readMotion(f["motion"], base_dir);
    prescribed_index_[name] = static_cast<int>(spec_.platforms.size());
    spec_.platforms.push_back(pf);
    return;
  }
  if (f.has("motion")) f["motion"].expectMap({"type"});  // free: nothing but its type
  model::Body b = readBody(f, name, true, base_dir);
  if (f.has("pin")) {
    const Field pin = f["pin"];
    const auto it = prescribed_index_.find(pin.text());
    if (it == prescribed_index_.end()) {
      std::string list;
      for (const auto& [n, i] : prescribed_index_) list += (list.empty() ? "" : ", ") + n;
      pin.fail("'" + pin.text() + "' names no body on a prescribed motion defined before this one; allowed: " +
               (list.empty() ? "(none)" : list));
    }
    const model::Platform& pf = spec_.platforms[it->second];
    b.pin_platform = it->second;
    b.pin_local = rotationRPY(0.0, 0.0, pf.heading).transpose() * (b.position - pf.origin);
  }
  addBody(b);
}

/// The body `where` names: a free body's index, or (in *platform) the platform a body on a
/// prescribed motion became.
int FarmBuilder::bodyOrPlatform(const Field& where, int* platform) const {
  *platform = -1;
  const auto it = prescribed_index_.find(where.text());
  if (it != prescribed_index_.end()) {
    *platform = it->second;
    return -1;
  }
  return bodyIndex(where);
}

int FarmBuilder::addBody(const model::Body& b) {
  body_index_[b.name] = static_cast<int>(spec_.bodies.size());
  spec_.bodies.push_back(b);
  return body_index_[b.name];
}

int FarmBuilder::bodyIndex(const Field& where) const {
  const auto it = body_index_.find(where.text());
  if (it == body_index_.end()) {
    std::string list;
    for (const auto& [n, i] : body_index_) list += (list.empty() ? "" : ", ") + n;
    where.fail("'" + where.text() + "' names no body; allowed: " + (list.empty() ? "(no bodies defined)" : list));
  }
  return it->second;
}

int FarmBuilder::addPoint(const model::Point& p, const Field& where) {
  if (point_index_.count(p.name)) where.fail("a point named '" + p.name + "' exists already");
  point_index_[p.name] = static_cast<int>(spec_.points.size());
  spec_.points.push_back(p);
  return point_index_[p.name];
}

void FarmBuilder::addLine(LineDef d, const std::string& prefix) {
  const std::string name = prefix + d.name;
  if (line_index_.count(name)) d.where.fail("a line named '" + name + "' exists already");
  line_index_[name] = static_cast<int>(spec_.lines.size());
  LineSpec ls;
  ls.name = name;
  ls.length = d.length;
  ls.segments = d.segments;
  const auto t = type_index_.find(d.type);
  if (t == type_index_.end()) {
    std::string list;
    for (const auto& [n, i] : type_index_) list += (list.empty() ? "" : ", ") + n;
    d.at("type").fail("unknown line type '" + d.type + "'; allowed: " +
                         (list.empty() ? "(no line_types defined)" : list));
  }
  ls.type = t->second;
  ls.end_a = resolve(d.at("end_a"), d.end_a, prefix + d.end_a);
  ls.end_b = resolve(d.at("end_b"), d.end_b, prefix + d.end_b);
  for (const bool b : {false, true}) {  // at a joint: which of its ends (FarmBuilder::addRod)
    const auto side = joint_side_.find(prefix + (b ? d.end_b : d.end_a));
    if (side != joint_side_.end()) (b ? ls.joint_side_b : ls.joint_side_a) = side->second;
  }
  if (ls.end_a == ls.end_b) d.at("end_b").fail("end_a and end_b are the same point");
  ls.rod_ends_pinned = d.rod_ends_pinned;
  for (const char* key : {"initial_largest_mean_tension", "initial_mean_tension"})
    if (!d.generated && d.where.has(key) && !spec_.line_types[ls.type].syrope())
      d.at(key).fail("only a Syrope rope (a line type with `working_curve`) has a history; line type '" + d.type +
                     "' has none");
  ls.rope_tmax0 = d.rope_tmax0, ls.rope_tmean0 = d.rope_tmean0;
  ls.length_rate = d.length_rate;
  if (spec_.line_types[ls.type].syrope()) {
    // Every curve the rope can be on from its history on must be softer than its dynamic branch.
    const char* what = "";
    const double at = model::SyropeCurves(spec_.line_types[ls.type]).firstStiffPlace(ls.rope_tmax0, &what);
    if (at >= 0.0)
      (d.generated || !d.where.has("initial_largest_mean_tension") ? d.at("type") : d.at("initial_largest_mean_tension"))
          .fail("line type '" + d.type + "': " + what + " " + keys::num(at) + " N is as stiff as the dynamic "
                "branch (EA_dynamic + EA_dynamic_slope x T) somewhere: the static branch's strain would not tell its "
                "tension. Every curve a segment can be on, those of Tmax >= initial_largest_mean_tension (" +
                keys::num(ls.rope_tmax0) + " N), must be softer; a larger initial_largest_mean_tension, a larger "
                "EA_dynamic or a softer working curve (unloaded_fraction, curvature) is allowed");
  }
  spec_.lines.push_back(ls);
}

int FarmBuilder::resolve(const Field& where, const std::string& written, const std::string& name) const {
  const auto it = point_index_.find(name);
  if (it == point_index_.end())
    where.fail("'" + written + "' names no point; use a farm-level point name or "
               "PLATFORM.POINT for a point of a placed template (e.g. T1.F1)");
  return it->second;
}

/// Two dormant free points for every line whose type has a breaking strength: where its
/// ends go when it breaks (named after the line).
void FarmBuilder::addBreakPoints() {
  for (system::LineSpec& ls : spec_.lines) {
    if (!(spec_.line_types[ls.type].breaking_strength > 0.0)) continue;
    for (int j = 1; j <= 2; ++j) {
      model::Point p;
      p.name = "break" + std::to_string(j) + "@" + ls.name;
      p.kind = PointKind::Free;
      p.dormant = true;
      point_index_[p.name] = static_cast<int>(spec_.points.size());
      spec_.points.push_back(p);
      ls.break_points.push_back(point_index_[p.name]);
    }
  }
}

/// A failure definition; `prefix` is "T3." inside a placed template, "" at the farm level.
void FarmBuilder::addFailure(const Field& f, const std::string& prefix) {
  // Keys and ranges: the key table (io/Keys.cpp).
  const keys::Section& failure_keys = keys::section("failures[]");
  f.expectMap(failure_keys.names());
  system::FailureSpec fs;
  fs.point = resolve(f["point"], f["point"].text(), prefix + f["point"].text());
  if (!f.has("time") && !f.has("tension"))
    f.fail("a failure needs a trigger: 'time' [s], 'tension' [N], or both (whichever comes first)");
  fs.time = f.number("time", fs.time, failure_keys["time"].range);
  fs.tension = f.number("tension", fs.tension, failure_keys["tension"].range);
  fs.joined = f.boolean("joined", failure_keys["joined"].fallback != 0.0);
  for (const Field& lf : f["lines"].items()) {
    const std::string name = prefix + lf.text();
    const auto it = line_index_.find(name);
    if (it == line_index_.end()) lf.fail("'" + lf.text() + "' names no line");
    const auto& ls = spec_.lines[it->second];
    if (ls.end_a != fs.point && ls.end_b != fs.point)
      lf.fail("line '" + name + "' is not attached to point '" + spec_.points[fs.point].name + "'");
    for (int k : fs.lines)
      if (k == it->second) lf.fail("line '" + name + "' is listed twice");
    fs.lines.push_back(it->second);
  }
  if (fs.lines.empty()) f["lines"].fail("a failure needs at least one line");
  // The new free points, dormant until the failure happens: named after the failure's number
  // and point (and line, when the lines part).
  const int number = static_cast<int>(spec_.failures.size()) + 1;
  const std::string base = "fail" + std::to_string(number) + "@" + spec_.points[fs.point].name;
  const int count = fs.joined ? 1 : static_cast<int>(fs.lines.size());
  for (int j = 0; j < count; ++j) {
    model::Point p;
    p.name = fs.joined ? base : base + "/" + spec_.lines[fs.lines[j]].name;
    p.kind = PointKind::Free;
    p.dormant = true;
    fs.new_points.push_back(addPoint(p, f));
  }
  spec_.failures.push_back(fs);
}

void buildFarm(const Field& root, const std::vector<Field>& sources, const std::string& base_dir, FarmSpec& spec) {
  FarmBuilder b(spec);
  std::map<std::string, TemplateDef> templates;
  for (const Field& src : sources) {
    if (src.has("line_types")) {
      const Field lt = src["line_types"];
      for (const std::string& key : lt.mapKeys()) b.addLineType(lt[key], objectName(lt[key], key));
    }
    if (src.has("rod_types")) {
      const Field rt = src["rod_types"];
      for (const std::string& key : rt.mapKeys()) b.addRodType(rt[key], objectName(rt[key], key));
    }
  }
  // Templates, each after the one it extends (`extends: NAME`, from any file read).
  std::map<std::string, Field> template_fields;
  for (const Field& src : sources) {
    if (!src.has("templates")) continue;
    const Field ts = src["templates"];
    for (const std::string& key : ts.mapKeys()) {
      if (template_fields.count(key)) ts[key].fail("template '" + key + "' is defined twice");
      template_fields.emplace(key, ts[key]);
    }
  }
  std::vector<std::string> resolving;  // the chain of `extends` being followed
  std::function<const TemplateDef&(const std::string&)> resolve = [&](const std::string& key) -> const TemplateDef& {
    if (const auto done = templates.find(key); done != templates.end()) return done->second;
    const Field& f = template_fields.at(key);
    const TemplateDef* base = nullptr;
    if (f.isMap() && f.has("extends")) {
      const Field e = f["extends"];
      const std::string parent = e.text();
      if (!template_fields.count(parent)) {
        std::string list;
        for (const auto& [name, unused] : template_fields) list += (list.empty() ? "" : ", ") + name;
        e.fail("template '" + key + "' extends '" + parent + "', which is not a template; allowed: " + list);
      }
      if (std::find(resolving.begin(), resolving.end(), parent) != resolving.end() || parent == key) {
        std::string chain;
        for (const std::string& n : resolving) chain += n + " -> ";
        e.fail("templates extend each other in a circle: " + chain + key + " -> " + parent);
      }
      resolving.push_back(key);
      base = &resolve(parent);
      resolving.pop_back();
    }
    return templates.emplace(key, readTemplate(f, objectName(f, key), base_dir, base)).first->second;
  };
  for (const auto& [key, unused] : template_fields) resolve(key);

  // `template: NAME` or `template: [PLATFORM_TYPE, MOORING_PATTERN, ...]`; the motion comes
  // from the one template that declares it, unless the placement gives its own.
  auto findTemplates = [&](const Field& f, std::string* motion_owner) {
    std::vector<Field> names = f.isSequence() ? f.items() : std::vector<Field>{f};
    if (names.empty()) f.fail("an empty list of templates");
    std::vector<const TemplateDef*> out;
    for (const Field& n : names) {
      const auto it = templates.find(n.text());
      if (it == templates.end()) {
        std::string list;
        for (const auto& [name, t] : templates) list += (list.empty() ? "" : ", ") + name;
        n.fail("unknown template '" + n.text() + "'; allowed: " + (list.empty() ? "(no templates defined)" : list));
      }
      if (it->second.has_motion) {
        if (!motion_owner->empty())
          n.fail("templates '" + *motion_owner + "' and '" + it->first +
                 "' both give a motion; give it in one of them or in the placement");
        *motion_owner = it->first;
      }
      out.push_back(&it->second);
    }
    return out;
  };
  auto motionOf = [&](const Field& placement, const std::vector<const TemplateDef*>& ts) {
    if (placement.has("motion")) return readMotion(placement["motion"], base_dir);
    for (const TemplateDef* t : ts)
      if (t->has_motion) return t->motion;
    return model::Motion{};
  };

  if (root.has("layout")) {
    // Keys and ranges: the key table (io/Keys.cpp), a placement's and a grid's.
    const keys::Section& placement_keys = keys::section("layout[]");
    const keys::Section& grid_keys = keys::section("layout[].grid");
    for (const Field& entry : root["layout"].items()) {
      if (entry.has("grid")) {
        entry.expectMap({"grid"});
        const Field g = entry["grid"];
        g.expectMap(grid_keys.names());
        std::string owner;
        const auto ts = findTemplates(g["template"], &owner);
        const int rows = keys::readInteger(g, grid_keys["rows"], static_cast<int>(grid_keys["rows"].fallback));
        const int cols = keys::readInteger(g, grid_keys["columns"], static_cast<int>(grid_keys["columns"].fallback));
        if (static_cast<long long>(rows) * cols > kMaxPlatforms)
          g.fail("rows x columns = " + std::to_string(static_cast<long long>(rows) * cols) + " platforms; a farm holds at most " +
                 std::to_string(kMaxPlatforms));
        const auto spacing = g["spacing"].numbers(2, positive("m"));
        std::vector<double> grid_origin{0.0, 0.0};
        if (g.has("origin")) grid_origin = g["origin"].numbers(2, any("m"));
        const double heading = deg2rad(g.number("heading", 0.0, grid_keys["heading"].range));
        const std::string prefix = objectName(g, g.text("prefix", grid_keys["prefix"].default_text));
        const model::Motion motion = motionOf(g, ts);
        int n = 0;
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c)
            b.place({prefix + std::to_string(++n), ts,
                     Vec3(grid_origin[0] + c * spacing[0], grid_origin[1] + r * spacing[1], 0.0), heading,
                     motion, g.has("motion")});
      } else {
        entry.expectMap(placement_keys.names());
        std::string owner;
        const auto ts = findTemplates(entry["template"], &owner);
        const std::string name = objectName(entry["name"], entry["name"].text());
        const auto pos = entry.has("position") ? entry["position"].numbers(2, any("m"))
                                               : std::vector<double>{0.0, 0.0};
        const double heading = deg2rad(entry.number("heading", 0.0, placement_keys["heading"].range));
        b.place({name, ts, Vec3(pos[0], pos[1], 0.0), heading, motionOf(entry, ts), entry.has("motion")});
      }
    }
  }
  if (root.has("bodies")) {
    const Field bs = root["bodies"];
    for (const std::string& key : bs.mapKeys()) b.addBody(bs[key], objectName(bs[key], key), base_dir);
  }
  if (root.has("rods")) {
    const Field rs = root["rods"];
    for (const std::string& key : rs.mapKeys()) {
      RodDef d = readRod(rs[key], objectName(rs[key], key), false);
      if (!d.body.empty()) {
        d.rod.body = b.bodyOrPlatform(rs[key]["body"], &d.rod.platform);
        if (d.rod.platform >= 0 && d.rod.kind == model::RodKind::Body) d.rod.kind = model::RodKind::Coupled;
      }
      b.addRod(d, d.rod.name);
    }
  }
  if (root.has("points")) {
    const Field pts = root["points"];
    for (const std::string& key : pts.mapKeys()) {
      PointDef d = readPoint(pts[key], objectName(pts[key], key), false);
      if (d.point.kind == PointKind::Body) {
        d.point.body = b.bodyOrPlatform(pts[key]["body"], &d.point.platform);
        if (d.point.platform >= 0) d.point.kind = PointKind::Coupled;
      }
      b.addPoint(d.point, d.where);
    }
  }
  if (root.has("shared_lines")) {
    auto findTemplate = [&](const Field& n) -> const TemplateDef* {
      const auto it = templates.find(n.text());
      if (it != templates.end()) return &it->second;
      std::string list;
      for (const auto& [name, t] : templates) list += (list.empty() ? "" : ", ") + name;
      n.fail("unknown template '" + n.text() + "'; allowed: " + (list.empty() ? "(no templates defined)" : list));
    };
    const Field sl = root["shared_lines"];
    for (const std::string& key : sl.mapKeys()) b.addSharedLine(sl[key], objectName(sl[key], key), findTemplate);
  }
  if (root.has("lines")) {
    const Field ls = root["lines"];
    for (const std::string& key : ls.mapKeys()) b.addLine(readLine(ls[key], objectName(ls[key], key)), "");
  }
  if (root.has("failures"))
    for (const Field& f : root["failures"].items()) b.addFailure(f, "");
  if (root.has("breaking")) {
    const Field br = root["breaking"];
    const keys::Section& k = keys::section("breaking");
    br.expectMap(k.names());
    spec.breaking.enabled = br.boolean("enabled", spec.breaking.enabled);
    keys::readBound(br, k, spec.breaking);  // scale
  }
  if (spec.breaking.enabled) {
    // A break splits a line in two: which piece the winch would pay out is not defined.
    for (const system::LineSpec& l : spec.lines)
      if (l.length_rate != 0.0 && spec.line_types[l.type].breaking_strength > 0.0) {
        const std::string text = "line " + l.name + " has a length_rate and can break (breaking.enabled, line type '" +
                                 spec.line_types[l.type].name + "' with a breaking_strength): a line whose length "
                                 "changes cannot break; allowed: one or the other";
        if (root.has("lines") && root["lines"].has(l.name) && root["lines"][l.name].has("length_rate"))
          root["lines"][l.name]["length_rate"].fail(text);
        root["breaking"].fail(text);
      }
    b.addBreakPoints();
  }
  if (spec.platforms.size() + spec.bodies.size() > static_cast<std::size_t>(kMaxPlatforms))
    root["layout"].fail(std::to_string(spec.platforms.size() + spec.bodies.size()) +
                        " platforms and bodies; a farm holds at most " + std::to_string(kMaxPlatforms));
  long long nodes = 0;
  for (const auto& l : spec.lines) nodes += l.segments + 1;
  if (nodes > kMaxNodes)
    root.fail(std::to_string(nodes) + " line nodes in all; a farm holds at most " + std::to_string(kMaxNodes) +
              " (fewer segments, or the farm split into batch cases)");
  // Points alone may ride on a platform (a coupled host's geometry, its points' positions
  // recorded); a farm without them either has nothing to model.
  if (spec.lines.empty() && spec.rods.empty() && spec.bodies.empty() && spec.points.empty())
    root.fail("the farm has no lines, rods, bodies or points: nothing to model; add 'lines' at the top level or in a "
              "placed template");
}

}  // namespace moorfarm::io::farm
