// `iwdsim route` (docs/interface.md): writes the route files, prints statistics; bad input →
// exit 2 with the error lines of docs/interface.md.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/csv.hpp"
#include "io/route_export.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status;
  std::string out, err;
};

// Output files are named after the running test, so that ctest -j may run the tests at once.
CliRun run(const std::string& args) {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test_cmd_route";
  fs::create_directories(d);
  const std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path out = d / (tag + ".out"), err = d / (tag + ".err");
  const std::string cmd =
      std::string(IWDSIM_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out), slurp(err)};
}

// The test's scratch folder, made on first use: a test may write its inputs before it runs iwdsim.
std::string dir() {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test_cmd_route";
  fs::create_directories(d);
  return d.string();
}
// A CSV name of the running test's own.
std::string test_csv() {
  return dir() + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv";
}

TEST(CmdRoute, WritesCsvAndXodrAndPrintsStatisticsBesideTargets) {
  fs::remove(dir() + "/r.csv");
  const CliRun r = run("route --road soil-compacted --length-m 2000 --seed 4 -o " + dir() +
                       "/r.csv --xodr " + dir() + "/r.xodr");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir() + "/r.csv"));
  EXPECT_TRUE(fs::exists(dir() + "/r.xodr"));
  EXPECT_NE(r.out.find("target"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("curvature_per_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max position error"), std::string::npos) << r.out;
}

// The OpenDRIVE lanes take the road file's lane_width_m.
TEST(CmdRoute, XodrLanesHaveTheRoadFilesLaneWidth) {
  const std::string road = dir() + "/narrow-lanes.yaml";
  {
    std::ifstream in(std::string(IWDSIM_SOURCE_DIR) + "/roads/soil-compacted.yaml");
    std::ofstream out(road);
    out << in.rdbuf() << "\nlane_width_m: 2.75\n";
  }
  const std::string xodr = dir() + "/narrow-lanes.xodr";
  const CliRun r =
      run("route --road-file " + road + " --length-m 300 -o " + test_csv() + " --xodr " + xodr);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(iwdsim::io::read_route_xodr(xodr).lane_width_m, 2.75);
}

