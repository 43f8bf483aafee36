// A campaign's folder and its runs (docs/campaigns.md).
#include "campaign/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "campaign/own_files.hpp"
#include "campaign/stats.hpp"
#include "io/build_info.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"
#include "io/number_format.hpp"
#include "io/output_path.hpp"
#include "report/campaign_report.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStateFile = "campaign-state.json";
constexpr const char* kStateFormat = "iwdsim-campaign-state";
constexpr const char* kStateIs = "a campaign-state.json written by iwdsim campaign";
/// The largest campaign-state.json read back (it holds a few short keys).
constexpr std::uintmax_t kMaxStateBytes = 1u << 20;
/// The largest shard count (--shard I/N).
constexpr std::uint64_t kMaxShards = 100000;
/// The files a campaign (or a merge) writes into its folder, besides rows/ and runs/.
const std::vector<std::string> kResultFiles = {"campaign.csv", "campaign.json", "timing.csv",
                                               "report.html"};

[[noreturn]] void refuse(const fs::path& dir, const std::string& found,
                         const std::string& allowed) {
  io::Diagnostics d;
  d.add({dir.string(), "", 0, found, allowed});
  throw io::InputError(d);
}

nlohmann::json state_of(const Plan& plan, std::optional<Shard> shard, const std::string& driver) {
  nlohmann::json s = {{"format", kStateFormat},
                      {"format_version", 1},
                      {"plan", fs::absolute(plan.file).lexically_normal().string()},
                      {"plan_hash", plan.hash},
                      {"build_id", build_id()},
                      {"jobs", plan.jobs()}};
  s["shard"] = shard ? nlohmann::json::array({shard->index, shard->count}) : nlohmann::json();
  if (!driver.empty()) s["driver"] = driver;  // only a caller's driver: others keep their bytes
  return s;
}

}  // namespace

CampaignState state_from(const io::JsonDocument& doc) {
  const io::JsonValue j = doc.root();
  const io::JsonValue format = j.member("format");
  if (format.string() != kStateFormat)
    format.refuse(format.describe(), std::string(kStateFormat) + ", a campaign's state");
  const io::JsonValue version = j.member("format_version");
  if (version.integer(0, 1 << 30) != 1)
    version.refuse(version.describe(), "1, the version this iwdsim reads");
  CampaignState s;
  const io::JsonValue plan = j.member("plan");
  s.plan = plan.string();
  if (s.plan.empty()) plan.refuse("empty text", "the plan's path");
  s.plan_hash = j.member("plan_hash").string();
  s.build_id = j.member("build_id").string();
  s.jobs = j.member("jobs").size(kMaxRecordJob + 1);
  const io::JsonValue sh = j.member("shard");
  if (!sh.json().is_null()) {
    if (!sh.json().is_array() || sh.json().size() != 2)
      sh.refuse(sh.describe(), "null, or a list [I, N] of shard I of N");
    const std::vector<io::JsonValue> in = sh.array(2, 2);
    const std::size_t n = in[1].size(kMaxShards);
    const std::size_t i = in[0].size(n);
    if (i < 1) in[0].refuse(in[0].describe(), "a shard number from 1 to N");
    s.shard = Shard{static_cast<int>(i), static_cast<int>(n)};
  }
  if (const auto d = j.optional_member("driver")) {
    s.driver = d->string();
    if (s.driver.empty() || s.driver.size() > kMaxDriverText)
      d->refuse(d->describe(), fmt::format("the description of the campaign's driver (1 to {} "
                                           "characters)",
                                           kMaxDriverText));
  }
  return s;
}

CampaignState state_from_text(const std::string& text, const std::string& shown) {
  return state_from(io::parse_json_text(text, {shown, kStateIs, ""}));
}

CampaignState read_state(const fs::path& dir) {
  return state_from(read_own_json(dir / kStateFile, kStateIs, "", kMaxStateBytes));
}

