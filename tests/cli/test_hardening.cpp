// Hardening of the readers (docs/interface.md, "Errors"): every bad input is found before the
// simulation starts and told on one located line with exit status 2 — input limits, replay
// files held to the open-loop rules, empty and misplaced files, duplicate keys and second
// documents, --seed and --set, output paths, summary.json. `check` accepts what `run` accepts.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "io/result_dir.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kTruck = std::string(IWDSIM_SOURCE_DIR) + "/vehicles/truck-4x4.yaml";

std::string truck_text() {
  return test::read_text(kTruck);
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

std::string scenario(const std::string& vehicle, const std::string& driver) {
  return "vehicle: " + vehicle +
         "\nroute: { constant: { length_m: 500 } }\n"
         "driver: " +
         driver + "\nstop: { time_s: 1 }\n";
}

const std::string kOpenLoop = "{ type: open_loop, h: [[0, 0.5]] }";

// A case: files written into a scratch folder (name -> content), the arguments (FOLDER is
// replaced by the folder), the exit status and substrings of stderr.
struct Case {
  const char* name;
  std::map<std::string, std::string> files;
  std::string args;
  int status;
  std::vector<std::string> expect;
};

void run_cases(const std::string& group, const std::vector<Case>& cases) {
  for (const auto& c : cases) {
    const fs::path d = test::scratch(group + "-" + c.name);
    for (const auto& [name, text] : c.files) test::write_text(d / name, text);
    std::string args = c.args;
    for (std::size_t p; (p = args.find("FOLDER")) != std::string::npos;)
      args.replace(p, 6, d.string());
    const auto r = test::iwdsim(args, d);
    EXPECT_EQ(r.status, c.status) << c.name << "\n" << r.err;
    for (const auto& e : c.expect)
      EXPECT_NE(r.err.find(e), std::string::npos) << c.name << ": no '" << e << "' in\n" << r.err;
    if (c.status == 2) {
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.name << "\n" << r.err;
      EXPECT_FALSE(fs::exists(d / "out" / "summary.json")) << c.name;
    }
  }
}

std::string replay_scenario() {
  return scenario(kTruck, "{ type: replay, file: rec.csv }");
}
const std::string kReplayHeader = "t_s,h,steer_wheel_rad,brake\n";

}  // namespace

TEST(Hardening, ReplayRowsAreHeldToTheOpenLoopRules) {
  const std::string run = "run FOLDER/s.yaml -o FOLDER/out";
  run_cases(
      "replay",
      {
          {"good",
           {{"s.yaml", replay_scenario()},
            {"rec.csv", kReplayHeader + "0,0.5,0,0\n0.5,0.2,0.1,0\n"}},
           run,
           0,
           {}},
          {"h-50",
           {{"s.yaml", replay_scenario()}, {"rec.csv", kReplayHeader + "0,0.5,0,0\n0.5,50,0,0\n"}},
           run,
           2,
           {"rec.csv:3: h: found 50 (at t_s 0.5); allowed a number in [-1, 1]"}},
          {"brake-negative",
           {{"s.yaml", replay_scenario()}, {"rec.csv", kReplayHeader + "0,0.5,0,-3\n"}},
           run,
           2,
           {"rec.csv:2: brake: found -3 (at t_s 0); allowed a number in [0, 1]"}},
          {"steer-1e300",
           {{"s.yaml", replay_scenario()}, {"rec.csv", kReplayHeader + "0,0.5,1e300,0\n"}},
           run,
           2,
           {"rec.csv:2: steer_wheel_rad: found 1e+300", "[-20, 20]"}},
          {"out-of-order",
           {{"s.yaml", replay_scenario()},
            {"rec.csv", kReplayHeader + "0,0,0,0\n1,0,0,0\n0.5,0,0,0\n"}},
           run,
           2,
           {"rec.csv:4: t_s: found 0.5 after 1 (out of time order)", "allowed rows in time order"}},
          {"empty-path",
           {{"s.yaml", scenario(kTruck, "{ type: replay, file: '' }")}},
           run,
           2,
           {"s.yaml:3: driver.file: found '' (an empty path)"}},
          {"folder",
           {{"s.yaml", scenario(kTruck, "{ type: replay, file: . }")}},
           run,
           2,
           {"found a folder, not a regular file"}},
          {"check-too",
           {{"s.yaml", replay_scenario()}, {"rec.csv", kReplayHeader + "0,0.5,0,-3\n"}},
           "check FOLDER/s.yaml",
           2,
           {"rec.csv:2: brake: found -3"}},
      });
}

