// A person at the controls, with an autopilot to hand over to (docs/model.md §7).
#include "driver/human_driver.hpp"

#include <algorithm>

namespace iwdsim::driver {

HumanDriver::HumanDriver(std::string device, std::shared_ptr<const HumanControls> controls,
                         std::unique_ptr<AutoDriver> autopilot)
    : device_(std::move(device)), controls_(std::move(controls)), autopilot_(std::move(autopilot)) {
  if (!controls_) throw std::invalid_argument("HumanDriver: needs the controls it reads");
}

HumanDriver::HumanDriver(const HumanDriver& o)
    : core::Driver(o),
      device_(o.device_),
      controls_(o.controls_),
      autopilot_(o.autopilot_ ? std::make_unique<AutoDriver>(*o.autopilot_) : nullptr),
      auto_active_(o.auto_active_),
      last_(o.last_) {}

core::DriverInput HumanDriver::command(const core::Observation& obs) {
  const bool want_auto = controls_->autopilot && autopilot_;
  if (autopilot_) {
    // Taking over: from what the controls do now, through the driver's own rate limits.
    if (want_auto && !auto_active_) autopilot_->take_controls(last_);
    const core::DriverInput a = autopilot_->command(obs);  // follows the drive all along
    if (want_auto) {
      auto_active_ = true;
      return last_ = a;
    }
  }
  auto_active_ = false;
  core::DriverInput in = controls_->input;
  in.motor_command = std::clamp(in.motor_command, -1.0, 1.0);
  in.brake = std::clamp(in.brake, 0.0, 1.0);
  return last_ = in;
}

}  // namespace iwdsim::driver
