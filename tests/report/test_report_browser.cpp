// The browser test of docs/report.md §4: report.html in headless Chromium through
// tests/report/browser_check.cjs (no console error, no request, every chart drawn; size and open
// time). Built only with IWDSIM_BROWSER_TEST (it needs Chromium and Node.js).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include <sys/wait.h>

#include "report/report.hpp"
#include "report_fixture.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;
using iwdsim::testing::paper_run_dir;
using iwdsim::testing::slurp;

namespace {

fs::path out_root() {
  return iwdsim::testing::report_out_root();
}

struct BrowserResult {
  int status = -1;
  nlohmann::json json;
};

/// Runs tests/report/browser_check.cjs on `html`, screenshots into `shots`.
BrowserResult open_in_browser(const fs::path& html, const fs::path& shots) {
  const fs::path log = shots / "browser.json";
  fs::create_directories(shots);
  const std::string cmd = "NODE_PATH='" + std::string(IWDSIM_BINARY_DIR) +
                          "/report-js/node_modules' node '" + std::string(IWDSIM_SOURCE_DIR) +
                          "/tests/report/browser_check.cjs' '" + html.string() + "' '" +
                          shots.string() + "' > '" + log.string() + "' 2>&1";
  BrowserResult r;
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  const std::string text = slurp(log);
  std::printf("browser: %s\n", text.c_str());
  const auto brace = text.rfind("\n{");
  try {
    r.json = nlohmann::json::parse(brace == std::string::npos ? text : text.substr(brace + 1));
  } catch (const std::exception&) {
  }
  return r;
}

}  // namespace

TEST(ReportBrowser, PaperScenarioReportDrawsEveryChart) {
  const fs::path dir = paper_run_dir();
  iwdsim::report::write_report(dir);
  const auto r = open_in_browser(dir / "report.html", out_root() / "screenshots-paper");
  EXPECT_EQ(r.status, 0) << r.json.dump(2);
  ASSERT_TRUE(r.json.contains("charts"));
  EXPECT_EQ(r.json["charts"].size(), 8u);
  EXPECT_TRUE(fs::exists(out_root() / "screenshots-paper" / "fig-heatmap.png"));
}

// The time to open is printed, not asserted: speed is a benchmark's figure, not a test's.
TEST(ReportBrowser, HundredKmReportIsSmallAndOpens) {
  const fs::path dir = out_root() / "run-100km";
  fs::remove_all(dir);
  // 100 km with a 10 Hz time series; 20 ms frames keep the debug-build test short. How long
  // the report takes to build is bench/bench_report.cpp's figure; no time is measured here.
  iwdsim::testing::write_synthetic_run(dir, {100000.0, 0.02, 10.0, 2});
  iwdsim::report::write_report(dir);
  const double mb = static_cast<double>(fs::file_size(dir / "report.html")) / 1e6;
  const auto r = open_in_browser(dir / "report.html", out_root() / "screenshots-100km");
  EXPECT_EQ(r.status, 0) << r.json.dump(2);
  EXPECT_LT(mb, 10.0);
  EXPECT_TRUE(r.json.contains("open_ms")) << r.json.dump(2);  // the browser reported it opened
}
