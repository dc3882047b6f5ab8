#include "formation/io/result_file.hpp"

// The result writer, on HDF5's C API: the whole file is built in memory (HDF5's core driver),
// then written with POSIX calls into a temporary file that is flushed and renamed into place
// (io/atomic_file.hpp). The layout is described in io/result_layout.hpp; large datasets are
// chunked and compressed (ResultStorage, docs/result-format.md "Storage").

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "formation/io/atomic_file.hpp"
#include "formation/io/hdf5_handles.hpp"
#include "formation/io/result_layout.hpp"

namespace formation {
namespace {

using namespace h5;  // the private HDF5 helpers and layout names (io/hdf5_handles.hpp)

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
  Hid dcpl;  // contiguous datasets
  Hid string_type;
  ResultStorage storage;
};

/// The creation properties of a dataset of `rows` x `cols` 8-byte values: ctx.dcpl, or, for a
/// dataset of at least ResultStorage::kMinCompressedBytes when compression is on, chunks of about
/// kChunkBytes (whole rows) with the shuffle and deflate filters, which every HDF5 reader
/// (h5py, MATLAB's h5read, h5dump) decodes without a plugin.
Hid dataset_properties(const WriteContext& ctx, hsize_t rows, hsize_t cols, int rank,
                       const std::string& what) {
  const hsize_t bytes = rows * cols * 8;
  if (ctx.storage.compression_level == 0 || bytes < ResultStorage::kMinCompressedBytes) {
    return Hid(check(H5Pcopy(ctx.dcpl.get()), what), H5Pclose);
  }
  constexpr hsize_t kChunkBytes = 64 * 1024;
  const hsize_t chunk_rows = std::max<hsize_t>(1, std::min(rows, kChunkBytes / (8 * cols)));
  const hsize_t chunk[2] = {chunk_rows, cols};
  Hid dcpl = checked(H5Pcopy(ctx.dcpl.get()), H5Pclose, what);
  check(H5Pset_chunk(dcpl.get(), rank, chunk), what);
  check(H5Pset_shuffle(dcpl.get()), what);
  check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(ctx.storage.compression_level)), what);
  return dcpl;
}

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

/// Whether the integer type T holds `value` exactly (not a fraction, NaN or out of range):
/// counts are whole numbers below 2^53 in the double form.
template <typename T>
bool holds_exactly(double value) {
  constexpr double kLimit = 9223372036854775808.0;  // 2^63
  const double low = std::is_signed<T>::value ? -kLimit : 0.0;
  const double high = std::is_signed<T>::value ? kLimit : 2.0 * kLimit;
  return value >= low && value < high && std::trunc(value) == value;
}

[[noreturn]] void throw_not_an_integer(const std::string& what, double value) {
  throw Failure(what + ": " + std::to_string(value) + " is not an integer of the stored type");
}

/// `value` as an integer of type T, or a Failure naming `what` when T cannot hold it exactly.
template <typename T>
T exact_integer(double value, const std::string& what) {
  if (!holds_exactly<T>(value)) throw_not_an_integer(what, value);
  return static_cast<T>(value);
}

/// The file and memory types of a NumberType.
std::pair<hid_t, hid_t> hdf5_types(NumberType type) {
  switch (type) {
    case NumberType::kInt64: return {H5T_STD_I64LE, H5T_NATIVE_INT64};
    case NumberType::kUInt64: return {H5T_STD_U64LE, H5T_NATIVE_UINT64};
    case NumberType::kFloat64: break;
  }
  return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
}

/// Writes the scalar attribute `name` = value as `type`.
void write_number_attribute(hid_t loc, const std::string& name, NumberType type, double value,
                            const std::string& where) {
  const auto [file_type, mem_type] = hdf5_types(type);
  const std::string what = "attribute " + squote(name) + " of " + squote(where);
  switch (type) {
    case NumberType::kInt64:
      write_scalar_attribute(loc, name, file_type, mem_type,
                             exact_integer<std::int64_t>(value, what), where);
      return;
    case NumberType::kUInt64:
      write_scalar_attribute(loc, name, file_type, mem_type,
                             exact_integer<std::uint64_t>(value, what), where);
      return;
    case NumberType::kFloat64: break;
  }
  write_scalar_attribute(loc, name, file_type, mem_type, value, where);
}

/// `values` as the 64-bit words of integer type T (either signedness; HDF5's memory type tells
/// which), or a Failure naming the first value T cannot hold exactly. The message is built only
/// for that value (a dataset holds ~1,000).
template <typename T>
std::vector<std::uint64_t> integer_words(const std::vector<double>& values,
                                         const std::string& what) {
  std::vector<std::uint64_t> words(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!holds_exactly<T>(values[i])) {
      throw_not_an_integer(what + ", value " + std::to_string(i), values[i]);
    }
    words[i] = static_cast<std::uint64_t>(static_cast<T>(values[i]));
  }
  return words;
}

/// Writes `values` into `dset` as `type` (converted exactly, see holds_exactly).
void write_values(hid_t dset, NumberType type, const std::vector<double>& values,
                  const std::string& what) {
  const hid_t mem_type = hdf5_types(type).second;
  if (type == NumberType::kInt64 || type == NumberType::kUInt64) {
    const std::vector<std::uint64_t> words = type == NumberType::kInt64
                                                 ? integer_words<std::int64_t>(values, what)
                                                 : integer_words<std::uint64_t>(values, what);
    check(H5Dwrite(dset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, words.data()), what);
    return;
  }
  check(H5Dwrite(dset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), what);
}

