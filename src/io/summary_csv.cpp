#include "formation/io/summary_csv.hpp"

// --summary-csv (docs/result-format.md). Columns:
//   scenario, controller, <each --set key in the order given>, completed,
//   <each metric of the first controller, in its order>
// Fields are quoted as RFC 4180 says (commas, quotes, line breaks); numbers are printed as the
// shortest text that reads back to the same double, NaN as "nan". Records end with "\n".
// Concurrent appenders (parallel shell sweeps) are serialized with an advisory flock, so two
// runs starting on a new file do not both write the header, and rows never interleave. Rows
// are appended whole or not at all: a failed write is undone by truncating the file back.

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace formation {
namespace {

std::string squote(const std::string& s) { return "'" + s + "'"; }

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

void append_record(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field(fields[i]);
  }
  out += '\n';
}

/// Shortest text that parses back (strtod, from_chars, Python float) to the same double.
std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release_close() {
    const int r = ::close(fd_);
    fd_ = -1;
    return r;
  }

 private:
  int fd_;
};

/// Reads the first CSV record of the file (a quoted field may span lines). Returns its fields.
std::vector<std::string> read_first_record(int fd, const std::string& error_prefix) {
  std::vector<std::string> fields;
  std::string field;
  bool in_quotes = false;
  bool after_quote = false;  // a closing quote was seen; "" means a literal quote
  char buf[4096];
  off_t offset = 0;
  while (true) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(error_prefix + ": cannot read the header (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    offset += n;
    for (ssize_t i = 0; i < n; ++i) {
      const char c = buf[i];
      if (in_quotes) {
        if (c == '"') {
          in_quotes = false;
          after_quote = true;
        } else {
          field += c;
        }
        continue;
      }
      if (c == '"') {
        if (after_quote) field += '"';  // doubled quote inside a quoted field
        in_quotes = true;
        after_quote = false;
        continue;
      }
      after_quote = false;
      if (c == ',') {
        fields.push_back(std::move(field));
        field.clear();
      } else if (c == '\n') {
        if (!field.empty() && field.back() == '\r') field.pop_back();
        fields.push_back(std::move(field));
        return fields;
      } else {
        field += c;
      }
    }
  }
  if (!field.empty() && field.back() == '\r') field.pop_back();
  fields.push_back(std::move(field));
  return fields;
}

/// Appends `text` to the end of the file (opened O_APPEND, `length` bytes long before) whole or
/// not at all: on a failed or short write (a full disk) or a failed flush the file is truncated
/// back to `length`, so no reader ever sees half a record.
void append_whole(int fd, off_t length, const std::string& text, const std::string& error_prefix) {
  std::size_t done = 0;
  int err = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) err = errno;
  if (err == 0) return;
  const bool restored = ::ftruncate(fd, length) == 0;
  throw IoError(error_prefix + ": write failed (" + std::strerror(err) + ")" +
                (restored ? "; the file is as it was" : "; could not truncate it back to " +
                                                            std::to_string(length) + " bytes"));
}

std::string describe_header_difference(const std::vector<std::string>& in_file,
                                       const std::vector<std::string>& expected) {
  const std::size_t common = std::min(in_file.size(), expected.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (in_file[i] != expected[i]) {
      return "column " + std::to_string(i + 1) + " is " + squote(in_file[i]) +
             " in the file but " + squote(expected[i]) + " in this run";
    }
  }
  if (in_file.size() > expected.size()) {
    return "the file has " + std::to_string(in_file.size()) + " columns, this run " +
           std::to_string(expected.size()) + "; column " + std::to_string(common + 1) + " " +
           squote(in_file[common]) + " is missing in this run";
  }
  return "the file has " + std::to_string(in_file.size()) + " columns, this run " +
         std::to_string(expected.size()) + "; column " + std::to_string(common + 1) + " " +
         squote(expected[common]) + " is new in this run";
}

}  // namespace

void check_summary_csv(const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& set_overrides,
                       const std::vector<std::string>& metric_names) {
  const std::string error_prefix = "cannot append to summary CSV " + squote(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // a new file gets this run's header
  if (!S_ISREG(st.st_mode)) throw IoError(error_prefix + ": it is not a regular file");
  if (st.st_size == 0) return;
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    throw IoError(error_prefix + ": cannot open it (" + std::strerror(errno) + ")");
  }
  std::vector<std::string> header = {"scenario", "controller"};
  for (const auto& kv : set_overrides) header.push_back(kv.first);
  header.push_back("completed");
  header.insert(header.end(), metric_names.begin(), metric_names.end());
  const std::vector<std::string> existing = read_first_record(fd.get(), error_prefix);
  if (existing != header) {
    throw InputError("summary CSV " + squote(path) + " has a different header than this run: " +
                     describe_header_difference(existing, header) +
                     " (use another file for a different set of --set keys or metrics)");
  }
}

void append_summary_csv(const std::string& path, const std::string& scenario_name,
                        const std::vector<std::pair<std::string, std::string>>& set_overrides,
                        const std::vector<ControllerResult>& controllers) {
  if (controllers.empty()) return;
  const std::string error_prefix = "cannot append to summary CSV " + squote(path);

  std::vector<std::string> header = {"scenario", "controller"};
  for (const auto& kv : set_overrides) header.push_back(kv.first);
  header.push_back("completed");
  const std::vector<Attribute>& metric_names = controllers.front().metrics;
  for (const Attribute& m : metric_names) header.push_back(m.first);

  std::string rows;
  for (const ControllerResult& c : controllers) {
    std::vector<std::string> fields = {scenario_name, c.controller};
    for (const auto& kv : set_overrides) fields.push_back(kv.second);
    fields.push_back(c.completed ? "1" : "0");
    for (const Attribute& column : metric_names) {
      // Looked up by name: a controller lacking a metric leaves its field empty.
      std::string value;
      for (const Attribute& m : c.metrics) {
        if (m.first == column.first) {
          value = format_number(m.second);
          break;
        }
      }
      fields.push_back(std::move(value));
    }
    append_record(rows, fields);
  }

  Fd fd(::open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0666));
  if (fd.get() < 0) {
    throw IoError(error_prefix + ": cannot open it for appending (" + std::strerror(errno) + ")");
  }
  // Best effort: filesystems without flock support still get the single-write append.
  while (::flock(fd.get(), LOCK_EX) != 0 && errno == EINTR) {
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw IoError(error_prefix + ": cannot stat it (" + std::strerror(errno) + ")");
  }

  std::string text;
  if (st.st_size == 0) {
    append_record(text, header);
  } else {
    const std::vector<std::string> existing = read_first_record(fd.get(), error_prefix);
    if (existing != header) {
      throw InputError("summary CSV " + squote(path) + " has a different header than this run: " +
                       describe_header_difference(existing, header) +
                       " (use another file for a different set of --set keys or metrics)");
    }
    char last = '\n';
    if (::pread(fd.get(), &last, 1, st.st_size - 1) == 1 && last != '\n') {
      text += '\n';  // the previous writer's last record was cut short; keep ours separate
    }
  }
  text += rows;
  append_whole(fd.get(), st.st_size, text, error_prefix);
  if (fd.release_close() != 0) {
    throw IoError(error_prefix + ": close failed (" + std::strerror(errno) + ")");
  }
}

}  // namespace formation
