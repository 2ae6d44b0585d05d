// The key table's rows (io/Keys.hpp): every tabled section's keys with their type, unit,
// range, default and description, and the top-level keys. Keys.cpp reads them out (the
// reference's tables, the JSON Schema).
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "env/Environment.hpp"
#include "io/KeyRows.hpp"
#include "model/LineType.hpp"
#include "model/Rod.hpp"
#include "solve/Accuracy.hpp"
#include "system/FarmSpec.hpp"

namespace moorfarm::io::keys {

namespace {

using namespace row;

const char* const kStableFraction = "fraction of the stable-step estimate";

}  // namespace

std::vector<Section> rows() {
  std::vector<Section> t;
  const Range non_negative = nonNegative("-");
  t.push_back(Section{
      "environment",
      {
          required(number("depth", "m", positive("m"), 0.0, "",
                          "water depth: the waves' (z is up, 0 at the mean water line), and the seabed's, the plane "
                          "z = -depth, unless `seabed.bathymetry` gives its shape")),
          number("water_density", "kg/m^3", nonNegative("kg/m^3"), 1025.0, "1025",
                 "0 puts the scene in air (no buoyancy, drag or added mass)"),
          number("gravity", "m/s^2", nonNegative("m/s^2"), 9.80665, "9.80665", ""),
          typed("seabed", Type::Map, "", "below", "map", "the seabed's contact and friction (`environment.seabed.*`)"),
          typed("current", Type::List, "", "none", "list",
              "`[{z: 0, velocity: [u, v, w]}, {z: -100, velocity: [...]}]`: z strictly decreasing, in [-depth, 0]; "
              "linear in between, constant beyond the ends; m and m/s"),
          typed("current_scale", Type::Map, "", "steady", "`{rows: [[t, factor], ...]}` or `{file: PATH}`",
              "the current profile times a factor that varies in time (s; -): piecewise linear, held beyond the "
              "table"),
          typed("current_field", Type::Map, "", "none", "map",
              "a current on a grid in x, y, z and time, below (instead of `current`)"),
          typed("waves", Type::Map, "", "still water", "map", "one linear wave field for the whole farm, below"),
          typed("wind", Type::Map, "", "none", "map", "a mean wind with turbulence over the farm's rotors, below"),
      }});
  const Range any_angle = any("deg");
  t.push_back(Section{
      "environment.waves",
      {
          required(choice("type", {"still", "regular", "jonswap", "pierson-moskowitz", "listed", "elevation"}, 0,
                          "the sea: still water, one regular wave, an irregular sea from a spectrum, listed "
                          "components, or the sea of an elevation record")),
          applies(required(number("height", "m", positive("m"), 0.0, "", "wave height H (amplitude H/2)")), "regular"),
          applies(required(number("period", "s", positive("s"), 0.0, "", "wave period")), "regular"),
          applies(number("phase", "deg", any_angle, 0.0, "0", "eta = H/2 cos(k x' - w t + phase), x' along the heading"),
                  "regular"),
          applies(required(number("hs", "m", positive("m"), 0.0, "", "significant wave height")), "irregular"),
          applies(required(number("tp", "s", positive("s"), 0.0, "", "peak period")), "irregular"),
          applies(number("gamma", "-", Range{1.0, 20.0, false, false, "-"}, 3.3, "3.3", "JONSWAP peak enhancement"),
                  "jonswap"),
          applies(typed("rows", Type::List, "rad/s, m, deg, deg; or s, m", "",
                        "`[[omega, amplitude, phase, heading], ...]`; or `[[t, eta], ...]`",
                        "listed: the components, eta = amplitude cos(k x' - omega t + phase) each, x' along its "
                        "heading (added to `heading`); omega > 0 strictly increasing, amplitude >= 0. elevation: the "
                        "record of the elevation at x = y = 0, t strictly increasing, at least two rows; or `file`"),
                  "listed, elevation"),
          applies(typed("file", Type::Text, "", "", "a file name",
                        "the same table in a text file (relative to this one; 4 numbers a line for listed, 2 for "
                        "elevation, commas or spaces, `#` comments)"),
                  "listed, elevation"),
          applies(derived(number("step", "s", positive("s"), 0.0,
                                 "the record's shortest spacing",
                                 "elevation: the record is sampled every `step` from its first time over its length "
                                 "(linear between rows), floor(length / step) samples taken as one period of the sea: "
                                 "their Fourier series, each term a linear wave travelling along `heading` (the "
                                 "record's mean, the mean water level, left out)"),
                          "the record's shortest spacing"),
                  "elevation"),
          applies(number("max_omega", "rad/s", positive("rad/s"), kInf, "none",
                         "elevation: the series' terms above this frequency are left out (measurement noise that "
                         "would otherwise travel as short waves)"),
                  "elevation"),
          number("heading", "deg", any_angle, 0.0, "0", "direction the waves travel to, from +x towards +y"),
          applies(integer("components", "-", 1, 100000, 200,
                          "frequencies, equally spaced over [w_min, w_max] x 2 pi / Tp (bin centres); amplitudes "
                          "sqrt(2 S(w) dw), the discrete spectrum scaled to Hs exactly"),
                  "irregular"),
          applies(integer("seed", "-", 0, 2000000000, 1,
                          "fixes the random phases (the same sea, to the bit, for the same seed, on any machine)"),
                  "irregular"),
          applies(number("spreading", "-", non_negative, 0.0, "0",
                         "cos^(2s) directional spreading with exponent s over `directions` headings per frequency; "
                         "0: long-crested"),
                  "irregular"),
          applies(derived(integer("directions", "-", 1, 1000, 1, "headings per frequency with `spreading`"),
                          "9 with spreading, else 1"),
                  "irregular"),
          applies(number("w_min", "-", positive("x 2 pi / Tp"), 0.5, "0.5",
                         "the lowest frequency, in multiples of 2 pi / Tp"), "irregular"),
          applies(number("w_max", "-", positive("x 2 pi / Tp"), 3.0, "3.0",
                         "the highest frequency, in multiples of 2 pi / Tp (above `w_min`)"), "irregular"),
          choice("stretching", {"none", "wheeler"}, 0,
                 "above the mean water level: `none` (kinematics of z = 0 up to the surface) or `wheeler` ([-h, eta] "
                 "stretched onto [-h, 0])"),
          number("cutoff", "-", Range{0.0, 1.0, false, true, "fraction of a component's surface motion"}, 1e-6, "1e-6",
                 "a component whose motion has decayed below this fraction of its surface value at a node's depth "
                 "(e^(k z) < cutoff) is left out of that node's sum; 0 sums every component everywhere"),
          choice("kinematics", {"cached", "exact"}, 0,
                 "`cached`: each site (line node, rod slice, point, body) samples the field once per cache step and "
                 "interpolates (below); `exact`: the sum over every component at every evaluation, the reference. "
                 "Wheeler stretching always sums exactly"),
          number("cache_step", "s", nonNegative("s"), 0.0, "0.5 / w_max",
                 "with `cached`: the samples' spacing in time; 0: the fastest component turns 0.5 rad over it (0.27 s "
                 "for Tp 10 s, w_max = 3 x 2 pi / Tp)"),
          number("cache_distance", "m", nonNegative("m"), 0.0, "0.05 / k_max",
                 "with `cached`: a site that moves farther than this from where it was sampled is sampled again; 0: "
                 "0.05 rad of the shortest wave (0.14 m for Tp 10 s)"),
          derived(number("ramp", "s", Range{0.0, 1e6, false, false, "s"}, 0.0, "",
                         "start-up ramp: the whole field (elevation, velocity, acceleration) is multiplied by r(t) = "
                         "(1 - cos(pi t / ramp)) / 2 until t = ramp, its acceleration by the product rule (r a + r' "
                         "u), so a sea starts from still water instead of at full amplitude and the start-up "
                         "transient (a platform, line or body thrown at t = 0) stays out of the results; 0 switches "
                         "it off. The result file records it as attribute `wave_ramp`"),
                  "2 x `tp` (`period`; a listed sea's longest period; an elevation record's largest component's)"),
      }});
  t.push_back(Section{
      "environment.wind",
      {
          required(number("speed", "m/s", Range{0.0, 100.0, true, false, "m/s"}, 0.0, "", "mean wind speed at hub height")),
          number("heading", "deg", any_angle, 0.0, "0",
                 "direction the wind blows to, from +x towards +y (the waves' convention); the thrust acts along it"),
          number("turbulence", "-", Range{0.0, 1.0, false, false, "sigma / mean speed"}, 0.0, "0 (steady)",
                 "intensity sigma / U of the longitudinal fluctuation (IEC 61400-1 class B near rated: about 0.17 at "
                 "11.4 m/s)"),
          number("length_scale", "m", Range{0.0, 1e5, false, false, "m; 0: IEC 61400-1's from the hub height"}, 0.0,
                 "8.1 x 0.7 min(z_hub, 60 m)",
                 "Kaimal integral length scale L (IEC 61400-1 ed. 3, annex B: 340.2 m at hub heights of 60 m and "
                 "more); 0: that default"),
          number("cutoff", "Hz", Range{0.01, 10.0, false, false, "Hz"}, 0.5, "0.5",
                 "highest frequency of the series (a rotor averages out faster gusts; platforms respond below 0.1 Hz)"),
          number("period", "s", Range{0.0, 1e6, false, false, "s; 0: max(600 s, the run)"}, 0.0,
                 "max(600, the run's duration)",
                 "the series repeats after this; its lowest frequency is 1 / period; period x cutoff >= 1; 0: that "
                 "default"),
          number("ramp", "s", Range{0.0, 1e6, false, false, "s"}, 60.0, "60",
                 "the fluctuation fades in from the mean by (1 - cos(pi t / ramp)) / 2, so the run starts at the "
                 "equilibrium the static solve found with the mean thrust; 0: from t = 0"),
          integer("seed", "-", 0, 2000000000, 1,
                  "the phases: rotor k (bodies with a rotor, in farm order, from 0) draws its own from the seed and "
                  "k, the same on every rank and machine"),
      }});
  t.push_back(Section{
      "environment.seabed",
      {
          bound(number("stiffness", "Pa/m", nonNegative("Pa/m"), 3.0e6, "3.0e6",
                 "kbot: contact stiffness per unit contact area (diameter x node length), along the seabed's normal "
                 "(vertical on a level seabed)"), &env::Seabed::stiffness),
          bound(number("damping", "Pa s/m", nonNegative("Pa s/m"), 3.0e5, "3.0e5", "cbot: contact damping per unit area, along the normal"), &env::Seabed::damping),
          bound(number("friction", "-", non_negative, 0.0, "0",
                       "Coulomb coefficient of the horizontal friction on grounded nodes (across the line, and along "
                       "it without `friction_axial`)"),
                &env::Seabed::friction),
          bound(derived(number("friction_axial", "-", non_negative, 0.0, "",
                               "Coulomb coefficient of the friction along the line's axis (a chain slides more easily "
                               "along its length than across it): on the part of a grounded node's velocity along the "
                               "line's horizontal direction (its direction in the seabed's plane on a bathymetry)"),
                        "`friction`"),
                &env::Seabed::friction_axial),
          bound(number("friction_velocity", "m/s", positive("m/s"), 0.01, "0.01",
                 "below this sliding speed friction grows linearly from 0 (regularised Coulomb)"), &env::Seabed::friction_velocity),
          bound(number("friction_damping", "N s/m", nonNegative("N s/m"), 0.0, "0 (none)",
                       "instead of `friction_velocity`: the friction on a node grows as mu x this x its sliding speed "
                       "up to mu N, so full friction develops at N / friction_damping (MoorDyn's FricDamp: for a "
                       "heavy chain that is metres a second, and friction is a weak damper below)"),
                &env::Seabed::friction_damping),
          typed("bathymetry", Type::Map, "", "level at -depth", "map",
                "the seabed's height over a grid in x and y, below; contact acts along the normal of the seabed's "
                "local plane, friction in that plane"),
          choice("contact", {"normal", "vertical"}, 0,
                 "on a bathymetry: contact along the seabed's normal, friction in its plane (a node on a frictionless "
                 "slope slides down it); or vertical, the seabed taken as level under each node at its height, "
                 "friction horizontal (MoorDyn's model: a slope holds a node without friction)"),
      }});
  t.push_back(Section{
      "environment.seabed.bathymetry",
      {
          typed("rows", Type::List, "m", "", "`[[x, y, z], ...]`",
                "the seabed's height z (negative below the still surface) at every point of the grid the rows' x "
                "and y values span, in any order; bilinear in between and held beyond the grid's edges; or `file`"),
          typed("file", Type::Text, "", "", "a file name",
                "the same rows in a text file (relative to this one; commas or spaces, `#` comments)"),
      }});
  t.push_back(Section{
      "environment.current[]",
      {
          // Its lower bound is the depth, which the reader holds it to.
          required(within(typed("z", Type::Number, "m", "", "[-depth, 0]",
                                "height of this point of the profile (strictly decreasing down the list)"),
                          Range{-kInf, 0.0, false, false, "m"})),
          vector3("velocity", "m/s", "the current's velocity there"),
      }});
  t.push_back(Section{
      "environment.current_field",
      {
          typed("columns", Type::List, "", "[x, y, z, t, ux, uy, uz]", "names from x, y, z, t, ux, uy, uz",
                "what each row's numbers are, in order: grid coordinates (m, m, m, s) and velocity components (m/s). "
                "A coordinate left out makes the current uniform along it (z: the same at every depth, t: steady); "
                "a velocity component left out is 0"),
          typed("rows", Type::List, "m, s, m/s", "", "`[[x, y, z, t, ux, uy, uz], ...]`",
                "one row for every point of the grid the coordinates' distinct values span, in any order; the "
                "current is multilinear in between and held beyond the grid's ends (m, s, m/s); or `file`"),
          typed("file", Type::Text, "", "", "a file name",
                "the same rows in a text file (relative to this one; commas or spaces, `#` comments)"),
      }});
  t.push_back(Section{
      "line_types.NAME",
      {
          bound(required(number("diameter", "m", positive("m"), 0.0, "",
                          "volume-equivalent diameter d: buoyancy, drag, added mass, seabed contact width")), &model::LineType::diameter),
          bound(required(number("mass_per_length", "kg/m", positive("kg/m"), 0.0, "", "dry mass per unstretched length")), &model::LineType::mass_per_length),
          required(orTable(number("EA", "N", positive("N"), 0.0, "",
                                "axial stiffness; or `[[strain, tension], ...]` (strain >= 0, strictly increasing; "
                                "linear in between, end slopes beyond). Tension is never compressive"))),
          orTable(number("BA", "N s", Range{-10.0, kInf, false, false, "N s, or -zeta"}, 0.0, "0",
                       "internal damping: axial force = BA x strain rate; a negative value is a damping ratio (-1 = "
                       "critical damping of a segment's axial mode: BA = zeta l_seg sqrt(EA w)); or "
                       "`[[strain_rate, force], ...]`. Without it the line has no internal damping, and the "
                       "stable-step guard holds its undamped axial modes to a short step with euler/rk2/heun/ab2 "
                       "(see the guard)")),
          bound(number("Cd", "-", non_negative, 0.0, "0", "transverse drag coefficient on the diameter"), &model::LineType::Cd),
          bound(number("Ca", "-", non_negative, 0.0, "0", "transverse added-mass coefficient"), &model::LineType::Ca),
          bound(number("CdAx", "-", non_negative, 0.0, "0", "tangential drag coefficient on the circumference pi d"), &model::LineType::CdAx),
          bound(number("CaAx", "-", non_negative, 0.0, "0", "tangential added-mass coefficient"), &model::LineType::CaAx),
          bound(number("EI", "N m^2", nonNegative("N m^2"), 0.0, "0",
                 "bending stiffness; 0 skips bending entirely. Discrete bending energy (EI / l_seg)(1 - cos angle) "
                 "at every internal node; line ends are pinned (no end moments) except on a rod end, where the "
                 "line is clamped to the rod's axis (`lines.NAME.rod_ends`)"), &model::LineType::EI),
          bound(number("breaking_strength", "N", nonNegative("N"), 0.0, "0",
                 "minimum breaking load: with `breaking.enabled`, the line breaks where its tension first exceeds "
                 "`breaking.scale` x this (0: not given, never breaks)"), &model::LineType::breaking_strength),
          bound(number("EA_dynamic", "N", nonNegative("N"), 0.0, "0 (elastic)",
                       "viscoelastic: the dynamic stiffness of a fibre rope, above `EA` (then the static stiffness). "
                       "Each segment is a static branch (a spring with `BA` in parallel) in series with a dynamic "
                       "one (this spring, plus `EA_dynamic_slope` x the mean tension, with `BA_dynamic` in "
                       "parallel), the static branch's spring set so that the two in series are `EA`: slow loads see "
                       "`EA`, fast ones up to the dynamic stiffness. Needs `EA` and `BA` numbers"),
                &model::LineType::EA_dynamic),
          bound(number("EA_dynamic_slope", "-", non_negative, 0.0, "0",
                       "viscoelastic: the dynamic stiffness gained per newton of the static branch's tension (a "
                       "rope's mean-load dependence, EA_d = alpha MBL + beta T_mean: this is beta)"),
                &model::LineType::EA_dynamic_slope),
          bound(number("BA_dynamic", "N s", nonNegative("N s"), 0.0, "0",
                       "viscoelastic: the damping in parallel with the dynamic spring; `BA` + this must be > 0"),
                &model::LineType::BA_dynamic),
          typed("working_curve", Type::Map, "", "none", "map",
                "a polyester rope's working curves (the Syrope model): the line is viscoelastic (`EA_dynamic` "
                "required, `EA_dynamic_slope` its mean-load slope) and `EA` is its original working curve, a table "
                "of tension against total strain (its first piece extends down to zero tension). Its static branch follows that curve while "
                "loaded beyond the largest mean tension it has known, Tmax, and below Tmax the working curve of "
                "Tmax (below); Tmax rises after every step the run accepts. Start: `lines.NAME.initial_"
                "largest_mean_tension`"),
          typed("viv", Type::Map, "", "none", "map",
                "vortex-induced vibration across the flow (the synchronisation model): every internal node's "
                "vortex shedding, a phase that locks onto the node's own motion across the flow, pulls it across "
                "with a lift 1/2 rho d Cl u_n^2 cos(phase) per length (u_n the speed of the flow relative to the node, normal "
                "to the line; none in the static solve)"),
      }});
  t.push_back(Section{
      "line_types.NAME.working_curve",
      {
          required(choice("shape", {"linear", "quadratic", "exponential"}, 0,
                          "the working curve of Tmax from zero tension at strain eps_min to Tmax at eps_max (the "
                          "original curve's strain at Tmax), with xi = (strain - eps_min) / (eps_max - eps_min): "
                          "T / Tmax = xi, xi (k2 xi + 1 - k2) or (e^(k2 xi) - 1) / (e^k2 - 1), k2 = `curvature`")),
          bound(number("unloaded_fraction", "-", Range{0.0, 1.0, false, true, "-"}, 0.0, "0",
                       "k1: eps_min = eps_0 + k1 (eps_max - eps_0), eps_0 the original curve's first strain (its table's first row)"),
                &model::WorkingCurve::unloaded_fraction),
          bound(number("stiffness", "N", positive("N"), 0.0, "none",
                       "a linear working curve's slope instead of `unloaded_fraction`: eps_min = eps_max - Tmax / "
                       "stiffness"),
                &model::WorkingCurve::stiffness),
          bound(number("curvature", "-", any("-"), 0.0, "0",
                       "k2: for a quadratic curve in [-1, 1] (it rises throughout), for an exponential one not 0"),
                &model::WorkingCurve::curvature),
      }});
  t.push_back(Section{
      "line_types.NAME.viv",
      {
          bound(required(number("Cl", "-", positive("-"), 0.0, "", "lift coefficient on the diameter")), &model::Viv::Cl),
          bound(number("cF", "-", positive("-"), 0.18, "0.18",
                       "centre of the synchronisation range of the shedding frequency f d / u_n (a Strouhal "
                       "number): the phase runs at 2 pi (cF + dF sin(phase_y - phase)) u_n / d, phase_y the "
                       "phase of the node's motion across the flow"),
                &model::Viv::cF),
          bound(number("dF", "-", non_negative, 0.08, "0.08", "half-width of the synchronisation range"), &model::Viv::dF),
          bound(number("rms_window", "s", positive("s"), 0.05, "0.05",
                       "time constant of the running mean squares of the node's velocity and acceleration that "
                       "normalise them in phase_y = atan2(-a / a_rms, v / v_rms) (a MoorDyn deck: 500 steps)"),
                &model::Viv::rms_window),
      }});
  t.push_back(Section{
      "rod_types.NAME",
      {
          bound(required(number("diameter", "m", positive("m"), 0.0, "", "d")), &model::RodType::diameter),
          bound(required(number("mass_per_length", "kg/m", nonNegative("kg/m"), 0.0, "",
                          "a solid cylinder's inertia follows (axial m d^2 / 8); 0 for a member whose body carries "
                          "the structure's mass (`attachment: body` or coupled), refused for a free or pinned rod")), &model::RodType::mass_per_length),
          bound(number("Cd", "-", non_negative, 0.0, "0", "transverse drag coefficient on d"), &model::RodType::Cd),
          bound(number("Ca", "-", non_negative, 0.0, "0", "transverse added-mass coefficient on the volume"), &model::RodType::Ca),
          bound(number("CdAx", "-", non_negative, 0.0, "0", "axial skin drag on the circumference pi d"), &model::RodType::CdAx),
          bound(number("CdEnd", "-", non_negative, 0.0, "0",
                 "end drag on the end area pi d^2 / 4, axial, at each wet end (the waves' pressure on the end faces "
                 "acts whatever it is)"), &model::RodType::CdEnd),
          bound(number("CaEnd", "-", non_negative, 0.0, "0",
                 "end added mass on a hemisphere pi d^3 / 12, axial, at each wet end"), &model::RodType::CaEnd),
      }});
  t.push_back(Section{
      "solver",
      {
          choice("scheme", {"ab2", "ab3", "euler", "heun", "rk2", "rk4"}, 4,
                 "rk2 is the explicit midpoint method; heun an Euler predictor with a trapezoidal corrector; ab2/ab3 are "
                 "Adams-Bashforth started with RK4 steps"),
          number("dt", "s", Range{1e-9, 1e3, false, false, "s"}, 0.0, "(from cfl)",
                 "time step; give either dt or cfl"),
          number("cfl", "-", Range{0.0, 10.0, true, false, kStableFraction}, 0.5, "0.5",
                 "dt = cfl x the scheme's stable step for the scene, when dt is not given"),
          number("dt_margin", "-", Range{0.0, kInf, true, false, "-"}, 1.0, "1",
                 "a dt above dt_margin x the scheme's stable step is refused (unless `--force`). A step the farm "
                 "did not fix (from `cfl` or `accuracy`) is instead shortened when a failure or a seabed contact "
                 "lowers the limit during the run: divided by the smallest whole number that the new limit allows "
                 "(records stay on the interval), logged and kept in the result's `dt_changes` attribute"),
          choice("dt_above_limit", {"refuse", "shorten"}, 0,
                 "what a given `dt` above dt_margin x the scheme's stable step does: `refuse` the run (the farm asked "
                 "for that step), or `shorten` it to that limit at the start (logged, in `dt_changes`) and, as a "
                 "step the farm did not fix, whenever the limit falls during the run. An imported MoorDyn deck's dtM, "
                 "the largest step MoorDyn takes, comes with `shorten`"),
          number("duration", "s", Range{0.0, 1e9, false, false, "s"}, 60.0, "60",
                 "simulated time; 0 means statics only; at most 1e11 steps of the step used (refused before "
                 "anything runs)"),
          number("accuracy", "-", Range{solve::kSmallestAccuracy, 0.5, false, false, "relative error of line-end tensions"}, 0.0, "(none)",
                 "the relative error of line-end tensions the run may have (the largest over the lines of the "
                 "relative L2 error of its end tensions over the run); the scheme and step are then chosen by a "
                 "pilot run ([tests/README.md](../tests/README.md), \"Speed or accuracy by a number\"); with "
                 "`scheme` given only that scheme is tried; not with `dt` or `cfl`"),
          number("accuracy_window", "s", Range{1e-3, 1e9, false, false, "s"}, 0.0,
                 "max(8, duration / 75), at most the run", "with `accuracy`: the pilot's window from the start of the run"),
          number("accuracy_checks", "-", Range{0.0, 1.0, false, false, "share of the run's evaluations"}, 0.1, "0.1",
                 "with `accuracy`: the share of the run's evaluations its in-run checks may use (spans of a quarter "
                 "of the window run again at half the step, after every failure and periodically; "
                 "[tests/README.md](../tests/README.md), \"Speed or accuracy by a number\"); 0: none"),
      }});
  t.push_back(Section{
      "statics",
      {
          boolean("enabled", true,
                  "relax to static equilibrium before the dynamic run; a scene where something free has nothing to "
                  "hold it (no line, no hydrostatic stiffness: no equilibrium exists) is refused with a message "
                  "saying to set this false"),
          bound(number("tolerance", "m/s^2", Range{0.0, kInf, true, false, "m/s^2"}, 1e-4, "1e-4",
                 "converged when every node's residual acceleration (velocities zero) is below this"), &system::StaticsSpec::tolerance),
          integer("max_iterations", "-", 1, 2000000000, 500000, "pseudo-time steps before giving up (below)"),
          choice("unconverged", {"refuse", "start_there"}, 0,
                 "a solve not converged in max_iterations: `refuse` the run (an error naming the object and node "
                 "with the largest residual), or `start_there`: the dynamics start from its last shapes at rest, "
                 "the log and the result's `statics` attribute saying it did not converge, with its residual. "
                 "An imported MoorDyn deck comes with `start_there`, as MoorDyn goes on after TmaxIC"),
          bound(number("cfl", "-", Range{0.0, 0.41, true, false, kStableFraction}, 0.3, "0.3",
                 "pseudo-time step as a fraction of the estimate (0.41 is the stability limit of the relaxation "
                 "scheme for critically damped modes)"), &system::StaticsSpec::cfl),
          boolean("relax_masses", true,
                  "bodies relax with their mass matrix scaled down (never up) until their modes on their lines and "
                  "hydrostatics, and the damping their lines give them, are as fast as the pseudo-time step "
                  "allows: the same equilibrium in far fewer steps (the residual is always measured with the real "
                  "masses)"),
      }});
  t.push_back(Section{
      "output",
      {
          bound(number("interval", "s", Range{0.0, kInf, true, false, "s"}, 1.0, "1",
                 "time between records (rounded to a whole number of steps)"), &system::OutputSpec::interval),
          boolean("points", true, "write `/points/position` and `/points/force`"),
          boolean("node_positions", false,
                  "write `/lines/node_position` (and the lines in the XDMF for ParaView: "
                  "[postproc/README.md](../postproc/README.md))"),
          boolean("segment_tensions", false, "write `/lines/segment_tension` (the lines' `tension` field in the XDMF)"),
      }});
  t.push_back(Section{
      "breaking",
      {
          boolean("enabled", false,
                  "lines whose type gives `breaking_strength` break where their tension first exceeds scale x "
                  "breaking_strength"),
          bound(number("scale", "-", Range{0.0, kInf, true, false, "-"}, 1.0, "1",
                 "multiplies every breaking strength (a load-case study can vary it)"), &system::BreakingSpec::scale),
      }});
  objectSections(t);
  return t;
}

const std::vector<std::pair<std::string, std::string>>& topLevel() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"include", "files (relative to this one) that may hold line_types, rod_types and templates only"},
      {"environment", "water, seabed, current, waves and wind"},
      {"line_types", "map name -> line type"},
      {"rod_types", "map name -> rod type"},
      {"templates", "map name -> template: a platform type, a mooring pattern, or both"},
      {"layout", "list of placements of templates; each placed template is a platform"},
      {"bodies", "map name -> rigid 6-DOF body"},
      {"rods", "map name -> farm-level rod"},
      {"points", "map name -> farm-level point"},
      {"shared_lines", "map name -> a line built of sections with what they meet between them"},
      {"lines", "map name -> farm-level line"},
      {"failures", "list of line failures"},
      {"breaking", "lines breaking at their breaking strength"},
      {"solver", "the time integration"},
      {"statics", "the static equilibrium before the run"},
      {"output", "what the result file records"},
  };
  return keys;
}

}  // namespace moorfarm::io::keys