namespace {

std::string shard_text(std::optional<Shard> s) {
  return s ? fmt::format("{}/{}", s->index, s->count) : std::string("none (the whole campaign)");
}

std::string driver_text(const std::string& driver) {
  return driver.empty() ? std::string("the scenario's driver")
                        : fmt::format("the driver '{}'", driver);
}

/// The job number of a record's file name (NNNNNNN.json), or nullopt.
std::optional<std::size_t> record_number(const std::string& name) {
  if (name.size() != 12 || name.compare(7, 5, ".json") != 0) return std::nullopt;
  std::size_t k = 0;
  for (std::size_t i = 0; i < 7; ++i) {
    if (name[i] < '0' || name[i] > '9') return std::nullopt;
    k = k * 10 + static_cast<std::size_t>(name[i] - '0');
  }
  return k;
}

/// Whether `name` is a temporary of an atomic write of one of `files` (io::temp_beside:
/// `.NAME.iwdsim-tmp-PID`); with `records`, of a job record.
bool is_temp_of(const std::string& name, const std::vector<std::string>& files, bool records) {
  const std::string tag = ".iwdsim-tmp-";
  const auto at = name.find(tag);
  if (name.empty() || name[0] != '.' || at == std::string::npos) return false;
  const std::string pid = name.substr(at + tag.size()), of = name.substr(1, at - 1);
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return false;
  if (records && record_number(of)) return true;
  return std::find(files.begin(), files.end(), of) != files.end();
}

/// Removes the temporaries of killed writers in `dir`: only regular files with their names,
/// never following a link. Called with the folder's lock held, so no live writer owns them.
void remove_temps(const fs::path& dir, const std::vector<std::string>& files, bool records) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (is_temp_of(n, files, records) && not_regular(e.path()).empty()) fs::remove(e.path(), ec);
  }
}

/// Creates `dir` (and its parents): refused with the path and why, as `run` refuses -o DIR.
void create_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    refuse(dir, fmt::format("a folder that cannot be created ({})", ec.message()),
           "a folder this user can create and write");
}

std::string record_name(std::size_t job) {
  return fmt::format("{:07d}.json", job);
}

// Numbers as io writes them (io/number_format.hpp): CSV empty, JSON null for none.
auto& ojnum = io::ordered_json_number;

}  // namespace

CampaignProgress progress_of(std::size_t done, std::size_t total, std::size_t resumed,
                             double elapsed_s) {
  CampaignProgress p;
  p.done = done;
  p.total = total;
  p.resumed = resumed;
  p.jobs_per_s = elapsed_s > 0 ? static_cast<double>(done - resumed) / elapsed_s : 0.0;
  p.eta_s = p.jobs_per_s > 0 ? static_cast<double>(total - done) / p.jobs_per_s : 0.0;
  return p;
}

nlohmann::ordered_json summary_json(const std::vector<double>& values) {
  const Summary s = summarise(values);
  return {{"n", s.n},
          {"mean", ojnum(s.mean)},
          {"sd", ojnum(s.sd)},
          {"p5", ojnum(s.p5)},
          {"p50", ojnum(s.p50)},
          {"p95", ojnum(s.p95)},
          {"min", ojnum(s.min)},
          {"max", ojnum(s.max)},
          {"ci95_low", ojnum(s.ci95_low)},
          {"ci95_high", ojnum(s.ci95_high)}};
}

const std::string& build_id() {
  static const std::string id = io::build_id();
  return id;
}

