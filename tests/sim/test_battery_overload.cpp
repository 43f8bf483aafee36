// A frame that draws more than its battery limit stops the run as overloaded
// (sim/stop_rules.hpp BatteryEmptyStop): the torque factor holds the limit at every evaluation,
// but the motors' losses at zero torque grow with the wheel speeds within a frame. The 4x4 truck
// coasts (h = 0) down a grade of tan α = 0.99 from 108 km/h in frames of 1 s: its four idle
// motors lose 18.8 kW at the start and about 28 kW a second later. Limits by hand from
// docs/model.md §8: the charge above soc_min over the frame, times √η_rt.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

constexpr double kCapacity_j = 0.01 * 3.6e6;  // 0.01 kWh
constexpr double kSocInitial = 0.6056, kSocMin = 0.05;

// The truck with a battery section, coasting downhill in frames of `frame_s`.
sim::Scenario coasting_truck(const std::string& name, const std::string& battery,
                             const std::string& frame_s) {
  const fs::path d = test::scratch("battery-overload-" + name);
  test::write_text(d / "v.yaml",
                   test::read_text(fs::path(IWDSIM_SOURCE_DIR) / "vehicles/truck-4x4.yaml") +
                       "cooling: { enabled: false }\nbattery:\n" + battery);
  test::write_text(d / "s.yaml",
                   "vehicle: v.yaml\nroute: { constant: { length_m: 5000, grade: -0.99 } }\n"
                   "driver: { type: open_loop, h: [[0, 0]] }\ninitial: { speed_kmh: 108 }\n"
                   "solver: { frame_s: " +
                       frame_s + " }\noutput: { rate_hz: 0 }\nstop: { time_s: 5 }\n");
  return io::load_scenario(d / "s.yaml", {});
}

const std::string kSmallBattery =
    "  capacity_kwh: 0.01\n  soc_initial: 0.6056\n  soc_min: 0.05\n"
    "  max_discharge_power_kw: 160\n  max_charge_power_kw: 160\n";

void run_to_end(sim::Session& s) {
  while (!s.done()) s.step();
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(BatteryOverload, AFrameBeyondTheChargeLeftStopsAsOverloaded) {
  sim::HandlingMaps maps;
  sim::Session session(coasting_truck("charge-left", kSmallBattery, "1.0"), maps);
  run_to_end(session);
  // The first frame's limit: 20 001.6 J above soc_min over 1 s, at √0.97 to the terminal.
  const double limit_w = std::sqrt(0.97) * kCapacity_j * (kSocInitial - kSocMin);  // 19 699.5 W
  const double drawn_j = session.state().battery_j(core::kEDischarged);
  std::printf("frame limit %.1f W, drawn %.1f J in 1 s, state of charge %.4f\n", limit_w, drawn_j,
              session.state().battery_soc());
  EXPECT_EQ(session.time_s(), 1.0);
  EXPECT_GT(drawn_j, 1.05 * limit_w);  // 22.6 kJ: beyond the limit by more than any rounding
  const std::string& reason = session.stop_reason();
  EXPECT_TRUE(has(reason, "battery overloaded: from t = 0 s to 1 s the terminal gave ")) << reason;
  EXPECT_TRUE(has(reason,
                  "beyond the 19.7 kW that frame allowed (the charge left above "
                  "battery.soc_min = 0.05)"))
      << reason;
  EXPECT_TRUE(has(reason, "a shorter solver.frame_s follows them")) << reason;
}

TEST(BatteryOverload, AFrameBeyondTheDischargeLimitStopsAsOverloaded) {
  // 60 kWh behind a 20 kW limit: 18.8 kW at the start passes the check before the frame.
  sim::HandlingMaps maps;
  sim::Session session(coasting_truck("limit",
                                      "  capacity_kwh: 60\n  max_discharge_power_kw: 20\n"
                                      "  max_charge_power_kw: 160\n",
                                      "1.0"),
                       maps);
  run_to_end(session);
  EXPECT_EQ(session.time_s(), 1.0);
  EXPECT_GT(session.state().battery_j(core::kEDischarged), 1.05 * 20e3);
  const std::string& reason = session.stop_reason();
  EXPECT_TRUE(has(reason,
                  "beyond the 20 kW that frame allowed "
                  "(battery.max_discharge_power_kw = 20)"))
      << reason;
}

TEST(BatteryOverload, ShortFramesFollowTheLossesAndKeepTheStateOfChargeInItsBounds) {
  // The same descent in 10 ms frames: the check before each frame sees the losses grow, and the
  // run ends empty at soc_min, never below it.
  sim::HandlingMaps maps;
  sim::Session session(coasting_truck("short-frames", kSmallBattery, "0.01"), maps);
  run_to_end(session);
  const std::string& reason = session.stop_reason();
  EXPECT_TRUE(has(reason, "battery empty")) << reason;
  EXPECT_GE(session.state().battery_soc(), kSocMin - 1e-9);
  EXPECT_LT(session.time_s(), 1.0);  // 20 kJ at about 19 kW and more
}
