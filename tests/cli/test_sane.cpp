// Nonsense accepted with exit 0 and messages that misled (hardening issue, defects 11 and 12),
// through the iwdsim binary: refused inputs exit 2 on one located line, before the run, in `check`
// as in `run`; a result the run's own checks doubt exits 0 with `warning:` lines and
// summary.json `warnings`; a failure in the automatic driver's handling-map tests says so.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = IWDSIM_SOURCE_DIR;
const std::string kTruck = kSrc + "/vehicles/truck-4x4.yaml";

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

}  // namespace

TEST(Sane, StopTimeShorterThanAFrameExits2InRunAndCheck) {
  const fs::path d = test::scratch("sane-stop");
  const std::string paper = test::read_text(kSrc + "/scenarios/paper-8x8-soil.yaml");
  test::write_text(d / "s.yaml", with(with(paper, "../vehicles/", kSrc + "/vehicles/"),
                                      "stop: { distance_m: 2000 }", "stop: { time_s: 1e-9 }"));
  for (const std::string& cmd :
       {"check " + (d / "s.yaml").string(),
        "run " + (d / "s.yaml").string() + " -o " + (d / "out").string()}) {
    const auto r = test::iwdsim(cmd, d);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
    EXPECT_TRUE(has(r.err,
                    "s.yaml:8: stop.time_s: found 1e-09 (shorter than one frame, "
                    "solver.frame_s = 0.01 s); allowed a number >= 0.01"))
        << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Sane, RunWarningsGoToStderrAndSummaryWithExit0) {
  const fs::path d = test::scratch("sane-warnings");
  const std::string base = "vehicle: " + kTruck +
                           "\nroute: { constant: { length_m: 5000, mu: 1.0 } }\n"
                           "initial: { speed_kmh: 40 }\nstop: { time_s: 8 }\n"
                           "output: { rate_hz: 0 }\n";
  test::write_text(d / "turn.yaml", base +
                                        "driver: { type: open_loop, h: [[0, 0.3]], "
                                        "steer_wheel_rad: [[0, 0], [1, 4]] }\n");
  auto r = test::iwdsim("run " + (d / "turn.yaml").string() + " --set vehicle.cg_height_m=2.5 -o " +
                            (d / "turn").string(),
                        d);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.err, "\nwarning: wheel 1L lifted (fz <= 0) for ") ||
              r.err.rfind("warning: wheel 1L lifted", 0) == 0)
      << r.err;
  EXPECT_TRUE(has(r.err, "warning: vehicle off the road: ")) << r.err;
  auto j = nlohmann::json::parse(test::read_text(d / "turn" / "summary.json"));
  ASSERT_TRUE(j["warnings"].is_array());
  EXPECT_GE(j["warnings"].size(), 3u) << j["warnings"].dump();
  EXPECT_TRUE(has(j["warnings"][0].get<std::string>(), "wheel 1L lifted")) << j["warnings"].dump();

  test::write_text(d / "straight.yaml", base + "driver: { type: open_loop, h: [[0, 0.3]] }\n");
  r = test::iwdsim("run " + (d / "straight.yaml").string() + " -o " + (d / "straight").string(), d);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(has(r.err, "warning:")) << r.err;
  j = nlohmann::json::parse(test::read_text(d / "straight" / "summary.json"));
  EXPECT_EQ(j["warnings"], nlohmann::json::array());
}

// The failure happened in a test manoeuvre of the automatic driver's handling map, before the
// run: its state was printed as if it were the run's.
TEST(Sane, FailureInAHandlingMapTestIsToldAsTheTests) {
  const fs::path d = test::scratch("sane-map");
  test::write_text(d / "s.yaml", "vehicle: " + kTruck +
                                     "\nroute: { constant: { length_m: 100 } }\n"
                                     "driver: { type: auto }\nstop: { time_s: 1 }\n");
  const auto r = test::iwdsim("run " + (d / "s.yaml").string() +
                                  " --set vehicle.tyre.sigma0=1e-3"
                                  " --set vehicle.wheel_inertia_kgm2=0.1"
                                  " --set vehicle.motor.rotor_inertia_kgm2=0 -o " +
                                  (d / "out").string(),
                              d);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(has(r.err,
                  "error: numerical failure in the automatic driver's handling-map test: "
                  "ramp steer (quasi-steady turn) at 1.5 m/s, at t = "))
      << r.err;
  EXPECT_TRUE(has(r.err, "s of that test (before the run started)")) << r.err;
  EXPECT_TRUE(has(r.err, "\n  the test's state: vx = 1.5")) << r.err;  // 1.50117 m/s
  EXPECT_FALSE(has(r.err, "\n  state: ")) << r.err;                    // not the run's state
  EXPECT_FALSE(has(r.err, "error: numerical failure at t =")) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Sane, RoadLengthsBeyondTheRouteResolutionExit2AndNoRouteIsWritten) {
  const fs::path d = test::scratch("sane-road");
  test::write_text(d / "r.yaml",
                   with(test::read_text(kSrc + "/roads/soil-compacted.yaml"),
                        "correlation_length_m: 80 ", "correlation_length_m: 1e-200 "));
  auto r = test::iwdsim("check " + (d / "r.yaml").string(), d);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.err,
                  "r.yaml:25: curvature.correlation.correlation_length_m: found 1e-200; "
                  "allowed a number in [1, 1e+07]"))
      << r.err;
  r = test::iwdsim("route --road-file " + (d / "r.yaml").string() + " --length-m 100 -o " +
                       (d / "x.csv").string(),
                   d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.csv"));
}

TEST(Sane, NonFiniteCommandLineNumbersSayFiniteAndTheRange) {
  const fs::path d = test::scratch("sane-cli-numbers");
  const std::string out = " -o " + (d / "x.csv").string();
  auto r = test::iwdsim("route --road gravel --length-m inf" + out, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "--length-m: found inf; allowed a finite number in (0, 1e+07]")) << r.err;
  EXPECT_FALSE(has(r.err, "--spacing-m")) << r.err;  // one problem, one line
  r = test::iwdsim("route --road gravel --length-m 100 --spacing-m inf" + out, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "--spacing-m: found inf; allowed a finite number > 0")) << r.err;
}

// Cross-field vehicle errors point at the line of the key concerned, in `check` and `run`.
TEST(Sane, CentreOfMassAheadOfTheAxlesIsToldAtItsLine) {
  const fs::path d = test::scratch("sane-com");
  test::write_text(d / "v.yaml",
                   with(test::read_text(kTruck), "cg_x_from_rear_m: 1.8", "cg_x_from_rear_m: 104"));
  auto r = test::iwdsim("check " + (d / "v.yaml").string(), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err,
                  "v.yaml:6: cg_x_from_rear_m: found 104 (not behind the first axle, "
                  "axles[0].x_from_rear_m = 4); allowed a number in (0, 4)"))
      << r.err;
  test::write_text(d / "s.yaml",
                   "vehicle: v.yaml\nroute: { constant: { length_m: 100 } }\n"
                   "driver: { type: open_loop }\nstop: { time_s: 1 }\n");
  r = test::iwdsim("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "v.yaml:6: vehicle.cg_x_from_rear_m: found 104")) << r.err;
}
