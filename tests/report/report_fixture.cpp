// Shared by the report tests: output folder, file reading, the paper scenario's run directory.
#include "report_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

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

}  // namespace iwdsim::testing
