#include "formation/io/hdf5_image.hpp"

// Field by field, the structures below follow "HDF5 File Format Specification Version 3.0"
// (The HDF Group), sections II.A (superblock), III.E (global heap), IV.A (object headers) and
// IV.A.2 (the messages); each function names the structure it writes.

#include <algorithm>
#include <cstring>
#include <utility>

namespace formation::h5 {
namespace {

constexpr std::uint64_t kUndefinedAddress = ~std::uint64_t{0};
constexpr std::size_t kSuperblockSize = 48;
constexpr std::size_t kCollectionHeaderSize = 16;  // "GCOL", version, reserved, size
constexpr std::size_t kHeapObjectHeaderSize = 16;  // index, references, reserved, size
constexpr std::size_t kMinCollectionSize = 4096;   // what HDF5 reads a collection's start with
constexpr std::size_t kMaxObjectsPerCollection = 65535;  // 16-bit index, 0 is the free space
constexpr std::size_t kDefaultMaxCompact = 8;      // HDF5's phase change defaults
constexpr std::uint16_t kDefaultMinDense = 6;
constexpr std::size_t kMaxMessageSize = 65535;     // 16-bit size field

// Object header message types.
constexpr std::uint8_t kDataspaceMessage = 0x01;
constexpr std::uint8_t kLinkInfoMessage = 0x02;
constexpr std::uint8_t kDatatypeMessage = 0x03;
constexpr std::uint8_t kFillValueMessage = 0x05;
constexpr std::uint8_t kLinkMessage = 0x06;
constexpr std::uint8_t kLayoutMessage = 0x08;
constexpr std::uint8_t kGroupInfoMessage = 0x0A;
constexpr std::uint8_t kAttributeMessage = 0x0C;
constexpr std::uint8_t kAttributeInfoMessage = 0x15;
constexpr std::uint8_t kConstantMessage = 0x01;  // message flag: never changes

// Bytes of the fixed-size messages as written here.
constexpr std::size_t kGroupLinkInfoSize = 34;       // creation order tracked and indexed
constexpr std::size_t kGroupAttributeInfoSize = 28;  // the same
constexpr std::size_t kDatasetAttributeInfoSize = 18;  // creation order not tracked
constexpr std::size_t kFillValueSize = 8;
constexpr std::size_t kLayoutSize = 18;              // contiguous
std::size_t group_info_size(bool phase_change) { return phase_change ? 6 : 2; }

// Object header flags.
constexpr std::uint8_t kAttributeOrderTracked = 0x04;
constexpr std::uint8_t kAttributeOrderIndexed = 0x08;
constexpr std::uint8_t kPhaseChangeStored = 0x10;

std::size_t padded8(std::size_t n) { return (n + 7) / 8 * 8; }

/// The text HDF5's C API would store for `s`: up to its first NUL.
std::size_t c_length(const std::string& s) { return std::strlen(s.c_str()); }

/// Appends little-endian fields to a byte buffer.
class Encoder {
 public:
  explicit Encoder(std::vector<unsigned char>& out) : out_(out) {}
  void u8(std::uint64_t v) { out_.push_back(static_cast<unsigned char>(v)); }
  void u16(std::uint64_t v) { little(v, 2); }
  void u32(std::uint64_t v) { little(v, 4); }
  void u64(std::uint64_t v) { little(v, 8); }
  void little(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) u8(v >> (8 * i));
  }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    out_.insert(out_.end(), p, p + n);
  }
  void zeros(std::size_t n) { out_.insert(out_.end(), n, 0); }

 private:
  std::vector<unsigned char>& out_;
};

/// Bytes of the datatype message (IV.A.2.d) of `type`: version 1, class bit fields, size,
/// properties.
std::size_t datatype_size(ElementType type) {
  switch (type) {
    case ElementType::kFloat64: return 20;
    case ElementType::kString: return 20;
    case ElementType::kInt32:
    case ElementType::kInt64:
    case ElementType::kUInt64: break;
  }
  return 12;
}

/// Bytes of one element of `type` in the file.
std::size_t element_size(ElementType type) {
  switch (type) {
    case ElementType::kInt32: return 4;
    case ElementType::kString: return 16;  // sequence length, collection address, index
    case ElementType::kFloat64:
    case ElementType::kInt64:
    case ElementType::kUInt64: break;
  }
  return 8;
}

