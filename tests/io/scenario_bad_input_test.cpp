// The bad-input corpus: tests/bad_input/*.yaml, one mistake per file. Each file starts with
//   # expect: <a substring of the message>
//   # at: [FILE:]LINE:COLUMN     (FILE relative to tests/bad_input/, default the case itself)
// and loading it must throw one InputError whose message starts with "FILE:LINE:COLUMN: " and
// contains the expected text ("{controllers}" in it stands for the controller list's names,
// "smpc, mmpc, ..."). Files under tests/bad_input/includes/ are helpers, not cases.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/controller_kind.hpp"

namespace formation {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(FORMATION_SOURCE_DIR) / "tests" / "bad_input";

struct BadCase {
  std::string file;    // name within the corpus folder
  std::string expect;  // substring of the message
  std::string at;      // "LINE:COLUMN" or "FILE:LINE:COLUMN"
};

/// `text` with "{controllers}" replaced by the controller list's names, "smpc, mmpc, ...".
std::string with_controller_list(std::string text) {
  const std::string placeholder = "{controllers}";
  const std::size_t at = text.find(placeholder);
  if (at != std::string::npos) text.replace(at, placeholder.size(), controller_name_list());
  return text;
}

std::vector<BadCase> LoadCorpus() {
  std::vector<BadCase> cases;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus, ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    BadCase c;
    c.file = entry.path().filename().string();
    std::ifstream in(entry.path(), std::ios::binary);
    std::string line;
    for (int i = 0; i < 2 && std::getline(in, line); ++i) {
      if (line.rfind("# expect: ", 0) == 0) c.expect = with_controller_list(line.substr(10));
      if (line.rfind("# at: ", 0) == 0) c.at = line.substr(6);
    }
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(),
            [](const BadCase& a, const BadCase& b) { return a.file < b.file; });
  return cases;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, FailsWithLocatedMessage) {
  const BadCase& c = GetParam();
  ASSERT_FALSE(c.expect.empty()) << c.file << ": first line must be '# expect: ...'";
  ASSERT_FALSE(c.at.empty()) << c.file << ": second line must be '# at: [FILE:]LINE:COLUMN'";
  const std::string path = (kCorpus / c.file).string();
  // "# at: 3:5" is in the case file itself; "# at: includes/x.yaml:3:5" in a helper file.
  std::string prefix = path + ":" + c.at + ": ";
  if (std::count(c.at.begin(), c.at.end(), ':') == 2) {
    prefix = (kCorpus / c.at.substr(0, c.at.find(':'))).lexically_normal().string() +
             c.at.substr(c.at.find(':')) + ": ";
  }
  try {
    load_scenario(path);
    FAIL() << c.file << " loaded without error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_THAT(message, ::testing::StartsWith(prefix));
    EXPECT_THAT(message, ::testing::HasSubstr(c.expect));
    EXPECT_TRUE(std::regex_search(message, std::regex("^[^\n]+:[0-9]+:[0-9]+: ")))
        << "no FILE:LINE:COLUMN in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line expected: " << message;
  }
}

std::string CaseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = fs::path(info.param.file).stem().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(LoadCorpus()), CaseName);

TEST(BadInputCorpus, HasAtLeast25Cases) { EXPECT_GE(LoadCorpus().size(), 25u); }

}  // namespace
}  // namespace formation
