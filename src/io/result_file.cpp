#include "io/result_file.hpp"

// HDF5 layout (SPEC section 7), C API of HDF5 1.10:
//   /                      attributes format, scenario_name, scenario_yaml, resolved_yaml,
//                          version, dependencies, created_utc (variable-length UTF-8 strings),
//                          seed (uint64 scalar), dt (float64 scalar)
//   /<controller>          attributes: every metric (float64), completed (int32 1/0),
//                          status_text (string)
//   /<controller>/<path>   float64, 1-D (or rows x cols when cols > 1), attribute units
//   /<controller>/solver   attribute status_names: 1-D array of strings, index = status code
//                          (only for an entry whose status_names is non-empty)
// An entry named "<controller>/<follower>" (issue 6, `followers:` scenarios) is the group
// /<controller>/<follower> with the same layout, inside the formation entry's group written
// before it; the reader tells it from a dataset group by its `completed` attribute.
// Groups track link and attribute creation order, so a reader sees the write order. Object
// modification times are not stored, so equal inputs give byte-identical files.

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"

namespace formation {
namespace {

constexpr const char* kFormat = "formation-sim/1";
constexpr const char* kFormatPrefix = "formation-sim/";
constexpr const char* kSolverGroup = "solver";
constexpr const char* kStatusNames = "status_names";
constexpr const char* kCompleted = "completed";
constexpr const char* kStatusText = "status_text";
constexpr const char* kUnits = "units";

/// Serializes this file's HDF5 use (the library may be built without thread safety).
std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

/// Internal failure; the public functions turn it into IoError or InputError with the path.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string squote(const std::string& s) { return "'" + s + "'"; }

/// The outermost and innermost messages of the current HDF5 error stack, e.g.
/// "unable to create file: unable to open file: name = ..., errno = 13, ...".
std::string hdf5_error_text() {
  std::vector<std::string> messages;
  const auto walk = [](unsigned, const H5E_error2_t* err, void* data) -> herr_t {
    auto* out = static_cast<std::vector<std::string>*>(data);
    if (err != nullptr && err->desc != nullptr) out->emplace_back(err->desc);
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, walk, &messages);
  if (messages.empty()) return "HDF5 error";
  if (messages.size() == 1 || messages.front() == messages.back()) return messages.front();
  return messages.front() + ": " + messages.back();
}

/// Checks an HDF5 return value (negative = failure) right away, before another HDF5 call clears
/// the error stack.
template <typename T>
T check(T result, const std::string& what) {
  if (result < 0) throw Failure(what + " (" + hdf5_error_text() + ")");
  return result;
}

/// Owns one hid_t and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Hid(Hid&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Hid& operator=(Hid&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      closer_ = other.closer_;
      other.id_ = -1;
    }
    return *this;
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() { reset(); }

  hid_t get() const { return id_; }

  /// Closes now and reports failure (the destructor cannot).
  void close(const std::string& what) {
    const hid_t id = id_;
    id_ = -1;
    if (id >= 0) check(closer_(id), what);
  }

