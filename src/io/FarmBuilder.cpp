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
#include "io/FarmParts.hpp"
#include "io/Keys.hpp"
#include "solve/Integrator.hpp"

namespace moorfarm::io::farm {

using model::PointKind;
using system::FarmSpec;
using system::LineSpec;

namespace {

/// One platform: a name, the templates it is made of (a platform type and a mooring pattern,
/// say, or one template holding both), where it stands and how it moves.
struct Placement {
  std::string name;
  std::vector<const TemplateDef*> templates;
  Vec3 origin;  // z is 0 for a platform; a body a shared line carries is placed at its depth
  double heading;
  model::Motion motion;
  bool motion_given = false;  // the placement prescribes a motion: even a floating template follows it
  bool platform = true;       // false: a body a shared line carries (not counted as a platform)
};

class FarmBuilder {
 public:
  FarmBuilder(FarmSpec& spec) : spec_(spec) {}

  void addLineType(const Field& f, const std::string& name) {
    if (type_index_.count(name)) f.fail("line type '" + name + "' is defined twice");
    type_index_[name] = static_cast<int>(spec_.line_types.size());
    spec_.line_types.push_back(readLineType(f, name));
  }

  void addRodType(const Field& f, const std::string& name) {
    if (rod_type_index_.count(name)) f.fail("rod type '" + name + "' is defined twice");
    rod_type_index_[name] = static_cast<int>(rod_types_.size());
    rod_types_.push_back(readRodType(f, name));
  }

