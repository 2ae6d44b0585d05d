#include "io/ResultWriter.hpp"

#include <filesystem>
#include <iostream>

#include "io/Xdmf.hpp"

#include "core/BuildInfo.hpp"

#include <hdf5.h>

#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/Error.hpp"
#include "io/Hdf5.hpp"
#include "parallel/WorkQueue.hpp"

namespace moorfarm::io {
namespace {

using h5::check;
using h5::checkId;
using h5::numberAttribute;
using h5::stringAttribute;

/// Consecutive indices among those `owned` says yes to, as (first, count) runs.
template <class Owned>
std::vector<std::pair<unsigned long long, unsigned long long>> runsOf(int n, Owned owned) {
  std::vector<std::pair<unsigned long long, unsigned long long>> runs;
  for (int i = 0; i < n; ++i) {
    if (!owned(i)) continue;
    if (!runs.empty() && runs.back().first + runs.back().second == static_cast<unsigned long long>(i))
      ++runs.back().second;
    else
      runs.push_back({static_cast<unsigned long long>(i), 1});
  }
  return runs;
}

}  // namespace

double ResultWriter::estimateBytes(const system::System& sys, const system::OutputSpec& output, long records) {
  double per_record = 1.0 + 2.0 * sys.reportedLines();  // time, end tensions
  if (output.points) per_record += 6.0 * static_cast<double>(sys.points().size());
  per_record += 18.0 * static_cast<double>(sys.bodies().size() + sys.rods().size());
  if (sys.anyRotor()) per_record += 2.0 * static_cast<double>(sys.bodies().size());
  if (sys.environment().waves.active()) per_record += static_cast<double>(sys.platforms().size() + sys.bodies().size());
  for (int r = 0; r < sys.reportedLines(); ++r) {
    const int segments = sys.lines()[sys.pieces(r).front()].segments();
    if (output.node_positions) per_record += 3.0 * (segments + 1);
    if (output.segment_tensions) per_record += segments;
  }
  return 8.0 * per_record * static_cast<double>(records);
}

void ResultWriter::requireSpace(const std::string& path, double bytes, long records, MPI_Comm comm) {
  const std::string dir = h5::directoryOf(path);
  const int rank = parallel::Comm(comm).rank();
  // Unknown (a missing directory, which the file's creation reports): no refusal.
  double free = -1.0;
  struct statvfs fs {};
  if (rank == 0 && ::statvfs(dir.c_str(), &fs) == 0)
    free = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  free = parallel::Comm(comm).broadcast(free);
  if (free < 0.0 || free >= bytes) return;
  char m[400];
  std::snprintf(m, sizeof m,
                "%s: the results need about %.4g MB (%ld records) and %s has %.4g MB free: free some space, "
                "write elsewhere, or record less (output.interval, output.node_positions, output.segment_tensions)",
                path.c_str(), bytes / 1e6, records, dir.c_str(), free / 1e6);
  throw OutputError(m);
}

void ResultWriter::writeFailed(const std::exception& e, int err) const {
  throw OutputError(path_ + ": writing the results failed: " + h5::whyWriteFailed(path_, err) + " (" + e.what() + ")");
}

ResultWriter::ResultWriter(const std::string& path, MPI_Comm comm, const system::System& sys,
                           const system::OutputSpec& output, int records_per_block)
    : comm_(comm), path_(path), output_(output), block_(records_per_block) {
  rank_ = parallel::Comm(comm_).rank();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by our checks instead
  // Built as PATH.partial and renamed once it is a valid file (status `running`, before
  // statics): a run killed while the file is laid out leaves no file at PATH that does not open.
  if (const std::string problem = h5::outputPathProblem(path); !problem.empty())
    throw InputError(path + ": cannot write the results there: " + problem);
  const std::string partial = path + ".partial";
  {
    const h5::Handle fapl = h5::plist(H5Pcreate(H5P_FILE_ACCESS));
    H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
    file_ = H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  }
  if (file_ < 0) throw InputError(path + ": cannot create the result file (check the directory exists and is writable)");
  open_ = true;
  errno = 0;
  try {
    layout(sys);
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "file flush");
  } catch (const std::exception& e) {
    const int err = errno;
    open_ = false;
    broken_ = true;
    closeAll();
    if (rank_ == 0) std::remove(partial.c_str());
    writeFailed(e, err);
  }
  parallel::Comm(comm_).barrier();
  int renamed = 1;
  if (rank_ == 0) renamed = std::rename(partial.c_str(), path.c_str()) == 0;
  renamed = parallel::Comm(comm_).broadcast(renamed);
  if (!renamed) {
    open_ = false;
    closeAll();
    throw OutputError(path + ": cannot rename " + partial + " to it: " + std::strerror(errno));
  }
  last_flush_ = parallel::Comm::now();
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) inode_ = st.st_ino, device_ = st.st_dev;
}

