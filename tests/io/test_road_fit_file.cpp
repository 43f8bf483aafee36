// Fitted road files (docs/routes.md "Fitting road statistics", §5): the empirical-marginal keys
// read back to the very RoadDef that was written; bad quantile tables give error lines; measured
// roads load by extension.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/measured_road.hpp"
#include "io/road_file.hpp"
#include "io/road_file_write.hpp"

namespace iwdsim::io {
namespace {

road::RoadDef read_text(const std::string& text, Diagnostics& diag) {
  const YamlFile y = load_yaml_string(text, "fit.yaml", diag);
  MapReader m(y.root, y.name, "", diag);
  return read_road(m);
}

road::RoadFit a_fit() {
  road::RoadFit f;
  f.length_m = 5000.0;
  f.road.name = "fitted-test";
  f.road.curvature.marginal = road::LineMarginal::empirical;
  f.road.curvature.quantiles_per_m = {-0.02, -0.0031, 0.0, 0.0, 0.0, 1.0 / 3.0 * 0.01, 0.025};
  f.road.curvature.min_radius_m = 40.0;
  f.road.curvature.correlation = {road::CorrelationModel::exponential_cosine, 61.234567890123,
                                  345.6789, 25.0};
  f.road.grade.marginal = road::LineMarginal::empirical;
  f.road.grade.quantiles = {-0.05, 0.0, 0.0, 0.1 / 3.0};
  f.road.grade.correlation = {road::CorrelationModel::exponential, 151.1,
                              std::numeric_limits<double>::infinity(), 30.0};
  f.road.mu.marginal = road::Marginal::beta;
  f.road.mu.beta_a = 2.5;
  for (auto* l : {&f.curvature, &f.grade}) {
    l->lags_m = {10.0, 20.0};
    l->autocorrelation = {0.5, 0.2};
  }
  return f;
}

TEST(FittedRoadFile, ReadsBackToTheSameRoad) {
  const road::RoadFit fit = a_fit();
  const std::string text =
      fitted_road_text(fit, {}, {{"a \"quoted\".csv", "abc123", 5000.0}}, "preset gravel");
  Diagnostics diag;
  const road::RoadDef r = read_text(text, diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string() << text;
  EXPECT_EQ(r.name, "fitted-test");
  EXPECT_EQ(r.curvature.marginal, road::LineMarginal::empirical);
  EXPECT_EQ(r.curvature.quantiles_per_m, fit.road.curvature.quantiles_per_m);  // bit for bit
  EXPECT_EQ(r.curvature.min_radius_m, 40.0);
  EXPECT_EQ(r.curvature.correlation.correlation_length_m, 61.234567890123);
  EXPECT_EQ(r.curvature.correlation.wavelength_m, 345.6789);
  EXPECT_EQ(r.grade.quantiles, fit.road.grade.quantiles);
  EXPECT_EQ(r.grade.correlation.model, road::CorrelationModel::exponential);
  EXPECT_EQ(r.mu.marginal, road::Marginal::beta);
  EXPECT_EQ(r.mu.beta_a, 2.5);
  EXPECT_TRUE(road::validate(r).empty());
  EXPECT_NE(text.find("source: \"iwdsim road fit of a \\\"quoted\\\".csv (5000 m, sha256 abc123)"),
            std::string::npos)
      << text;
}

const char* kEmpirical = R"(name: e
curvature:
  marginal: empirical
  min_radius_m: 40
  quantiles_per_m: [-0.02, -0.01, 0, 0, 0.01, 0.02]
  correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }
friction: { mu_min: 0.3, mu_max: 0.8, correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 } }
resistance: { f_min: 0.01, f_max: 0.02, correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 } }
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

TEST(FittedRoadFile, BadQuantileTablesAreRefusedWithTheirKeyAndLine) {
  Diagnostics ok;
  read_text(kEmpirical, ok);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  struct Bad {
    std::string from, to, expect;
  };
  const Bad cases[] = {
      {"0, 0.01, 0.02]", "0, 0.01, 0.005]",
       "fit.yaml:5: curvature.quantiles_per_m[5]: found 0.005 (below quantiles_per_m[4] = "
       "0.01); allowed a non-decreasing list"},
      {"[-0.02, -0.01, 0, 0, 0.01, 0.02]", "[0.01]", "curvature.quantiles_per_m: found a list"},
      {"0.02]", "0.05]",
       "curvature.quantiles_per_m: found a quantile of 0.05; allowed quantiles "
       "within ±0.025"},
      {"  marginal: empirical\n", "  marginal: spiky\n",
       "curvature.marginal: found 'spiky'; allowed one of gaussian, empirical"},
      {"  marginal: empirical\n", "  marginal: empirical\n  sigma_k_per_m: 0.01\n",
       "curvature.sigma_k_per_m: found unknown key"},
  };
  for (const auto& c : cases) {
    Diagnostics d;
    read_text(replace(kEmpirical, c.from, c.to), d);
    EXPECT_NE(d.to_string().find(c.expect), std::string::npos) << d.to_string();
  }
}

TEST(MeasuredRoad, DispatchesOnTheExtension) {
  const auto dir = std::filesystem::temp_directory_path() / "iwdsim-test-measured-road";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "r.CSV")
      << "s_m,curvature_per_m,grade,mu,f\n0,0,0,0.5,0.02\n10,0.01,0,0.5,0.02\n";
  std::ofstream(dir / "r.kml") << "<kml/>";
  Diagnostics d;
  const auto r = load_measured_roads(dir / "r.CSV", d);
  ASSERT_EQ(r.size(), 1u) << d.to_string();
  EXPECT_EQ(r[0]->length_m(), 10.0);
  EXPECT_TRUE(load_measured_roads(dir / "r.kml", d).empty());
  EXPECT_NE(d.to_string().find("found a file of extension '.kml'; allowed a measured road"),
            std::string::npos)
      << d.to_string();
  std::filesystem::remove_all(dir);
}

TEST(MeasuredRoad, ReadsGpsTracksAndOpenDriveRoads) {
  // The shipped files (roads/gps, roads/opendrive): the track is one road of its smoothed
  // length; curve_r100.xodr is one road of 500 + 50π + 100 m on its reference line.
  Diagnostics d;
  const std::filesystem::path src(IWDSIM_SOURCE_DIR);
  const auto gpx = load_measured_roads(src / "roads/gps/strava-morning-ride.gpx", d);
  ASSERT_EQ(gpx.size(), 1u) << d.to_string();
  EXPECT_GT(gpx[0]->length_m(), 7000.0);
  const auto xodr = load_measured_roads(src / "roads/opendrive/curve_r100.xodr", d);
  ASSERT_EQ(xodr.size(), 1u) << d.to_string();
  EXPECT_NEAR(xodr[0]->length_m(), 600.0 + 50.0 * 3.141592653589793, 1e-6);
}

}  // namespace
}  // namespace iwdsim::io
