#pragma once
// The farm builder, which turns the farm file's sections into a FarmSpec: types, templates
// placed (layout, grids) and the farm-level objects (io/FarmBuilder.cpp), placements and shared
// lines laid out between their ends (io/FarmPlacement.cpp). Private to io/.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/FarmParts.hpp"

namespace moorfarm::io::farm {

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
  explicit FarmBuilder(system::FarmSpec& spec) : spec_(spec) {}

  void addLineType(const Field& f, const std::string& name);

  void addRodType(const Field& f, const std::string& name);

  /// A rod and its two end points NAME.A and NAME.B, which lines attach to.
  void addRod(RodDef d, const std::string& name);

  /// A farm-level body: free (its own 6 DOFs) unless its `motion` holds it fixed, moves it
  /// on a path or leaves it to a coupled code; then it is a platform its points and rods ride.
  void addBody(const Field& f, const std::string& name, const std::string& base_dir);

  /// The body `where` names: a free body's index, or (in *platform) the platform a body on a
  /// prescribed motion became.
  int bodyOrPlatform(const Field& where, int* platform) const;

  int addBody(const model::Body& b);

  int bodyIndex(const Field& where) const;

  int addPoint(const model::Point& p, const Field& where);

  void addLine(LineDef d, const std::string& prefix);

  int resolve(const Field& where, const std::string& written, const std::string& name) const;

  void place(const Placement& pl);

  /// Where point p stands at rest, in the farm's frame [m]: the ends a shared line's pieces
  /// are first laid out between (statics then finds where they hang).
  Vec3 restPosition(int p) const;

  /// A shared line (`shared_lines.NAME`, farm/README.md): sections of line from `from` to `to`
  /// and, between each two, what they meet at: a free connection or buoy (`point`), a body
  /// placed from a template (`template`), or a free rod whose ends the two sections hold
  /// (`rod`). Each is laid on the straight line between the ends at its share of the length
  /// (at its own `z` if given); the static solve finds where it hangs.
  void addSharedLine(const Field& f, const std::string& name,
                     const std::function<const TemplateDef*(const Field&)>& findTemplate);

  /// Two dormant free points for every line whose type has a breaking strength: where its
  /// ends go when it breaks (named after the line).
  void addBreakPoints();

  /// A failure definition; `prefix` is "T3." inside a placed template, "" at the farm level.
  void addFailure(const Field& f, const std::string& prefix);

 private:
  system::FarmSpec& spec_;
  std::map<std::string, int> type_index_, point_index_, body_index_;
  std::map<std::string, int> joint_side_;  ///< NAME.A -> -1, NAME.B -> +1 of a joint (a rod of 0 segments)
  std::map<std::string, int> line_index_, rod_type_index_;
  std::map<std::string, int> prescribed_index_;  // farm-level bodies on a prescribed motion -> platform
  std::vector<model::RodType> rod_types_;
};

}  // namespace moorfarm::io::farm