/// A fixed-point type (class 0): byte order little-endian, zero padding, signed or not.
void encode_fixed_point(Encoder& e, bool is_signed, std::uint32_t bytes) {
  e.u8(0x10);                    // version 1, class 0
  e.u8(is_signed ? 0x08 : 0x00); // bit 3: signed
  e.u16(0);
  e.u32(bytes);
  e.u16(0);                      // bit offset
  e.u16(8 * bytes);              // bit precision
}

void encode_datatype(Encoder& e, ElementType type) {
  switch (type) {
    case ElementType::kFloat64:
      e.u8(0x11);                // version 1, class 1 (floating point)
      e.u8(0x20);                // little-endian, zero padding, implied leading mantissa bit
      e.u8(63);                  // sign bit
      e.u8(0);
      e.u32(8);
      e.u16(0);                  // bit offset
      e.u16(64);                 // precision
      e.u8(52);                  // exponent location
      e.u8(11);                  // exponent size
      e.u8(0);                   // mantissa location
      e.u8(52);                  // mantissa size
      e.u32(1023);               // exponent bias
      return;
    case ElementType::kInt32: encode_fixed_point(e, true, 4); return;
    case ElementType::kInt64: encode_fixed_point(e, true, 8); return;
    case ElementType::kUInt64: encode_fixed_point(e, false, 8); return;
    case ElementType::kString:
      e.u8(0x19);                // version 1, class 9 (variable length)
      e.u8(0x01);                // a string, null-terminated padding
      e.u8(0x01);                // UTF-8
      e.u8(0);
      e.u32(16);
      encode_fixed_point(e, false, 1);  // its base type: unsigned 8-bit characters
      return;
  }
}

/// Bytes of the dataspace message (IV.A.2.b, version 2) of the given rank.
std::size_t dataspace_size(int rank) { return 4 + 8 * static_cast<std::size_t>(rank); }

void encode_dataspace(Encoder& e, const std::vector<std::uint64_t>& dims) {
  e.u8(2);                       // version
  e.u8(dims.size());             // rank
  e.u8(0);                       // no maximum dimensions: fixed size
  e.u8(dims.empty() ? 0 : 1);    // scalar or simple
  for (std::uint64_t d : dims) e.u64(d);
}

/// Size of the chunk-size field of an object header (IV.A.1.b flags, bits 0-1).
int chunk_size_width(std::size_t size) {
  if (size < (std::size_t{1} << 8)) return 1;
  if (size < (std::size_t{1} << 16)) return 2;
  return 4;
}

std::uint8_t chunk_size_flag(int width) { return width == 1 ? 0 : width == 2 ? 1 : 2; }

int name_length_width(std::size_t length) {
  if (length < (std::size_t{1} << 8)) return 1;
  if (length < (std::size_t{1} << 16)) return 2;
  return 4;
}

/// Bytes of a link message (IV.A.2.g): version, flags, creation order, name length, name, the
/// object header's address.
std::size_t link_message_size(std::size_t name_size) {
  return 2 + 8 + static_cast<std::size_t>(name_length_width(name_size)) + name_size + 8;
}

/// Bytes of an attribute message (IV.A.2.m, version 3): version, flags, three sizes, the name's
/// character set, the name with its NUL, datatype, dataspace, `count` elements.
std::size_t attribute_message_size(std::size_t name_size, ElementType type, bool scalar,
                                   std::size_t count) {
  return 9 + name_size + 1 + datatype_size(type) + dataspace_size(scalar ? 0 : 1) +
         count * element_size(type);
}

std::uint32_t rotate(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

}  // namespace

