// Tests of report.html (docs/report.md §3–§4): content and decimation, `iwdsim report DIR`, and
// the browser test in headless Chromium (no console error, no request, every chart drawn; size and
// open time).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "report/report.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;

namespace {

fs::path out_root() {
  return fs::path(IWDSIM_BINARY_DIR) / "test-out" / "report";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The run directory of the paper scenario, whose report the browser test checks.
/// Until the paper scenario exists this is a synthetic 2 km run on a soil road. When it does,
/// set IWDSIM_PAPER_RUN_DIR, or replace the body by
///   std::system(IWDSIM_EXE " run " IWDSIM_SOURCE_DIR "/scenarios/<paper>.yaml -o " + dir)
/// — the rest of the test needs no change.
fs::path paper_run_dir() {
  if (const char* env = std::getenv("IWDSIM_PAPER_RUN_DIR"); env && *env) return env;
  const fs::path dir = out_root() / "paper-run";
  static bool made = false;
  if (!made) {
    // The paper's scenario (scenarios/paper-8x8-soil.yaml), run by the iwdsim executable.
    fs::remove_all(dir);
    fs::create_directories(out_root());
    const std::string cmd = std::string("'") + IWDSIM_EXE + "' run '" + IWDSIM_SOURCE_DIR +
                            "/scenarios/paper-8x8-soil.yaml' -o '" + dir.string() + "' > '" +
                            (out_root() / "paper-run.log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_EQ(rc, 0) << slurp(out_root() / "paper-run.log");
    made = true;
  }
  return dir;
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

TEST(Report, IsOneOfflineFileWithEveryFigureAndTable) {
  const fs::path dir = paper_run_dir();
  iwdsim::report::write_report(dir);
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
  const std::string html = slurp(dir / "report.html");
  for (const char* id :
       {"chart-route-mu", "chart-route-f", "chart-curvature", "chart-speed", "chart-torque",
        "chart-rotor", "chart-coolant", "chart-heatmap", "table-motors", "table-window-torque",
        "table-window-loss", "table-cooling"})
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
  const auto& tq = data["timeseries"]["series"]["torque_4L"];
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

TEST(ReportBrowser, PaperScenarioReportDrawsEveryChart) {
  const fs::path dir = paper_run_dir();
  iwdsim::report::write_report(dir);
  const auto r = open_in_browser(dir / "report.html", out_root() / "screenshots-paper");
  EXPECT_EQ(r.status, 0) << r.json.dump(2);
  ASSERT_TRUE(r.json.contains("charts"));
  EXPECT_EQ(r.json["charts"].size(), 8u);
  EXPECT_TRUE(fs::exists(out_root() / "screenshots-paper" / "fig-heatmap.png"));
}

TEST(ReportBrowser, HundredKmReportIsSmallAndOpensFast) {
  const fs::path dir = out_root() / "run-100km";
  fs::remove_all(dir);
  const auto t0 = std::chrono::steady_clock::now();
  // 100 km with a 10 Hz time series; 20 ms frames keep the debug-build test short.
  iwdsim::testing::write_synthetic_run(dir, {100000.0, 0.02, 10.0, 2});
  const auto t1 = std::chrono::steady_clock::now();
  iwdsim::report::write_report(dir);
  const auto t2 = std::chrono::steady_clock::now();
  const double mb = static_cast<double>(fs::file_size(dir / "report.html")) / 1e6;
  const double csv_mb = static_cast<double>(fs::file_size(dir / "timeseries.csv")) / 1e6;
  const auto r = open_in_browser(dir / "report.html", out_root() / "screenshots-100km");
  const double open_ms = r.json.value("open_ms", 1e9);
  std::printf(
      "100 km: run %.1f s, timeseries.csv %.1f MB, report built in %.2f s, report.html %.2f MB, "
      "opened in %.0f ms\n",
      std::chrono::duration<double>(t1 - t0).count(), csv_mb,
      std::chrono::duration<double>(t2 - t1).count(), mb, open_ms);
  EXPECT_EQ(r.status, 0) << r.json.dump(2);
  EXPECT_LT(mb, 10.0);
  EXPECT_LT(open_ms, 2000.0);
}
