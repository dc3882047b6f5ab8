// The HDF5 encoder (io/hdf5_image.hpp) against two independent truths: the published test
// values of Bob Jenkins' lookup3 hash (HDF5's checksum), and the HDF5 library itself, which
// reads back every file written here (checksums, versions and addresses checked as it opens
// them) and must see the objects, types, shapes, orders and bit patterns that were put in.
// The layout of real result files is checked against files HDF5 wrote itself in
// results_file_test.cpp (the golden files).

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "formation/io/hdf5_image.hpp"

namespace formation::h5 {
namespace {

namespace fs = std::filesystem;

class Hdf5ImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("formation-hdf5-image-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes the image to a file and opens it with HDF5 (read-only).
  hid_t write_and_open(Hdf5Image& image) {
    const std::string file = (dir_ / "image.h5").string();
    {
      std::ofstream out(file, std::ios::binary);
      for (const ImagePiece& piece : image.encode()) {
        out.write(reinterpret_cast<const char*>(piece.data),
                  static_cast<std::streamsize>(piece.size));
      }
    }
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << "HDF5 cannot open the image";
    return f;
  }
  fs::path dir_;
};

std::uint64_t bits_of(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// The names of the links (or attributes) of `obj`, in creation order, as HDF5 iterates them.
#if H5_VERSION_GE(1, 12, 0)
using LinkInfo = H5L_info2_t;
#else
using LinkInfo = H5L_info_t;
#endif

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const LinkInfo*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  EXPECT_GE(H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, collect, &names), 0);
  return names;
}

std::vector<std::string> attribute_names(hid_t obj, H5_index_t index) {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  EXPECT_GE(H5Aiterate2(obj, index, H5_ITER_INC, nullptr, collect, &names), 0);
  return names;
}

/// A string attribute's values, read as variable-length strings.
std::vector<std::string> read_strings(hid_t obj, const std::string& name) {
  const hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(attr, 0) << name;
  const hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<char*> raw(static_cast<std::size_t>(n));
  std::vector<std::string> out;
  if (n > 0) {
    EXPECT_GE(H5Aread(attr, type, raw.data()), 0) << name;
    for (char* s : raw) out.emplace_back(s == nullptr ? "<null>" : s);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attr);
  return out;
}

/// The stored file type of an attribute or dataset equals `expected` (HDF5's own constant).
bool has_type(hid_t obj, bool attribute, hid_t expected) {
  const hid_t type = attribute ? H5Aget_type(obj) : H5Dget_type(obj);
  const bool same = H5Tequal(type, expected) > 0;
  H5Tclose(type);
  return same;
}

std::vector<hsize_t> dims_of(hid_t dset) {
  const hid_t space = H5Dget_space(dset);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  return dims;
}

// lookup3.c's own test values (driver5): hashlittle of "" and of the 30 bytes below.
TEST(Hdf5Checksum, MatchesLookup3TestValues) {
  EXPECT_EQ(hdf5_checksum(nullptr, 0, 0), 0xdeadbeefu);
  const std::string text = "Four score and seven years ago";
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  EXPECT_EQ(hdf5_checksum(p, text.size(), 0), 0x17770551u);
  EXPECT_EQ(hdf5_checksum(p, text.size(), 1), 0xcd628161u);
}

TEST_F(Hdf5ImageTest, NumbersKeepTheirTypesAndBits) {
  Hdf5Image image;
  const Hdf5Image::ObjectId g = image.add_group(Hdf5Image::kRoot, "g");
  image.add_number_attribute(g, "i32", ElementType::kInt32,
                             static_cast<std::uint32_t>(std::int32_t{-5}));
  image.add_number_attribute(g, "i64", ElementType::kInt64,
                             static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::min()));
  image.add_number_attribute(g, "u64", ElementType::kUInt64,
                             std::numeric_limits<std::uint64_t>::max());
  image.add_number_attribute(g, "f64", ElementType::kFloat64, bits_of(-0.0));
  const std::vector<double> values = {1.5, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(), 1e-310, 6.0};
  const std::vector<std::uint64_t> ints = {0, static_cast<std::uint64_t>(std::int64_t{-7}),
                                           std::uint64_t{1} << 62};
  image.add_dataset(g, "x", ElementType::kFloat64, values.data(), values.size(), 0);
  image.add_dataset(g, "m", ElementType::kFloat64, values.data(), values.size(), 3);
  image.add_dataset(g, "n", ElementType::kInt64, ints.data(), ints.size(), 0);
  image.add_dataset(g, "u", ElementType::kUInt64, ints.data(), ints.size(), 0);
  image.add_dataset(g, "empty", ElementType::kFloat64, nullptr, 0, 0);
  image.add_dataset(g, "empty2", ElementType::kFloat64, nullptr, 0, 4);

