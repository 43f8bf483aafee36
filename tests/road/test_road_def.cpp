// Road parameter tables (road/road_def.hpp): defaults inside their ranges, and a route is not
// drawn from a road that a road file could not hold.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "road/road_def.hpp"
#include "road/statistical_route.hpp"

using namespace iwdsim;

TEST(RoadDef, EveryDefaultIsInsideItsRange) {
  EXPECT_TRUE(road::validate(road::RoadDef{}).empty());
  road::RoadDef r;
  r.curvature.correlation.model = road::CorrelationModel::exponential_cosine;
  r.mu.marginal = road::Marginal::beta;
  r.grade.sigma_grade = 0.05;
  r.grade.max_abs_grade = 0.2;
  EXPECT_TRUE(road::validate(r).empty());
}

TEST(RoadDef, RouteRefusesARoadInCodeWithTheFileWords) {
  road::RoadDef r;
  r.curvature.min_radius_m = 0.0;
  r.mu.max = 0.2;  // below mu_min = 0.31
  try {
    road::StatisticalRoute route(r, 1, 100.0);
    FAIL() << "a road with min_radius_m = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("curvature.min_radius_m: found 0; allowed a number in [1, 1e+07]"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("friction.mu_max: found 0.2 (not above mu_min = 0.31); allowed a number "
                       "> mu_min"),
              std::string::npos)
        << msg;
  }
}

TEST(RoadDef, KeysThatExistOnlyWithTheirModelAreCheckedOnlyThen) {
  road::RoadDef r;
  r.mu.beta_a = 0.5;  // uniform marginal: beta_a is not a key
  EXPECT_TRUE(road::validate(r).empty());
  r.mu.marginal = road::Marginal::beta;
  ASSERT_EQ(road::validate(r).size(), 1u);
  EXPECT_EQ(road::validate(r)[0], "friction.beta_a: found 0.5; allowed a number in [1, 1000]");
}

TEST(RoadDef, ListingNamesKeyPathsUnitsAndRanges) {
  bool radius = false, harmonics = false;
  for (const auto& row : road::road_param_list()) {
    if (row.key_path == "curvature.min_radius_m") {
      radius = true;
      EXPECT_EQ(row.unit, "m");
      EXPECT_EQ(row.default_value, "required");
      EXPECT_EQ(row.allowed, "a number in [1, 1e+07]");
    }
    if (row.key_path == "harmonics") {
      harmonics = true;
      EXPECT_EQ(row.default_value, "64");
      EXPECT_EQ(row.allowed, "a whole number in [4, 1024]");
    }
  }
  EXPECT_TRUE(radius);
  EXPECT_TRUE(harmonics);
}
