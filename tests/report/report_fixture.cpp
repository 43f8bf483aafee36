// Shared by the report tests: output folder, file reading, the paper scenario's run directory, a
// small campaign.
#include "report_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"

namespace fs = std::filesystem;

namespace iwdsim::testing {

fs::path report_out_root() {
  return fs::path(IWDSIM_BINARY_DIR) / "test-out" / "report";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path paper_run_dir() {
  if (const char* env = std::getenv("IWDSIM_PAPER_RUN_DIR"); env && *env) return env;
  const fs::path dir = report_out_root() / "paper-run";
  static bool made = false;
  if (!made) {
    fs::remove_all(dir);
    fs::create_directories(report_out_root());
    const std::string cmd = std::string("'") + IWDSIM_EXE + "' run '" + IWDSIM_SOURCE_DIR +
                            "/scenarios/paper-8x8-soil.yaml' -o '" + dir.string() + "' > '" +
                            (report_out_root() / "paper-run.log").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_EQ(rc, 0) << slurp(report_out_root() / "paper-run.log");
    made = true;
  }
  return dir;
}

fs::path small_campaign_dir() {
  const fs::path root = report_out_root() / "campaign-small";
  const fs::path dir = root / "out";
  static bool made = false;
  if (!made) {
    fs::remove_all(root);
    fs::create_directories(root);
    const fs::path plan_file = root / "small-plan.yaml";
    std::ofstream(plan_file) << "# The campaign report's tests (tests/report/report_fixture.cpp)\n"
                             << "scenario: " << IWDSIM_SOURCE_DIR
                             << "/scenarios/paper-8x8-soil.yaml\n"
                             << "seeds: 1..2\n"
                             << "set: { stop.distance_m: 300, route.length_m: 300 }\n"
                             << "design:\n"
                             << "  grid:\n"
                             << "    vehicle.gear.ratio: [8, 12]\n";
    const campaign::Plan plan = campaign::load_plan(plan_file);
    campaign::CampaignOptions opt;
    opt.threads = 2;
    campaign::run_campaign(plan, dir, opt);
    made = true;
  }
  return dir;
}

}  // namespace iwdsim::testing
