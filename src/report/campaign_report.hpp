// The campaign report: DIR/report.html of `iwdsim campaign`, one self-contained, offline file
// that sets the design points side by side — their figures over routes, the distributions, the
// operating points, the short-term ratings and how many routes are enough (docs/report.md,
// "The campaign report").
#pragma once

#include <filesystem>
#include <string>

namespace iwdsim::report {

/// Reads `dir`/campaign.json and `dir`/campaign.csv (both written by campaign::write_outputs)
/// and writes `dir`/report.html atomically. Throws io::InputError naming the file when either
/// is missing, not readable or not of the campaign's format; std::runtime_error on I/O failure.
void write_campaign_report(const std::filesystem::path& dir);

/// The campaign report as text (what write_campaign_report writes): the same bytes for the same
/// two files.
std::string build_campaign_report(const std::filesystem::path& dir);

}  // namespace iwdsim::report
