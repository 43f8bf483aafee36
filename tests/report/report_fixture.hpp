// Shared by the report tests: where they write, the paper scenario's run directory that both
// the content tests and the browser test look at, and a small campaign's folder for the campaign
// report's tests.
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

/// The folder of a small campaign run in-process (campaign::load_plan, campaign::run_campaign)
/// once per process: the paper scenario on 300 m routes, seeds 1 and 2, gear ratio 8 and 12
/// (4 jobs, 2 design points), written under report_out_root()/campaign-small.
std::filesystem::path small_campaign_dir();

}  // namespace iwdsim::testing
