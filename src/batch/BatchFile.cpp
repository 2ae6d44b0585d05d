#include "batch/BatchFile.hpp"

#include "core/BuildInfo.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "batch/Statistics.hpp"
#include "core/Error.hpp"
#include "io/Hdf5.hpp"
#include "parallel/WorkQueue.hpp"

namespace moorfarm::batch {
namespace {

using io::h5::check;
using io::h5::checkId;

constexpr std::size_t kErrorWidth = 480;  // bytes kept of a failed case's message
const char* const kFormat = "moorfarm batch 1";

enum class Kind { Real, Integer, Text };

/// A per-case dataset: [cases] followed by `shape`.
struct Spec {
  const char* name;
  Kind kind;
  std::vector<hsize_t> shape;
  const char* units;
  const char* description;
};

/// Every per-case dataset of a layout, in a fixed order.
std::vector<Spec> caseDatasets(int lines, int bodies, int capacity, long records, const SeriesChoice& series) {
  const hsize_t L = lines, B = bodies, E = capacity, R = records;
  std::vector<Spec> v = {
      {"/cases/status", Kind::Integer, {}, "", "0 pending, 1 finished, 2 failed (see /cases/error)"},
      {"/cases/error", Kind::Text, {}, "", "why a failed case failed (its first 480 bytes)"},
      {"/cases/wall_time", Kind::Real, {}, "s", "wall-clock time the case took"},
      {"/cases/ranks", Kind::Integer, {}, "", "ranks in the group that ran the case"},
      {"/cases/steps", Kind::Integer, {}, "", "time steps taken"},
      {"/cases/t_end", Kind::Real, {}, "s", "simulated time reached"},
      {"/cases/statics_iterations", Kind::Integer, {}, "", "iterations of the static solve"},
      {"/cases/statics_residual", Kind::Real, {}, "m/s^2", "largest node acceleration left by the static solve"},
      {"/cases/statics_from", Kind::Integer, {}, "",
       "the case whose static solve gave this equilibrium (itself, or an earlier case differing only in the sea, "
       "failures, duration or output); -1 without statics"},
      {"/cases/accuracy_predicted", Kind::Real, {}, "",
       "with solver.accuracy: the pilot's predicted relative tension error of the case (0 without)"},
      {"/cases/accuracy_check_error", Kind::Real, {}, "",
       "with solver.accuracy: the largest error of the case's in-run checks, spans run again at half the step "
       "(0 when none ran)"},
      {"/summary/tension_max", Kind::Real, {L, 2}, "N", "largest tension at end A and end B over the records"},
      {"/summary/tension_mean", Kind::Real, {L, 2}, "N", "mean tension at end A and end B over the records"},
      {"/summary/tension_std", Kind::Real, {L, 2}, "N", "standard deviation of the end tensions over the records"},
      {"/summary/seabed_clearance", Kind::Real, {L}, "m",
       "smallest height of a line's inner nodes above the seabed over the records (negative: in contact)"},
      {"/summary/surface_clearance", Kind::Real, {L}, "m",
       "smallest depth of a line's inner nodes below the wave surface over the records"},
      {"/summary/line_failed", Kind::Integer, {L}, "", "1 when the line had a failure"},
      {"/events/count", Kind::Integer, {}, "", "failure events in the case (rows beyond the capacity are not kept)"},
      {"/events/time", Kind::Real, {E}, "s", "time of each failure"},
      {"/events/line", Kind::Integer, {E}, "", "the failed line, an index into /lines/names"},
      {"/events/end", Kind::Integer, {E}, "", "0 end A let go, 1 end B, -1 split mid-line"},
      {"/events/node", Kind::Integer, {E}, "", "the node a mid-line split happened at, -1 at an attachment"},
      {"/events/cause", Kind::Integer, {E}, "", "0 time, 1 tension, 2 breaking strength"},
      {"/events/tension", Kind::Real, {E}, "N", "tension just before the failure"},
  };
  if (series.line_tension) v.push_back({"/series/line_tension", Kind::Real, {R, L, 2}, "N", "end A and end B tension of every line"});
  if (series.body_pose && B > 0)
    v.push_back({"/series/body_pose", Kind::Real, {R, B, 6}, "m, m, m, rad, rad, rad", "x, y, z, roll, pitch, yaw of every body"});
  if (series.wave_elevation && B > 0)
    v.push_back({"/series/wave_elevation", Kind::Real, {R, B}, "m", "wave surface above every body's reference point"});
  return v;
}

hid_t memType(Kind k) { return k == Kind::Real ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT; }

hid_t openFile(const std::string& path, MPI_Comm comm, unsigned flags) {
  const io::h5::Handle fapl = io::h5::plist(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  return H5Fopen(path.c_str(), flags, fapl);
}

/// A whole dataset written by the calling rank alone (a table fixed at the start).
void writeTable(hid_t file, const char* name, hid_t type, std::vector<hsize_t> dims, const void* data, bool writer,
                const char* description) {
  const io::h5::Handle space = io::h5::space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  const io::h5::Handle d = io::h5::dataset(H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
  io::h5::stringAttribute(d, "description", description);
  hsize_t n = 1;
  for (auto s : dims) n *= s;
  if (writer && n > 0) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

void writeStrings(hid_t file, const char* name, const std::vector<std::string>& values, bool writer, const char* description) {
  std::size_t width = 1;
  const std::vector<char> data = io::h5::packStrings(values, width);
  writeTable(file, name, io::h5::stringType(width), {values.size()}, data.data(), writer, description);
}

std::string seriesNames(const SeriesChoice& s) {
  std::string n;
  for (auto [on, name] : {std::pair{s.line_tension, "line_tension"}, {s.body_pose, "body_pose"}, {s.wave_elevation, "wave_elevation"}})
    if (on) n += (n.empty() ? "" : ",") + std::string(name);
  return n;
}

template <class T>
std::vector<T> readAll(hid_t file, const char* name, hid_t type) {
  const io::h5::Handle d = io::h5::dataset(H5Dopen2(file, name, H5P_DEFAULT), name);
  const io::h5::Handle space = io::h5::space(H5Dget_space(d), name);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!v.empty()) check(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  return v;
}

/// The size of a dataset along one axis.
hsize_t extent(hid_t file, const char* name, int axis) {
  const io::h5::Handle d = io::h5::dataset(H5Dopen2(file, name, H5P_DEFAULT), name);
  const io::h5::Handle space = io::h5::space(H5Dget_space(d), name);
  hsize_t dims[8] = {};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  return dims[axis];
}

}  // namespace

BatchFile::BatchFile(const std::string& path, MPI_Comm comm, const BatchLayout& layout)
    : path_(path), comm_(comm) {
  rank_ = parallel::Comm(comm_).rank();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by our checks instead
  cases_ = static_cast<int>(layout.labels.size());
  lines_ = static_cast<int>(layout.line_names.size());
  bodies_ = static_cast<int>(layout.body_names.size());
  records_ = static_cast<long>(layout.record_times.size());
  event_capacity_ = 2 * lines_ + 8;
  series_ = layout.series;
  if (const std::string problem = io::h5::outputPathProblem(path); !problem.empty())
    throw InputError(path + ": cannot write the batch file there: " + problem);
  const std::string tmp = path + ".partial";
  const bool writer = rank_ == 0;
  {
    const io::h5::Handle fapl = io::h5::plist(H5Pcreate(H5P_FILE_ACCESS));
    H5Pset_fapl_mpio(fapl, comm_, MPI_INFO_NULL);
    file_ = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  }
  if (file_ < 0) throw InputError(tmp + ": cannot create the batch file (check the directory exists and is writable)");
  errno = 0;
  try {
    writeLayout(layout, writer);
  } catch (const std::exception& e) {
    // Nothing of the batch is in it yet: the partial file goes (HDF5 may not close it).
    const int err = errno;
    abandoned_ = true;
    file_ = -1;
    if (rank_ == 0) std::remove(tmp.c_str());
    throw OutputError(path + ": creating the batch file failed: " + io::h5::whyWriteFailed(tmp, err) + " (" + e.what() + ")");
  }
  int renamed = 1;
  if (rank_ == 0) renamed = std::rename(tmp.c_str(), path.c_str()) == 0;
  renamed = parallel::Comm(comm_).broadcast(renamed);
  if (!renamed) throw InputError(path + ": cannot rename " + tmp + " to it");
  file_ = openFile(path, comm_, H5F_ACC_RDWR);
  if (file_ < 0) throw InputError(path + ": cannot reopen the batch file just written");
  status_.assign(cases_, kPending);
  openDatasets();
}

void BatchFile::writeLayout(const BatchLayout& layout, bool writer) {
  io::h5::stringAttribute(file_, "format", kFormat);
  io::h5::stringAttribute(file_, "status", "running");
  io::h5::stringAttribute(file_, "moorfarm", core::buildLine());  // version, commit, build, SIMD path
  io::h5::stringAttribute(file_, "cpu", core::cpuModel());
  io::h5::stringAttribute(file_, "job", layout.job);
  io::h5::stringAttribute(file_, "farm", layout.farm);
  io::h5::stringAttribute(file_, "digest", layout.digest);
  io::h5::stringAttribute(file_, "series", seriesNames(series_));
  io::h5::numberAttribute(file_, "cases", cases_);
  io::h5::numberAttribute(file_, "event_capacity", event_capacity_);
  for (const char* g : {"/cases", "/summary", "/events", "/lines", "/bodies", "/series"})
    io::h5::group(H5Gcreate2(file_, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), g);
  // The tables fixed at the start, written by rank 0.
  const hsize_t n = cases_;
  writeStrings(file_, "/cases/label", layout.labels, writer, "what each case varies");
  writeStrings(file_, "/cases/overrides", layout.overrides, writer, "every override the case applies to the farm, '; '-joined");
  writeStrings(file_, "/cases/parameter_names", layout.parameter_names, writer, "the keys the job varies");
  writeTable(file_, "/cases/parameters", H5T_NATIVE_DOUBLE, {n, layout.parameter_names.size()}, layout.parameters.data(),
             writer, "each case's value of every varied key (NaN where it is not a number)");
  writeStrings(file_, "/lines/names", layout.line_names, writer, "lines as the farm names them");
  writeTable(file_, "/lines/end_position", H5T_NATIVE_DOUBLE, {static_cast<hsize_t>(lines_), 2, 3}, layout.line_ends.data(),
             writer, "end A and end B of every line as placed in the first case, before statics [m]");
  writeStrings(file_, "/bodies/names", layout.body_names, writer, "bodies as the farm names them");
  writeTable(file_, "/series/time", H5T_NATIVE_DOUBLE, {static_cast<hsize_t>(records_)}, layout.record_times.data(), writer,
             "time of each record of the series [s]");
  // The per-case datasets: contiguous, allocated and filled now (pending, NaN, -1), so that a
  // case's rows are plain independent writes that never change the file's structure.
  for (const Spec& s : caseDatasets(lines_, bodies_, event_capacity_, records_, series_)) {
    std::vector<hsize_t> dims{n};
    dims.insert(dims.end(), s.shape.begin(), s.shape.end());
    const io::h5::Handle space = io::h5::space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    const io::h5::Handle dcpl = io::h5::plist(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_layout(dcpl, H5D_CONTIGUOUS);
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_EARLY);
    H5Pset_fill_time(dcpl, H5D_FILL_TIME_ALLOC);
    const io::h5::Handle type = s.kind == Kind::Text ? io::h5::stringType(kErrorWidth) : io::h5::type(H5Tcopy(memType(s.kind)));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const int zero = 0, minus_one = -1;
    const bool event_row = std::string(s.name).rfind("/events/", 0) == 0 && std::string(s.name) != "/events/count";
    if (s.kind == Kind::Real) H5Pset_fill_value(dcpl, type, &nan);
    if (s.kind == Kind::Integer) H5Pset_fill_value(dcpl, type, event_row ? &minus_one : &zero);
    const io::h5::Handle d = io::h5::dataset(H5Dcreate2(file_, s.name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), s.name);
    io::h5::stringAttribute(d, "units", s.units);
    io::h5::stringAttribute(d, "description", s.description);
  }
  check(H5Fclose(file_), "batch file close");
  file_ = -1;
}

BatchFile::BatchFile(const std::string& path, MPI_Comm comm, const std::string& digest, int cases)
    : path_(path), comm_(comm) {
  rank_ = parallel::Comm(comm_).rank();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = openFile(path, comm_, H5F_ACC_RDWR);
  if (file_ < 0) throw InputError(path + ": cannot open it to resume (not an HDF5 file, or not writable)");
  auto refuse = [&](const std::string& why) {
    H5Fclose(file_);
    file_ = -1;
    throw InputError(path + ": cannot resume: " + why);
  };
  if (io::h5::readStringAttribute(file_, "format") != kFormat) refuse("it is not a moorfarm batch file");
  const std::string found = io::h5::readStringAttribute(file_, "digest");
  if (found != digest)
    refuse("it was written for a different job (digest " + found + ", this job " + digest +
           "): the job file, the farm file or --set changed since; remove it or choose another -o");
  status_ = readAll<int>(file_, "/cases/status", H5T_NATIVE_INT);
  if (static_cast<int>(status_.size()) != cases) refuse("it holds " + std::to_string(status_.size()) + " cases, the job " + std::to_string(cases));
  cases_ = cases;
  lines_ = static_cast<int>(extent(file_, "/summary/line_failed", 1));
  bodies_ = static_cast<int>(extent(file_, "/bodies/names", 0));
  records_ = static_cast<long>(extent(file_, "/series/time", 0));
  const std::string names = io::h5::readStringAttribute(file_, "series");
  series_.line_tension = names.find("line_tension") != std::string::npos;
  series_.body_pose = names.find("body_pose") != std::string::npos;
  series_.wave_elevation = names.find("wave_elevation") != std::string::npos;
  event_capacity_ = 2 * lines_ + 8;
  openDatasets();
}

BatchFile::~BatchFile() { closeAll(); }

void BatchFile::openDatasets() {
  // Opened once by every rank, so the leaders' writes need no collective call.
  for (const Spec& s : caseDatasets(lines_, bodies_, event_capacity_, records_, series_))
    dsets_.emplace_back(s.name, checkId(H5Dopen2(file_, s.name, H5P_DEFAULT), s.name));
}

void BatchFile::closeAll() {
  for (auto& [name, d] : dsets_) H5Dclose(d);
  dsets_.clear();
  if (file_ >= 0) H5Fclose(file_);
  file_ = -1;
}

void BatchFile::writeRow(const char* name, int c, const void* data, long long memtype) {
  hid_t d = -1;
  for (const auto& [n, id] : dsets_)
    if (n == name) d = id;
  if (d < 0) throw std::logic_error(std::string("batch file: no dataset ") + name);
  const io::h5::Handle fspace = io::h5::space(H5Dget_space(d), name);
  const int rank = H5Sget_simple_extent_ndims(fspace);
  std::vector<hsize_t> dims(rank), start(rank, 0), count(rank);
  H5Sget_simple_extent_dims(fspace, dims.data(), nullptr);
  count = dims;
  start[0] = static_cast<hsize_t>(c);
  count[0] = 1;
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  hsize_t values = 1;
  for (int i = 1; i < rank; ++i) values *= dims[i];
  const io::h5::Handle mspace = io::h5::space(H5Screate_simple(1, &values, nullptr), name);
  check(H5Dwrite(d, memtype, mspace, fspace, H5P_DEFAULT, data), name);
}

void BatchFile::write(int c, const CaseOutcome& o, const CaseSummary* s) {
  const double t0 = parallel::Comm::now();
  if (s) {
    if (s->lines != lines_)
      throw std::logic_error("batch file: the case's line count differs from the file's");
    writeRow("/summary/tension_max", c, s->tension_max.data(), H5T_NATIVE_DOUBLE);
    writeRow("/summary/tension_mean", c, s->tension_mean.data(), H5T_NATIVE_DOUBLE);
    writeRow("/summary/tension_std", c, s->tension_std.data(), H5T_NATIVE_DOUBLE);
    writeRow("/summary/seabed_clearance", c, s->seabed_clearance.data(), H5T_NATIVE_DOUBLE);
    writeRow("/summary/surface_clearance", c, s->surface_clearance.data(), H5T_NATIVE_DOUBLE);
    std::vector<int> failed(lines_, 0);
    for (const EventRecord& e : s->events) failed[e.line] = 1;
    writeRow("/summary/line_failed", c, failed.data(), H5T_NATIVE_INT);
    const int count = static_cast<int>(s->events.size());
    std::vector<double> time(event_capacity_, std::numeric_limits<double>::quiet_NaN()), tension = time;
    std::vector<int> line(event_capacity_, -1), end = line, node = line, cause = line;
    for (int i = 0; i < std::min(count, event_capacity_); ++i) {
      const EventRecord& e = s->events[i];
      time[i] = e.time, tension[i] = e.tension, line[i] = e.line, end[i] = e.end, node[i] = e.node, cause[i] = e.cause;
    }
    writeRow("/events/count", c, &count, H5T_NATIVE_INT);
    writeRow("/events/time", c, time.data(), H5T_NATIVE_DOUBLE);
    writeRow("/events/line", c, line.data(), H5T_NATIVE_INT);
    writeRow("/events/end", c, end.data(), H5T_NATIVE_INT);
    writeRow("/events/node", c, node.data(), H5T_NATIVE_INT);
    writeRow("/events/cause", c, cause.data(), H5T_NATIVE_INT);
    writeRow("/events/tension", c, tension.data(), H5T_NATIVE_DOUBLE);
    if (series_.line_tension) writeRow("/series/line_tension", c, s->series_tension.data(), H5T_NATIVE_DOUBLE);
    if (series_.body_pose && bodies_ > 0) writeRow("/series/body_pose", c, s->series_pose.data(), H5T_NATIVE_DOUBLE);
    if (series_.wave_elevation && bodies_ > 0)
      writeRow("/series/wave_elevation", c, s->series_elevation.data(), H5T_NATIVE_DOUBLE);
  }
  char error[kErrorWidth] = {};
  o.error.copy(error, kErrorWidth);
  writeRow("/cases/error", c, error, io::h5::stringType(kErrorWidth));
  const long long steps = o.steps;
  const int steps_int = static_cast<int>(std::min<long long>(steps, std::numeric_limits<int>::max()));
  writeRow("/cases/wall_time", c, &o.wall_time, H5T_NATIVE_DOUBLE);
  writeRow("/cases/ranks", c, &o.ranks, H5T_NATIVE_INT);
  writeRow("/cases/steps", c, &steps_int, H5T_NATIVE_INT);
  writeRow("/cases/t_end", c, &o.t_end, H5T_NATIVE_DOUBLE);
  writeRow("/cases/statics_iterations", c, &o.statics_iterations, H5T_NATIVE_INT);
  writeRow("/cases/statics_residual", c, &o.statics_residual, H5T_NATIVE_DOUBLE);
  writeRow("/cases/statics_from", c, &o.statics_from, H5T_NATIVE_INT);
  writeRow("/cases/accuracy_predicted", c, &o.accuracy_predicted, H5T_NATIVE_DOUBLE);
  writeRow("/cases/accuracy_check_error", c, &o.accuracy_check_error, H5T_NATIVE_DOUBLE);
  // Last: the status that says the rows above are complete.
  writeRow("/cases/status", c, &o.status, H5T_NATIVE_INT);
  seconds_ += parallel::Comm::now() - t0;
}

std::pair<int, int> BatchFile::finish() {
  closeAll();
  parallel::Comm(comm_).barrier();
  int counts[3] = {0, 0, 0};  // done, failed, ok
  std::string failure;
  if (rank_ == 0) {
    const std::string copy = path_ + ".statistics.partial";
    errno = 0;
    try {
      // On one rank now, through the default driver: the statistics and the status, into a
      // copy that replaces the file once it is closed.
      std::filesystem::copy_file(path_, copy, std::filesystem::copy_options::overwrite_existing);
      const hid_t f = checkId(H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "batch file copy open");
      const auto status = readAll<int>(f, "/cases/status", H5T_NATIVE_INT);
      const auto tmax = readAll<double>(f, "/summary/tension_max", H5T_NATIVE_DOUBLE);
      const auto failed = readAll<int>(f, "/summary/line_failed", H5T_NATIVE_INT);
      const BatchStatistics st = computeStatistics(status, lines_, tmax, failed);
      if (H5Lexists(f, "/statistics", H5P_DEFAULT) > 0) H5Ldelete(f, "/statistics", H5P_DEFAULT);
      io::h5::Handle g = io::h5::group(H5Gcreate2(f, "/statistics", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "statistics group");
      io::h5::numberAttribute(g, "cases_done", st.done);
      io::h5::numberAttribute(g, "cases_failed", st.failed);
      const hsize_t m = st.done, L = lines_;
      writeTable(f, "/statistics/exceedance_probability", H5T_NATIVE_DOUBLE, {m}, st.exceedance.data(), true,
                 "exceedance probability of the i-th smallest value of the sorted tables, 1 - i/(cases + 1)");
      writeTable(f, "/statistics/line_tension_max_sorted", H5T_NATIVE_DOUBLE, {L, m}, st.line_tension_sorted.data(), true,
                 "per line, each finished case's largest tension (either end, over time), ascending [N]");
      writeTable(f, "/statistics/farm_tension_max_sorted", H5T_NATIVE_DOUBLE, {m}, st.farm_tension_sorted.data(), true,
                 "each finished case's largest tension in any line, ascending [N]");
      writeTable(f, "/statistics/failures_probability", H5T_NATIVE_DOUBLE, {L + 1}, st.failures_probability.data(), true,
                 "probability that exactly k lines failed, k = 0..lines");
      writeTable(f, "/statistics/cascade_size_probability", H5T_NATIVE_DOUBLE, {st.cascade_probability.size()},
                 st.cascade_probability.data(), true,
                 "among cases where a line failed, probability that k more lines failed after the first, k = 0..lines-1");
      writeTable(f, "/statistics/line_failure_probability", H5T_NATIVE_DOUBLE, {L}, st.line_failure_probability.data(), true,
                 "probability that each line failed");
      g.reset();
      const int pending = static_cast<int>(status.size()) - st.done - st.failed;
      io::h5::stringAttribute(f, "status", pending == 0 ? "complete" : "incomplete: " + std::to_string(pending) + " cases pending");
      io::h5::numberAttribute(f, "cases_done", st.done);
      io::h5::numberAttribute(f, "cases_failed", st.failed);
      if (H5Fclose(f) < 0) {
        abandoned_ = true;
        throw std::runtime_error("HDF5: batch file copy close failed");
      }
      if (std::rename(copy.c_str(), path_.c_str()) != 0) throw std::runtime_error("renaming the copy over the batch file failed");
      counts[0] = st.done, counts[1] = st.failed, counts[2] = 1;
    } catch (const std::exception& e) {
      failure = io::h5::whyWriteFailed(copy, errno) + " (" + e.what() + ")";
      std::remove(copy.c_str());
      counts[2] = 0;
    }
  }
  parallel::Comm(comm_).broadcast(counts, 3);
  if (!counts[2])
    throw OutputError(path_ + ": writing the batch statistics failed" + (failure.empty() ? "" : ": " + failure) +
                      "; the file holds every finished case as before, and --resume writes them again");
  return {counts[0], counts[1]};
}

}  // namespace moorfarm::batch
