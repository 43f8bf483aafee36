// A drive whose losses at zero torque pass the frame's discharge limit holds it by generating
// (docs/model.md §8, "Holding the limit when even zero torque passes it"): the torque factor is
// 0, and the motors' iron, windage and fixed losses grow with the wheel speeds within a frame.
// The 4x4 truck coasts (h = 0) down a grade of tan α = 0.99 from 108 km/h in frames of 1 s: its
// four idle motors lose 18.8 kW at the start and about 28 kW a second later. Limits by hand from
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

TEST(BatteryOverload, AFrameBeyondTheChargeLeftIsHeldAndEndsAtSocMin) {
  sim::HandlingMaps maps;
  sim::Session session(coasting_truck("charge-left", kSmallBattery, "1.0"), maps);
  run_to_end(session);
  // The first frame's limit: 20 001.6 J above soc_min over 1 s, at √0.97 to the terminal.
  const double limit_w = std::sqrt(0.97) * kCapacity_j * (kSocInitial - kSocMin);  // 19 699.5 W
  const double drawn_j = session.state().battery_j(core::kEDischarged);
  const double soc = session.state().battery_soc();
  std::printf("frame limit %.1f W, drawn %.4f J in %g s, state of charge %.12f (soc_min %.2f)\n",
              limit_w, drawn_j, session.time_s(), soc, kSocMin);
  EXPECT_EQ(session.time_s(), 1.0);
  EXPECT_LE(drawn_j, limit_w * (1.0 + 1e-9));  // held: the losses of 28 kW are not drawn
  EXPECT_GT(drawn_j, 0.97 * limit_w);          // at the limit for most of the frame
  EXPECT_GE(soc, kSocMin - 1e-9);
  // The wheels paid the rest: the drives generated (their mechanical power is negative).
  EXPECT_GT(session.state().energy_j(core::kEMotorRegen), 0.0);
  const std::string& reason = session.stop_reason();
  EXPECT_TRUE(has(reason, "battery")) << reason;  // empty, or the next frame's demand overloads
}

TEST(BatteryOverload, AFrameBeyondTheDischargeLimitIsHeld) {
  // 60 kWh behind a 20 kW limit: 18.8 kW at the start passes the check before the frame; the
  // losses' growth past 20 kW within it is paid by the wheels, and the next frame's check (about
  // 28 kW at zero torque) stops the run as overloaded.
  sim::HandlingMaps maps;
  sim::Session session(coasting_truck("limit",
                                      "  capacity_kwh: 60\n  max_discharge_power_kw: 20\n"
                                      "  max_charge_power_kw: 160\n",
                                      "1.0"),
                       maps);
  run_to_end(session);
  const double drawn_j = session.state().battery_j(core::kEDischarged);
  std::printf("20 kW limit: drawn %.4f J in %g s\n", drawn_j, session.time_s());
  EXPECT_EQ(session.time_s(), 1.0);
  EXPECT_LE(drawn_j, 20e3 * (1.0 + 1e-9));
  EXPECT_GT(drawn_j, 0.95 * 20e3);
  const std::string& reason = session.stop_reason();
  EXPECT_TRUE(has(reason,
                  "battery overloaded: the auxiliary load and the motors' losses at zero "
                  "torque need "))
      << reason;
  EXPECT_TRUE(has(reason, "beyond battery.max_discharge_power_kw = 20")) << reason;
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
