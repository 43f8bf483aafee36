// A person at the controls with an autopilot to hand over to (docs/model.md §7): the handover
// goes through the automatic driver's own rate limits, so the inputs do not jump; the driver's
// description in a run's summary (docs/drive.md) names the device the front end says is in use.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/vehicle_params.hpp"
#include "driver/auto_driver.hpp"
#include "driver/human_driver.hpp"
#include "io/diagnostics.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

struct Drive {
  std::shared_ptr<driver::HumanControls> controls = std::make_shared<driver::HumanControls>();
  std::unique_ptr<sim::Session> session;
  driver::AutoDriverParams params;
};

Drive make_drive() {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road("soil-compacted", ".", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  Drive d;
  sim::Scenario sc;
  sc.vehicle = core::paper_8x8();
  sc.route = road::make_statistical_route(def, 1, 2000.0);
  sc.stop.open_end = true;
  sc.driver.type = sim::DriverKind::kAuto;
  sc.driver.auto_params = driver::auto_driver_preset("average");
  d.params = sc.driver.auto_params;
  auto controls = d.controls;
  sim::HandlingMaps maps;  // the autopilot's, measured for this drive
  d.session = std::make_unique<sim::Session>(
      sc, [&sc, &maps, controls](const core::VehicleModel& m,
                                 const std::shared_ptr<const core::Route>& r) {
        auto a = sim::make_driver(sc, m, r, maps);
        std::unique_ptr<driver::AutoDriver> ap(dynamic_cast<driver::AutoDriver*>(a.release()));
        return std::make_unique<driver::HumanDriver>("test", controls, std::move(ap));
      });
  return d;
}

}  // namespace

// The person holds the accelerator far down and the wheel a little to the left, then hands
// over: the automatic driver's inputs start from the person's and change no faster than its
// pedal and steering rates allow.
TEST(HumanDriver, AutopilotTakesOverFromThePersonsInputsWithoutAJump) {
  Drive d = make_drive();
  sim::Session& s = *d.session;
  d.controls->input.motor_command = 0.9;
  d.controls->input.steer_wheel_rad = 0.5;
  while (s.time_s() < 8.0 - 1e-9) s.step();
  const core::DriverInput before = s.last_input();
  EXPECT_DOUBLE_EQ(before.motor_command, 0.9);
  EXPECT_DOUBLE_EQ(before.steer_wheel_rad, 0.5);
  d.controls->autopilot = true;
  const double dt = s.scenario().solver.frame_s;
  core::DriverInput prev = before;
  double max_dh = 0.0, max_dsteer = 0.0, moved_h = 0.0;
  for (int k = 0; k < 300; ++k) {
    s.step();
    const core::DriverInput in = s.last_input();
    max_dh = std::max({max_dh, std::fabs(in.motor_command - prev.motor_command),
                       std::fabs(in.brake - prev.brake)});
    max_dsteer = std::max(max_dsteer, std::fabs(in.steer_wheel_rad - prev.steer_wheel_rad));
    moved_h = std::max(moved_h, std::fabs(in.motor_command - before.motor_command));
    prev = in;
  }
  std::printf(
      "largest change per frame after the handover: h %.4f (limit %.4f), steering %.4f rad"
      " (limit %.4f)\n",
      max_dh, d.params.pedal_rate_per_s * dt, max_dsteer, d.params.steer_rate_radps * dt);
  EXPECT_LE(max_dh, d.params.pedal_rate_per_s * dt + 1e-12);
  EXPECT_LE(max_dsteer, d.params.steer_rate_radps * dt + 1e-12);
  EXPECT_GT(moved_h, 0.05);  // it does drive: its own choice differs from the person's
  const auto& human = dynamic_cast<const driver::HumanDriver&>(s.driver());
  EXPECT_TRUE(human.autopilot_active());
  // Handed back: the person's controls again, exactly.
  d.controls->autopilot = false;
  d.controls->input.motor_command = 0.2;
  d.controls->input.steer_wheel_rad = 0.0;
  s.step();
  EXPECT_DOUBLE_EQ(s.last_input().motor_command, 0.2);
  EXPECT_FALSE(dynamic_cast<const driver::HumanDriver&>(s.driver()).autopilot_active());
}

TEST(HumanDriver, DescriptionNamesTheDeviceTheFrontEndReports) {
  auto controls = std::make_shared<driver::HumanControls>();
  const driver::HumanDriver d("wheel", controls, nullptr);
  EXPECT_EQ(d.describe(), "human (wheel)");
  controls->device = "wheel: Thrustmaster T300RS";
  EXPECT_EQ(d.describe(), "human (wheel: Thrustmaster T300RS)");
  EXPECT_EQ(d.clone()->describe(), "human (wheel: Thrustmaster T300RS)");  // a restored copy
  controls->device = "keyboard";  // the wheel was unplugged: the keyboard drove at the end
  EXPECT_EQ(d.describe(), "human (keyboard)");
}
