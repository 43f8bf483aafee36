// A campaign's folder and its runs (docs/campaigns.md).
#include "campaign/campaign.hpp"

#include <fmt/format.h>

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
#include <thread>

#include "campaign/stats.hpp"
#include "io/build_info.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"
#include "report/campaign_report.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStateFile = "campaign-state.json";
constexpr const char* kStateFormat = "iwdsim-campaign-state";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

[[noreturn]] void refuse(const fs::path& dir, const std::string& found,
                         const std::string& allowed) {
  io::Diagnostics d;
  d.add({dir.string(), "", 0, found, allowed});
  throw io::InputError(d);
}

nlohmann::json state_of(const Plan& plan, std::optional<Shard> shard) {
  nlohmann::json s = {{"format", kStateFormat},
                      {"format_version", 1},
                      {"plan", fs::absolute(plan.file).lexically_normal().string()},
                      {"plan_hash", plan.hash},
                      {"build_id", build_id()},
                      {"jobs", plan.jobs()}};
  s["shard"] = shard ? nlohmann::json::array({shard->index, shard->count}) : nlohmann::json();
  return s;
}

nlohmann::json read_state(const fs::path& dir) {
  const fs::path f = dir / kStateFile;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(slurp(f));
  } catch (const nlohmann::json::exception& e) {
    refuse(dir, fmt::format("an unreadable {} ({})", kStateFile, e.what()),
           "a campaign folder that iwdsim campaign started");
  }
  if (!s.is_object() || s.value("format", "") != kStateFormat)
    refuse(dir, fmt::format("a {} that is not a campaign's", kStateFile),
           "a campaign folder that iwdsim campaign started");
  return s;
}

std::string record_name(std::size_t job) {
  return fmt::format("{:07d}.json", job);
}

std::string num(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : "null";
}

