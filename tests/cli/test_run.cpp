// `iwdsim run` and `iwdsim check` end to end (docs/interface.md): outputs, determinism, replay,
// overrides, energy balance of whole runs, and the error contract (exit 2 / exit 3).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixture.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const char* kManoeuvre = R"(
vehicle: VEHICLE
route: { constant: { length_m: 3000, mu: 0.8, f: 0.015 } }
driver:
  type: open_loop
  h: [[0, 0], [0.5, 1], [15, 1], [16, 0.3], [30, 0.3], [31, -0.4], [45, -0.4], [46, 0]]
  steer_wheel_rad: [[0, 0], [18, 0], [19, 1.5], [27, 1.5], [28, 0]]
  brake: [[0, 0], [33, 0], [34, 0.3], [37, 0.3], [38, 0]]
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
stop: { time_s: 50 }
output: { rate_hz: 100 }
)";

std::string scenario(const std::string& vehicle) {
  std::string s = kManoeuvre;
  s.replace(s.find("VEHICLE"), 7, vehicle);
  return s;
}

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "summary.json"));
}

}  // namespace

TEST(Run, WritesOutputsAndEnergyBalanceClosesFor8x8And4x4) {
  for (const std::string v : {"paper-8x8", "truck-4x4"}) {
    const fs::path d = test::scratch("run-" + v);
    test::write_text(d / "s.yaml",
                     scenario(std::string(IWDSIM_SOURCE_DIR) + "/vehicles/" + v + ".yaml"));
    const auto r =
        test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "out").string() + "'", d);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(d / "out" / "timeseries.csv"));
    const auto j = summary(d / "out");
    for (const char* k : {"distance_m", "duration_s", "average_speed_kmh", "max_speed_kmh",
                          "energy", "motors", "coolant", "solver"})
      EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k : {"motor_mech_kwh", "motor_elec_kwh", "regen_kwh", "loss_kwh", "kwh_per_km",
                          "balance_error"})
      EXPECT_TRUE(j["energy"].contains(k)) << k;
    const double err = j["energy"]["balance_error"];
    std::printf(
        "%s: accelerate/turn/brake energy balance error %.2e, regen %.3f kWh, brake %.3f kWh\n",
        v.c_str(), err, j["energy"]["regen_kwh"].get<double>(),
        j["energy"]["balance"]["friction_brake_kwh"].get<double>());
    EXPECT_LT(std::fabs(err), 5e-7);  // required: 0.5 %; residual 3.6e-8
    const double heat_err = j["coolant"]["heat_balance_error"];
    std::printf("%s: heat balance error %.2e (losses %.3f kWh, rejected %.3f kWh)\n", v.c_str(),
                heat_err, j["energy"]["loss_kwh"].get<double>(),
                j["coolant"]["heat_rejected_kwh"].get<double>());
    // Residual ~1e-14: linear invariants are kept exactly by Runge–Kutta methods, so this checks
    // that the loop equations conserve heat (capacities, flows, radiator), not the step error.
    EXPECT_LT(std::fabs(heat_err), 1e-10);
    EXPECT_GT(j["energy"]["regen_kwh"].get<double>(), 0.0);
    EXPECT_GT(j["energy"]["balance"]["friction_brake_kwh"].get<double>(), 0.0);
    EXPECT_GT(j["energy"]["balance"]["slip_kwh"].get<double>(), 0.0);
    EXPECT_EQ(j["motors"].size(), v == "paper-8x8" ? 8u : 4u);
  }
}

TEST(Run, SameScenarioGivesByteIdenticalTimeseries) {
  const fs::path d = test::scratch("determinism");
  test::write_text(d / "s.yaml",
                   scenario(std::string(IWDSIM_SOURCE_DIR) + "/vehicles/paper-8x8.yaml"));
  ASSERT_EQ(test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "a").string() + "'", d)
                .status,
            0);
  ASSERT_EQ(test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "b").string() + "'", d)
                .status,
            0);
  const std::string a = test::read_text(d / "a" / "timeseries.csv");
  const std::string b = test::read_text(d / "b" / "timeseries.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "timeseries.csv differs between two runs of the same scenario";
}

TEST(Run, ReplayReproducesTheRecordedRun) {
  const fs::path d = test::scratch("replay");
  test::write_text(d / "s.yaml",
                   scenario(std::string(IWDSIM_SOURCE_DIR) + "/vehicles/paper-8x8.yaml"));
  ASSERT_EQ(test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "a").string() + "'", d)
                .status,
            0);
  std::string rep = test::read_text(d / "s.yaml");
  const auto b = rep.find("driver:"), e = rep.find("solver:");
  rep.replace(b, e - b, "driver: { type: replay, file: a/timeseries.csv }\n");
  test::write_text(d / "r.yaml", rep);
  const auto r =
      test::iwdsim("run '" + (d / "r.yaml").string() + "' -o '" + (d / "b").string() + "'", d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::read_text(d / "a" / "timeseries.csv") ==
              test::read_text(d / "b" / "timeseries.csv"));
}

