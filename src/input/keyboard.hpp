// Keyboard driving (docs/input.md, Keyboard): keys that are only up or down become a steering
// angle that builds up while a key is held and pedals that ramp, stepped once per physics frame.
// Pure logic; the SDL key events are turned into KeyState by the DeviceManager.
#pragma once

#include "input/controls.hpp"

namespace iwdsim::input {

/// Rates of the keyboard model; steer is normalised (1 = full lock), pedals ∈ [0, 1].
struct KeyboardParams {
  /// Build-up of the steer while a steering key is held [1/s]: full lock after 1/rate = 1 s.
  double steer_rate_per_s = 1.0;
  /// Back towards the centre when no steering key is held, and while the opposite key is held
  /// until the centre is passed [1/s]: from full lock to the centre in 0.4 s.
  double steer_return_rate_per_s = 2.5;
  double throttle_rise_per_s = 2.0;  ///< accelerator while its key is held [1/s]: full in 0.5 s
  double throttle_fall_per_s = 4.0;  ///< accelerator after its key is let go [1/s]
  double brake_rise_per_s = 2.0;     ///< brake pedal while its key is held [1/s]
  double brake_fall_per_s = 4.0;     ///< brake pedal after its key is let go [1/s]
};

/// Which driving keys are down.
struct KeyState {
  bool left = false, right = false, throttle = false, brake = false;
};

/// Steering and pedals from keys. steer ∈ [−1, 1], +1 full right lock (Controls convention).
class KeyboardModel {
 public:
  /// Throws std::invalid_argument unless every rate is positive and finite.
  explicit KeyboardModel(KeyboardParams p = {});

  /// Advances the model by dt_s [s] with `keys` held throughout (dt_s ≤ 0 changes nothing).
  /// Both steering keys together count as neither.
  void step(const KeyState& keys, double dt_s);
  /// Starts from the given normalised position (clipped), e.g. from_driver_input of the
  /// autopilot's last input, so that taking over does not jump.
  void seed(double steer, double throttle, double brake);
  void seed(const Controls& c) { seed(c.steer, c.throttle, c.brake); }

  double steer() const { return steer_; }
  double throttle() const { return throttle_; }
  double brake() const { return brake_; }
  /// The model's state as Controls (is_angle false, no actions).
  Controls controls() const;
  const KeyboardParams& params() const { return p_; }

 private:
  KeyboardParams p_;
  double steer_ = 0.0, throttle_ = 0.0, brake_ = 0.0;
};

}  // namespace iwdsim::input
