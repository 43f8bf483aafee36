// A damaged or foreign summary.json is refused naming the file and the key path of the value that
// is not what iwdsim writes (src/report/report.cpp reads it through io::JsonValue): an
// io::InputError, exit status 2 from `iwdsim report`; absent figures are drawn as "–".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/diagnostics.hpp"
#include "report/report.hpp"
#include "report_fixture.hpp"

namespace fs = std::filesystem;

namespace {

/// A run folder holding only `summary` as its summary.json (the report draws without the CSVs).
fs::path run_with_summary(const std::string& name, const std::string& summary) {
  const fs::path dir = iwdsim::testing::report_out_root() / "summary-input" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << summary;
  return dir;
}

/// The refusal of build_report for that folder ("" when it was accepted).
std::string refusal(const std::string& name, const std::string& summary) {
  try {
    iwdsim::report::build_report(run_with_summary(name, summary), {});
  } catch (const iwdsim::io::InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(ReportSummaryInput, AValueOfAnotherTypeIsRefusedNamingFileAndKeyPath) {
  struct Case {
    const char* name;
    const char* summary;
    const char* expected;  // after "summary.json: "
  };
  const Case cases[] = {
      {"duration-text", R"({"duration_s": "long"})",
       "duration_s: found text ('long'); allowed a number or null"},
      {"axle-not-an-object",
       R"({"motors": {"m": {"windows": [{}]}}, "analysis": {"axles": {"a": "x"}}})",
       "analysis.axles.a: found text ('x'); allowed an object"},
      {"wheel-name-number", R"({"vehicle": {"wheels": [1]}})",
       "vehicle.wheels[0]: found a number (1); allowed text"},
      {"energy-not-an-object", R"({"energy": [1, 2]})", "energy: found a list of 2 items"},
      {"figure-a-list", R"({"energy": {"kwh_per_km": [1]}})", "energy.kwh_per_km: found a list"},
      {"window-full-text", R"({"motors": {"m": {"windows": [{"window_s": 10, "full": "yes"}]}}})",
       "motors.m.windows[0].full: found text ('yes'); allowed true or false"},
      {"battery-figure-text", R"({"battery": {"kwh_per_km": "x"}})",
       "battery.kwh_per_km: found text ('x'); allowed a number or null"},
      {"drive-quality-not-an-object", R"({"drive_quality": 3})",
       "drive_quality: found a number (3)"},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.name, c.summary);
    EXPECT_TRUE(has(msg, std::string("summary.json: ") + c.expected)) << c.name << ": " << msg;
    EXPECT_TRUE(has(msg, "a summary.json written by iwdsim run")) << c.name << ": " << msg;
    EXPECT_FALSE(has(msg, "type_error")) << c.name << ": " << msg;
  }
}

TEST(ReportSummaryInput, AbsentAndNullFiguresAreDrawnAsDashes) {
  EXPECT_EQ(refusal("empty", "{}"), "");
  const fs::path dir = run_with_summary(
      "nulls", R"({"distance_m": null, "energy": {"kwh_per_km": null}, "battery": {}})");
  const std::string html = iwdsim::report::build_report(dir, {});
  EXPECT_TRUE(has(html, "<tr><th>distance [km]</th><td>–</td></tr>"));
  EXPECT_TRUE(has(html, "<tr><th>net electrical energy per km [kWh/km]</th><td>–</td></tr>"));
  EXPECT_TRUE(
      has(html, "<tr><th>energy at the battery [kWh/km] / [kWh/mi]</th><td>– / –</td></tr>"));
}
