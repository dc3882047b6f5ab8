#include "formation/io/result_file.hpp"

// The result writer: the file's bytes are encoded in memory (io/hdf5_image.hpp, without the
// HDF5 library), then written with POSIX calls into a temporary file renamed into place
// (io/atomic_file.hpp). The layout is described in io/result_layout.hpp.

#include <fcntl.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "formation/io/atomic_file.hpp"
#include "formation/io/hdf5_image.hpp"
#include "formation/io/result_failure.hpp"
#include "formation/io/result_layout.hpp"

namespace formation {
namespace {

using namespace h5;  // the encoder and the layout names
using ObjectId = Hdf5Image::ObjectId;

/// What the encoder refers to while the file is built: the image, and the integer datasets'
/// values converted to 64-bit words (the float64 datasets are referred to where they are).
struct WriteContext {
  Hdf5Image image;
  std::deque<std::vector<std::uint64_t>> integer_values;
};

std::uint64_t double_bits(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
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

ElementType element_type(NumberType type) {
  switch (type) {
    case NumberType::kInt64: return ElementType::kInt64;
    case NumberType::kUInt64: return ElementType::kUInt64;
    case NumberType::kFloat64: break;
  }
  return ElementType::kFloat64;
}

/// Adds the scalar attribute `name` = value as `type`.
void add_number_attribute(Hdf5Image& image, ObjectId object, const std::string& name,
                          NumberType type, double value, const std::string& where) {
  const std::string what = "attribute " + squote(name) + " of " + squote(where);
  std::uint64_t bits = double_bits(value);
  if (type == NumberType::kInt64) {
    bits = static_cast<std::uint64_t>(exact_integer<std::int64_t>(value, what));
  } else if (type == NumberType::kUInt64) {
    bits = exact_integer<std::uint64_t>(value, what);
  }
  image.add_number_attribute(object, name, element_type(type), bits);
}

/// `values` as the 64-bit words of integer type T (two's complement for int64), or a Failure
/// naming the first value T cannot hold exactly. The message is built only for that value (a
/// dataset holds ~1,000).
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

/// An integer dataset's exact values (Dataset::integers, e.g. seeds above 2^53): checked to be
/// one per value, stored as they are.
const std::uint64_t* exact_integers(const Dataset& ds, const std::string& what) {
  if (ds.type == NumberType::kFloat64) throw Failure(what + ": exact integers for a float64 dataset");
  if (ds.integers.size() != ds.values.size()) {
    throw Failure(what + ": " + std::to_string(ds.integers.size()) + " exact integers for " +
                  std::to_string(ds.values.size()) + " values");
  }
  return ds.integers.data();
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

/// The subgroup `name` of `parent`, created when absent; `where` names it for errors.
ObjectId open_or_create_group(Hdf5Image& image, ObjectId parent, const std::string& name,
                              const std::string& where) {
  const ObjectId found = image.find_link(parent, name);
  if (found == Hdf5Image::kNoObject) return image.add_group(parent, name);
  if (!image.is_group(found)) {
    throw Failure(squote(where) + " is a dataset, so it cannot hold other datasets");
  }
  return found;
}

void write_dataset(WriteContext& ctx, ObjectId controller_group, const std::string& controller,
                   const Dataset& ds) {
  Hdf5Image& image = ctx.image;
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

  ObjectId loc = controller_group;
  std::string prefix = controller;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += "/" + parts[i];
    loc = open_or_create_group(image, loc, parts[i], prefix);
  }
  const std::string& leaf = parts.back();
  if (image.find_link(loc, leaf) != Hdf5Image::kNoObject) {
    throw Failure("dataset " + squote(where) + " is given twice (or names a group)");
  }

  const std::string what = "cannot write dataset " + squote(where);
  const void* values = ds.values.data();
  if (!ds.integers.empty()) {
    values = exact_integers(ds, what);
  } else if (ds.type == NumberType::kInt64 || ds.type == NumberType::kUInt64) {
    ctx.integer_values.push_back(ds.type == NumberType::kInt64
                                     ? integer_words<std::int64_t>(ds.values, what)
                                     : integer_words<std::uint64_t>(ds.values, what));
    values = ctx.integer_values.back().data();
  }
  const ObjectId dset = image.add_dataset(loc, leaf, element_type(ds.type), values,
                                          ds.values.size(), ds.cols > 1 ? cols : 0);
  image.add_string_attribute(dset, kUnits, ds.units);
  if (!ds.description.empty()) image.add_string_attribute(dset, kDescription, ds.description);
}

bool invalid_entry_part(const std::string& part) {
  return part.empty() || part == "." || part == "..";
}

/// Creates the group of one entry: "a" at the root, or "a/b" (a follower of a formation entry)
/// inside the group a written before.
ObjectId create_entry_group(Hdf5Image& image, const std::string& name) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) {
    if (invalid_entry_part(name)) {
      throw Failure("invalid controller name " + squote(name) +
                    " (must be non-empty, not '.' or '..', and at most one '/')");
    }
    if (image.find_link(Hdf5Image::kRoot, name) != Hdf5Image::kNoObject) {
      throw Failure("controller " + squote(name) + " is given twice");
    }
    return image.add_group(Hdf5Image::kRoot, name);
  }
  const std::string parent = name.substr(0, slash);
  const std::string child = name.substr(slash + 1);
  if (invalid_entry_part(parent) || invalid_entry_part(child) ||
      child.find('/') != std::string::npos) {
    throw Failure("invalid controller name " + squote(name) +
                  " (expected 'controller' or 'controller/follower', each part non-empty, "
                  "not '.' or '..')");
  }
  const ObjectId group = image.find_link(Hdf5Image::kRoot, parent);
  if (group == Hdf5Image::kNoObject) {
    throw Failure("entry " + squote(name) + ": its formation entry " + squote(parent) +
                  " must be written before it");
  }
  if (!image.is_group(group)) {
    throw Failure("entry " + squote(name) + ": " + squote(parent) + " is not a group");
  }
  if (image.find_link(group, child) != Hdf5Image::kNoObject) {
    throw Failure("entry " + squote(name) + ": " + squote(parent) + " already has a member " +
                  squote(child) + " (a dataset group or a follower given twice)");
  }
  return image.add_group(group, child);
}

void write_controller(WriteContext& ctx, const ControllerResult& result) {
  Hdf5Image& image = ctx.image;
  const std::string& name = result.controller;
  const ObjectId group = create_entry_group(image, name);

  for (const Attribute& metric : result.metrics) {
    if (metric.first == kCompleted || metric.first == kStatusText) {
      throw Failure("controller " + squote(name) + ": metric name " + squote(metric.first) +
                    " is reserved");
    }
    if (metric.first.empty()) {
      throw Failure("controller " + squote(name) + ": empty metric name");
    }
    if (image.has_attribute(group, metric.first)) {
      throw Failure("controller " + squote(name) + ": metric " + squote(metric.first) +
                    " is given twice");
    }
    const auto type = result.metric_types.find(metric.first);
    const NumberType number =
        type == result.metric_types.end() ? NumberType::kFloat64 : type->second;
    if (const std::uint64_t* exact = exact_metric(result, metric.first, number)) {
      image.add_number_attribute(group, metric.first, element_type(number), *exact);
      continue;
    }
    add_number_attribute(image, group, metric.first, number, metric.second, name);
  }
  image.add_number_attribute(group, kCompleted, ElementType::kInt32, result.completed ? 1 : 0);
  image.add_string_attribute(group, kStatusText, result.status_text);

  for (const Dataset& ds : result.datasets) write_dataset(ctx, group, name, ds);

  if (!result.status_names.empty()) {  // formation entries have none, and no solver group
    const ObjectId solver = open_or_create_group(image, group, kSolverGroup,
                                                 name + "/" + kSolverGroup);
    image.add_string_array_attribute(solver, kStatusNames, result.status_names);
  }
}

/// Adds the whole file's content to ctx.image.
void build_image(WriteContext& ctx, const RunMetadata& meta,
                 const std::vector<ControllerResult>& controllers) {
  Hdf5Image& image = ctx.image;
  const ObjectId r = Hdf5Image::kRoot;
  image.add_string_attribute(r, "format", kFormat);
  image.add_string_attribute(r, "scenario_name", meta.scenario_name);
  image.add_string_attribute(r, "scenario_yaml", meta.scenario_yaml);
  image.add_string_attribute(r, "resolved_yaml", meta.resolved_yaml);
  image.add_string_attribute(r, "version", meta.version);
  image.add_string_attribute(r, "dependencies", meta.dependencies);
  image.add_string_attribute(r, "created_utc", meta.created_utc);
  image.add_number_attribute(r, "seed", ElementType::kUInt64, meta.seed);
  image.add_number_attribute(r, "dt", ElementType::kFloat64, double_bits(meta.dt_s));
  image.add_string_attribute(r, kCommandLine, meta.command_line);
  std::vector<std::string> include_paths, include_texts;
  for (const auto& [path, text] : meta.included_files) {
    include_paths.push_back(path);
    include_texts.push_back(text);
  }
  image.add_string_array_attribute(r, kIncludedFiles, include_paths);
  image.add_string_array_attribute(r, kIncludedYaml, include_texts);
  for (const auto& [name, value] : meta.root_integers) {
    image.add_number_attribute(r, name, ElementType::kInt64, static_cast<std::uint64_t>(value));
  }
  for (const ControllerResult& c : controllers) write_controller(ctx, c);
}

/// Writes the pieces of an image, in order, to the (existing, empty) file at `path` with POSIX
/// calls (writev, up to kMaxPiecesPerCall pieces a call), reporting errno.
void write_image(const std::string& path, const std::vector<ImagePiece>& pieces) {
  constexpr std::size_t kMaxPiecesPerCall = 256;  // below every system's IOV_MAX (>= 1024)
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw Failure("cannot open " + squote(path) + " (" + std::strerror(errno) + ")");
  std::size_t next = 0;     // the first piece not completely written
  std::size_t offset = 0;   // bytes of it already written
  while (next < pieces.size()) {
    iovec chunks[kMaxPiecesPerCall];
    int count = 0;
    for (std::size_t i = next; i < pieces.size() && count < static_cast<int>(kMaxPiecesPerCall);
         ++i, ++count) {
      const std::size_t skip = i == next ? offset : 0;
      chunks[count].iov_base = const_cast<unsigned char*>(pieces[i].data + skip);
      chunks[count].iov_len = pieces[i].size - skip;
    }
    const ssize_t n = ::writev(fd, chunks, count);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      throw Failure("cannot write " + squote(path) + " (" + std::strerror(err) + ")");
    }
    // Advance past what was written, possibly ending inside a piece.
    auto left = static_cast<std::size_t>(n);
    while (next < pieces.size() && left >= pieces[next].size - offset) {
      left -= pieces[next].size - offset;
      offset = 0;
      ++next;
    }
    offset += left;
  }
  if (::close(fd) != 0) {
    throw Failure("cannot close " + squote(path) + " (" + std::strerror(errno) + ")");
  }
}

}  // namespace

void check_output_writable(const std::string& path) {
  AtomicFile probe(path, "cannot write results to " + squote(path));
}

void write_result_file(const std::string& path, const RunMetadata& metadata,
                       const std::vector<ControllerResult>& controllers) {
  const std::string prefix = "cannot write results to " + squote(path);
  AtomicFile out(path, prefix);  // removes the temporary file unless committed
  try {
    WriteContext ctx;
    build_image(ctx, metadata, controllers);
    write_image(out.temp_path(), ctx.image.encode());
  } catch (const Failure& e) {
    throw IoError(prefix + ": " + e.what());
  } catch (const ImageError& e) {
    throw IoError(prefix + ": " + e.what());
  }
  out.commit();
}

}  // namespace formation
