// The road ribbon's geometry, without a window or OpenGL: the drive's scene is as wide as the
// road file's lane_width_m says (two lanes, one each side of the centre line), read through
// the scenario as `iwdsim drive` reads it.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "../cli/cli_fixture.hpp"
#include "io/scenario.hpp"
#include "window/scene.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

// A scenario on a straight, flat generated road (σ_k = 0, no grade: the centre line is the x
// axis at z = 0), with `lane` as the road's extra key ("" for none).
sim::Scenario straight_road_scenario(const std::string& name, const std::string& lane) {
  const fs::path d = test::scratch(name);
  test::write_text(d / "straight.yaml", fmt::format(R"(name: straight
surface: asphalt
{}
curvature:
  sigma_k_per_m: 0
  min_radius_m: 30
  correlation: {{ model: exponential_cosine, correlation_length_m: 80, wavelength_m: 300, cutoff_wavelength_m: 25 }}
friction:
  mu_min: 0.7
  mu_max: 0.9
  correlation: {{ model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }}
resistance:
  f_min: 0.015
  f_max: 0.02
  correlation: {{ model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }}
)",
                                                    lane));
  test::write_text(d / "scenario.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ road: straight.yaml, length_m: 500, seed: 1 }}
driver: {{ type: auto }}
stop: {{ distance_m: 500 }}
)",
                                                    IWDSIM_SOURCE_DIR));
  return io::load_scenario(d / "scenario.yaml", {});
}

// Half the width of the driving surface as built: the largest |y| of the vertices that lie on
// the road's plane (z = 0). Lanes end there and the shoulders start there; markings sit 1 cm
// above, shoulders and verges fall away below, posts stand apart.
double built_half_width_m(const window::RoadScene& scene) {
  double half = 0.0;
  for (const window::Vertex& v : scene.vertices())
    if (v.z == 0.0f) half = std::max(half, std::abs(static_cast<double>(v.y)));
  return half;
}

}  // namespace

TEST(Scene, RibbonIsAsWideAsTheRoadFilesLanes) {
  const sim::Scenario s = straight_road_scenario("scene-lanes", "lane_width_m: 4.5");
  EXPECT_EQ(s.lane_width_m, 4.5);
  const window::RoadLook look = window::road_look(s);
  EXPECT_EQ(look.lane_width_m, 4.5);
  window::RoadScene scene(*s.route, look);
  ASSERT_TRUE(scene.update(100.0));
  ASSERT_FALSE(scene.vertices().empty());
  EXPECT_EQ(scene.half_width_m(), 4.5);
  EXPECT_NEAR(built_half_width_m(scene), 4.5, 1e-5);  // two 4.5 m lanes: 9 m of road
}

TEST(Scene, RibbonHasThreeAndAHalfMetreLanesWithoutTheKey) {
  const sim::Scenario s = straight_road_scenario("scene-lanes-default", "");
  EXPECT_EQ(s.lane_width_m, 3.5);
  window::RoadScene scene(*s.route, window::road_look(s));
  scene.update(100.0);
  EXPECT_NEAR(built_half_width_m(scene), 3.5, 1e-5);
}
