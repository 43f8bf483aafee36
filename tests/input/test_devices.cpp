// DeviceManager against SDL virtual devices, headless (no video, no hardware): a virtual wheel
// through the generic map, a virtual game controller with its triggers, hot-plugging, the
// keyboard from events, and the selection errors (docs/input.md, Devices).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/units.hpp"
#include "input/devices.hpp"
#include "input/virtual_device.hpp"

namespace iwdsim::input {
namespace {

constexpr double kDt = 0.01;
/// The paper 8x8's steering-wheel range: ratio 10 × 35°.
const double kRange = 10.0 * core::deg_to_rad(35.0);
/// A raw value at share `x` ∈ [0, 1] of the full range −32768 … 32767.
Sint16 raw_at(double x) {
  return static_cast<Sint16>(std::lround(-32768.0 + x * 65535.0));
}

class Devices : public ::testing::Test {
 protected:
  void SetUp() override { sdl_.emplace(); }
  void TearDown() override { sdl_.reset(); }

  /// One pass of the window's event loop: pump, and hand every event to the manager.
  static void pump(DeviceManager& m) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) m.handle_event(e);
  }
  static bool has_notice(const std::vector<Notice>& ns, Notice::Kind k) {
    for (const auto& n : ns)
      if (n.kind == k) return true;
    return false;
  }
  static DeviceOptions options(DeviceKind kind, const std::string& name) {
    DeviceOptions o;
    o.kind = kind;
    o.device_name = name;  // never a real device that happens to be plugged in
    return o;
  }

  std::optional<SdlInput> sdl_;
};

TEST_F(Devices, VirtualWheelReadsBackThroughTheGenericMap) {
  VirtualDevice wheel = VirtualDevice::wheel(3, 8, 1, "iwdsim test wheel");
  DeviceManager m(options(DeviceKind::kWheel, "iwdsim test wheel"));
  EXPECT_EQ(m.active(), DeviceKind::kWheel);
  EXPECT_EQ(m.active_name(), "iwdsim test wheel");

  // A quarter of the wheel's travel to the right of the centre, full throttle, brake released.
  wheel.set_axis(0, raw_at(0.75));
  wheel.set_axis(1, raw_at(1.0));
  wheel.set_axis(2, raw_at(0.0));
  pump(m);
  Controls c = m.sample(kDt);
  const double pos = 2.0 * 0.75 - 1.0;
  EXPECT_TRUE(c.is_angle);
  EXPECT_NEAR(c.steer, pos * core::deg_to_rad(450.0), 1e-4);  // a 900° wheel
  EXPECT_EQ(c.throttle, 1.0);
  EXPECT_EQ(c.brake, 0.0);
  core::DriverInput in = to_driver_input(c, {}, kRange);
  EXPECT_NEAR(in.steer_wheel_rad, -core::deg_to_rad(225.0), 1e-4);  // right: negative
  EXPECT_EQ(in.motor_command, 1.0);
  EXPECT_EQ(in.brake, 0.0);

  // Brake at 80 %: full regeneration and half the friction brake; past the vehicle's lock.
  wheel.set_axis(0, raw_at(0.0));
  wheel.set_axis(2, raw_at(0.8));
  pump(m);
  c = m.sample(kDt);
  in = to_driver_input(c, {}, kRange);
  EXPECT_NEAR(c.brake, 0.8, 1e-4);
  EXPECT_EQ(in.motor_command, -1.0);
  EXPECT_NEAR(in.brake, 0.5, 1e-3);
  EXPECT_NEAR(in.steer_wheel_rad, kRange, 1e-12);  // 450° left clipped to the 8x8's 350°

  // A button press is held and gives one pressed edge.
  wheel.set_button(1, true);  // pause
  pump(m);
  c = m.sample(kDt);
  EXPECT_TRUE(c.is_held(Action::kPause));
  EXPECT_TRUE(c.was_pressed(Action::kPause));
  pump(m);
  c = m.sample(kDt);
  EXPECT_TRUE(c.is_held(Action::kPause));
  EXPECT_FALSE(c.was_pressed(Action::kPause));
  EXPECT_FALSE(m.force_feedback().available());  // virtual devices have no haptic backend
}