std::uint32_t hdf5_checksum(const unsigned char* k, std::size_t length, std::uint32_t initial) {
  std::uint32_t a = 0xdeadbeef + static_cast<std::uint32_t>(length) + initial;
  std::uint32_t b = a;
  std::uint32_t c = a;
  const auto word = [](const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  };
  while (length > 12) {
    a += word(k);
    b += word(k + 4);
    c += word(k + 8);
    // mix(a, b, c)
    a -= c; a ^= rotate(c, 4);  c += b;
    b -= a; b ^= rotate(a, 6);  a += c;
    c -= b; c ^= rotate(b, 8);  b += a;
    a -= c; a ^= rotate(c, 16); c += b;
    b -= a; b ^= rotate(a, 19); a += c;
    c -= b; c ^= rotate(b, 4);  b += a;
    length -= 12;
    k += 12;
  }
  if (length == 0) return c;
  // The last 1-12 bytes, zero-extended.
  unsigned char tail[12] = {};
  std::memcpy(tail, k, length);
  a += word(tail);
  b += word(tail + 4);
  c += word(tail + 8);
  // final(a, b, c)
  c ^= b; c -= rotate(b, 14);
  a ^= c; a -= rotate(c, 11);
  b ^= a; b -= rotate(a, 25);
  c ^= b; c -= rotate(b, 16);
  a ^= c; a -= rotate(c, 4);
  b ^= a; b -= rotate(a, 14);
  c ^= b; c -= rotate(b, 24);
  return c;
}

Hdf5Image::Hdf5Image() { objects_.push_back(Object{true, {}, {}}); }

Hdf5Image::ObjectId Hdf5Image::find_link(ObjectId parent, const std::string& name) const {
  for (const Link& link : objects_[parent].links) {
    if (link.name == name) return link.target;
  }
  return kNoObject;
}

bool Hdf5Image::is_group(ObjectId object) const { return objects_[object].group; }

bool Hdf5Image::has_attribute(ObjectId object, const std::string& name) const {
  const auto& attributes = objects_[object].attributes;
  return std::any_of(attributes.begin(), attributes.end(),
                     [&](const Attribute& a) { return a.name == name; });
}

std::string Hdf5Image::new_link_name(ObjectId parent, const std::string& name) const {
  std::string stored = name.substr(0, c_length(name));
  if (stored.empty() || find_link(parent, stored) != kNoObject) {
    throw ImageError("link name '" + stored + "' is empty or already taken in its group");
  }
  if (link_message_size(stored.size()) > kMaxMessageSize) {
    throw ImageError("link name of " + std::to_string(stored.size()) +
                     " bytes: longer than an HDF5 link message can hold");
  }
  return stored;
}

Hdf5Image::ObjectId Hdf5Image::add_group(ObjectId parent, const std::string& name) {
  std::string link = new_link_name(parent, name);
  objects_.push_back(Object{true, {}, {}});
  objects_[parent].links.push_back({std::move(link), objects_.size() - 1});
  return objects_.size() - 1;
}

Hdf5Image::ObjectId Hdf5Image::add_dataset(ObjectId parent, const std::string& name,
                                           ElementType type, const void* values,
                                           std::size_t count, std::size_t cols) {
  std::string link = new_link_name(parent, name);
  Object dataset{false, {}, {}};
  dataset.type = type;
  dataset.values = values;
  dataset.count = count;
  dataset.cols = cols;
  objects_.push_back(std::move(dataset));
  objects_[parent].links.push_back({std::move(link), objects_.size() - 1});
  return objects_.size() - 1;
}

std::size_t Hdf5Image::add_heap_object(const std::string& text) {
  heap_texts_.push_back(text.substr(0, c_length(text)));
  return heap_texts_.size() - 1;
}

std::string Hdf5Image::new_attribute_name(ObjectId object, const std::string& name,
                                          ElementType type, bool scalar,
                                          std::size_t count) const {
  std::string stored = name.substr(0, c_length(name));
  if (stored.empty() || has_attribute(object, stored)) {
    throw ImageError("attribute name '" + stored + "' is empty or already taken");
  }
  if (objects_[object].attributes.size() >= kMaxMessageSize) {  // 16-bit creation index
    throw ImageError("more than " + std::to_string(kMaxMessageSize) + " attributes on one object");
  }
  const std::size_t message = attribute_message_size(stored.size(), type, scalar, count);
  if (message > kMaxMessageSize) {
    throw ImageError("attribute '" + stored + "' needs " + std::to_string(message) +
                     " bytes in its object header, more than the " +
                     std::to_string(kMaxMessageSize) + " an HDF5 message can hold");
  }
  return stored;
}

void Hdf5Image::add_number_attribute(ObjectId object, const std::string& name, ElementType type,
                                     std::uint64_t bits) {
  std::string stored = new_attribute_name(object, name, type, true, 1);
  objects_[object].attributes.push_back(Attribute{std::move(stored), type, true, bits, {}});
}

