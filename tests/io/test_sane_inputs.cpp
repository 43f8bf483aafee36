// Nonsense that the readers used to accept with exit status 0 (hardening issue, defect 11): a stop
// time shorter than a frame, tolerances the integrator cannot keep, a centre of mass outside the
// axles. Each is refused before the run, on the line of its key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/diagnostics.hpp"
#include "io/scenario.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

fs::path folder(const std::string& name) {
  const auto d = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The problems of loading `text` as scenario s.yaml, one per line ("" when it loads).
std::string problems(const fs::path& dir, const std::string& text, const Overrides& sets = {}) {
  std::ofstream(dir / "s.yaml") << text;
  try {
    load_scenario(dir / "s.yaml", sets);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

const std::string kVehicle =
    std::string("vehicle: ") + IWDSIM_SOURCE_DIR + "/vehicles/paper-8x8.yaml\n";
const std::string kRoute = "route: { constant: { length_m: 100 } }\ndriver: { type: open_loop }\n";

// stop.time_s 1e-9 ended the paper run before its first frame and reported its figures of
// nothing (a motor outlet of -273.15 °C): a stop time is at least one frame.
TEST(SaneInputs, StopTimeShorterThanAFrameIsRefusedAtItsLine) {
  const fs::path d = folder("sane-stop-time");
  const std::string s =
      problems(d, kVehicle + kRoute + "solver: { frame_s: 0.01 }\nstop:\n  time_s: 1.0e-9\n");
  EXPECT_NE(s.find("s.yaml:6: stop.time_s: found 1e-09 (shorter than one frame, solver.frame_s "
                   "= 0.01 s); allowed a number >= 0.01"),
            std::string::npos)
      << s;
  // The bound follows the frame; one frame is allowed.
  EXPECT_NE(problems(d, kVehicle + kRoute + "solver: { frame_s: 0.1 }\nstop: { time_s: 0.05 }\n")
                .find("allowed a number >= 0.1"),
            std::string::npos);
  EXPECT_EQ(problems(d, kVehicle + kRoute + "solver: { frame_s: 0.01 }\nstop: { time_s: 0.01 }\n"),
            "");
  // Through --set as well, named as the option.
  EXPECT_NE(problems(d, kVehicle + kRoute + "stop: { time_s: 1 }\n", {{"stop.time_s", "1e-9"}})
                .find("--set stop.time_s=1e-9: found 1e-09 (shorter than one frame"),
            std::string::npos);
}

// atol 1e30 left a 1 % (on other runs 19 %) energy balance error without a word: the error
// control lets go. The tolerances have the bounds the measured balance errors give.
TEST(SaneInputs, SolverTolerancesAreBoundedWhereTheBalanceStillCloses) {
  const fs::path d = folder("sane-tolerances");
  const std::string stop = "stop: { time_s: 1 }\n";
  std::string s = problems(d, kVehicle + kRoute + "solver:\n  atol: 1e30\n" + stop);
  EXPECT_NE(s.find("s.yaml:5: solver.atol: found 1e30; allowed a number in [1e-14, 0.001]"),
            std::string::npos)
      << s;
  s = problems(d, kVehicle + kRoute + "solver: { atol: 1e-300 }\n" + stop);
  EXPECT_NE(s.find("solver.atol: found 1e-300; allowed a number in [1e-14, 0.001]"),
            std::string::npos)
      << s;
  s = problems(d, kVehicle + kRoute + "solver: { rtol: 0.01 }\n" + stop);
  EXPECT_NE(s.find("solver.rtol: found 0.01; allowed a number in [1e-10, 0.001]"),
            std::string::npos)
      << s;
  EXPECT_EQ(problems(d, kVehicle + kRoute + "solver: { rtol: 1.0e-3, atol: 1.0e-3 }\n" + stop), "");
}

std::string vehicle_text() {
  std::ifstream in(std::string(IWDSIM_SOURCE_DIR) + "/vehicles/paper-8x8.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

// A centre of mass 100 m ahead of the front axle ran with the rear wheels unloaded throughout:
// standing, every wheel must carry load, so the centre of mass lies strictly between the last
// and the first axle, and above the road. The line is the key's, in the vehicle file.
TEST(SaneInputs, CentreOfMassOutsideTheAxlesIsRefusedAtItsLine) {
  const fs::path d = folder("sane-com");
  const std::string scenario =
      "vehicle: v.yaml\nroute: { constant: { length_m: 100 } }\ndriver: { type: open_loop }\n"
      "stop: { time_s: 1 }\n";
  const std::string v = vehicle_text();
  std::ofstream(d / "v.yaml") << with(v, "cg_x_from_rear_m: 2.312", "cg_x_from_rear_m: 104.6");
  std::string s = problems(d, scenario);
  EXPECT_NE(s.find("v.yaml:6: vehicle.cg_x_from_rear_m: found 104.6 (not behind the first axle, "
                   "axles[0].x_from_rear_m = 4.625); allowed a number in (0, 4.625)"),
            std::string::npos)
      << s;
  std::ofstream(d / "v.yaml") << with(v, "cg_x_from_rear_m: 2.312", "cg_x_from_rear_m: -1");
  s = problems(d, scenario);
  EXPECT_NE(s.find("v.yaml:6: vehicle.cg_x_from_rear_m: found -1 (not ahead of the last axle, "
                   "axles[3].x_from_rear_m = 0); allowed a number in (0, 4.625)"),
            std::string::npos)
      << s;
  // On an axle is outside too: that axle carries the whole weight.
  std::ofstream(d / "v.yaml") << with(v, "cg_x_from_rear_m: 2.312", "cg_x_from_rear_m: 0");
  EXPECT_NE(problems(d, scenario).find("vehicle.cg_x_from_rear_m: found 0 (not ahead"),
            std::string::npos);
  std::ofstream(d / "v.yaml") << with(v, "cg_height_m: 1.4", "cg_height_m: 0");
  s = problems(d, scenario);
  EXPECT_NE(s.find("v.yaml:7: vehicle.cg_height_m: found 0; allowed a number in [0.1, 10]"),
            std::string::npos)
      << s;
  std::ofstream(d / "v.yaml") << v;
  EXPECT_EQ(problems(d, scenario), "");
}

}  // namespace
}  // namespace iwdsim::io
