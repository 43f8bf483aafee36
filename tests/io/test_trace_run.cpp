// Trace runs of the paper's 8x8 (docs/model.md §7.1, §7.2): on a short synthetic trace it stays
// inside the EPA band; a speed it can never reach shows as time outside the band, not as an
// error; the run ends with the trace and gives the same bytes twice; other runs' summaries have
// no drive_quality.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/diagnostics.hpp"
#include "io/scenario.hpp"

namespace iwdsim {
namespace {

namespace fs = std::filesystem;

// Standing 2 s, 0 → 10 m/s at 0.5 m/s² (20 s), 10 m/s for 10 s, 10 → 0 at 1 m/s² (10 s), standing
// 3 s: 45 s, 250 m, the grade rising to 2 % by 100 m, held to 200 m, level again at 250 m.
const char* kGentle =
    "cycSecs,cycMps,cycGrade,cycRoadType\n"
    "0,0,0,0\n2,0,0,0\n22,10,0.02,0\n32,10,0.02,0\n42,0,0,0\n45,0,0,0\n";
// 0 → 40 m/s (144 km/h) over 40 s, held 10 s: above the 8x8's 95 km/h.
const char* kTooFast = "t_s,speed_mps\n0,0\n40,40\n50,40\n";

fs::path scenario(const fs::path& dir, const std::string& trace_csv,
                  const std::string& extra = "") {
  fs::create_directories(dir);
  std::ofstream(dir / "trace.csv") << trace_csv;
  std::ofstream(dir / "s.yaml") << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                                << "driver: { type: trace, file: trace.csv" << extra << " }\n"
                                << "solver: { frame_s: 0.01 }\n"
                                << "output: { rate_hz: 10 }\n";
  return dir / "s.yaml";
}

nlohmann::json summary(const fs::path& out) {
  return nlohmann::json::parse(test::read_text(out / "summary.json"));
}

TEST(TraceRun, PaperEightByEightStaysInsideTheBandOfAGentleTrace) {
  const fs::path d = test::scratch("trace-run-gentle");
  const io::Scenario s = io::load_scenario(scenario(d, kGentle), {});
  EXPECT_EQ(s.route_description, "straight road with the trace's grade, mu 0.8, f 0.015");
  io::run_batch(s, d / "out");
  const auto j = summary(d / "out");
  EXPECT_EQ(j["stop_reason"], "end of trace");
  EXPECT_NEAR(j["duration_s"].get<double>(), 45.0, 1e-6);
  const auto& q = j["drive_quality"];
  std::printf(
      "gentle trace: outside %g s, RMSSE %g km/h, ER %g %%, DR %g %%, EER %g %%, ASCR %g "
      "%%, IWR %g %%, distance %g m\n",
      q["time_outside_band_s"].get<double>(), q["rmsse_kmh"].get<double>(),
      q["er_pct"].get<double>(), q["dr_pct"].get<double>(), q["eer_pct"].get<double>(),
      q["ascr_pct"].get<double>(), q["iwr_pct"].get<double>(), j["distance_m"].get<double>());
  EXPECT_EQ(q["time_outside_band_s"].get<double>(), 0.0);
  EXPECT_EQ(q["band_excursions"].get<long>(), 0);
  EXPECT_EQ(q["samples"].get<long>(), 451);
  EXPECT_LT(q["rmsse_kmh"].get<double>(), 1.0);
  EXPECT_LT(std::fabs(q["dr_pct"].get<double>()), 1.0);
  EXPECT_LT(std::fabs(q["er_pct"].get<double>()), 3.0);
  EXPECT_NEAR(q["target"]["distance_m"].get<double>(), 250.0, 0.1);
  EXPECT_NEAR(j["distance_m"].get<double>(), 250.0, 2.5);
  // The road-load terms: A = f m g = 0.015 · 25000 · 9.80665, C = ½ · 1.2 · 6.
  EXPECT_NEAR(q["road_load"]["a_n"].get<double>(), 3677.49375, 1e-9);
  EXPECT_NEAR(q["road_load"]["c_n_per_mps2"].get<double>(), 3.6, 1e-12);
  // The climb is there: grade work in the energy balance.
  EXPECT_GT(j["energy"]["balance"]["grade_kwh"].get<double>(), 0.0);
}

TEST(TraceRun, AnUnreachableSpeedIsTimeOutsideTheBandNotAnError) {
  const fs::path d = test::scratch("trace-run-too-fast");
  io::run_batch(io::load_scenario(scenario(d, kTooFast), {}), d / "out");
  const auto j = summary(d / "out");
  EXPECT_EQ(j["stop_reason"], "end of trace");
  const auto& q = j["drive_quality"];
  std::printf(
      "unreachable trace: outside %g s in %ld excursions, worst %g km/h, max speed %g "
      "km/h\n",
      q["time_outside_band_s"].get<double>(), q["band_excursions"].get<long>(),
      q["worst_excursion_kmh"].get<double>(), j["max_speed_kmh"].get<double>());
  // Above 95 km/h + 2 mph at the latest from 30 s on the trace is out of reach.
  EXPECT_GT(q["time_outside_band_s"].get<double>(), 15.0);
  EXPECT_GE(q["band_excursions"].get<long>(), 1);
  EXPECT_GT(q["worst_excursion_kmh"].get<double>(), 144.0 - 96.0 - 3.3);
  EXPECT_LT(j["max_speed_kmh"].get<double>(), 96.0);
}

TEST(TraceRun, TwoRunsGiveTheSameBytes) {
  const fs::path d = test::scratch("trace-run-twice");
  const io::Scenario s = io::load_scenario(scenario(d, kGentle), {});
  io::run_batch(s, d / "a");
  io::run_batch(s, d / "b");
  for (const char* f : {"timeseries.csv", "route.csv", "requirements.csv"})
    EXPECT_TRUE(test::read_text(d / "a" / f) == test::read_text(d / "b" / f)) << f;
  auto a = summary(d / "a"), b = summary(d / "b");
  for (auto* j : {&a, &b}) {
    (*j)["solver"].erase("wall_s");
    (*j)["solver"].erase("realtime_factor");
  }
  EXPECT_EQ(a.dump(), b.dump());
  // The driver's record: the trace, the target and the band, in km/h.
  const std::string ts = test::read_text(d / "a" / "timeseries.csv");
  const std::string header = ts.substr(0, ts.find('\n'));
  for (const char* c :
       {"trace_speed_kmh", "driver_target_speed_kmh", "trace_band_low_kmh", "trace_band_high_kmh"})
    EXPECT_NE(header.find(c), std::string::npos) << header;
}

TEST(TraceRun, DriverKeysAreReadAndCheckedAndTheRouteMayBeGiven) {
  const fs::path d = test::scratch("trace-run-keys");
  const io::Scenario s =
      io::load_scenario(scenario(d, kGentle, ", preview_s: 0.5, speed_gain_per_s: 1.5"), {});
  EXPECT_EQ(s.driver.trace_params.preview_s, 0.5);
  EXPECT_EQ(s.driver.trace_params.speed_gain_per_s, 1.5);
  try {
    io::load_scenario(scenario(d, kGentle, ", preview_s: 5"), {});
    FAIL() << "preview_s 5 accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2: driver.preview_s: found 5; allowed a number "
                                         "in [0, 2]"),
              std::string::npos)
        << e.what();
  }
  try {
    std::ofstream(d / "s.yaml") << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                                << "driver: { type: trace }\n";
    io::load_scenario(d / "s.yaml", {});
    FAIL() << "a trace driver without file accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("driver.file: found no value (missing key); allowed a "
                                         "path to a speed-trace CSV file"),
              std::string::npos)
        << e.what();
  }
  // A bad trace file is the file's error, at its line.
  try {
    io::load_scenario(scenario(d, "t_s,speed_mps\n0,0\n1,-2\n"), {});
    FAIL() << "a negative speed accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trace.csv:3: speed_mps: found -2 m/s"), std::string::npos)
        << e.what();
  }
  // With a route of its own the run drives that road.
  std::ofstream(d / "trace.csv") << kGentle;
  std::ofstream(d / "s.yaml")
      << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
      << "route: { constant: { length_m: 5000, mu: 0.8, f: 0.02, grade: 0 } }\n"
      << "driver: { type: trace, file: trace.csv }\n";
  const io::Scenario r = io::load_scenario(d / "s.yaml", {});
  EXPECT_EQ(r.route->at(100.0).f, 0.02);
}

}  // namespace
}  // namespace iwdsim
