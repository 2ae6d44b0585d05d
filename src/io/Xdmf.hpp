#pragma once
// An XDMF file beside a result file (OUT.h5 -> OUT.xdmf), so ParaView (its "XDMF Reader") and
// other XDMF tools show the run in 3-D over time without a copy: the XDMF holds the topology and
// points into the result file's datasets by hyperslab, one grid per record.
//   lines   polylines of their nodes (/lines/node_position, when output.node_positions), one
//           segment per cell (connectivity /lines/segment_nodes), the segment tension as the cell
//           field "tension" (/lines/segment_tension, when output.segment_tensions);
//   points  vertices (/points/position, when output.points), the force on them as "force";
//   bodies  vertices at their reference points (/bodies/pose), "orientation" roll, pitch, yaw;
//   rods    one segment from end A to end B each (/rods/ends).
// What the result file does not hold is left out; with none of it the XDMF has no grids (check
// says so beforehand).
#include <string>
#include <vector>

namespace moorfarm::io {

struct XdmfContent {
  std::string h5_name;        ///< the result file as the XDMF names it (its file name: beside it)
  std::vector<double> times;  ///< [s], one per record
  long long nodes = 0, segments = 0;
  bool node_positions = false, segment_tensions = false;
  long long points = 0;
  bool point_positions = false;
  long long bodies = 0, rods = 0;
  /// Whether a grid would show anything (lines, points, bodies or rods).
  bool any() const { return (node_positions && segments > 0) || (point_positions && points > 0) || bodies > 0 || rods > 0; }
};

/// OUT.h5 -> OUT.xdmf (any other name: name + ".xdmf").
std::string xdmfPath(const std::string& h5_path);

/// The XDMF 2 document for `c`.
std::string xdmfText(const XdmfContent& c);

/// Removes `path` if it is an XDMF moorfarm wrote (a run before this one, whose arrays this
/// run's file no longer holds); anything else there is left alone.
void removeOwnXdmf(const std::string& path);

/// Writes xdmfText(c) to `path` through a temporary file renamed into place (a failed write
/// leaves no partial XDMF). Throws OutputError naming the path.
void writeXdmf(const std::string& path, const XdmfContent& c);

}  // namespace moorfarm::io
