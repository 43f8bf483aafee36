// `iwdsim report DIR`: rebuilds report.html from a run directory's outputs, or from a campaign
// folder's campaign.json and campaign.csv (docs/interface.md, docs/report.md).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"
#include "io/result_dir.hpp"
#include "report/campaign_report.hpp"
#include "report/report.hpp"

namespace iwdsim::cli {

void register_report(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("report",
                                 "Rebuild report.html from a run folder (summary.json, "
                                 "timeseries.csv, route.csv) or a campaign folder");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir,
                  "Run folder (of `iwdsim run`) or campaign folder (also a merged one)")
      ->required();
  cmd->callback([dir, &status] {
    status = guarded([&] {
      const std::filesystem::path d = *dir;
      if (!std::filesystem::is_directory(d)) {
        io::Diagnostics diag;
        diag.add({d.string(), "", 0, "no such folder", "a folder written by `iwdsim run`"});
        throw io::InputError(diag);
      }
      const io::ResultLock lock(d, d.string());
      // A campaign's folder (docs/campaigns.md §3), or the folder of `iwdsim campaign merge`
      // (which holds no state): its report from campaign.json and .csv. symlink_status: a
      // dangling link or a fifo there counts as there, and is refused by the reader.
      std::error_code ec;
      const auto there = [&](const char* name) {
        return std::filesystem::exists(std::filesystem::symlink_status(d / name, ec));
      };
      if (there("campaign-state.json") || there("campaign.json")) {
        report::write_campaign_report(d);
        fmt::print("{}\n", (std::filesystem::path(*dir) / "report.html").string());
        return static_cast<int>(kExitOk);
      }
      // The run's files as its manifest lists them, and no others; report.html is rebuilt.
      const nlohmann::json manifest = io::verify_manifest(d, "report.html");
      report::write_report(d);
      io::update_manifest(d, manifest, "report.html");
      fmt::print("{}\n", (std::filesystem::path(*dir) / "report.html").string());
      return static_cast<int>(kExitOk);
    });
  });
}

}  // namespace iwdsim::cli
