// `iwdsim drive` end to end, headless (SDL's offscreen driver) on a fake clock: a drive through
// the first 300 m of the paper route writes the batch run's files and inputs.csv, and a batch
// replay of inputs.csv reproduces its timeseries.csv byte for byte. Bad displays are refused
// with exit status 2 and a hint. The drive loop sends the core's steering torque to the force
// feedback once per physics frame.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "../cli/cli_fixture.hpp"
#include "core/steering_torque.hpp"
#include "input/force_feedback.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"
#include "window/drive_app.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kPaper = std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml";

std::string drive(const fs::path& out, const std::string& extra) {
  return fmt::format("drive '{}' -o '{}' --fake-clock --width 400 --height 225 {}", kPaper,
                     out.string(), extra);
}

// Sets (or, with nullptr, removes) environment variables for the commands a test runs, and puts
// them back afterwards.
class Env {
 public:
  Env(std::initializer_list<std::pair<const char*, const char*>> vars) {
    for (const auto& [k, v] : vars) {
      const char* old = std::getenv(k);
      saved_.push_back({k, old ? std::optional<std::string>(old) : std::nullopt});
      if (v)
        setenv(k, v, 1);
      else
        unsetenv(k);
    }
  }
  ~Env() {
    for (const auto& [k, v] : saved_)
      if (v)
        setenv(k.c_str(), v->c_str(), 1);
      else
        unsetenv(k.c_str());
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// Drives to 300 m with `extra` options, then replays its inputs.csv in batch: the same
// timeseries.csv byte for byte. Returns the drive's summary.
nlohmann::json drive_and_replay(const std::string& name, const std::string& extra) {
  const fs::path d = test::scratch(name);
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}});
  const auto r = test::iwdsim(drive(d / "drive", extra + " --set stop.distance_m=300"), d);
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  for (const char* f : {"summary.json", "timeseries.csv", "inputs.csv", "route.csv",
                        "requirements.csv", "report.html"})
    EXPECT_TRUE(fs::exists(d / "drive" / f)) << f;
  if (!fs::exists(d / "drive" / "summary.json")) return {};
  test::write_text(d / "replay.yaml", fmt::format(R"(
vehicle: {0}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, length_m: 2000, seed: 1 }}
driver: {{ type: replay, file: drive/inputs.csv }}
stop: {{ distance_m: 300 }}
output: {{ rate_hz: 50 }}
)",
                                                  IWDSIM_SOURCE_DIR));
  io::run_batch(io::load_scenario(d / "replay.yaml", {}), d / "replay");
  const std::string a = test::read_text(d / "drive" / "timeseries.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == test::read_text(d / "replay" / "timeseries.csv"))
      << "the replay of inputs.csv differs from the drive";
  return nlohmann::json::parse(test::read_text(d / "drive" / "summary.json"));
}

}  // namespace

// The autopilot drives, through the human driver's hand-over path.
TEST(Drive, AutopilotDriveIsReproducedByItsInputs) {
  const auto s = drive_and_replay("drive-autopilot", "--autopilot");
  EXPECT_EQ(s.value("driver", ""), "human (keyboard)");
  EXPECT_NEAR(s.value("distance_m", 0.0), 300.0, 1.0);
}

// A virtual SDL wheel (joystick API, generic input map) moved by a script.
TEST(Drive, VirtualWheelDriveIsReproducedByItsInputs) {
  const auto s = drive_and_replay("drive-wheel", "--input wheel --virtual wheel");
  EXPECT_EQ(s.value("driver", ""), "human (wheel: iwdsim virtual wheel)");
  EXPECT_NEAR(s.value("distance_m", 0.0), 300.0, 1.0);
}

// A virtual game controller (game-controller API, triggers) moved by a script.
TEST(Drive, VirtualGamepadDriveIsReproducedByItsInputs) {
  const auto s = drive_and_replay("drive-gamepad", "--input gamepad --virtual gamepad");
  EXPECT_EQ(s.value("driver", ""), "human (gamepad: iwdsim virtual gamepad)");
  EXPECT_NEAR(s.value("distance_m", 0.0), 300.0, 1.0);
}

