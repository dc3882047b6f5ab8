#include "formation/io/result_file.hpp"

// The result reader (tests, compare, diff): files of the layout in io/result_layout.hpp, and
// files without creation-order tracking (members by name).

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "formation/io/hdf5_handles.hpp"
#include "formation/io/monte_carlo_group_check.hpp"
#include "formation/io/result_layout.hpp"

namespace formation {
namespace {

using namespace h5;  // the private HDF5 helpers and layout names (io/hdf5_handles.hpp)

/// Objects already read, by file address: each is read once, so a hard-link cycle or a second
/// link to an object is an error naming its path instead of endless recursion.
using Visited = std::set<std::string>;

void visit_once(hid_t obj, const std::string& where, Visited& visited) {
  std::string key;
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  check(H5Oget_info3(obj, &info, H5O_INFO_BASIC), "cannot read " + squote(where));
  key.assign(reinterpret_cast<const char*>(&info.token), sizeof info.token);
#else
  H5O_info_t info;
  check(H5Oget_info2(obj, &info, H5O_INFO_BASIC), "cannot read " + squote(where));
  key = std::to_string(info.addr);
#endif
  if (!visited.insert(key).second) {
    throw Failure(squote(where) +
                  ": a second link to an object already read (a hard-link cycle or a shared "
                  "object; a result file links each object once)");
  }
}

/// Refuses to allocate for `count` elements of `element_bytes` when the file cannot hold them:
/// more than 2^28 elements, or more than 1024 times the bytes stored (deflate's best ratio is
/// about 1032) plus 1 MiB of fill values.
void check_size(hsize_t count, std::size_t element_bytes, hsize_t stored_bytes,
                const std::string& what) {
  constexpr hsize_t kMaxElements = hsize_t{1} << 28;
  if (count > kMaxElements ||
      count * element_bytes > 1024 * stored_bytes + (hsize_t{1} << 20)) {
    throw Failure(what + ": declares " + std::to_string(count) + " elements but the file stores " +
                  std::to_string(stored_bytes) + " bytes of them");
  }
}

/// Reads a string or an array of strings (fixed or variable length) from an attribute.
std::vector<std::string> read_strings(hid_t attr, const std::string& what) {
  Hid file_type = checked(H5Aget_type(attr), H5Tclose, what);
  if (H5Tget_class(file_type.get()) != H5T_STRING) throw Failure(what + ": not a string");
  Hid space = checked(H5Aget_space(attr), H5Sclose, what);
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), what);
  std::vector<std::string> out;
  if (n == 0) return out;
  check_size(static_cast<hsize_t>(n), H5Tget_size(file_type.get()), H5Aget_storage_size(attr),
             what);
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
  for (const std::string& name : names) {
    // The writer's names are plain; a control character would reach the terminal in reports.
    for (const char ch : name) {
      const auto c = static_cast<unsigned char>(ch);
      if (c >= 0x20 && c != 0x7f) continue;
      std::string shown;
      for (const char k : name) {
        const auto b = static_cast<unsigned char>(k);
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(b));
        shown += (b >= 0x20 && b != 0x7f) ? std::string(1, k) : std::string(hex);
      }
      throw Failure(squote(where) + ": a member named " + squote(shown) +
                    " (a control character in a name)");
    }
  }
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

/// How a numeric HDF5 type is held in a ControllerResult: integers (older files stored counts as
/// float64) as int64 or uint64, floats as float64.
NumberType number_type(hid_t type) {
  if (H5Tget_class(type) != H5T_INTEGER) return NumberType::kFloat64;
  return H5Tget_sign(type) == H5T_SGN_NONE ? NumberType::kUInt64 : NumberType::kInt64;
}

