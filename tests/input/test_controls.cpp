// The pedal and steering law from Controls to DriverInput (docs/input.md, Pedals and Steering).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/units.hpp"
#include "input/controls.hpp"

namespace iwdsim::input {
namespace {

constexpr double kTol = 1e-12;
/// The paper 8x8's steering-wheel range: ratio 10 × 35° (vehicles/paper-8x8.yaml).
const double kRange = 10.0 * core::deg_to_rad(35.0);

Controls pedals(double throttle, double brake) {
  Controls c;
  c.throttle = throttle;
  c.brake = brake;
  return c;
}

TEST(PedalLaw, AcceleratorDrivesTheMotors) {
  for (double a : {0.0, 0.25, 0.5, 1.0}) {
    const auto in = to_driver_input(pedals(a, 0.0), {}, kRange);
    EXPECT_NEAR(in.motor_command, a, kTol);
    EXPECT_EQ(in.brake, 0.0);
  }
}

TEST(PedalLaw, BrakePedalRegeneratesFirstThenBlendsInFriction) {
  // b_regen = 0.6: h = −min(1, b/0.6), brake = max(0, (b − 0.6)/0.4).
  struct Row {
    double b, h, brake;
  };
  for (const Row& r : {Row{0.0, 0.0, 0.0}, Row{0.3, -0.5, 0.0}, Row{0.6, -1.0, 0.0},
                       Row{0.7, -1.0, 0.25}, Row{0.8, -1.0, 0.5}, Row{1.0, -1.0, 1.0}}) {
    const auto in = to_driver_input(pedals(0.0, r.b), {}, kRange);
    EXPECT_NEAR(in.motor_command, r.h, kTol) << "b " << r.b;
    EXPECT_NEAR(in.brake, r.brake, kTol) << "b " << r.b;
  }
}

TEST(PedalLaw, BrakeWinsOverTheAccelerator) {
  const auto in = to_driver_input(pedals(1.0, 0.3), {}, kRange);
  EXPECT_NEAR(in.motor_command, -0.5, kTol);
  EXPECT_EQ(in.brake, 0.0);
}

TEST(PedalLaw, RegenShareIsAParameter) {
  PedalMap all_regen{1.0};
  const auto in = to_driver_input(pedals(0.0, 1.0), all_regen, kRange);
  EXPECT_NEAR(in.motor_command, -1.0, kTol);
  EXPECT_EQ(in.brake, 0.0);
  PedalMap short_regen{0.2};
  const auto in2 = to_driver_input(pedals(0.0, 0.6), short_regen, kRange);
  EXPECT_NEAR(in2.motor_command, -1.0, kTol);
  EXPECT_NEAR(in2.brake, 0.5, kTol);
}

TEST(PedalLaw, OutOfRangeAndNaNAreClipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto in = to_driver_input(pedals(1.7, -0.2), {}, kRange);
  EXPECT_NEAR(in.motor_command, 1.0, kTol);
  in = to_driver_input(pedals(nan, nan), {}, kRange);
  EXPECT_EQ(in.motor_command, 0.0);
  EXPECT_EQ(in.brake, 0.0);
  Controls c;
  c.steer = nan;
  EXPECT_EQ(to_driver_input(c, {}, kRange).steer_wheel_rad, 0.0);
}

TEST(Steering, NormalisedSteerScalesToTheVehicleRangeAndTurnsSign) {
  Controls c;
  c.steer = 1.0;  // full right lock
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, -kRange, kTol);
  c.steer = -0.5;
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, 0.5 * kRange, kTol);
  c.steer = -3.0;
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, kRange, kTol);
  c.steer = 0.0;
  EXPECT_FALSE(std::signbit(to_driver_input(c, {}, kRange).steer_wheel_rad));
}

TEST(Steering, AWheelAngleIsTheVehicleSteeringWheelAngleClippedToItsRange) {
  Controls c;
  c.is_angle = true;
  c.steer = core::deg_to_rad(90.0);  // a quarter turn to the right
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, -core::deg_to_rad(90.0), kTol);
  c.steer = -core::deg_to_rad(450.0);  // a 900° wheel at its left lock: beyond the 8x8's 350°
  EXPECT_NEAR(to_driver_input(c, {}, kRange).steer_wheel_rad, kRange, kTol);
}

TEST(Steering, RangeOfTheFirstSteeredAxle) {
  core::SteeringGeometry g;
  g.ratio = 18.0;
  g.first_steered = 1;
  g.max_steer_rad = {0.1, core::deg_to_rad(40.0)};
  EXPECT_NEAR(steering_wheel_range_rad(g), 18.0 * core::deg_to_rad(40.0), kTol);
}

TEST(PedalLaw, FromDriverInputInvertsTheLaw) {
  for (const core::DriverInput& in :
       {core::DriverInput{0.7, 0.3, 0.0}, core::DriverInput{-0.4, -1.2, 0.0},
        core::DriverInput{-1.0, kRange, 0.35}, core::DriverInput{0.0, 0.0, 0.0}}) {
    const auto back = to_driver_input(from_driver_input(in, {}, kRange), {}, kRange);
    EXPECT_NEAR(back.motor_command, in.motor_command, kTol);
    EXPECT_NEAR(back.steer_wheel_rad, in.steer_wheel_rad, kTol);
    EXPECT_NEAR(back.brake, in.brake, kTol);
  }
}

TEST(Actions, NamesAsInMapFiles) {
  EXPECT_EQ(action_name(Action::kAutopilot), "autopilot");
  EXPECT_EQ(action_name(Action::kQuit), "quit");
  EXPECT_EQ(static_cast<int>(Action::kQuit) + 1, kActionCount);
}

}  // namespace
}  // namespace iwdsim::input
