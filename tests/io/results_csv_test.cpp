// --summary-csv: header once, rows appended, RFC 4180 quoting, header
// mismatch detection, and numbers that read back to the same doubles.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "formation/io/summary_csv.hpp"

namespace formation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using Overrides = std::vector<std::pair<std::string, std::string>>;

class SummaryCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("formation-summary-csv-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = (dir_ / "sweep.csv").string();
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  std::string file_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// An independent RFC 4180 reader: records of fields, quoted fields may hold , " and newlines.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '"') {
      ++i;
      while (i < text.size()) {
        if (text[i] == '"' && i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          i += 2;
        } else if (text[i] == '"') {
          ++i;
          break;
        } else {
          field += text[i++];
        }
      }
    } else if (text[i] == ',') {
      record.push_back(field);
      field.clear();
      ++i;
    } else if (text[i] == '\n') {
      record.push_back(field);
      records.push_back(record);
      record.clear();
      field.clear();
      ++i;
    } else {
      field += text[i++];
    }
  }
  EXPECT_TRUE(record.empty() && field.empty()) << "last record not terminated";
  return records;
}

ControllerResult controller(const std::string& name, bool completed,
                            std::vector<Attribute> metrics) {
  ControllerResult c;
  c.controller = name;
  c.completed = completed;
  c.metrics = std::move(metrics);
  return c;
}

std::vector<ControllerResult> two_controllers() {
  return {controller("smpc", true, {{"iae", 12.5}, {"settle_time", 3.25}}),
          controller("mmpc", false, {{"iae", 0.1}, {"settle_time",
                                                    std::numeric_limits<double>::quiet_NaN()}})};
}

TEST_F(SummaryCsvTest, NewFileGetsHeaderAndOneRowPerController) {
  append_summary_csv(file_, "straight_line", {{"mpc.horizon", "10"}}, two_controllers());
  EXPECT_EQ(read_text(file_),
            "scenario,controller,mpc.horizon,completed,iae,settle_time\n"
            "straight_line,smpc,10,1,12.5,3.25\n"
            "straight_line,mmpc,10,0,0.1,nan\n");
}

TEST_F(SummaryCsvTest, SecondAppendAddsRowsOnly) {
  append_summary_csv(file_, "s", {{"mpc.horizon", "10"}}, two_controllers());
  append_summary_csv(file_, "s", {{"mpc.horizon", "20"}}, two_controllers());
  const auto records = parse_csv(read_text(file_));
  ASSERT_EQ(records.size(), 5u);
  EXPECT_EQ(records[0][0], "scenario");
  for (std::size_t r = 1; r < records.size(); ++r) EXPECT_NE(records[r][0], "scenario");
  EXPECT_EQ(records[3][2], "20");
  EXPECT_EQ(records[4][1], "mmpc");
}

TEST_F(SummaryCsvTest, EmptyExistingFileGetsTheHeader) {
  std::ofstream(file_).close();
  append_summary_csv(file_, "s", {}, {controller("smpc", true, {{"iae", 1.0}})});
  EXPECT_EQ(read_text(file_), "scenario,controller,completed,iae\ns,smpc,1,1\n");
}

TEST_F(SummaryCsvTest, QuotesFieldsWithCommasQuotesAndNewlines) {
  const Overrides sets = {{"limits.speed", "[30,50]"},
                          {"name", "say \"hi\""},
                          {"note", "two\nlines"},
                          {"plain", "x"}};
  append_summary_csv(file_, "a,b", sets, {controller("smpc", true, {{"iae", 1.0}})});
  const std::string text = read_text(file_);
  EXPECT_THAT(text, HasSubstr("\"[30,50]\""));
  EXPECT_THAT(text, HasSubstr("\"say \"\"hi\"\"\""));
  EXPECT_THAT(text, HasSubstr("\"two\nlines\""));
  EXPECT_THAT(text, HasSubstr(",x,"));
  const auto records = parse_csv(text);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0], (std::vector<std::string>{"scenario", "controller", "limits.speed",
                                                  "name", "note", "plain", "completed", "iae"}));
  EXPECT_EQ(records[1], (std::vector<std::string>{"a,b", "smpc", "[30,50]", "say \"hi\"",
                                                  "two\nlines", "x", "1", "1"}));
  // The quoted header reads back as equal: a second append is accepted.
  EXPECT_NO_THROW(
      append_summary_csv(file_, "a,b", sets, {controller("smpc", true, {{"iae", 2.0}})}));
  EXPECT_EQ(parse_csv(read_text(file_)).size(), 3u);
}

