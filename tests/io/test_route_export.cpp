// Route export (docs/model.md §6.3): CSV columns and atomic write, determinism of the file from
// the seed, OpenDRIVE round trip within the stated position bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/road_file.hpp"
#include "io/route_export.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test_route_export";
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

road::RoadDef preset(const std::string& name) {
  Diagnostics diag;
  road::RoadDef r = load_road(name, ".", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  return r;
}

TEST(RouteCsv, HasTheSpecColumnsOneRowPerSpacingAndTheEnd) {
  const road::StatisticalRoute route(preset("soil-compacted"), 5, 100.5);
  road::RouteGeometry geo(route);
  const fs::path f = temp_dir() / "r.csv";
  write_route_csv(f, route, geo, 100.5, 1.0);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
  EXPECT_THROW(geo.at(0.0), std::out_of_range);  // written nodes are forgotten (constant memory)
  road::RouteGeometry fresh(route);
  std::istringstream in(slurp(f));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad");
  int rows = 0;
  double last_s = -1;
  while (std::getline(in, line)) {
    double v[9];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2],
                          &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]),
              9);
    const auto p = route.at(v[0]);
    const auto g = fresh.at(v[0]);
    EXPECT_EQ(v[1], p.curvature_per_m);  // shortest round-trip decimal: exact
    EXPECT_EQ(v[3], p.mu);
    EXPECT_EQ(v[5], g.x_m);
    last_s = v[0];
    ++rows;
  }
  EXPECT_EQ(rows, 102);  // 0…100 and 100.5
  EXPECT_EQ(last_s, 100.5);
}

