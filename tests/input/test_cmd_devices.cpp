// `iwdsim devices` (docs/input.md, Making a map), run as the user runs it, with a virtual device.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "../cli/cli_fixture.hpp"

namespace iwdsim::test {
namespace {

TEST(CmdDevices, ListsAVirtualWheel) {
  const auto r = iwdsim("devices --virtual wheel", scratch("devices-wheel"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("iwdsim virtual wheel (virtual)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("type wheel, GUID "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("axes 3, buttons 8, hats 1, haptic no, game-controller mapping no; used by "
                       "--input wheel"),
            std::string::npos)
      << r.out;
}

TEST(CmdDevices, ListsAVirtualGamepadWithItsMapping) {
  const auto r = iwdsim("devices --virtual gamepad", scratch("devices-gamepad"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("iwdsim virtual gamepad (virtual)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("type game controller"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("game-controller mapping yes; used by --input gamepad"), std::string::npos)
      << r.out;
}

TEST(CmdDevices, WatchPrintsLiveValuesAsPlainLinesWhenNotATerminal) {
  const auto r = iwdsim("devices --virtual wheel --watch 0.6", scratch("devices-watch"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::set<std::string> values;
  for (std::string line; std::getline(in, line);) {
    EXPECT_EQ(line.find('\r'), std::string::npos);  // no terminal control in a pipe
    if (line.rfind("#", 0) == 0 && line.find(" a: 0:") != std::string::npos) values.insert(line);
  }
  // The virtual wheel's axis 0 sweeps, so the values change from line to line.
  EXPECT_GE(values.size(), 2u) << r.out;
  EXPECT_NE(r.out.find(" 1:-32768 2:-32768 b: - h: c"), std::string::npos) << r.out;
}

TEST(CmdDevices, AnUnknownVirtualDeviceIsBadInput) {
  const auto r = iwdsim("devices --virtual joystick", scratch("devices-bad"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("joystick"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace iwdsim::test