TEST(Hardening, OpenLoopTablesGiveTheSameLines) {
  const std::string run = "run FOLDER/s.yaml -o FOLDER/out";
  run_cases("openloop",
            {
                {"h-50",
                 {{"s.yaml", scenario(kTruck, "{ type: open_loop, h: [[0, 0], [1, 50]] }")}},
                 run,
                 2,
                 {"s.yaml:3: driver.h[1][1]: found 50 (at t_s 1); allowed a number in [-1, 1]"}},
                {"brake",
                 {{"s.yaml", scenario(kTruck, "{ type: open_loop,\n  brake: [[0, -3]] }")}},
                 run,
                 2,
                 {"s.yaml:4: driver.brake[0][1]: found -3 (at t_s 0); allowed a number in [0, 1]"}},
                {"order",
                 {{"s.yaml", scenario(kTruck, "{ type: open_loop, h: [[1, 0], [0.5, 0]] }")}},
                 run,
                 2,
                 {"driver.h[1][0]: found 0.5 after 1 (out of time order)"}},
            });
}

TEST(Hardening, BadFilesExit2WithALocatedLine) {
  const std::string v = truck_text();
  const std::string check = "check FOLDER/v.yaml";
  // A steered axle standing on the steering pole (the mid-point of the unsteered ones).
  const std::string pole = with(
      v,
      "  - { x_from_rear_m: 4.0, track_m: 2.0, steered: true, max_steer_deg: 40, driven: true }\n"
      "  - { x_from_rear_m: 0.0, track_m: 2.0, steered: false, driven: true }\n",
      "  - { x_from_rear_m: 4.0, track_m: 2.0, steered: false }\n"
      "  - { x_from_rear_m: 2.0, track_m: 2.0, steered: true }\n"
      "  - { x_from_rear_m: 0.0, track_m: 2.0, steered: false }\n");
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += std::string(2 * i, ' ') + "k:\n";
  run_cases(
      "files",
      {
          {"empty-vehicle",
           {{"v.yaml", ""}, {"s.yaml", scenario("v.yaml", kOpenLoop)}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"v.yaml: found an empty file (no YAML document, or only comments); allowed a "
            "vehicle mapping"}},
          {"comment-vehicle",
           {{"v.yaml", "# nothing\n"}, {"s.yaml", scenario("v.yaml", kOpenLoop)}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"v.yaml: found an empty file"}},
          {"check-empty", {{"v.yaml", "# nothing\n"}}, check, 2, {"v.yaml: found an empty file"}},
          {"vehicle-folder",
           {{"s.yaml", scenario(".", kOpenLoop)}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"found a folder, not a regular file"}},
          {"check-folder", {}, "check FOLDER", 2, {"found a folder, not a regular file"}},
          {"check-dev-zero",
           {},
           "check /dev/zero",
           2,
           {"/dev/zero: found a character device, not a regular file"}},
          {"vehicle-empty-path",
           {{"s.yaml", scenario("''", kOpenLoop)}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"s.yaml:1: vehicle: found '' (an empty path)"}},
          {"route-empty-path",
           {{"s.yaml",
             with(scenario(kTruck, kOpenLoop), "{ constant: { length_m: 500 } }", "{ file: '' }")}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"s.yaml:2: route.file: found '' (an empty path)"}},
          {"pole-check",
           {{"v.yaml", pole}},
           check,
           2,
           {"v.yaml:11: axles[1].steered: found the first steered axle, axles[1], on the steering "
            "pole"}},
          {"pole-run",
           {{"v.yaml", pole}, {"s.yaml", scenario("v.yaml", kOpenLoop)}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"v.yaml:11: vehicle.axles[1].steered"}},
          {"cross-field-line",
           {{"v.yaml", with(v, "x_from_rear_m: 0.0", "x_from_rear_m: 5.0")}},
           check,
           2,
           {"v.yaml:11: axles[1].x_from_rear_m: found 5 (not below"}},
          {"duplicate-key",
           {{"v.yaml", with(v, "cg_height_m: 1.2\n", "cg_height_m: 1.2\nmass_kg: 9\n")}},
           check,
           2,
           {"v.yaml:8: mass_kg: found 'mass_kg' a second time (first at line 4); allowed each key "
            "once in a mapping"}},
          {"duplicate-stop",
           {{"s.yaml", scenario(kTruck, kOpenLoop) + "stop: { distance_m: 5 }\n"}},
           "run FOLDER/s.yaml -o FOLDER/out",
           2,
           {"s.yaml:5: stop: found 'stop' a second time (first at line 4)"}},
          {"second-document",
           {{"v.yaml", v + "---\nmass_kg: 1\n"}},
           check,
           2,
           {"v.yaml:25: found a second YAML document (the first starts at line 3)"}},
          {"deep",
           {{"v.yaml", deep}},
           check,
           2,
           {"v.yaml:65: found lists or mappings nested 65 deep"}},
          {"infinite",
           {{"v.yaml", with(v, "mass_kg: 12000", "mass_kg: .inf")}},
           check,
           2,
           {"v.yaml:4: mass_kg: found .inf; allowed a finite number"}},
          {"huge",
           {{"v.yaml", with(v, "cda_m2: 5.0", "cda_m2: 1e306")}},
           check,
           2,
           {"v.yaml:24: aero.cda_m2: found 1e306; allowed a finite number in [0, 50]"}},
      });
}