TEST(Drive, NoDisplayIsRefusedWithAHint) {
  const fs::path d = test::scratch("drive-no-display");
  const Env env({{"SDL_VIDEODRIVER", "x11"}, {"DISPLAY", nullptr}, {"WAYLAND_DISPLAY", nullptr}});
  const auto r = test::iwdsim(drive(d / "out", "--quit-at-s 1"), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iwdsim run"), std::string::npos) << r.err;  // the hint
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}

// Without a display and without SDL_VIDEODRIVER, SDL would fall back to its offscreen driver by
// itself: a drive with no window and no keyboard that nobody can end. The offscreen driver is
// taken only when it is named; otherwise the drive is refused like any missing display. (The
// drive is bounded by --quit-at-s on the fake clock, so a fallback ends with status 0, not never.)
TEST(Drive, NoDisplayAndNoDriverNamedIsRefusedNotRunOffscreen) {
  const fs::path d = test::scratch("drive-no-display-no-driver");
  const Env env({{"SDL_VIDEODRIVER", nullptr}, {"DISPLAY", nullptr}, {"WAYLAND_DISPLAY", nullptr}});
  const auto r = test::iwdsim(drive(d / "out", "--quit-at-s 0.5"), d);
  EXPECT_EQ(r.status, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("error: no display for the window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SDL offered only its offscreen driver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SDL_VIDEODRIVER=offscreen"), std::string::npos) << r.err;  // the hint
  EXPECT_NE(r.err.find("iwdsim run"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(d / "out"));
  // Named, the same drive runs headless (as every test here does).
  const Env named({{"SDL_VIDEODRIVER", "offscreen"}});
  const auto ok = test::iwdsim(drive(d / "out", "--quit-at-s 0.5"), d);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
}

// Outputs the drive writes during or after it (--screenshot, --stats) are checked at its start:
// an unwritable one is refused before the window opens (exit status 2, nothing written), not
// after the person has driven. The corpus (tests/cli/bad_input/cases.yaml, drive_*) holds the
// malformed ones; these are the writable and unwritable pair of each, end to end.
TEST(Drive, UnwritableScreenshotOrStatsIsRefusedAtTheStart) {
  const fs::path d = test::scratch("drive-unwritable-outputs");
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}});
  test::write_text(d / "file", "a file, not a folder\n");
  for (const std::string opt : {"--screenshot 0.2:top:", "--stats "}) {
    const std::string bad = opt + (d / "file" / "x.out").string();
    const auto r = test::iwdsim(drive(d / "out", "--quit-at-s 0.5 " + bad), d);
    EXPECT_EQ(r.status, 2) << opt << r.err;
    EXPECT_NE(r.err.find("which is not a folder"), std::string::npos) << opt << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << opt;
  }
  const auto r = test::iwdsim(drive(d / "out", fmt::format("--quit-at-s 0.5 --screenshot "
                                                           "0.2:top:'{}' --stats '{}'",
                                                           (d / "shots" / "top.png").string(),
                                                           (d / "stats.json").string())),
                              d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "shots" / "top.png"));
  const auto stats = nlohmann::json::parse(test::read_text(d / "stats.json"));
  EXPECT_EQ(stats.value("physics_frames", 0), 50);
}

