// The XDMF beside a result file (io/Xdmf.hpp): one grid per record, and every array it points
// at is a dataset of the result file with the dimensions the XDMF gives. (ParaView reading it
// is ctest paraview.reads_the_xdmf.)
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "TestFarms.hpp"
#include "app/Commands.hpp"
#include "io/Xdmf.hpp"

using namespace moorfarm;

namespace {

std::vector<unsigned long long> datasetDims(hid_t f, const std::string& name) {
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(s));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return {dims.begin(), dims.end()};
}

}  // namespace

TEST(Xdmf, NamesTheFileBesideTheResult) {
  EXPECT_EQ(io::xdmfPath("runs/out.h5"), "runs/out.xdmf");
  EXPECT_EQ(io::xdmfPath("out.hdf5"), "out.hdf5.xdmf");
}

TEST(Xdmf, EveryRecordIsAGridAndEveryArrayADatasetOfTheResult) {
  // The buoy assembly: lines (with segment tensions), points, a body and four rods.
  app::RunOptions o;
  o.farm = testfarms::sourcePath("farm/buoy_assembly.yaml");
  o.output = testfarms::tmpPath("xdmf_buoy.h5");
  o.overrides = {"solver.duration=3", "output.interval=0.5", "output.node_positions=true", "output.segment_tensions=true"};
  std::ostringstream log;
  app::runFarm(o, MPI_COMM_SELF, log);
  std::ifstream in(io::xdmfPath(o.output));
  ASSERT_TRUE(in) << "no XDMF beside " << o.output;
  std::stringstream text;
  text << in.rdbuf();
  const std::string x = text.str();
  const std::regex time(R"x(<Time Value="([^"]+)"/>)x");
  EXPECT_EQ(std::distance(std::sregex_iterator(x.begin(), x.end(), time), std::sregex_iterator()), 7);  // 0 .. 3 s
  const hid_t f = H5Fopen(o.output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // <DataItem Dimensions="a b c" ... Format="HDF">NAME.h5:/path</DataItem>, NAME the result's file name.
  const std::string name = std::regex_replace(std::filesystem::path(o.output).filename().string(), std::regex(R"([.])"), R"(\.)");
  const std::regex heavy(R"xx(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">)xx" + name + R"xx(:([^<]+)</DataItem>)xx");
  int arrays = 0;
  std::set<std::string> seen;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), heavy); it != std::sregex_iterator(); ++it) {
    std::istringstream ds((*it)[1].str());
    std::vector<unsigned long long> dims;
    for (unsigned long long v; ds >> v;) dims.push_back(v);
    EXPECT_EQ(datasetDims(f, (*it)[2].str()), dims) << (*it)[2].str();
    seen.insert((*it)[2].str());
    ++arrays;
  }
  H5Fclose(f);
  EXPECT_EQ(seen, (std::set<std::string>{"/lines/segment_nodes", "/lines/node_position", "/lines/segment_tension",
                                         "/points/position", "/points/force", "/bodies/pose", "/rods/ends"}));
  EXPECT_EQ(arrays, 7 * 8);  // per record: lines 3, points 2, bodies 2, rods 1
}