  const hid_t f = write_and_open(image);
  ASSERT_GE(f, 0);
  const hid_t group = H5Gopen2(f, "g", H5P_DEFAULT);
  ASSERT_GE(group, 0);

  const auto attr = [&](const char* name, hid_t file_type, hid_t mem_type, void* out) {
    const hid_t a = H5Aopen(group, name, H5P_DEFAULT);
    ASSERT_GE(a, 0) << name;
    EXPECT_TRUE(has_type(a, true, file_type)) << name;
    const hid_t space = H5Aget_space(a);
    EXPECT_EQ(H5Sget_simple_extent_type(space), H5S_SCALAR) << name;
    H5Sclose(space);
    EXPECT_GE(H5Aread(a, mem_type, out), 0) << name;
    H5Aclose(a);
  };
  std::int32_t i32 = 0;
  std::int64_t i64 = 0;
  std::uint64_t u64 = 0;
  double f64 = 1.0;
  attr("i32", H5T_STD_I32LE, H5T_NATIVE_INT32, &i32);
  attr("i64", H5T_STD_I64LE, H5T_NATIVE_INT64, &i64);
  attr("u64", H5T_STD_U64LE, H5T_NATIVE_UINT64, &u64);
  attr("f64", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f64);
  EXPECT_EQ(i32, -5);
  EXPECT_EQ(i64, std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(u64, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(bits_of(f64), bits_of(-0.0));

  const auto dataset = [&](const char* name, hid_t file_type, std::vector<hsize_t> dims) {
    const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
    EXPECT_GE(d, 0) << name;
    EXPECT_TRUE(has_type(d, false, file_type)) << name;
    EXPECT_EQ(dims_of(d), dims) << name;
    return d;
  };
  std::vector<double> read(values.size());
  hid_t d = dataset("x", H5T_IEEE_F64LE, {6});
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, read.data()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(bits_of(read[i]), bits_of(values[i]));
  H5Dclose(d);
  d = dataset("m", H5T_IEEE_F64LE, {2, 3});
  std::vector<double> matrix(6);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, matrix.data()), 0);
  EXPECT_EQ(bits_of(matrix[5]), bits_of(6.0));
  H5Dclose(d);
  std::vector<std::int64_t> n(3);
  d = dataset("n", H5T_STD_I64LE, {3});
  EXPECT_GE(H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, n.data()), 0);
  EXPECT_EQ(n, (std::vector<std::int64_t>{0, -7, std::int64_t{1} << 62}));
  H5Dclose(d);
  std::vector<std::uint64_t> u(3);
  d = dataset("u", H5T_STD_U64LE, {3});
  EXPECT_GE(H5Dread(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, u.data()), 0);
  EXPECT_EQ(u, ints);
  H5Dclose(d);
  H5Dclose(dataset("empty", H5T_IEEE_F64LE, {0}));
  H5Dclose(dataset("empty2", H5T_IEEE_F64LE, {0, 4}));
  H5Gclose(group);
  H5Fclose(f);
}

