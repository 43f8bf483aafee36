// The road's statistical lengths are bounded by what a route can show (docs/model.md §6.1): a
// correlation length of 1e-200 m passed `check` and `iwdsim route` wrote -nan rows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "road/random_function.hpp"
#include "road/road_def.hpp"
#include "road/statistical_route.hpp"

using namespace iwdsim;

namespace {

std::string problems(const road::RoadDef& r) {
  std::string s;
  for (const auto& p : road::validate(r)) s += p + "\n";
  return s;
}

}  // namespace

TEST(RoadRanges, TheRefusedLengthGaveANaNRoute) {
  // What the bound keeps out: α = 1/L overflows α² in the exponential-cosine inverse CDF.
  road::CorrelationDef c{road::CorrelationModel::exponential_cosine, 1e-200, 300.0, 25.0};
  const road::HarmonicProcess p(c, 64, 1, 0);
  EXPECT_FALSE(std::isfinite(p(10.0)));
  c.correlation_length_m = 1.0;  // the smallest allowed
  EXPECT_TRUE(std::isfinite(road::HarmonicProcess(c, 64, 1, 0)(10.0)));
}

TEST(RoadRanges, LengthsOfTheRandomFunctionsFollowTheRouteResolution) {
  road::RoadDef r;  // defaults: within every range
  EXPECT_EQ(problems(r), "");
  r.curvature.correlation.correlation_length_m = 1e-200;
  r.curvature.correlation.wavelength_m = 1.0;
  r.mu.correlation.cutoff_wavelength_m = 1e300;
  r.curvature.min_radius_m = 1e-3;
  const std::string s = problems(r);
  EXPECT_NE(s.find("curvature.correlation.correlation_length_m: found 1e-200; allowed a number in "
                   "[1, 1e+07]"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("curvature.correlation.wavelength_m: found 1; allowed a number in [2, 1e+07]"),
            std::string::npos)
      << s;
  EXPECT_NE(
      s.find("friction.correlation.cutoff_wavelength_m: found 1e+300; allowed a number in [2, "
             "1e+07]"),
      std::string::npos)
      << s;
  EXPECT_NE(s.find("curvature.min_radius_m: found 0.001; allowed a number in [1, 1e+07]"),
            std::string::npos)
      << s;
  EXPECT_THROW(road::StatisticalRoute(r, 1, 100.0), std::invalid_argument);
}
