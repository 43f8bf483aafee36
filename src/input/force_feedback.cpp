// Force feedback through SDL's haptic API: constant force plus spring and damper centring
// (docs/input.md, Force feedback).
#include "input/force_feedback.hpp"

#include <SDL.h>

#include <algorithm>
#include <cmath>

namespace iwdsim::input {

std::int16_t constant_level(double steering_torque_nm, const ForceFeedbackParams& p) {
  if (!(p.full_scale_torque_nm > 0.0) || !std::isfinite(p.full_scale_torque_nm)) return 0;
  const double gain = std::isfinite(p.gain) ? std::clamp(p.gain, 0.0, 1.0) : 0.0;
  const double x = gain * steering_torque_nm / p.full_scale_torque_nm;
  if (std::isnan(x)) return 0;
  const double level = std::round(std::clamp(x, -1.0, 1.0) * 32767.0);
  return static_cast<std::int16_t>(p.invert ? -level : level);
}

std::int16_t condition_coefficient(double share) {
  if (std::isnan(share)) return 0;
  return static_cast<std::int16_t>(std::round(std::clamp(share, 0.0, 1.0) * 32767.0));
}

namespace {

class SdlForceFeedback final : public ForceFeedback {
 public:
  SdlForceFeedback(SDL_Haptic* haptic, const ForceFeedbackParams& p) : haptic_(haptic), p_(p) {}
  SdlForceFeedback(const SdlForceFeedback&) = delete;
  SdlForceFeedback& operator=(const SdlForceFeedback&) = delete;
  ~SdlForceFeedback() override {
    SDL_HapticStopAll(haptic_);
    for (int id : {constant_, spring_, damper_})
      if (id >= 0) SDL_HapticDestroyEffect(haptic_, id);
    SDL_HapticClose(haptic_);
  }

  /// Creates and starts the effects; false (and why) when the constant force cannot run.
  bool start(std::string* why) {
    const unsigned int supported = SDL_HapticQuery(haptic_);
    if (!(supported & SDL_HAPTIC_CONSTANT)) {
      if (why) *why = "the device has no constant-force effect";
      return false;
    }
    if (supported & SDL_HAPTIC_GAIN) SDL_HapticSetGain(haptic_, 100);  // our gain is in the level
    if (supported & SDL_HAPTIC_AUTOCENTER) SDL_HapticSetAutocenter(haptic_, 0);

    SDL_zero(constant_effect_);
    SDL_HapticConstant& c = constant_effect_.constant;
    c.type = SDL_HAPTIC_CONSTANT;
    c.direction.type = SDL_HAPTIC_CARTESIAN;
    c.direction.dir[0] = 1;  // along the steering axis; the level's sign gives the side
    c.length = SDL_HAPTIC_INFINITY;
    c.level = 0;
    constant_ = SDL_HapticNewEffect(haptic_, &constant_effect_);
    if (constant_ < 0 || SDL_HapticRunEffect(haptic_, constant_, 1) != 0) {
      if (why) *why = std::string("the constant force does not start: ") + SDL_GetError();
      return false;
    }
    parts_ = "constant force";
    spring_ = start_condition(supported, SDL_HAPTIC_SPRING, p_.spring, "spring");
    damper_ = start_condition(supported, SDL_HAPTIC_DAMPER, p_.damper, "damper");
    return true;
  }

  void set_torque(double steering_torque_nm) override {
    const std::int16_t level = constant_level(steering_torque_nm, p_);
    if (level == constant_effect_.constant.level) return;  // nothing new to send over USB
    constant_effect_.constant.level = level;
    SDL_HapticUpdateEffect(haptic_, constant_, &constant_effect_);
  }
  bool available() const override { return true; }
  std::string description() const override { return parts_; }

 private:
  /// A centring condition effect (spring or damper) if the device has it and share > 0; its id or
  /// −1. Failing here leaves the constant force running.
  int start_condition(unsigned int supported, unsigned int type, double share, const char* name) {
    if (!(supported & type) || !(share > 0.0)) return -1;
    SDL_HapticEffect e;
    SDL_zero(e);
    SDL_HapticCondition& c = e.condition;
    c.type = static_cast<Uint16>(type);
    c.direction.type = SDL_HAPTIC_CARTESIAN;
    c.direction.dir[0] = 1;
    c.length = SDL_HAPTIC_INFINITY;
    c.right_sat[0] = c.left_sat[0] = 0xFFFF;
    c.right_coeff[0] = c.left_coeff[0] = condition_coefficient(share);
    const int id = SDL_HapticNewEffect(haptic_, &e);
    if (id < 0) return -1;
    if (SDL_HapticRunEffect(haptic_, id, 1) != 0) {
      SDL_HapticDestroyEffect(haptic_, id);
      return -1;
    }
    parts_ += std::string(", ") + name;
    return id;
  }

  SDL_Haptic* haptic_;
  ForceFeedbackParams p_;
  SDL_HapticEffect constant_effect_{};
  int constant_ = -1, spring_ = -1, damper_ = -1;
  std::string parts_;
};

}  // namespace

std::unique_ptr<ForceFeedback> open_force_feedback(SDL_Joystick* joystick,
                                                   const ForceFeedbackParams& p, std::string* why) {
  auto none = [&](std::string reason) -> std::unique_ptr<ForceFeedback> {
    if (why) *why = std::move(reason);
    return std::make_unique<NullForceFeedback>();
  };
  if (!joystick) return none("no joystick");
  if (!SDL_WasInit(SDL_INIT_HAPTIC)) return none("SDL's haptic subsystem is not initialised");
  if (SDL_JoystickIsHaptic(joystick) != SDL_TRUE) return none("the device has no force feedback");
  SDL_Haptic* haptic = SDL_HapticOpenFromJoystick(joystick);
  if (!haptic) return none(std::string("the haptic device does not open: ") + SDL_GetError());
  auto ff = std::make_unique<SdlForceFeedback>(haptic, p);
  std::string reason;
  if (!ff->start(&reason)) return none(reason);  // ff's destructor closes the device
  return ff;
}

}  // namespace iwdsim::input
