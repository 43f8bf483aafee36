// `iwdsim run` and `iwdsim check` end to end (docs/interface.md): outputs, overrides, energy
// balance of whole runs, and the error contract (exit 2 / exit 3). The run loop itself is
// tested in-process in tests/sim.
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

TEST(Run, HumanDriverIsRefusedInBatchWithAHint) {
  const fs::path d = test::scratch("run-human");
  test::write_text(d / "h.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, length_m: 2000, seed: 1 }}
driver: {{ type: human, device: wheel, qualification: expert }}
stop: {{ distance_m: 2000 }}
)",
                                             IWDSIM_SOURCE_DIR));
  EXPECT_EQ(test::iwdsim("check '" + (d / "h.yaml").string() + "'", d).status, 0);
  const auto r =
      test::iwdsim("run '" + (d / "h.yaml").string() + "' -o '" + (d / "out").string() + "'", d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("h.yaml:4: driver.type: found 'human'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iwdsim drive"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}
