// The session layer (docs/architecture.md), driven in-process: the paper run's bytes are pinned,
// runs on several threads give the bytes of the same runs one after another, a snapshot
// restored mid-run continues bit for bit, replays reproduce a run, and the stop rules end runs
// where they say.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/scenario.hpp"
#include "io/summary.hpp"
#include "io/timeseries_recorder.hpp"
#include "sim/session.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kPaper = std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml";

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) h = (h ^ ch) * 0x100000001b3ULL;
  return h;
}

// summary.json without the fields that hold wall-clock time.
nlohmann::json untimed_summary(const fs::path& dir) {
  auto j = nlohmann::json::parse(test::read_text(dir / "summary.json"));
  j["solver"].erase("wall_s");
  j["solver"].erase("realtime_factor");
  return j;
}

// Rows (t [s], s [m]) of a timeseries.csv.
std::vector<std::pair<double, double>> time_distance(const fs::path& file) {
  std::istringstream in(test::read_text(file));
  std::string line;
  std::getline(in, line);  // header: t_s,s_m,...
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    double t = 0, s = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &t, &s) == 2) rows.emplace_back(t, s);
  }
  return rows;
}

// Range (max − min) of the running average s/t [km/h] over rows with s in [d − window, d].
double running_average_range(const std::vector<std::pair<double, double>>& rows, double d,
                             double window) {
  double lo = 1e300, hi = -1e300;
  for (const auto& [t, s] : rows)
    if (t > 0 && s >= d - window && s <= d) {
      lo = std::min(lo, s / t * 3.6);
      hi = std::max(hi, s / t * 3.6);
    }
  return hi - lo;
}

}  // namespace

// Determinism guard (as Box2D's): the bytes of the paper run's timeseries.csv, seed 1. If this
// changes, the paper run changed: re-pin only in a commit that says why and gives the paper
// figures over seeds 1-10 before and after (docs/validation.md).
TEST(Session, PaperRunTimeseriesHasThePinnedHash) {
  const fs::path d = test::scratch("session-pinned");
  const io::Scenario s = io::load_scenario(kPaper, {}, 1);
  io::run_batch(s, d);
  const std::uint64_t h = fnv1a(test::read_text(d / "timeseries.csv"));
  std::printf("FNV-1a of the paper run's timeseries.csv, seed 1: 0x%016llx\n",
              static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0xd9d0fc474e4b1912ULL);  // the run before the session layer, byte for byte
}