Dataset read_dataset(hid_t dset, const std::string& path, const std::string& where) {
  const std::string what = "dataset " + squote(where);
  Dataset ds;
  ds.path = path;
  Hid type = checked(H5Dget_type(dset), H5Tclose, "cannot read " + what);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw Failure(what + ": not a numeric dataset (integer or float expected)");
  }
  Hid space = checked(H5Dget_space(dset), H5Sclose, "cannot read " + what);
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) {
    throw Failure(what + ": an empty (null) dataspace, expected an array of numbers");
  }
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), "cannot read " + what);
  if (rank > 2 || rank == 0) {  // the writer makes arrays only; a scalar is not a series
    throw Failure(what + ": rank " + std::to_string(rank) + ", expected 1 or 2");
  }
  hsize_t dims[2] = {1, 1};
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), what);
  ds.cols = rank == 2 ? static_cast<int>(dims[1] > 0 ? dims[1] : 1) : 1;
  if (rank == 2 && dims[1] != 0 && dims[0] > std::numeric_limits<hsize_t>::max() / dims[1]) {
    throw Failure(what + ": dimensions " + std::to_string(dims[0]) + " x " +
                  std::to_string(dims[1]) + " overflow");
  }
  const hsize_t count = rank == 0 ? 1 : (rank == 1 ? dims[0] : dims[0] * dims[1]);
  check_size(count, H5Tget_size(type.get()), H5Dget_storage_size(dset), what);
  ds.values.resize(static_cast<std::size_t>(count));
  if (count > 0) {
    check(H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ds.values.data()),
          "cannot read " + what + " as float64");
  }
  if (check(H5Aexists(dset, kUnits), "cannot read " + what) > 0) {
    ds.units = read_string_attribute(dset, kUnits, where);
  }
  if (check(H5Aexists(dset, kDescription), "cannot read " + what) > 0) {
    ds.description = read_string_attribute(dset, kDescription, where);
  }
  ds.type = number_type(type.get());
  if (ds.type != NumberType::kFloat64 && count > 0) {  // exact, whatever the double rounded
    ds.integers.resize(static_cast<std::size_t>(count));
    check(H5Dread(dset, ds.type == NumberType::kUInt64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_INT64,
                  H5S_ALL, H5S_ALL, H5P_DEFAULT, ds.integers.data()),
          "cannot read " + what + " as integers");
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
                      Visited& visited, std::vector<Dataset>& out,
                      std::vector<std::string>* entries = nullptr) {
  for (const std::string& name : link_names(group, where)) {
    const std::string child_where = where + "/" + name;
    const std::string rel = rel_prefix.empty() ? name : rel_prefix + "/" + name;
    Hid obj = checked(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose,
                      "cannot open " + squote(child_where));
    const H5I_type_t type = H5Iget_type(obj.get());
    if (type == H5I_GROUP) {
      if (entries != nullptr && rel_prefix.empty() && is_entry_group(obj.get(), child_where)) {
        entries->push_back(name);  // visited when read as an entry
        continue;
      }
      visit_once(obj.get(), child_where, visited);
      collect_datasets(obj.get(), rel, child_where, visited, out);
    } else if (type == H5I_DATASET) {
      visit_once(obj.get(), child_where, visited);
      out.push_back(read_dataset(obj.get(), rel, child_where));
    }
  }
}

/// Reads the entry in `group`, named `name` ("smpc" or "smpc/f1"). With `followers` given (a
/// root group), the names of its follower entries (child groups with a `completed` attribute,
/// link order) go there and their datasets are not the entry's.
ControllerResult read_controller(hid_t group, const std::string& name, Visited& visited,
                                 std::vector<std::string>* followers = nullptr) {
  visit_once(group, name, visited);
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
        if (cls == H5T_INTEGER) {
          const NumberType t = number_type(type.get());
          c.metric_types[attr_name] = t;
          c.exact_metrics[attr_name] = read_scalar_attribute<std::uint64_t>(
              attr.get(), t == NumberType::kUInt64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_INT64, what);
        }
      }
    }
  }
  collect_datasets(group, "", name, visited, c.datasets, followers);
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

/// A controller or follower entry: its group with its time (docs/result-format.md). The Monte
/// Carlo group, which holds per-run summaries and no time, is read with read_controller alone.
ControllerResult read_entry(hid_t group, const std::string& name, Visited& visited,
                            std::vector<std::string>* followers = nullptr) {
  ControllerResult c = read_controller(group, name, visited, followers);
  bool has_time = false;
  for (const Dataset& d : c.datasets) has_time = has_time || d.path == "time";
  if (!has_time) throw Failure(squote(name + "/time") + ": missing (every entry has its time)");
  return c;
}

}  // namespace

