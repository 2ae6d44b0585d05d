#include "app/Generate.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "core/Error.hpp"

namespace moorfarm::app {

namespace {

// OC4-DeepCwind geometry (OpenFAST's r-test MoorDyn decks): fairleads 40.868 m from the centre, 14 m down; the
// anchor 837.6 m out on the seabed at 200 m; the chain 835.35 m.
constexpr double kFairleadRadius = 40.868, kFairleadZ = -14.0;
constexpr double kAnchorRadius = 837.6, kDepth = 200.0, kAnchorChain = 835.35;

const char* kSides[4] = {"E", "N", "W", "S"};  // +x, +y, -x, -y

}  // namespace

void writeArrayFarm(const ArrayOptions& o, std::ostream& out) {
  if (o.rows < 1 || o.columns < 1 || o.rows * o.columns > 100000)
    throw InputError("generate: rows and columns must be at least 1 (and rows x columns at most 100000)");
  const double span = o.spacing - 2.0 * kFairleadRadius;  // between facing fairleads
  if (!(span > 100.0)) throw InputError("generate: --spacing must exceed 2 x 40.868 m + 100 m (fairlead to fairlead)");
  if (o.segments < 2) throw InputError("generate: --segments must be at least 2");
  // A shared chain sagging about a tenth of its span (at most 120 m, in 200 m of water):
  // parabolic length S + 8 sag^2 / (3 S).
  const double sag = std::min(0.1 * span, 120.0);
  const double shared_length = span + 8.0 * sag * sag / (3.0 * span);
  const int shared_segments = std::max(4, static_cast<int>(std::lround(o.segments * shared_length / kAnchorChain)));
  const int n = o.rows * o.columns;

  out << "# " << o.rows << " x " << o.columns << " array of OC4-DeepCwind platforms, " << o.spacing
      << " m apart, with shared mooring: each platform has four fairleads (E, N, W, S = +x, +y, -x, -y);\n"
      << "# neighbours' facing fairleads are joined by a shared chain (" << shared_length << " m, "
      << shared_segments << " segments), edge fairleads\n"
      << "# hang an OC4 anchor chain outwards. Written by `moorfarm generate --rows " << o.rows << " --columns "
      << o.columns << " --spacing " << o.spacing << " --segments " << o.segments << (o.floating ? "" : " --fixed")
      << "`.\n#   moorfarm partition THIS.yaml -n 2;  mpirun -n 2 moorfarm run THIS.yaml -o out.h5\n"
      << "# The platform body is configs/oc4_floating.yaml's oc4_float (derivations there).\n\n";
  out << "environment: {depth: " << kDepth << ", seabed: {stiffness: 3.0e6, damping: 3.0e5}}\n\n";
  out << "line_types:\n"
      << "  oc4_chain: {diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, BA: -1.0, Cd: 2.0, Ca: 0.8, CdAx: 0.4, CaAx: 0.25}\n\n";
  out << "templates:\n  oc4_4f:\n";
  if (o.floating) {
    out << "    motion: {type: free}\n"
        << "    body:\n"
        << "      mass: 1.40727e7\n      cg: [0.0, 0.0, -9.878]\n      volume: 13917.0\n      cb: [0.0, 0.0, -13.15]\n"
        << "      inertia: [1.1325e10, 1.1325e10, 1.226e10]\n"
        << "      added_mass:\n"
        << "        - [6.49e6, 0, 0, 0, -8.534e7, 0]\n        - [0, 6.49e6, 0, 8.534e7, 0, 0]\n"
        << "        - [0, 0, 1.47e7, 0, 0, 0]\n        - [0, 8.534e7, 0, 7.247e9, 0, 0]\n"
        << "        - [-8.534e7, 0, 0, 0, 7.247e9, 0]\n        - [0, 0, 0, 0, 0, 0]\n"
        << "      hydrostatic: [0, 0, 3.744e6, 1.4527e9, 1.4527e9, 0]\n";
  }
  out << "    points:\n";
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2.0;
    const double x = std::abs(std::cos(a)) < 1e-12 ? 0.0 : kFairleadRadius * std::cos(a);
    const double y = std::abs(std::sin(a)) < 1e-12 ? 0.0 : kFairleadRadius * std::sin(a);
    out << "      F" << kSides[k] << ": {type: coupled, position: [" << x << ", " << y << ", " << kFairleadZ << "]}\n";
  }
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2.0;
    const double x = std::abs(std::cos(a)) < 1e-12 ? 0.0 : kAnchorRadius * std::cos(a);
    const double y = std::abs(std::sin(a)) < 1e-12 ? 0.0 : kAnchorRadius * std::sin(a);
    out << "  anchor_" << kSides[k] << ":\n    points:\n      A" << kSides[k] << ": {type: fixed, position: [" << x
        << ", " << y << ", " << -kDepth << "]}\n    lines:\n      L" << kSides[k] << ": {type: oc4_chain, length: "
        << kAnchorChain << ", segments: " << o.segments << ", end_a: A" << kSides[k] << ", end_b: F" << kSides[k] << "}\n";
  }
  out << "\nlayout:\n";
  for (int r = 0; r < o.rows; ++r) {
    for (int c = 0; c < o.columns; ++c) {
      std::string ts = "oc4_4f";
      if (c == o.columns - 1) ts += ", anchor_E";
      if (r == o.rows - 1) ts += ", anchor_N";
      if (c == 0) ts += ", anchor_W";
      if (r == 0) ts += ", anchor_S";
      out << "  - {name: T" << r * o.columns + c + 1 << ", template: [" << ts << "], position: [" << c * o.spacing
          << ", " << r * o.spacing << "]}\n";
    }
  }
  if (n > 1) out << "\nlines:\n";
  for (int r = 0; r < o.rows; ++r) {
    for (int c = 0; c < o.columns; ++c) {
      const int t = r * o.columns + c + 1;
      if (c + 1 < o.columns)
        out << "  S" << t << "E: {type: oc4_chain, length: " << shared_length << ", segments: " << shared_segments
            << ", end_a: T" << t << ".FE, end_b: T" << t + 1 << ".FW}\n";
      if (r + 1 < o.rows)
        out << "  S" << t << "N: {type: oc4_chain, length: " << shared_length << ", segments: " << shared_segments
            << ", end_a: T" << t << ".FN, end_b: T" << t + o.columns << ".FS}\n";
    }
  }
  out << "\nsolver: {scheme: rk2, dt: 0.005, duration: " << o.duration << "}\n"
      << "output: {interval: 1.0}\n";
}

}  // namespace moorfarm::app
