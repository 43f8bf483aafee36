// Normalised controls of a person at the wheel, and the pedal and steering law that turns them
// into the core's DriverInput once per physics frame (docs/input.md). No SDL here.
#pragma once

#include <array>
#include <string_view>

#include "core/steering.hpp"
#include "core/vehicle_model.hpp"

namespace iwdsim::input {

/// What a person can ask of the simulator besides driving.
enum class Action : int { kAutopilot = 0, kPause, kRewind, kRestart, kCamera, kQuit };
inline constexpr int kActionCount = 6;
/// Names as in input-map files and docs: "autopilot", "pause", "rewind", "restart", "camera",
/// "quit".
std::string_view action_name(Action a);

/// The controls as sampled once per physics frame, whatever the device.
struct Controls {
  /// Steering. Normalised (is_angle false: keyboard, gamepad, a joystick without a lock angle):
  /// −1 full left lock … +1 full right lock of the vehicle. A steering wheel (is_angle true): the
  /// wheel's angle [rad], positive clockwise (to the right), as the device's sign convention is;
  /// to_driver_input turns both into the core's positive-left angle.
  double steer = 0.0;
  double throttle = 0.0;  ///< accelerator pedal ∈ [0, 1]
  double brake = 0.0;     ///< brake pedal ∈ [0, 1] (regenerative first, then friction)
  bool is_angle = false;  ///< steer is an absolute steering-wheel angle [rad]
  std::array<bool, kActionCount> held{};     ///< action buttons down now
  std::array<bool, kActionCount> pressed{};  ///< pressed at least once since the last sample
  bool is_held(Action a) const { return held[static_cast<int>(a)]; }
  bool was_pressed(Action a) const { return pressed[static_cast<int>(a)]; }
};

/// The pedal law (docs/input.md, Pedals). With accelerator a and brake pedal b, both ∈ [0, 1]:
///   b > 0 (the brake wins over the accelerator):
///     h = −min(1, b / regen_share),  brake = max(0, (b − regen_share) / (1 − regen_share))
///   b = 0:  h = a,  brake = 0.
/// The first regen_share of the brake pedal's travel brakes with the motors alone (recovering
/// energy), reaching full regeneration h = −1 there; the rest blends in the friction brakes up to
/// full friction braking at b = 1, with full regeneration still asked for.
struct PedalMap {
  double regen_share = 0.6;  ///< b_regen: brake-pedal travel braked by the motors alone, (0, 1]
};

/// The vehicle's steering-wheel range [rad]: the largest |δ_sw| that still turns the first steered
/// axle, = steering ratio × that axle's largest mean road-wheel angle (docs/model.md §1.2).
double steering_wheel_range_rad(const core::SteeringGeometry& g);

/// One frame's DriverInput from the controls: the pedal law of PedalMap; a normalised steer times
/// `vehicle_steer_max_rad` (steering_wheel_range_rad), or a steering wheel's angle taken 1:1 as
/// the vehicle's steering-wheel angle and clipped to ±vehicle_steer_max_rad. Inputs outside their
/// ranges are clipped; NaN counts as 0.
core::DriverInput to_driver_input(const Controls& c, const PedalMap& pedals,
                                  double vehicle_steer_max_rad);

/// The normalised controls that give `in` through to_driver_input (the inverse of the pedal law,
/// steer normalised): where a keyboard starts when a person takes over from the autopilot.
Controls from_driver_input(const core::DriverInput& in, const PedalMap& pedals,
                           double vehicle_steer_max_rad);

}  // namespace iwdsim::input
