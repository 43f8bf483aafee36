// `iwdsim campaign` (docs/campaigns.md): the same bytes for any schedule (-j 1, -j 4, mpirun,
// shards merged), resumed after a kill, plans refused before any job runs.
#include <gtest/gtest.h>

#include <signal.h>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"

namespace iwdsim::campaign {
namespace {

namespace fs = std::filesystem;
using test::iwdsim;
using test::read_text;
using test::scratch;
using test::write_text;

/// Six short jobs: two gear ratios × three seeds on 200 m of the paper's soil road.
std::string small_plan() {
  return std::string("scenario: ") + IWDSIM_SOURCE_DIR +
         "/scenarios/paper-8x8-soil.yaml\n"
         "seeds: 1..3\n"
         "set: { stop.distance_m: 200, route.length_m: 200 }\n"
         "design:\n"
         "  grid:\n"
         "    vehicle.gear.ratio: [8, 12]\n";
}

/// The files whose bytes must not depend on the schedule.
void expect_same_results(const fs::path& a, const fs::path& b) {
  for (const char* f : {"campaign.csv", "campaign.json"}) {
    ASSERT_TRUE(fs::exists(a / f)) << a / f;
    ASSERT_TRUE(fs::exists(b / f)) << b / f;
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f << " of " << a << " and " << b;
  }
}

/// The reference: -j 1, run once per test process (each test's own, since ctest runs the tests
/// of this file at once).
const fs::path& reference() {
  static const fs::path dir = [] {
    const fs::path d = scratch(std::string("campaign-reference-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(d / "plan.yaml", small_plan());
    const auto r = iwdsim(
        "campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "out").string() + "' -j 1", d);
    EXPECT_EQ(r.status, 0) << r.err;
    return d / "out";
  }();
  return dir;
}

TEST(Campaign, WritesOneRowPerJobInJobOrderAndSummaries) {
  const fs::path out = reference();
  const std::string csv = read_text(out / "campaign.csv");
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("job,point,vehicle.gear.ratio,road,seed,distance_m,", 0), 0u) << header;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind(std::to_string(n) + "," + std::to_string(n / 3) + "," +
                             (n < 3 ? "8" : "12") + ",," + std::to_string(n % 3 + 1) + ",",
                         0),
              0u)
        << line;
    ++n;
  }
  EXPECT_EQ(n, 6);
  const auto j = nlohmann::json::parse(read_text(out / "campaign.json"));
  EXPECT_EQ(j["jobs"], 6);
  EXPECT_EQ(j["handling_maps"], 2);  // one per gear ratio: two vehicles
  ASSERT_EQ(j["design_points"].size(), 2u);
  const auto& v = j["design_points"][1]["figures"]["average_speed_kmh"];
  EXPECT_EQ(v["n"], 3);
  EXPECT_LT(v["ci95_low"].get<double>(), v["mean"].get<double>());
  EXPECT_GT(v["mean"].get<double>(), 10.0);
  // timing.csv holds the wall times, campaign.csv none.
  EXPECT_EQ(header.find("wall"), std::string::npos);
  EXPECT_NE(read_text(out / "timing.csv").find("job,wall_s\n0,"), std::string::npos);
}

TEST(Campaign, FourThreadsGiveTheSameBytesAsOne) {
  const fs::path d = scratch("campaign-j4");
  write_text(d / "plan.yaml", small_plan());
  const auto r = iwdsim(
      "campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "out").string() + "' -j 4", d);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_results(reference(), d / "out");
}

TEST(Campaign, MpirunWithThreeRanksGivesTheSameBytesAsOneThread) {
#ifndef IWDSIM_MPI
  GTEST_SKIP() << "built with IWDSIM_MPI=OFF";
#endif
  // Fails, not skips, when MPI is missing: campaigns across machines are part of the build.
  ASSERT_EQ(std::system("command -v mpirun > /dev/null"), 0) << "mpirun not found (openmpi-bin)";
  const fs::path d = scratch("campaign-mpi");
  write_text(d / "plan.yaml", small_plan());
  const std::string cmd =
      "cd '" + d.string() +
      // In containers the shared-memory transport cannot use cross-memory attach; under the
      // sanitizers OpenMPI keeps its components loaded and LeakSanitizer unwinds fully, so
      // that tests/lsan.supp can name OpenMPI's own leaks.
      "' && OMPI_MCA_btl_vader_single_copy_mechanism=none "
      "OMPI_MCA_mca_base_component_disable_dlclose=1 "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS}:fast_unwind_on_malloc=0\" mpirun --allow-run-as-root "
      "--oversubscribe -n 3 '" +
      IWDSIM_EXE + "' campaign plan.yaml -o out > stdout.txt 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0) << read_text(d / "stderr.txt");
  expect_same_results(reference(), d / "out");
  EXPECT_NE(read_text(d / "stdout.txt").find("6 (2 design points × 3 routes)"), std::string::npos)
      << "rank 0 alone reports: " << read_text(d / "stdout.txt");
}

TEST(Campaign, ThreeShardsMergedGiveTheSameBytesAsOneRun) {
  const fs::path d = scratch("campaign-shards");
  write_text(d / "plan.yaml", small_plan());
  std::string dirs;
  for (int i = 1; i <= 3; ++i) {
    const std::string sd = (d / ("shard" + std::to_string(i))).string();
    const auto r = iwdsim("campaign '" + (d / "plan.yaml").string() + "' -o '" + sd + "' --shard " +
                              std::to_string(i) + "/3 -j 1",
                          d);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(fs::exists(fs::path(sd) / "campaign.csv")) << "a shard only records its jobs";
    dirs += " '" + sd + "'";
  }
  const auto m = iwdsim("campaign merge" + dirs + " -o '" + (d / "merged").string() + "'", d);
  ASSERT_EQ(m.status, 0) << m.err;
  expect_same_results(reference(), d / "merged");
  // Two shards are not the whole campaign.
  const auto part = iwdsim("campaign merge '" + (d / "shard1").string() + "' '" +
                               (d / "shard2").string() + "' -o '" + (d / "part").string() + "'",
                           d);
  EXPECT_EQ(part.status, 2);
  EXPECT_NE(part.err.find("no record of job 2"), std::string::npos) << part.err;
  // Nor is a folder of someone else's a place for the merged files.
  write_text(d / "mine" / "notes.txt", "mine");
  const auto into = iwdsim("campaign merge" + dirs + " -o '" + (d / "mine").string() + "'", d);
  EXPECT_EQ(into.status, 2);
  EXPECT_NE(into.err.find("did not write"), std::string::npos) << into.err;
  EXPECT_FALSE(fs::exists(d / "mine" / "campaign.csv"));
}

TEST(Campaign, KilledAndResumedGivesTheSameBytes) {
  const fs::path d = scratch("campaign-resume");
  write_text(d / "plan.yaml", small_plan());
  const std::string args =
      "campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "out").string() + "' -j 1";
  // SIGTERM after the second job's record: exit 143, two records, no results yet.
  const auto t = iwdsim(args, d,
                        "IWDSIM_TEST_SIGNAL_AT=job IWDSIM_TEST_SIGNAL=TERM "
                        "IWDSIM_TEST_SIGNAL_COUNT=2");
  EXPECT_EQ(t.status, 143) << t.err;
  EXPECT_FALSE(fs::exists(d / "out" / "campaign.csv"));
  int records = 0;
  for (const auto& e : fs::directory_iterator(d / "out" / "rows"))
    records += e.path().extension() == ".json";
  EXPECT_EQ(records, 2);
  // SIGKILL while it waits after its next job (no handler runs), then resumed to the end.
  const fs::path fifo = d / "wait.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string bg = test::iwdsim_command(
      args, d, "IWDSIM_TEST_WAIT_AT=job IWDSIM_TEST_WAIT_FIFO='" + fifo.string() + "'");
  write_text(d / "kill.sh", "(" + bg + ") & pid=$!\nexec 3> '" + fifo.string() +
                                "'\nkill -KILL $pid\nwait $pid\nexit 0\n");
  ASSERT_EQ(std::system(("timeout 120 bash '" + (d / "kill.sh").string() + "'").c_str()), 0);
  records = 0;
  for (const auto& e : fs::directory_iterator(d / "out" / "rows"))
    records += e.path().extension() == ".json";
  EXPECT_EQ(records, 3);
  const auto r = iwdsim(args, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("(3 done before)"), std::string::npos) << r.err;
  expect_same_results(reference(), d / "out");
  // Run again when complete: nothing to run, the same files.
  const auto again = iwdsim(args, d);
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_results(reference(), d / "out");
  // `iwdsim report` rebuilds a campaign's report, the same bytes.
  const std::string html = read_text(d / "out" / "report.html");
  ASSERT_FALSE(html.empty());
  fs::remove(d / "out" / "report.html");
  const auto rep = iwdsim("report '" + (d / "out").string() + "'", d);
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_EQ(read_text(d / "out" / "report.html"), html);
}

TEST(Campaign, FolderOfAnotherPlanOrBuildIsRefused) {
  const fs::path d = scratch("campaign-refuse");
  write_text(d / "plan.yaml", small_plan());
  const std::string args =
      "campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "out").string() + "' -j 2";
  ASSERT_EQ(iwdsim(args, d).status, 0);
  // The plan changed.
  write_text(d / "plan.yaml", small_plan() + "    vehicle.cooling.flow_lpm: [40]\n");
  auto r = iwdsim(args, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("another plan"), std::string::npos) << r.err;
  // Another build (as the folder records it).
  write_text(d / "plan.yaml", small_plan());
  auto state = nlohmann::json::parse(read_text(d / "out" / "campaign-state.json"));
  state["build_id"] = "0123456789abcdef";
  write_text(d / "out" / "campaign-state.json", state.dump());
  r = iwdsim(args, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("another build of iwdsim (build 0123456789ab"), std::string::npos) << r.err;
  // A folder campaign did not start.
  write_text(d / "other" / "notes.txt", "mine");
  r = iwdsim("campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "other").string() + "'",
             d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("did not start"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(d / "other" / "notes.txt"), "mine");
}

TEST(Campaign, KeptRunsHaveTheFullOutputsAndTheSameFigures) {
  const fs::path d = scratch("campaign-keep");
  write_text(d / "plan.yaml", small_plan());
  const auto r = iwdsim("campaign '" + (d / "plan.yaml").string() + "' -o '" +
                            (d / "out").string() + "' -j 2 --keep-runs",
                        d);
  ASSERT_EQ(r.status, 0) << r.err;
  // Recording a time series changes nothing of the physics: the same rows as without.
  expect_same_results(reference(), d / "out");
  // campaign.csv's cells by row and column name.
  std::vector<std::vector<std::string>> cells;
  {
    std::istringstream lines(read_text(d / "out" / "campaign.csv"));
    std::string line;
    while (std::getline(lines, line)) {
      cells.emplace_back();
      std::istringstream fields(line);
      std::string f;
      while (std::getline(fields, f, ',')) cells.back().push_back(f);
    }
  }
  auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < cells[0].size(); ++c)
      if (cells[0][c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  for (int k : {0, 5}) {
    const fs::path run = d / "out" / "runs" / fmt::format("{:07d}", k);
    for (const char* f : {"summary.json", "timeseries.csv", "report.html", "manifest.json"})
      EXPECT_TRUE(fs::exists(run / f)) << run / f;
    const auto sum = nlohmann::json::parse(read_text(run / "summary.json"));
    EXPECT_EQ(sum["seed"], k % 3 + 1);
    // The job's row and its run's summary: the same run, the same bits.
    const auto& row = cells[static_cast<std::size_t>(k) + 1];
    EXPECT_EQ(std::stod(row[column("average_speed_kmh")]), sum["average_speed_kmh"].get<double>());
    EXPECT_EQ(std::stod(row[column("max_motor_outlet_c")]),
              sum["coolant"]["max_motor_outlet_c"].get<double>());
  }
}

struct BadPlan {
  const char* name;
  std::string text;
  const char* expect;  // in stderr
};

TEST(Campaign, MalformedPlansExitTwoWithALocatedLineBeforeAnyJob) {
  const std::string head =
      std::string("scenario: ") + IWDSIM_SOURCE_DIR + "/scenarios/paper-8x8-soil.yaml\n";
  const std::vector<BadPlan> plans = {
      {"unknown key path", head + "seeds: 1..2\ndesign:\n  grid:\n    vehicle.gear.ratioo: [8]\n",
       "plan.yaml:5: design.grid.vehicle.gear.ratioo: found unknown key 'ratioo'"},
      {"empty grid", head + "seeds: 1..2\ndesign:\n  grid: {}\n", "plan.yaml:4: design.grid"},
      {"empty values", head + "seeds: 1..2\ndesign:\n  grid:\n    vehicle.gear.ratio: []\n",
       "plan.yaml:5: design.grid.vehicle.gear.ratio: found an empty list"},
      {"seed range backwards", head + "seeds: 9..3\n",
       "plan.yaml:2: seeds: found '9..3' (its last seed is before its first)"},
      {"seed not a number", head + "seeds: 1..x\n", "plan.yaml:2: seeds: found '1..x'"},
      {"seed twice", head + "seeds: [1, 2, 1]\n",
       "plan.yaml:2: seeds[2]: found seed 1 a second time"},
      {"bounds reversed",
       head + "seeds: 1\ndesign:\n  latin_hypercube:\n    points: 4\n    keys:\n"
              "      vehicle.gear.ratio: [12, 8]\n",
       "plan.yaml:7: design.latin_hypercube.keys.vehicle.gear.ratio: found [12, 8] (bounds "
       "reversed or equal)"},
      {"value out of range", head + "seeds: 1\ndesign:\n  grid:\n    vehicle.gear.ratio: [8, -1]\n",
       "plan.yaml:5: design.grid.vehicle.gear.ratio: found -1 (vehicle.gear.ratio=-1)"},
      {"unknown plan key", head + "seeds: 1\nseed: 2\n", "plan.yaml:3: seed: found unknown key"},
      {"no scenario", "seeds: 1\n", "plan.yaml:1: scenario: found no value (missing key)"},
      {"unknown road", head + "seeds: 1\nroads: [mud-pool]\n",
       "plan.yaml:3: roads: found unknown preset 'mud-pool'"},
  };
  for (const BadPlan& p : plans) {
    const fs::path d = scratch("campaign-bad");
    write_text(d / "plan.yaml", p.text);
    const auto r = iwdsim("campaign plan.yaml -o out", d, "cd '" + d.string() + "' &&");
    EXPECT_EQ(r.status, 2) << p.name << "\n" << r.err;
    EXPECT_NE(r.err.find(p.expect), std::string::npos) << p.name << ":\n" << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << p.name << ": a folder before the plan was read";
    EXPECT_TRUE(r.out.empty()) << p.name;
  }
}

TEST(Campaign, JobsAreDesignPointMajorThenRoadThenSeed) {
  const fs::path d = scratch("campaign-order");
  write_text(d / "plan.yaml", std::string("scenario: ") + IWDSIM_SOURCE_DIR +
                                  "/scenarios/paper-8x8-soil.yaml\nseeds: [5, 2]\n"
                                  "roads: [soil-compacted, gravel]\n"
                                  "design:\n  grid:\n    vehicle.gear.ratio: [8, 10, 12]\n"
                                  "    driver.qualification: [novice, expert]\n");
  const Plan p = load_plan(d / "plan.yaml");
  ASSERT_EQ(p.points.size(), 6u);
  ASSERT_EQ(p.jobs(), 24u);
  EXPECT_EQ(p.points[1].values[0].second, "8");  // first key slowest
  EXPECT_EQ(p.points[1].values[1].second, "expert");
  EXPECT_EQ(p.points[2].values[0].second, "10");
  const Job j = job_at(p, 7);  // point 1, road 1, seed 2
  EXPECT_EQ(j.point, 1u);
  EXPECT_EQ(j.road, 1u);
  EXPECT_EQ(j.seed, 2u);
  EXPECT_EQ(p.handling_maps, 3u);  // the qualification is the driver's, not the vehicle's
}

}  // namespace
}  // namespace iwdsim::campaign