CampaignDir::CampaignDir(const Plan& plan, const fs::path& dir, std::optional<Shard> shard,
                         const std::string& driver)
    : plan_(plan), dir_(dir), shard_(shard), driver_(driver) {
  for (std::size_t k = 0; k < plan.jobs(); ++k)
    if (!shard || shard->owns(k)) jobs_.push_back(k);
  done_.assign(plan.jobs(), false);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    refuse(dir, "a file, not a folder", "a new folder or a campaign folder to resume");
  io::check_output_folder(dir);
  const bool fresh = !fs::exists(st) || fs::is_empty(dir, ec);
  if (!fresh && not_regular(dir / kStateFile) == "absent")
    refuse(dir, "a folder that iwdsim campaign did not start (no " + std::string(kStateFile) + ")",
           "a new or empty folder, or a campaign folder to resume");
  if (fresh) {
    create_folder(dir);
    lock_ = std::make_unique<io::ResultLock>(dir, dir.string());
    create_folder(dir / "rows");
    io::write_file_atomic(dir / kStateFile, state_of(plan, shard, driver_).dump(2) + "\n");
    return;
  }
  lock_ = std::make_unique<io::ResultLock>(dir, dir.string());
  resume_checks();
  // Only once nothing was refused: the temporaries of writers that were killed (no live writer
  // is left: the lock is held).
  remove_temps(dir, kResultFiles, false);
  remove_temps(dir / "rows", {}, true);
}

void CampaignDir::resume_checks() {
  const CampaignState have = read_state(dir_);
  if (have.plan_hash != plan_.hash)
    refuse(dir_,
           fmt::format("a campaign started with another plan, or with scenario files that "
                       "have changed since (plan hash {}, this plan's {})",
                       have.plan_hash.substr(0, 12), plan_.hash.substr(0, 12)),
           "the plan and files it was started with, or a new folder");
  if (have.build_id != build_id())
    refuse(dir_,
           fmt::format("a campaign started by another build of iwdsim (build {}, this one {})",
                       have.build_id.substr(0, 12), build_id().substr(0, 12)),
           "the build it was started with, or a new folder");
  if (have.jobs != plan_.jobs())
    refuse(
        dir_ / kStateFile,
        fmt::format("jobs: {} (this plan has {}; the file was changed)", have.jobs, plan_.jobs()),
        kStateIs);
  const bool same_shard =
      have.shard.has_value() == shard_.has_value() &&
      (!shard_ || (have.shard->index == shard_->index && have.shard->count == shard_->count));
  if (!same_shard)
    refuse(dir_,
           fmt::format("a campaign folder of shard {} (this run: {})", shard_text(have.shard),
                       shard_text(shard_)),
           "the same --shard as when it was started");
  if (have.driver != driver_)
    refuse(dir_,
           fmt::format("a campaign started with {} (this run: {})", driver_text(have.driver),
                       driver_text(driver_)),
           "the driver it was started with, or a new folder");
  const fs::path rows = dir_ / "rows";
  const std::string rows_kind = not_regular(rows);
  if (rows_kind == "absent") {
    create_folder(rows);  // killed between the state and its rows folder
    return;
  }
  if (rows_kind != "a folder")
    refuse(rows, (rows_kind.empty() ? "a regular file" : rows_kind) + ", not a folder",
           "the rows/ folder of job records iwdsim campaign writes");
  // The records there: regular files (a fifo would hang the aggregation), the others ignored.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(rows, ec)) {
    const auto k = record_number(e.path().filename().string());
    if (!k || *k >= done_.size()) continue;
    if (const std::string kind = not_regular(e.path()); !kind.empty())
      refuse(e.path(), kind + ", not a job record",
             "the record iwdsim campaign wrote (a regular file); remove it to run the job again");
    done_[*k] = true;
  }
  if (ec)
    refuse(rows, fmt::format("a folder that cannot be read ({})", ec.message()),
           "a readable folder");
}

CampaignDir::~CampaignDir() = default;

fs::path CampaignDir::record_file(std::size_t job) const {
  return dir_ / "rows" / record_name(job);
}

fs::path CampaignDir::run_dir(std::size_t job) const {
  return dir_ / "runs" / fmt::format("{:07d}", job);
}

