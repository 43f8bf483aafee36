// A drive that cannot open its window (no display, OpenGL below 3.3) returns 2 and leaves
// nothing behind in the process: SDL is quit, no window and no GL context remain, and a second
// attempt in the same process fails the same way (in process, unlike tests/window/test_drive.cpp,
// so that what the first attempt left would be seen).
#include <gtest/gtest.h>

#include <SDL.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/scenario.hpp"
#include "window/drive_app.hpp"

using namespace iwdsim;

namespace {

// Sets an environment variable (nullptr: removes it) for the scope, then puts it back.
class ScopedEnv {
 public:
  ScopedEnv(const char* key, const char* value) : key_(key) {
    if (const char* old = std::getenv(key)) old_ = old;
    if (value)
      setenv(key, value, 1);
    else
      unsetenv(key);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(key_.c_str(), old_->c_str(), 1);
    else
      unsetenv(key_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string key_;
  std::optional<std::string> old_;
};

int drive_once(const std::string& name) {
  const sim::Scenario s =
      io::load_scenario(std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml", {});
  window::DriveOptions opt;
  opt.out = test::scratch(name) / "out";
  opt.fake_clock = true;
  opt.quit_at_s = 0.1;
  opt.width = 320;
  opt.height = 180;
  return window::run_drive(s, opt);
}

void expect_nothing_left(const char* after) {
  EXPECT_EQ(SDL_WasInit(SDL_INIT_EVERYTHING), 0u) << "SDL still initialised after " << after;
  EXPECT_EQ(SDL_GL_GetCurrentContext(), nullptr) << after;
}

}  // namespace

TEST(WindowErrors, OpenGlBelow33ReleasesContextWindowAndSdl) {
  const ScopedEnv video("SDL_VIDEODRIVER", "offscreen");
  const ScopedEnv gl("MESA_GL_VERSION_OVERRIDE", "3.0");
  ASSERT_EQ(SDL_WasInit(SDL_INIT_EVERYTHING), 0u);
  EXPECT_EQ(drive_once("window-gl30-a"), 2);
  expect_nothing_left("OpenGL 3.0");
  EXPECT_EQ(drive_once("window-gl30-b"), 2);  // the same again, from a clean state
  expect_nothing_left("OpenGL 3.0, twice");
}

TEST(WindowErrors, NoDisplayReleasesSdl) {
  const ScopedEnv video("SDL_VIDEODRIVER", "x11");
  const ScopedEnv display("DISPLAY", nullptr);
  const ScopedEnv wayland("WAYLAND_DISPLAY", nullptr);
  ASSERT_EQ(SDL_WasInit(SDL_INIT_EVERYTHING), 0u);
  EXPECT_EQ(drive_once("window-no-display"), 2);
  expect_nothing_left("no display");
}

// No display and no driver named: SDL's own fallback to its offscreen driver is refused (as a
// missing display) and released like the others.
TEST(WindowErrors, OffscreenFallbackWithoutADriverNamedIsRefusedAndReleasesSdl) {
  const ScopedEnv video("SDL_VIDEODRIVER", nullptr);
  const ScopedEnv display("DISPLAY", nullptr);
  const ScopedEnv wayland("WAYLAND_DISPLAY", nullptr);
  ASSERT_EQ(SDL_WasInit(SDL_INIT_EVERYTHING), 0u);
  EXPECT_EQ(drive_once("window-offscreen-fallback"), 2);
  expect_nothing_left("the offscreen fallback");
}
