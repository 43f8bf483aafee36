// Virtual joysticks for tests and `iwdsim devices --virtual`.
#include "input/virtual_device.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace iwdsim::input {

namespace {

int attach(const SDL_VirtualJoystickDesc& d) {
  const int index = SDL_JoystickAttachVirtualEx(&d);
  if (index < 0) throw std::runtime_error(std::string("no virtual joystick: ") + SDL_GetError());
  return index;
}

}  // namespace

VirtualDevice VirtualDevice::wheel(int axes, int buttons, int hats, const std::string& name) {
  SDL_VirtualJoystickDesc d;
  SDL_zero(d);
  d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  d.type = SDL_JOYSTICK_TYPE_WHEEL;
  d.naxes = static_cast<Uint16>(axes);
  d.nbuttons = static_cast<Uint16>(buttons);
  d.nhats = static_cast<Uint16>(hats);
  d.name = name.c_str();  // SDL copies it
  return VirtualDevice(attach(d));
}

VirtualDevice VirtualDevice::gamepad(const std::string& name) {
  SDL_VirtualJoystickDesc d;
  SDL_zero(d);
  d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  d.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  d.naxes = SDL_CONTROLLER_AXIS_MAX;
  d.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
  d.axis_mask = (1u << SDL_CONTROLLER_AXIS_MAX) - 1u;
  d.button_mask = (1u << SDL_CONTROLLER_BUTTON_MAX) - 1u;
  d.name = name.c_str();
  VirtualDevice v(attach(d));
  // A released trigger reads 0, as on hardware (a virtual axis starts at raw 0, half pressed).
  v.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT, 0);
  v.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 0);
  return v;
}

VirtualDevice::VirtualDevice(int index) {
  joystick_ = SDL_JoystickOpen(index);
  if (!joystick_) {
    SDL_JoystickDetachVirtual(index);
    throw std::runtime_error(std::string("virtual joystick does not open: ") + SDL_GetError());
  }
  instance_ = SDL_JoystickInstanceID(joystick_);
}

VirtualDevice::VirtualDevice(VirtualDevice&& o) noexcept
    : joystick_(std::exchange(o.joystick_, nullptr)), instance_(std::exchange(o.instance_, -1)) {}

VirtualDevice& VirtualDevice::operator=(VirtualDevice&& o) noexcept {
  if (this != &o) {
    detach();
    joystick_ = std::exchange(o.joystick_, nullptr);
    instance_ = std::exchange(o.instance_, -1);
  }
  return *this;
}

VirtualDevice::~VirtualDevice() {
  detach();
}

int VirtualDevice::device_index() const {
  if (!joystick_) return -1;
  for (int i = 0; i < SDL_NumJoysticks(); ++i)
    if (SDL_JoystickGetDeviceInstanceID(i) == instance_) return i;
  return -1;
}

void VirtualDevice::detach() {
  if (!joystick_) return;
  const int index = device_index();
  SDL_JoystickClose(joystick_);
  if (index >= 0) SDL_JoystickDetachVirtual(index);
  joystick_ = nullptr;
  instance_ = -1;
}

void VirtualDevice::set_axis(int axis, Sint16 raw) {
  if (joystick_) SDL_JoystickSetVirtualAxis(joystick_, axis, raw);
}

void VirtualDevice::set_button(int button, bool down) {
  if (joystick_) SDL_JoystickSetVirtualButton(joystick_, button, down ? SDL_PRESSED : SDL_RELEASED);
}

void VirtualDevice::set_hat(int hat, Uint8 value) {
  if (joystick_) SDL_JoystickSetVirtualHat(joystick_, hat, value);
}

void VirtualDevice::set_trigger(SDL_GameControllerAxis trigger, int value) {
  const int raw = 2 * std::clamp(value, 0, 32767) - 32767;
  set_axis(static_cast<int>(trigger), static_cast<Sint16>(raw));
}

}  // namespace iwdsim::input