 private:
  void reset() {
    if (id_ >= 0) closer_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

Hid checked(hid_t id, Hid::Closer closer, const std::string& what) {
  return Hid(check(id, what), closer);
}

/// Turns HDF5's automatic error printing off for the current thread while it lives.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

Hid vlen_utf8_string_type() {
  Hid type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "cannot create a string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "cannot create a string type");
  return type;
}

Hid scalar_space() {
  return checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a dataspace");
}

// ---------------------------------------------------------------------------------------------
// Writing

/// Creation properties shared by groups (and the root, through the file creation list): track
/// link and attribute creation order; no modification times.
void set_group_properties(hid_t plist) {
  const unsigned order = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
  check(H5Pset_link_creation_order(plist, order), "cannot set link creation order");
  check(H5Pset_attr_creation_order(plist, order), "cannot set attribute creation order");
  check(H5Pset_obj_track_times(plist, 0), "cannot disable object time tracking");
}

struct WriteContext {
  Hid gcpl;
  Hid dcpl;
  Hid string_type;
};

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value,
                            const WriteContext& ctx, const std::string& where) {
  const std::string what = "cannot write attribute " + squote(name) + " of " + squote(where);
  Hid space = scalar_space();
  Hid attr = checked(H5Acreate2(loc, name.c_str(), ctx.string_type.get(), space.get(),
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, what);
  const char* data = value.c_str();
  check(H5Awrite(attr.get(), ctx.string_type.get(), &data), what);
  attr.close(what);
}

void write_string_array_attribute(hid_t loc, const std::string& name,
                                  const std::vector<std::string>& values,
                                  const WriteContext& ctx, const std::string& where) {
  const std::string what = "cannot write attribute " + squote(name) + " of " + squote(where);
  const hsize_t dims[1] = {static_cast<hsize_t>(values.size())};
  Hid space = checked(H5Screate_simple(1, dims, nullptr), H5Sclose, what);
  Hid attr = checked(H5Acreate2(loc, name.c_str(), ctx.string_type.get(), space.get(),
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, what);
  if (!values.empty()) {
    std::vector<const char*> data;
    data.reserve(values.size());
    for (const std::string& v : values) data.push_back(v.c_str());
    check(H5Awrite(attr.get(), ctx.string_type.get(), data.data()), what);
  }
  attr.close(what);
}

template <typename T>
void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                            const T& value, const std::string& where) {
  const std::string what = "cannot write attribute " + squote(name) + " of " + squote(where);
  Hid space = scalar_space();
  Hid attr = checked(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Aclose, what);
  check(H5Awrite(attr.get(), mem_type, &value), what);
  attr.close(what);
}

/// Splits "leader/x" into {"leader", "x"}; rejects empty, "." and ".." components.
std::vector<std::string> split_path(const std::string& path, const std::string& where) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash - start);
    if (part.empty() || part == "." || part == "..") {
      throw Failure(where + ": invalid name " + squote(path) +
                    " (empty, '.' or '..' component)");
    }
    parts.push_back(part);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

bool link_exists(hid_t loc, const std::string& name, const std::string& where) {
  return check(H5Lexists(loc, name.c_str(), H5P_DEFAULT),
               "cannot look up " + squote(where)) > 0;
}

/// Opens the subgroup `name` of `parent`, creating it when absent; `where` names it for errors.
Hid open_or_create_group(hid_t parent, const std::string& name, const WriteContext& ctx,
                         const std::string& where) {
  if (link_exists(parent, name, where)) {
    Hid obj = checked(H5Oopen(parent, name.c_str(), H5P_DEFAULT), H5Oclose,
                      "cannot open " + squote(where));
    if (H5Iget_type(obj.get()) != H5I_GROUP) {
      throw Failure(squote(where) + " is a dataset, so it cannot hold other datasets");
    }
    return obj;
  }
  return checked(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, ctx.gcpl.get(), H5P_DEFAULT),
                 H5Gclose, "cannot create group " + squote(where));
}

void write_dataset(hid_t controller_group, const std::string& controller, const Dataset& ds,
                   const WriteContext& ctx) {
  const std::string where = controller + "/" + ds.path;
  const std::vector<std::string> parts = split_path(ds.path, "dataset of controller " +
                                                                  squote(controller));
  if (ds.cols < 1) {
    throw Failure("dataset " + squote(where) + ": cols = " + std::to_string(ds.cols) +
                  ", expected >= 1");
  }
  const auto cols = static_cast<std::size_t>(ds.cols);
  if (ds.values.size() % cols != 0) {
    throw Failure("dataset " + squote(where) + ": " + std::to_string(ds.values.size()) +
                  " values are not divisible into rows of cols = " + std::to_string(cols) +
                  " (remainder " + std::to_string(ds.values.size() % cols) + ")");
  }

  // Intermediate groups, created with our creation properties.
  Hid parent;
  hid_t loc = controller_group;
  std::string prefix = controller;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += "/" + parts[i];
    parent = open_or_create_group(loc, parts[i], ctx, prefix);
    loc = parent.get();
  }
  const std::string& leaf = parts.back();
  if (link_exists(loc, leaf, where)) {
    throw Failure("dataset " + squote(where) + " is given twice (or names a group)");
  }

  const std::string what = "cannot write dataset " + squote(where);
  const int rank = ds.cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {static_cast<hsize_t>(ds.values.size() / cols),
                           static_cast<hsize_t>(cols)};
  Hid space = checked(H5Screate_simple(rank, dims, nullptr), H5Sclose, what);
  Hid dset = checked(H5Dcreate2(loc, leaf.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                ctx.dcpl.get(), H5P_DEFAULT),
                     H5Dclose, what);
  if (!ds.values.empty()) {
    check(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                   ds.values.data()),
          what);
  }
  write_string_attribute(dset.get(), kUnits, ds.units, ctx, where);
  dset.close(what);
}

