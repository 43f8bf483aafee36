// Golden images of the `iwdsim drive` window (docs/drive.md, Golden images): the real window,
// headless (SDL's offscreen EGL driver, Mesa llvmpipe), drawn from a fixed state — the autopilot
// on the fake clock through the paper route's first 11 s, the dashboard without its wall-clock
// figures — by each camera, compared with the PNGs in tests/window/golden/ with a tolerance.
// IWDSIM_UPDATE_GOLDEN=1 writes the goldens instead of comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "io/scenario.hpp"
#include "window/drive_app.hpp"
#include "window/png.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

// The window is drawn at 960 × 540, where the dashboard leaves most of the view free, and
// compared (and stored) at half that, each pixel the mean of a 2 × 2 block, so that the goldens
// stay small.
constexpr int kWindowW = 960, kWindowH = 540, kW = kWindowW / 2, kH = kWindowH / 2;
// A pixel differs when one of its channels differs by more than kChannelTolerance counts; an
// image matches when at most kMaxDifferingShare of its pixels differ. Measured (docs/drive.md,
// Golden images): repeated runs and llvmpipe with 1 or 2 threads or 128-bit vectors draw
// identical pixels; the dry soil's red 0.55 → 0.60 changes up to 11 counts, over 4 counts on
// 1.6–2.9 % of the pixels. The limits sit between: small rounding anywhere and a few hundred
// pixels of edges of another Mesa pass, a change of the picture fails.
constexpr int kChannelTolerance = 4;
constexpr double kMaxDifferingShare = 0.002;

const fs::path kGoldenDir = fs::path(IWDSIM_SOURCE_DIR) / "tests/window/golden";
const fs::path kOutDir = fs::path(IWDSIM_BINARY_DIR) / "test-out/window/golden";

bool updating() {
  const char* v = std::getenv("IWDSIM_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
};

bool read_png(const fs::path& file, Image& img) {
  int n = 0;
  unsigned char* p = stbi_load(file.c_str(), &img.w, &img.h, &n, 3);
  if (!p) return false;
  img.rgb.assign(p, p + static_cast<std::size_t>(img.w) * static_cast<std::size_t>(img.h) * 3);
  stbi_image_free(p);
  return true;
}

// Compares `actual` with the golden `name`.png; on a mismatch writes NAME.actual.png and
// NAME.diff.png (the golden dimmed to grey, differing pixels red, brighter the larger the
// difference) into kOutDir and names them.
void expect_matches_golden(const std::string& name, const fs::path& actual_file) {
  const fs::path golden_file = kGoldenDir / (name + ".png");
  if (updating()) {
    fs::create_directories(kGoldenDir);
    fs::copy_file(actual_file, golden_file, fs::copy_options::overwrite_existing);
    std::printf("golden %s: written %s (%ju bytes)\n", name.c_str(), golden_file.c_str(),
                static_cast<std::uintmax_t>(fs::file_size(golden_file)));
    return;
  }
  Image golden, actual;
  ASSERT_TRUE(read_png(actual_file, actual)) << actual_file;
  ASSERT_TRUE(read_png(golden_file, golden))
      << golden_file << " is missing or unreadable; IWDSIM_UPDATE_GOLDEN=1 writes it";
  ASSERT_EQ(actual.w, golden.w) << name;
  ASSERT_EQ(actual.h, golden.h) << name;
  const std::size_t n = static_cast<std::size_t>(golden.w) * static_cast<std::size_t>(golden.h);
  std::vector<unsigned char> diff(n * 3);
  std::size_t any = 0, over = 0;
  int largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int d = 0, grey = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(int{actual.rgb[3 * i + c]} - int{golden.rgb[3 * i + c]}));
      grey += golden.rgb[3 * i + c];
    }
    largest = std::max(largest, d);
    any += d > 0;
    over += d > kChannelTolerance;
    const auto g = static_cast<unsigned char>(grey / 3 / 4);
    diff[3 * i] = d > 0 ? static_cast<unsigned char>(std::min(255, 128 + 4 * d)) : g;
    diff[3 * i + 1] = d > 0 ? 0 : g;
    diff[3 * i + 2] = d > 0 ? 0 : g;
  }
  const double share = static_cast<double>(over) / static_cast<double>(n);
  fs::remove(kOutDir / (name + ".diff.png"));  // of an earlier failure
  std::printf(
      "golden %s: largest channel difference %d; %zu pixels differ at all, %zu (%.4f %%) by more "
      "than %d\n",
      name.c_str(), largest, any, over, 100.0 * share, kChannelTolerance);
  if (share > kMaxDifferingShare) {
    const fs::path diff_file = kOutDir / (name + ".diff.png");
    window::write_png(diff_file, golden.w, golden.h, diff);
    ADD_FAILURE() << name << ": " << 100.0 * share << " % of the pixels differ from " << golden_file
                  << " by more than " << kChannelTolerance << " counts (at most "
                  << 100.0 * kMaxDifferingShare << " % may); largest difference " << largest
                  << "\n  actual:     " << actual_file.string()
                  << "\n  difference: " << diff_file.string()
                  << "\n  (an intended change: IWDSIM_UPDATE_GOLDEN=1 rewrites the goldens, "
                     "docs/drive.md)";
  }
}

