// What SDL sees connected, for `iwdsim devices`.
#include "input/inventory.hpp"

#include <fmt/format.h>

#include "input/devices.hpp"

namespace iwdsim::input {

namespace {

const char* type_name(SDL_JoystickType t) {
  switch (t) {
    case SDL_JOYSTICK_TYPE_GAMECONTROLLER:
      return "game controller";
    case SDL_JOYSTICK_TYPE_WHEEL:
      return "wheel";
    case SDL_JOYSTICK_TYPE_ARCADE_STICK:
      return "arcade stick";
    case SDL_JOYSTICK_TYPE_FLIGHT_STICK:
      return "flight stick";
    case SDL_JOYSTICK_TYPE_DANCE_PAD:
      return "dance pad";
    case SDL_JOYSTICK_TYPE_GUITAR:
      return "guitar";
    case SDL_JOYSTICK_TYPE_DRUM_KIT:
      return "drum kit";
    case SDL_JOYSTICK_TYPE_ARCADE_PAD:
      return "arcade pad";
    case SDL_JOYSTICK_TYPE_THROTTLE:
      return "throttle";
    case SDL_JOYSTICK_TYPE_UNKNOWN:
      break;
  }
  return "joystick";
}

const char* hat_name(Uint8 h) {
  switch (h) {
    case SDL_HAT_UP:
      return "u";
    case SDL_HAT_RIGHT:
      return "r";
    case SDL_HAT_DOWN:
      return "d";
    case SDL_HAT_LEFT:
      return "l";
    case SDL_HAT_RIGHTUP:
      return "ru";
    case SDL_HAT_RIGHTDOWN:
      return "rd";
    case SDL_HAT_LEFTUP:
      return "lu";
    case SDL_HAT_LEFTDOWN:
      return "ld";
    default:
      return "c";
  }
}

const char* yes_no(bool b) {
  return b ? "yes" : "no";
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
  std::vector<DeviceInfo> out;
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    DeviceInfo d;
    d.index = i;
    const char* name = SDL_JoystickNameForIndex(i);
    d.name = name ? name : "?";
    char guid[33] = {};
    SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(i), guid, sizeof guid);
    d.guid = guid;
    d.type = type_name(SDL_JoystickGetDeviceType(i));
    d.mapping = SDL_IsGameController(i) == SDL_TRUE;
    d.is_virtual = SDL_JoystickIsVirtual(i) == SDL_TRUE;
    if (SDL_Joystick* j = SDL_JoystickOpen(i)) {
      d.axes = SDL_JoystickNumAxes(j);
      d.buttons = SDL_JoystickNumButtons(j);
      d.hats = SDL_JoystickNumHats(j);
      d.haptic = SDL_WasInit(SDL_INIT_HAPTIC) && SDL_JoystickIsHaptic(j) == SDL_TRUE;
      SDL_JoystickClose(j);
    }
    for (DeviceKind k : {DeviceKind::kGamepad, DeviceKind::kWheel})
      if (device_suits(k, i, "")) d.inputs.emplace_back(device_kind_name(k));
    out.push_back(std::move(d));
  }
  return out;
}

std::string describe(const DeviceInfo& d) {
  std::string inputs;
  for (const auto& s : d.inputs) inputs += (inputs.empty() ? "" : ", ") + ("--input " + s);
  return fmt::format(
      "#{} {}{}\n    type {}, GUID {}, axes {}, buttons {}, hats {}, haptic {}, "
      "game-controller mapping {}{}\n",
      d.index, d.name, d.is_virtual ? " (virtual)" : "", d.type, d.guid, d.axes, d.buttons, d.hats,
      yes_no(d.haptic), yes_no(d.mapping), inputs.empty() ? "" : "; used by " + inputs);
}

std::string live_values(int index, SDL_Joystick* j) {
  std::string s = fmt::format("#{} a:", index);
  for (int a = 0; a < SDL_JoystickNumAxes(j); ++a)
    s += fmt::format(" {}:{:+06d}", a, SDL_JoystickGetAxis(j, a));
  s += " b:";
  bool any = false;
  for (int b = 0; b < SDL_JoystickNumButtons(j); ++b)
    if (SDL_JoystickGetButton(j, b)) {
      s += fmt::format(" {}", b);
      any = true;
    }
  if (!any) s += " -";
  if (SDL_JoystickNumHats(j) > 0) {
    s += " h:";
    for (int h = 0; h < SDL_JoystickNumHats(j); ++h)
      s += fmt::format(" {}", hat_name(SDL_JoystickGetHat(j, h)));
  }
  return s;
}

}  // namespace iwdsim::input