  /// A rod and its two end points NAME.A and NAME.B, which lines attach to.
  void addRod(RodDef d, const std::string& name) {
    const auto t = rod_type_index_.find(d.type);
    if (t == rod_type_index_.end()) {
      std::string list;
      for (const auto& [n, i] : rod_type_index_) list += (list.empty() ? "" : ", ") + n;
      d.where["type"].fail("unknown rod type '" + d.type + "'; allowed: " +
                           (list.empty() ? "(no rod_types defined)" : list));
    }
    d.rod.type = rod_types_[t->second];
    d.rod.name = name;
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
  void addBody(const Field& f, const std::string& name, const std::string& base_dir) {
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
    addBody(readBody(f, name, true, base_dir));
  }

  /// The body `where` names: a free body's index, or (in *platform) the platform a body on a
  /// prescribed motion became.
  int bodyOrPlatform(const Field& where, int* platform) const {
    *platform = -1;
    const auto it = prescribed_index_.find(where.text());
    if (it != prescribed_index_.end()) {
      *platform = it->second;
      return -1;
    }
    return bodyIndex(where);
  }
  int addBody(const model::Body& b) {
    body_index_[b.name] = static_cast<int>(spec_.bodies.size());
    spec_.bodies.push_back(b);
    return body_index_[b.name];
  }

  int bodyIndex(const Field& where) const {
    const auto it = body_index_.find(where.text());
    if (it == body_index_.end()) {
      std::string list;
      for (const auto& [n, i] : body_index_) list += (list.empty() ? "" : ", ") + n;
      where.fail("'" + where.text() + "' names no body; allowed: " + (list.empty() ? "(no bodies defined)" : list));
    }
    return it->second;
  }

  int addPoint(const model::Point& p, const Field& where) {
    if (point_index_.count(p.name)) where.fail("a point named '" + p.name + "' exists already");
    point_index_[p.name] = static_cast<int>(spec_.points.size());
    spec_.points.push_back(p);
    return point_index_[p.name];
  }

  void addLine(LineDef d, const std::string& prefix) {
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
    if (ls.end_a == ls.end_b) d.at("end_b").fail("end_a and end_b are the same point");
    ls.rod_ends_pinned = d.rod_ends_pinned;
    spec_.lines.push_back(ls);
  }

  int resolve(const Field& where, const std::string& written, const std::string& name) const {
    const auto it = point_index_.find(name);
    if (it == point_index_.end())
      where.fail("'" + written + "' names no point; use a farm-level point name or "
                 "PLATFORM.POINT for a point of a placed template (e.g. T1.F1)");
    return it->second;
  }

  void place(const Placement& pl) {
    // A floating platform is a free Body at the placement; a prescribed one a Platform.
    const TemplateDef* floating = nullptr;
    for (const TemplateDef* t : pl.templates)
      if (t->floating) floating = t;
    int pidx = -1, bidx = -1;
    if (floating && !pl.motion_given) {
      model::Body b = floating->body;
      b.name = pl.name;
      b.position = b.rest_position = pl.origin;
      b.orientation = b.rest_orientation = Vec3(0.0, 0.0, pl.heading);
      bidx = addBody(b);
      if (pl.platform) ++spec_.floating_platforms;
    } else {
      model::Platform platform;
      platform.name = pl.name;
      platform.origin = pl.origin;
      platform.heading = pl.heading;
      platform.motion = pl.motion;
      pidx = static_cast<int>(spec_.platforms.size());
      spec_.platforms.push_back(platform);
    }
    const Mat3 rz = rotationRPY(0.0, 0.0, pl.heading);
    const Vec3 ground(pl.origin.x(), pl.origin.y(), 0.0);  // anchors and free points keep their own z
    std::set<std::string> local;
    std::string template_names;
    for (const TemplateDef* t : pl.templates) {
      template_names += (template_names.empty() ? "'" : ", '") + t->name + "'";
      for (const PointDef& d : t->points) {
        model::Point p = d.point;
        local.insert(p.name);
        p.name = pl.name + "." + p.name;
        if (p.kind == PointKind::Coupled && bidx >= 0) {
          p.kind = PointKind::Body;  // fairleads of a floating platform ride on its body
          p.body = bidx;
        } else if (p.kind == PointKind::Coupled) {
          p.platform = pidx;
        } else {
          // Anchors and free points: x, y relative to the placement, turned with its heading;
          // z stays absolute (depth below the mean water line).
          const Vec3 offset(p.position.x(), p.position.y(), 0.0);
          p.position = ground + rz * offset + Vec3(0.0, 0.0, p.position.z());
        }
        addPoint(p, d.where);
      }
      for (RodDef d : t->rods) {
        local.insert(d.rod.name + ".A");
        local.insert(d.rod.name + ".B");
        using model::RodKind;
        if (d.rod.kind == RodKind::Coupled || d.rod.kind == RodKind::Pinned) {
          // Held by the platform: by its body if it floats (rigidly or pinned), else by it.
          if (bidx >= 0) {
            d.rod.body = bidx;
            if (d.rod.kind == RodKind::Coupled) d.rod.kind = RodKind::Body;
          } else {
            d.rod.platform = pidx;
          }
        } else {
          // Fixed and free rods: placed like anchors (x, y turned and moved, z absolute).
          for (Vec3* e : {&d.rod.end_a, &d.rod.end_b})
            *e = ground + rz * Vec3(e->x(), e->y(), 0.0) + Vec3(0.0, 0.0, e->z());
        }
        addRod(d, pl.name + "." + d.rod.name);
      }
    }
    for (const TemplateDef* t : pl.templates) {
      for (const LineDef& d : t->lines) {
        for (const char* end : {"end_a", "end_b"}) {
          const std::string ref = std::string(end) == "end_a" ? d.end_a : d.end_b;
          if (local.count(ref)) continue;
          std::string list;
          for (const auto& n : local) list += (list.empty() ? "" : ", ") + n;
          d.at(end).fail("'" + ref + "' is not a point of template " + template_names +
                            " (placed as " + pl.name + "); allowed: " +
                            (list.empty() ? "(no points defined)" : list));
        }
        addLine(d, pl.name + ".");
      }
    }
    for (const TemplateDef* t : pl.templates)
      for (const Field& f : t->failures) addFailure(f, pl.name + ".");
  }

  /// Where point p stands at rest, in the farm's frame [m]: the ends a shared line's pieces
  /// are first laid out between (statics then finds where they hang).
  Vec3 restPosition(int p) const {
    const model::Point& pt = spec_.points[p];
    auto onBody = [&](int body, const Vec3& local) {
      const model::Body& b = spec_.bodies[body];
      return Vec3(b.position + rotationRPY(b.orientation.x(), b.orientation.y(), b.orientation.z()) * local);
    };
    auto onPlatform = [&](int k, const Vec3& local) {
      const model::Pose pose = spec_.platforms[k].pose(0.0);
      return Vec3(pose.position + pose.rotation * local);
    };
    switch (pt.kind) {
      case PointKind::Body: return onBody(pt.body, pt.position);
      case PointKind::Coupled: return onPlatform(pt.platform, pt.position);
      case PointKind::Rod: {
        const model::Rod& r = spec_.rods[pt.rod];
        const Vec3 end = pt.rod_end_b ? r.end_b : r.end_a;
        if (r.body >= 0) return onBody(r.body, end);
        if (r.platform >= 0) return onPlatform(r.platform, end);
        return end;
      }
      default: return pt.position;
    }
  }

  /// A shared line (`shared_lines.NAME`, farm/README.md): sections of line from `from` to `to`
  /// and, between each two, what they meet at: a free connection or buoy (`point`), a body
  /// placed from a template (`template`), or a free rod whose ends the two sections hold
  /// (`rod`). Each is laid on the straight line between the ends at its share of the length
  /// (at its own `z` if given); the static solve finds where it hangs.
  void addSharedLine(const Field& f, const std::string& name,
                     const std::function<const TemplateDef*(const Field&)>& findTemplate) {
    // Keys, each entry's by its kind, ranges and defaults: the key table (io/Keys.cpp).
    const keys::Section& line_keys = keys::section("shared_lines.NAME");
    const keys::Section& entry_keys = keys::section("shared_lines.NAME.along[]");
    f.expectMap(line_keys.names());
    const int from = resolve(f["from"], f["from"].text(), f["from"].text());
    const int to = resolve(f["to"], f["to"].text(), f["to"].text());
    if (from == to) f["to"].fail("a shared line needs 'to' apart from 'from'");
    const std::string shared_type = f.text("type", "");
    const double segment_length = f.number("segment_length", line_keys["segment_length"].fallback, line_keys["segment_length"].range);
    const Field along = f["along"];
    const std::vector<Field> items = along.items();
    if (items.size() % 2 == 0)
      along.fail("a shared line runs section, what it meets, section, ..., section: an odd number of entries (" +
                 std::to_string(items.size()) + " given)");
    // What each entry is, and the length it takes along the line.
    std::vector<double> lengths(items.size(), 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Field& it = items[i];
      if (i % 2 == 0) {
        it.expectMap(entry_keys.names({"section"}));
        lengths[i] = keys::read(it, entry_keys["length"], 0.0);
        if (!it.has("type") && shared_type.empty())
          it.fail("a section needs its line 'type', or give 'type' for the whole shared line");
      } else {
        int kinds = 0;
        for (const char* k : {"point", "template", "rod"}) kinds += it.has(k) ? 1 : 0;
        if (kinds != 1)
          it.fail("between two sections give one of 'point: NAME' (a free connection or buoy), "
                  "'template: NAME' (a body from a template) or 'rod: ROD_TYPE' (a free rod)");
        for (const char* kind : {"point", "template", "rod"})
          if (it.has(kind)) it.expectMap(entry_keys.names({kind}));
        if (it.has("rod")) lengths[i] = keys::read(it, entry_keys["length"], 0.0);
      }
      total += lengths[i];
    }
    const Vec3 ra = restPosition(from), rb = restPosition(to);
    Vec3 dir(rb.x() - ra.x(), rb.y() - ra.y(), 0.0);
    dir = dir.norm() > 0.0 ? Vec3(dir / dir.norm()) : Vec3(1.0, 0.0, 0.0);  // a vertical line: laid along x
    const double heading = std::atan2(dir.y(), dir.x());
    // The node entries, then the sections between them (a section's ends are the nodes' points).
    std::vector<std::string> in_point(items.size()), out_point(items.size());
    double run = 0.0;  // length along the line before entry i
    for (std::size_t i = 0; i < items.size(); run += lengths[i], ++i) {
      if (i % 2 == 0) continue;
      const Field& it = items[i];
      const double share = (run + 0.5 * lengths[i]) / total;
      Vec3 at = ra + share * (rb - ra);
      if (it.has("z")) at.z() = it.number("z", 0.0, entry_keys["z"].range);
      if (it.has("point")) {
        model::Point p;
        p.name = objectName(it["point"], it["point"].text());
        p.kind = PointKind::Free;
        p.position = at;
        for (auto [key, value] : {std::pair{"mass", &p.mass}, {"volume", &p.volume}, {"CdA", &p.CdA}, {"Ca", &p.Ca}})
          *value = keys::read(it, entry_keys[key], entry_keys[key].fallback);
        addPoint(p, it["point"]);
        in_point[i] = out_point[i] = p.name;
      } else if (it.has("rod")) {
        const std::string rod_name = objectName(it["name"], it["name"].text());
        if (!rod_type_index_.count(it["rod"].text())) {
          std::string list;
          for (const auto& [n, k] : rod_type_index_) list += (list.empty() ? "" : ", ") + n;
          it["rod"].fail("unknown rod type '" + it["rod"].text() + "'; allowed: " +
                         (list.empty() ? "(no rod_types defined)" : list));
        }
        RodDef d{{}, it["rod"].text(), "", it};
        d.rod.kind = model::RodKind::Free;
        d.rod.end_a = at - 0.5 * lengths[i] * dir;  // along the line: the section before holds A
        d.rod.end_b = at + 0.5 * lengths[i] * dir;
        d.rod.segments = keys::readInteger(it, keys::section("rods.NAME")["segments"], 1);  // a rod's bounds
        addRod(d, rod_name);
        in_point[i] = rod_name + ".A", out_point[i] = rod_name + ".B";
      } else {
        const TemplateDef* t = findTemplate(it["template"]);
        if (!t->floating)
          it["template"].fail("template '" + t->name + "' is not a body: a shared line carries templates with "
                              "motion {type: free} and a 'body'");
        const std::string body_name = objectName(it["name"], it["name"].text());
        std::string list;
        for (const PointDef& d : t->points) list += (list.empty() ? "" : ", ") + d.point.name;
        auto templatePoint = [&](const Field& w) {
          for (const PointDef& d : t->points)
            if (d.point.name == w.text()) return body_name + "." + w.text();
          w.fail("'" + w.text() + "' is not a point of template '" + t->name + "'; allowed: " +
                 (list.empty() ? "(no points defined)" : list));
        };
        if (it.has("attach")) {
          const Field a = it["attach"];
          const std::vector<Field> two = a.isSequence() ? a.items() : std::vector<Field>{a, a};
          if (two.size() != 2) a.fail("give one point, or two: [POINT_BEFORE, POINT_AFTER]");
          in_point[i] = templatePoint(two[0]), out_point[i] = templatePoint(two[1]);
        } else {
          if (t->points.size() != 1)
            it.fail("give 'attach: POINT' (or [POINT_BEFORE, POINT_AFTER]): the point of template '" + t->name +
                    "' the sections attach to; allowed: " + (list.empty() ? "(no points defined)" : list));
          in_point[i] = out_point[i] = body_name + "." + t->points[0].point.name;
        }
        Placement pl{body_name, {t}, at, heading, model::Motion{}, false, false};
        place(pl);
      }
    }
    int section = 0;
    for (std::size_t i = 0; i < items.size(); i += 2) {
      const Field& it = items[i];
      ++section;
      const std::string line_name =
          it.has("name") ? objectName(it["name"], it["name"].text()) : name + ".L" + std::to_string(section);
      int segments = static_cast<int>(entry_keys["segments"].fallback);
      if (it.has("segments")) segments = keys::readInteger(it, entry_keys["segments"], segments);
      else if (segment_length > 0.0) segments = static_cast<int>(std::ceil(lengths[i] / segment_length - 1e-9));
      LineDef d{line_name,
                it.text("type", shared_type),
                i == 0 ? f["from"].text() : out_point[i - 1],
                i + 1 == items.size() ? f["to"].text() : in_point[i + 1],
                lengths[i],
                std::max(1, segments),
                it,
                false,
                true};
      addLine(d, "");
    }
  }

  /// Two dormant free points for every line whose type has a breaking strength: where its
  /// ends go when it breaks (named after the line).
  void addBreakPoints() {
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
  void addFailure(const Field& f, const std::string& prefix) {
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

 private:
  FarmSpec& spec_;
  std::map<std::string, int> type_index_, point_index_, body_index_;
  std::map<std::string, int> line_index_, rod_type_index_;
  std::map<std::string, int> prescribed_index_;  // farm-level bodies on a prescribed motion -> platform
  std::vector<model::RodType> rod_types_;
};

}  // namespace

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
    spec.breaking.scale = br.number("scale", spec.breaking.scale, k["scale"].range);
  }
  if (spec.breaking.enabled) b.addBreakPoints();
  if (spec.platforms.size() + spec.bodies.size() > static_cast<std::size_t>(kMaxPlatforms))
    root["layout"].fail(std::to_string(spec.platforms.size() + spec.bodies.size()) +
                        " platforms and bodies; a farm holds at most " + std::to_string(kMaxPlatforms));
  long long nodes = 0;
  for (const auto& l : spec.lines) nodes += l.segments + 1;
  if (nodes > kMaxNodes)
    root.fail(std::to_string(nodes) + " line nodes in all; a farm holds at most " + std::to_string(kMaxNodes) +
              " (fewer segments, or the farm split into batch cases)");
  if (spec.lines.empty() && spec.rods.empty() && spec.bodies.empty())
    root.fail("the farm has no lines, rods or bodies: nothing moves; add 'lines' at the top level or in a placed template");
}

}  // namespace moorfarm::io::farm
