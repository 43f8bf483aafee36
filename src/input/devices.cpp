// Input devices through SDL: selection, hot-plug, sampling (docs/input.md).
#include "input/devices.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "io/diagnostics.hpp"

namespace iwdsim::input {

namespace {

/// Keys of the keyboard (positions on a US layout, so WASD stays WASD on others).
bool is_key(SDL_Scancode s, std::initializer_list<SDL_Scancode> keys) {
  return std::find(keys.begin(), keys.end(), s) != keys.end();
}

/// The action of a key, or −1.
int key_action(SDL_Scancode s) {
  switch (s) {
    case SDL_SCANCODE_TAB:
      return static_cast<int>(Action::kAutopilot);
    case SDL_SCANCODE_SPACE:
    case SDL_SCANCODE_P:
      return static_cast<int>(Action::kPause);
    case SDL_SCANCODE_BACKSPACE:
      return static_cast<int>(Action::kRewind);
    case SDL_SCANCODE_R:
      return static_cast<int>(Action::kRestart);
    case SDL_SCANCODE_C:
      return static_cast<int>(Action::kCamera);
    case SDL_SCANCODE_ESCAPE:
      return static_cast<int>(Action::kQuit);
    default:
      return -1;
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool name_matches(const char* name, const std::string& filter) {
  if (filter.empty()) return true;
  return name && lower(name).find(lower(filter)) != std::string::npos;
}

/// A stick axis ∈ [−1, 1] with a dead zone around the centre.
double stick(Sint16 raw, double dead_zone) {
  const double n = std::clamp(raw / 32767.0, -1.0, 1.0);
  const double m = std::abs(n);
  if (m <= dead_zone) return 0.0;
  return std::copysign((m - dead_zone) / (1.0 - dead_zone), n);
}

/// A trigger (0 … 32767 in the game-controller API) ∈ [0, 1] with a dead zone at rest.
double trigger(Sint16 raw, double dead_zone) {
  const double n = std::clamp(raw / 32767.0, 0.0, 1.0);
  if (n <= dead_zone) return 0.0;
  return (n - dead_zone) / (1.0 - dead_zone);
}

const char* kind_noun(DeviceKind k) {
  return k == DeviceKind::kWheel ? "steering wheel" : "gamepad";
}

}  // namespace

std::string_view device_kind_name(DeviceKind k) {
  switch (k) {
    case DeviceKind::kKeyboard:
      return "keyboard";
    case DeviceKind::kGamepad:
      return "gamepad";
    case DeviceKind::kWheel:
      return "wheel";
  }
  return "?";
}

DeviceKind parse_device_kind(const std::string& name) {
  for (DeviceKind k : {DeviceKind::kKeyboard, DeviceKind::kGamepad, DeviceKind::kWheel})
    if (name == device_kind_name(k)) return k;
  io::Diagnostics d;
  d.add({"--input", "", 0, "'" + name + "'",
         "keyboard, gamepad or wheel (`iwdsim devices` lists the connected joysticks)"});
  throw io::InputError(d);
}

void set_sdl_input_hints() {
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
}

SdlInput::SdlInput() {
  set_sdl_input_hints();
  if (SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER | SDL_INIT_EVENTS) != 0)
    throw std::runtime_error(std::string("SDL input does not initialise: ") + SDL_GetError());
  haptic_ = SDL_InitSubSystem(SDL_INIT_HAPTIC) == 0;
}

SdlInput::~SdlInput() {
  if (haptic_) SDL_QuitSubSystem(SDL_INIT_HAPTIC);
  SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER | SDL_INIT_EVENTS);
}

bool device_suits(DeviceKind kind, int index, const std::string& name_filter) {
  if (kind == DeviceKind::kKeyboard || index < 0 || index >= SDL_NumJoysticks()) return false;
  if (!name_matches(SDL_JoystickNameForIndex(index), name_filter)) return false;
  const bool wheel = SDL_JoystickGetDeviceType(index) == SDL_JOYSTICK_TYPE_WHEEL;
  const bool gamepad = SDL_IsGameController(index) == SDL_TRUE;
  if (kind == DeviceKind::kGamepad) return gamepad && !wheel;
  return wheel || !gamepad || !name_filter.empty();
}

DeviceManager::DeviceManager(DeviceOptions options)
    : options_(std::move(options)),
      filter_(!options_.device_name.empty()         ? options_.device_name
              : options_.kind == DeviceKind::kWheel ? options_.wheel_map.device
                                                    : std::string()),
      keyboard_(options_.keyboard),
      force_feedback_(std::make_unique<NullForceFeedback>()) {
  if (options_.kind != DeviceKind::kKeyboard) {
    open_first();
    if (!joystick_)
      notice(Notice::Kind::kNotFound,
             fmt::format("no {}{} found; driving with the keyboard until one is connected "
                         "(`iwdsim devices` lists what is connected)",
                         kind_noun(options_.kind),
                         filter_.empty() ? "" : " matching '" + filter_ + "'"));
  }
  constructing_ = false;
}

DeviceManager::~DeviceManager() {
  close();
}

void DeviceManager::notice(Notice::Kind kind, std::string text) {
  notices_.push_back({kind, std::move(text)});
}

std::vector<Notice> DeviceManager::take_notices() {
  std::vector<Notice> out;
  out.swap(notices_);
  return out;
}

void DeviceManager::open_first() {
  // Prefer what SDL calls a wheel when a wheel is asked for; then any suitable device.
  const int n = SDL_NumJoysticks();
  if (options_.kind == DeviceKind::kWheel)
    for (int i = 0; i < n && !joystick_; ++i)
      if (device_suits(options_.kind, i, filter_) &&
          SDL_JoystickGetDeviceType(i) == SDL_JOYSTICK_TYPE_WHEEL)
        open(i);
  for (int i = 0; i < n && !joystick_; ++i)
    if (device_suits(options_.kind, i, filter_)) open(i);
}

bool DeviceManager::open(int index) {
  if (options_.kind == DeviceKind::kGamepad) {
    controller_ = SDL_GameControllerOpen(index);
    if (!controller_) return false;
    joystick_ = SDL_GameControllerGetJoystick(controller_);
  } else {
    joystick_ = SDL_JoystickOpen(index);
    if (!joystick_) return false;
    const char* n = SDL_JoystickName(joystick_);
    try {
      check_against_device(options_.wheel_map, SDL_JoystickNumAxes(joystick_),
                           SDL_JoystickNumButtons(joystick_), n ? n : "?");
    } catch (const io::InputError& e) {
      SDL_JoystickClose(joystick_);
      joystick_ = nullptr;
      if (constructing_) throw;
      notice(Notice::Kind::kRejected,
             fmt::format("'{}' connected but not used: the map does not fit it\n{}", n ? n : "?",
                         e.diagnostics().to_string()));
      return false;
    }
    std::string why;
    force_feedback_ = open_force_feedback(joystick_, options_.force_feedback, &why);
  }
  instance_ = SDL_JoystickInstanceID(joystick_);
  const char* n = SDL_JoystickName(joystick_);
  name_ = n ? n : "?";
  notice(Notice::Kind::kConnected,
         fmt::format("{} '{}' connected{}", kind_noun(options_.kind), name_,
                     force_feedback_->available()
                         ? " (force feedback: " + force_feedback_->description() + ")"
                         : ""));
  return true;
}

void DeviceManager::close() {
  force_feedback_ = std::make_unique<NullForceFeedback>();  // before the joystick it belongs to
  if (controller_)
    SDL_GameControllerClose(controller_);
  else if (joystick_)
    SDL_JoystickClose(joystick_);
  controller_ = nullptr;
  joystick_ = nullptr;
  instance_ = -1;
  name_.clear();
}

DeviceKind DeviceManager::active() const {
  return joystick_ ? options_.kind : DeviceKind::kKeyboard;
}

std::string DeviceManager::active_name() const {
  return joystick_ ? name_ : std::string("keyboard");
}

std::string DeviceManager::active_label() const {
  if (!joystick_) return "keyboard";
  return fmt::format("{}: {}", device_kind_name(options_.kind), name_);
}

void DeviceManager::set_action_pressed(int action) {
  if (action >= 0 && action < kActionCount)
    pending_pressed_[static_cast<std::size_t>(action)] = true;
}

void DeviceManager::handle_event(const SDL_Event& e) {
  switch (e.type) {
    case SDL_KEYDOWN:
    case SDL_KEYUP: {
      const bool down = e.type == SDL_KEYDOWN;
      const SDL_Scancode s = e.key.keysym.scancode;
      if (is_key(s, {SDL_SCANCODE_LEFT, SDL_SCANCODE_A})) keys_.left = down;
      if (is_key(s, {SDL_SCANCODE_RIGHT, SDL_SCANCODE_D})) keys_.right = down;
      if (is_key(s, {SDL_SCANCODE_UP, SDL_SCANCODE_W})) keys_.throttle = down;
      if (is_key(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_S})) keys_.brake = down;
      const int a = key_action(s);
      if (a >= 0) {
        key_actions_held_[static_cast<std::size_t>(a)] = down;
        if (down && !e.key.repeat) set_action_pressed(a);
      }
      break;
    }
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST) {  // no key stays down behind our back
        keys_ = {};
        key_actions_held_ = {};
      }
      break;
    case SDL_JOYBUTTONDOWN:
      if (!controller_ && joystick_ && e.jbutton.which == instance_)
        for (std::size_t k = 0; k < options_.wheel_map.buttons.size(); ++k)
          if (options_.wheel_map.buttons[k] == e.jbutton.button)
            set_action_pressed(static_cast<int>(k));
      break;
    case SDL_CONTROLLERBUTTONDOWN:
      if (controller_ && e.cbutton.which == instance_)
        for (std::size_t k = 0; k < options_.gamepad.buttons.size(); ++k)
          if (options_.gamepad.buttons[k] == e.cbutton.button)
            set_action_pressed(static_cast<int>(k));
      break;
    case SDL_JOYDEVICEADDED:
    case SDL_CONTROLLERDEVICEADDED:
      // Device indices in these events can be stale by now; look at all of them again.
      if (options_.kind != DeviceKind::kKeyboard && !joystick_) open_first();
      break;
    case SDL_JOYDEVICEREMOVED:
    case SDL_CONTROLLERDEVICEREMOVED: {
      const SDL_JoystickID which =
          e.type == SDL_JOYDEVICEREMOVED ? e.jdevice.which : e.cdevice.which;
      if (joystick_ && which == instance_) {
        const std::string gone = name_;
        close();
        notice(Notice::Kind::kDisconnected,
               fmt::format("{} '{}' disconnected; driving with the keyboard until one is connected",
                           kind_noun(options_.kind), gone));
        open_first();
      }
      break;
    }
    default:
      break;
  }
}

