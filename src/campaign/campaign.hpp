// A campaign's folder and its runs (docs/campaigns.md): the jobs of a plan run on a pool of
// threads (or handed out over MPI, campaign/mpi_campaign.hpp), each finished job's record
// written atomically into DIR/rows/, so that a killed campaign resumes where it stopped; once
// every job is in, the records are aggregated in job order into campaign.csv, campaign.json,
// timing.csv and report.html — the same bytes however the jobs were scheduled.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/job.hpp"
#include "campaign/plan.hpp"
#include "io/json_file.hpp"
#include "io/result_dir.hpp"

namespace iwdsim::campaign {

/// One share of the jobs: job k belongs to shard I of N when k mod N = I − 1.
struct Shard {
  int index = 1;  ///< I, 1-based
  int count = 1;  ///< N
  bool owns(std::size_t job) const {
    return job % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }
};

/// How far a campaign is.
struct CampaignProgress {
  std::size_t done = 0;     ///< jobs finished, this process's and earlier ones'
  std::size_t total = 0;    ///< jobs of this campaign (or shard)
  std::size_t resumed = 0;  ///< of `done`, finished before this process started
  double jobs_per_s = 0.0;  ///< this process's rate
  double eta_s = 0.0;       ///< time left at that rate [s]
};

/// The progress after `done` of `total` jobs, `resumed` of them finished before this process
/// started, `elapsed_s` after it started.
CampaignProgress progress_of(std::size_t done, std::size_t total, std::size_t resumed,
                             double elapsed_s);

/// The statistics of `values` as campaign.json and sizing.json hold them (summarise(); a figure
/// with no value is null).
nlohmann::ordered_json summary_json(const std::vector<double>& values);

struct CampaignOptions {
  int threads = 1;         ///< sessions at once (-j)
  bool keep_runs = false;  ///< also every job's full outputs in DIR/runs/NNNNNN
  std::optional<Shard> shard;
  std::function<void(const CampaignProgress&)> progress;  ///< after each job, from one thread
  /// Makes every job's driver instead of the scenario's (a script's own: the Python module's),
  /// on the job's thread; empty: the scenario's driver, as `iwdsim campaign` runs.
  JobDriverFactory make_driver;
  /// What make_driver makes (e.g. "python Cruise"); required with it, empty without. The folder's
  /// campaign-state.json records it and a resume must give the same (docs/campaigns.md §3);
  /// campaign.json says it.
  std::string driver;
};

/// The build's identity, set at build time (io::build_id(), src/io/build_info.hpp). A folder
/// started by another build is refused: another build may give other bits.
const std::string& build_id();

/// A campaign folder's campaign-state.json (docs/campaigns.md §3): what a resume or a merge
/// trusts of the folder, every key checked.
struct CampaignState {
  std::string plan, plan_hash, build_id;
  std::size_t jobs = 0;
  std::optional<Shard> shard;
  std::string driver;  ///< a caller's driver (CampaignOptions::driver); empty: the scenario's
};

/// Reads DIR/campaign-state.json as input (campaign/own_files.hpp: a regular file of at most
/// 1 MiB, not a link, never blocking) and checks it with state_from. Every problem is
/// io::InputError naming the file and the key.
CampaignState read_state(const std::filesystem::path& dir);
/// The checks of read_state on a parsed document.
CampaignState state_from(const io::JsonDocument& doc);
/// read_state of a state's text as if read from the file `shown` (io::parse_json_text, then
/// state_from): the entry point of fuzz/fuzz_state.cpp.
CampaignState state_from_text(const std::string& text, const std::string& shown);

/// A campaign's folder, opened for this plan (and shard, and caller's driver), locked while open.
/// Refuses (io::InputError, exit status 2) a folder that iwdsim campaign did not start, or one
/// started with another plan, another build, another shard or another driver.
class CampaignDir {
 public:
  CampaignDir(const Plan& plan, const std::filesystem::path& dir, std::optional<Shard> shard,
              const std::string& driver = {});
  ~CampaignDir();
  CampaignDir(const CampaignDir&) = delete;
  CampaignDir& operator=(const CampaignDir&) = delete;

  /// The jobs of this campaign (or shard), in job order, and which of them are not yet done.
  const std::vector<std::size_t>& jobs() const { return jobs_; }
  std::vector<std::size_t> pending() const;
  /// Writes a finished job's record, atomically.
  void write(const JobResult& r);
  /// Where a job's full outputs go with --keep-runs.
  std::filesystem::path run_dir(std::size_t job) const;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path record_file(std::size_t job) const;
  /// An existing folder: its state is this campaign's, its records regular files (done_).
  void resume_checks();
  const Plan& plan_;
  std::filesystem::path dir_;
  std::optional<Shard> shard_;
  std::string driver_;
  std::unique_ptr<io::ResultLock> lock_;
  std::vector<std::size_t> jobs_;
  std::vector<bool> done_;  ///< per job of the plan: its record is in rows/
};

/// The jobs of a campaign's folder as they finish, wherever they ran (threads, MPI ranks):
/// writes each record, tells the progress, and is the `job` checkpoint (io/interrupt.hpp); at the
/// end, the aggregated files (unless a shard).
class JobRecorder {
 public:
  JobRecorder(CampaignDir& folder, const CampaignOptions& opt);
  /// The jobs without a record when the campaign (re)started, in job order.
  const std::vector<std::size_t>& todo() const { return todo_; }
  /// Records a finished job; from any thread. Throws io::Interrupted after SIGINT or SIGTERM.
  void record(const JobResult& r);
  /// Once every job of todo() is recorded: throws io::Interrupted after a signal, else writes
  /// campaign.csv, campaign.json, timing.csv and report.html (a shard writes none).
  void finish(const Plan& plan);

 private:
  CampaignDir& folder_;
  const CampaignOptions& opt_;
  std::vector<std::size_t> todo_;
  std::size_t total_, resumed_, done_;
  std::chrono::steady_clock::time_point t0_;
  std::mutex mutex_;
};

/// Runs `jobs` of `plan` in memory on `threads` threads, one session each, sharing `maps`; the
/// results in the order of `jobs` (sizing evaluates its design points so).
std::vector<JobResult> run_jobs(const Plan& plan, const std::vector<std::size_t>& jobs, int threads,
                                sim::HandlingMaps& maps);

/// Runs what is left of the plan's jobs (or of its shard's) into `dir` on a pool of threads, then
/// (unless a shard) writes the aggregated files. Throws io::InputError for a folder it may not
/// use, io::Interrupted on SIGINT or SIGTERM (finished jobs stay recorded).
void run_campaign(const Plan& plan, const std::filesystem::path& dir, const CampaignOptions& opt);

/// Writes campaign.csv, campaign.json, timing.csv and report.html into `out` from the job records
/// in `record_dirs` (one campaign folder, or the shards of one), every job exactly once, read
/// and summed in job order; campaign.json names `driver` when not empty (a caller's driver).
/// Throws io::InputError when a job is missing.
void write_outputs(const Plan& plan, const std::vector<std::filesystem::path>& record_dirs,
                   const std::filesystem::path& out, const std::string& driver = {});

/// `iwdsim campaign merge`: checks that the shard folders belong to one plan and build and
/// together hold every job, then writes the files of one run into `out`. The plan is read
/// again from the path the first shard recorded (it must not have changed).
void merge_shards(const std::vector<std::filesystem::path>& shards,
                  const std::filesystem::path& out);

}  // namespace iwdsim::campaign
