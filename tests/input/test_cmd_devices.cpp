// `iwdsim devices` (docs/input.md, Making a map), run as the user runs it, with a virtual device.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <set>
#include <sstream>
#include <thread>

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

// `devices --watch` without a time runs until interrupted: SIGINT (Ctrl-C) and SIGTERM end it
// within its 50 ms poll, with the status of docs/interface.md (130, 143), its last line ended.
TEST(CmdDevices, WatchEndsOnSigintAndSigterm) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto d = scratch(fmt::format("devices-watch-signal-{}", sig));
    const pid_t pid = spawn_iwdsim("devices --virtual wheel --watch", d);
    ASSERT_GT(pid, 0);
    // Until it watches (it prints the header once SDL is up), then the signal.
    const auto t0 = std::chrono::steady_clock::now();
    const auto since = [&] { return std::chrono::steady_clock::now() - t0; };
    while (read_text(d / "stdout.txt").find("watching") == std::string::npos &&
           since() < std::chrono::seconds(20))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_NE(read_text(d / "stdout.txt").find("watching"), std::string::npos)
        << read_text(d / "stderr.txt");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // inside the watch loop
    ::kill(pid, sig);
    const auto sent = std::chrono::steady_clock::now();
    int rc = 0;
    pid_t done = 0;
    while ((done = waitpid(pid, &rc, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() - sent < std::chrono::seconds(10))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (done == 0) {  // still watching: the signal was ignored
      ::kill(pid, SIGKILL);
      waitpid(pid, &rc, 0);
      FAIL() << "signal " << sig << " did not end `devices --watch` within 10 s";
    }
    ASSERT_TRUE(WIFEXITED(rc)) << "ended by signal " << WTERMSIG(rc) << " instead of exiting";
    EXPECT_EQ(WEXITSTATUS(rc), 128 + sig) << read_text(d / "stderr.txt");
    const std::string out = read_text(d / "stdout.txt");
    EXPECT_NE(out.find("iwdsim virtual wheel"), std::string::npos) << out;
    EXPECT_EQ(out.back(), '\n') << out;
  }
}

TEST(CmdDevices, AnUnknownVirtualDeviceIsBadInput) {
  const auto r = iwdsim("devices --virtual joystick", scratch("devices-bad"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("joystick"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace iwdsim::test