std::vector<std::size_t> CampaignDir::pending() const {
  std::vector<std::size_t> p;
  for (std::size_t k : jobs_)
    if (!done_[k]) p.push_back(k);
  return p;
}

void CampaignDir::write(const JobResult& r) {
  io::write_file_atomic(record_file(r.index), to_record(r).dump() + "\n");
}

namespace {

/// Calls fn(i) for i in [0, n) on `threads` threads (the caller's among them), each i once, in
/// any order; the first exception stops the handing out and is rethrown after every thread ends.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= n) return;
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> g(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const int k =
      std::max(1, std::min<int>(threads, static_cast<int>(std::min<std::size_t>(n, 1024))));
  std::vector<std::thread> pool;
  for (int t = 1; t < k; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::vector<JobResult> run_jobs(const Plan& plan, const std::vector<std::size_t>& jobs, int threads,
                                sim::HandlingMaps& maps) {
  std::vector<JobResult> out(jobs.size());
  parallel_for(jobs.size(), threads,
               [&](std::size_t i) { out[i] = run_job(plan, job_at(plan, jobs[i]), maps); });
  return out;
}

JobRecorder::JobRecorder(CampaignDir& folder, const CampaignOptions& opt)
    : folder_(folder),
      opt_(opt),
      todo_(folder.pending()),
      total_(folder.jobs().size()),
      resumed_(total_ - todo_.size()),
      done_(resumed_),
      t0_(std::chrono::steady_clock::now()) {}

void JobRecorder::record(const JobResult& r) {
  folder_.write(r);
  std::lock_guard<std::mutex> g(mutex_);
  ++done_;
  if (opt_.progress)
    opt_.progress(
        progress_of(done_, total_, resumed_,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count()));
  io::checkpoint("job");
}

void JobRecorder::finish(const Plan& plan) {
  io::throw_if_interrupted();
  if (!opt_.shard) write_outputs(plan, {folder_.path()}, folder_.path(), opt_.driver);
}

void run_campaign(const Plan& plan, const fs::path& dir, const CampaignOptions& opt) {
  if (static_cast<bool>(opt.make_driver) == opt.driver.empty())
    throw std::invalid_argument(
        "run_campaign: a driver factory needs its description, and a description its factory");
  CampaignDir folder(plan, dir, opt.shard, opt.driver);
  JobRecorder jobs(folder, opt);
  sim::HandlingMaps maps;  // one per vehicle, shared by every thread
  if (opt.keep_runs) create_folder(dir / "runs");
  const std::vector<std::size_t>& todo = jobs.todo();
  parallel_for(todo.size(), opt.threads, [&](std::size_t i) {
    jobs.record(run_job(plan, job_at(plan, todo[i]), maps,
                        opt.keep_runs ? folder.run_dir(todo[i]) : fs::path(), opt.make_driver));
  });
  jobs.finish(plan);
}

namespace {

/// The record of job k from the first folder that has it.
JobResult read_record(const std::vector<fs::path>& dirs, std::size_t k) {
  for (const fs::path& d : dirs) {
    const fs::path f = d / "rows" / record_name(k);
    if (not_regular(f) == "absent") continue;
    const io::JsonDocument doc = read_own_json(f, "a job record written by iwdsim campaign",
                                               "remove it to run the job again", kMaxRecordBytes);
    const JobResult r = from_record(doc.root());
    if (r.index != k)
      refuse(f, fmt::format("job: {} (the record of another job, in job {}'s place)", r.index, k),
             "the record iwdsim campaign wrote; remove it to run the job again");
    return r;
  }
  refuse(dirs.front(), fmt::format("no record of job {}", k),
         "every job of the plan done (resume the campaign, or merge every shard)");
}

/// The verdict's criteria of the jobs (docs/motors.md "The duty verdict"), each once, in the
/// order they first appear in job order: the verdict columns of campaign.csv. Empty when no job
/// has a verdict (a motor without ratings). One pass over the records before the rows are
/// written.
std::vector<std::string> verdict_criteria(const Plan& plan, const std::vector<fs::path>& dirs) {
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < plan.jobs(); ++k) {
    if (k % 256 == 0) io::throw_if_interrupted();
    for (const auto& c : read_record(dirs, k).verdict)
      if (std::find(keys.begin(), keys.end(), c.first) == keys.end()) keys.push_back(c.first);
  }
  return keys;
}

/// campaign.json's `verdict` of one design point: per criterion the routes judged, the routes
/// on which it meets and their share (null when no route was judged).
nlohmann::ordered_json verdict_shares(const std::vector<std::string>& criteria,
                                      const std::vector<std::size_t>& judged,
                                      const std::vector<std::size_t>& meeting) {
  nlohmann::ordered_json v = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < criteria.size(); ++c)
    v[criteria[c]] = {{"routes_judged", judged[c]},
                      {"routes_meeting", meeting[c]},
                      {"share", judged[c] ? ojnum(static_cast<double>(meeting[c]) /
                                                  static_cast<double>(judged[c]))
                                          : nlohmann::ordered_json()}};
  return v;
}

}  // namespace

void write_outputs(const Plan& plan, const std::vector<fs::path>& record_dirs, const fs::path& out,
                   const std::string& driver) {
  const auto& defs = figure_defs();
  const std::size_t per_point = plan.routes_per_point();
  io::AtomicFile csv(out / "campaign.csv");
  io::AtomicFile timing(out / "timing.csv");
  const std::vector<std::string> criteria = verdict_criteria(plan, record_dirs);
  csv.stream() << csv_header(plan, criteria);
  timing.stream() << "job,wall_s\n";
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  std::size_t failed_all = 0;
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    // One design point's rows: its figures over routes, in job order; memory per job is its
    // figures only.
    std::vector<std::vector<double>> fig(defs.size());
    std::map<std::string, int> stops;
    analysis::Histogram hist;
    std::size_t failed = 0;
    std::vector<std::size_t> judged(criteria.size()), meeting(criteria.size());
    for (std::size_t r = 0; r < per_point; ++r) {
      const std::size_t k = p * per_point + r;
      if (k % 256 == 0) io::throw_if_interrupted();
      const JobResult jr = read_record(record_dirs, k);
      csv.stream() << csv_row(plan, jr, criteria);
      for (const auto& [key, meets] : jr.verdict) {
        if (meets == kNotJudged) continue;
        const auto c = static_cast<std::size_t>(std::find(criteria.begin(), criteria.end(), key) -
                                                criteria.begin());
        ++judged[c];
        if (meets == kMeets) ++meeting[c];
      }
      timing.stream() << k << "," << io::csv_number(jr.wall_s) << "\n";
      for (std::size_t f = 0; f < defs.size(); ++f) fig[f].push_back(jr.figures[f]);
      ++stops[jr.stop_reason];
      if (!jr.failure.empty()) ++failed;
      const auto& h = jr.histogram;
      if (!h.seconds.empty()) {
        if (hist.seconds.empty()) {
          hist = h;
        } else if (h.seconds.size() == hist.seconds.size()) {
          for (std::size_t c = 0; c < h.seconds.size(); ++c) hist.seconds[c] += h.seconds[c];
          hist.out_of_frame_s += h.out_of_frame_s;
        }
      }
    }
    failed_all += failed;
    nlohmann::ordered_json design = nlohmann::ordered_json::object();
    for (const auto& kv : plan.points[p].values) design[kv.first] = kv.second;
    nlohmann::ordered_json figures = nlohmann::ordered_json::object();
    for (std::size_t f = 0; f < defs.size(); ++f) {
      figures[defs[f].column] = summary_json(fig[f]);
    }
    // The 95 % half width of the mean against the number of routes, over the first n routes in
    // job order: how many routes are enough.
    nlohmann::ordered_json by_routes = {{"routes", nlohmann::ordered_json::array()}};
    for (const char* col : {"average_speed_kmh", "max_motor_outlet_c", "energy_kwh_per_km"}) {
      std::size_t f = 0;
      while (f < defs.size() && std::string(defs[f].column) != col) ++f;
      nlohmann::ordered_json hw = nlohmann::ordered_json::array();
      std::vector<double> first;
      for (std::size_t n = 1; n <= fig[f].size(); ++n) {
        first.push_back(fig[f][n - 1]);
        if (n < 2) continue;
        const Summary s = summarise(first);
        hw.push_back(s.n >= 2 ? ojnum(ci95_half_width(s.n, s.sd)) : nlohmann::ordered_json());
        if (std::string(col) == "average_speed_kmh") by_routes["routes"].push_back(n);
      }
      by_routes[col] = hw;
    }
    nlohmann::ordered_json h = nlohmann::ordered_json();
    if (!hist.seconds.empty())
      h = {{"speed_max_radps", hist.speed_max_radps},
           {"torque_max_nm", hist.torque_max_nm},
           {"speed_bins", hist.speed_bins},
           {"torque_bins", hist.torque_bins},
           {"seconds", hist.seconds},
           {"out_of_frame_s", hist.out_of_frame_s}};
    nlohmann::ordered_json point = {
        {"point", p},       {"design", design},      {"jobs", per_point},
        {"failed", failed}, {"stop_reasons", stops}, {"figures", figures}};
    if (!criteria.empty()) point["verdict"] = verdict_shares(criteria, judged, meeting);
    point["ci95_half_width_by_routes"] = by_routes;
    point["operating_points_s"] = h;
    points.push_back(std::move(point));
  }
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  for (const auto& d : defs) labels[d.column] = d.label;
  nlohmann::ordered_json j = {{"format", "iwdsim-campaign"},
                              {"format_version", 1},
                              {"plan", fs::path(plan.file).filename().string()},
                              {"plan_hash", plan.hash},
                              {"scenario", plan.scenario_path.filename().string()},
                              {"jobs", plan.jobs()},
                              {"failed_jobs", failed_all},
                              {"design_keys", plan.design_keys},
                              {"roads", plan.roads},
                              {"seeds", plan.seeds},
                              {"handling_maps", plan.handling_maps}};
  if (!driver.empty()) j["driver"] = driver;  // only a caller's driver: others keep their bytes
  j["figures"] = std::move(labels);
  if (!criteria.empty()) j["verdict_criteria"] = criteria;  // only a rated motor's campaign
  j["design_points"] = std::move(points);
  io::AtomicFile js(out / "campaign.json");
  js.stream() << j.dump(1) << "\n";
  io::checkpoint("outputs");  // every file written aside, none renamed yet
  csv.commit();
  timing.commit();
  js.commit();
  report::write_campaign_report(out);
}