void Hdf5Image::add_string_attribute(ObjectId object, const std::string& name,
                                     const std::string& value) {
  std::string stored = new_attribute_name(object, name, ElementType::kString, true, 1);
  objects_[object].attributes.push_back(
      Attribute{std::move(stored), ElementType::kString, true, 0, {add_heap_object(value)}});
}

void Hdf5Image::add_string_array_attribute(ObjectId object, const std::string& name,
                                           const std::vector<std::string>& values) {
  Attribute attribute{new_attribute_name(object, name, ElementType::kString, false, values.size()),
                      ElementType::kString, false, 0, {}};
  for (const std::string& v : values) attribute.heap_objects.push_back(add_heap_object(v));
  objects_[object].attributes.push_back(std::move(attribute));
}

/// Bytes of an object header's messages (IV.A.1.b, version 2: one chunk, no gap).
std::size_t Hdf5Image::messages_size(const Object& object) const {
  const bool tracked = object.group;
  const std::size_t message_header = tracked ? 6 : 4;  // type, size, flags[, creation order]
  std::size_t messages = 0;
  if (object.group) {
    messages += message_header + kGroupLinkInfoSize;
    messages += message_header + group_info_size(object.links.size() > kDefaultMaxCompact);
    messages += message_header + kGroupAttributeInfoSize;
    for (const Link& link : object.links) {
      messages += message_header + link_message_size(link.name.size());
    }
  } else {
    messages += message_header + dataspace_size(object.cols > 0 ? 2 : 1);
    messages += message_header + datatype_size(object.type);
    messages += message_header + kFillValueSize;
    messages += message_header + kLayoutSize;
    messages += message_header + kDatasetAttributeInfoSize;
  }
  for (const Attribute& a : object.attributes) {
    const std::size_t count = a.scalar ? 1 : a.heap_objects.size();
    messages += message_header + attribute_message_size(a.name.size(), a.type, a.scalar, count);
  }
  return messages;
}

/// Whether the object header stores its attribute phase change values: a group's, when its
/// attributes (all in the header) outnumber HDF5's default maximum for compact storage.
bool Hdf5Image::stores_attribute_phase_change(const Object& object) {
  return object.group && object.attributes.size() > kDefaultMaxCompact;
}

/// Bytes of an object header, from "OHDR" to its checksum included.
std::size_t Hdf5Image::header_size(const Object& object) const {
  const std::size_t messages = messages_size(object);
  const bool phase_change = stores_attribute_phase_change(object);
  return 6 + (phase_change ? 4 : 0) + chunk_size_width(messages) + messages + 4;
}

