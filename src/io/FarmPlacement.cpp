// Placements (a template's points, rods, lines and failures at a platform's place and heading)
// and shared lines (their sections and what they meet, laid out between their ends): the farm
// builder's (io/FarmBuilder.hpp).
#include <cmath>
#include <set>

#include "io/FarmBuilder.hpp"
#include "io/Keys.hpp"

namespace moorfarm::io::farm {

using model::PointKind;

void FarmBuilder::place(const Placement& pl) {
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
Vec3 FarmBuilder::restPosition(int p) const {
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
void FarmBuilder::addSharedLine(const Field& f, const std::string& name,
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
      keys::readBound(it, entry_keys, p);  // mass, volume, CdA, Ca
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
}  // namespace moorfarm::io::farm