/// JSON of a number that may be NaN (none).
nlohmann::ordered_json ojnum(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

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

CampaignDir::CampaignDir(const Plan& plan, const fs::path& dir, std::optional<Shard> shard)
    : plan_(plan), dir_(dir), shard_(shard) {
  for (std::size_t k = 0; k < plan.jobs(); ++k)
    if (!shard || shard->owns(k)) jobs_.push_back(k);
  if (fs::exists(dir) && !fs::is_directory(dir))
    refuse(dir, "a file, not a folder", "a new folder or a campaign folder to resume");
  const bool fresh = !fs::exists(dir) || fs::is_empty(dir);
  if (!fresh && !fs::exists(dir / kStateFile))
    refuse(dir, "a folder that iwdsim campaign did not start (no " + std::string(kStateFile) + ")",
           "a new or empty folder, or a campaign folder to resume");
  fs::create_directories(dir / "rows");
  lock_ = std::make_unique<io::ResultLock>(dir, dir.string());
  const nlohmann::json want = state_of(plan, shard);
  if (fresh) {
    io::write_file_atomic(dir / kStateFile, want.dump(2) + "\n");
  } else {
    const nlohmann::json have = read_state(dir);
    if (have.value("plan_hash", "") != plan.hash)
      refuse(dir,
             fmt::format("a campaign started with another plan, or with scenario files that "
                         "have changed since (plan hash {}, this plan's {})",
                         have.value("plan_hash", "?").substr(0, 12), plan.hash.substr(0, 12)),
             "the plan and files it was started with, or a new folder");
    if (have.value("build_id", "") != build_id())
      refuse(dir,
             fmt::format("a campaign started by another build of iwdsim (build {}, this one {})",
                         have.value("build_id", "?").substr(0, 12), build_id().substr(0, 12)),
             "the build it was started with, or a new folder");
    if (have["shard"] != want["shard"])
      refuse(dir,
             fmt::format("a campaign folder of shard {} (this run: {})", have["shard"].dump(),
                         want["shard"].dump()),
             "the same --shard as when it was started");
  }
  io::remove_stale_temps(dir / "rows" / "x");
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
    if (!fs::exists(record_file(k))) p.push_back(k);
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

void run_campaign(const Plan& plan, const fs::path& dir, const CampaignOptions& opt) {
  CampaignDir folder(plan, dir, opt.shard);
  const std::vector<std::size_t> todo = folder.pending();
  const std::size_t total = folder.jobs().size(), resumed = total - todo.size();
  sim::HandlingMaps maps;  // one per vehicle, shared by every thread
  std::mutex mutex;        // progress and the test hooks
  std::size_t done = resumed;
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.keep_runs) fs::create_directories(dir / "runs");
  parallel_for(todo.size(), opt.threads, [&](std::size_t i) {
    const JobResult r = run_job(plan, job_at(plan, todo[i]), maps,
                                opt.keep_runs ? folder.run_dir(todo[i]) : fs::path());
    folder.write(r);
    std::lock_guard<std::mutex> g(mutex);
    ++done;
    if (opt.progress)
      opt.progress(progress_of(
          done, total, resumed,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    io::checkpoint("job");
  });
  io::throw_if_interrupted();
  if (!opt.shard) write_outputs(plan, {dir}, dir);
}

namespace {

/// The record of job k from the first folder that has it.
JobResult read_record(const std::vector<fs::path>& dirs, std::size_t k) {
  for (const fs::path& d : dirs) {
    const fs::path f = d / "rows" / record_name(k);
    if (!fs::exists(f)) continue;
    try {
      JobResult r = from_record(nlohmann::json::parse(slurp(f)));
      if (r.index != k) throw std::runtime_error(fmt::format("it is job {}'s", r.index));
      return r;
    } catch (const std::exception& e) {
      refuse(f, fmt::format("a malformed job record ({})", e.what()),
             "the record iwdsim campaign wrote; remove it to run the job again");
    }
  }
  refuse(dirs.front(), fmt::format("no record of job {}", k),
         "every job of the plan done (resume the campaign, or merge every shard)");
}

}  // namespace

void write_outputs(const Plan& plan, const std::vector<fs::path>& record_dirs,
                   const fs::path& out) {
  const auto& defs = figure_defs();
  const std::size_t per_point = plan.routes_per_point();
  io::AtomicFile csv(out / "campaign.csv");
  io::AtomicFile timing(out / "timing.csv");
  csv.stream() << csv_header(plan);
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
    for (std::size_t r = 0; r < per_point; ++r) {
      const std::size_t k = p * per_point + r;
      const JobResult jr = read_record(record_dirs, k);
      csv.stream() << csv_row(plan, jr);
      timing.stream() << k << "," << num(jr.wall_s) << "\n";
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
    points.push_back({{"point", p},
                      {"design", design},
                      {"jobs", per_point},
                      {"failed", failed},
                      {"stop_reasons", stops},
                      {"figures", figures},
                      {"ci95_half_width_by_routes", by_routes},
                      {"operating_points_s", h}});
  }
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  for (const auto& d : defs) labels[d.column] = d.label;
  const nlohmann::ordered_json j = {{"format", "iwdsim-campaign"},
                                    {"format_version", 1},
                                    {"plan", fs::path(plan.file).filename().string()},
                                    {"plan_hash", plan.hash},
                                    {"scenario", plan.scenario_path.filename().string()},
                                    {"jobs", plan.jobs()},
                                    {"failed_jobs", failed_all},
                                    {"design_keys", plan.design_keys},
                                    {"roads", plan.roads},
                                    {"seeds", plan.seeds},
                                    {"handling_maps", plan.handling_maps},
                                    {"figures", labels},
                                    {"design_points", points}};
  io::AtomicFile js(out / "campaign.json");
  js.stream() << j.dump(1) << "\n";
  csv.commit();
  timing.commit();
  js.commit();
  report::write_campaign_report(out);
}

void merge_shards(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) refuse("command line", "no shard folder", "one or more shard folders");
  const nlohmann::json first = read_state(shards.front());
  const std::string plan_file = first.value("plan", "");
  const Plan plan = load_plan(plan_file);
  std::set<int> seen;
  int count = 0;
  for (const fs::path& d : shards) {
    const nlohmann::json s = read_state(d);
    if (s.value("plan_hash", "") != plan.hash)
      refuse(d, "a shard of another plan, or of a plan that has changed since",
             "shards of one plan, as it was when they ran");
    if (s.value("build_id", "") != build_id())
      refuse(d, "a shard run by another build of iwdsim", "shards of this build");
    if (!s["shard"].is_array())
      refuse(d, "a whole campaign, not a shard", "folders of --shard I/N runs");
    const int i = s["shard"][0].get<int>(), n = s["shard"][1].get<int>();
    if (count != 0 && n != count)
      refuse(d, fmt::format("a shard of {} (the first is of {})", n, count),
             "shards of one division");
    count = n;
    if (!seen.insert(i).second)
      refuse(d, fmt::format("shard {}/{} a second time", i, n), "each shard once");
  }
  // Into a new or empty folder, or over an earlier merge's files; never into someone's folder.
  if (fs::exists(out) &&
      (!fs::is_directory(out) || (!fs::is_empty(out) && !fs::exists(out / "campaign.json"))))
    refuse(out, "a folder (or file) that iwdsim campaign merge did not write",
           "a new or empty folder, or an earlier merge's");
  fs::create_directories(out);
  io::ResultLock lock(out, out.string());
  write_outputs(plan, shards, out);
}

}  // namespace iwdsim::campaign
