// The number formatters of the formats kit (io/number_format.hpp, docs/architecture.md "The
// formats kit"): one rule for NaN and infinity per format, the digits each file has.
#include "io/number_format.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace iwdsim::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NumberFormat, CsvCellsAreEmptyForWhatIsNotFinite) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(1e300), "1e+300");
  EXPECT_EQ(csv_number(kNaN), "");
  EXPECT_EQ(csv_number(-kInf), "");
  std::string line = "a";
  append_csv_number(line, kNaN, 10);
  append_csv_number(line, kInf);
  EXPECT_EQ(line, "a");
}

TEST(NumberFormat, AppendedCsvCellsKeepTheirSignificantDigits) {
  std::string line;
  append_csv_number(line, 1.0 / 3.0, 10);
  EXPECT_EQ(line, "0.3333333333");
  line.clear();
  append_csv_number(line, 123456.789, 6);
  EXPECT_EQ(line, "123457");
  line.clear();
  append_csv_number(line, 0.1 + 0.2);  // shortest round trip
  EXPECT_EQ(line, "0.30000000000000004");
}

TEST(NumberFormat, JsonWritesNullForWhatIsNotFinite) {
  EXPECT_TRUE(json_number(kNaN).is_null());
  EXPECT_TRUE(ordered_json_number(kInf).is_null());
  EXPECT_EQ(json_number(2.5).get<double>(), 2.5);
  EXPECT_EQ(json_significant(123.4567, 4).get<double>(), 123.5);
  EXPECT_EQ(text_number(kNaN), "nan");
}

}  // namespace
}  // namespace iwdsim::io
