#pragma once
// Small helpers over the HDF5 C API shared by the result file and the batch file: failures
// become exceptions, and string and number attributes are written in one call.
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace moorfarm::io::h5 {

inline void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}
inline hid_t checkId(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  return id;
}

/// An HDF5 identifier that closes itself (with the close call of its kind) when it goes out of
/// scope, also when a check throws on the way. Move-only; `get()` or the conversion passes it
/// to the C API. The long-lived handles of a file whose writes may fail (ResultWriter's and
/// BatchFile's file and datasets) are closed by their owners instead, which may have to leave
/// such a file unclosed.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) reset(), id_ = o.id_, close_ = o.close_, o.id_ = -1;
    return *this;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }  // NOLINT: passed to the C API as it is
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// Owning handles of each kind; `what` names the call in the exception when the id is invalid.
inline Handle space(hid_t id, const char* what = "dataspace") { return Handle(checkId(id, what), H5Sclose); }
inline Handle type(hid_t id, const char* what = "datatype") { return Handle(checkId(id, what), H5Tclose); }
inline Handle attribute(hid_t id, const char* what = "attribute") { return Handle(checkId(id, what), H5Aclose); }
inline Handle dataset(hid_t id, const char* what = "dataset") { return Handle(checkId(id, what), H5Dclose); }
inline Handle group(hid_t id, const char* what = "group") { return Handle(checkId(id, what), H5Gclose); }
inline Handle plist(hid_t id, const char* what = "property list") { return Handle(checkId(id, what), H5Pclose); }

/// A fixed-length, null-padded string type of `width` bytes (at least 1).
inline Handle stringType(std::size_t width) {
  Handle type = h5::type(H5Tcopy(H5T_C_S1), "string type");
  H5Tset_size(type, std::max<std::size_t>(width, 1));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  return type;
}

/// Set (or replace) a scalar string attribute.
inline void stringAttribute(hid_t obj, const char* name, const std::string& value) {
  const Handle type = stringType(value.size());
  const Handle scalar = space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  const Handle attr = attribute(H5Acreate2(obj, name, type, scalar, H5P_DEFAULT, H5P_DEFAULT), "attribute create");
  check(H5Awrite(attr, type, value.empty() ? "" : value.c_str()), "attribute write");
}

/// Set (or replace) a scalar number attribute. One that exists as a number is overwritten in
/// place: its object header keeps its size and nothing is allocated, so the change reaches the
/// file as one rewritten header (ResultWriter's record count relies on that).
inline void numberAttribute(hid_t obj, const char* name, double value) {
  if (H5Aexists(obj, name) > 0) {
    Handle attr = attribute(H5Aopen(obj, name, H5P_DEFAULT), "attribute open");
    const Handle old_type = type(H5Aget_type(attr)), old_space = space(H5Aget_space(attr));
    if (H5Tget_class(old_type) == H5T_FLOAT && H5Tget_size(old_type) == sizeof(double) &&
        H5Sget_simple_extent_type(old_space) == H5S_SCALAR) {
      check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "attribute write");
      return;
    }
    attr.reset();
    H5Adelete(obj, name);
  }
  const Handle scalar = space(H5Screate(H5S_SCALAR));
  const Handle attr = attribute(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT), "attribute create");
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "attribute write");
}

/// Read a scalar string attribute ("" when it does not exist).
inline std::string readStringAttribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "";
  const Handle attr = attribute(H5Aopen(obj, name, H5P_DEFAULT), "attribute open");
  const Handle stored = type(H5Aget_type(attr));
  std::string value(H5Tget_size(stored), '\0');
  const Handle mem = stringType(value.size());
  H5Aread(attr, mem, value.data());
  value.resize(value.find_first_of('\0') == std::string::npos ? value.size() : value.find_first_of('\0'));
  return value;
}

/// Names packed into fixed-width, null-padded rows of the widest name's width.
inline std::vector<char> packStrings(const std::vector<std::string>& names, std::size_t& width) {
  width = 1;
  for (const auto& n : names) width = std::max(width, n.size());
  std::vector<char> data(std::max<std::size_t>(names.size(), 1) * width, '\0');
  for (std::size_t i = 0; i < names.size(); ++i) std::copy(names[i].begin(), names[i].end(), data.begin() + i * width);
  return data;
}

/// The directory a file path is in ("." for a bare name).
inline std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

/// Why `path` cannot take a result file, or "" when it can: it must be new or a regular file
/// (a result is built beside it and renamed over it, which must never replace a device such
/// as /dev/full, a directory or a pipe).
inline std::string outputPathProblem(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";  // new
  if (S_ISREG(st.st_mode)) return "";
  return "it exists and is not a regular file (a device, directory, link or pipe); results go to a new or a regular file";
}

/// What a failed write ran into: errno when it says (MPI-IO leaves the write's own errno), else
/// what the file and its file system show now.
inline std::string whyWriteFailed(const std::string& path, int err) {
  switch (err) {
    case ENOSPC:
    case EDQUOT:
      return "no space left on the device";
    case EFBIG:
      return "the file reached a size limit (ulimit -f, or the file system's largest file)";
    case EROFS:
      return "the file system is read-only";
    case EACCES:
    case EPERM:
      return "permission denied";
    case EIO:
      return "an input/output error on the device";
    default:
      break;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "the file was removed while it was written";
  struct statvfs fs {};
  if (::statvfs(directoryOf(path).c_str(), &fs) == 0 && fs.f_bavail == 0) return "no space left on the device";
  return err != 0 ? std::strerror(err) : "the cause was not reported";
}

}  // namespace moorfarm::io::h5