// More than HDF5's default 8 links and attributes per object, all kept in the object header,
// come back in creation order (and attributes by name when asked); the creation order is
// tracked and indexed as the result reader expects.
TEST_F(Hdf5ImageTest, ManyLinksAndAttributesKeepTheirCreationOrder) {
  Hdf5Image image;
  std::vector<std::string> groups, attributes;
  for (int i = 0; i < 20; ++i) {
    groups.push_back("g" + std::to_string((i * 7) % 20));  // not in name order
    attributes.push_back("a" + std::to_string((i * 11) % 20));
    image.add_group(Hdf5Image::kRoot, groups.back());
    image.add_string_attribute(Hdf5Image::kRoot, attributes.back(), "text " + std::to_string(i));
  }
  const std::string long_name(300, 'n');  // a name length of two bytes
  image.add_group(image.find_link(Hdf5Image::kRoot, "g0"), long_name);
  groups.push_back("g0/" + long_name);

  const hid_t f = write_and_open(image);
  ASSERT_GE(f, 0);
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  std::vector<std::string> top(groups.begin(), groups.end() - 1);
  EXPECT_EQ(link_names(root), top);
  EXPECT_EQ(attribute_names(root, H5_INDEX_CRT_ORDER), attributes);
  std::vector<std::string> sorted = attributes;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(attribute_names(root, H5_INDEX_NAME), sorted);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(read_strings(root, attributes[static_cast<std::size_t>(i)]),
              std::vector<std::string>{"text " + std::to_string(i)});
  }
  const hid_t gcpl = H5Gget_create_plist(root);
  unsigned link_order = 0, attribute_order = 0;
  H5Pget_link_creation_order(gcpl, &link_order);
  H5Pget_attr_creation_order(gcpl, &attribute_order);
  EXPECT_EQ(link_order, unsigned{H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED});
  EXPECT_EQ(attribute_order, unsigned{H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED});
  H5Pclose(gcpl);
  const hid_t g0 = H5Gopen2(root, "g0", H5P_DEFAULT);
  EXPECT_EQ(link_names(g0), std::vector<std::string>{long_name});
  H5Gclose(g0);
  H5Gclose(root);
  H5Fclose(f);
}

// Over 65,535 strings (more than one global heap collection holds) in an object header over
// 64 KiB (a four-byte chunk size); empty strings, and text cut at its first NUL as HDF5's C
// API does.
TEST_F(Hdf5ImageTest, ManyAndLargeStringsReadBack) {
  Hdf5Image image;
  std::vector<std::vector<std::string>> arrays;
  for (int a = 0; a < 20; ++a) {
    std::vector<std::string> values;
    for (int i = 0; i < 3500; ++i) {
      values.push_back(i % 5 == 0 ? std::string() : std::to_string(a) + ":" + std::to_string(i));
    }
    image.add_string_array_attribute(Hdf5Image::kRoot, "s" + std::to_string(a), values);
    arrays.push_back(values);
  }
  const std::string big(100000, 'y');
  image.add_string_attribute(Hdf5Image::kRoot, "big", big);
  image.add_string_attribute(Hdf5Image::kRoot, "nul", std::string("a\0b", 3));
  image.add_string_array_attribute(Hdf5Image::kRoot, "none", {});

  const hid_t f = write_and_open(image);
  ASSERT_GE(f, 0);
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  for (int a = 0; a < 20; ++a) {
    EXPECT_EQ(read_strings(root, "s" + std::to_string(a)), arrays[static_cast<std::size_t>(a)]);
  }
  EXPECT_EQ(read_strings(root, "big"), std::vector<std::string>{big});
  EXPECT_EQ(read_strings(root, "nul"), std::vector<std::string>{"a"});
  EXPECT_TRUE(read_strings(root, "none").empty());
  H5Gclose(root);
  H5Fclose(f);
}

TEST(Hdf5Image, RefusesWhatItCannotRepresent) {
  Hdf5Image image;
  image.add_group(Hdf5Image::kRoot, "g");
  EXPECT_THROW(image.add_group(Hdf5Image::kRoot, "g"), ImageError);
  EXPECT_THROW(image.add_group(Hdf5Image::kRoot, ""), ImageError);
  EXPECT_THROW(image.add_group(Hdf5Image::kRoot, std::string(70000, 'x')), ImageError);
  image.add_string_attribute(Hdf5Image::kRoot, "a", "x");
  EXPECT_THROW(image.add_string_attribute(Hdf5Image::kRoot, "a", "y"), ImageError);
  // 16 bytes a string element: 5,000 of them exceed a message's 65,535 bytes.
  EXPECT_THROW(image.add_string_array_attribute(Hdf5Image::kRoot, "many",
                                                std::vector<std::string>(5000, "v")),
               ImageError);
}

// Equal content, equal bytes (no times or addresses of the process in the file).
TEST(Hdf5Image, EqualContentGivesEqualBytes) {
  const auto build = [] {
    Hdf5Image image;
    const std::vector<double> v = {1, 2, 3};
    const auto g = image.add_group(Hdf5Image::kRoot, "g");
    image.add_dataset(g, "v", ElementType::kFloat64, v.data(), v.size(), 0);
    image.add_string_attribute(g, "s", "text");
    std::vector<unsigned char> bytes;
    for (const ImagePiece& p : image.encode()) bytes.insert(bytes.end(), p.data, p.data + p.size);
    return bytes;
  };
  EXPECT_EQ(build(), build());
}

}  // namespace
}  // namespace formation::h5
