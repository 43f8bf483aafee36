// Force feedback (docs/input.md, Force feedback): the scaling to the device's constant force, the
// fake that records values, and the null one for devices without haptics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "input/devices.hpp"
#include "input/force_feedback.hpp"
#include "input/virtual_device.hpp"

namespace iwdsim::input {
namespace {

TEST(ForceFeedback, LevelScalesTorqueByFullScaleAndGainAndClips) {
  ForceFeedbackParams p;
  p.full_scale_torque_nm = 8.0;
  EXPECT_EQ(constant_level(0.0, p), 0);
  EXPECT_EQ(constant_level(4.0, p), 16384);  // round(0.5 · 32767)
  EXPECT_EQ(constant_level(-8.0, p), -32767);
  EXPECT_EQ(constant_level(100.0, p), 32767);
  EXPECT_EQ(constant_level(-100.0, p), -32767);
  p.gain = 0.25;
  EXPECT_EQ(constant_level(8.0, p), 8192);  // round(0.25 · 32767)
  p.invert = true;
  EXPECT_EQ(constant_level(8.0, p), -8192);
  EXPECT_EQ(constant_level(std::numeric_limits<double>::quiet_NaN(), p), 0);
  p.full_scale_torque_nm = 0.0;
  EXPECT_EQ(constant_level(1.0, p), 0);
  EXPECT_EQ(condition_coefficient(0.3), 9830);
  EXPECT_EQ(condition_coefficient(2.0), 32767);
  EXPECT_EQ(condition_coefficient(-1.0), 0);
}

TEST(ForceFeedback, FakeRecordsEveryValue) {
  ForceFeedbackParams p;
  p.full_scale_torque_nm = 2.0;
  FakeForceFeedback fake(p);
  ForceFeedback& ff = fake;  // as the simulation holds it
  for (double t : {0.0, 1.0, -0.5, 3.0}) ff.set_torque(t);
  EXPECT_TRUE(ff.available());
  EXPECT_EQ(fake.torques_nm, (std::vector<double>{0.0, 1.0, -0.5, 3.0}));
  EXPECT_EQ(fake.levels, (std::vector<std::int16_t>{0, 16384, -8192, 32767}));
}

TEST(ForceFeedback, NullDoesNothing) {
  NullForceFeedback null;
  null.set_torque(5.0);
  EXPECT_FALSE(null.available());
  EXPECT_EQ(null.description(), "none");
}

TEST(ForceFeedback, ADeviceWithoutHapticsGetsTheNullOne) {
  std::optional<SdlInput> sdl;
  sdl.emplace();
  {
    VirtualDevice wheel = VirtualDevice::wheel(3, 8, 1, "iwdsim ff wheel");
    SDL_Joystick* j = SDL_JoystickOpen(wheel.device_index());
    ASSERT_NE(j, nullptr);
    std::string why;
    auto ff = open_force_feedback(j, {}, &why);
    EXPECT_FALSE(ff->available());
    EXPECT_FALSE(why.empty());
    ff->set_torque(3.0);  // harmless
    ff.reset();
    SDL_JoystickClose(j);
    EXPECT_FALSE(open_force_feedback(nullptr, {})->available());
  }
  sdl.reset();
}

}  // namespace
}  // namespace iwdsim::input
