#pragma once
// `moorfarm generate`: a rows x columns array of OC4-DeepCwind platforms with shared mooring:
// each platform has four fairleads (towards +x, +y, -x, -y); facing fairleads of neighbours are
// joined by a shared chain, and the fairleads on the array's edges hang an OC4 anchor chain
// outwards. The file written is self-contained (line type, body and templates inline).
#include <iosfwd>
#include <string>

namespace moorfarm::app {

struct ArrayOptions {
  int rows = 2, columns = 2;
  double spacing = 1000.0;  ///< between neighbouring platforms [m]
  int segments = 20;        ///< per anchor chain; shared chains get proportionally more
  bool floating = true;     ///< free floating bodies; false: platforms held fixed
  double duration = 60.0;   ///< solver.duration written into the file [s]
};

/// Write the farm description to `out`. Throws InputError for options out of range.
void writeArrayFarm(const ArrayOptions& options, std::ostream& out);

}  // namespace moorfarm::app
