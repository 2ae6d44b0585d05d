// The key table's rows for the farm's objects (io/Keys.hpp): lines, points, rods, bodies (their
// rotor and external loads), templates (their motion and radial pattern), shared lines (their
// entries), failures and the layout. io/KeyTable.cpp holds the environment's, the types' and
// the run's.
#include <string>
#include <vector>

#include "io/KeyRows.hpp"
#include "model/Point.hpp"

namespace moorfarm::io::keys::row {

namespace {

/// A table in time given inline (io/FarmEnvironment.cpp, `readTimeTable`): `rows`, whose
/// meaning `doc` starts, and its alternative `file`.
Key timeRows(const char* unit, const char* allowed, const std::string& doc) {
  return typed("rows", Type::List, unit, "", allowed,
               doc + ", held beyond its ends (t strictly increasing, at least two rows)");
}
Key timeFile(int columns) {
  return typed("file", Type::Text, "", "", "a file name",
               "the same table in a text file (relative to this one; " + std::to_string(columns) +
                   " numbers a line, commas or spaces, `#` comments)");
}

/// The rows of a body: at the farm level (`bodies.NAME`, kind "farm level": its pose and
/// motion too) and a floating template's `body`.
void bodySections(std::vector<Section>& t) {
  const char* const kTable = "`{rows: [[...], ...]}` or `{file: PATH}`";
  const char* const kRequired = "required (in a template that extends another: the base's)";
  t.push_back(Section{
      "bodies.NAME",
      {
          applies(vector3("position", "m", "initial position of the reference point"), "farm level"),
          applies(within(typed("orientation", Type::Vector3, "deg", "[0, 0, 0]", "",
                               "initial roll, pitch, yaw (R = Rz Ry Rx); a body on a prescribed motion starts level: "
                               "yaw only"),
                         any("deg")),
                  "farm level"),
          applies(of(typed("motion", Type::Map, "", "free", "map",
                           "free (its own 6 DOFs), or held, moved or coupled: the motions of `templates.NAME.motion`"),
                     "templates.NAME.motion"),
                  "farm level"),
          applies(typed("pin", Type::Text, "", "none", "a body on a prescribed motion",
                        "a free body pinned: its reference point rides on that body (held, moved or coupled, defined "
                        "before it) where it starts, and it turns freely about it (3 rotational DOFs)"),
                  "farm level"),
          // Required but in a template that extends another (whose body it starts from): the
          // reader requires them, the schema cannot tell.
          derived(number("mass", "kg", nonNegative("kg"), 0.0, "",
                         "0 (or an `inertia` of zeros) when the rods (`attachment: body`) and points fixed to the body "
                         "carry its mass: a body with nothing to carry it is refused, naming it"),
                  kRequired),
          within(typed("cg", Type::Vector3, "m", "[0, 0, 0]", "", "centre of mass in the body frame, from the reference point"),
                 any("m")),
          number("volume", "m^3", nonNegative("m^3"), 0.0, "0", "displaced volume"),
          within(typed("cb", Type::Vector3, "m", "[0, 0, 0]", "",
                       "centre of buoyancy in the body frame, where the buoyancy rho g volume acts"),
                 any("m")),
          within(typed("inertia", Type::Vector3, "kg m^2", kRequired, "",
                       "principal moments about the centre of mass, body axes (zeros as `mass`)"),
                 nonNegative("kg m^2")),
          within(typed("CdA", Type::Vector3, "m^2", "[0, 0, 0]", "",
                       "quadratic drag coefficient x area along each body axis, on the reference point's velocity "
                       "relative to the current"),
                 nonNegative("m^2")),
          within(typed("Ca", Type::Vector3, "-", "[0, 0, 0]", "", "added-mass coefficient on the volume along each body axis"),
                 nonNegative("-")),
          within(typed("rotational_drag", Type::Vector3, "N m s^2/rad^2", "[0, 0, 0]", "",
                       "quadratic drag against turning about each body axis: moment -c abs(w) w"),
                 nonNegative("N m s^2/rad^2")),
          within(typed("added_inertia", Type::Vector3, "kg m^2", "[0, 0, 0]", "", "added moment of inertia about each body axis"),
                 nonNegative("kg m^2")),
          typed("external_loads", Type::List, "", "none", "list",
                "loads at points of the body, constant or tabulated in time (below); given, they replace an extended "
                "template's"),
          orNone(typed("rotor", Type::Map, "", "none", "map, or `none`",
                       "a wind turbine's rotor (below); `none` removes an extended template's")),
          within(typed("hydrostatic", Type::Matrix6, "N/m, N/rad, N m/m, N m/rad", "zero", "",
                       "restoring matrix about the reference point, global axes, for motions from the rest pose; "
                       "weight and buoyancy already act at `cg` and `cb`, so this is the water plane's part (rho g "
                       "A_wp in heave, rho g I_wp in roll and pitch)"),
                 any("N/m, N/rad, N m/m, N m/rad")),
          typed("waterplane", Type::List, "m, m, m^2", "one patch at the reference point of area hydrostatic(heave) / (rho g)",
                "1 to 10000 patches `[x, y, area]`, area > 0",
                "where the water plane is, for the waves' pressure on it: patches in the body frame at the reference "
                "point's height (e.g. one per column), each pushed up by rho g A eta, eta the elevation over it "
                "(below)"),
          within(typed("added_mass", Type::Matrix6, "kg, kg m, kg m^2", "zero", "", "constant added-mass matrix"),
                 any("kg, kg m, kg m^2")),
          within(typed("damping_linear", Type::Matrix6, "N s/m, N s/rad, N m s/m, N m s/rad", "zero",
                       "6 numbers (a diagonal) or 6 rows of 6; its symmetric part not negative",
                       "linear (radiation) damping; a full matrix couples DOFs, as a potential-flow code gives it at "
                       "one frequency; one that would add energy is refused"),
                 any("N s/m, N s/rad, N m s/m, N m s/rad")),
          within(typed("damping_quadratic", Type::Vector6, "N s^2/m^2, N m s^2/rad^2", "zero", "",
                       "per DOF, on the body's own velocity: -c abs(v) v"),
                 nonNegative("N s^2/m^2, N m s^2/rad^2")),
          orNone(typed("excitation", Type::Map, "s, N/m, deg, N/m, deg, N m/m, deg", "none (the long-wave model)",
                       std::string(kTable) + ", or `none`",
                       "first-order wave excitation from a coefficient table instead of the long-wave model: rows "
                       "`[period, surge, phase, heave, phase, pitch, phase]`, periods increasing, at least two, per "
                       "metre of wave amplitude (below); `none` goes back to the long-wave model")),
          within(typed("external", Type::Vector6, "N, N m", "zero", "", "constant force and moment about the reference point"),
                 any("N, N m")),
      }});
  t.push_back(Section{
      "bodies.NAME.rotor",
      {
          vector3("hub", "m", "the hub, in the body frame"),
          required(typed("thrust", Type::Map, "m/s, N", "", "`{rows: [[U, T], ...]}` or `{file: PATH}`, U and T >= 0",
                         "the thrust curve T(U) against hub wind speed, speeds increasing, held at the end values "
                         "outside the table; it acts at the hub along `environment.wind`'s heading")),
          boolean("relative_velocity", true,
                  "read the curve at the wind relative to the hub's motion along it, U - v_hub . n (aerodynamic "
                  "damping), or at the wind alone"),
      }});
  t.push_back(Section{
      "bodies.NAME.external_loads[]",
      {
          within(typed("at", Type::Vector3, "m", "[0, 0, 0]", "", "where the load acts, in the body frame"), any("m")),
          within(typed("force", Type::Vector3, "N", "[0, 0, 0]", "", "a constant force, global axes"), any("N")),
          within(typed("moment", Type::Vector3, "N m", "[0, 0, 0]", "", "a constant moment, global axes"), any("N m")),
          timeRows("s, N, N m", "`[[t, Fx, Fy, Fz, Mx, My, Mz], ...]`",
                   "instead of `force` and `moment`: a table piecewise linear in time"),
          timeFile(7),
      }});
}

/// The rows of a template, its motion (shared by bodies and placements) and its radial pattern.
void templateSections(std::vector<Section>& t) {
  t.push_back(Section{
      "templates.NAME",
      {
          typed("extends", Type::Text, "", "none", "a template name",
                "another template (of this file or an included one) this one starts from: its `motion` and each key "
                "of its `body` given here override the base's, `points`, `rods` and `lines` replace the base's of the "
                "same name and add the others, `failures` given replace the base's; chains are followed, a circle "
                "is an error"),
          typed("motion", Type::Map, "", "fixed", "map", "how the platform moves (below); `{type: free}` makes it float"),
          of(typed("body", Type::Map, "", "none", "map",
                   "with `motion: {type: free}`: the floating platform's body (the keys of `bodies.NAME` without "
                   "position, orientation and motion); its coupled points ride on it"),
             "bodies.NAME"),
          of(typed("failures", Type::List, "", "none", "list",
                   "failures placed with every copy of the template (names are local: `F1`, `L1`)"),
             "failures[]"),
          of(typed("points", Type::Objects, "", "none", "", "its points (`points.NAME`); `type` fixed, coupled or free"),
             "points.NAME"),
          of(typed("rods", Type::Objects, "", "none", "", "its rods (`rods.NAME`); `attachment` coupled, pinned, fixed or free"),
             "rods.NAME"),
          of(typed("lines", Type::Objects, "", "none", "",
                   "its lines (`lines.NAME`); ends name points (or rod ends `R.A`, `R.B`) of the templates placed "
                   "together with it"),
             "lines.NAME"),
          typed("radial", Type::Map, "", "none", "map",
                "a spread mooring by count and angle instead of typing its points and lines (below)"),
      }});
  const char* const kDofs = "surge, sway, heave (m), roll, pitch, yaw (deg)";
  t.push_back(Section{
      "templates.NAME.motion",
      {
          required(choice("type", {"fixed", "harmonic", "table", "tow", "coupled", "free"}, 0,
                          "`fixed`: held at its placement; `harmonic`, `table`, `tow`: moved on a path; `coupled`: "
                          "moved by a coupled code through the coupling interface (at its placement until then); "
                          "`free` (templates and farm-level bodies): floats on its body's own dynamics")),
          applies(required(within(typed("amplitude", Type::Vector6, "m, deg", "", "",
                                        std::string("dof(t) = amplitude sin(2 pi t / period + phase), for ") + kDofs),
                                  any("m, m, m, deg, deg, deg"))),
                  "harmonic"),
          applies(required(within(typed("period", Type::Vector6, "s", "", "", "0 switches a DOF off"),
                                  nonNegative("s; 0 switches a DOF off"))),
                  "harmonic"),
          applies(within(typed("phase", Type::Vector6, "deg", "zero", "", "each DOF's phase"), any("deg")), "harmonic"),
          applies(number("ramp", "s", Range{0.0, 1e6, false, false, "s; 0: none"}, 0.0, "0 (none)",
                         "every DOF times (1 - cos(pi t / ramp)) / 2 until t = ramp (rates by the product rule), so "
                         "the platform starts at rest at its placement instead of at full speed (a shock to stiff "
                         "lines)"),
                  "harmonic"),
          applies(timeRows("s, m, deg", "`[[t, surge, sway, heave, roll, pitch, yaw], ...]`", "piecewise linear in time"),
                  "table"),
          applies(timeFile(7), "table"),
          applies(within(typed("velocity", Type::Vector6, "m/s, deg/s", "zero", "",
                               std::string("dof(t) = velocity t + acceleration t^2 / 2 from the placement, for ") + kDofs),
                         any("m/s, m/s, m/s, deg/s, deg/s, deg/s")),
                  "tow"),
          applies(within(typed("acceleration", Type::Vector6, "m/s^2, deg/s^2", "zero", "", ""),
                         any("m/s^2, m/s^2, m/s^2, deg/s^2, deg/s^2, deg/s^2")),
                  "tow"),
      }});
  t.push_back(Section{
      "templates.NAME.radial",
      {
          required(integer("count", "-", 1, 1000, 0, "lines: line i (1..count) at first_angle + (i - 1) 360 / count degrees")),
          number("first_angle", "deg", any("deg"), 0.0, "0", "the first line's direction, from +x towards +y"),
          required(typed("anchor", Type::Map, "", "", "map", "the anchors A<i>: fixed points")),
          typed("fairlead", Type::Map, "", "the platform's", "map",
                "the fairleads F<i>: coupled points at a radius; without it, the points F<i> of the platform template "
                "placed with it"),
          required(typed("line", Type::Map, "", "", "map", "the lines L<i>, from A<i> to F<i>")),
          typed("names", Type::Map, "", "A, F, L", "map", "the prefixes of the anchors', fairleads' and lines' names"),
      }});
  t.push_back(Section{
      "templates.NAME.radial.anchor",
      {
          required(number("radius", "m", positive("m"), 0.0, "", "from the reference point")),
          required(number("z", "m", any("m"), 0.0, "", "absolute")),
      }});
  t.push_back(Section{
      "templates.NAME.radial.fairlead",
      {
          required(number("radius", "m", nonNegative("m"), 0.0, "", "in the platform frame")),
          required(number("z", "m", any("m"), 0.0, "", "in the platform frame")),
      }});
  t.push_back(Section{
      "templates.NAME.radial.line",
      {
          text("type", "a line type", "the lines' type"),
          required(number("length", "m", positive("m"), 0.0, "", "unstretched length")),
          integer("segments", "-", 1, 100000, 20, "segments of each line"),
      }});
  t.push_back(Section{
      "templates.NAME.radial.names",
      {
          typed("anchor", Type::Text, "", "A", "a name", "anchors A1, A2, ..."),
          typed("fairlead", Type::Text, "", "F", "a name", "fairleads F1, F2, ..."),
          typed("line", Type::Text, "", "L", "a name", "lines L1, L2, ..."),
      }});
}

/// The rows of a shared line and of its entries: sections (kind "section") and what they meet
/// between them (kinds "point", "template", "rod", by the key that names it).
void sharedLineSections(std::vector<Section>& t) {
  t.push_back(Section{
      "shared_lines.NAME",
      {
          text("from", "a point name", "where the first section starts: PLATFORM.POINT, a farm-level point, ROD.A"),
          text("to", "a point name", "where the last section ends (apart from `from`)"),
          typed("type", Type::Text, "", "none", "a line type", "the line type of every section that gives none"),
          number("segment_length", "m", positive("m"), 0.0, "none",
                 "sections that give no `segments` get ceil(length / segment_length); without it, 20"),
          required(typed("along", Type::List, "", "", "an odd number of entries",
                         "from `from` to `to`: a section at the 1st, 3rd, ... place, what the sections meet between "
                         "them (below)")),
      }});
  const char* const kPieces = "point, template, rod";
  t.push_back(Section{
      "shared_lines.NAME.along[]",
      {
          applies(required(number("length", "m", positive("m"), 0.0, "", "unstretched length; a rod's counts in the share")),
                  "section, rod"),
          applies(integer("segments", "-", 1, 100000, 20,
                          "a section's (default from `segment_length`); a rod's: 1 .. 10000, default 1"),
                  "section, rod"),
          applies(typed("type", Type::Text, "", "the shared line's", "a line type", "the section's line type"), "section"),
          applies(typed("name", Type::Text, "", "NAME.L1, NAME.L2, ...", "a name",
                        "a section's (by default counting sections), a body's or a rod's (required)"),
                  "section, template, rod"),
          applies(typed("point", Type::Text, "", "", "a name",
                        "a free point both sections end at: a massless connection, a clump (`mass`) or a buoy "
                        "(`volume`)"),
                  "point"),
          applies(typed("template", Type::Text, "", "", "a template name",
                        "a body placed from a template with `motion: {type: free}` and a `body`, turned to face along "
                        "the line (its objects are `NAME.OBJECT`; a body, not a platform)"),
                  "template"),
          applies(typed("rod", Type::Text, "", "", "a rod type",
                        "a free rod laid along the line: the section before ends at `NAME.A`, the one after starts at "
                        "`NAME.B`"),
                  "rod"),
          applies(number("z", "m", any("m"), 0.0, "on the straight line",
                         "the piece's height; it is laid on the straight line from `from` to `to` at its share of the "
                         "length"),
                  kPieces),
          applies(bound(number("mass", "kg", nonNegative("kg"), 0.0, "0", "a clump's mass"), &model::Point::mass), "point"),
          applies(bound(number("volume", "m^3", nonNegative("m^3"), 0.0, "0", "a buoy's displaced volume"), &model::Point::volume),
                  "point"),
          applies(bound(number("CdA", "m^2", nonNegative("m^2"), 0.0, "0", "drag coefficient x area"), &model::Point::CdA), "point"),
          applies(bound(number("Ca", "-", nonNegative("-"), 0.0, "0", "added-mass coefficient on the volume"), &model::Point::Ca),
                  "point"),
          applies(typed("attach", Type::NameOrList, "", "the template's one point", "",
                        "the template's point the sections end at, or `[POINT_BEFORE, POINT_AFTER]`"),
                  "template"),
      }});
}

}  // namespace

void objectSections(std::vector<Section>& t) {
  const Range any_angle = any("deg");
  const Range non_negative = nonNegative("-");
  t.push_back(Section{
      "lines.NAME",
      {
          text("type", "a line type", "the line's type (`line_types`)"),
          required(number("length", "m", positive("m"), 0.0, "", "unstretched length")),
          integer("segments", "-", 1, 100000, 20, "number of segments N (N + 1 nodes)"),
          text("end_a", "a point name", "end A, node 0 (conventionally the anchor): a point, a rod end (`R.A`, `R.B`), "
                                        "or a placed template's (`T3.F1`)"),
          text("end_b", "a point name", "end B, node N"),
          choice("rod_ends", {"clamped", "pinned"}, 0,
                 "for a line with EI, how an end on a rod end (`R.A`, `R.B`) is held: clamped to the rod's axis, as "
                 "MoorDyn does (the end's half node holds the energy (2 EI / l_seg)(1 - cos angle) of the angle "
                 "between the end segment and the axis, and its moment (2 EI / l_seg) d x q passes into the rod), or "
                 "pinned like every other end"),
          number("initial_largest_mean_tension", "N", nonNegative("N"), 0.0, "0 (a new rope)",
                 "a Syrope rope's (`line_types.NAME.working_curve`) history: the largest mean tension its segments "
                 "have known before the run, Tmax, whose working curve they start on (0: on the original curve)"),
          number("initial_mean_tension", "N", nonNegative("N"), 0.0, "(the static solve's)",
                 "a Syrope rope's mean tension at the start, the same for every segment: its static branches start "
                 "at this tension on their curves instead of at rest in the line's static shape"),
          number("length_rate", "m/s", any("m/s"), 0.0, "0",
                 "a winch: the unstretched length changes at this rate from the start (negative hauls in), its "
                 "segments all alike, their mass, weight, buoyancy and water loads with them (BA in N s held); the "
                 "static solve is at the starting length. The length must stay above 0 over solver.duration, and "
                 "such a line cannot break"),
      }});
  t.push_back(Section{
      "points.NAME",
      {
          required(choice("type", {"fixed", "coupled", "free", "body"}, 0,
                          "`fixed` (an anchor), `coupled` (in a template: moves with the platform), `free` (a 3-DOF "
                          "mass), `body` (at the farm level: rigidly on `body`)")),
          applies(text("body", "a body name", "the body the point rides (its mass, volume, drag and its lines' loads are "
                                         "lumped onto the body)"), "body"),
          vector3("position", "m",
                  "in a template: coupled, in the platform frame about its reference point; fixed and free, x, y "
                  "relative to the placement (turned with its heading), z absolute. At the farm level: global, or in "
                  "the body's frame for `body`"),
          applies(bound(number("mass", "kg", nonNegative("kg"), 0.0, "0",
                                 "a massless free point joins lines and carries their end nodes' mass"),
                          &model::Point::mass),
                    "free, body"),
          applies(bound(number("volume", "m^3", nonNegative("m^3"), 0.0, "0", "displaced volume (buoyancy)"), &model::Point::volume),
                  "free, body"),
          applies(bound(number("CdA", "m^2", nonNegative("m^2"), 0.0, "0", "drag coefficient x area"), &model::Point::CdA),
                  "free, body"),
          applies(bound(number("Ca", "-", non_negative, 0.0, "0", "added-mass coefficient on the volume"), &model::Point::Ca),
                  "free, body"),
      }});
  t.push_back(Section{
      "rods.NAME",
      {
          text("type", "a rod type", "the rod's type (`rod_types`)"),
          required(choice("attachment", {"fixed", "coupled", "body", "pinned", "free"}, 0,
                          "farm level: `fixed`, `free` (6 DOFs), `body` (rigidly on `body`), `pinned` (end A on "
                          "`body`, or at a fixed place without one; 3 rotational DOFs). In a template: `fixed`, "
                          "`free`, `coupled` (rigidly on the platform, or on its body if it floats), `pinned` (end "
                          "A on the platform or its body)")),
          typed("body", Type::Text, "", "(none)", "a body name", "farm level, with `body` or `pinned`: the body's name"),
          vector3("end_a", "m",
                  "end A: global for `fixed` and `free` (in a template: x, y relative to the placement, z absolute); "
                  "in the platform's or body's frame otherwise"),
          vector3("end_b", "m", "end B, as end A"),
          integer("segments", "-", 0, 10000, 1,
                  "slices of the rod (nodes: segments + 1); 0 (end_b = end_a, attachment free): a joint, MoorDyn's "
                  "zero-length rod, a free point where the lines with bending stiffness at NAME.A and NAME.B are "
                  "clamped to one axis, the one about which their clamps' moments balance"),
      }});
  bodySections(t);
  templateSections(t);
  sharedLineSections(t);
  t.push_back(Section{
      "failures[]",
      {
          text("point", "a point name", "where the lines let go (in a template, one of its points)"),
          required(typed("lines", Type::List, "", "", "line names", "lines attached to `point` that fail together")),
          number("time", "s", nonNegative("s"), kInf, "never",
                 "fail at this time: the step it falls in is taken up to that instant, the lines let go there, and "
                 "the rest of the step after it"),
          number("tension", "N", positive("N"), kInf, "never",
                 "fail when the force any listed line exerts on `point` first exceeds this: the crossing is located "
                 "within the step (interpolated between its two evaluations) and the failure applied there; with "
                 "`time` too, whichever comes first"),
          boolean("joined", true,
                  "lines failing together stay joined by one new free point (true) or part, one new point each "
                  "(false)"),
      }});
  t.push_back(Section{
      "layout[]",
      {
          text("name", "a name", "the platform's name (the prefix of its objects: `T12.L3`)"),
          required(typed("template", Type::NameOrList, "", "", "", "a template, or a list of templates placed together")),
          typed("position", Type::Vector2, "m", "[0, 0]", "", "x, y of the reference point"),
          number("heading", "deg", any_angle, 0.0, "0", "rotation about z of the whole template (fairleads and anchors)"),
          of(typed("motion", Type::Map, "", "the template's", "", "the platform's motion (`templates.NAME.motion`), instead of its template's"),
             "templates.NAME.motion"),
      }});
  t.push_back(Section{
      "layout[].grid",
      {
          required(typed("template", Type::NameOrList, "", "", "", "a template, or a list of templates placed together")),
          integer("rows", "-", 1, 100000, 1, "rows of platforms (along y)"),
          integer("columns", "-", 1, 100000, 1, "columns of platforms (along x)"),
          required(typed("spacing", Type::Vector2, "m", "", "", "[dx, dy] between columns and between rows (each > 0)")),
          typed("origin", Type::Vector2, "m", "[0, 0]", "", "position of the first platform"),
          number("heading", "deg", any_angle, 0.0, "0", "rotation about z of every platform"),
          typed("prefix", Type::Text, "", "T", "", "platforms are named prefix1, prefix2, ... row by row"),
          of(typed("motion", Type::Map, "", "the template's", "",
                   "every platform's motion (`templates.NAME.motion`), instead of its template's"),
             "templates.NAME.motion"),
      }});
}

}  // namespace moorfarm::io::keys::row
