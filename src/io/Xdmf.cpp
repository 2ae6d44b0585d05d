#include "io/Xdmf.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace moorfarm::io {

namespace {

// XDMF 2: ParaView's "XDMF Reader" reads hyperslabs of HDF5 datasets, which its XDMF 3
// readers (Xdmf3ReaderS/T, ParaView 5.11) do not.
constexpr const char* kFloat = "NumberType=\"Float\" Precision=\"8\"";
constexpr const char* kInt = "NumberType=\"Int\" Precision=\"8\"";

/// Row k of a [T, n, m] dataset as a 1 x n x m array (XDMF's HyperSlab: start, stride, count;
/// the slab keeps the source's rank, as XDMF 3 readers need).
std::string slab(const std::string& file, const char* dataset, long long k, long long T, long long n, long long m,
                 long long from = 0, long long take = -1) {
  if (take < 0) take = m;
  std::ostringstream s;
  s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << n << " " << take << "\" Type=\"HyperSlab\" " << kFloat << ">"
    << "<DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 " << from << " 1 1 1 1 " << n << " " << take
    << "</DataItem>"
    << "<DataItem Dimensions=\"" << T << " " << n << " " << m << "\" " << kFloat << " Format=\"HDF\">"
    << file << ":" << dataset << "</DataItem></DataItem>";
  return s.str();
}

/// Row k of a [T, n] dataset as n values.
std::string row(const std::string& file, const char* dataset, long long k, long long T, long long n) {
  std::ostringstream s;
  s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << n << "\" Type=\"HyperSlab\" " << kFloat << ">"
    << "<DataItem Dimensions=\"3 2\" Format=\"XML\">" << k << " 0 1 1 1 " << n << "</DataItem>"
    << "<DataItem Dimensions=\"" << T << " " << n << "\" " << kFloat << " Format=\"HDF\">" << file
    << ":" << dataset << "</DataItem></DataItem>";
  return s.str();
}

/// n vertices 0 .. n-1, one per cell.
std::string vertices(long long n) {
  std::ostringstream s;
  s << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
    << "<DataItem Dimensions=\"" << n << "\" NumberType=\"Int\" Format=\"XML\">";
  for (long long i = 0; i < n; ++i) s << (i ? " " : "") << i;
  s << "</DataItem></Topology>";
  return s.str();
}

}  // namespace

std::string xdmfPath(const std::string& h5_path) {
  const std::string ext = ".h5";
  if (h5_path.size() > ext.size() && h5_path.compare(h5_path.size() - ext.size(), ext.size(), ext) == 0)
    return h5_path.substr(0, h5_path.size() - ext.size()) + ".xdmf";
  return h5_path + ".xdmf";
}

std::string xdmfText(const XdmfContent& c) {
  const std::string& f = c.h5_name;
  const auto T = static_cast<long long>(c.times.size());
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!-- moorfarm: the run in " << f << " for ParaView (XDMF 2, its \"XDMF Reader\"); every array is read from that file -->\n"
    << "<Xdmf Version=\"2.0\">\n<Domain>\n"
    << "<Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (long long k = 0; k < T; ++k) {
    x << "<Grid Name=\"record " << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "<Time Value=\"" << c.times[k] << "\"/>\n";
    if (c.node_positions && c.segments > 0) {
      x << "<Grid Name=\"lines\" GridType=\"Uniform\">"
        << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" << c.segments << "\" NodesPerElement=\"2\">"
        << "<DataItem Dimensions=\"" << c.segments << " 2\" " << kInt << " Format=\"HDF\">" << f
        << ":/lines/segment_nodes</DataItem></Topology>"
        << "<Geometry GeometryType=\"XYZ\">" << slab(f, "/lines/node_position", k, T, c.nodes, 3) << "</Geometry>";
      if (c.segment_tensions)
        x << "<Attribute Name=\"tension\" AttributeType=\"Scalar\" Center=\"Cell\">"
          << row(f, "/lines/segment_tension", k, T, c.segments) << "</Attribute>";
      x << "</Grid>\n";
    }
    if (c.point_positions && c.points > 0)
      x << "<Grid Name=\"points\" GridType=\"Uniform\">" << vertices(c.points) << "<Geometry GeometryType=\"XYZ\">"
        << slab(f, "/points/position", k, T, c.points, 3) << "</Geometry>"
        << "<Attribute Name=\"force\" AttributeType=\"Vector\" Center=\"Node\">"
        << slab(f, "/points/force", k, T, c.points, 3) << "</Attribute></Grid>\n";
    if (c.bodies > 0)
      x << "<Grid Name=\"bodies\" GridType=\"Uniform\">" << vertices(c.bodies) << "<Geometry GeometryType=\"XYZ\">"
        << slab(f, "/bodies/pose", k, T, c.bodies, 6, 0, 3) << "</Geometry>"
        << "<Attribute Name=\"orientation\" AttributeType=\"Vector\" Center=\"Node\">"
        << slab(f, "/bodies/pose", k, T, c.bodies, 6, 3, 3) << "</Attribute></Grid>\n";
    if (c.rods > 0) {
      // /rods/ends holds end A then end B per rod: 2 R points in order, rod r from 2r to 2r + 1.
      x << "<Grid Name=\"rods\" GridType=\"Uniform\">"
        << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" << c.rods << "\" NodesPerElement=\"2\">"
        << "<DataItem Dimensions=\"" << c.rods << " 2\" NumberType=\"Int\" Format=\"XML\">";
      for (long long r = 0; r < c.rods; ++r) x << (r ? " " : "") << 2 * r << " " << 2 * r + 1;
      x << "</DataItem></Topology><Geometry GeometryType=\"XYZ\">"
        << "<DataItem ItemType=\"Function\" Function=\"$0\" Dimensions=\"" << 2 * c.rods << " 3\">"
        << slab(f, "/rods/ends", k, T, c.rods, 6) << "</DataItem></Geometry></Grid>\n";
    }
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  return x.str();
}

namespace {

/// Whether `path` holds an XDMF moorfarm wrote (its second line is moorfarm's comment).
bool ownXdmf(const std::string& path) {
  std::ifstream in(path);
  std::string first, second;
  return in && std::getline(in, first) && std::getline(in, second) && second.rfind("<!-- moorfarm: ", 0) == 0;
}

}  // namespace

void removeOwnXdmf(const std::string& path) {
  if (ownXdmf(path)) std::remove(path.c_str());
}

void writeXdmf(const std::string& path, const XdmfContent& c) {
  if (std::ifstream(path) && !ownXdmf(path))
    throw OutputError(path + ": a file moorfarm did not write is there; the XDMF was not written over it");
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << xdmfText(c);
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw OutputError(path + ": cannot write the XDMF file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot write the XDMF file");
  }
}

}  // namespace moorfarm::io