namespace {

/// Why `out` may not receive a merge of `plan` ("" when it may): it must be absent, empty, or
/// hold only the files of an earlier merge of the same plan (its campaign.json says which).
std::string why_not_merge_folder(const fs::path& out, const Plan& plan) {
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (!fs::exists(st)) return "";
  if (!fs::is_directory(st)) return "a file, not a folder";
  std::vector<std::string> foreign;
  bool has_json = false;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n == "campaign.json") has_json = true;
    if (std::find(kResultFiles.begin(), kResultFiles.end(), n) == kResultFiles.end() &&
        !is_temp_of(n, kResultFiles, false))
      foreign.push_back(n);
  }
  if (ec) return fmt::format("a folder that cannot be read ({})", ec.message());
  std::sort(foreign.begin(), foreign.end());
  if (!foreign.empty())
    return fmt::format("a folder that iwdsim campaign merge did not write (it holds '{}'{})",
                       foreign.front(),
                       foreign.size() > 1 ? fmt::format(" and {} more", foreign.size() - 1) : "");
  if (!has_json)
    return fs::is_empty(out, ec) ? "" : "a folder without the campaign.json of a merge";
  const io::JsonDocument doc =
      read_own_json(out / "campaign.json", "a campaign.json written by iwdsim campaign merge",
                    "name a new folder with -o", 256u << 20);
  const io::JsonValue j = doc.root();
  if (j.member("format").string() != "iwdsim-campaign")
    return "a campaign.json that is not iwdsim campaign's";
  if (const std::string hash = j.member("plan_hash").string(); hash != plan.hash)
    return fmt::format(
        "the merge of another plan, or of this plan before it changed (plan hash "
        "{}, the shards' {})",
        hash.substr(0, 12), plan.hash.substr(0, 12));
  return "";
}

