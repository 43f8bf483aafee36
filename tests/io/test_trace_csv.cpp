// Speed-trace files (docs/model.md §7.1): both column shapes are read, other columns ignored;
// each bad input is refused with file, line, column, what was found and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/diagnostics.hpp"
#include "io/trace_csv.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

// A folder of the running test's own: ctest runs the tests of this file in parallel processes.
fs::path write(const std::string& name, const std::string& text) {
  const auto dir = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "trace-csv" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// The one error line of reading `text`, without the folder.
std::string only_error(const std::string& text) {
  const fs::path f = write("t.csv", text);
  Diagnostics diag;
  const auto trace = read_trace_csv(f, diag);
  EXPECT_EQ(trace, nullptr);
  EXPECT_EQ(diag.items().size(), 1u) << diag.to_string();
  if (diag.items().empty()) return "";
  std::string line = diag.items().front().to_string();
  const std::string dir = f.parent_path().string() + "/";
  if (const auto at = line.find(dir); at != std::string::npos) line.erase(at, dir.size());
  return line;
}

TEST(TraceCsv, ReadsTheFastSimShapeAndIgnoresOtherColumns) {
  const fs::path f = write(
      "fastsim.csv", "cycSecs,cycMps,cycGrade,cycRoadType\n0,0,0,0\n1,2,0.01,0\n3,2,0.02,7\n");
  Diagnostics diag;
  const auto t = read_trace_csv(f, diag);
  ASSERT_NE(t, nullptr) << diag.to_string();
  ASSERT_EQ(t->points().size(), 3u);
  EXPECT_EQ(t->end_s(), 3.0);
  EXPECT_EQ(t->points()[2].grade, 0.02);
  EXPECT_EQ(t->length_m(), 1.0 + 4.0);  // trapezoids: 0→2 m/s over 1 s, then 2 m/s for 2 s
}

TEST(TraceCsv, ReadsTheOwnShapeWithoutGrade) {
  const fs::path f = write("own.csv", "t_s,speed_mps\n0,1\n0.5,1.5\n");
  Diagnostics diag;
  const auto t = read_trace_csv(f, diag);
  ASSERT_NE(t, nullptr) << diag.to_string();
  EXPECT_FALSE(t->has_grade());
  EXPECT_EQ(t->speed_at(0.25), 1.25);
}

TEST(TraceCsv, TheShippedCyclesAreRead) {
  for (const char* c : {"udds", "hwfet", "us06", "hhddt-cruise"}) {
    Diagnostics diag;
    const auto t =
        read_trace_csv(fs::path(IWDSIM_SOURCE_DIR) / "cycles" / (std::string(c) + ".csv"), diag);
    ASSERT_NE(t, nullptr) << c << ": " << diag.to_string();
  }
  Diagnostics diag;
  const auto udds = read_trace_csv(fs::path(IWDSIM_SOURCE_DIR) / "cycles" / "udds.csv", diag);
  // cycles/README.md: 1369 s, 11.99 km
  EXPECT_EQ(udds->end_s(), 1369.0);
  EXPECT_NEAR(udds->length_m(), 11990.0, 5.0);
}

TEST(TraceCsv, DecreasingTimeIsRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps\n0,0\n2,1\n1,1\n"),
            "error: t.csv:4: t_s: found 1 s after 2 s (decreasing); allowed strictly increasing "
            "times");
}

TEST(TraceCsv, RepeatedTimeIsRefused) {
  EXPECT_EQ(only_error("cycSecs,cycMps\n0,0\n1,1\n1,2\n"),
            "error: t.csv:4: cycSecs: found 1 s after 1 s (repeated); allowed strictly increasing "
            "times");
}

TEST(TraceCsv, NegativeSpeedIsRefused) {
  EXPECT_EQ(only_error("cycSecs,cycMps,cycGrade\n0,0,0\n1,-0.5,0\n"),
            "error: t.csv:3: cycMps: found -0.5 m/s; allowed a speed >= 0 m/s");
}

