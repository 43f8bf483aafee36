// Tests of report.html (docs/report.md §3): content and decimation, and `iwdsim report DIR`.
// The browser test is in test_report_browser.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include <sys/wait.h>

#include "report/report.hpp"
#include "report_fixture.hpp"

namespace fs = std::filesystem;
using iwdsim::testing::paper_run_dir;
using iwdsim::testing::slurp;

namespace {

fs::path out_root() {
  return iwdsim::testing::report_out_root();
}

}  // namespace

TEST(Report, IsOneOfflineFileWithEveryFigureAndTable) {
  const fs::path dir = paper_run_dir();
  iwdsim::report::write_report(dir);
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
  const std::string html = slurp(dir / "report.html");
  for (const char* id :
       {"chart-route-mu", "chart-route-f", "chart-curvature", "chart-profile", "chart-speed",
        "chart-torque", "chart-rotor", "chart-coolant", "chart-heatmap", "table-motors",
        "table-window-torque", "table-window-loss", "table-cooling"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // CSP: the page may fetch nothing
  for (const char* ref : {"<script src", "<link", "@import", "url(http"})
    EXPECT_EQ(html.find(ref), std::string::npos) << ref;
  // Deterministic: the same run directory gives the same bytes.
  EXPECT_EQ(html, iwdsim::report::build_report(dir));
}

TEST(Report, DecimatesPlottedSeriesButKeepsTheirPeaks) {
  const fs::path dir = paper_run_dir();
  iwdsim::report::ReportOptions opt;
  opt.time_buckets = 200;
  const std::string html = iwdsim::report::build_report(dir, opt);
  const auto a = html.find("id=\"iwdsim-data\">") + 17;
  const auto data = nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  const auto& tq = data["timeseries"]["series"]["motor_torque_4L_nm"];
  EXPECT_LE(tq["v"].size(), 400u);
  double peak = 0;
  for (const auto& v : tq["v"]) peak = std::max(peak, std::fabs(v.get<double>()));
  // the analysed peak comes from every frame, the plotted one from the 50 Hz output rows
  const double analysed = summary["motors"]["4L"]["peak_torque_nm"].get<double>();
  std::printf("plotted peak %.2f N·m, analysed peak %.2f N·m, %zu points\n", peak, analysed,
              tq["v"].size());
  EXPECT_NEAR(peak, analysed, 0.02 * analysed);
}

TEST(Report, CommandRebuildsReportAndRejectsMissingRun) {
  const fs::path dir = paper_run_dir();
  fs::remove(dir / "report.html");
  const std::string ok = std::string(IWDSIM_EXE) + " report '" + dir.string() + "' > /dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(ok.c_str())), 0);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  const std::string bad = std::string(IWDSIM_EXE) + " report '" +
                          (out_root() / "no-such-run").string() + "' 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
}
