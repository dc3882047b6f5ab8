// libFuzzer target: the result reader (compare, diff) on hostile but well-formed HDF5. The
// fuzz bytes are a small program that builds a file through the HDF5 API: groups, datasets of
// any rank (0 to 3), extent (up to 2^62 per dimension, never allocated), class (float,
// integer, string) and dataspace (simple, scalar, null), hard links back up the tree (cycles),
// soft links and root attributes, starting from a minimal valid result. read_result_file must
// return or throw InputError; anything else (a crash, bad_alloc, a hang, a sanitizer report)
// is a finding. Byte-level corruption of the HDF5 format itself is the HDF5 library's parser,
// not ours, and is not fuzzed here (docs/testing.md).

#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "formation/io/errors.hpp"
#include "formation/io/result_file.hpp"

namespace {

/// Reads the fuzz bytes in order; 0 after the end.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  bool more() const { return at < size; }
  std::uint8_t next() { return at < size ? data[at++] : 0; }
  std::uint64_t wide() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | next();
    return v;
  }
};

void string_attribute(hid_t loc, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    H5Awrite(attr, type, value.empty() ? "" : value.c_str());
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Tclose(type);
}

/// A 1-D attribute of `n` fixed-length strings "p0", "p1", ... (included_files, included_yaml).
void string_array_attribute(hid_t loc, const char* name, std::size_t n) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, 3);
  const hsize_t dims[1] = {n};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t attr = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    std::string data;
    for (std::size_t i = 0; i < n; ++i) data += "p" + std::to_string(i % 10) + '\0';
    if (n > 0) H5Awrite(attr, type, data.data());
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Tclose(type);
}

template <typename T>
void scalar_attribute(hid_t loc, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    H5Awrite(attr, type, &value);
    H5Aclose(attr);
  }
  H5Sclose(space);
}

/// One dataset named `name` in `group`, its shape and type from the bytes; data written only
/// when small.
void make_dataset(hid_t group, const std::string& name, Bytes& in) {
  const std::uint8_t kind = in.next();
  const int rank = kind % 4;
  hsize_t dims[3] = {1, 1, 1};
  hsize_t total = 1;
  bool small = true;
  for (int d = 0; d < rank; ++d) {
    const std::uint8_t b = in.next();
    dims[d] = b < 200 ? b : (in.wide() >> 2);  // mostly small, sometimes up to 2^62
    if (dims[d] > 4096 || total * dims[d] > 4096) small = false;
    total *= dims[d] == 0 ? 1 : dims[d];
  }
  const std::uint8_t space_kind = (kind >> 2) % 8;  // 0: null, 1: scalar, else simple
  const hid_t space = space_kind == 0   ? H5Screate(H5S_NULL)
                      : space_kind == 1 ? H5Screate(H5S_SCALAR)
                                        : H5Screate_simple(rank, dims, nullptr);
  const std::uint8_t type_kind = (kind >> 5) % 4;
  hid_t type = type_kind == 0 ? H5Tcopy(H5T_NATIVE_INT) : H5Tcopy(H5T_NATIVE_DOUBLE);
  if (type_kind == 1) {
    H5Tclose(type);
    type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 4);
  }
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (space_kind >= 2 && rank > 0 && !small) {
    hsize_t chunk[3] = {1, 1, 1};
    H5Pset_chunk(dcpl, rank, chunk);  // huge extents: chunked, nothing allocated
  }
  const hid_t dset = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (dset >= 0) {
    if (small && space_kind >= 2 && type_kind != 1) {
      std::vector<double> values(static_cast<std::size_t>(total), 0.0);
      for (double& v : values) v = static_cast<double>(in.next()) - 128.0;
      H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    }
    if (in.next() % 2 == 0) string_attribute(dset, "units", "m");
    if (in.next() % 2 == 0) string_attribute(dset, "description", "A dataset.");
    H5Dclose(dset);
  }
  H5Pclose(dcpl);
  H5Tclose(type);
  H5Sclose(space);
}

const char* const kNames[] = {"smpc", "mmpc", "time", "leader", "x", "solver", "status",
                              "f1",   "f2",   "model_set", "weights", "separation"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/fuzz_result_reader." +
           std::to_string(static_cast<long>(::getpid())) + ".h5";
  }();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Bytes in{data, size};
  {
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    H5Pclose(fcpl);
    if (file < 0) return 0;
    string_attribute(file, "format", "formation-sim/1");
    for (const char* name : {"scenario_name", "scenario_yaml", "resolved_yaml", "version",
                             "dependencies", "created_utc"}) {
      string_attribute(file, name, "x");
    }
    scalar_attribute<std::uint64_t>(file, "seed", H5T_NATIVE_UINT64, 1);
    scalar_attribute<double>(file, "dt", H5T_NATIVE_DOUBLE, 0.2);
    // The newer root attributes, present or not, of matching lengths or not.
    const std::uint8_t newer = in.next();
    if ((newer & 1) != 0) string_attribute(file, "command_line", "formation-sim run x.yaml");
    if ((newer & 2) != 0) string_array_attribute(file, "included_files", in.next() % 4);
    if ((newer & 4) != 0) {
      if ((newer & 8) != 0) {
        string_attribute(file, "included_yaml", "a: 1");  // a scalar, not an array
      } else {
        string_array_attribute(file, "included_yaml", in.next() % 4);
      }
    }
    std::vector<std::string> groups = {"/"};
    int ops = 0;
    while (in.more() && ++ops < 64) {
      const std::uint8_t op = in.next();
      const std::string parent = groups[in.next() % groups.size()];
      const std::string name = kNames[in.next() % (sizeof kNames / sizeof *kNames)];
      const std::string full = (parent == "/" ? "" : parent) + "/" + name;
      const hid_t group = H5Gopen2(file, parent.c_str(), H5P_DEFAULT);
      if (group < 0) continue;
      switch (op % 6) {
        case 0:
        case 1: {
          const hid_t g = H5Gcreate2(group, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          if (g >= 0) {
            if (in.next() % 2 == 0) scalar_attribute<int>(g, "completed", H5T_NATIVE_INT, 1);
            H5Gclose(g);
            groups.push_back(full);
          }
          break;
        }
        case 2:
        case 3: make_dataset(group, name, in); break;
        case 4:  // a hard link to any group so far: shared objects and cycles
          H5Lcreate_hard(file, groups[in.next() % groups.size()].c_str(), group, name.c_str(),
                         H5P_DEFAULT, H5P_DEFAULT);
          break;
        case 5:
          H5Lcreate_soft(groups[in.next() % groups.size()].c_str(), group, name.c_str(),
                         H5P_DEFAULT, H5P_DEFAULT);
          break;
      }
      H5Gclose(group);
    }
    H5Fclose(file);
  }
  try {
    formation::read_result_file(path);
  } catch (const formation::InputError&) {
    // the expected outcome for a file that is not a valid result
  }
  return 0;
}
