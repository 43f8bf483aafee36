// The human driver's description in a run's summary (docs/drive.md): the device the front end
// says is in use, else the device the driver was made with.
#include <gtest/gtest.h>

#include <memory>

#include "driver/human_driver.hpp"

using namespace iwdsim;

TEST(HumanDriver, DescriptionNamesTheDeviceTheFrontEndReports) {
  auto controls = std::make_shared<driver::HumanControls>();
  const driver::HumanDriver d("wheel", controls, nullptr);
  EXPECT_EQ(d.describe(), "human (wheel)");
  controls->device = "wheel: Thrustmaster T300RS";
  EXPECT_EQ(d.describe(), "human (wheel: Thrustmaster T300RS)");
  EXPECT_EQ(d.clone()->describe(), "human (wheel: Thrustmaster T300RS)");  // a restored copy
  controls->device = "keyboard";  // the wheel was unplugged: the keyboard drove at the end
  EXPECT_EQ(d.describe(), "human (keyboard)");
}