bool invalid_entry_part(const std::string& part) {
  return part.empty() || part == "." || part == "..";
}

/// Creates the group of one entry: "a" at the root, or "a/b" (a follower of a formation entry)
/// inside the group a written before.
Hid create_entry_group(hid_t file, const std::string& name, const WriteContext& ctx) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) {
    if (invalid_entry_part(name)) {
      throw Failure("invalid controller name " + squote(name) +
                    " (must be non-empty, not '.' or '..', and at most one '/')");
    }
    if (link_exists(file, name, name)) {
      throw Failure("controller " + squote(name) + " is given twice");
    }
    return checked(H5Gcreate2(file, name.c_str(), H5P_DEFAULT, ctx.gcpl.get(), H5P_DEFAULT),
                   H5Gclose, "cannot create group " + squote(name));
  }
  const std::string parent = name.substr(0, slash);
  const std::string child = name.substr(slash + 1);
  if (invalid_entry_part(parent) || invalid_entry_part(child) ||
      child.find('/') != std::string::npos) {
    throw Failure("invalid controller name " + squote(name) +
                  " (expected 'controller' or 'controller/follower', each part non-empty, "
                  "not '.' or '..')");
  }
  if (!link_exists(file, parent, parent)) {
    throw Failure("entry " + squote(name) + ": its formation entry " + squote(parent) +
                  " must be written before it");
  }
  Hid group = checked(H5Gopen2(file, parent.c_str(), H5P_DEFAULT), H5Gclose,
                      "cannot open group " + squote(parent));
  if (link_exists(group.get(), child, name)) {
    throw Failure("entry " + squote(name) + ": " + squote(parent) + " already has a member " +
                  squote(child) + " (a dataset group or a follower given twice)");
  }
  return checked(H5Gcreate2(group.get(), child.c_str(), H5P_DEFAULT, ctx.gcpl.get(),
                            H5P_DEFAULT),
                 H5Gclose, "cannot create group " + squote(name));
}

void write_controller(hid_t file, const ControllerResult& result, const WriteContext& ctx) {
  const std::string& name = result.controller;
  Hid group = create_entry_group(file, name, ctx);

  for (const Attribute& metric : result.metrics) {
    if (metric.first == kCompleted || metric.first == kStatusText) {
      throw Failure("controller " + squote(name) + ": metric name " + squote(metric.first) +
                    " is reserved");
    }
    if (metric.first.empty()) {
      throw Failure("controller " + squote(name) + ": empty metric name");
    }
    if (check(H5Aexists(group.get(), metric.first.c_str()), "cannot look up metric") > 0) {
      throw Failure("controller " + squote(name) + ": metric " + squote(metric.first) +
                    " is given twice");
    }
    write_scalar_attribute(group.get(), metric.first, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                           metric.second, name);
  }
  const int completed = result.completed ? 1 : 0;
  write_scalar_attribute(group.get(), kCompleted, H5T_STD_I32LE, H5T_NATIVE_INT, completed,
                         name);
  write_string_attribute(group.get(), kStatusText, result.status_text, ctx, name);

  for (const Dataset& ds : result.datasets) write_dataset(group.get(), name, ds, ctx);

  if (!result.status_names.empty()) {  // formation entries have none, and no solver group
    const std::string solver_where = name + "/" + kSolverGroup;
    Hid solver = open_or_create_group(group.get(), kSolverGroup, ctx, solver_where);
    write_string_array_attribute(solver.get(), kStatusNames, result.status_names, ctx,
                                 solver_where);
    solver.close("cannot close group " + squote(solver_where));
  }
  group.close("cannot close group " + squote(name));
}

