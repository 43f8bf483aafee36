// The keyboard model against its closed forms (docs/input.md, Keyboard).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "input/keyboard.hpp"

namespace iwdsim::input {
namespace {

constexpr double kDt = 0.01;  // one physics frame [s]
constexpr double kTol = 1e-9;

/// Holds `keys` for `t_s` in frames of kDt.
void hold(KeyboardModel& m, const KeyState& keys, double t_s) {
  const int n = static_cast<int>(std::lround(t_s / kDt));
  for (int i = 0; i < n; ++i) m.step(keys, kDt);
}

KeyState right() {
  KeyState k;
  k.right = true;
  return k;
}
KeyState left() {
  KeyState k;
  k.left = true;
  return k;
}

TEST(Keyboard, SteerBuildsUpAtItsRateAndReachesFullLockAfterRangeOverRate) {
  KeyboardModel m;
  const double rate = m.params().steer_rate_per_s;
  const double t_lock = 1.0 / rate;  // normalised range 1
  hold(m, right(), 0.5 * t_lock);
  EXPECT_NEAR(m.steer(), 0.5, kTol);
  hold(m, right(), 0.5 * t_lock - kDt);
  EXPECT_LT(m.steer(), 1.0);
  hold(m, right(), kDt);
  EXPECT_NEAR(m.steer(), 1.0, kTol);
  hold(m, right(), 1.0);
  EXPECT_EQ(m.steer(), 1.0);  // held at the lock
}

TEST(Keyboard, ReturnsToTheCentreFasterWhenReleased) {
  KeyboardModel m;
  const double ret = m.params().steer_return_rate_per_s;
  EXPECT_GT(ret, m.params().steer_rate_per_s);
  m.seed(-1.0, 0.0, 0.0);
  const double t_centre = 1.0 / ret;
  hold(m, {}, 0.5 * t_centre);
  EXPECT_NEAR(m.steer(), -0.5, kTol);
  hold(m, {}, 0.5 * t_centre);
  EXPECT_NEAR(m.steer(), 0.0, kTol);
  hold(m, {}, 1.0);
  EXPECT_EQ(m.steer(), 0.0);  // stays at the centre, does not overshoot
  EXPECT_FALSE(std::signbit(m.steer()));
}

TEST(Keyboard, CounterSteeringReturnsAtTheFastRateThenBuildsUpAtTheSlowOne) {
  KeyboardParams p;
  KeyboardModel m(p);
  m.seed(0.5, 0.0, 0.0);
  // One step of 0.3 s: the centre after 0.5/2.5 = 0.2 s, then 0.1 s to the left at 1/s.
  m.step(left(), 0.3);
  EXPECT_NEAR(m.steer(), -(0.3 - 0.5 / p.steer_return_rate_per_s) * p.steer_rate_per_s, kTol);
}

TEST(Keyboard, BothSteeringKeysCountAsNeither) {
  KeyboardModel m;
  m.seed(0.4, 0.0, 0.0);
  KeyState both;
  both.left = both.right = true;
  m.step(both, 0.1);
  EXPECT_NEAR(m.steer(), 0.4 - 0.1 * m.params().steer_return_rate_per_s, kTol);
}

TEST(Keyboard, PedalsRampUpAndDown) {
  KeyboardModel m;
  const KeyboardParams& p = m.params();
  KeyState gas;
  gas.throttle = true;
  hold(m, gas, 0.2);
  EXPECT_NEAR(m.throttle(), 0.2 * p.throttle_rise_per_s, kTol);
  hold(m, gas, 1.0 / p.throttle_rise_per_s);
  EXPECT_EQ(m.throttle(), 1.0);
  hold(m, {}, 0.1);
  EXPECT_NEAR(m.throttle(), 1.0 - 0.1 * p.throttle_fall_per_s, kTol);
  hold(m, {}, 1.0);
  EXPECT_EQ(m.throttle(), 0.0);

  KeyState brake;
  brake.brake = true;
  hold(m, brake, 0.3);
  EXPECT_NEAR(m.brake(), 0.3 * p.brake_rise_per_s, kTol);
  hold(m, {}, 0.05);
  EXPECT_NEAR(m.brake(), 0.3 * p.brake_rise_per_s - 0.05 * p.brake_fall_per_s, kTol);
}

TEST(Keyboard, SeedStartsFromAnInputWithoutAJump) {
  const double range = 6.0;
  const core::DriverInput autopilot{-0.3, 1.5, 0.0};  // regenerating, steering left
  KeyboardModel m;
  m.seed(from_driver_input(autopilot, {}, range));
  const auto in = to_driver_input(m.controls(), {}, range);
  EXPECT_NEAR(in.motor_command, autopilot.motor_command, kTol);
  EXPECT_NEAR(in.steer_wheel_rad, autopilot.steer_wheel_rad, kTol);
  // The first frame after taking over moves by one frame's rate only.
  m.step({}, kDt);
  EXPECT_NEAR(m.steer(), -0.25 + kDt * m.params().steer_return_rate_per_s, kTol);
}

TEST(Keyboard, ZeroOrNegativeTimeChangesNothingAndRatesMustBePositive) {
  KeyboardModel m;
  m.step(right(), 0.0);
  m.step(right(), -1.0);
  EXPECT_EQ(m.steer(), 0.0);
  KeyboardParams bad;
  bad.brake_fall_per_s = 0.0;
  EXPECT_THROW(KeyboardModel{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace iwdsim::input
