// Input devices through SDL (docs/input.md): the keyboard always, a gamepad through the
// game-controller API, a steering wheel (or any other joystick) through the joystick API and an
// input map; hot-plugging; one Controls sample per physics frame.
#pragma once

#include <SDL.h>

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "input/controls.hpp"
#include "input/force_feedback.hpp"
#include "input/input_map.hpp"
#include "input/keyboard.hpp"

namespace iwdsim::input {

/// What the person drives with (`--input keyboard|gamepad|wheel`).
enum class DeviceKind { kKeyboard, kGamepad, kWheel };
std::string_view device_kind_name(DeviceKind k);
/// "keyboard", "gamepad" or "wheel"; anything else throws io::InputError (file "--input") whose
/// allowed text lists the names and points at `iwdsim devices` (the command line exits with 2).
DeviceKind parse_device_kind(const std::string& name);

/// Sets the SDL hints the input layer needs; call before SDL_Init when initialising SDL yourself.
/// Joystick events are read without window focus (SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS):
/// without it SDL drops the joystick's changes whenever the window is not focused.
void set_sdl_input_hints();

/// SDL's input subsystems for as long as it lives: the hints, then joystick, game controller and
/// events (required, else std::runtime_error) and haptic (where it initialises). No video.
class SdlInput {
 public:
  SdlInput();
  ~SdlInput();
  SdlInput(const SdlInput&) = delete;
  SdlInput& operator=(const SdlInput&) = delete;
  bool haptic() const { return haptic_; }

 private:
  bool haptic_ = false;
};

/// The gamepad (SDL game-controller standard layout): left stick X steers, right trigger is the
/// accelerator, left trigger the brake.
struct GamepadParams {
  double steer_dead_zone = 0.10;    ///< share of the stick's half travel read as centre [0, 0.5)
  double trigger_dead_zone = 0.02;  ///< share of a trigger's travel read as released [0, 0.5)
  /// Button per Action (SDL_GameControllerButton); SDL_CONTROLLER_BUTTON_INVALID: none.
  std::array<SDL_GameControllerButton, kActionCount> buttons{
      SDL_CONTROLLER_BUTTON_Y,              // autopilot
      SDL_CONTROLLER_BUTTON_START,          // pause
      SDL_CONTROLLER_BUTTON_LEFTSHOULDER,   // rewind
      SDL_CONTROLLER_BUTTON_BACK,           // restart
      SDL_CONTROLLER_BUTTON_RIGHTSHOULDER,  // camera
      SDL_CONTROLLER_BUTTON_INVALID,        // quit: the keyboard's Escape or the window
  };
};

/// How the DeviceManager reads the devices.
struct DeviceOptions {
  DeviceKind kind = DeviceKind::kKeyboard;
  InputMap wheel_map = generic_wheel_map();  ///< how a wheel or other joystick is read
  /// Part of the device's name (case-insensitive) that picks one among several; "" takes the
  /// wheel map's `device` for a wheel, and if that is empty too, the first suitable device.
  std::string device_name;
  KeyboardParams keyboard;
  GamepadParams gamepad;
  ForceFeedbackParams force_feedback;
};

/// Something the person should be told (the window shows it, a terminal prints it).
struct Notice {
  enum class Kind { kConnected, kDisconnected, kNotFound, kRejected };
  Kind kind;
  std::string text;
};

/// Whether device `index` (SDL joystick index) would be driven by `kind` with this name filter:
/// a gamepad is a device with a game-controller mapping that SDL does not call a wheel; a wheel is
/// a device SDL calls a wheel or any joystick without a game-controller mapping. A non-empty
/// filter that matches the name takes any joystick for `wheel`.
bool device_suits(DeviceKind kind, int index, const std::string& name_filter);

/// Owns the open devices. The caller runs the SDL event loop, passes every event to
/// handle_event, and calls sample once per physics frame. SDL's input subsystems must be
/// initialised (SdlInput, or SDL_Init after set_sdl_input_hints) for as long as it lives.
class DeviceManager {
 public:
  /// Opens the first suitable device of options.kind, if any; otherwise the keyboard drives and a
  /// kNotFound notice says so, and the device is taken when it is plugged in. Throws
  /// io::InputError when the wheel map names an axis or button the device found does not have.
  explicit DeviceManager(DeviceOptions options);
  ~DeviceManager();
  DeviceManager(const DeviceManager&) = delete;
  DeviceManager& operator=(const DeviceManager&) = delete;

  /// Every SDL event of the frame: keys, buttons (for pressed edges), devices added and removed
  /// (a device that does not fit the map when plugged in is refused with a kRejected notice).
  void handle_event(const SDL_Event& e);
  /// The controls for the next physics frame of dt_s [s] (the keyboard model advances by dt_s).
  /// Joystick values are as of the last event pump (SDL_PollEvent / SDL_PumpEvents).
  Controls sample(double dt_s);
  /// Starts the keyboard model from an input (taking over from the autopilot without a jump;
  /// a gamepad or wheel is where the person holds it and needs no seed).
  void seed(const core::DriverInput& in, const PedalMap& pedals, double vehicle_steer_max_rad);

  DeviceKind requested() const { return options_.kind; }
  /// What drives now: the requested kind, or the keyboard while that device is absent.
  DeviceKind active() const;
  /// "keyboard" or the device's name.
  std::string active_name() const;
  /// What drives now as a run's summary names it: "keyboard", or the kind and SDL's name of the
  /// device, e.g. "wheel: Thrustmaster T300RS".
  std::string active_label() const;
  /// The wheel's force feedback, a NullForceFeedback for every other device or without haptics.
  ForceFeedback& force_feedback() { return *force_feedback_; }
  /// Notices since the last call, oldest first.
  std::vector<Notice> take_notices();

 private:
  void open_first();
  bool open(int index);
  void close();
  void notice(Notice::Kind kind, std::string text);
  void set_action_pressed(int action);

  DeviceOptions options_;
  std::string filter_;
  KeyboardModel keyboard_;
  SDL_Joystick* joystick_ = nullptr;
  SDL_GameController* controller_ = nullptr;
  SDL_JoystickID instance_ = -1;
  std::string name_;
  std::unique_ptr<ForceFeedback> force_feedback_;
  std::vector<Notice> notices_;
  bool constructing_ = true;

  // Keys held, from events (SDL_GetKeyboardState does not see pushed events, and needs a window).
  KeyState keys_;
  std::array<bool, kActionCount> key_actions_held_{};
  std::array<bool, kActionCount> pending_pressed_{};
  std::array<bool, kActionCount> last_held_{};
};

}  // namespace iwdsim::input
