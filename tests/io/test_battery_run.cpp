// Runs with a battery (docs/model.md §8): the 2017 Bolt with FASTSim's parameters follows UDDS
// inside the EPA band, its battery balance closes, its energy at the battery agrees with
// FASTSim's published results (docs/validation.md "Cross-check against FASTSim"); a battery that
// runs empty stops the run and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/scenario.hpp"
#include "report/report.hpp"

namespace iwdsim {
namespace {

namespace fs = std::filesystem;

constexpr double kMilePerKm = 1.0 / 1.609344;  // kWh/km → kWh/mi: × 1.609344

nlohmann::json run(const std::string& scenario, const std::string& name,
                   const io::Overrides& extra = {}) {
  const fs::path d = test::scratch(name);
  io::Overrides o = {{"output.rate_hz", "0"}};
  for (const auto& x : extra) o.push_back(x);
  io::run_batch(io::load_scenario(fs::path(IWDSIM_SOURCE_DIR) / "scenarios" / scenario, o),
                d / "out");
  return nlohmann::json::parse(test::read_text(d / "out" / "summary.json"));
}

TEST(BatteryRun, BoltFollowsUddsInsideTheBandAndAgreesWithFastsim) {
  const auto j = run("trace-bolt-udds.yaml", "battery-bolt-udds");
  EXPECT_EQ(j["stop_reason"], "end of trace");
  const auto& q = j["drive_quality"];
  const auto& b = j["battery"];
  const double outside = q["time_outside_band_s"].get<double>();
  const double share = outside / j["duration_s"].get<double>();
  const double kwh_mi = b["kwh_per_km"].get<double>() / kMilePerKm;
  std::printf(
      "Bolt on UDDS: outside the band %g s (%.3f %%), RMSSE %.3f km/h; %.5f kWh/mi at the "
      "battery against FASTSim's 0.1677 (%+.2f %%); battery balance %.3g, energy balance %.3g\n",
      outside, 100 * share, q["rmsse_kmh"].get<double>(), kwh_mi, 100 * (kwh_mi / 0.1677 - 1),
      b["balance_error"].get<double>(), j["energy"]["balance_error"].get<double>());
  EXPECT_LE(share, 0.01);  // inside the J2951 band for at least 99 % of the time
  EXPECT_LT(std::fabs(b["balance_error"].get<double>()), 1e-10);           // measured −7.9e-12
  EXPECT_LT(std::fabs(j["energy"]["balance_error"].get<double>()), 1e-6);  // measured 5.1e-8
  EXPECT_NEAR(kwh_mi, 0.1677, 0.03 * 0.1677);  // FASTSim's labUddsKwhPerMile, within 3 %
  // The battery's own figures add up: drawn = motors' net electric + auxiliary + loss.
  const double motors = j["energy"]["motor_elec_kwh"].get<double>();
  EXPECT_NEAR(b["drawn_kwh"].get<double>(),
              motors + b["auxiliary_kwh"].get<double>() + b["loss_kwh"].get<double>(), 1e-9);
  EXPECT_NEAR(b["auxiliary_kwh"].get<double>(), 0.25 * 1369.0 / 3600.0, 1e-6);  // 0.25 kW
  EXPECT_EQ(j["warnings"].size(), 0u) << j["warnings"].dump();
  // The report has the battery's figure and table.
  const std::string html = report::build_report(fs::path(IWDSIM_BINARY_DIR) / "test-scratch" /
                                                "battery-bolt-udds" / "out");
  EXPECT_NE(html.find("id=\"fig-battery\""), std::string::npos);
  EXPECT_NE(html.find("id=\"table-battery\""), std::string::npos);
}

TEST(BatteryRun, BoltOnHwfetAgreesWithFastsim) {
  const auto j = run("trace-bolt-hwfet.yaml", "battery-bolt-hwfet");
  const double kwh_mi = j["battery"]["kwh_per_km"].get<double>() / kMilePerKm;
  std::printf("Bolt on HWFET: %.5f kWh/mi against FASTSim's 0.2068 (%+.2f %%), outside %g s\n",
              kwh_mi, 100 * (kwh_mi / 0.2068 - 1),
              j["drive_quality"]["time_outside_band_s"].get<double>());
  EXPECT_NEAR(kwh_mi, 0.2068, 0.03 * 0.2068);  // FASTSim's labHwyKwhPerMile, within 3 %
}

TEST(BatteryRun, AnEmptyBatteryStopsTheRunAndSaysSo) {
  // 0.2 kWh usable above soc_min: the Bolt empties it on the first hill of UDDS.
  const auto j =
      run("trace-bolt-udds.yaml", "battery-empty", {{"vehicle.battery.capacity_kwh", "0.2"}});
  const std::string why = j["stop_reason"];
  std::printf("stop: %s after %g s, SOC %g\n", why.c_str(), j["duration_s"].get<double>(),
              j["battery"]["soc_final"].get<double>());
  EXPECT_EQ(why.rfind("battery empty: state of charge", 0), 0u) << why;
  EXPECT_LT(j["duration_s"].get<double>(), 1369.0);
  // No frame takes the state of charge below soc_min: the last one gets what is left above it
  // (docs/model.md §8, "Power limits").
  EXPECT_GE(j["battery"]["soc_lowest"].get<double>(), 0.05 - 1e-12);
  EXPECT_LE(j["battery"]["soc_final"].get<double>(), 0.05 + 1e-9);
}

}  // namespace
}  // namespace iwdsim