TEST_F(Devices, VirtualGamepadReadsBackWithItsTriggers) {
  VirtualDevice pad = VirtualDevice::gamepad("iwdsim test gamepad");
  DeviceOptions o = options(DeviceKind::kGamepad, "iwdsim test gamepad");
  DeviceManager m(o);
  ASSERT_EQ(m.active(), DeviceKind::kGamepad);

  pad.set_axis(SDL_CONTROLLER_AXIS_LEFTX, -16384);  // half left
  pad.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 16384);
  pad.set_button(SDL_CONTROLLER_BUTTON_START, true);
  pump(m);
  Controls c = m.sample(kDt);
  const GamepadParams& g = o.gamepad;
  const double stick = -(16384.0 / 32767.0 - g.steer_dead_zone) / (1.0 - g.steer_dead_zone);
  const double gas = (16384.0 / 32767.0 - g.trigger_dead_zone) / (1.0 - g.trigger_dead_zone);
  EXPECT_FALSE(c.is_angle);
  EXPECT_NEAR(c.steer, stick, 1e-4);
  EXPECT_NEAR(c.throttle, gas, 1e-12);
  EXPECT_EQ(c.brake, 0.0);
  EXPECT_TRUE(c.was_pressed(Action::kPause));
  core::DriverInput in = to_driver_input(c, {}, kRange);
  EXPECT_NEAR(in.steer_wheel_rad, -stick * kRange, 1e-3);  // left: positive
  EXPECT_NEAR(in.motor_command, gas, 1e-4);

  // Left trigger fully in: the brake wins over the right trigger.
  pad.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT, 32767);
  pad.set_axis(SDL_CONTROLLER_AXIS_LEFTX, 1000);  // inside the dead zone
  pump(m);
  c = m.sample(kDt);
  in = to_driver_input(c, {}, kRange);
  EXPECT_EQ(c.steer, 0.0);
  EXPECT_EQ(c.brake, 1.0);
  EXPECT_EQ(in.motor_command, -1.0);
  EXPECT_EQ(in.brake, 1.0);
}

TEST_F(Devices, VirtualTriggersReadBackExactly) {
  VirtualDevice pad = VirtualDevice::gamepad("iwdsim trigger gamepad");
  SDL_GameController* gc = SDL_GameControllerOpen(pad.device_index());
  ASSERT_NE(gc, nullptr);
  for (int t : {0, 1, 16000, 16384, 32766, 32767}) {
    pad.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, t);
    SDL_JoystickUpdate();
    EXPECT_EQ(SDL_GameControllerGetAxis(gc, SDL_CONTROLLER_AXIS_TRIGGERRIGHT), t);
  }
  SDL_GameControllerClose(gc);
}

TEST_F(Devices, HotPlugIsNoticed) {
  DeviceManager m(options(DeviceKind::kWheel, "iwdsim hot-plug wheel"));
  EXPECT_EQ(m.active(), DeviceKind::kKeyboard);
  EXPECT_TRUE(has_notice(m.take_notices(), Notice::Kind::kNotFound));

  std::optional<VirtualDevice> wheel = VirtualDevice::wheel(3, 8, 1, "iwdsim hot-plug wheel");
  pump(m);
  EXPECT_EQ(m.active(), DeviceKind::kWheel);
  EXPECT_TRUE(has_notice(m.take_notices(), Notice::Kind::kConnected));
  wheel->set_axis(1, raw_at(1.0));
  pump(m);
  EXPECT_EQ(m.sample(kDt).throttle, 1.0);

  wheel->detach();
  pump(m);
  EXPECT_EQ(m.active(), DeviceKind::kKeyboard);
  EXPECT_TRUE(has_notice(m.take_notices(), Notice::Kind::kDisconnected));
  const Controls c = m.sample(kDt);  // the keyboard, no key held
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_FALSE(c.is_angle);

  wheel.reset();
  wheel = VirtualDevice::wheel(3, 8, 1, "iwdsim hot-plug wheel");  // plugged in again
  pump(m);
  EXPECT_EQ(m.active(), DeviceKind::kWheel);
}

TEST_F(Devices, GamepadHotPlugToo) {
  DeviceManager m(options(DeviceKind::kGamepad, "iwdsim hot-plug gamepad"));
  EXPECT_EQ(m.active(), DeviceKind::kKeyboard);
  {
    VirtualDevice pad = VirtualDevice::gamepad("iwdsim hot-plug gamepad");
    pump(m);
    EXPECT_EQ(m.active(), DeviceKind::kGamepad);
  }
  pump(m);
  EXPECT_EQ(m.active(), DeviceKind::kKeyboard);
}

TEST_F(Devices, TheWheelMapsDeviceNamePicksOnlyWheels) {
  VirtualDevice pad = VirtualDevice::gamepad("iwdsim named gamepad");
  DeviceOptions o = options(DeviceKind::kGamepad, "");
  o.wheel_map.device = "some wheel";  // a wheel map given with --input gamepad: not a filter
  DeviceManager m(o);
  EXPECT_EQ(m.active(), DeviceKind::kGamepad);
  o.kind = DeviceKind::kWheel;
  DeviceManager w(o);
  EXPECT_EQ(w.active(), DeviceKind::kKeyboard);  // nothing called "some wheel"
}

TEST_F(Devices, AGamepadIsNotTakenForAWheelNorAWheelForAGamepad) {
  VirtualDevice pad = VirtualDevice::gamepad("iwdsim other device");
  VirtualDevice wheel = VirtualDevice::wheel(3, 8, 1, "iwdsim other device");
  EXPECT_TRUE(device_suits(DeviceKind::kGamepad, pad.device_index(), "iwdsim other"));
  EXPECT_FALSE(device_suits(DeviceKind::kWheel, pad.device_index(), ""));
  EXPECT_TRUE(device_suits(DeviceKind::kWheel, wheel.device_index(), ""));
  EXPECT_FALSE(device_suits(DeviceKind::kGamepad, wheel.device_index(), ""));
  EXPECT_FALSE(device_suits(DeviceKind::kWheel, wheel.device_index(), "no such name"));
}

