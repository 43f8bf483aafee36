// The report of a trace run (docs/report.md §3): a figure of the trace, the EPA band and the
// driven speed, and the drive-quality table; other runs' reports have neither.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/scenario.hpp"
#include "report/report.hpp"

namespace fs = std::filesystem;
using namespace iwdsim;

namespace {

TEST(TraceReport, HasTheBandFigureAndTheDriveQualityTable) {
  const fs::path d = test::scratch("trace-report");
  std::ofstream(d / "trace.csv") << "t_s,speed_mps\n0,0\n2,0\n12,5\n20,5\n25,0\n27,0\n";
  std::ofstream(d / "s.yaml") << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                              << "driver: { type: trace, file: trace.csv }\n"
                              << "output: { rate_hz: 10 }\n";
  io::run_batch(io::load_scenario(d / "s.yaml", {}), d / "out");
  const std::string html = report::build_report(d / "out");
  for (const char* id : {"fig-trace", "chart-trace", "table-drive-quality"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("time outside the EPA band"), std::string::npos);
  // The series the figure draws are in the embedded data.
  for (const char* c :
       {"\"trace_speed_kmh\":{", "\"trace_band_low_kmh\":{", "\"trace_band_high_kmh\":{"})
    EXPECT_NE(html.find(c), std::string::npos) << c;
}

TEST(TraceReport, OtherRunsHaveNoTraceFigure) {
  const fs::path d = test::scratch("trace-report-other");
  const fs::path scenario = fs::path(IWDSIM_SOURCE_DIR) / "scenarios" / "demo-8x8-open-loop.yaml";
  io::run_batch(io::load_scenario(scenario, {{"stop.time_s", "2"}}), d / "out");
  const std::string html = report::build_report(d / "out");
  EXPECT_EQ(html.find("id=\"fig-trace\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"table-drive-quality\""), std::string::npos);
  EXPECT_EQ(test::read_text(d / "out" / "summary.json").find("drive_quality"), std::string::npos);
  // Nor a battery's (docs/model.md §8): no figure, table, key or column.
  EXPECT_EQ(html.find("id=\"fig-battery\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"table-battery\""), std::string::npos);
  EXPECT_EQ(test::read_text(d / "out" / "summary.json").find("\"battery\""), std::string::npos);
  EXPECT_EQ(test::read_text(d / "out" / "timeseries.csv").find("battery_soc"), std::string::npos);
}

}  // namespace
