// Virtual joysticks (SDL_JoystickAttachVirtualEx) that the normal joystick and game-controller
// APIs read like hardware: for tests and `iwdsim devices --virtual`, so that nothing needs a
// device plugged in.
#pragma once

#include <SDL.h>

#include <string>

namespace iwdsim::input {

/// One attached virtual device, detached when destroyed. SDL's joystick subsystem must be
/// initialised. Values set here are seen by readers after the next event pump.
class VirtualDevice {
 public:
  /// A steering wheel (SDL_JOYSTICK_TYPE_WHEEL) with the generic map's layout: axis 0 steering,
  /// 1 throttle, 2 brake; buttons 0–5 the actions. All axes start at 0.
  static VirtualDevice wheel(int axes = 3, int buttons = 8, int hats = 1,
                             const std::string& name = "iwdsim virtual wheel");
  /// A game controller (SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL generates its mapping): axes and
  /// buttons numbered as SDL_GameControllerAxis / SDL_GameControllerButton.
  static VirtualDevice gamepad(const std::string& name = "iwdsim virtual gamepad");

  VirtualDevice(VirtualDevice&& o) noexcept;
  VirtualDevice& operator=(VirtualDevice&& o) noexcept;
  VirtualDevice(const VirtualDevice&) = delete;
  VirtualDevice& operator=(const VirtualDevice&) = delete;
  ~VirtualDevice();

  void set_axis(int axis, Sint16 raw);
  void set_button(int button, bool down);
  void set_hat(int hat, Uint8 value);
  /// A game controller's trigger to `value` ∈ [0, 32767] as the game-controller API reports it.
  /// SDL maps a virtual trigger's raw −32768 … 32767 onto 0 … 32767 in integers, rounding down:
  /// raw = 2·value − 32767 reads back exactly `value` (measured for every value with SDL 2.26.5;
  /// 2·value − 32768 reads one low for every value above 0).
  void set_trigger(SDL_GameControllerAxis trigger, int value);

  SDL_JoystickID instance_id() const { return instance_; }
  /// The device's current joystick index (indices move when other devices go), −1 if detached.
  int device_index() const;
  /// Unplugs it now (SDL_JOYDEVICEREMOVED follows).
  void detach();

 private:
  explicit VirtualDevice(int index);
  SDL_Joystick* joystick_ = nullptr;
  SDL_JoystickID instance_ = -1;
};

}  // namespace iwdsim::input