void Hdf5Image::encode_header(const Object& object, std::vector<unsigned char>& out) const {
  const std::size_t start = out.size();
  const std::size_t total = header_size(object);
  const bool tracked = object.group;
  const bool phase_change = stores_attribute_phase_change(object);
  const std::size_t body = messages_size(object);
  const int width = chunk_size_width(body);

  Encoder e(out);
  e.bytes("OHDR", 4);
  e.u8(2);  // version
  std::uint8_t flags = chunk_size_flag(width);
  if (tracked) flags |= kAttributeOrderTracked | kAttributeOrderIndexed;
  if (phase_change) flags |= kPhaseChangeStored;
  e.u8(flags);
  if (phase_change) {
    e.u16(object.attributes.size());  // max compact: all of them, stored in the header
    e.u16(kDefaultMinDense);
  }
  e.little(body, width);

  const auto message = [&](std::uint8_t type, std::size_t size, std::uint8_t message_flags,
                           std::size_t creation_order) {
    e.u8(type);
    e.u16(size);
    e.u8(message_flags);
    if (tracked) e.u16(creation_order);
  };

  if (object.group) {
    // Link info (IV.A.2.c): creation order tracked and indexed; no dense storage.
    message(kLinkInfoMessage, kGroupLinkInfoSize, 0, 0);
    e.u8(0);
    e.u8(0x03);
    e.u64(object.links.size());  // the next creation order
    e.u64(kUndefinedAddress);    // fractal heap
    e.u64(kUndefinedAddress);    // name index
    e.u64(kUndefinedAddress);    // creation order index
    // Group info (IV.A.2.k): the phase change values when the links outnumber the default.
    const bool many_links = object.links.size() > kDefaultMaxCompact;
    message(kGroupInfoMessage, group_info_size(many_links), kConstantMessage, 0);
    e.u8(0);
    e.u8(many_links ? 0x01 : 0x00);
    if (many_links) {
      e.u16(object.links.size());
      e.u16(kDefaultMinDense);
    }
    // Attribute info (IV.A.2.v): creation order tracked and indexed; no dense storage.
    message(kAttributeInfoMessage, kGroupAttributeInfoSize, 0, 0);
    e.u8(0);
    e.u8(0x03);
    e.u16(object.attributes.size());  // the next creation index
    e.u64(kUndefinedAddress);
    e.u64(kUndefinedAddress);
    e.u64(kUndefinedAddress);
    // Links (IV.A.2.g): hard, with their creation order, ASCII names.
    for (std::size_t i = 0; i < object.links.size(); ++i) {
      const Link& link = object.links[i];
      const int name_width = name_length_width(link.name.size());
      message(kLinkMessage, link_message_size(link.name.size()), 0, 0);
      e.u8(1);  // version
      e.u8(0x04 | (name_width == 1 ? 0 : name_width == 2 ? 1 : 2));
      e.u64(i);
      e.little(link.name.size(), name_width);
      e.bytes(link.name.data(), link.name.size());
      e.u64(objects_[link.target].header_address);
    }
  } else {
    std::vector<std::uint64_t> dims;
    if (object.cols > 0) {
      dims = {object.count / object.cols, object.cols};
    } else {
      dims = {object.count};
    }
    message(kDataspaceMessage, dataspace_size(static_cast<int>(dims.size())), 0, 0);
    encode_dataspace(e, dims);
    message(kDatatypeMessage, datatype_size(object.type), kConstantMessage, 0);
    encode_datatype(e, object.type);
    // Fill value (IV.A.2.f, version 2): allocated late, written if set, the default (zero).
    message(kFillValueMessage, kFillValueSize, kConstantMessage, 0);
    e.u8(2);
    e.u8(2);
    e.u8(2);
    e.u8(1);
    e.u32(0);
    // Layout (IV.A.2.i, version 3): contiguous; an empty dataset has no storage.
    message(kLayoutMessage, kLayoutSize, 0, 0);
    e.u8(3);
    e.u8(1);
    e.u64(object.count > 0 ? object.data_address : kUndefinedAddress);
    e.u64(object.count * element_size(object.type));
    // Attribute info: creation order neither tracked nor indexed; no dense storage.
    message(kAttributeInfoMessage, kDatasetAttributeInfoSize, 0, 0);
    e.u8(0);
    e.u8(0);
    e.u64(kUndefinedAddress);
    e.u64(kUndefinedAddress);
  }

  // Attributes (IV.A.2.m, version 3); the creation index is the message's creation order.
  for (std::size_t i = 0; i < object.attributes.size(); ++i) {
    const Attribute& a = object.attributes[i];
    const std::size_t count = a.scalar ? 1 : a.heap_objects.size();
    const std::size_t space = dataspace_size(a.scalar ? 0 : 1);
    message(kAttributeMessage, attribute_message_size(a.name.size(), a.type, a.scalar, count), 0,
            i);
    e.u8(3);  // version
    e.u8(0);
    e.u16(a.name.size() + 1);
    e.u16(datatype_size(a.type));
    e.u16(space);
    e.u8(0);  // name in ASCII
    e.bytes(a.name.c_str(), a.name.size() + 1);
    encode_datatype(e, a.type);
    if (a.scalar) {
      encode_dataspace(e, {});
    } else {
      encode_dataspace(e, {static_cast<std::uint64_t>(a.heap_objects.size())});
    }
    if (a.type != ElementType::kString) {
      e.little(a.bits, static_cast<int>(element_size(a.type)));
      continue;
    }
    for (std::size_t object_number : a.heap_objects) {
      e.u32(heap_texts_[object_number].size());
      e.u64(collection_addresses_[object_number / kMaxObjectsPerCollection]);
      e.u32(object_number % kMaxObjectsPerCollection + 1);
    }
  }

  const std::uint32_t checksum = hdf5_checksum(out.data() + start, out.size() - start);
  e.u32(checksum);
  if (out.size() - start != total) {
    throw ImageError("internal error: an object header took " +
                     std::to_string(out.size() - start) + " bytes, not " +
                     std::to_string(total));
  }
}

