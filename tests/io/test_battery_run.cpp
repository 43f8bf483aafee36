// Runs with a battery (docs/model.md §8): the 2017 Bolt with FASTSim's parameters follows UDDS
// inside the EPA band, its battery balance closes, its energy at the battery agrees with
// FASTSim's published results (docs/validation.md "Cross-check against FASTSim"); a battery that
// runs empty stops the run and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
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

// The battery's columns of a timeseries.csv written at every frame start (output.rate_hz at the
// frame rate): state of charge, terminal power [kW], the model's factor on the motor torques.
struct BatteryRows {
  std::vector<double> soc, power_kw, torque_scale;
};

BatteryRows battery_rows(const fs::path& csv) {
  io::Diagnostics diag;
  const io::CsvTable t = io::read_csv(csv, diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  const int c_soc = t.column("battery_soc"), c_p = t.column("battery_power_kw"),
            c_k = t.column("battery_torque_scale");
  EXPECT_GE(std::min({c_soc, c_p, c_k}), 0);
  BatteryRows r;
  for (const auto& row : t.rows) {
    r.soc.push_back(row[static_cast<std::size_t>(c_soc)]);
    r.power_kw.push_back(row[static_cast<std::size_t>(c_p)]);
    r.torque_scale.push_back(row[static_cast<std::size_t>(c_k)]);
  }
  return r;
}

TEST(BatteryRun, RegenerationWithinAFiveKilowattChargeLimitKeepsTheBoltInsideTheBand) {
  // docs/model.md §8, "Regeneration within what the battery accepts": the trace driver asks the
  // motors no more regeneration than 5 kW at the terminal takes, with the auxiliary load and the
  // losses counted, and the friction brakes the rest in the same frame. Planned from the motor
  // envelope alone and cut by the model afterwards, the Bolt left the band for 9.8 s in 2
  // excursions.
  const auto j = run("trace-bolt-hwfet.yaml", "battery-bolt-hwfet-5kw",
                     {{"vehicle.battery.max_charge_power_kw", "5"}, {"output.rate_hz", "100"}});
  const fs::path hwfet_out =
      fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "battery-bolt-hwfet-5kw" / "out";
  const auto& q = j["drive_quality"];
  const auto& e = j["energy"];
  const double brake_kwh = e["balance"]["friction_brake_kwh"].get<double>();
  std::printf(
      "Bolt on HWFET, 5 kW charge limit: outside %g s in %d excursions, RMSSE %.3f km/h; "
      "regeneration %.4f kWh, friction brakes %.4f kWh, charged %.4f kWh\n",
      q["time_outside_band_s"].get<double>(), q["band_excursions"].get<int>(),
      q["rmsse_kmh"].get<double>(), e["regen_kwh"].get<double>(), brake_kwh,
      j["battery"]["charged_kwh"].get<double>());
  EXPECT_EQ(q["time_outside_band_s"].get<double>(), 0.0);
  EXPECT_EQ(q["band_excursions"].get<int>(), 0);
  // What the brakes took is reported (with 160 kW they take 1.8e-7 kWh).
  EXPECT_GT(brake_kwh, 0.05);
  // The terminal power at every frame start, under the frame's input, is within the limit, and
  // the model's factor is 1 there: the driver asked no more than the battery accepts.
  const BatteryRows r = battery_rows(hwfet_out / "timeseries.csv");
  EXPECT_EQ(r.soc.size(), 76501u);  // 76 500 frame starts of 10 ms, and the final state
  double p_min = 0.0, k_min = 1.0;
  for (std::size_t i = 0; i < r.soc.size(); ++i) {
    p_min = std::min(p_min, r.power_kw[i]);
    k_min = std::min(k_min, r.torque_scale[i]);
  }
  std::printf("lowest terminal power %.6f kW, lowest torque factor %.9f\n", p_min, k_min);
  EXPECT_GE(p_min, -5.0 - 1e-9);
  EXPECT_LT(p_min, -4.99);  // the limit is used
  EXPECT_GE(k_min, 1.0 - 1e-9);
  // The report says where the braking went.
  const std::string html = report::build_report(hwfet_out);
  EXPECT_NE(html.find("regeneration at the motor shafts / friction brakes [kWh]"),
            std::string::npos);
}

TEST(BatteryRun, AtSocMaxTheBatteryTakesNoChargeAndTheFrictionBrakesStopTheBolt) {
  // The Bolt at soc_max (its start) brakes from 72 km/h to rest at 2 m/s²: no charge is accepted
  // at soc_max, so the motors regenerate only what the auxiliary load and their losses take, and
  // the friction brakes give the deceleration. The state of charge then stays at soc_max within
  // the frame's rounding: a frame that starts a hair below it may charge (docs/model.md §8).
  const fs::path d = test::scratch("battery-bolt-soc-max");
  std::ofstream(d / "trace.csv") << "t_s,speed_mps\n0,20\n10,0\n13,0\n";
  std::ofstream(d / "s.yaml")
      << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/bolt-2017.yaml\n"
      << "route: { constant: { length_m: 1000, mu: 0.7, f: 0.0073, grade: 0 } }\n"
      << "driver: { type: trace, file: trace.csv }\n"
      << "initial: { speed_kmh: 72 }\n"
      << "solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }\n"
      << "output: { rate_hz: 100 }\n";
  io::run_batch(io::load_scenario(d / "s.yaml", {}), d / "out");
  const auto j = nlohmann::json::parse(test::read_text(d / "out" / "summary.json"));
  const auto& e = j["energy"];
  const auto& b = j["battery"];
  const double kinetic_kwh = -e["balance"]["kinetic_change_kwh"].get<double>();
  const double brake_kwh = e["balance"]["friction_brake_kwh"].get<double>();
  std::printf(
      "Bolt braking at soc_max: outside %g s; kinetic energy %.5f kWh: friction brakes %.5f, "
      "regeneration %.6f, charged %.3g kWh, auxiliary %.6f kWh; soc %.9f\n",
      j["drive_quality"]["time_outside_band_s"].get<double>(), kinetic_kwh, brake_kwh,
      e["regen_kwh"].get<double>(), b["charged_kwh"].get<double>(),
      b["auxiliary_kwh"].get<double>(), b["soc_final"].get<double>());
  // ½ (m + 4 J_w/r²) v²: body and wheels (rotor inertia 0), 1757.8 kg, 4 × 0.815 kg·m², 0.336 m.
  const double m_eff = 1757.8 + 4.0 * 0.815 / (0.336 * 0.336);
  EXPECT_NEAR(kinetic_kwh, 0.5 * m_eff * 400.0 / 3.6e6, 1e-3 * kinetic_kwh);
  EXPECT_EQ(j["drive_quality"]["time_outside_band_s"].get<double>(), 0.0);
  EXPECT_GT(brake_kwh, 0.9 * kinetic_kwh);  // drag and rolling take the rest
  // What the motors regenerate, at an efficiency of at least 0.84 on the Bolt's map, goes to the
  // auxiliary load (0.25 kW for 13 s) and to what the battery took.
  EXPECT_LE(0.84 * e["regen_kwh"].get<double>(),
            b["auxiliary_kwh"].get<double>() + b["charged_kwh"].get<double>());
  EXPECT_LT(e["regen_kwh"].get<double>(), 0.01 * kinetic_kwh);
  // Charge only in frames that start below soc_max, less than one frame at 160 kW (0.44 Wh).
  EXPECT_LT(b["charged_kwh"].get<double>(), 160.0 * 0.01 / 3600.0);
  const BatteryRows r = battery_rows(d / "out" / "timeseries.csv");
  for (std::size_t i = 0; i < r.soc.size(); ++i) EXPECT_GE(r.torque_scale[i], 1.0 - 1e-9) << i;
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
