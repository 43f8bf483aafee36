// Input-map files (docs/input.md, Input maps): a good map parses; each mistake is reported with
// file, line and key; the shipped generic map is the built-in one; raw values map as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/units.hpp"
#include "input/input_map.hpp"

namespace iwdsim::input {
namespace {

constexpr double kTol = 1e-12;

const std::string kGood = R"(name: test wheel
device: Test
steering:
  axis: 0
  min: -30000
  max: 30000
  lock_to_lock_deg: 540
throttle: { axis: 2, dead_zone: 0.05 }
brake: { axis: 3, invert: true }
buttons:
  pause: 7
  quit: 9
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

/// Loads `text` expecting failure; returns the diagnostic for `key` (fails the test if absent).
io::Diagnostic failure(const std::string& text, const std::string& key) {
  try {
    load_input_map_string(text, "bad.yaml");
  } catch (const io::InputError& e) {
    for (const auto& d : e.diagnostics().items())
      if (d.key_path == key) return d;
    ADD_FAILURE() << "no problem with key " << key << " among:\n" << e.diagnostics().to_string();
    return {};
  }
  ADD_FAILURE() << "no error for key " << key;
  return {};
}

void expect_problem(const std::string& text, const std::string& key, int line) {
  const io::Diagnostic d = failure(text, key);
  EXPECT_EQ(d.file, "bad.yaml") << d.to_string();
  EXPECT_EQ(d.line, line) << d.to_string();
  EXPECT_FALSE(d.allowed.empty()) << d.to_string();
}

TEST(InputMap, AGoodMapParses) {
  const InputMap m = load_input_map_string(kGood, "good.yaml");
  EXPECT_EQ(m.name, "test wheel");
  EXPECT_EQ(m.device, "Test");
  EXPECT_EQ(m.file, "good.yaml");
  EXPECT_EQ(m.steering.axis, 0);
  EXPECT_EQ(m.steering.min, -30000);
  EXPECT_EQ(m.steering.max, 30000);
  EXPECT_EQ(m.lock_to_lock_deg, 540);
  EXPECT_FALSE(m.combined_pedals);
  EXPECT_EQ(m.throttle.axis, 2);
  EXPECT_EQ(m.throttle.dead_zone, 0.05);
  EXPECT_EQ(m.brake.axis, 3);
  EXPECT_TRUE(m.brake.invert);
  EXPECT_EQ(m.buttons[static_cast<int>(Action::kPause)], 7);
  EXPECT_EQ(m.buttons[static_cast<int>(Action::kQuit)], 9);
  EXPECT_EQ(m.buttons[static_cast<int>(Action::kAutopilot)], -1);
}

TEST(InputMap, MinAboveMaxIsNotAllowedButAReversedAxisIsInvert) {
  // A pedal that reads max when released is not min: 32767, max: -32768 but invert: true.
  expect_problem(replace(kGood, "{ axis: 2,", "{ axis: 2, min: 32767, max: -32768,"),
                 "throttle.max", 8);
  const InputMap m =
      load_input_map_string(replace(kGood, "{ axis: 2,", "{ axis: 2, invert: true,"), "good.yaml");
  EXPECT_TRUE(m.throttle.invert);
}

// kGood, line by line:
//  1 name: test wheel          5   min: -30000                 9 brake: { axis: 3, invert: true }
//  2 device: Test              6   max: 30000                 10 buttons:
//  3 steering:                 7   lock_to_lock_deg: 540      11   pause: 7
//  4   axis: 0                 8 throttle: { axis: 2, ... }   12   quit: 9
TEST(InputMap, TheValidMapParses) {
  EXPECT_NO_THROW(load_input_map_string(kGood, "good.yaml"));
}

TEST(InputMap, UnknownKey) {
  expect_problem(replace(kGood, "  max: 30000\n", "  max: 30000\n  speed: 3\n"), "steering.speed",
                 7);
  expect_problem(kGood + "colour: red\n", "colour", 13);
  const auto d = failure(kGood + "colour: red\n", "colour");
  EXPECT_NE(d.allowed.find("steering"), std::string::npos) << d.to_string();  // lists the keys
}

TEST(InputMap, AxisOutOfRange) {
  expect_problem(replace(kGood, "  axis: 0", "  axis: 64"), "steering.axis", 4);
  expect_problem(replace(kGood, "axis: 2,", "axis: -1,"), "throttle.axis", 8);
  expect_problem(replace(kGood, "  axis: 0", "  axis: left"), "steering.axis", 4);
}

TEST(InputMap, MinNotBelowMax) {
  expect_problem(replace(kGood, "  min: -30000", "  min: 30000"), "steering.max", 6);
  expect_problem(replace(kGood, "  max: 30000", "  max: 40000"), "steering.max", 6);  // > 32767
}

TEST(InputMap, DeadZoneOutsideZeroToHalf) {
  expect_problem(replace(kGood, "dead_zone: 0.05", "dead_zone: 0.5"), "throttle.dead_zone", 8);
  expect_problem(replace(kGood, "dead_zone: 0.05", "dead_zone: -0.1"), "throttle.dead_zone", 8);
}

TEST(InputMap, MissingSteering) {
  const std::string no_steering = replace(
      kGood, "steering:\n  axis: 0\n  min: -30000\n  max: 30000\n  lock_to_lock_deg: 540\n", "");
  expect_problem(no_steering, "steering", 1);
  const auto d = failure(no_steering, "steering");
  EXPECT_NE(d.found.find("missing"), std::string::npos) << d.to_string();
}

TEST(InputMap, PedalsMissingOrTwice) {
  const std::string no_pedals = replace(
      kGood, "throttle: { axis: 2, dead_zone: 0.05 }\nbrake: { axis: 3, invert: true }\n", "");
  expect_problem(no_pedals, "throttle", 1);
  expect_problem(replace(kGood, "brake: { axis: 3, invert: true }\n", ""), "brake", 1);
  expect_problem(kGood + "pedals: { axis: 5, combined: true }\n", "pedals", 13);
  expect_problem(no_pedals + "pedals: { axis: 5, combined: false }\n", "pedals.combined", 11);
}

TEST(InputMap, OneAxisForTwoControls) {
  expect_problem(replace(kGood, "brake: { axis: 3", "brake: { axis: 0"), "brake.axis", 9);
}

TEST(InputMap, Buttons) {
  expect_problem(replace(kGood, "pause: 7", "pause: 128"), "buttons.pause", 11);
  expect_problem(replace(kGood, "quit: 9", "quit: 7"), "buttons.quit", 12);
  expect_problem(replace(kGood, "quit: 9", "honk: 9"), "buttons.honk", 12);
}

TEST(InputMap, LockToLock) {
  expect_problem(replace(kGood, "lock_to_lock_deg: 540", "lock_to_lock_deg: 0"),
                 "steering.lock_to_lock_deg", 7);
  const InputMap m =
      load_input_map_string(replace(kGood, "  lock_to_lock_deg: 540\n", ""), "stick.yaml");
  EXPECT_EQ(m.lock_to_lock_deg, 0.0);  // no lock angle: a normalised joystick
}

TEST(InputMap, AllProblemsAtOnce) {
  std::string text = replace(kGood, "  axis: 0", "  axis: 99");
  text = replace(text, "dead_zone: 0.05", "dead_zone: 2");
  try {
    load_input_map_string(text, "bad.yaml");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.diagnostics().items().size(), 2u) << e.what();
    EXPECT_NE(std::string(e.what()).find("error: bad.yaml:4: steering.axis: found '99'"),
              std::string::npos)
        << e.what();
  }
}

TEST(InputMap, MissingFileAndEmptyFile) {
  EXPECT_THROW(load_input_map("/nonexistent/map.yaml"), io::InputError);
  expect_problem("", "", 0);
}

TEST(InputMap, ShippedGenericMapIsTheBuiltInOne) {
  const InputMap f =
      load_input_map(std::filesystem::path(IWDSIM_SOURCE_DIR) / "inputs" / "generic-wheel.yaml");
  const InputMap b = generic_wheel_map();
  EXPECT_EQ(f.name, b.name);
  EXPECT_EQ(f.device, b.device);
  EXPECT_EQ(f.lock_to_lock_deg, b.lock_to_lock_deg);
  EXPECT_EQ(f.combined_pedals, b.combined_pedals);
  const auto same = [](const AxisMap& x, const AxisMap& y, const char* what) {
    EXPECT_EQ(x.axis, y.axis) << what;
    EXPECT_EQ(x.min, y.min) << what;
    EXPECT_EQ(x.max, y.max) << what;
    EXPECT_EQ(x.invert, y.invert) << what;
    EXPECT_EQ(x.dead_zone, y.dead_zone) << what;
  };
  same(f.steering, b.steering, "steering");
  same(f.throttle, b.throttle, "throttle");
  same(f.brake, b.brake, "brake");
  same(f.pedals, b.pedals, "pedals");
  EXPECT_EQ(f.buttons, b.buttons);
}

TEST(InputMap, RawValuesThroughTheGenericMap) {
  const InputMap m = generic_wheel_map();
  RawJoystick raw;
  raw.axes = {32767, -32768, 32767};
  raw.buttons = {false, true, false, false, false, false, false, false};
  Controls c = apply_map(m, raw);
  EXPECT_TRUE(c.is_angle);
  EXPECT_NEAR(c.steer, core::deg_to_rad(450.0), kTol);  // right lock of a 900° wheel
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_EQ(c.brake, 1.0);
  EXPECT_TRUE(c.is_held(Action::kPause));
  EXPECT_FALSE(c.is_held(Action::kAutopilot));
  raw.axes = {-32768};  // axes 1, 2 absent: pedals at rest
  c = apply_map(m, raw);
  EXPECT_NEAR(c.steer, -core::deg_to_rad(450.0), kTol);
  EXPECT_EQ(c.brake, 0.0);
}

TEST(InputMap, InversionAndDeadZone) {
  AxisMap pedal;
  pedal.min = 0;
  pedal.max = 1000;
  pedal.dead_zone = 0.1;
  EXPECT_EQ(read_pedal(pedal, 50), 0.0);
  EXPECT_NEAR(read_pedal(pedal, 550), 0.5, kTol);
  EXPECT_EQ(read_pedal(pedal, 2000), 1.0);
  pedal.invert = true;
  EXPECT_NEAR(read_pedal(pedal, 450), 0.5, kTol);
  EXPECT_EQ(read_pedal(pedal, 1000), 0.0);

  AxisMap wheel;
  wheel.min = -1000;
  wheel.max = 1000;
  wheel.dead_zone = 0.2;
  EXPECT_EQ(read_bipolar(wheel, 150), 0.0);
  EXPECT_NEAR(read_bipolar(wheel, 600), 0.5, kTol);
  EXPECT_NEAR(read_bipolar(wheel, -600), -0.5, kTol);
  wheel.invert = true;
  EXPECT_NEAR(read_bipolar(wheel, -1000), 1.0, kTol);
}

TEST(InputMap, CombinedPedalsSplitAtTheCentre) {
  const InputMap m = load_input_map_string(
      "steering: { axis: 0 }\npedals: { axis: 1, combined: true, min: -100, max: 100 }\n",
      "combined.yaml");
  ASSERT_TRUE(m.combined_pedals);
  RawJoystick raw;
  raw.axes = {0, -100};
  Controls c = apply_map(m, raw);
  EXPECT_FALSE(c.is_angle);
  EXPECT_EQ(c.throttle, 1.0);
  EXPECT_EQ(c.brake, 0.0);
  raw.axes = {0, 50};
  c = apply_map(m, raw);
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_NEAR(c.brake, 0.5, kTol);
  raw.axes = {0, 0};
  c = apply_map(m, raw);
  EXPECT_EQ(c.throttle + c.brake, 0.0);
}

TEST(InputMap, CheckedAgainstTheDevice) {
  const InputMap m = load_input_map_string(kGood, "good.yaml");
  EXPECT_NO_THROW(check_against_device(m, 4, 10, "Test wheel"));
  try {
    check_against_device(m, 3, 8, "Test wheel");
    FAIL();
  } catch (const io::InputError& e) {
    const auto& items = e.diagnostics().items();
    ASSERT_EQ(items.size(), 2u) << e.what();
    EXPECT_EQ(items[0].key_path, "brake.axis");
    EXPECT_EQ(items[0].line, 9);
    EXPECT_EQ(items[0].file, "good.yaml");
    EXPECT_NE(items[0].found.find("'Test wheel' has 3 axes"), std::string::npos) << e.what();
    EXPECT_EQ(items[1].key_path, "buttons.quit");
    EXPECT_EQ(items[1].line, 12);
  }
}

}  // namespace
}  // namespace iwdsim::input