/// Builds the complete file in memory (HDF5's core driver, no backing store) and returns its
/// image. HDF5 never touches the disk: a full disk or an I/O error is met by write_image, with
/// errno, instead of inside HDF5 (whose 1.10 exit-time cleanup crashes on a file whose close
/// failed half-way).
std::vector<unsigned char> build_hdf5_image(const std::string& file_name, const RunMetadata& meta,
                                            const std::vector<ControllerResult>& controllers) {
  const std::string& file_path = file_name;
  Hid fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "cannot create property list");
  set_group_properties(fcpl.get());
  Hid fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create property list");
  // H5Fclose fails instead of silently keeping the file open should an object remain open.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), "cannot set file close degree");
  check(H5Pset_fapl_core(fapl.get(), std::size_t{1} << 20, /*backing_store=*/0),
        "cannot select the in-memory file driver");

  WriteContext ctx;
  ctx.gcpl = checked(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "cannot create property list");
  set_group_properties(ctx.gcpl.get());
  ctx.dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create property list");
  check(H5Pset_obj_track_times(ctx.dcpl.get(), 0), "cannot disable object time tracking");
  ctx.string_type = vlen_utf8_string_type();

  Hid file = checked(H5Fcreate(file_path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                     H5Fclose, "cannot create HDF5 file " + squote(file_path));
  {
    Hid root = checked(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose,
                       "cannot open the root group");
    const hid_t r = root.get();
    write_string_attribute(r, "format", kFormat, ctx, "/");
    write_string_attribute(r, "scenario_name", meta.scenario_name, ctx, "/");
    write_string_attribute(r, "scenario_yaml", meta.scenario_yaml, ctx, "/");
    write_string_attribute(r, "resolved_yaml", meta.resolved_yaml, ctx, "/");
    write_string_attribute(r, "version", meta.version, ctx, "/");
    write_string_attribute(r, "dependencies", meta.dependencies, ctx, "/");
    write_string_attribute(r, "created_utc", meta.created_utc, ctx, "/");
    write_scalar_attribute(r, "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, meta.seed, "/");
    write_scalar_attribute(r, "dt", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, meta.dt_s, "/");
    for (const ControllerResult& c : controllers) write_controller(r, c, ctx);
    root.close("cannot close the root group");
  }
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "cannot flush HDF5 file " + squote(file_path));
  const ssize_t size = check(H5Fget_file_image(file.get(), nullptr, 0),
                             "cannot size the image of HDF5 file " + squote(file_path));
  std::vector<unsigned char> image(static_cast<std::size_t>(size));
  check(H5Fget_file_image(file.get(), image.data(), image.size()),
        "cannot copy the image of HDF5 file " + squote(file_path));
  file.close("cannot close HDF5 file " + squote(file_path));
  return image;
}

/// Writes `image` to the (existing, empty) file at `path` with POSIX calls, reporting errno.
void write_image(const std::string& path, const std::vector<unsigned char>& image) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw Failure("cannot open " + squote(path) + " (" + std::strerror(errno) + ")");
  std::size_t written = 0;
  while (written < image.size()) {
    const ssize_t n = ::write(fd, image.data() + written, image.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      throw Failure("cannot write " + squote(path) + " (" + std::strerror(err) + ")");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    throw Failure("cannot close " + squote(path) + " (" + std::strerror(errno) + ")");
  }
}

// ---------------------------------------------------------------------------------------------
// Reading