// Runs on four threads at once give the bytes of the same runs one after another.
TEST(Session, ParallelRunsGiveTheBytesOfSequentialRuns) {
  const fs::path d = test::scratch("session-threads");
  const std::vector<std::uint64_t> seeds = {1, 2, 3, 4};
  const io::Overrides set = {{"stop.distance_m", "400"}, {"output.rate_hz", "25"}};
  const auto run_all = [&](const std::string& tag, bool parallel) {
    sim::HandlingMaps maps;  // one per pass, shared by its runs
    std::vector<std::thread> threads;
    for (std::uint64_t seed : seeds) {
      const auto job = [&, seed] {
        io::BatchOptions opt;
        opt.handling_maps = &maps;
        io::run_batch(io::load_scenario(kPaper, set, seed), d / fmt::format("{}-{}", tag, seed),
                      opt);
      };
      if (parallel)
        threads.emplace_back(job);
      else
        job();
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(maps.measured(), 1);
  };
  run_all("one", false);
  run_all("four", true);
  for (std::uint64_t seed : seeds) {
    const fs::path a = d / fmt::format("one-{}", seed), b = d / fmt::format("four-{}", seed);
    for (const char* f : {"timeseries.csv", "route.csv", "requirements.csv"})
      EXPECT_TRUE(test::read_text(a / f) == test::read_text(b / f)) << f << " seed " << seed;
    EXPECT_EQ(untimed_summary(a), untimed_summary(b)) << "seed " << seed;
  }
  // Different seeds are different routes.
  EXPECT_FALSE(test::read_text(d / "one-1" / "timeseries.csv") ==
               test::read_text(d / "one-2" / "timeseries.csv"));
}

// Snapshot at 60 s, run to the end, restore, run to the end again: the files of the second
// ending are those of an uninterrupted run.
TEST(Session, SnapshotRestoredMidRunContinuesBitForBit) {
  const fs::path d = test::scratch("session-snapshot");
  const io::Scenario s = io::load_scenario(kPaper, {}, 1);
  io::run_batch(s, d / "straight");

  fs::create_directories(d / "restored");
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  io::TimeseriesRecorder rec(d / "restored" / "timeseries.csv", session.model(), session.driver(),
                             std::lround(1.0 / (s.output.rate_hz * s.solver.frame_s)));
  session.add_observer(rec);
  while (session.time_s() < 60.0 - 1e-9) session.step();
  const sim::Session::Snapshot at60 = session.snapshot();
  while (!session.done()) session.step();
  const sim::RunResult first = session.finish();
  const double first_distance = first.distance_m;
  session.restore(at60);
  EXPECT_NEAR(session.time_s(), 60.0, 1e-9);
  EXPECT_FALSE(session.done());
  while (!session.done()) session.step();
  sim::RunResult r = session.finish();
  rec.commit();
  io::write_run_outputs(session, r, d / "restored");
  EXPECT_EQ(r.distance_m, first_distance);
  for (const char* f : {"timeseries.csv", "route.csv", "requirements.csv"})
    EXPECT_TRUE(test::read_text(d / "straight" / f) == test::read_text(d / "restored" / f)) << f;
  EXPECT_EQ(untimed_summary(d / "straight"), untimed_summary(d / "restored"));
}

TEST(Session, SameScenarioGivesByteIdenticalTimeseries) {
  const fs::path d = test::scratch("session-determinism");
  const io::Scenario s =
      io::load_scenario(std::string(IWDSIM_SOURCE_DIR) + "/scenarios/demo-8x8-open-loop.yaml", {});
  io::run_batch(s, d / "a");
  io::run_batch(s, d / "b");
  const std::string a = test::read_text(d / "a" / "timeseries.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == test::read_text(d / "b" / "timeseries.csv"));
}

// A replay of a recorded timeseries.csv (every frame recorded) reproduces the run.
TEST(Session, ReplayReproducesTheRecordedRun) {
  const fs::path d = test::scratch("session-replay");
  const io::Overrides set = {{"stop.distance_m", "300"}, {"output.rate_hz", "100"}};
  io::run_batch(io::load_scenario(kPaper, set, 1), d / "a");
  test::write_text(d / "r.yaml", fmt::format(R"(
vehicle: {0}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, length_m: 2000, seed: 1 }}
driver: {{ type: replay, file: a/timeseries.csv }}
stop: {{ distance_m: 300 }}
output: {{ rate_hz: 100 }}
)",
                                             IWDSIM_SOURCE_DIR));
  io::run_batch(io::load_scenario(d / "r.yaml", {}), d / "b");
  // The auto driver's own channels are not in the replay's record; the rest is identical.
  const auto strip = [](const std::string& text, std::size_t columns) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
      std::size_t p = 0;
      for (std::size_t c = 0; c < columns && p != std::string::npos; ++c)
        p = line.find(',', p + (c ? 1 : 0));
      out += line.substr(0, p) + "\n";
    }
    return out;
  };
  const std::string b = test::read_text(d / "b" / "timeseries.csv");
  const std::size_t columns =
      static_cast<std::size_t>(std::count(b.begin(), b.begin() + b.find('\n'), ',')) + 1;
  EXPECT_EQ(strip(test::read_text(d / "a" / "timeseries.csv"), columns), b);
}