// The 2 × 2 block means of an image of even size.
Image half(const Image& in) {
  Image out;
  out.w = in.w / 2;
  out.h = in.h / 2;
  out.rgb.resize(static_cast<std::size_t>(out.w) * static_cast<std::size_t>(out.h) * 3);
  const auto at = [&](int x, int y, int c) {
    return int{in.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(in.w) +
                       static_cast<std::size_t>(x)) *
                          3 +
                      static_cast<std::size_t>(c)]};
  };
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(out.w) +
                 static_cast<std::size_t>(x)) *
                    3 +
                static_cast<std::size_t>(c)] =
            static_cast<unsigned char>((at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) +
                                        at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c) + 2) /
                                       4);
  return out;
}

}  // namespace

// One drive, three pictures: the driver's eye, the chase view and the top view, each with the
// dashboard over it, at fixed simulated times.
TEST(Golden, DriveWindowFromAFixedStateByEachCamera) {
  setenv("SDL_VIDEODRIVER", "offscreen", 0);
  const fs::path d = test::scratch("golden");
  fs::create_directories(kOutDir);
  const sim::Scenario scenario =
      io::load_scenario(fs::path(IWDSIM_SOURCE_DIR) / "scenarios/paper-8x8-soil.yaml", {});
  window::DriveOptions opt;
  opt.out = d / "drive";
  opt.width = kWindowW;
  opt.height = kWindowH;
  opt.fake_clock = true;
  opt.autopilot = true;
  opt.hide_wall_time = true;
  opt.quit_at_s = 11.0;
  const std::vector<std::pair<std::string, window::CameraMode>> shots = {
      {"driver", window::CameraMode::kDriver},
      {"chase", window::CameraMode::kChase},
      {"top", window::CameraMode::kTop}};
  double t = 10.0;
  for (const auto& [name, mode] : shots) {
    opt.screenshots.push_back({t, d / (name + ".png"), mode});
    t += 0.25;
  }
  ASSERT_EQ(window::run_drive(scenario, opt), 0);
  for (const auto& [name, mode] : shots) {
    SCOPED_TRACE(name);
    Image full;
    ASSERT_TRUE(read_png(d / (name + ".png"), full)) << name;
    ASSERT_EQ(full.w, kWindowW);
    ASSERT_EQ(full.h, kWindowH);
    const Image small = half(full);
    const fs::path actual = kOutDir / (name + ".actual.png");
    window::write_png(actual, small.w, small.h, small.rgb);
    expect_matches_golden(name, actual);
  }
}