TEST_F(SummaryCsvTest, DifferentHeaderIsAnInputErrorNamingTheFirstDifference) {
  append_summary_csv(file_, "s", {{"mpc.horizon", "10"}}, two_controllers());
  const std::string before = read_text(file_);
  EXPECT_THAT(
      [&] { append_summary_csv(file_, "s", {{"limits.speed", "30"}}, two_controllers()); },
      ThrowsMessage<InputError>(HasSubstr(
          "summary CSV '" + file_ + "' has a different header than this run: column 3 is "
          "'mpc.horizon' in the file but 'limits.speed' in this run")));
  EXPECT_THAT(
      [&] {
        append_summary_csv(file_, "s", {{"mpc.horizon", "10"}, {"limits.speed", "30"}},
                           two_controllers());
      },
      ThrowsMessage<InputError>(HasSubstr("column 4 is 'completed' in the file but "
                                          "'limits.speed' in this run")));
  EXPECT_THAT(
      [&] {
        append_summary_csv(file_, "s", {{"mpc.horizon", "10"}},
                           {controller("smpc", true, {{"iae", 1.0}})});
      },
      ThrowsMessage<InputError>(HasSubstr("the file has 6 columns, this run 5; column 6 "
                                          "'settle_time' is missing in this run")));
  EXPECT_EQ(read_text(file_), before);
}

TEST_F(SummaryCsvTest, NumbersReadBackToTheSameDoubles) {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -2.5e10,
                                      1e-300,
                                      5e-324,
                                      2.2250738585072014e-308,
                                      1.7976931348623157e308,
                                      -0.0,
                                      123456789.123456789,
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::quiet_NaN()};
  std::vector<Attribute> metrics;
  for (std::size_t i = 0; i < values.size(); ++i) {
    metrics.emplace_back("m" + std::to_string(i), values[i]);
  }
  append_summary_csv(file_, "s", {}, {controller("smpc", true, metrics)});
  const auto records = parse_csv(read_text(file_));
  ASSERT_EQ(records.size(), 2u);
  ASSERT_EQ(records[1].size(), 3 + values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string& text = records[1][3 + i];
    char* end = nullptr;
    const double parsed = std::strtod(text.c_str(), &end);
    EXPECT_EQ(*end, '\0') << text;
    if (std::isnan(values[i])) {
      EXPECT_EQ(text, "nan");
      EXPECT_TRUE(std::isnan(parsed));
    } else {
      std::uint64_t a = 0;
      std::uint64_t b = 0;
      std::memcpy(&a, &values[i], sizeof a);
      std::memcpy(&b, &parsed, sizeof b);
      EXPECT_EQ(a, b) << "'" << text << "' reads back as " << parsed;
    }
  }
  EXPECT_EQ(records[1][3], "0.1");  // shortest form, not 0.10000000000000001
}

TEST_F(SummaryCsvTest, MissingMetricLeavesTheFieldEmpty) {
  append_summary_csv(file_, "s", {},
                     {controller("smpc", true, {{"iae", 1.0}, {"ise", 2.0}}),
                      controller("mmpc", true, {{"ise", 4.0}})});
  EXPECT_EQ(read_text(file_),
            "scenario,controller,completed,iae,ise\ns,smpc,1,1,2\ns,mmpc,1,,4\n");
}

TEST_F(SummaryCsvTest, UnopenableFileIsAnIoError) {
  const std::string missing = (dir_ / "nope" / "sweep.csv").string();
  EXPECT_THAT([&] { append_summary_csv(missing, "s", {}, two_controllers()); },
              ThrowsMessage<IoError>(HasSubstr("cannot append to summary CSV '" + missing +
                                               "': cannot open it for appending (No such file "
                                               "or directory)")));
  EXPECT_THAT([&] { append_summary_csv(dir_.string(), "s", {}, two_controllers()); },
              ThrowsMessage<IoError>(HasSubstr("cannot open it for appending")));
}

}  // namespace
}  // namespace formation
