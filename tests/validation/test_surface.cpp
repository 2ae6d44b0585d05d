// Lines at the free surface (issue "Trust at the extremes", finding 5): a node carries
// buoyancy, added mass, drag and the water's inertia only for the wet part of its two half
// segments (the cylinder cut by the surface, model/Cylinder.hpp). Checked on a beam in air
// above the water against its closed-form deflection, on a floating hose at its Archimedes
// draft, and on the same hose riding a long wave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "TestFarms.hpp"
#include "io/FarmReader.hpp"
#include "model/Cylinder.hpp"
#include "solve/Simulation.hpp"

using namespace moorfarm;

namespace {

system::FarmSpec read(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return io::readFarm(testfarms::writeTmp("surface.yaml", yaml), overrides);
}

/// Static equilibrium of a farm.
struct Rest {
  std::unique_ptr<system::System> sys;
  VecX x;
  explicit Rest(const system::FarmSpec& spec) {
    sys = std::make_unique<system::System>(spec);
    x = sys->initialState();
    auto st = spec.statics;
    st.tolerance = 1e-6;
    st.max_iterations = 4000000;
    EXPECT_TRUE(solve::solveStatics(*sys, x, st, nullptr).converged);
    VecX d(x.size());
    sys->rhs(0.0, x, d);
  }
};

// A simply supported steel beam (pinned at both ends: the line's ends carry no moment) 10 m
// above still water: w = 20 kg/m, EI = 2e5 N m^2, L = 10 m. Closed form, small deflection:
// 5 w g L^4 / (384 EI) = 12.77 mm. A low EA (1e5 N) keeps the cable action of the stretched
// beam out of it: the 1.6e-5 strain of a 12.8 mm sag carries 1.6 N of tension, against the
// 245 N m of bending moment at mid-span (a 1e-4 effect).
const char* kBeam = R"(
environment: {depth: 50.0}
line_types: {pipe: {diameter: 0.1, mass_per_length: 20.0, EA: 1.0e5, EI: 2.0e5, BA: -1.0, Cd: 1.2, Ca: 1.0}}
points: {A: {type: fixed, position: [0, 0, 10]}, B: {type: fixed, position: [10, 0, 10]}}
lines: {beam: {type: pipe, length: 10.0, segments: 40, end_a: A, end_b: B}}
solver: {duration: 0}
)";

double midSpanSag(const system::System& sys) {
  const auto& line = sys.lines()[0];
  return 10.0 - line.nodePosition(line.segments() / 2).z();
}

}  // namespace

TEST(Surface, WetFractionOfACylinderIsItsCutVolume) {
  const double R = 0.5, l = 4.0;
  EXPECT_EQ(model::wetFraction(l, -1.0, -1.0, R), 1.0);  // vertical, wholly below
  EXPECT_EQ(model::wetFraction(l, 1.0, 1.0, R), 0.0);    // vertical, wholly above
  EXPECT_NEAR(model::wetFraction(l, 1.0, -1.0, R), 0.75, 1e-12);  // vertical, a quarter above
  EXPECT_NEAR(model::wetFraction(l, 0.0, 0.0, R), 0.5, 1e-12);    // level, axis on the surface
  // Level, axis R/2 below: the circle's segment below the chord at +R/2, area fraction
  // (pi - acos(1/2) + (1/2) sqrt(3/4)) / pi.
  EXPECT_NEAR(model::wetFraction(l, -0.25, 0.0, R), (kPi - std::acos(0.5) + 0.5 * std::sqrt(0.75)) / kPi, 1e-9);
  // Tilted 45 degrees and crossing at its middle: symmetric, half wet.
  EXPECT_NEAR(model::wetFraction(l, std::sqrt(2.0), -std::sqrt(0.5), R), 0.5, 1e-9);
}

TEST(Surface, BeamInAirAboveTheWaterSagsAsItsClosedForm) {
  // Finding 5: the beam kept its buoyancy above the water and sagged half as much (6.33 mm
  // against 12.73 mm for MoorDyn's BeamSimplySupported). With 40 segments the lumped beam is
  // within 0.3 % of the continuous one (its error ~ (pi / N)^2 / 12 x ...): 1 % is the test.
  const double closed = 5.0 * 20.0 * 9.80665 * std::pow(10.0, 4) / (384.0 * 2.0e5);
  Rest wet(read(kBeam));
  EXPECT_NEAR(midSpanSag(*wet.sys), closed, 0.01 * closed);
  // No water at all gives the same sag: above the surface the water does nothing.
  Rest dry(read(kBeam, {"environment.water_density=0"}));
  EXPECT_NEAR(midSpanSag(*wet.sys), midSpanSag(*dry.sys), 1e-6 * closed);
}

namespace {

// A floating hose (d 0.5 m, 60 kg/m against rho A = 201.3 kg/m), 20 m long and free at both
// ends (massless free points): it floats level with 60 / 201.3 = 29.8 % of its section under
// water, its axis at the height h above the surface where the circle's wet segment is that
// fraction: (acos(x) - x sqrt(1 - x^2)) / pi = 0.298 with x = h / R.
const char* kHose = R"(
environment: {depth: 100.0}
line_types: {hose: {diameter: 0.5, mass_per_length: 60.0, EA: 1.0e7, BA: -1.0, Cd: 1.2, Ca: 1.0, CdAx: 0.1, CaAx: 0.0}}
points:
  a: {type: free, position: [0, 0, 0]}
  b: {type: free, position: [20, 0, 0]}
lines: {H: {type: hose, length: 20.0, segments: 20, end_a: a, end_b: b}}
solver: {duration: 20}
)";

