// Road description files (docs/model.md §6.2, docs/routes.md §5): presets load cleanly; bad files
// give the error lines of docs/interface.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/road_file.hpp"

namespace iwdsim::io {
namespace {

road::RoadDef read_text(const std::string& text, Diagnostics& diag) {
  const YamlFile y = load_yaml_string(text, "bad.yaml", diag);
  MapReader m(y.root, y.name, "", diag);
  return read_road(m);
}

const char* kGood = R"(name: test
surface: soil
curvature:
  sigma_k_per_m: 0.02
  min_radius_m: 30
  correlation: { model: exponential_cosine, correlation_length_m: 80, wavelength_m: 300, cutoff_wavelength_m: 25 }
friction:
  mu_min: 0.31
  mu_max: 0.85
  correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }
resistance:
  f_min: 0.015
  f_max: 0.14
  correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

TEST(RoadFile, EveryPresetLoadsWithoutProblems) {
  const auto names = road_presets();
  for (const char* want : {"soil-compacted", "highway-dry", "highway-wet", "secondary-paved",
                           "gravel", "offroad-track"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (const auto& n : names) {
    Diagnostics diag;
    const road::RoadDef r = load_road(n, ".", diag);
    EXPECT_TRUE(diag.empty()) << n << ":\n" << diag.to_string();
    EXPECT_EQ(r.name, n);
  }
}

TEST(RoadFile, SoilPresetHoldsThePaperAndSpecNumbers) {
  Diagnostics diag;
  const road::RoadDef r = load_road("soil-compacted", ".", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(r.mu.min, 0.31);
  EXPECT_EQ(r.mu.max, 0.85);
  EXPECT_EQ(r.f.min, 0.015);
  EXPECT_EQ(r.f.max, 0.14);
  EXPECT_EQ(r.curvature.sigma_k_per_m,
            0.0115);  // calibrated against 34.7 km/h (docs/validation.md)
  EXPECT_EQ(r.curvature.min_radius_m, 30.0);
  EXPECT_EQ(r.curvature.correlation.model, road::CorrelationModel::exponential_cosine);
  EXPECT_EQ(r.curvature.correlation.correlation_length_m, 80.0);
  EXPECT_EQ(r.curvature.correlation.wavelength_m, 300.0);
  EXPECT_EQ(r.curvature.correlation.cutoff_wavelength_m, 25.0);
  EXPECT_EQ(r.grade.sigma_grade, 0.0);
}

TEST(RoadFile, GoodInlineTextReadsAndAFileByPathToo) {
  Diagnostics diag;
  const road::RoadDef r = read_text(kGood, diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(r.harmonics, 64);
  Diagnostics d2;
  load_road(std::string(IWDSIM_SOURCE_DIR) + "/roads/gravel.yaml", ".", d2);
  EXPECT_TRUE(d2.empty()) << d2.to_string();
}

// The lane width is a road key (docs/routes.md §5): 3.5 m unless the file gives it.
TEST(RoadFile, LaneWidthIsReadAndDefaultsToThreeAndAHalfMetres) {
  Diagnostics diag;
  EXPECT_EQ(read_text(kGood, diag).lane_width_m, 3.5);
  EXPECT_EQ(road::kDefaultLaneWidthM, 3.5);
  const road::RoadDef r =
      read_text(replace(kGood, "surface: soil", "surface: soil\nlane_width_m: 4.25"), diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(r.lane_width_m, 4.25);
  Diagnostics d2;
  for (const auto& n : road_presets())
    EXPECT_EQ(load_road(n, ".", d2).lane_width_m, 3.5) << n;  // no preset sets it
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* expected_line;  // substring of the one error line
};

class BadRoadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRoadFile, GivesTheSpecErrorLine) {
  Diagnostics diag;
  read_text(replace(kGood, GetParam().from, GetParam().to), diag);
  // One line per problem; a renamed key is two problems (missing + unknown).
  ASSERT_EQ(diag.items().size(), std::string(GetParam().name) == "missing_friction" ? 2u : 1u)
      << diag.to_string();
  std::printf("%s", diag.to_string().c_str());
  EXPECT_NE(diag.to_string().find(GetParam().expected_line), std::string::npos) << diag.to_string();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRoadFile,
    ::testing::Values(
        BadCase{
            "negative_sigma", "sigma_k_per_m: 0.02", "sigma_k_per_m: -0.01",
            "error: bad.yaml:4: curvature.sigma_k_per_m: found -0.01; allowed a number in [0, 1]"},
        BadCase{"min_above_max", "mu_max: 0.85", "mu_max: 0.2",
                "error: bad.yaml:9: friction.mu_max: found 0.2 (not above mu_min = 0.31); "
                "allowed a number > mu_min"},
        BadCase{"unknown_model", "model: exponential_cosine", "model: gaussian",
                "curvature.correlation.model: found 'gaussian'; allowed one of exponential, "
                "exponential_cosine"},
        BadCase{"missing_wavelength", "wavelength_m: 300, ", "",
                "curvature.correlation.wavelength_m: found no value (missing key)"},
        BadCase{
            "zero_radius", "min_radius_m: 30", "min_radius_m: 0",
            "error: bad.yaml:5: curvature.min_radius_m: found 0; allowed a number in [1, 1e+07]"},
        BadCase{"unknown_key", "surface: soil", "surfase: soil",
                "error: bad.yaml:2: surfase: found unknown key 'surfase'"},
        BadCase{"correlation_out_of_range", "surface: soil", "mu_f_correlation: 1.5",
                "mu_f_correlation: found 1.5; allowed a number in (-1, 1)"},
        BadCase{"lane_too_narrow", "surface: soil", "lane_width_m: 1.5",
                "error: bad.yaml:2: lane_width_m: found 1.5; allowed a number in [2, 10]"},
        BadCase{"lane_too_wide", "surface: soil", "lane_width_m: 350",  // centimetres
                "error: bad.yaml:2: lane_width_m: found 350; allowed a number in [2, 10]"},
        BadCase{"missing_friction",
                "friction:", "frictionless:", "friction: found no value (missing key)"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(RoadFile, UnknownPresetListsTheKnownOnes) {
  Diagnostics diag;
  load_road("soil-compacte", ".", diag);
  ASSERT_EQ(diag.items().size(), 1u);
  const std::string s = diag.to_string();
  EXPECT_NE(s.find("unknown preset 'soil-compacte'"), std::string::npos) << s;
  EXPECT_NE(s.find("soil-compacted"), std::string::npos) << s;
  EXPECT_NE(s.find("offroad-track"), std::string::npos) << s;
}

}  // namespace
}  // namespace iwdsim::io