TEST(RouteCsv, SameSeedSameBytesDifferentSeedDifferentBytes) {
  const road::RoadDef road = preset("offroad-track");
  auto write = [&](std::uint64_t seed, const char* name) {
    const road::StatisticalRoute route(road, seed, 2000.0);
    road::RouteGeometry geo(route);
    write_route_csv(temp_dir() / name, route, geo, 2000.0, 1.0);
    return slurp(temp_dir() / name);
  };
  const std::string a = write(17, "a.csv"), b = write(17, "b.csv"), c = write(18, "c.csv");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// Determinism guard (as Box2D's): the bytes of a route file for a fixed seed. Not a physics
// test: if this changes, every generated route changed, and the calibration of sigma_k against
// the paper's 34.7 km/h must be redone. (Checked equal for Debug -O0 scalar and Release -O3 AVX2
// builds; another libm may round atan/tan/erfc differently.)
TEST(RouteCsv, FileForAFixedSeedHasTheRecordedHash) {
  const road::StatisticalRoute route(preset("soil-compacted"), 1, 1000.0);
  road::RouteGeometry geo(route);
  write_route_csv(temp_dir() / "hash.csv", route, geo, 1000.0, 1.0);
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (unsigned char ch : slurp(temp_dir() / "hash.csv")) h = (h ^ ch) * 0x100000001b3ULL;
  std::printf("FNV-1a of soil-compacted seed 1, 1000 m: 0x%016llx\n",
              static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x1ff026d20ca21fd4ULL);  // sigma_k 0.0115 (calibrated)
}

TEST(RouteXodr, RoundTripRebuildsTheCentreLineWithinTheStatedBound) {
  for (const char* name : {"soil-compacted", "offroad-track", "highway-dry"}) {
    const road::RoadDef road = preset(name);
    const road::StatisticalRoute route(road, 23, 3000.0);
    road::RouteGeometry geo(route);
    const fs::path f = temp_dir() / "r.xodr";
    const XodrFit fit =
        write_route_xodr(f, route, geo, 3000.0, {road.surface, road.lane_width_m}, 0.02);
    EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
    const XodrRoad back = read_route_xodr(f);
    ASSERT_EQ(static_cast<int>(back.plan.size()), fit.records);
    EXPECT_EQ(back.length_m, 3000.0);
    double max_pos = 0, max_z = 0, max_mu = 0;
    for (double s = 0.1; s <= 3000.0; s += 0.5) {
      const auto a = back.at(s), b = geo.at(s);
      max_pos = std::max(max_pos, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
      max_z = std::max(max_z, std::abs(a.z_m - b.z_m));
    }
    for (const auto& m : back.materials) {
      max_mu = std::max(max_mu, std::abs(m.friction - route.at(m.s_m).mu));
      EXPECT_EQ(m.surface, road.surface);
    }
    std::printf(
        "%-15s %5d records: max position error %.3g m (writer measured %.3g, bound %.3g), "
        "max z error %.3g m, max friction error %.3g\n",
        name, fit.records, max_pos, fit.max_position_error_m, fit.tolerance_m, max_z, max_mu);
    EXPECT_LE(max_pos, fit.tolerance_m);
    EXPECT_LE(fit.max_position_error_m, fit.tolerance_m);
    EXPECT_LT(max_z, 1e-3);  // cubic Hermite over 10 m
    EXPECT_EQ(max_mu, 0.0);  // written with round-trip precision
    EXPECT_EQ(back.materials.size(), 300u);
    EXPECT_EQ(back.lane_width_m, road.lane_width_m);
  }
}

// k(s) = A sin(πs) vanishes at every 1 m node, so the node criterion alone would write one 500 m
// line; the heading drifts by A/π on average and the error would reach metres. The sampled check
// must shorten the records until the bound holds.
class BetweenNodesRoute final : public core::Route {
 public:
  core::RoadPoint at(double s) const override { return {0.05 * std::sin(M_PI * s), 0, 0.5, 0.02}; }
  double length_m() const override { return 1000.0; }
};

TEST(RouteXodr, RecordsAreShortenedWhenCurvatureVariesBetweenNodes) {
  const BetweenNodesRoute route;
  road::RouteGeometry geo(route);
  const fs::path f = temp_dir() / "between.xodr";
  const XodrFit fit = write_route_xodr(f, route, geo, 1000.0, {}, 0.02);
  const XodrRoad back = read_route_xodr(f);
  double max_pos = 0;
  for (double s = 0.05; s <= 1000.0; s += 0.5) {
    const auto a = back.at(s), b = geo.at(s);
    max_pos = std::max(max_pos, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
  }
  std::printf("between-nodes route: %d records, max position error %.3g m (bound %.3g)\n",
              fit.records, max_pos, fit.tolerance_m);
  EXPECT_GT(fit.records, 2);
  EXPECT_LE(max_pos, fit.tolerance_m);
}

// Both driving lanes are as wide as the road file says (and 3.5 m without the key).
TEST(RouteXodr, LanesHaveTheRoadFilesLaneWidth) {
  const fs::path road_file = temp_dir() / "wide-lanes.yaml";
  std::ofstream(road_file) << slurp(fs::path(IWDSIM_SOURCE_DIR) / "roads" / "gravel.yaml")
                           << "\nlane_width_m: 4.75\n";
  Diagnostics diag;
  const road::RoadDef road = load_road(road_file.string(), ".", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  ASSERT_EQ(road.lane_width_m, 4.75);
  const road::StatisticalRoute route(road, 3, 200.0);
  road::RouteGeometry geo(route);
  const fs::path f = temp_dir() / "wide-lanes.xodr";
  write_route_xodr(f, route, geo, 200.0, {road.surface, road.lane_width_m});
  EXPECT_EQ(read_route_xodr(f).lane_width_m, 4.75);
  // Every lane with a width (left +1 and right −1) has it.
  const std::string xml = slurp(f);
  std::size_t widths = 0;
  for (auto i = xml.find("<width "); i != std::string::npos; i = xml.find("<width ", i + 1)) {
    ++widths;
    EXPECT_NE(xml.substr(i, 60).find("a=\"4.75\""), std::string::npos) << xml.substr(i, 60);
  }
  EXPECT_EQ(widths, 2u);
  EXPECT_THROW(write_route_xodr(f, route, geo, 200.0, {road.surface, 0.0}), std::invalid_argument);
}

TEST(RouteXodr, ReadingANonOpenDriveFileIsAnError) {
  const fs::path f = temp_dir() / "not.xodr";
  std::ofstream(f) << "<html/>";
  EXPECT_THROW(read_route_xodr(f), std::runtime_error);
  EXPECT_THROW(read_route_xodr(temp_dir() / "missing.xodr"), std::runtime_error);
}

// A route whose numbers fail (a road's statistics beyond what they can follow) wrote `-nan`
// rows that no reader takes back: the writer refuses a non-finite value, names its line and
// column, and leaves no file behind (the command exits 3).
class NanAfter : public core::Route {
 public:
  explicit NanAfter(double s_m) : s_m_(s_m) {}
  core::RoadPoint at(double s) const override {
    core::RoadPoint p;
    if (s >= s_m_) p.mu = std::nan("");  // the geometry does not read μ
    return p;
  }
  double length_m() const override { return 100.0; }

 private:
  double s_m_;
};

TEST(RouteExport, NonFiniteValuesAreRefusedAndNothingIsLeft) {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "route-nan";
  fs::remove_all(d);
  fs::create_directories(d);
  const NanAfter route(5.0);
  road::RouteGeometry geometry(route);
  try {
    write_route_csv(d / "r.csv", route, geometry, 100.0, 1.0);
    FAIL() << "a NaN route was written";
  } catch (const NonFiniteRouteValue& e) {
    EXPECT_NE(std::string(e.what()).find("r.csv: line 7 (s_m = 5), column mu: "
                                         "found nan; allowed a finite number"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(d)) << "a file was left behind";
}

}  // namespace
}  // namespace iwdsim::io