Controls DeviceManager::sample(double dt_s) {
  Controls c;
  if (controller_) {
    const GamepadParams& g = options_.gamepad;
    c.steer =
        stick(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_LEFTX), g.steer_dead_zone);
    c.throttle = trigger(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_TRIGGERRIGHT),
                         g.trigger_dead_zone);
    c.brake = trigger(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_TRIGGERLEFT),
                      g.trigger_dead_zone);
    for (std::size_t k = 0; k < g.buttons.size(); ++k)
      c.held[k] = g.buttons[k] != SDL_CONTROLLER_BUTTON_INVALID &&
                  SDL_GameControllerGetButton(controller_, g.buttons[k]) == 1;
  } else if (joystick_) {
    RawJoystick raw;
    raw.axes.resize(static_cast<std::size_t>(std::max(0, SDL_JoystickNumAxes(joystick_))));
    for (std::size_t i = 0; i < raw.axes.size(); ++i)
      raw.axes[i] = SDL_JoystickGetAxis(joystick_, static_cast<int>(i));
    raw.buttons.resize(static_cast<std::size_t>(std::max(0, SDL_JoystickNumButtons(joystick_))));
    for (std::size_t i = 0; i < raw.buttons.size(); ++i)
      raw.buttons[i] = SDL_JoystickGetButton(joystick_, static_cast<int>(i)) == 1;
    c = apply_map(options_.wheel_map, raw);
  } else {
    keyboard_.step(keys_, dt_s);
    c = keyboard_.controls();
  }
  for (std::size_t k = 0; k < c.held.size(); ++k) {
    c.held[k] = c.held[k] || key_actions_held_[k];
    // An edge from an event (a press shorter than a frame) or from the state (events not seen).
    c.pressed[k] = pending_pressed_[k] || (c.held[k] && !last_held_[k]);
  }
  last_held_ = c.held;
  pending_pressed_ = {};
  return c;
}

void DeviceManager::seed(const core::DriverInput& in, const PedalMap& pedals,
                         double vehicle_steer_max_rad) {
  keyboard_.seed(from_driver_input(in, pedals, vehicle_steer_max_rad));
}

}  // namespace iwdsim::input