/// Reads a string or an array of strings (fixed or variable length) from an attribute.
std::vector<std::string> read_strings(hid_t attr, const std::string& what) {
  Hid file_type = checked(H5Aget_type(attr), H5Tclose, what);
  if (H5Tget_class(file_type.get()) != H5T_STRING) throw Failure(what + ": not a string");
  Hid space = checked(H5Aget_space(attr), H5Sclose, what);
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), what);
  std::vector<std::string> out;
  if (n == 0) return out;
  out.reserve(static_cast<std::size_t>(n));

  const htri_t is_vlen = check(H5Tis_variable_str(file_type.get()), what);
  Hid mem_type = checked(H5Tcopy(H5T_C_S1), H5Tclose, what);
  check(H5Tset_cset(mem_type.get(), H5Tget_cset(file_type.get())), what);
  if (is_vlen > 0) {
    check(H5Tset_size(mem_type.get(), H5T_VARIABLE), what);
    std::vector<char*> data(static_cast<std::size_t>(n), nullptr);
    check(H5Aread(attr, mem_type.get(), data.data()), what);
    for (const char* s : data) out.emplace_back(s != nullptr ? s : "");
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(mem_type.get(), space.get(), H5P_DEFAULT, data.data());
#else
    H5Dvlen_reclaim(mem_type.get(), space.get(), H5P_DEFAULT, data.data());
#endif
  } else {
    const std::size_t size = H5Tget_size(file_type.get());
    check(H5Tset_size(mem_type.get(), size), what);
    check(H5Tset_strpad(mem_type.get(), H5T_STR_NULLPAD), what);
    std::vector<char> data(size * static_cast<std::size_t>(n), '\0');
    check(H5Aread(attr, mem_type.get(), data.data()), what);
    for (hssize_t i = 0; i < n; ++i) {
      const char* begin = data.data() + static_cast<std::size_t>(i) * size;
      std::size_t len = 0;
      while (len < size && begin[len] != '\0') ++len;
      out.emplace_back(begin, len);
    }
  }
  return out;
}

Hid open_attribute(hid_t loc, const std::string& name, const std::string& where) {
  const std::string what = "attribute " + squote(name) + " of " + squote(where);
  if (check(H5Aexists(loc, name.c_str()), "cannot look up " + what) <= 0) {
    throw Failure("missing " + what);
  }
  return checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose, "cannot open " + what);
}

std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Hid attr = open_attribute(loc, name, where);
  const std::string what = "attribute " + squote(name) + " of " + squote(where);
  std::vector<std::string> values = read_strings(attr.get(), what);
  if (values.size() != 1) {
    throw Failure(what + ": expected one string, found " + std::to_string(values.size()));
  }
  return values.front();
}

/// Reads a numeric scalar attribute, converted by HDF5 to the memory type of T.
template <typename T>
T read_scalar_attribute(hid_t attr, hid_t mem_type, const std::string& what) {
  Hid space = checked(H5Aget_space(attr), H5Sclose, what);
  if (check(H5Sget_simple_extent_npoints(space.get()), what) != 1) {
    throw Failure(what + ": expected a scalar");
  }
  T value{};
  check(H5Aread(attr, mem_type, &value), "cannot read " + what);
  return value;
}

template <typename T>
T read_scalar_attribute(hid_t loc, const std::string& name, hid_t mem_type,
                        const std::string& where) {
  Hid attr = open_attribute(loc, name, where);
  return read_scalar_attribute<T>(attr.get(), mem_type,
                                  "attribute " + squote(name) + " of " + squote(where));
}

/// The index to iterate a group's links or attributes by: creation order when tracked.
H5_index_t link_index(hid_t group) {
  Hid gcpl = checked(H5Gget_create_plist(group), H5Pclose, "cannot get group properties");
  unsigned flags = 0;
  check(H5Pget_link_creation_order(gcpl.get(), &flags), "cannot get link creation order");
  return (flags & H5P_CRT_ORDER_INDEXED) != 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
}

H5_index_t attribute_index(hid_t obj) {
  // Works for groups and datasets alike through the object's creation property list.
  Hid ocpl = checked(H5Iget_type(obj) == H5I_GROUP ? H5Gget_create_plist(obj)
                                                   : H5Dget_create_plist(obj),
                     H5Pclose, "cannot get object properties");
  unsigned flags = 0;
  check(H5Pget_attr_creation_order(ocpl.get(), &flags), "cannot get attribute creation order");
  return (flags & H5P_CRT_ORDER_INDEXED) != 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
}

/// Names of the hard links of a group, in creation order when tracked, else by name.
std::vector<std::string> link_names(hid_t group, const std::string& where) {
  std::vector<std::string> names;
  const auto visit = [](hid_t, const char* name, const H5L_info_t* info, void* data) -> herr_t {
    if (info != nullptr && info->type == H5L_TYPE_HARD) {
      static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    }
    return 0;
  };
  hsize_t idx = 0;
  check(H5Literate(group, link_index(group), H5_ITER_INC, &idx, visit, &names),
        "cannot list the members of " + squote(where));
  return names;
}

