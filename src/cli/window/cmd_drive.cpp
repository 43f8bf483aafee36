// `iwdsim drive SCENARIO.yaml [-o DIR] [--input keyboard|gamepad|wheel] [--input-map FILE]
// [--seed N] [--set ...]` (docs/drive.md): the real-time simulator with a person at the controls.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"
#include "io/output_path.hpp"
#include "io/scenario.hpp"
#include "window/drive_app.hpp"

namespace iwdsim::cli {

namespace {

struct DriveArgs {
  std::string scenario;
  std::string out = "out-drive";  // beside run's "out", not inside it: each is a result folder
  std::string input;              // empty: the scenario's human device, or the keyboard
  std::string input_map, ghost, camera = "driver";
  std::optional<std::string> seed;  // checked by parse_seed
  std::vector<std::string> sets;
  bool autopilot = false;
  // For tests and demonstrations (hidden in --help).
  bool fake_clock = false;
  double quit_at_s = -1.0;
  std::string stats;
  std::vector<std::string> screenshots;  // T_S:CAMERA:FILE
  int width = 1280, height = 720;
  std::string virtual_device;
};

window::CameraMode camera_mode(const std::string& name, const std::string& option) {
  if (name == "driver") return window::CameraMode::kDriver;
  if (name == "chase") return window::CameraMode::kChase;
  if (name == "top") return window::CameraMode::kTop;
  io::Diagnostics d;
  d.add({option, "", 0, "'" + name + "'", "driver, chase or top"});
  throw io::InputError(d);
}

[[noreturn]] void refuse_screenshot(const std::string& spec, const std::string& why) {
  io::Diagnostics d;
  d.add({"--screenshot", "", 0, "'" + spec + "' (" + why + ")",
         "T_S:CAMERA:FILE.png, with T_S the simulated time in seconds (a number >= 0) and "
         "CAMERA one of driver, chase, top"});
  throw io::InputError(d);
}

/// One `--screenshot T_S:CAMERA:FILE.png`; refuses a malformed one, naming the part at fault.
window::DriveOptions::Shot parse_screenshot(const std::string& spec) {
  const auto c1 = spec.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : spec.find(':', c1 + 1);
  if (c2 == std::string::npos) refuse_screenshot(spec, "not three parts separated by ':'");
  const std::string t = spec.substr(0, c1), camera = spec.substr(c1 + 1, c2 - c1 - 1);
  double t_s = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), t_s);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size())
    refuse_screenshot(spec, "the time '" + t + "' is not a number");
  if (!std::isfinite(t_s) || t_s < 0) refuse_screenshot(spec, "the time " + t + " is not >= 0");
  if (camera != "driver" && camera != "chase" && camera != "top")
    refuse_screenshot(spec, "the camera '" + camera + "' is none of driver, chase, top");
  const std::filesystem::path file = spec.substr(c2 + 1);
  if (file.empty()) refuse_screenshot(spec, "no file name");
  io::check_output_file(file, "--screenshot");  // refused now, not at the end of the drive
  return {t_s, file, camera_mode(camera, "--screenshot")};
}

void check_window_size(int px, const char* option) {
  if (px >= 64 && px <= 16384) return;
  io::Diagnostics d;
  d.add({option, "", 0, std::to_string(px), "a whole number of pixels in [64, 16384]"});
  throw io::InputError(d);
}

int do_drive(const DriveArgs& a) {
  check_window_size(a.width, "--width");
  check_window_size(a.height, "--height");
  const std::optional<std::uint64_t> seed = parse_seed(a.seed);
  const io::Overrides sets = parse_sets(a.sets);
  // Every output path before the window opens, as `run` checks before simulating: what a drive
  // cannot write is refused at its start, not after it.
  io::check_output_folder(a.out);
  if (!a.stats.empty()) io::check_output_file(a.stats, "--stats");
  window::DriveOptions o;
  for (const auto& spec : a.screenshots) o.screenshots.push_back(parse_screenshot(spec));
  const io::Scenario s = io::load_scenario(a.scenario, sets, seed);
  o.out = a.out;
  o.input = !a.input.empty()                           ? a.input
            : s.driver.type == sim::DriverKind::kHuman ? s.driver.human_device
                                                       : "keyboard";
  o.input_map = !a.input_map.empty() ? a.input_map : s.driver.human_input_map;
  o.ghost = a.ghost;
  o.camera = camera_mode(a.camera, "--camera");
  o.autopilot = a.autopilot;
  o.fake_clock = a.fake_clock;
  o.quit_at_s = a.quit_at_s;
  o.stats = a.stats;
  o.width = a.width;
  o.virtual_device = a.virtual_device;
  o.height = a.height;
  return window::run_drive(s, o);
}

}  // namespace

void register_drive(CLI::App& app, int& status) {
  auto a = std::make_shared<DriveArgs>();
  CLI::App* c = app.add_subcommand("drive", "Drive a scenario in real time in a window");
  c->add_option("scenario", a->scenario, "Scenario YAML file")->required();
  c->add_option("-o,--out", a->out, "Output folder (default: out-drive)");
  c->add_option("--input", a->input, "Input device: keyboard, gamepad or wheel")
      ->check(CLI::IsMember({"keyboard", "gamepad", "wheel"}));
  c->add_option("--input-map", a->input_map, "Axis map of a steering wheel and pedals (YAML file)");
  c->add_option("--seed", a->seed, "Seed of the generated route (overrides the scenario's)");
  c->add_option("--set", a->sets, "Override of a scenario key: key.path=value (repeatable)");
  c->add_option("--ghost", a->ghost, "Run folder whose timeseries.csv is drawn as a ghost");
  c->add_option("--camera", a->camera, "Camera: driver, chase or top (key C switches)");
  c->add_flag("--autopilot", a->autopilot, "Start with the automatic driver at the controls");
  c->add_flag("--fake-clock", a->fake_clock, "Step one frame per loop, as fast as it goes (tests)")
      ->group("");
  c->add_option("--quit-at-s", a->quit_at_s, "Simulated time to end at [s] (tests)")->group("");
  c->add_option("--stats", a->stats,
                "File of pacing and drawing figures to write (JSON; benchmarks)")
      ->group("");
  c->add_option("--screenshot", a->screenshots, "Screenshot to take: T_S:CAMERA:FILE.png (tests)")
      ->group("");
  c->add_option("--width", a->width, "Window width [px], 64 to 16384")->group("");
  c->add_option("--virtual", a->virtual_device,
                "Scripted virtual device to attach: wheel or gamepad (tests)")
      ->check(CLI::IsMember({"wheel", "gamepad"}))
      ->group("");
  c->add_option("--height", a->height, "Window height [px], 64 to 16384")->group("");
  c->callback([a, &status] { status = guarded([&] { return do_drive(*a); }); });
}

}  // namespace iwdsim::cli