TEST(CmdRoute, BadRoadFileExitsTwoWithSpecErrorLines) {
  const std::string bad = dir() + "/bad.yaml";
  std::ofstream(bad) << "name: bad\ncurvature:\n  sigma_k_per_m: -0.01\n  min_radius_m: 30\n"
                        "  correlation: { model: spline, correlation_length_m: 80, "
                        "cutoff_wavelength_m: 25 }\nfriction:\n  mu_min: 0.9\n  mu_max: 0.3\n";
  fs::remove(test_csv());
  const CliRun r = run("route --road-file " + bad + " --length-m 100 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: " + bad +
                       ":3: curvature.sigma_k_per_m: found -0.01; allowed a "
                       "number in [0, 1]"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("curvature.correlation.model: found 'spline'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("friction.mu_max: found 0.3 (not above mu_min = 0.9)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("resistance: found no value (missing key)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(test_csv()));
}

TEST(CmdRoute, UnknownPresetAndBadLengthExitTwo) {
  CliRun r = run("route --road moon-dust --length-m 100 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown preset 'moon-dust'"), std::string::npos) << r.err;
  r = run("route --road gravel --length-m -5 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--length-m: found -5; allowed a number in (0, 1e+07] (10 000 km)"),
            std::string::npos)
      << r.err;
  r = run("route --length-m 100 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("neither --road nor --road-file"), std::string::npos) << r.err;
}

// `--length-m 1e12 --spacing-m 1e11` (11 rows) integrated the geometry on 1 m nodes for 1e12 m
// and never finished: lengths beyond 1e7 m, and more than 1e7 rows, are refused at once.
TEST(CmdRoute, LengthBeyondTenThousandKilometresIsRefusedAtOnce) {
  fs::remove(test_csv());
  CliRun r = run("route --road soil-compacted --length-m 1e12 --spacing-m 1e11 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--length-m: found 1e+12; allowed a number in (0, 1e+07] (10 000 km)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(test_csv()));
  r = run("route --road soil-compacted --length-m 1000 --spacing-m 1e-5 -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--spacing-m: found 1e-05 (1e+08 rows over 1000 m); allowed a spacing "
                       "giving at most 1e+07 rows"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(test_csv()));
  // Coarse rows of a long route: one row per 10 km, the end included.
  r = run("route --road soil-compacted --length-m 200000 --spacing-m 1e4 -o " + test_csv());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("21 rows"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// `iwdsim route --scenario`: an OpenDRIVE route (roads/opendrive/curve_r100.xodr on its reference
// line: 500 m line, left arc of radius 100 m through 90°, 100 m line) written as route CSV; the
// file's geometry is the truth: curvature 0.01 1/m on the arc, the end at (600, 200).
TEST(CmdRoute, ScenarioWithAnOpenDriveRouteWritesItsRoute) {
  const std::string scen = dir() + "/xodr-scenario.yaml";
  std::ofstream(scen) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/truck-4x4.yaml\n"
                      << "route: { opendrive: { file: " << IWDSIM_SOURCE_DIR
                      << "/roads/opendrive/curve_r100.xodr, road: 0, lane: 0 } }\n"
                         "driver: { type: open_loop, h: [[0, 0.5]] }\n";
  const std::string csv = test_csv();
  const CliRun r = run("route --scenario " + scen + " -o " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("757.08 m"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string line, last;
  std::getline(in, line);
  EXPECT_EQ(line, "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad");
  double k_arc = 0.0;
  while (std::getline(in, line)) {
    if (line.rfind("550,", 0) == 0) k_arc = std::stod(line.substr(line.find(',') + 1));
    last = line;
  }
  EXPECT_NEAR(k_arc, 0.01, 1e-12);
  std::vector<double> v;
  std::stringstream ss(last);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 9u);
  std::printf("curve_r100 end: s %.6f m, x %.6f m, y %.6f m (600, 200)\n", v[0], v[5], v[6]);
  EXPECT_NEAR(v[0], 757.0796326794897, 1e-9);
  // 0.12 m off (measured): the route is sampled every 0.5 m and linear between samples, so each
  // of the file's two steps of curvature (line to arc, arc to line) is a ramp over one interval,
  // which turns the heading by up to 0.0025 rad too little or too much (docs/routes.md §7).
  EXPECT_NEAR(v[5], 600.0, 0.2);
  EXPECT_NEAR(v[6], 200.0, 0.2);
  // An endless route needs --length-m.
  std::ofstream(scen) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/truck-4x4.yaml\n"
                      << "route: { road: gravel }\ndriver: { type: open_loop, h: [[0, 0.5]] }\n"
                         "stop: { time_s: 1 }\n";
  const CliRun e = run("route --scenario " + scen + " -o " + csv + ".2");
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("--length-m: found none, and the scenario's route is endless"),
            std::string::npos)
      << e.err;
}

// `route --scenario` writes a scenario's route as `route --road` writes a generated one: a GPS
// route (docs/routes.md §8) at 0.5 m, the end row at the route's length; a constant road over
// its length; an endless generated road only with --length-m.
TEST(CmdRoute, ScenarioRoutesAreWrittenOverTheirLength) {
  const std::string scen = std::string(IWDSIM_SOURCE_DIR) + "/scenarios/gps-paper-8x8-ride.yaml";
  CliRun r = run("route --scenario " + scen + " --spacing-m 0.5 -o " + test_csv());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("GPS track"), std::string::npos) << r.out;
  const iwdsim::io::CsvTable t = [] {
    iwdsim::io::Diagnostics diag;
    return iwdsim::io::read_csv(test_csv(), diag);
  }();
  const int s = t.column("s_m");
  ASSERT_GE(s, 0);
  ASSERT_GT(t.rows.size(), 14000u);
  EXPECT_EQ(t.rows[1][static_cast<std::size_t>(s)], 0.5);
  EXPECT_NEAR(t.rows.back()[static_cast<std::size_t>(s)], 7473.7, 0.1);  // docs/routes.md §8.5
  std::ofstream(dir() + "/endless.yaml")
      << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/truck-4x4.yaml\n"
      << "route: { road: gravel }\ndriver: { type: open_loop, h: [[0, 0.5]] }\n"
      << "stop: { time_s: 1 }\n";
  r = run("route --scenario " + dir() + "/endless.yaml -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--length-m: found none, and the scenario's route is endless"),
            std::string::npos)
      << r.err;
  r = run("route --scenario " + dir() + "/endless.yaml --length-m 100 -o " + test_csv());
  EXPECT_EQ(r.status, 0) << r.err;
  r = run("route --road gravel -o " + test_csv());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--length-m: found none"), std::string::npos) << r.err;
}

}  // namespace