TEST(Run, SetOverridesAnyKeyAndSeedIsAccepted) {
  const fs::path d = test::scratch("set");
  test::write_text(d / "s.yaml",
                   scenario(std::string(IWDSIM_SOURCE_DIR) + "/vehicles/paper-8x8.yaml"));
  const auto base =
      test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "a").string() + "'", d);
  const auto light = test::iwdsim(
      "run '" + (d / "s.yaml").string() + "' -o '" + (d / "b").string() +
          "' --set vehicle.mass_kg=12500 --set vehicle.aero.cda_m2=0 --set stop.time_s=20 --seed 5",
      d);
  ASSERT_EQ(base.status, 0) << base.err;
  ASSERT_EQ(light.status, 0) << light.err;
  EXPECT_NEAR(summary(d / "b")["duration_s"].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(summary(d / "b")["seed"].get<int>(), 5);
  const auto bad = test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "c").string() +
                                    "' --set vehicle.mas_kg=1",
                                d);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("vehicle.mas_kg"), std::string::npos) << bad.err;
}

TEST(Check, AcceptsShippedFiles) {
  const fs::path d = test::scratch("check");
  for (const char* f : {"vehicles/paper-8x8.yaml", "vehicles/truck-4x4.yaml",
                        "scenarios/demo-8x8-open-loop.yaml"}) {
    const auto r = test::iwdsim(std::string("check ") + f, d);
    EXPECT_EQ(r.status, 0) << f << ": " << r.err;
  }
}

namespace {

// Rows (t [s], s [m]) of a timeseries.csv.
std::vector<std::pair<double, double>> time_distance(const fs::path& file) {
  std::istringstream in(test::read_text(file));
  std::string line;
  std::getline(in, line);  // header: t_s,s_m,...
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    double t = 0, s = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &t, &s) == 2) rows.emplace_back(t, s);
  }
  return rows;
}

// Range (max − min) of the running average s/t [km/h] over rows with s in [d − window, d].
double running_average_range(const std::vector<std::pair<double, double>>& rows, double d,
                             double window) {
  double lo = 1e300, hi = -1e300;
  for (const auto& [t, s] : rows)
    if (t > 0 && s >= d - window && s <= d) {
      lo = std::min(lo, s / t * 3.6);
      hi = std::max(hi, s / t * 3.6);
    }
  return hi - lo;
}

}  // namespace

TEST(Run, ConvergenceStopEndsWhereTheRunningAverageHasSettled) {
  // The paper's argument (Figure 7): run until the running average speed changes less than a
  // tolerance over a distance window, on a route generated as the vehicle goes (no length).
  // The stop point is recomputed independently from the recorded time and distance.
  const fs::path dir = test::scratch("convergence");
  const double window = 400, tol = 0.8;
  test::write_text(dir / "s.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, seed: 2 }}
driver: {{ type: auto, qualification: average }}
stop: {{ convergence: {{ window_m: {}, tolerance_kmh: {}, min_distance_m: 800, max_distance_m: 8000 }} }}
output: {{ rate_hz: 20 }}
)",
                                               IWDSIM_SOURCE_DIR, window, tol));
  const auto r = test::iwdsim(
      "run '" + (dir / "s.yaml").string() + "' -o '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = summary(dir / "out");
  ASSERT_TRUE(j["convergence"]["converged"].get<bool>()) << j.dump(2);
  EXPECT_NE(j["stop_reason"].get<std::string>().find("settled"), std::string::npos);
  const double d_stop = j["convergence"]["distance_m"].get<double>();
  EXPECT_GE(d_stop, 800.0);
  EXPECT_LT(d_stop, 8000.0);
  // Recomputed: settled over the last window, not yet settled 30 m before the stop (the stop
  // checks every metre; the record, sampled at 20 Hz, sees the running average between those
  // samples too, hence the small allowance).
  const auto rows = time_distance(dir / "out" / "timeseries.csv");
  const double at_stop = running_average_range(rows, d_stop, window);
  const double before = running_average_range(rows, d_stop - 30.0, window);
  std::printf(
      "stopped at %.0f m: running-average range %.3f km/h over the last %.0f m (tolerance "
      "%.1f), %.3f km/h 30 m before\n",
      d_stop, at_stop, window, tol, before);
  EXPECT_LT(at_stop, tol + 0.02);
  EXPECT_GT(before, tol);
}

TEST(Run, ConvergenceStopSaysSoWhenTheAverageDoesNotSettle) {
  const fs::path dir = test::scratch("convergence-max");
  test::write_text(dir / "s.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, seed: 2 }}
driver: {{ type: auto, qualification: average }}
stop: {{ convergence: {{ window_m: 300, tolerance_kmh: 0.01, min_distance_m: 300, max_distance_m: 900 }} }}
output: {{ rate_hz: 0 }}
)",
                                               IWDSIM_SOURCE_DIR));
  const auto r = test::iwdsim(
      "run '" + (dir / "s.yaml").string() + "' -o '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = summary(dir / "out");
  EXPECT_FALSE(j["convergence"]["converged"].get<bool>());
  EXPECT_NE(j["stop_reason"].get<std::string>().find("did not settle"), std::string::npos);
  EXPECT_NEAR(j["distance_m"].get<double>(), 900.0, 1.0);
}
