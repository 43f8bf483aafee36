// Automatic driver parameter table (driver/auto_driver.hpp): the presets are inside its ranges,
// and the driver is not built from parameters a scenario could not hold.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/route.hpp"
#include "driver/auto_driver.hpp"

using namespace iwdsim;

TEST(AutoDriverParams, EveryPresetIsInsideTheRanges) {
  for (const char* q : {"novice", "average", "expert"})
    EXPECT_TRUE(driver::validate(driver::auto_driver_preset(q)).empty()) << q;
  EXPECT_TRUE(driver::validate(driver::AutoDriverParams{}).empty());
}

// Every parameter has a physical range (auto_driver_params.cpp): both ends bounded, no open
// end at 0; a yaw lag of 1e300 s would have made the per-frame prediction loop overflow.
TEST(AutoDriverParams, EveryParameterHasABoundedRange) {
  for (const auto& p : driver::auto_driver_params()) {
    EXPECT_GT(p.range.min, -1e299) << p.key;
    EXPECT_LT(p.range.max, 1e299) << p.key;
    EXPECT_FALSE(p.range.min == 0.0 && p.range.min_open) << p.key;
  }
  driver::AutoDriverParams p = driver::auto_driver_preset("average");
  p.yaw_lag_s = 1e300;
  p.preview_min_m = 1e-300;
  const auto problems = driver::validate(p);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "driver.preview_min_m: found 1e-300; allowed a number in [0.5, 100]");
  EXPECT_EQ(problems[1], "driver.yaw_lag_s: found 1e+300; allowed a number in [0.01, 10]");
}

TEST(AutoDriverParams, DriverInCodeWithZeroKMuIsRefusedNamingKeyAndRange) {
  const core::ConstantRoute route(core::RoadPoint{}, 1000.0);
  driver::AutoDriverParams p = driver::auto_driver_preset("average");
  p.k_mu = 0.0;
  try {
    driver::AutoDriver d(p, route, nullptr);  // the parameters are checked first
    FAIL() << "k_mu = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("driver.k_mu: found 0; allowed a number in [0.05, 1]"),
              std::string::npos)
        << e.what();
  }
}

TEST(AutoDriverParams, ListingShowsThePresetsWhereTheyDiffer) {
  bool k_mu = false, v_max = false;
  for (const auto& row : driver::auto_driver_param_list()) {
    if (row.key_path == "driver.k_mu") {
      k_mu = true;
      EXPECT_EQ(row.default_value, "0.4 / 0.55 / 0.7");
      EXPECT_EQ(row.allowed, "a number in [0.05, 1]");
    }
    if (row.key_path == "driver.v_max_kmh") {
      v_max = true;
      EXPECT_EQ(row.unit, "km/h");
      EXPECT_EQ(row.default_value, "90");
    }
  }
  EXPECT_TRUE(k_mu);
  EXPECT_TRUE(v_max);
}