TEST(Session, ConvergenceStopEndsWhereTheRunningAverageHasSettled) {
  // The paper's argument (Figure 7): run until the running average speed changes less than a
  // tolerance over a distance window, on a route generated as the vehicle goes (no length).
  // The stop point is recomputed independently from the recorded time and distance.
  const fs::path dir = test::scratch("session-convergence");
  const double window = 400, tol = 0.8;
  test::write_text(dir / "s.yaml", fmt::format(R"(
vehicle: {}/vehicles/paper-8x8.yaml
route: {{ road: soil-compacted, seed: 2 }}
driver: {{ type: auto, qualification: average }}
stop: {{ convergence: {{ window_m: {}, tolerance_kmh: {}, min_distance_m: 800, max_distance_m: 8000 }} }}
output: {{ rate_hz: 20 }}
)",
                                               IWDSIM_SOURCE_DIR, window, tol));
  const auto res = io::run_batch(io::load_scenario(dir / "s.yaml", {}), dir / "out");
  const auto& j = res.summary;
  ASSERT_TRUE(j["convergence"]["converged"].get<bool>()) << j.dump(2);
  EXPECT_NE(j["stop_reason"].get<std::string>().find("settled"), std::string::npos);
  const double d_stop = j["convergence"]["distance_m"].get<double>();
  EXPECT_GE(d_stop, 800.0);
  EXPECT_LT(d_stop, 8000.0);
  // Recomputed: settled over the last window, not yet settled 30 m before the stop (the stop
  // checks every metre; the record, sampled at 20 Hz, sees the running average between those
  // samples too, hence the small allowance).
  const auto rows = time_distance(dir / "out" / "timeseries.csv");
  const double at_stop = running_average_range(rows, d_stop, window);
  const double before = running_average_range(rows, d_stop - 30.0, window);
  std::printf(
      "stopped at %.0f m: running-average range %.3f km/h over the last %.0f m (tolerance "
      "%.1f), %.3f km/h 30 m before\n",
      d_stop, at_stop, window, tol, before);
  EXPECT_LT(at_stop, tol + 0.02);
  EXPECT_GT(before, tol);
}

TEST(Session, ConvergenceStopSaysSoWhenTheAverageDoesNotSettle) {
  const io::Scenario s = io::load_scenario(kPaper,
                                           {{"route.length_m", "2000"},
                                            {"stop.convergence.window_m", "300"},
                                            {"stop.convergence.tolerance_kmh", "0.01"},
                                            {"stop.convergence.min_distance_m", "300"},
                                            {"stop.convergence.max_distance_m", "900"},
                                            {"output.rate_hz", "0"}},
                                           2);
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  while (!session.done()) session.step();
  const sim::RunResult r = session.finish();
  ASSERT_TRUE(r.convergence);
  EXPECT_FALSE(r.convergence->converged);
  EXPECT_NE(r.stop_reason.find("did not settle"), std::string::npos) << r.stop_reason;
  EXPECT_NEAR(r.distance_m, 900.0, 1.0);
}

// A caller's input drives the session instead of its own driver, and stepping past the end is
// refused.
TEST(Session, CallerInputDrivesAndTheEndIsFinal) {
  sim::Scenario sc;
  sc.vehicle = core::paper_8x8();
  sc.route = std::make_shared<const core::ConstantRoute>(core::RoadPoint{}, 1e6);
  sc.stop.time_s = 5.0;
  sim::HandlingMaps maps;
  sim::Session session(sc, maps);
  while (!session.done()) session.step({1.0, 0.0, 0.0});
  EXPECT_EQ(session.stop_reason(), "time reached");
  EXPECT_EQ(session.frames(), 500);
  EXPECT_GT(session.state().vx_mps(), 2.0);  // full throttle moved it
  EXPECT_EQ(session.last_input().motor_command, 1.0);
  EXPECT_THROW(session.step({1.0, 0.0, 0.0}), std::logic_error);
}
