// `iwdsim check --list [vehicle|road|driver]`: the keys of the parameter tables with key path,
// unit, default, allowed range and doc.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cli_fixture.hpp"

using namespace iwdsim;

namespace {

// The listed line of `key` ("" when not listed).
std::string line_of(const std::string& out, const std::string& key) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + " ", 0) == 0) return line;
  return "";
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(CmdCheck, ListVehicleShowsMassWithUnitAndRange) {
  const auto d = test::scratch("check-list-vehicle");
  const auto r = test::iwdsim("check --list vehicle", d);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string mass = line_of(r.out, "mass_kg");
  EXPECT_TRUE(has(mass, " kg ") && has(mass, "required") && has(mass, "a number in [100, 1e+06]"))
      << mass;
  const std::string steer = line_of(r.out, "axles[].max_steer_deg");
  EXPECT_TRUE(has(steer, " deg ") && has(steer, " 35 ") && has(steer, "a number in [1, 70]"))
      << steer;
  EXPECT_TRUE(has(line_of(r.out, "motor.max_power_kw"), " kW ")) << r.out;
  EXPECT_EQ(line_of(r.out, "curvature.min_radius_m"), "") << "road keys in the vehicle list";
}

TEST(CmdCheck, ListRoadAndDriver) {
  const auto d = test::scratch("check-list-road");
  auto r = test::iwdsim("check --list road", d);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string radius = line_of(r.out, "curvature.min_radius_m");
  EXPECT_TRUE(has(radius, " m ") && has(radius, "a number in [1, 1e+07]")) << r.out;
  EXPECT_TRUE(has(line_of(r.out, "mu_f_correlation"), "a number in (-1, 1)")) << r.out;
  const std::string lane = line_of(r.out, "lane_width_m");
  EXPECT_TRUE(has(lane, " m ") && has(lane, " 3.5 ") && has(lane, "a number in [2, 10]")) << r.out;
  r = test::iwdsim("check --list driver", d);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string k_mu = line_of(r.out, "driver.k_mu");
  EXPECT_TRUE(has(k_mu, "0.4 / 0.55 / 0.7") && has(k_mu, "a number in [0.05, 1]")) << r.out;
  EXPECT_TRUE(has(line_of(r.out, "driver.v_max_kmh"), " km/h ")) << r.out;
}

TEST(CmdCheck, ListAloneListsAllAndAnUnknownListIsBadInput) {
  const auto d = test::scratch("check-list-all");
  auto r = test::iwdsim("check --list", d);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(line_of(r.out, "mass_kg"), "");
  EXPECT_NE(line_of(r.out, "friction.mu_min"), "");
  EXPECT_NE(line_of(r.out, "driver.reaction_s"), "");
  r = test::iwdsim("check --list boat", d);
  EXPECT_EQ(r.status, 2);
  r = test::iwdsim("check", d);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}
