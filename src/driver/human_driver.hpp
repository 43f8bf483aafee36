// A person at the controls (docs/model.md §7): the front end (the window) sets what the
// person does once per frame; the driver hands it to the session. A key can hand the controls
// to the automatic driver and back mid-drive: the automatic driver follows the drive all along
// (its observers and delays stay current), and takes over from the person's present input, so
// nothing jumps.
#pragma once

#include <memory>
#include <string>

#include "core/driver.hpp"
#include "driver/auto_driver.hpp"

namespace iwdsim::driver {

/// What the person does now; written by the front end before each frame.
struct HumanControls {
  core::DriverInput input;  ///< from the person's device
  bool autopilot = false;   ///< the automatic driver has the controls
  /// The device in use as the front end names it (e.g. "wheel: Thrustmaster T300RS"); when
  /// set, the driver's description names it instead of the device it was made with.
  std::string device;
};

class HumanDriver final : public core::Driver {
 public:
  /// `device` names what the person uses ("keyboard", a wheel's name); `controls` is shared with
  /// the front end; `autopilot` may be null (then the autopilot key does nothing).
  HumanDriver(std::string device, std::shared_ptr<const HumanControls> controls,
              std::unique_ptr<AutoDriver> autopilot);
  HumanDriver(const HumanDriver& other);

  core::DriverInput command(const core::Observation& obs) override;
  /// "human (DEVICE)": the controls' device when the front end set it, else the constructor's.
  std::string describe() const override {
    return "human (" + (controls_->device.empty() ? device_ : controls_->device) + ")";
  }
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<HumanDriver>(*this);
  }
  /// True when the last command came from the automatic driver.
  bool autopilot_active() const { return auto_active_; }
  bool has_autopilot() const { return autopilot_ != nullptr; }
  const std::string& device() const { return device_; }

 private:
  std::string device_;
  std::shared_ptr<const HumanControls> controls_;
  std::unique_ptr<AutoDriver> autopilot_;
  bool auto_active_ = false;
  core::DriverInput last_{};  // applied in the last frame
};

}  // namespace iwdsim::driver