std::vector<std::string> attribute_names(hid_t obj, const std::string& where) {
  std::vector<std::string> names;
  const auto visit = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hsize_t idx = 0;
  check(H5Aiterate2(obj, attribute_index(obj), H5_ITER_INC, &idx, visit, &names),
        "cannot list the attributes of " + squote(where));
  return names;
}

Dataset read_dataset(hid_t dset, const std::string& path, const std::string& where) {
  const std::string what = "dataset " + squote(where);
  Dataset ds;
  ds.path = path;
  Hid space = checked(H5Dget_space(dset), H5Sclose, "cannot read " + what);
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), "cannot read " + what);
  if (rank > 2) {
    throw Failure(what + ": rank " + std::to_string(rank) + ", expected 1 or 2");
  }
  hsize_t dims[2] = {1, 1};
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), what);
  ds.cols = rank == 2 ? static_cast<int>(dims[1] > 0 ? dims[1] : 1) : 1;
  const hsize_t count = rank == 0 ? 1 : (rank == 1 ? dims[0] : dims[0] * dims[1]);
  ds.values.resize(static_cast<std::size_t>(count));
  if (count > 0) {
    check(H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ds.values.data()),
          "cannot read " + what + " as float64");
  }
  if (check(H5Aexists(dset, kUnits), "cannot read " + what) > 0) {
    ds.units = read_string_attribute(dset, kUnits, where);
  }
  return ds;
}

/// Whether `group` is an entry of its own (it carries a `completed` attribute): a follower
/// group inside a formation group.
bool is_entry_group(hid_t group, const std::string& where) {
  return check(H5Aexists(group, kCompleted), "cannot read " + squote(where)) > 0;
}

/// Appends every dataset below `group` (depth first, members in link order) to `out`, with
/// paths relative to the controller group. With `entries` given, child groups of the top level
/// (rel_prefix empty) that are entries of their own (is_entry_group) are skipped and their names
/// appended to `entries`.
void collect_datasets(hid_t group, const std::string& rel_prefix, const std::string& where,
                      std::vector<Dataset>& out, std::vector<std::string>* entries = nullptr) {
  for (const std::string& name : link_names(group, where)) {
    const std::string child_where = where + "/" + name;
    const std::string rel = rel_prefix.empty() ? name : rel_prefix + "/" + name;
    Hid obj = checked(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose,
                      "cannot open " + squote(child_where));
    const H5I_type_t type = H5Iget_type(obj.get());
    if (type == H5I_GROUP) {
      if (entries != nullptr && rel_prefix.empty() && is_entry_group(obj.get(), child_where)) {
        entries->push_back(name);
        continue;
      }
      collect_datasets(obj.get(), rel, child_where, out);
    } else if (type == H5I_DATASET) {
      out.push_back(read_dataset(obj.get(), rel, child_where));
    }
  }
}

/// Reads the entry in `group`, named `name` ("smpc" or "smpc/f1"). With `followers` given (a
/// root group), the names of its follower entries (child groups with a `completed` attribute,
/// link order) go there and their datasets are not the entry's.
ControllerResult read_controller(hid_t group, const std::string& name,
                                 std::vector<std::string>* followers = nullptr) {
  ControllerResult c;
  c.controller = name;
  for (const std::string& attr_name : attribute_names(group, name)) {
    const std::string what = "attribute " + squote(attr_name) + " of " + squote(name);
    Hid attr = checked(H5Aopen(group, attr_name.c_str(), H5P_DEFAULT), H5Aclose,
                       "cannot open " + what);
    if (attr_name == kCompleted) {
      c.completed = read_scalar_attribute<int>(attr.get(), H5T_NATIVE_INT, what) != 0;
    } else if (attr_name == kStatusText) {
      std::vector<std::string> s = read_strings(attr.get(), what);
      if (s.size() != 1) throw Failure(what + ": expected one string");
      c.status_text = s.front();
    } else {
      Hid type = checked(H5Aget_type(attr.get()), H5Tclose, what);
      const H5T_class_t cls = H5Tget_class(type.get());
      if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
        c.metrics.emplace_back(attr_name,
                               read_scalar_attribute<double>(attr.get(), H5T_NATIVE_DOUBLE, what));
      }
    }
  }
  collect_datasets(group, "", name, c.datasets, followers);
  if (link_exists(group, kSolverGroup, name + "/" + kSolverGroup)) {
    const std::string solver_where = name + "/" + kSolverGroup;
    Hid solver = checked(H5Oopen(group, kSolverGroup, H5P_DEFAULT), H5Oclose,
                         "cannot open " + squote(solver_where));
    if (H5Iget_type(solver.get()) == H5I_GROUP &&
        check(H5Aexists(solver.get(), kStatusNames), "cannot read " + squote(solver_where)) > 0) {
      Hid attr = open_attribute(solver.get(), kStatusNames, solver_where);
      c.status_names = read_strings(
          attr.get(), "attribute " + squote(kStatusNames) + " of " + squote(solver_where));
    }
  }
  return c;
}

}  // namespace

