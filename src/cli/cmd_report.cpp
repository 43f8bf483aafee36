// `iwdsim report DIR`: rebuilds report.html from a run directory's outputs (docs/interface.md,
// docs/report.md).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "report/report.hpp"

namespace iwdsim::cli {

void register_report(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("report",
                                 "rebuild report.html from a run directory (summary.json, "
                                 "timeseries.csv, route.csv)");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "run directory written by `iwdsim run`")->required();
  cmd->callback([dir, &status] {
    status = guarded([&] {
      report::write_report(*dir);
      fmt::print("{}\n", (std::filesystem::path(*dir) / "report.html").string());
      return static_cast<int>(kExitOk);
    });
  });
}

}  // namespace iwdsim::cli
