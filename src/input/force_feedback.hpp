// Force feedback on the steering wheel (docs/input.md, Force feedback): a torque [N·m] per physics
// frame, scaled to the device's ±32767 constant force; an SDL haptic implementation, a null one
// for devices without it and a fake that records what it was sent, for tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

// SDL's own declaration (SDL_joystick.h), so that this header needs no SDL include.
struct _SDL_Joystick;
typedef struct _SDL_Joystick SDL_Joystick;

namespace iwdsim::input {

/// How a steering torque becomes a device force.
struct ForceFeedbackParams {
  /// Steering-wheel torque [N·m] that gives the device's full constant force (level ±32767);
  /// larger torques are clipped there.
  double full_scale_torque_nm = 10.0;
  double gain = 1.0;     ///< overall strength ∈ [0, 1], applied to the constant force
  double spring = 0.3;   ///< centring spring ∈ [0, 1] of the device's strongest (0: none)
  double damper = 0.15;  ///< damping ∈ [0, 1] of the device's strongest (0: none)
  /// Flip the sign, for a device that turns the wheel the wrong way (positive torque must turn the
  /// wheel to the left, counter-clockwise).
  bool invert = false;
};

/// The constant-force level for a torque: round(clamp(gain · torque / full_scale, −1, 1) · 32767),
/// negated when invert is set; NaN or a non-positive full scale give 0. SDL's cartesian direction
/// (1, 0, 0) is "force from the east", so a positive level pushes the rim to the left.
std::int16_t constant_level(double steering_torque_nm, const ForceFeedbackParams& p);
/// A condition effect's coefficient (spring, damper) for a share ∈ [0, 1]: round(share · 32767).
std::int16_t condition_coefficient(double share);

/// What the simulation sends to the steering wheel once per physics frame.
class ForceFeedback {
 public:
  virtual ~ForceFeedback() = default;
  /// Torque to feel at the steering wheel [N·m], positive turning it left (counter-clockwise),
  /// the sign of the core's steering-wheel angle.
  virtual void set_torque(double steering_torque_nm) = 0;
  /// Whether anything reaches a device.
  virtual bool available() const = 0;
  /// One line for messages, e.g. "constant force, spring, damper" or "none".
  virtual std::string description() const = 0;
};

/// For devices without force feedback: does nothing.
class NullForceFeedback final : public ForceFeedback {
 public:
  void set_torque(double) override {}
  bool available() const override { return false; }
  std::string description() const override { return "none"; }
};

/// For tests: records every torque it was sent and the level a device would have got.
class FakeForceFeedback final : public ForceFeedback {
 public:
  explicit FakeForceFeedback(ForceFeedbackParams p = {}) : p_(p) {}
  void set_torque(double steering_torque_nm) override {
    torques_nm.push_back(steering_torque_nm);
    levels.push_back(constant_level(steering_torque_nm, p_));
  }
  bool available() const override { return true; }
  std::string description() const override { return "fake (records values)"; }

  std::vector<double> torques_nm;    ///< every value sent, in order [N·m]
  std::vector<std::int16_t> levels;  ///< the matching constant-force levels

 private:
  ForceFeedbackParams p_;
};

/// The joystick's force feedback through SDL's haptic API: an endless constant force updated by
/// set_torque (only when its level changes), plus spring and damper centring where the device has
/// them and the params ask for them; the device's own autocentre is turned off. Returns a
/// NullForceFeedback, and the reason in `why` (when given), for a joystick without haptics, without
/// a constant force, or when SDL's haptic subsystem is not initialised. The joystick must stay
/// open while the result lives.
std::unique_ptr<ForceFeedback> open_force_feedback(SDL_Joystick* joystick,
                                                   const ForceFeedbackParams& p,
                                                   std::string* why = nullptr);

}  // namespace iwdsim::input