TEST(Hardening, SeedIsRangeCheckedLikeTheFileSeed) {
  const std::map<std::string, std::string> files = {{"s.yaml", scenario(kTruck, kOpenLoop)}};
  const std::string run = "run FOLDER/s.yaml -o FOLDER/out --seed ";
  const std::string allowed = "allowed a whole number in [0, 2147483647]";
  run_cases("seed", {
                        {"minus-one",
                         files,
                         run + "-1",
                         2,
                         {"error: command line: --seed: found '-1'; " + allowed}},
                        {"huge",
                         files,
                         run + "99999999999999999999",
                         2,
                         {"--seed: found '99999999999999999999'; " + allowed}},
                        {"text", files, run + "abc", 2, {"--seed: found 'abc'"}},
                        {"above", files, run + "2147483648", 2, {"--seed: found '2147483648'"}},
                        {"route",
                         {},
                         "route --road soil-compacted --length-m 10 --seed -1 -o FOLDER/r.csv",
                         2,
                         {"--seed: found '-1'"}},
                        {"ok", files, run + "2147483647", 0, {}},
                    });
}

TEST(Hardening, SetErrorsNameTheOption) {
  const std::map<std::string, std::string> files = {{"s.yaml", scenario(kTruck, kOpenLoop)}};
  const std::string run = "run FOLDER/s.yaml -o FOLDER/out --set ";
  run_cases("set",
            {
                {"not-a-number",
                 files,
                 run + "vehicle.mass_kg=abc",
                 2,
                 {"error: --set vehicle.mass_kg=abc: found 'abc'; allowed a number"}},
                {"index-out-of-range",
                 files,
                 run + "vehicle.axles.9.track_m=1",
                 2,
                 {"error: --set vehicle.axles.9.track_m=1: found '9' as an index of "
                  "'vehicle.axles' (a list of 2 items); allowed an index in [0, 1]"}},
                {"text-index",
                 files,
                 run + "vehicle.axles.front.track_m=1",
                 2,
                 {"--set vehicle.axles.front.track_m=1: found 'front' as an index"}},
                {"list-item",
                 files,
                 run + "vehicle.axles.1.track_m=-2",
                 2,
                 {"error: --set vehicle.axles.1.track_m=-2: found -2"}},
                {"empty-value",
                 files,
                 run + "vehicle.mass_kg=",
                 2,
                 {"error: --set vehicle.mass_kg=: found an empty value"}},
                {"unknown-key",
                 files,
                 run + "vehicle.mas_kg=1",
                 2,
                 {"error: --set vehicle.mas_kg=1: found unknown key 'mas_kg'"}},
                {"scenario-key",
                 files,
                 run + "stop.time_s=-1",
                 2,
                 {"error: --set stop.time_s=-1: found -1; allowed a number in (0, 86400]"}},
                {"no-key", files, run + "=1", 2, {"error: --set =1: found no key before '='"}},
                {"list-ok", files, run + "vehicle.axles.1.track_m=2.1", 0, {}},
            });
}

