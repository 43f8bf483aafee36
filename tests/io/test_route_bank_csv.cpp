// The bank angle in route files (docs/model.md §6.3): written as a last column `bank_rad` when
// the route is banked somewhere, read back as written; a flat route keeps the nine columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/route.hpp"
#include "io/diagnostics.hpp"
#include "io/route_csv.hpp"
#include "io/route_export.hpp"
#include "road/route_geometry.hpp"

namespace fs = std::filesystem;
using namespace iwdsim;

namespace {

fs::path scratch_dir() {
  const fs::path d = fs::temp_directory_path() / "iwdsim-test-route-bank";
  fs::create_directories(d);
  return d;
}

std::string first_line(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  return line;
}

core::TableRoute banked_route(double bank_rad) {
  std::vector<core::RoadPoint> p(3);
  for (auto& q : p) q.bank_rad = bank_rad;
  p[1].bank_rad = 0.5 * bank_rad;
  return core::TableRoute({0.0, 10.0, 20.0}, p);
}

}  // namespace

TEST(RouteBankCsv, ABankedRouteWritesAndReadsItsBankAngle) {
  const core::TableRoute route = banked_route(0.06);
  road::RouteGeometry geometry(route);
  const fs::path f = scratch_dir() / "banked.csv";
  io::write_route_csv(f, route, geometry, 20.0, 5.0);
  EXPECT_EQ(first_line(f), "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad,bank_rad");
  io::Diagnostics diag;
  const auto back = io::read_route_csv(f, diag);
  ASSERT_TRUE(back) << diag.to_string();
  EXPECT_EQ(back->at(0.0).bank_rad, 0.06);
  EXPECT_EQ(back->at(10.0).bank_rad, 0.03);
  EXPECT_DOUBLE_EQ(back->at(15.0).bank_rad, 0.045);  // linear between the rows, as the others
}

TEST(RouteBankCsv, AFlatRouteKeepsTheNineColumns) {
  const core::TableRoute route = banked_route(0.0);
  road::RouteGeometry geometry(route);
  const fs::path f = scratch_dir() / "flat.csv";
  io::write_route_csv(f, route, geometry, 20.0, 5.0);
  EXPECT_EQ(first_line(f), "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad");
}

TEST(RouteBankCsv, ABankBeyondItsRangeIsRefusedAtItsLine) {
  const fs::path f = scratch_dir() / "steep.csv";
  std::ofstream(f) << "s_m,curvature_per_m,grade,mu,f,bank_rad\n0,0,0,0.8,0.015,0\n"
                      "10,0,0,0.8,0.015,0.7\n";
  io::Diagnostics diag;
  EXPECT_FALSE(io::read_route_csv(f, diag));
  EXPECT_NE(diag.to_string().find(":3: bank_rad: found 0.7; allowed a number in [-0.5, 0.5] (rad)"),
            std::string::npos)
      << diag.to_string();
}
