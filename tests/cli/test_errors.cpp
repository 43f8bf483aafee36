// The error contract (docs/interface.md): one line per problem naming file, key path, line, what
// was found and what is allowed; exit 2 for bad input, exit 3 for a numerical failure with
// nothing written.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

std::string vehicle_text() {
  return test::read_text(fs::path(IWDSIM_SOURCE_DIR) / "vehicles" / "truck-4x4.yaml");
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

struct Case {
  const char* name;
  std::string vehicle;
  std::vector<std::string> expect;  // substrings of stderr
};

}  // namespace

TEST(Errors, BadVehicleFilesGiveLinesAndExit2) {
  const std::string v = vehicle_text();
  const std::vector<Case> cases = {
      {"missing-key",
       with(v, "mass_kg: 12000\n", ""),
       {"v.yaml", "mass_kg", "missing key", "a number in [100, 1e+06]"}},
      {"wrong-type",
       with(v, "mass_kg: 12000", "mass_kg: heavy"),
       {"v.yaml:4:", "mass_kg", "'heavy'", "a number in [100, 1e+06]"}},
      {"negative-mass",
       with(v, "mass_kg: 12000", "mass_kg: -5"),
       {"v.yaml:4:", "mass_kg", "found -5", "[100, 1e+06]"}},
      {"unknown-key",
       with(v, "mass_kg: 12000", "mass_kg: 12000\nmass_kgs: 3"),
       {"v.yaml:5:", "mass_kgs", "unknown key"}},
      {"malformed",
       with(v, "aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0"),
       {"v.yaml", "malformed YAML"}},
      {"nested", with(v, "ratio: 12", "ratio: -12"), {"v.yaml:", "gear.ratio", "found -12"}},
  };
  for (const auto& c : cases) {
    const fs::path d = test::scratch(std::string("err-") + c.name);
    test::write_text(d / "v.yaml", c.vehicle);
    const auto r = test::iwdsim("check '" + (d / "v.yaml").string() + "'", d);
    EXPECT_EQ(r.status, 2) << c.name << "\n" << r.err;
    for (const auto& e : c.expect)
      EXPECT_NE(r.err.find(e), std::string::npos) << c.name << ": no '" << e << "' in\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  }
}

TEST(Errors, RouteCsvWithBadRowNamesLineAndColumn) {
  const fs::path d = test::scratch("err-route");
  test::write_text(
      d / "r.csv",
      "s_m,curvature_per_m,grade,mu,f\n0,0,0,0.8,0.015\n10,0,0,abc,0.015\n20,0,0,-0.2,0.01\n");
  test::write_text(d / "s.yaml",
                   "vehicle: " + std::string(IWDSIM_SOURCE_DIR) +
                       "/vehicles/truck-4x4.yaml\nroute: { file: r.csv }\n"
                       "driver: { type: open_loop, h: [[0, 0.5]] }\nstop: { time_s: 1 }\n");
  const auto r =
      test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "out").string() + "'", d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("r.csv:3: mu: found 'abc'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("r.csv:4: mu: found -0.2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}

TEST(Errors, ScenarioProblemsAreAllReportedAtOnce) {
  const fs::path d = test::scratch("err-scenario");
  test::write_text(d / "s.yaml",
                   "vehicle: nowhere.yaml\nroute: { constant: { length_m: -1 } }\n"
                   "driver: { type: robot }\nsolver: { rtol: 2 }\nstop: { time_s: 1 }\n");
  const auto r = test::iwdsim("run '" + (d / "s.yaml").string() + "'", d);
  EXPECT_EQ(r.status, 2);
  for (const char* e : {"nowhere.yaml: found no readable file", "route.constant.length_m",
                        "driver.type: found 'robot'", "solver.rtol: found 2"})
    EXPECT_NE(r.err.find(e), std::string::npos) << e << " not in\n" << r.err;
}

TEST(Errors, NumericalFailureExits3AndWritesNothing) {
  const fs::path d = test::scratch("err-numerical");
  // One step per frame at a tolerance that needs many: ARKODE gives up (too much work).
  test::write_text(d / "s.yaml",
                   "vehicle: " + std::string(IWDSIM_SOURCE_DIR) +
                       "/vehicles/paper-8x8.yaml\nroute: { constant: { length_m: 1000 } }\n"
                       "driver: { type: open_loop, h: [[0, 1]] }\n"
                       "solver: { rtol: 1.0e-10, atol: 1.0e-12, max_steps_per_frame: 1 }\n"
                       "stop: { time_s: 5 }\n");
  const auto r =
      test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "out").string() + "'", d);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("numerical failure at t ="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("last inputs: h = 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("state: vx ="), std::string::npos) << r.err;
  std::size_t files = 0;
  if (fs::exists(d / "out"))
    for (const auto& e : fs::directory_iterator(d / "out")) {
      (void)e;
      ++files;
    }
  EXPECT_EQ(files, 0u) << "a failed run left files behind";
}