/// Writes an integer dataset's exact values (Dataset::integers: seeds above 2^53, which no
/// double holds), one per value, as they are.
void write_exact_integers(hid_t dset, const Dataset& ds, const std::string& what) {
  if (ds.type == NumberType::kFloat64) throw Failure(what + ": exact integers for a float64 dataset");
  if (ds.integers.size() != ds.values.size()) {
    throw Failure(what + ": " + std::to_string(ds.integers.size()) + " exact integers for " +
                  std::to_string(ds.values.size()) + " values");
  }
  check(H5Dwrite(dset, hdf5_types(ds.type).second, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 ds.integers.data()),
        what);
}

/// The exact value of an integer metric (ControllerResult::exact_metrics), or nullptr.
const std::uint64_t* exact_metric(const ControllerResult& result, const std::string& name,
                                  NumberType type) {
  if (type == NumberType::kFloat64) return nullptr;
  const auto it = result.exact_metrics.find(name);
  return it == result.exact_metrics.end() ? nullptr : &it->second;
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
  std::vector<Hid> groups;
  hid_t loc = controller_group;
  std::string prefix = controller;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += "/" + parts[i];
    groups.push_back(open_or_create_group(loc, parts[i], ctx, prefix));
    loc = groups.back().get();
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
  Hid dcpl = dataset_properties(ctx, dims[0], dims[1], rank, what);
  Hid dset = checked(H5Dcreate2(loc, leaf.c_str(), hdf5_types(ds.type).first, space.get(),
                                H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     H5Dclose, what);
  if (!ds.integers.empty()) {
    write_exact_integers(dset.get(), ds, what);
  } else if (!ds.values.empty()) {
    write_values(dset.get(), ds.type, ds.values, what);
  }
  write_string_attribute(dset.get(), kUnits, ds.units, ctx, where);
  if (!ds.description.empty()) {
    write_string_attribute(dset.get(), kDescription, ds.description, ctx, where);
  }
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
    const auto type = result.metric_types.find(metric.first);
    const NumberType number =
        type == result.metric_types.end() ? NumberType::kFloat64 : type->second;
    if (const std::uint64_t* exact = exact_metric(result, metric.first, number)) {
      const auto [file_type, mem_type] = hdf5_types(number);
      write_scalar_attribute(group.get(), metric.first, file_type, mem_type, *exact, name);
      continue;
    }
    write_number_attribute(group.get(), metric.first, number, metric.second, name);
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
/// The metrics' names, units and better directions as three parallel string arrays of the root
/// (docs/result-format.md, "Metrics"); nothing when there are none.
void write_metric_descriptions(hid_t root, const std::vector<MetricInfo>& metrics,
                               const WriteContext& ctx) {
  if (metrics.empty()) return;
  std::vector<std::string> names, units, better;
  for (const MetricInfo& m : metrics) {
    names.push_back(m.name);
    units.push_back(m.units);
    better.push_back(m.better);
  }
  write_string_array_attribute(root, kMetricNames, names, ctx, "/");
  write_string_array_attribute(root, kMetricUnits, units, ctx, "/");
  write_string_array_attribute(root, kMetricBetter, better, ctx, "/");
}

std::vector<unsigned char> build_hdf5_image(const std::string& file_name, const RunMetadata& meta,
                                            const std::vector<ControllerResult>& controllers,
                                            const ResultStorage& storage) {
  const std::string& file_path = file_name;
  Hid fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "cannot create property list");
  set_group_properties(fcpl.get());
  Hid fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create property list");
  // H5Fclose fails instead of silently keeping the file open should an object remain open.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), "cannot set file close degree");
  check(H5Pset_fapl_core(fapl.get(), std::size_t{1} << 16, /*backing_store=*/0),
        "cannot select the in-memory file driver");

  WriteContext ctx;
  ctx.storage = storage;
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
    write_string_attribute(r, kCommandLine, meta.command_line, ctx, "/");
    std::vector<std::string> include_paths, include_texts;
    for (const auto& [path, text] : meta.included_files) {
      include_paths.push_back(path);
      include_texts.push_back(text);
    }
    write_string_array_attribute(r, kIncludedFiles, include_paths, ctx, "/");
    write_string_array_attribute(r, kIncludedYaml, include_texts, ctx, "/");
    for (const auto& [name, value] : meta.root_integers) {
      write_scalar_attribute(r, name, H5T_STD_I64LE, H5T_NATIVE_INT64, value, "/");
    }
    write_metric_descriptions(r, meta.metrics, ctx);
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

}  // namespace

void check_output_writable(const std::string& path) {
  AtomicFile probe(path, "cannot write results to " + squote(path));
}

void ResultStorage::validate() const {
  if (compression_level < 0 || compression_level > 9) {
    throw InputError("compression level " + std::to_string(compression_level) +
                     ": expected an integer from 0 (no compression) to 9");
  }
}

void write_result_file(const std::string& path, const RunMetadata& metadata,
                       const std::vector<ControllerResult>& controllers,
                       const ResultStorage& storage) {
  storage.validate();
  const std::string prefix = "cannot write results to " + squote(path);
  std::lock_guard<std::mutex> lock(h5::hdf5_mutex());
  h5::QuietHdf5Errors quiet;
  AtomicFile out(path, prefix);  // removes the temporary file unless committed
  try {
    write_image(out.temp_path(),
                build_hdf5_image(out.temp_path(), metadata, controllers, storage));
  } catch (const Failure& e) {
    throw IoError(prefix + ": " + e.what());
  }
  out.commit();
}

}  // namespace formation