TEST(TraceCsv, MissingValueIsRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps,grade\n0,0,0\n1,,0\n"),
            "error: t.csv:3: speed_mps: found ''; allowed a finite number");
  EXPECT_EQ(only_error("t_s,speed_mps,grade\n0,0,0\n1,1\n"),
            "error: t.csv:3: found 2 values; allowed 3 values, one per header column");
}

TEST(TraceCsv, NonNumericValueIsRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps\n0,0\nten,1\n"),
            "error: t.csv:3: t_s: found 'ten'; allowed a finite number");
}

TEST(TraceCsv, FewerThanTwoRowsAreRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps\n0,0\n"),
            "error: t.csv: found 1 row; allowed a trace of at least 2 rows");
}

TEST(TraceCsv, AFirstTimeOtherThanZeroIsRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps\n5,0\n6,1\n"),
            "error: t.csv:2: t_s: found 5 s (the first time); allowed a trace starting at 0 s");
}

TEST(TraceCsv, AGradeOutsideMinusOneToOneIsRefused) {
  EXPECT_EQ(only_error("t_s,speed_mps,grade\n0,0,0\n1,1,1.5\n"),
            "error: t.csv:3: grade: found 1.5; allowed a grade (tan α) in (-1, 1)");
}

TEST(TraceCsv, AMissingSpeedColumnIsRefused) {
  EXPECT_EQ(only_error("t_s,v\n0,0\n1,1\n"),
            "error: t.csv:1: found no speed column (cycMps or speed_mps); allowed a header "
            "cycSecs,cycMps[,cycGrade] or t_s,speed_mps[,grade] (other columns ignored)");
}

TEST(TraceCsv, ANumberWithASpaceInsideIsRefused) {
  // "1 0" is not 10: blanks around a number are allowed, blanks inside it are not.
  EXPECT_EQ(only_error("t_s,speed_mps\n0,0\n1,1 0\n"),
            "error: t.csv:3: speed_mps: found '1 0'; allowed a finite number");
  const fs::path f = write("blanks.csv", "t_s , speed_mps\n 0 ,\t0\n1, 2 \n");
  Diagnostics diag;
  const auto t = read_trace_csv(f, diag);
  ASSERT_NE(t, nullptr) << diag.to_string();
  EXPECT_EQ(t->speed_at(1.0), 2.0);
}

TEST(TraceCsv, AByteOrderMarkAndQuotedHeaderAreRead) {
  // As spreadsheets export it: a UTF-8 byte-order mark, RFC 4180 quotes, CRLF line ends.
  for (const char* text : {"\xEF\xBB\xBF"
                           "cycSecs,cycMps\r\n0,0\r\n2,4\r\n",
                           "\"cycSecs\",\"cycMps\"\n0,0\n2,4\n",
                           "\xEF\xBB\xBF\"cycSecs\",\"cycMps\",\"a, "
                           "\"\"quoted\"\"\nnote\"\r\n0,\"0\",x\r\n2,4,y\r\n"}) {
    const fs::path f = write("bom.csv", text);
    Diagnostics diag;
    const auto t = read_trace_csv(f, diag);
    if (std::string(text).find("note") != std::string::npos) {
      // Another column holds text: refused, on the row's line (the quoted header spans two).
      ASSERT_EQ(t, nullptr);
      EXPECT_NE(diag.to_string().find("bom.csv:3: a, \"quoted\"\nnote: found 'x'"),
                std::string::npos)
          << diag.to_string();
      continue;
    }
    ASSERT_NE(t, nullptr) << text << diag.to_string();
    EXPECT_EQ(t->speed_at(1.0), 2.0);
  }
  EXPECT_EQ(only_error("\"cycSecs,cycMps\n0,0\n"),
            "error: t.csv:1: found a quoted field that does not end; allowed a CSV file (RFC 4180: "
            "a quoted field ends with a quote)");
}

}  // namespace
}  // namespace iwdsim::io
