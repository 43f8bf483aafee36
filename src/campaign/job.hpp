// One job of a campaign (docs/campaigns.md "Jobs"): a session of the base scenario with the
// job's route and design point, run in-process, summarised into one row of campaign.csv.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "analysis/duty.hpp"
#include "campaign/own_files.hpp"
#include "campaign/plan.hpp"
#include "sim/handling_maps.hpp"
#include "sim/session.hpp"

namespace iwdsim::campaign {

/// A figure of a job's row: its campaign.csv column, and how it is told in the report.
struct FigureDef {
  const char* column;  ///< campaign.csv column and campaign.json key (units in the name)
  const char* label;   ///< what the report calls it
};

/// The figures of every row, in column order (after job, point, the design keys, road, seed;
/// before stop_reason). S2 window ratings: the largest RMS torque of any motor over any window
/// of that length; empty when the run was shorter than the window.
const std::vector<FigureDef>& figure_defs();

/// What a finished job gives: its row and what the campaign report sums over routes.
struct JobResult {
  std::size_t index = 0;
  std::vector<double> figures;  ///< one per figure_defs(); NaN: none (failed job, window)
  std::string stop_reason;      ///< the session's, or "numerical_failure"
  std::string failure;          ///< what failed (numerical failure), else empty
  double wall_s = 0.0;          ///< wall time of the job [s] (timing.csv only)
  /// Time-weighted operating points of the motors (analysis::Results::histogram_all).
  analysis::Histogram histogram;
  /// The duty verdict of the run (docs/motors.md "The duty verdict"), criterion by criterion in
  /// the verdict's order: (summary.json key, kMeets / kFails / kNotJudged). Empty when the
  /// motor has no ratings, or the job failed.
  std::vector<std::pair<std::string, int>> verdict;
  /// What drove the job when a JobDriverFactory made its driver (core::Driver::describe(), e.g.
  /// "python Cruise"); empty for the scenario's driver.
  std::string driver;
};

/// A criterion's verdict in JobResult::verdict.
inline constexpr int kMeets = 1, kFails = 0, kNotJudged = -1;
/// The most criteria a record may hold (a datasheet has at most a few short-time curves).
inline constexpr std::size_t kMaxRecordCriteria = 64;
/// The longest description of a caller's driver a record or a folder's state may hold.
inline constexpr std::size_t kMaxDriverText = 1000;

/// Makes the driver of one job's session instead of its scenario's (a script's own: the Python
/// module's), from the job's scenario and its session's model and route; called once per job, on
/// the job's thread.
using JobDriverFactory = std::function<std::unique_ptr<core::Driver>(
    const sim::Scenario&, const core::VehicleModel&, const std::shared_ptr<const core::Route>&)>;

/// Runs job `j` of `plan`: one session on the calling thread, with the vehicle's handling map
/// from `maps`. With `keep_dir` non-empty, also writes the run's full outputs there (as
/// `iwdsim run` would, at the base scenario's output rate). With `make_driver`, the session's
/// driver is made by it (and JobResult::driver tells it). A numerical failure is a result
/// (stop_reason numerical_failure), not an exception; io::Interrupted and the driver's own
/// exceptions pass through.
JobResult run_job(const Plan& plan, const Job& j, sim::HandlingMaps& maps,
                  const std::filesystem::path& keep_dir = {},
                  const JobDriverFactory& make_driver = {});

/// The header of campaign.csv for `plan`; after stop_reason one column verdict_KEY per criterion
/// of `criteria` (none for a motor without ratings).
std::string csv_header(const Plan& plan, const std::vector<std::string>& criteria = {});
/// The row of campaign.csv of `r` (numbers as the shortest text that reads back the same); per
/// criterion of `criteria` 1 (meets), 0 (fails) or empty (not judged, or not in r's verdict).
std::string csv_row(const Plan& plan, const JobResult& r,
                    const std::vector<std::string>& criteria = {});

/// A job's record in the campaign folder (rows/NNNNNNN.json) and back. from_record checks every
/// key (io::InputError naming the file and key of a damaged or foreign record).
nlohmann::json to_record(const JobResult& r);
JobResult from_record(const io::JsonValue& record);

/// The largest job number a record may hold (a plan has at most 10^6 jobs).
inline constexpr std::uint64_t kMaxRecordJob = 999999;
/// The largest record read back (one job's figures and histogram: about 12.5 kB).
inline constexpr std::uintmax_t kMaxRecordBytes = 16u << 20;

}  // namespace iwdsim::campaign