/// The shards' states: one plan, one build, one division, each shard once, all of them.
void check_shards(const std::vector<fs::path>& shards, const std::vector<CampaignState>& states,
                  const Plan& plan) {
  std::vector<bool> seen;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const fs::path& d = shards[s];
    const CampaignState& st = states[s];
    if (st.plan_hash != plan.hash)
      refuse(d, "a shard of another plan, or of a plan that has changed since",
             "shards of one plan, as it was when they ran");
    if (st.build_id != build_id())
      refuse(d, "a shard run by another build of iwdsim", "shards of this build");
    if (!st.shard) refuse(d, "a whole campaign, not a shard", "folders of --shard I/N runs");
    if (st.driver != states.front().driver)
      refuse(d,
             fmt::format("a shard run with {} (the first: {})", driver_text(st.driver),
                         driver_text(states.front().driver)),
             "shards of one driver");
    if (st.jobs != plan.jobs())
      refuse(d / kStateFile,
             fmt::format("jobs: {} (the plan has {}; the file was changed)", st.jobs, plan.jobs()),
             kStateIs);
    const int i = st.shard->index, n = st.shard->count;
    if (seen.empty()) seen.assign(static_cast<std::size_t>(n), false);
    if (static_cast<std::size_t>(n) != seen.size())
      refuse(d, fmt::format("a shard of {} (the first is of {})", n, seen.size()),
             "shards of one division");
    if (seen[static_cast<std::size_t>(i - 1)])
      refuse(d, fmt::format("shard {}/{} a second time", i, n), "each shard once");
    seen[static_cast<std::size_t>(i - 1)] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i] && i < plan.jobs())
      refuse(shards.front(),
             fmt::format("no record of job {} (shard {}/{} is not among the folders)", i, i + 1,
                         seen.size()),
             "every shard of the division, each once");
}

}  // namespace

void merge_shards(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) refuse("command line", "no shard folder", "one or more shard folders");
  std::vector<CampaignState> states;
  for (const fs::path& d : shards) {
    if (!fs::is_directory(d))
      refuse(d, not_regular(d) == "absent" ? "no folder" : "not a folder",
             "the folder of a --shard I/N run");
    if (not_regular(d / kStateFile) == "absent")
      refuse(d, std::string("a folder that iwdsim campaign did not start (no ") + kStateFile + ")",
             "the folder of a --shard I/N run");
    states.push_back(read_state(d));
    io::throw_if_interrupted();
  }
  const Plan plan = load_plan(states.front().plan);
  check_shards(shards, states, plan);
  // Into a new or empty folder, or over an earlier merge of this plan; never into someone's.
  io::check_output_folder(out);
  if (const std::string why = why_not_merge_folder(out, plan); !why.empty())
    refuse(out, why, "a new or empty folder, or an earlier merge of the same plan");
  create_folder(out);
  io::ResultLock lock(out, out.string());
  remove_temps(out, kResultFiles, false);
  write_outputs(plan, shards, out, states.front().driver);
}

}  // namespace iwdsim::campaign
