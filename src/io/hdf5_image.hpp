#pragma once
// An encoder of HDF5 files (in the structures' versions HDF5 1.8 introduced, which 1.8 and
// later read) for the one kind of file formation-sim writes: groups, contiguous datasets of
// 64-bit numbers, and scalar or 1-D attributes of numbers and variable-length UTF-8 strings. It
// builds the file's bytes without the HDF5 library, whose start-up and bookkeeping cost more
// than the rest of a run's output (docs/performance.md); the library still reads every file
// (io/result_reader.cpp), and the tests check what is written here against it and h5py.
//
// What a file holds, in order (docs/result-format.md, "On disk"):
//   superblock version 2                      the root group's address and the end of file
//   global heap collections                   the text of every string attribute
//   one object header (version 2) per object  groups: link info, group info, attribute info,
//                                             links, attributes; datasets: dataspace, datatype,
//                                             fill value, layout, attribute info, attributes
//   the datasets' values                      little-endian, contiguous, in the order added
// Links and attributes are stored in the object header ("compact" storage) whatever their
// number. Groups track and index the creation order of their links and attributes, datasets do
// not (as HDF5 does with our creation properties), so a reader sees the write order.
// Modification times are not stored: equal content gives byte-identical files.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace formation::h5 {

/// A file the encoder cannot represent (a name or an attribute too large for its field).
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The element types of attributes and datasets, all little-endian.
enum class ElementType { kFloat64, kInt32, kInt64, kUInt64, kString };

/// One contiguous piece of the file image: bytes owned by the encoder or the caller's data.
struct ImagePiece {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
};

class Hdf5Image {
 public:
  using ObjectId = std::size_t;
  static constexpr ObjectId kRoot = 0;

  Hdf5Image();

  /// The object `parent` links to as `name`, or kNoObject.
  static constexpr ObjectId kNoObject = static_cast<ObjectId>(-1);
  ObjectId find_link(ObjectId parent, const std::string& name) const;
  bool is_group(ObjectId object) const;
  bool has_attribute(ObjectId object, const std::string& name) const;

  /// Adds the group `name` to the group `parent` (ImageError when the name is empty or taken;
  /// the caller checks that it is neither "." nor ".." and holds no '/').
  ObjectId add_group(ObjectId parent, const std::string& name);

  /// Adds the dataset `name` to the group `parent`: `count` 64-bit elements of `type` (kFloat64,
  /// kInt64 or kUInt64) at `values`, shaped {count} when `cols` is 0, else {count / cols, cols}.
  /// The values are not copied: they must stay unchanged until the pieces of `encode` are
  /// written.
  ObjectId add_dataset(ObjectId parent, const std::string& name, ElementType type,
                       const void* values, std::size_t count, std::size_t cols);

  /// Adds a scalar number attribute; `bits` holds the value's bit pattern (a double's, or the
  /// integer's two's complement in the low 32 bits for kInt32).
  void add_number_attribute(ObjectId object, const std::string& name, ElementType type,
                            std::uint64_t bits);
  /// Adds a scalar string attribute. As with HDF5's C API, the text ends at its first NUL.
  void add_string_attribute(ObjectId object, const std::string& name, const std::string& value);
  /// Adds a 1-D string attribute of values.size() elements.
  void add_string_array_attribute(ObjectId object, const std::string& name,
                                  const std::vector<std::string>& values);

  /// The file's bytes, as the encoder's metadata followed by each dataset's values. The pieces
  /// stay valid while this object and the datasets' values live.
  std::vector<ImagePiece> encode();

 private:
  struct Attribute {
    std::string name;
    ElementType type;
    bool scalar;
    std::uint64_t bits;                     // numbers
    std::vector<std::size_t> heap_objects;  // strings: their global heap objects
  };
  struct Link {
    std::string name;
    ObjectId target;
  };
  struct Object {
    bool group;
    std::vector<Link> links;
    std::vector<Attribute> attributes;
    // datasets
    ElementType type = ElementType::kFloat64;
    const void* values = nullptr;
    std::size_t count = 0;
    std::size_t cols = 0;
    std::uint64_t header_address = 0;
    std::uint64_t data_address = 0;
  };

  /// `name` as stored (up to a NUL), or ImageError when it cannot be added.
  std::string new_link_name(ObjectId parent, const std::string& name) const;
  std::string new_attribute_name(ObjectId object, const std::string& name, ElementType type,
                                 bool scalar, std::size_t count) const;
  std::size_t add_heap_object(const std::string& text);
  static bool stores_attribute_phase_change(const Object& object);
  std::size_t messages_size(const Object& object) const;
  std::size_t header_size(const Object& object) const;
  void encode_header(const Object& object, std::vector<unsigned char>& out) const;

  std::vector<Object> objects_;
  std::vector<std::string> heap_texts_;  // global heap objects, in order
  std::vector<std::uint64_t> collection_addresses_;
  std::vector<unsigned char> metadata_;
  std::vector<std::vector<unsigned char>> swapped_values_;  // big-endian hosts only
};

/// HDF5's metadata checksum: Bob Jenkins' lookup3 hash (hashlittle) with initial value 0.
std::uint32_t hdf5_checksum(const unsigned char* data, std::size_t size,
                            std::uint32_t initial = 0);

}  // namespace formation::h5
