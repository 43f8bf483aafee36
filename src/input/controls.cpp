// Pedal and steering law from normalised controls to the core's DriverInput (docs/input.md).
#include "input/controls.hpp"

#include <algorithm>
#include <cmath>

namespace iwdsim::input {

namespace {

/// x clipped to [lo, hi]; NaN gives 0 (a device that reports garbage must not drive).
double clip(double x, double lo, double hi) {
  if (std::isnan(x)) return 0.0;
  return std::clamp(x, lo, hi);
}

/// A usable steering range: positive and finite, else 0 (no steering rather than NaN).
double usable_range(double r) {
  return std::isfinite(r) && r > 0.0 ? r : 0.0;
}

/// A usable regenerative share of the brake pedal: in (0, 1], else the default.
double usable_share(double s) {
  return std::isfinite(s) && s > 0.0 && s <= 1.0 ? s : PedalMap{}.regen_share;
}

}  // namespace

std::string_view action_name(Action a) {
  switch (a) {
    case Action::kAutopilot:
      return "autopilot";
    case Action::kPause:
      return "pause";
    case Action::kRewind:
      return "rewind";
    case Action::kRestart:
      return "restart";
    case Action::kCamera:
      return "camera";
    case Action::kQuit:
      return "quit";
  }
  return "?";
}

double steering_wheel_range_rad(const core::SteeringGeometry& g) {
  const auto i = static_cast<std::size_t>(g.first_steered);
  if (i >= g.max_steer_rad.size()) return 0.0;
  return g.ratio * g.max_steer_rad[i];
}

core::DriverInput to_driver_input(const Controls& c, const PedalMap& pedals,
                                  double vehicle_steer_max_rad) {
  core::DriverInput in;
  const double a = clip(c.throttle, 0.0, 1.0), b = clip(c.brake, 0.0, 1.0);
  const double share = usable_share(pedals.regen_share);
  if (b > 0.0) {
    in.motor_command = -std::min(1.0, b / share);
    in.brake = share < 1.0 ? std::max(0.0, (b - share) / (1.0 - share)) : 0.0;
  } else {
    in.motor_command = a;
    in.brake = 0.0;
  }
  const double range = usable_range(vehicle_steer_max_rad);
  // Controls steer positive to the right; the core's steering-wheel angle is positive left.
  if (c.is_angle)
    in.steer_wheel_rad = -clip(c.steer, -range, range);
  else
    in.steer_wheel_rad = -clip(c.steer, -1.0, 1.0) * range;
  if (in.steer_wheel_rad == 0.0) in.steer_wheel_rad = 0.0;  // no −0 in recorded inputs
  return in;
}

Controls from_driver_input(const core::DriverInput& in, const PedalMap& pedals,
                           double vehicle_steer_max_rad) {
  Controls c;
  const double share = usable_share(pedals.regen_share);
  const double h = clip(in.motor_command, -1.0, 1.0), brake = clip(in.brake, 0.0, 1.0);
  if (brake > 0.0)
    c.brake = share + brake * (1.0 - share);
  else if (h < 0.0)
    c.brake = -h * share;
  else
    c.throttle = h;
  const double range = usable_range(vehicle_steer_max_rad);
  c.steer = range > 0.0 ? clip(-in.steer_wheel_rad / range, -1.0, 1.0) : 0.0;
  if (c.steer == 0.0) c.steer = 0.0;
  return c;
}

}  // namespace iwdsim::input