void check_output_writable(const std::string& path) {
  AtomicFile probe(path, "cannot write results to " + squote(path));
}

void write_result_file(const std::string& path, const RunMetadata& metadata,
                       const std::vector<ControllerResult>& controllers) {
  const std::string prefix = "cannot write results to " + squote(path);
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  QuietHdf5Errors quiet;
  AtomicFile out(path, prefix);  // removes the temporary file unless committed
  try {
    write_image(out.temp_path(), build_hdf5_image(out.temp_path(), metadata, controllers));
  } catch (const Failure& e) {
    throw IoError(prefix + ": " + e.what());
  }
  out.commit();
}

ResultFile read_result_file(const std::string& path) {
  const std::string prefix = "cannot read results from " + squote(path);
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  QuietHdf5Errors quiet;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(prefix + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(prefix + ": it is a folder");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(prefix + ": not an HDF5 file");
  }
  try {
    Hid file = checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                       "cannot open the file");
    Hid root = checked(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose,
                       "cannot open the root group");
    const hid_t r = root.get();
    ResultFile out;
    if (check(H5Aexists(r, "format"), "cannot read the root attributes") <= 0) {
      throw InputError(prefix + ": not a formation-sim result file (no 'format' attribute)");
    }
    out.format = read_string_attribute(r, "format", "/");
    if (out.format.rfind(kFormatPrefix, 0) != 0) {
      throw InputError(prefix + ": not a formation-sim result file (format " +
                       squote(out.format) + ", expected " + squote(kFormatPrefix) + "...)");
    }
    RunMetadata& m = out.metadata;
    m.scenario_name = read_string_attribute(r, "scenario_name", "/");
    m.scenario_yaml = read_string_attribute(r, "scenario_yaml", "/");
    m.resolved_yaml = read_string_attribute(r, "resolved_yaml", "/");
    m.version = read_string_attribute(r, "version", "/");
    m.dependencies = read_string_attribute(r, "dependencies", "/");
    m.created_utc = read_string_attribute(r, "created_utc", "/");
    m.seed = read_scalar_attribute<std::uint64_t>(r, "seed", H5T_NATIVE_UINT64, "/");
    m.dt_s = read_scalar_attribute<double>(r, "dt", H5T_NATIVE_DOUBLE, "/");

    for (const std::string& name : link_names(r, "/")) {
      Hid obj = checked(H5Oopen(r, name.c_str(), H5P_DEFAULT), H5Oclose,
                        "cannot open " + squote(name));
      if (H5Iget_type(obj.get()) != H5I_GROUP) continue;
      std::vector<std::string> followers;
      out.controllers.push_back(read_controller(obj.get(), name, &followers));
      for (const std::string& follower : followers) {  // right after their formation entry
        const std::string entry = name + "/" + follower;
        Hid child = checked(H5Gopen2(obj.get(), follower.c_str(), H5P_DEFAULT), H5Gclose,
                            "cannot open " + squote(entry));
        out.controllers.push_back(read_controller(child.get(), entry));
      }
    }
    return out;
  } catch (const Failure& e) {
    throw InputError(prefix + ": " + e.what());
  }
}

}  // namespace formation