TEST(Hardening, OutputPathsAreCheckedBeforeTheRun) {
  const std::map<std::string, std::string> files = {{"s.yaml", scenario(kTruck, kOpenLoop)}};
  run_cases("output",
            {
                {"through-a-file",
                 files,
                 "run FOLDER/s.yaml -o /dev/null/out",
                 2,
                 {"error: /dev/null/out: found a path through '/dev/null', which is not a folder"}},
                {"empty", files, "run FOLDER/s.yaml -o ''", 2, {"found an empty output path"}},
                {"long-name",
                 files,
                 "run FOLDER/s.yaml -o FOLDER/" + std::string(250, 'x'),
                 2,
                 {"found a name of 250 characters"}},
                {"route-to-folder",
                 {},
                 "route --road soil-compacted --length-m 10 -o FOLDER",
                 2,
                 {"found a folder (-o names a file)"}},
            });
}

TEST(Hardening, ReadOnlyOutputFolderIsRefusedBeforeTheRun) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const fs::path d = test::scratch("output-read-only");
  test::write_text(d / "s.yaml", scenario(kTruck, kOpenLoop));
  fs::create_directories(d / "ro");
  fs::permissions(d / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = test::iwdsim(
      "run '" + (d / "s.yaml").string() + "' -o '" + (d / "ro" / "out").string() + "'", d);
  fs::permissions(d / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("which this user cannot write"), std::string::npos) << r.err;
}

TEST(Hardening, ReportOnAMalformedSummaryNamesLineAndColumn) {
  const fs::path d = test::scratch("report-summary");
  test::write_text(d / "s.yaml", scenario(kTruck, kOpenLoop));
  const auto run =
      test::iwdsim("run '" + (d / "s.yaml").string() + "' -o '" + (d / "out").string() + "'", d);
  ASSERT_EQ(run.status, 0) << run.err;
  // Broken, with the manifest updated to match: the manifest check passes, the report reads
  // it and refuses it with a located line, not the JSON library's text.
  const std::string bad = "{\n  \"distance_m\": 12,\n  \"x\": nope\n}\n";
  test::write_text(d / "out" / "summary.json", bad);
  auto manifest = nlohmann::json::parse(test::read_text(d / "out" / "manifest.json"));
  manifest["files"]["summary.json"] = {{"sha256", io::sha256_hex(bad)}, {"size_bytes", bad.size()}};
  test::write_text(d / "out" / "manifest.json", manifest.dump(2) + "\n");
  const auto r = test::iwdsim("report '" + (d / "out").string() + "'", d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("summary.json:3:9: found malformed JSON at 'o'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("allowed a summary.json written by iwdsim run"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
}
