// The road ribbon's geometry, without a window or OpenGL: the drive's scene is as wide as the
// road file's lane_width_m says (two lanes, one each side of the centre line), read through
// the scenario as `iwdsim drive` reads it.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// An imported road (docs/drive.md, "The road"): the ribbon follows the file's own lanes about
// the followed lane and tilts by its superelevation. A straight road of 200 m: on the left a
// 3 m driving lane, a 1 m shoulder and a 5 m border; on the right a 3.5 m driving lane and a
// 2 m border; superelevation 0.04 rad. Followed: lane −1, whose centre is 1.75 m right of the
// reference line, so the road surface reaches 3 + 1 + 1.75 = 5.75 m to its left and
// 3.5 − 1.75 = 1.75 m to its right (the borders are not road); the lane line between lanes −1
// and 1 lies 1.75 m to its left.
TEST(Scene, ImportedRoadHasItsOwnLanesAndBank) {
  const fs::path d = test::scratch("scene-opendrive");
  const auto lane = [](int id, const char* type, double w) {
    return fmt::format(
        R"(<lane id="{}" type="{}"><width sOffset="0" a="{}" b="0" c="0" d="0"/></lane>)", id, type,
        w);
  };
  test::write_text(d / "road.xodr",
                   "<?xml version=\"1.0\"?>\n<OpenDRIVE>\n<header/>\n"
                   "<road id=\"1\" length=\"200\" junction=\"-1\">\n<link/>\n"
                   "<planView><geometry s=\"0\" x=\"0\" y=\"0\" hdg=\"0\" length=\"200\"><line/>"
                   "</geometry></planView>\n"
                   "<lateralProfile><superelevation s=\"0\" a=\"0.04\" b=\"0\" c=\"0\" d=\"0\"/>"
                   "</lateralProfile>\n<lanes><laneSection s=\"0\"><left>" +
                       lane(3, "border", 5.0) + lane(2, "shoulder", 1.0) + lane(1, "driving", 3.0) +
                       "</left><right>" + lane(-1, "driving", 3.5) + lane(-2, "border", 2.0) +
                       "</right></laneSection></lanes>\n</road>\n</OpenDRIVE>\n");
  test::write_text(d / "scenario.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ opendrive: {{ file: road.xodr, road: "1", lane: -1, surface: highway-dry }} }}
driver: {{ type: open_loop }}
stop: {{ distance_m: 150 }}
)",
                                                    IWDSIM_SOURCE_DIR));
  const sim::Scenario s = io::load_scenario(d / "scenario.yaml", {});
  window::RoadScene scene(*s.route, window::road_look(s));
  const window::RoadScene::CrossSection x = scene.cross_section(100.0);
  const double tan_bank = std::tan(0.04);
  std::printf("cross-section at 100 m: left %.12f m, right %.12f m, tan(bank) %.15f\n", x.left_m,
              x.right_m, x.tan_bank);
  EXPECT_NEAR(x.left_m, 5.75, 1e-9);
  EXPECT_NEAR(x.right_m, 1.75, 1e-9);
  ASSERT_EQ(x.n_marks, 1);
  EXPECT_NEAR(x.marks[0], 1.75, 1e-9);
  EXPECT_NEAR(x.tan_bank, tan_bank, 1e-12);
  // The surface rises to the left (φ > 0), up to the road's edge, level beyond it.
  const double z0 = scene.surface_z_m(100.0, 0.0);
  EXPECT_NEAR(scene.surface_z_m(100.0, 2.0) - z0, 2.0 * tan_bank, 1e-9);
  EXPECT_NEAR(scene.surface_z_m(100.0, 10.0) - z0, 5.75 * tan_bank, 1e-9);
  EXPECT_NEAR(scene.surface_z_m(100.0, -10.0) - z0, -1.75 * tan_bank, 1e-9);
  // The mesh as built: its road-surface edge points lie at the lanes' edges and heights.
  ASSERT_TRUE(scene.update(100.0));
  bool left_edge = false, right_edge = false;
  for (const window::Vertex& v : scene.vertices()) {
    left_edge |= std::abs(v.y - 5.75f) < 1e-4f &&
                 std::abs(v.z - 5.75f * static_cast<float>(tan_bank)) < 1e-4f;
    right_edge |= std::abs(v.y + 1.75f) < 1e-4f &&
                  std::abs(v.z + 1.75f * static_cast<float>(tan_bank)) < 1e-4f;
  }
  EXPECT_TRUE(left_edge);
  EXPECT_TRUE(right_edge);
}