/// The axis height above the surface at which a level cylinder of radius R is wet over
/// `fraction` of its section (bisection on the closed form).
double floatingHeight(double fraction, double R) {
  double lo = -1.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi);
    const double wet = (std::acos(x) - x * std::sqrt(1.0 - x * x)) / kPi;
    (wet > fraction ? lo : hi) = x;
  }
  return 0.5 * (lo + hi) * R;
}

}  // namespace

TEST(Surface, FloatingHoseRestsAtItsArchimedesDraft) {
  Rest r(read(kHose));
  const double rhoA = 1025.0 * 0.25 * kPi * 0.25;
  const double h = floatingHeight(60.0 / rhoA, 0.25);
  // Every node, the ends too, at that height: the statics tolerance (1e-6 m/s^2) on a
  // waterplane stiffness of rho g 2 R sqrt(1 - x^2) per metre leaves micrometres.
  const auto& line = r.sys->lines()[0];
  for (int i = 0; i <= line.segments(); ++i) EXPECT_NEAR(line.nodePosition(i).z(), h, 1e-5) << "node " << i;
}

TEST(Surface, FloatingHoseRidesALongWave) {
  // A 20 s swell 1 m high (amplitude 0.5 m, 530 m long in 100 m of water) across the hose: it
  // heaves with the surface. The hose's own heave period, 2 pi sqrt((m + added) / (rho g
  // waterplane)) ~ 0.8 s, is far below the wave's, so it follows the surface to within a few
  // per cent: 0.5 m within 5 %.
  auto spec = read(kHose, {"environment.waves={type: regular, height: 1.0, period: 20.0}", "solver.duration=60"});
  system::System sys(spec);
  VecX x = sys.initialState();
  ASSERT_TRUE(solve::solveStatics(sys, x, spec.statics, nullptr).converged);
  const auto step = solve::chooseTimeStep(spec.solver, sys, false, &x);
  struct Heave : solve::Observer {
    double lo = 1e9, hi = -1e9;
    void record(double t, const system::System& s) override {
      if (t < 20.0) return;  // past the start-up
      const double z = s.lines()[0].nodePosition(10).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  } heave;
  auto integ = solve::makeIntegrator(spec.solver.scheme);
  solve::runDynamics(sys, x, *integ, step.dt, 60.0, std::max(1L, std::lround(0.1 / step.dt)), heave);
  EXPECT_NEAR(0.5 * (heave.hi - heave.lo), 0.5, 0.05 * 0.5);
}

TEST(Cylinder, ANearlyLevelSliceHasItsExactWetPartAtAnyTilt) {
  // A brace 17 m under water, tilted by 1e-9 to 1e-3 rad: wholly wet, its wet volume and the
  // volume's first moment along the axis are those of the whole slice, whatever the tilt. The
  // closed form for a cut slice divides a difference of primitives by the tilt squared and,
  // used here, lost every digit (1e5 N m of a brace's buoyancy moment, changing from one
  // evaluation to the next); the wholly wet slice is now exact.
  const double R = 0.8, a = 3.0, b = 10.5, area = kPi * R * R;
  for (double tilt : {1e-9, 1e-7, 1.33e-7, 1e-6, 1e-5, 1e-3}) {
    for (double sign : {-1.0, 1.0}) {
      const double qz = sign * std::sin(tilt);
      const model::WetPart w = model::wetPart(a, b, -17.0, qz, std::cos(tilt), R);
      EXPECT_NEAR(w.volume, area * (b - a), 1e-12 * area * (b - a)) << tilt;
      EXPECT_NEAR(w.axial, 0.5 * area * (b * b - a * a), 1e-12 * 0.5 * area * (b * b - a * a)) << tilt;
      EXPECT_EQ(w.lateral, 0.0) << tilt;
    }
  }
  // Cut by the surface and nearly level, on either side of where the level approximation hands
  // over to the closed form (the chord depth changing by 1e-4 R along the slice), and at tilts
  // where each is used: against the same slice cut into 2000 pieces, each so level (1e-7 R or
  // less along it) that its midpoint disk is exact to 1e-14, summed.
  const double zA = -0.3;  // end A's axis 0.3 m under the surface
  for (double dx : {1e-6, 0.999e-4, 1.001e-4, 1e-3, 1e-2}) {
    const double qz = -dx * R / (b - a);  // xb - xa = dx for k = -qz
    const double st = std::sqrt(1.0 - qz * qz);
    const model::WetPart w = model::wetPart(a, b, zA, qz, st, R);
    model::WetPart sum;
    const int pieces = 2000;
    for (int i = 0; i < pieces; ++i) {
      const double lo = a + (b - a) * i / pieces, hi = a + (b - a) * (i + 1) / pieces;
      const model::WetPart p = model::wetPart(lo, hi, zA, qz, st, R);
      sum.volume += p.volume, sum.axial += p.axial, sum.lateral += p.lateral;
    }
    // The pieces' sum is exact to (dx / pieces)^2; the level approximation's error is ~dx^2
    // (1e-8 at the handover), the closed form's rounding ~1e-16 / dx^2 (measured 1.8e-9 of the
    // moment at dx = 1e-4): 2e-8 holds both.
    const double tol = 2e-8;
    EXPECT_NEAR(w.volume, sum.volume, tol * sum.volume) << dx;
    EXPECT_NEAR(w.axial, sum.axial, tol * sum.axial) << dx;
    EXPECT_NEAR(w.lateral, sum.lateral, tol * std::abs(sum.lateral)) << dx;
  }
}