std::vector<ImagePiece> Hdf5Image::encode() {
  // Global heap collections (III.E) right after the superblock, each at least 4096 bytes, with
  // its free space as object 0 at the end.
  const std::size_t collections =
      (heap_texts_.size() + kMaxObjectsPerCollection - 1) / kMaxObjectsPerCollection;
  std::vector<std::size_t> collection_sizes;
  for (std::size_t c = 0; c < collections; ++c) {
    std::size_t used = kCollectionHeaderSize;
    const std::size_t first = c * kMaxObjectsPerCollection;
    const std::size_t last = std::min(first + kMaxObjectsPerCollection, heap_texts_.size());
    for (std::size_t i = first; i < last; ++i) {
      used += kHeapObjectHeaderSize + padded8(heap_texts_[i].size());
    }
    collection_sizes.push_back(std::max(kMinCollectionSize, used + kHeapObjectHeaderSize));
  }
  std::uint64_t address = kSuperblockSize;
  collection_addresses_.clear();
  for (std::size_t size : collection_sizes) {
    collection_addresses_.push_back(address);
    address += size;
  }
  for (Object& object : objects_) {
    object.header_address = address;
    address += header_size(object);
  }
  address = padded8(address);  // the values start 8-byte aligned
  const std::uint64_t metadata_size = address;
  for (Object& object : objects_) {
    if (object.group || object.count == 0) continue;
    object.data_address = address;
    address += object.count * element_size(object.type);
  }
  const std::uint64_t end_of_file = address;

  metadata_.clear();
  metadata_.reserve(metadata_size);
  Encoder e(metadata_);
  // Superblock (II.A, version 2).
  e.bytes("\x89HDF\r\n\x1a\n", 8);
  e.u8(2);  // version
  e.u8(8);  // size of offsets
  e.u8(8);  // size of lengths
  e.u8(0);  // file consistency flags
  e.u64(0);                  // base address
  e.u64(kUndefinedAddress);  // no superblock extension
  e.u64(end_of_file);
  e.u64(objects_[kRoot].header_address);
  e.u32(hdf5_checksum(metadata_.data(), metadata_.size()));

  for (std::size_t c = 0; c < collection_sizes.size(); ++c) {
    const std::size_t start = metadata_.size();
    e.bytes("GCOL", 4);
    e.u8(1);  // version
    e.zeros(3);
    e.u64(collection_sizes[c]);
    const std::size_t first = c * kMaxObjectsPerCollection;
    const std::size_t last = std::min(first + kMaxObjectsPerCollection, heap_texts_.size());
    for (std::size_t i = first; i < last; ++i) {
      const std::string& text = heap_texts_[i];
      e.u16(i - first + 1);  // index
      e.u16(0);              // reference count (HDF5 writes 0 for attribute strings)
      e.u32(0);
      e.u64(text.size());
      e.bytes(text.data(), text.size());
      e.zeros(padded8(text.size()) - text.size());
    }
    const std::size_t free_space = collection_sizes[c] - (metadata_.size() - start);
    e.u16(0);  // object 0: the free space, its header included
    e.u16(0);
    e.u32(0);
    e.u64(free_space);
    e.zeros(free_space - kHeapObjectHeaderSize);
  }
  for (const Object& object : objects_) encode_header(object, metadata_);
  e.zeros(metadata_size - metadata_.size());

  std::vector<ImagePiece> pieces{{metadata_.data(), metadata_.size()}};
  swapped_values_.clear();
  for (const Object& object : objects_) {
    if (object.group || object.count == 0) continue;
    const std::size_t bytes = object.count * element_size(object.type);
    const auto* values = static_cast<const unsigned char*>(object.values);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    pieces.push_back({values, bytes});
#else
    std::vector<unsigned char> little(bytes);
    for (std::size_t i = 0; i < bytes; i += 8) {
      for (int b = 0; b < 8; ++b) little[i + b] = values[i + 7 - b];
    }
    swapped_values_.push_back(std::move(little));
    pieces.push_back({swapped_values_.back().data(), bytes});
#endif
  }
  return pieces;
}

}  // namespace formation::h5
