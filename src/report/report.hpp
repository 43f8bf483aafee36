// report.html: one self-contained, offline file with the route, speed, motor, coolant and
// operating-point charts and the requirement tables of a run directory (docs/report.md §3).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace iwdsim::report {

/// How the plotted series are thinned. The analysis never sees these: only the report.
struct ReportOptions {
  std::size_t time_buckets =
      600;  ///< min/max buckets per time series (≤ 2 points each; ~1 per pixel column)
  std::size_t route_points = 1500;    ///< route map points at most
  std::size_t profile_buckets = 800;  ///< min/max buckets of the curvature profile
};

/// Reads summary.json (required), timeseries.csv and route.csv (each optional) from `run_dir`
/// and writes `run_dir`/report.html atomically. Throws io::InputError when summary.json is
/// missing or not JSON, std::runtime_error on I/O failure.
void write_report(const std::filesystem::path& run_dir, const ReportOptions& options = {});

/// The report as text (what write_report writes).
std::string build_report(const std::filesystem::path& run_dir, const ReportOptions& options = {});

}  // namespace iwdsim::report