void ResultWriter::layout(const system::System& sys) {
  xfer_ = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(xfer_, H5FD_MPIO_COLLECTIVE);
  stringAttribute(file_, "status", "running");
  numberAttribute(file_, "records", 0.0);
  numberAttribute(file_, "event_rows", 0.0);
  stringAttribute(file_, "format", "moorfarm results 1");
  stringAttribute(file_, "moorfarm", core::buildLine());  // version, commit, build, SIMD path
  stringAttribute(file_, "cpu", core::cpuModel());

  for (const char* g : {"/lines", "/points"})
    h5::group(H5Gcreate2(file_, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group create");

  const auto nl = static_cast<unsigned long long>(sys.reportedLines());
  const auto np = static_cast<unsigned long long>(sys.points().size());
  // Each rank writes the rows of the objects it owns (a reported line: its first piece's owner).
  const Runs line_rows = runsOf(sys.reportedLines(), [&](int r) { return sys.ownsLine(sys.pieces(r).front()); });
  const Runs point_rows = runsOf(static_cast<int>(sys.points().size()), [&](int p) { return sys.ownsPoint(p); });
  const Runs body_rows = runsOf(static_cast<int>(sys.bodies().size()), [&](int b) { return sys.ownsBody(b); });
  const Runs rod_rows = runsOf(static_cast<int>(sys.rods().size()), [&](int r) { return sys.ownsRod(r); });
  addChannel(time_ch_, "/time", {}, "s", "simulated time of each record", rank_ == 0 ? Runs{{0, 1}} : Runs{});
  addChannel(tension_a_, "/lines/tension_a", {nl}, "N",
             "magnitude of the force each line exerts on its end A attachment", line_rows);
  addChannel(tension_b_, "/lines/tension_b", {nl}, "N",
             "magnitude of the force each line exerts on its end B attachment", line_rows);
  std::vector<std::string> names;
  for (int r = 0; r < sys.reportedLines(); ++r) names.push_back(sys.reportedName(r));
  writeNames("/lines/names", names);
  names.clear();
  for (const auto& p : sys.points()) names.push_back(p.name);
  writeNames("/points/names", names);
  if (output_.points) {
    addChannel(point_pos_, "/points/position", {np, 3}, "m", "position of each point", point_rows);
    addChannel(point_force_, "/points/force", {np, 3}, "N", "net force all attached lines exert on each point", point_rows);
  }
  if (!sys.bodies().empty()) {
    h5::group(H5Gcreate2(file_, "/bodies", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group create");
    names.clear();
    for (const auto& b : sys.bodies()) names.push_back(b.name);
    writeNames("/bodies/names", names);
    const auto nb = static_cast<unsigned long long>(sys.bodies().size());
    addChannel(body_pose_, "/bodies/pose", {nb, 6}, "m, m, m, rad, rad, rad",
               "reference-point position x, y, z and orientation roll, pitch, yaw (R = Rz Ry Rx)", body_rows);
    addChannel(body_velocity_, "/bodies/velocity", {nb, 6}, "m/s, rad/s",
               "reference-point velocity and angular velocity, global axes", body_rows);
    addChannel(body_force_, "/bodies/force", {nb, 6}, "N, N m",
               "net force and moment about the reference point that the lines exert on the body", body_rows);
    if (sys.anyRotor())
      addChannel(body_rotor_, "/bodies/rotor", {nb, 2}, "m/s, N",
                 "wind speed at each body's hub (the undisturbed series) and its rotor's thrust; zeros without a rotor",
                 body_rows);
  }
  if (!sys.rods().empty()) {
    h5::group(H5Gcreate2(file_, "/rods", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group create");
    names.clear();
    for (const auto& r : sys.rods()) names.push_back(r.name);
    writeNames("/rods/names", names);
    // How each rod is held: a free or pinned rod has its own motion, the others follow their
    // body or platform (or stay put).
    names.clear();
    for (const auto& r : sys.rods()) {
      using model::RodKind;
      names.push_back(r.kind == RodKind::Fixed ? "fixed" : r.kind == RodKind::Coupled ? "coupled"
                      : r.kind == RodKind::Body ? "body" : r.kind == RodKind::Pinned ? "pinned" : "free");
    }
    writeNames("/rods/attachment", names);
    const auto nr = static_cast<unsigned long long>(sys.rods().size());
    addChannel(rod_ends_, "/rods/ends", {nr, 6}, "m", "positions of end A (x, y, z) and end B (x, y, z)", rod_rows);
    addChannel(rod_velocity_, "/rods/velocity", {nr, 6}, "m/s, rad/s",
               "velocity of end A and angular velocity, global axes", rod_rows);
    addChannel(rod_load_, "/rods/load", {nr, 6}, "N, N m",
               "force and moment about end A on the rod from gravity, the water and its lines", rod_rows);
  }
  if (sys.environment().waves.active()) {
    // The sea at every platform: prescribed platforms first (rank 0 writes them), then bodies.
    h5::group(H5Gcreate2(file_, "/waves", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group create");
    names.clear();
    for (const auto& p : sys.platforms()) names.push_back(p.name);
    for (const auto& b : sys.bodies()) names.push_back(b.name);
    writeNames("/waves/names", names);
    const int np_ = static_cast<int>(sys.platforms().size());
    const Runs rows = runsOf(static_cast<int>(names.size()),
                             [&](int i) { return i < np_ ? rank_ == 0 : sys.ownsBody(i - np_); });
    addChannel(wave_elevation_, "/waves/elevation", {static_cast<unsigned long long>(names.size())}, "m",
               "free-surface elevation at each platform's and body's reference point (x, y)", rows);
  }
  std::vector<long long> offsets{0}, seg_offsets{0};
  Runs node_rows, segment_rows;
  for (int r = 0; r < sys.reportedLines(); ++r) {
    const auto& l = sys.lines()[sys.pieces(r).front()];
    offsets.push_back(offsets.back() + l.segments() + 1);
    seg_offsets.push_back(seg_offsets.back() + l.segments());
    if (!sys.ownsLine(sys.pieces(r).front())) continue;
    node_rows.push_back({static_cast<unsigned long long>(offsets[r]), static_cast<unsigned long long>(l.segments() + 1)});
    segment_rows.push_back({static_cast<unsigned long long>(seg_offsets[r]), static_cast<unsigned long long>(l.segments())});
  }
  {
    // /events: one row per failed line end, in the order applied.
    const hid_t type = checkId(H5Tcreate(H5T_COMPOUND, sizeof(EventRow)), "events type");
    events_type_ = type;  // closed with the file's other handles (closeAll)
    const h5::Handle s16 = h5::stringType(16), s64 = h5::stringType(64), s128 = h5::stringType(128);
    H5Tinsert(type, "time", HOFFSET(EventRow, time), H5T_NATIVE_DOUBLE);
    H5Tinsert(type, "cause", HOFFSET(EventRow, cause), s16);
    H5Tinsert(type, "point", HOFFSET(EventRow, point), s64);
    H5Tinsert(type, "line", HOFFSET(EventRow, line), s64);
    H5Tinsert(type, "new_point", HOFFSET(EventRow, new_point), s128);
    H5Tinsert(type, "tension", HOFFSET(EventRow, tension), H5T_NATIVE_DOUBLE);
    const hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {16};
    const h5::Handle space = h5::space(H5Screate_simple(1, dims, maxdims));
    const h5::Handle dcpl = h5::plist(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(dcpl, 1, chunk);
    events_dset_ = checkId(H5Dcreate2(file_, "/events", type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "events create");
    stringAttribute(events_dset_, "description",
                    "line failures in the order applied: time [s], cause (time, tension or "
                    "breaking), the point the line let go of (or 'node K' for a mid-line split), the "
                    "line, the new free point its end hangs from (for a split, the first of two), "
                    "and the tension there just before [N]");
  }
  {
    // Which points each line hangs between when the run starts (a failure moves an end to a
    // new free point; /events says which and when).
    std::vector<long long> end_a, end_b;
    for (int r = 0; r < sys.reportedLines(); ++r) {
      end_a.push_back(sys.lineEndPoint(sys.pieces(r).front(), false));
      end_b.push_back(sys.lineEndPoint(sys.pieces(r).back(), true));
    }
    writeIndex("/lines/end_a_point", end_a, "the point (index into /points/names) end A is attached to at the start");
    writeIndex("/lines/end_b_point", end_b, "the point (index into /points/names) end B is attached to at the start");
  }
  if (output_.node_positions) {
    addChannel(node_pos_, "/lines/node_position", {static_cast<unsigned long long>(offsets.back()), 3}, "m",
               "node positions of all lines; line k owns rows node_offset[k] .. node_offset[k+1]-1, end A first", node_rows);
    writeIndex("/lines/node_offset", offsets, "first node row of each line in node_position (and the total)");
    // Each segment's two node rows, in segment order: the lines as polylines (the XDMF's topology).
    std::vector<long long> ends;
    for (std::size_t r = 0; r + 1 < offsets.size(); ++r)
      for (long long n = offsets[r]; n + 1 < offsets[r + 1]; ++n) ends.insert(ends.end(), {n, n + 1});
    writeIndex("/lines/segment_nodes", ends,
               "the node rows (into node_position) each segment joins, in segment order (segment_tension's columns)", 2);
  }
  if (output_.segment_tensions) {
    addChannel(seg_tension_, "/lines/segment_tension", {static_cast<unsigned long long>(seg_offsets.back())}, "N",
               "axial force (elastic + damping) in every segment; line k owns columns segment_offset[k] ..", segment_rows);
    writeIndex("/lines/segment_offset", seg_offsets, "first segment column of each line (and the total)");
  }
  // What the XDMF beside the file (io/Xdmf.hpp) will describe; its times come from the records.
  xdmf_.h5_name = std::filesystem::path(path_).filename().string();
  xdmf_.nodes = offsets.back();
  xdmf_.segments = seg_offsets.back();
  xdmf_.node_positions = output_.node_positions;
  xdmf_.segment_tensions = output_.segment_tensions;
  xdmf_.points = static_cast<long long>(sys.points().size());
  xdmf_.point_positions = output_.points;
  xdmf_.bodies = static_cast<long long>(sys.bodies().size());
  xdmf_.rods = static_cast<long long>(sys.rods().size());
}

void ResultWriter::closeAll() noexcept {
  for (Channel* ch : {&time_ch_, &tension_a_, &tension_b_, &point_pos_, &point_force_, &node_pos_,
                      &seg_tension_, &body_pose_, &body_velocity_, &body_force_, &body_rotor_, &rod_ends_,
                      &rod_velocity_, &rod_load_, &wave_elevation_})
    if (ch->dset >= 0) H5Dclose(ch->dset), ch->dset = -1;
  if (events_dset_ >= 0) H5Dclose(events_dset_), events_dset_ = -1;
  if (events_type_ >= 0) H5Tclose(events_type_), events_type_ = -1;
  if (xfer_ >= 0) H5Pclose(xfer_), xfer_ = -1;
  if (file_ >= 0) {
    if (broken_)
      abandoned_ = true;  // closing it fails, and leaves HDF5 unable to shut down cleanly
    else
      H5Fclose(file_);
    file_ = -1;
  }
}

ResultWriter::~ResultWriter() {
  if (open_) {
    try {
      finish("incomplete: the run was interrupted before it finished");
    } catch (...) {
    }
  }
  closeAll();
}

void ResultWriter::addChannel(Channel& ch, const std::string& name,
                              std::vector<unsigned long long> shape, const char* units,
                              const char* description, Runs runs) {
  ch.shape = shape;
  ch.runs = std::move(runs);
  ch.per_row = 1;
  for (std::size_t i = 1; i < shape.size(); ++i) ch.per_row *= shape[i];
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{static_cast<hsize_t>(block_)};
  for (auto s : shape) {
    dims.push_back(s);
    maxdims.push_back(s);
    chunk.push_back(std::max<hsize_t>(s, 1));
  }
  const h5::Handle space = h5::space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
  const h5::Handle dcpl = h5::plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  ch.dset = checkId(H5Dcreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "dataset create");
  stringAttribute(ch.dset, "units", units);
  stringAttribute(ch.dset, "description", description);
}

void ResultWriter::writeNames(const std::string& name, const std::vector<std::string>& names) {
  std::size_t width = 1;
  const std::vector<char> data = h5::packStrings(names, width);
  const h5::Handle type = h5::stringType(width);
  const hsize_t dims[1] = {names.size()};
  const h5::Handle space = h5::space(H5Screate_simple(1, dims, nullptr));
  const h5::Handle d = h5::dataset(H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "names create");
  if (!names.empty()) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, xfer_, data.data()), "names write");
}

void ResultWriter::writeIndex(const std::string& name, const std::vector<long long>& values, const char* description,
                              int columns) {
  const hsize_t dims[2] = {values.size() / static_cast<hsize_t>(columns), static_cast<hsize_t>(columns)};
  const h5::Handle space = h5::space(H5Screate_simple(columns > 1 ? 2 : 1, dims, nullptr));
  const h5::Handle d = h5::dataset(H5Dcreate2(file_, name.c_str(), H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "index create");
  if (!values.empty()) check(H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, xfer_, values.data()), "index write");
  stringAttribute(d, "description", description);
}

void ResultWriter::record(double t, const system::System& sys) {
  const double t0 = parallel::Comm::now();
  struct Clock {
    double t0;
    double& total;
    ~Clock() { total += parallel::Comm::now() - t0; }
  } clock{t0, seconds_};
  time_.push_back(t);
  if (rank_ == 0) time_ch_.buffer.push_back(t);
  // Only what this rank owns, in index order (the order of its rows in the file).
  for (int r = 0; r < sys.reportedLines(); ++r) {
    if (!sys.ownsLine(sys.pieces(r).front())) continue;
    tension_a_.buffer.push_back(sys.reportedTension(r, false));
    tension_b_.buffer.push_back(sys.reportedTension(r, true));
  }
  if (output_.points) {
    for (int p = 0; p < static_cast<int>(sys.points().size()); ++p) {
      if (!sys.ownsPoint(p)) continue;
      const Vec3 r = sys.pointPosition(p), f = sys.pointForce(p);
      point_pos_.buffer.insert(point_pos_.buffer.end(), r.data(), r.data() + 3);
      point_force_.buffer.insert(point_force_.buffer.end(), f.data(), f.data() + 3);
    }
  }
  for (int b = 0; b < static_cast<int>(sys.bodies().size()); ++b) {
    if (!sys.ownsBody(b)) continue;
    const model::Pose& pose = sys.bodyPose(b);
    const Vec3 angles = pose.rollPitchYaw();
    const double pose6[6] = {pose.position.x(), pose.position.y(), pose.position.z(), angles.x(), angles.y(), angles.z()};
    body_pose_.buffer.insert(body_pose_.buffer.end(), pose6, pose6 + 6);
    body_velocity_.buffer.insert(body_velocity_.buffer.end(), pose.velocity.data(), pose.velocity.data() + 3);
    body_velocity_.buffer.insert(body_velocity_.buffer.end(), pose.omega.data(), pose.omega.data() + 3);
    const core::Vec6 f = sys.bodyMooringLoad(b);
    body_force_.buffer.insert(body_force_.buffer.end(), f.data(), f.data() + 6);
    if (body_rotor_.dset >= 0) {
      const auto rotor = sys.rotorState(b);
      body_rotor_.buffer.insert(body_rotor_.buffer.end(), rotor.begin(), rotor.end());
    }
  }
  for (int r = 0; r < static_cast<int>(sys.rods().size()); ++r) {
    if (!sys.ownsRod(r)) continue;
    const model::Pose& pose = sys.rodPose(r);
    const Vec3 a = sys.rodEnd(r, false), b = sys.rodEnd(r, true);
    rod_ends_.buffer.insert(rod_ends_.buffer.end(), a.data(), a.data() + 3);
    rod_ends_.buffer.insert(rod_ends_.buffer.end(), b.data(), b.data() + 3);
    rod_velocity_.buffer.insert(rod_velocity_.buffer.end(), pose.velocity.data(), pose.velocity.data() + 3);
    rod_velocity_.buffer.insert(rod_velocity_.buffer.end(), pose.omega.data(), pose.omega.data() + 3);
    const core::Vec6& f = sys.rodLoad(r);
    rod_load_.buffer.insert(rod_load_.buffer.end(), f.data(), f.data() + 6);
  }
  if (wave_elevation_.dset >= 0) {
    const auto& waves = sys.environment().waves;
    if (rank_ == 0)
      for (const auto& p : sys.platforms()) {
        const Vec3 r = p.pose(t).position;
        wave_elevation_.buffer.push_back(waves.elevation(r.x(), r.y(), t));
      }
    for (int b = 0; b < static_cast<int>(sys.bodies().size()); ++b)
      if (sys.ownsBody(b)) {
        const Vec3& r = sys.bodyPose(b).position;
        wave_elevation_.buffer.push_back(waves.elevation(r.x(), r.y(), t));
      }
  }
  // A line split by a break is still one reported line: its pieces' nodes and segments in
  // order (the split node's row shows piece A's end; piece B's is its break point).
  if (output_.node_positions) {
    for (int r = 0; r < sys.reportedLines(); ++r) {
      if (!sys.ownsLine(sys.pieces(r).front())) continue;
      bool first = true;
      for (int k : sys.pieces(r)) {
        const auto& l = sys.lines()[k];
        for (int i = first ? 0 : 1; i <= l.segments(); ++i) {
          const Vec3 p = l.nodePosition(i);
          node_pos_.buffer.insert(node_pos_.buffer.end(), p.data(), p.data() + 3);
        }
        first = false;
      }
    }
  }
  if (output_.segment_tensions) {
    for (int r = 0; r < sys.reportedLines(); ++r)
      if (sys.ownsLine(sys.pieces(r).front()))
        for (int k : sys.pieces(r))
          for (int i = 0; i < sys.lines()[k].segments(); ++i)
            seg_tension_.buffer.push_back(sys.lines()[k].segmentTension(i));
  }
  // A block of records, or the wall time since the last flush (rank 0's clock, so that every
  // rank flushes at the same record: the flush is collective).
  int due = static_cast<int>(time_.size()) >= block_;
  if (!due) {
    due = rank_ == 0 && parallel::Comm::now() - last_flush_ >= kFlushSeconds;
    due = parallel::Comm(comm_).broadcast(due);
  }
  if (due) {
    errno = 0;
    try {
      flush();
    } catch (const std::exception& e) {
      broken_ = true;  // finish() only marks and closes the file then
      writeFailed(e, errno);
    }
  }
}

void ResultWriter::event(const system::FailureEvent& e, const system::System& sys) {
  EventRow row{};
  row.time = e.time;
  row.tension = e.tension;
  auto put = [](char* dst, std::size_t n, const std::string& src) {
    std::copy_n(src.c_str(), std::min(n - 1, src.size()), dst);
  };
  put(row.cause, sizeof row.cause, e.cause);
  put(row.point, sizeof row.point,
      e.point >= 0 ? sys.points()[e.point].name : "node " + std::to_string(e.node));
  put(row.line, sizeof row.line, sys.reportedName(e.line));
  put(row.new_point, sizeof row.new_point, sys.points()[e.new_point].name);
  events_.push_back(row);
}

void ResultWriter::flush() {
  // Collective: every rank extends every dataset alike and writes its own selection (possibly
  // none). Events are the same on every rank; rank 0 writes them.
  const auto n = static_cast<hsize_t>(time_.size());
  if (n == 0 && events_.empty()) return;
  if (!events_.empty()) {
    const hsize_t start[1] = {static_cast<hsize_t>(events_written_)}, count[1] = {events_.size()};
    const hsize_t dims[1] = {start[0] + count[0]};
    check(H5Dset_extent(events_dset_, dims), "events extend");
    const h5::Handle fspace = h5::space(H5Dget_space(events_dset_));
    const h5::Handle mspace = h5::space(H5Screate_simple(1, count, nullptr));
    if (rank_ == 0) {
      H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
    } else {
      H5Sselect_none(fspace);
      H5Sselect_none(mspace);
    }
    check(H5Dwrite(events_dset_, events_type_, mspace, fspace, xfer_, events_.data()), "events write");
    events_written_ += static_cast<long>(events_.size());
    events_.clear();
  }
  for (Channel* ch : {&time_ch_, &tension_a_, &tension_b_, &point_pos_, &point_force_, &node_pos_,
                      &seg_tension_, &body_pose_, &body_velocity_, &body_force_, &body_rotor_, &rod_ends_,
                      &rod_velocity_, &rod_load_, &wave_elevation_}) {
    if (ch->dset < 0 || n == 0) continue;
    std::vector<hsize_t> dims{static_cast<hsize_t>(written_) + n}, start{static_cast<hsize_t>(written_)}, count{n};
    for (auto s : ch->shape) {
      dims.push_back(s);
      start.push_back(0);
      count.push_back(s);
    }
    check(H5Dset_extent(ch->dset, dims.data()), "dataset extend");
    const h5::Handle fspace = h5::space(H5Dget_space(ch->dset));
    H5Sselect_none(fspace);
    hsize_t rows = 0;
    for (const auto& [first, length] : ch->runs) {
      if (!ch->shape.empty()) {
        start[1] = first;
        count[1] = length;
      }
      H5Sselect_hyperslab(fspace, H5S_SELECT_OR, start.data(), nullptr, count.data(), nullptr);
      rows += ch->shape.empty() ? 1 : length;
    }
    const hsize_t values = n * rows * ch->per_row;
    const hsize_t mdims[1] = {std::max<hsize_t>(values, 1)};
    const h5::Handle mspace = h5::space(H5Screate_simple(1, mdims, nullptr));
    if (values == 0) H5Sselect_none(mspace);
    if (ch->buffer.size() != values) throw std::logic_error("result writer: a channel's buffer does not match its rows");
    check(H5Dwrite(ch->dset, H5T_NATIVE_DOUBLE, mspace, fspace, xfer_, ch->buffer.data()), "dataset write");
    ch->buffer.clear();
  }
  written_ += static_cast<long>(n);
  if (rank_ == 0) xdmf_.times.insert(xdmf_.times.end(), time_.begin(), time_.end());
  time_.clear();
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "file flush");
  // Only now that the records, their chunk index and the file's end of allocation are all in
  // the file does it say it holds them, in a second flush. A kill inside the first can leave
  // the newest chunks indexed past the end of allocation that the file records (HDF5 writes
  // its metadata in no fixed order and parallel HDF5 has no journal; seen once: h5py's "addr
  // overflow" reading /time); the counts on disk are then still the last flush's, and the
  // rows below them were complete before it began.
  numberAttribute(file_, "records", static_cast<double>(written_));
  numberAttribute(file_, "event_rows", static_cast<double>(events_written_));
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "file flush");
  last_flush_ = parallel::Comm::now();
}

void ResultWriter::checkpoint() {
  if (!open_) return;
  errno = 0;
  try {
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "file flush");
  } catch (const std::exception& e) {
    writeFailed(e, errno);
  }
}

void ResultWriter::setAttribute(const std::string& name, const std::string& value) {
  stringAttribute(file_, name.c_str(), value);
}

void ResultWriter::setAttribute(const std::string& name, double value) {
  numberAttribute(file_, name.c_str(), value);
}

void ResultWriter::finish(const std::string& status) {
  if (!open_) return;
  open_ = false;
  errno = 0;
  try {
    if (broken_) throw std::runtime_error("an earlier write failed");
    flush();
    stringAttribute(file_, "status", status);
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "file flush");
  } catch (const std::exception& e) {
    const int err = errno;
    // Say so in the file where that can still be written (not on a full disk, as a rule).
    try {
      stringAttribute(file_, "status", "failed: writing the results failed: " + h5::whyWriteFailed(path_, err));
    } catch (...) {
    }
    broken_ = true;
    closeAll();
    writeFailed(e, err);
  }
  closeAll();
  // The XDMF beside it, for ParaView: the records the file holds (a failed run's too).
  if (rank_ == 0 && xdmf_.any()) {
    try {
      writeXdmf(xdmfPath(path_), xdmf_);
    } catch (const OutputError& e) {
      std::cerr << "moorfarm: warning: " << e.what() << " (the result file is complete without it)\n";
    }
  } else if (rank_ == 0) {
    removeOwnXdmf(xdmfPath(path_));  // an earlier run's, which this file's arrays no longer match
  }
  // A file removed (or replaced) while the run wrote it took the records with it: say so.
  struct stat st {};
  if (inode_ != 0 && (::stat(path_.c_str(), &st) != 0 || st.st_ino != inode_ || st.st_dev != device_))
    throw OutputError(path_ + ": the result file was removed or replaced while the run wrote it; its records are lost");
}

}  // namespace moorfarm::io
