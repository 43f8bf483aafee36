// The campaign report in headless Chromium through tests/report/browser_check.cjs, as
// test_report_browser.cpp does for the run report (docs/report.md §4): no console error, no
// request, every chart container of the page drawn. Built only with IWDSIM_BROWSER_TEST (it
// needs Chromium and Node.js).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include <sys/wait.h>

#include "report/campaign_report.hpp"
#include "report_fixture.hpp"

namespace fs = std::filesystem;
using iwdsim::testing::slurp;

namespace {

/// The chart containers the report's HTML lays out.
std::size_t chart_divs(const std::string& html) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = html.find("<div class=\"chart", p)) != std::string::npos; ++p) ++n;
  return n;
}

}  // namespace

TEST(CampaignReportBrowser, SmallCampaignReportDrawsEveryChart) {
  const fs::path dir = iwdsim::testing::small_campaign_dir();
  iwdsim::report::write_campaign_report(dir);
  const std::string html = slurp(dir / "report.html");
  const fs::path shots = iwdsim::testing::report_out_root() / "screenshots-campaign";
  fs::remove_all(shots);
  fs::create_directories(shots);
  const fs::path log = shots / "browser.json";
  const std::string cmd = "NODE_PATH='" + std::string(IWDSIM_BINARY_DIR) +
                          "/report-js/node_modules' node '" + std::string(IWDSIM_SOURCE_DIR) +
                          "/tests/report/browser_check.cjs' '" + (dir / "report.html").string() +
                          "' '" + shots.string() + "' campaign > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string text = slurp(log);
  std::printf("browser: %s\n", text.c_str());
  nlohmann::json r;
  const auto brace = text.rfind("\n{");
  try {
    r = nlohmann::json::parse(brace == std::string::npos ? text : text.substr(brace + 1));
  } catch (const std::exception&) {
  }
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0) << r.dump(2);
  ASSERT_TRUE(r.contains("charts")) << text;
  // 2 design points: at least 6 distributions, 2 heat maps, the S2 chart and 3 CI charts.
  const std::size_t divs = chart_divs(html);
  EXPECT_GE(divs, 12u);
  EXPECT_EQ(r["expected"].get<std::size_t>(), divs);
  EXPECT_EQ(r["charts"].size(), divs);
  EXPECT_TRUE(fs::exists(shots / "fig-heatmap-1.png"));
  EXPECT_TRUE(fs::exists(shots / "page.png"));
}
