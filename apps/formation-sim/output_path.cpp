#include "output_path.hpp"

#include <sys/stat.h>

#include "formation/io/errors.hpp"
#include "terminal_text.hpp"

namespace formation {
namespace {

std::string squote(const std::string& s) { return "'" + terminal_safe(s) + "'"; }

}  // namespace

std::string default_output_path(const std::string& scenario_name) {
  const auto refuse = [&](const std::string& why) {
    throw InputError("scenario name " + squote(scenario_name) +
                     " cannot name the default result file results/<name>.h5: " + why +
                     " (give another name or -o FILE)");
  };
  if (scenario_name.empty()) refuse("it is empty");
  if (scenario_name == "." || scenario_name == "..") refuse("it names a folder");
  if (scenario_name.size() > 200) refuse("it is longer than 200 bytes");
  for (const char ch : scenario_name) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '/' || ch == '\\') refuse("it holds a path separator");
    if (c == 0) refuse("it holds a NUL character");
    if (c < 0x20 || c == 0x7f) refuse("it holds a control character");
  }
  return "results/" + scenario_name + ".h5";
}

void check_not_symlink(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    throw InputError("default result file " + squote(path) +
                     " is a symlink, which could lead out of results/; give -o FILE to write "
                     "through it");
  }
}

void check_output_target(const std::string& output, const std::vector<std::string>& inputs,
                         bool force) {
  struct stat out {};
  if (::stat(output.c_str(), &out) != 0) return;  // a new file
  for (const std::string& input : inputs) {
    struct stat in {};
    if (input.empty() || ::stat(input.c_str(), &in) != 0) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      throw InputError("-o " + squote(output) + ": it is the input file " + squote(input) +
                       "; refusing to overwrite an input (choose another output)");
    }
  }
  if (S_ISREG(out.st_mode) && (out.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 && !force) {
    throw IoError("cannot write results to " + squote(output) +
                  ": the existing file is read-only; refusing to replace it (--force replaces it)");
  }
}

std::string partial_output_path(const std::string& output) {
  const std::string suffix = ".h5";
  if (output.size() > suffix.size() &&
      output.compare(output.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return output.substr(0, output.size() - suffix.size()) + ".partial.h5";
  }
  return output + ".partial.h5";
}

}  // namespace formation