TEST_F(Devices, AMapThatDoesNotFitTheDeviceIsAnInputErrorAtStartAndRefusedWhenPlugged) {
  {
    VirtualDevice small = VirtualDevice::wheel(2, 8, 0, "iwdsim small wheel");
    try {
      DeviceManager m(options(DeviceKind::kWheel, "iwdsim small wheel"));
      FAIL() << "a map with axis 2 opened a device with 2 axes";
    } catch (const io::InputError& e) {
      ASSERT_FALSE(e.diagnostics().items().empty());
      EXPECT_EQ(e.diagnostics().items()[0].key_path, "brake.axis") << e.what();
    }
  }
  DeviceManager m(options(DeviceKind::kWheel, "iwdsim small wheel"));
  m.take_notices();
  VirtualDevice small = VirtualDevice::wheel(2, 8, 0, "iwdsim small wheel");
  pump(m);
  EXPECT_EQ(m.active(), DeviceKind::kKeyboard);
  EXPECT_TRUE(has_notice(m.take_notices(), Notice::Kind::kRejected));
}

TEST_F(Devices, KeyboardFromEvents) {
  DeviceManager m(options(DeviceKind::kKeyboard, ""));
  SDL_Event e;
  SDL_zero(e);
  e.type = SDL_KEYDOWN;
  e.key.keysym.scancode = SDL_SCANCODE_RIGHT;
  m.handle_event(e);
  // Through SDL's queue as the window's loop sees it (SDL_PushEvent: not in SDL_GetKeyboardState).
  SDL_Event up;
  SDL_zero(up);
  up.type = SDL_KEYDOWN;
  up.key.keysym.scancode = SDL_SCANCODE_W;
  ASSERT_EQ(SDL_PushEvent(&up), 1);
  pump(m);
  Controls c;
  for (int i = 0; i < 25; ++i) c = m.sample(kDt);
  const KeyboardParams p;
  EXPECT_NEAR(c.steer, 0.25 * p.steer_rate_per_s, 1e-9);
  EXPECT_NEAR(c.throttle, 0.25 * p.throttle_rise_per_s, 1e-9);
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, -0.25 * kRange, 1e-9);

  e.type = SDL_KEYUP;
  m.handle_event(e);
  c = m.sample(0.05);
  EXPECT_NEAR(c.steer, 0.25 - 0.05 * p.steer_return_rate_per_s, 1e-9);

  // An action key pressed and let go within one frame still gives its edge, once.
  SDL_Event esc;
  SDL_zero(esc);
  esc.type = SDL_KEYDOWN;
  esc.key.keysym.scancode = SDL_SCANCODE_ESCAPE;
  m.handle_event(esc);
  esc.type = SDL_KEYUP;
  m.handle_event(esc);
  c = m.sample(kDt);
  EXPECT_TRUE(c.was_pressed(Action::kQuit));
  EXPECT_FALSE(c.is_held(Action::kQuit));
  EXPECT_FALSE(m.sample(kDt).was_pressed(Action::kQuit));

  // Focus lost: nothing stays held.
  SDL_Event focus;
  SDL_zero(focus);
  focus.type = SDL_WINDOWEVENT;
  focus.window.event = SDL_WINDOWEVENT_FOCUS_LOST;
  m.handle_event(focus);
  c = m.sample(1.0);
  EXPECT_EQ(c.throttle, 0.0);
}

TEST_F(Devices, SeedHandsTheAutopilotsInputToTheKeyboard) {
  DeviceManager m(options(DeviceKind::kKeyboard, ""));
  const core::DriverInput autopilot{0.4, 0.5 * kRange, 0.0};
  m.seed(autopilot, {}, kRange);
  const core::DriverInput first = to_driver_input(m.sample(kDt), {}, kRange);
  const KeyboardParams p;
  EXPECT_NEAR(first.motor_command, 0.4 - kDt * p.throttle_fall_per_s, 1e-9);
  EXPECT_NEAR(first.steer_wheel_rad, (0.5 - kDt * p.steer_return_rate_per_s) * kRange, 1e-9);
}

TEST(DeviceKind, NamesAndTheErrorForAnUnknownOne) {
  EXPECT_EQ(parse_device_kind("wheel"), DeviceKind::kWheel);
  EXPECT_EQ(parse_device_kind("gamepad"), DeviceKind::kGamepad);
  EXPECT_EQ(parse_device_kind("keyboard"), DeviceKind::kKeyboard);
  try {
    parse_device_kind("joystick");
    FAIL();
  } catch (const io::InputError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("error: --input: found 'joystick'; allowed keyboard, gamepad or wheel"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("iwdsim devices"), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace iwdsim::input