TEST(Drive, OpenGlBelow33IsRefusedWithAHint) {
  const fs::path d = test::scratch("drive-gl30");
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}, {"MESA_GL_VERSION_OVERRIDE", "3.0"}});
  const auto r = test::iwdsim(drive(d / "out", "--quit-at-s 1"), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("OpenGL"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iwdsim run"), std::string::npos) << r.err;
}

// Real key events through X: Xvfb, xdotool, the keyboard model, the pedal law, Escape to quit.
TEST(Drive, KeyboardThroughXvfbDrivesAndEscapeQuits) {
  const fs::path d = test::scratch("drive-x11-keys");
  const Env env({{"SDL_VIDEODRIVER", "x11"}});
  const std::string cmd = fmt::format(
      "xvfb-run -a -s '-screen 0 1280x720x24' bash '{0}/tests/window/x11_keys.sh' '{1}' "
      "'{0}/scenarios/paper-8x8-soil.yaml' '{2}' > '{2}.log' 2>&1",
      IWDSIM_SOURCE_DIR, IWDSIM_EXE, (d / "out").string());
  const int rc = std::system(cmd.c_str());
  const std::string log = test::read_text(d / "out.log");
  ASSERT_EQ(rc, 0) << log << test::read_text(d / "out.stderr");
  EXPECT_NE(log.find("drive exit 0"), std::string::npos) << log;
  io::Diagnostics diag;
  const io::CsvTable t = io::read_csv(d / "out" / "inputs.csv", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  int pressed = 0;
  for (const auto& row : t.rows) pressed += row[1] > 0.5;  // h, the accelerator held
  std::printf("%d of %zu frames with the accelerator above half\n", pressed, t.rows.size());
  EXPECT_GE(pressed, 50);
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(t.rows.back()[1], 0.0);  // released before Escape
  const auto s = nlohmann::json::parse(test::read_text(d / "out" / "summary.json"));
  EXPECT_GT(s["distance_m"].get<double>(), 1.0);
}

// The drive loop sends the force feedback the core's steering torque (docs/model.md §1.3) once
// per physics frame: a scripted drive of the paper route's first 6 s (standing braked and
// straight, then accelerating, steering left, then right), with a FakeForceFeedback in place of
// the device's, against a plain session stepped with the same inputs.
TEST(Drive, ForceFeedbackGetsTheSteeringTorqueOfEveryPhysicsFrame) {
  const fs::path d = test::scratch("drive-force-feedback");
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}});
  const sim::Scenario scenario = io::load_scenario(kPaper, {});
  const auto script = [](double t) {
    core::DriverInput in;
    if (t < 0.5) {
      in.brake = 0.3;  // standing, straight ahead
      return in;
    }
    in.motor_command = 0.6;
    // Steering-wheel angle [rad], positive left: straight to 2 s, left by 2.5 s, held, through
    // the centre to the right by 4.5 s, held.
    const double a = 0.6;
    if (t < 2.0)
      in.steer_wheel_rad = 0.0;
    else if (t < 2.5)
      in.steer_wheel_rad = a * (t - 2.0) / 0.5;
    else if (t < 3.5)
      in.steer_wheel_rad = a;
    else if (t < 4.5)
      in.steer_wheel_rad = a - 2.0 * a * (t - 3.5);
    else
      in.steer_wheel_rad = -a;
    return in;
  };
  window::DriveOptions opt;
  opt.out = d / "drive";
  opt.width = 320;
  opt.height = 180;
  opt.fake_clock = true;
  opt.quit_at_s = 6.0;
  opt.script = script;
  auto fake = std::make_shared<input::FakeForceFeedback>();
  opt.force_feedback = fake;
  ASSERT_EQ(window::run_drive(scenario, opt), 0);

  // The same frames again, without the window: the session the drive steps, with the script's
  // input held over each frame; the torque from the outputs at the end of the frame.
  sim::Scenario replay_spec = scenario;
  replay_spec.stop.open_end = true;
  sim::HandlingMaps maps;
  sim::Session replay(replay_spec, maps);
  std::vector<double> expected, steer, speed;
  while (replay.time_s() < opt.quit_at_s - 1e-9) {
    const core::DriverInput in = script(replay.time_s());
    replay.step(in);
    expected.push_back(core::steering_torque_nm(replay.model().def().steering_feel, replay.model(),
                                                in.steer_wheel_rad, replay.outputs()));
    steer.push_back(in.steer_wheel_rad);
    speed.push_back(replay.state().speed_mps());
  }
  ASSERT_EQ(expected.size(), 600u);
  io::Diagnostics diag;
  const io::CsvTable inputs = io::read_csv(opt.out / "inputs.csv", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(inputs.rows.size(), expected.size()) << "physics frames of the drive";
  ASSERT_EQ(fake->torques_nm.size(), expected.size()) << "one torque per physics frame";
  ASSERT_EQ(fake->levels.size(), expected.size());
  double largest = 0.0, standing = 0.0;
  int left = 0, right = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    // The same physics, frame by frame, bit for bit (the drive is reproduced by its inputs).
    EXPECT_EQ(fake->torques_nm[i], expected[i])
        << "frame " << i << " (t " << 0.01 * static_cast<double>(i + 1) << " s)";
    largest = std::max(largest, std::fabs(fake->torques_nm[i]));
    // Standing still and straight ahead: no torque on the wheel.
    if (i < 50) {
      EXPECT_LT(speed[i], 0.01) << "frame " << i << ": not standing";
      EXPECT_NEAR(fake->torques_nm[i], 0.0, 1e-6) << "frame " << i;
      EXPECT_EQ(fake->levels[i], 0) << "frame " << i;
      standing = std::max(standing, std::fabs(fake->torques_nm[i]));
    }
    // Moving and steered: the tyres turn the wheel back towards the centre (self-aligning,
    // positive torque turns the wheel left), opposite to the steering.
    if (speed[i] > 1.0 && std::fabs(steer[i]) > 0.3) {
      EXPECT_LT(fake->torques_nm[i] * steer[i], 0.0)
          << "frame " << i << ": torque " << fake->torques_nm[i] << " N·m, steering " << steer[i]
          << " rad";
      (steer[i] > 0 ? left : right) += 1;
    }
  }
  std::printf(
      "steering torque: largest %.3f N·m, standing straight at most %.3g N·m; %d frames "
      "steered left, %d right at speed\n",
      largest, standing, left, right);
  EXPECT_GT(largest, 0.5);
  EXPECT_GE(left, 50);
  EXPECT_GE(right, 50);
}

