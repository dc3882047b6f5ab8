#include "formation/io/hdf5_handles.hpp"

#include <vector>

namespace formation::h5 {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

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

QuietHdf5Errors::QuietHdf5Errors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietHdf5Errors::~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

Hid vlen_utf8_string_type() {
  Hid type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "cannot create a string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "cannot create a string type");
  return type;
}

Hid scalar_space() {
  return checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a dataspace");
}

bool link_exists(hid_t loc, const std::string& name, const std::string& where) {
  return check(H5Lexists(loc, name.c_str(), H5P_DEFAULT),
               "cannot look up " + squote(where)) > 0;
}

}  // namespace formation::h5