namespace {

/// The root's string-array attribute `name`; empty when absent (older files).
std::vector<std::string> root_strings(hid_t r, const char* name) {
  if (check(H5Aexists(r, name), "cannot read the root attributes") <= 0) return {};
  Hid attr = open_attribute(r, name, "/");
  return read_strings(attr.get(), "attribute " + squote(name) + " of '/'");
}

/// The run's description: the root attributes (docs/result-format.md); newer ones, absent from
/// older files, read as empty.
void read_root_attributes(hid_t r, RunMetadata& m) {
  m.scenario_name = read_string_attribute(r, "scenario_name", "/");
  m.scenario_yaml = read_string_attribute(r, "scenario_yaml", "/");
  m.resolved_yaml = read_string_attribute(r, "resolved_yaml", "/");
  m.version = read_string_attribute(r, "version", "/");
  m.dependencies = read_string_attribute(r, "dependencies", "/");
  m.created_utc = read_string_attribute(r, "created_utc", "/");
  m.seed = read_scalar_attribute<std::uint64_t>(r, "seed", H5T_NATIVE_UINT64, "/");
  m.dt_s = read_scalar_attribute<double>(r, "dt", H5T_NATIVE_DOUBLE, "/");
  if (check(H5Aexists(r, kCommandLine), "cannot read the root attributes") > 0) {
    m.command_line = read_string_attribute(r, kCommandLine, "/");
  }
  if (check(H5Aexists(r, kIncludedFiles), "cannot read the root attributes") > 0) {
    Hid paths_attr = open_attribute(r, kIncludedFiles, "/");
    Hid texts_attr = open_attribute(r, kIncludedYaml, "/");
    const std::vector<std::string> paths =
        read_strings(paths_attr.get(), "attribute " + squote(kIncludedFiles) + " of '/'");
    const std::vector<std::string> texts =
        read_strings(texts_attr.get(), "attribute " + squote(kIncludedYaml) + " of '/'");
    if (paths.size() != texts.size()) {
      throw Failure("attributes " + squote(kIncludedFiles) + " and " + squote(kIncludedYaml) +
                    " of '/': " + std::to_string(paths.size()) + " paths but " +
                    std::to_string(texts.size()) + " texts");
    }
    for (std::size_t i = 0; i < paths.size(); ++i) m.included_files.emplace_back(paths[i], texts[i]);
  }
  const std::vector<std::string> names = root_strings(r, kMetricNames);
  const std::vector<std::string> units = root_strings(r, kMetricUnits);
  const std::vector<std::string> better = root_strings(r, kMetricBetter);
  if (units.size() != names.size() || better.size() != names.size()) {
    throw Failure("attributes " + squote(kMetricNames) + ", " + squote(kMetricUnits) + " and " +
                  squote(kMetricBetter) + " of '/': " + std::to_string(names.size()) + ", " +
                  std::to_string(units.size()) + " and " + std::to_string(better.size()) +
                  " values, expected as many of each");
  }
  for (std::size_t i = 0; i < names.size(); ++i) m.metrics.push_back({names[i], units[i], better[i]});
}

/// The /monte_carlo group (docs/monte-carlo.md), checked against the root's monte_carlo_runs.
ControllerResult read_monte_carlo(hid_t r, hid_t group, Visited& visited, RunMetadata& m) {
  ControllerResult mc = read_controller(group, "monte_carlo", visited);
  for (const char* required : {kCompleted, kStatusText}) {
    if (check(H5Aexists(group, required), "cannot read '/monte_carlo'") <= 0) {
      throw Failure("'/monte_carlo': attribute " + squote(required) + " missing");
    }
  }
  std::optional<std::int64_t> written;  // the root's monte_carlo_runs
  if (check(H5Aexists(r, "monte_carlo_runs"), "cannot read the root attributes") > 0) {
    written = read_scalar_attribute<std::int64_t>(r, "monte_carlo_runs", H5T_NATIVE_INT64, "/");
    m.root_integers.emplace_back("monte_carlo_runs", *written);
  }
  check_monte_carlo_group(mc, written);
  return mc;
}

/// Every root group: the entries (each followed by its followers' entries) and /monte_carlo.
void read_groups(hid_t r, ResultFile& out) {
  Visited visited;
  visit_once(r, "/", visited);
  for (const std::string& name : link_names(r, "/")) {
    Hid obj = checked(H5Oopen(r, name.c_str(), H5P_DEFAULT), H5Oclose,
                      "cannot open " + squote(name));
    if (H5Iget_type(obj.get()) != H5I_GROUP) continue;
    if (name == "monte_carlo") {
      out.monte_carlo = read_monte_carlo(r, obj.get(), visited, out.metadata);
      continue;
    }
    std::vector<std::string> followers;
    out.controllers.push_back(read_entry(obj.get(), name, visited, &followers));
    for (const std::string& follower : followers) {  // right after their formation entry
      const std::string entry = name + "/" + follower;
      Hid child = checked(H5Gopen2(obj.get(), follower.c_str(), H5P_DEFAULT), H5Gclose,
                          "cannot open " + squote(entry));
      out.controllers.push_back(read_entry(child.get(), entry, visited));
    }
  }
}

}  // namespace

ResultFile read_result_file(const std::string& path) {
  const std::string prefix = "cannot read results from " + squote(path);
  std::lock_guard<std::mutex> lock(h5::hdf5_mutex());
  h5::QuietHdf5Errors quiet;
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
    read_root_attributes(r, out.metadata);
    read_groups(r, out);
    return out;
  } catch (const Failure& e) {
    throw InputError(prefix + ": " + e.what());
  }
}

}  // namespace formation
