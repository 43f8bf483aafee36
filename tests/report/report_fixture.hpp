// Shared by the report tests: where they write, and the paper scenario's run directory that both
// the content tests and the browser test look at.
#pragma once

#include <filesystem>
#include <string>

namespace iwdsim::testing {

/// build/<preset>/test-out/report
std::filesystem::path report_out_root();

/// The whole content of a file ("" when it cannot be read).
std::string slurp(const std::filesystem::path& p);

/// The run directory of the paper scenario (scenarios/paper-8x8-soil.yaml, run once per process
/// by the iwdsim executable), or IWDSIM_PAPER_RUN_DIR when that is set.
std::filesystem::path paper_run_dir();

}  // namespace iwdsim::testing