// SIGINT and SIGTERM at each named point of a drive (io::checkpoint: during the simulation,
// between the files being written, just before the swap), over the result of an earlier drive:
// exit status 130 or 143, the earlier result byte for byte as it was, no temporary folder or
// lock left beside it.
TEST(Drive, SignalsLeaveThePreviousResultAndNoDebris) {
  const fs::path d = test::scratch("drive-signals");
  const fs::path parent = d / "results", out = parent / "out";
  fs::create_directories(parent);
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}});
  ASSERT_EQ(test::iwdsim(drive(out, "--autopilot --set stop.distance_m=3"), d).status, 0);
  const auto files_of = [](const fs::path& dir) {
    std::map<std::string, std::string> f;
    for (const auto& e : fs::directory_iterator(dir)) f[e.path().filename()] = test::read_text(e);
    return f;
  };
  const auto before = files_of(out);
  ASSERT_TRUE(before.count("manifest.json") && before.count("inputs.csv"));
  for (const std::string sig : {"INT", "TERM"})
    for (const std::string point : {"simulation", "between-files", "swap"}) {
      const std::string what = sig + " at " + point;
      const auto r =
          test::iwdsim(drive(out, "--autopilot --set stop.distance_m=6"), d,
                       "IWDSIM_TEST_SIGNAL_AT=" + point + " IWDSIM_TEST_SIGNAL=" + sig +
                           (point == "simulation" ? " IWDSIM_TEST_SIGNAL_COUNT=20" : ""));
      EXPECT_EQ(r.status, sig == "INT" ? 130 : 143) << what << "\n" << r.err;
      EXPECT_NE(r.err.find("interrupted by SIG" + sig), std::string::npos) << what << r.err;
      std::set<std::string> names;
      for (const auto& e : fs::directory_iterator(parent)) names.insert(e.path().filename());
      EXPECT_EQ(names, std::set<std::string>{"out"}) << what;
      EXPECT_TRUE(files_of(out) == before) << what;
    }
}

// A --ghost folder that holds no usable timeseries.csv is refused before the window opens:
// exit status 2, the file and what is wrong, a hint, and no output folder.
TEST(Drive, BadGhostIsRefusedBeforeTheWindowOpens) {
  const fs::path d = test::scratch("drive-bad-ghost");
  const Env env({{"SDL_VIDEODRIVER", "offscreen"}});
  struct Case {
    const char* name;
    const char* csv;  // nullptr: no timeseries.csv at all
    const char* says;
  };
  const Case cases[] = {
      {"missing", nullptr, "timeseries.csv: found no readable file"},
      {"columns", "t_s,x_m\n0,0\n", "no t_s, x_m, y_m, yaw_rad, s_m columns"},
      {"time", "t_s,s_m,x_m,y_m,yaw_rad\n0,0,0,0,0\n1,1,1,0,0\n1,2,2,0,0\n",
       "data row 3: t_s = 1 after 1; allowed times that increase"},
      {"nan", "t_s,s_m,x_m,y_m,yaw_rad\n0,0,0,0,0\n1,1,nan,0,0\n",
       "timeseries.csv:3: x_m: found 'nan'"},
      {"empty", "t_s,s_m,x_m,y_m,yaw_rad\n", "no data rows"},
  };
  for (const Case& c : cases) {
    const fs::path g = d / c.name;
    fs::create_directories(g);
    if (c.csv) test::write_text(g / "timeseries.csv", c.csv);
    const fs::path out = d / (std::string("out-") + c.name);
    const auto r = test::iwdsim(
        drive(out, fmt::format("--autopilot --ghost '{}' --set stop.distance_m=3", g.string())), d);
    EXPECT_EQ(r.status, 2) << c.name << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.name << r.err;
    EXPECT_NE(r.err.find("hint: --ghost names the folder of an earlier run"), std::string::npos)
        << c.name << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}
