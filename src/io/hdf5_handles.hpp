#pragma once
// Small RAII wrappers and helpers around HDF5's C API (1.10), shared by the result writer and
// reader, and their internal failure. Private to src/io: no public header includes it.

#include <hdf5.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace formation::h5 {

/// Internal failure; the writer's and reader's public functions turn it into IoError or
/// InputError with the file's path.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 'name', for messages.
inline std::string squote(const std::string& s) { return "'" + s + "'"; }

/// Serializes every HDF5 call of the result writer and reader (the library may be built without
/// thread safety).
std::mutex& hdf5_mutex();

/// The outermost and innermost messages of the current HDF5 error stack, e.g.
/// "unable to create file: unable to open file: name = ..., errno = 13, ...".
std::string hdf5_error_text();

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

/// Checks a returned id (as check) and owns it.
inline Hid checked(hid_t id, Hid::Closer closer, const std::string& what) {
  return Hid(check(id, what), closer);
}

/// Turns HDF5's automatic error printing off for the current thread while it lives.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors();
  ~QuietHdf5Errors();
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// A variable-length UTF-8 string type.
Hid vlen_utf8_string_type();

/// A scalar dataspace.
Hid scalar_space();

/// Whether `loc` has a link `name`; `where` names it for errors.
bool link_exists(hid_t loc, const std::string& name, const std::string& where);

}  // namespace formation::h5
