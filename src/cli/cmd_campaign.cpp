// `iwdsim campaign PLAN.yaml -o DIR [-j N] [--shard I/N] [--keep-runs]` and
// `iwdsim campaign merge SHARD_DIR... -o DIR` (docs/interface.md, docs/campaigns.md).
#include <fmt/format.h>

#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "campaign/campaign.hpp"
#include "campaign/mpi_campaign.hpp"
#include "cli/commands.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::cli {

namespace {

struct CampaignArgs {
  std::string plan;
  std::string out;
  int threads = 0;  // 0: every core
  std::optional<std::string> shard;
  bool keep_runs = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

campaign::Shard parse_shard(const std::string& t) {
  const auto slash = t.find('/');
  int i = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    const auto a = std::from_chars(t.data(), t.data() + slash, i);
    const auto b = std::from_chars(t.data() + slash + 1, t.data() + t.size(), n);
    ok = a.ec == std::errc() && a.ptr == t.data() + slash && b.ec == std::errc() &&
         b.ptr == t.data() + t.size() && n >= 1 && n <= 100000 && i >= 1 && i <= n;
  }
  if (!ok) {
    io::Diagnostics d;
    d.add({"command line", "--shard", 0, "'" + t + "'", "I/N with 1 <= I <= N <= 100000"});
    throw io::InputError(d);
  }
  return {i, n};
}

std::string duration_text(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{} h {:02d} min", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{} min {:02d} s", t / 60, t % 60);
  return fmt::format("{} s", t);
}

/// One updating line on a terminal; plain lines otherwise, at most one every 5 s (and the last).
std::function<void(const campaign::CampaignProgress&)> progress_printer() {
  const bool tty = isatty(fileno(stderr));
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [tty, last](const campaign::CampaignProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (!tty && p.done != p.total && now - *last < std::chrono::seconds(5)) return;
    *last = now;
    fmt::print(stderr, "{}campaign  {}/{} jobs  {:.2f} jobs/s  {} left{}{}", tty ? "\r" : "",
               p.done, p.total, p.jobs_per_s, duration_text(p.eta_s),
               p.resumed ? fmt::format("  ({} done before)", p.resumed) : "", tty ? "   " : "\n");
  };
}

int do_campaign(const CampaignArgs& a) {
  if (a.plan.empty()) {
    io::Diagnostics d;
    d.add({"command line", "PLAN", 0, "no plan file", "iwdsim campaign PLAN.yaml -o DIR"});
    throw io::InputError(d);
  }
  if (a.out.empty()) {
    io::Diagnostics d;
    d.add({"command line", "-o", 0, "no output folder", "-o DIR: the campaign's folder"});
    throw io::InputError(d);
  }
  if (campaign::started_by_mpi_launcher() && !campaign::mpi_launched()) {
    io::Diagnostics d;
    d.add({"command line", "mpirun", 0, "this iwdsim, built without MPI (IWDSIM_MPI=OFF)",
           "a build with IWDSIM_MPI=ON under mpirun, or -j N threads, or --shard I/N"});
    throw io::InputError(d);
  }
  if (a.keep_runs && campaign::mpi_size() > 1) {
    // The ranks may run on other machines: their runs' folders would be written there.
    io::Diagnostics d;
    d.add({"command line", "--keep-runs", 0,
           fmt::format("--keep-runs under MPI ({} ranks)", campaign::mpi_size()),
           "--keep-runs with threads (-j N, no mpirun) or with --shard I/N on each machine"});
    throw io::InputError(d);
  }
  campaign::CampaignOptions opt;
  if (a.shard) opt.shard = parse_shard(*a.shard);
  opt.threads = a.threads > 0 ? a.threads
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  opt.keep_runs = a.keep_runs;
  const campaign::Plan plan = campaign::load_plan(a.plan);
  const bool lead = campaign::mpi_rank() == 0;
  auto last = std::make_shared<campaign::CampaignProgress>();
  if (lead)
    opt.progress = [print = progress_printer(), last](const campaign::CampaignProgress& p) {
      *last = p;
      print(p);
    };
  const auto t0 = std::chrono::steady_clock::now();
  campaign::run_campaign_mpi(plan, a.out, opt);
  if (!lead) return kExitOk;
  if (isatty(fileno(stderr))) fmt::print(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("iwdsim campaign {}\n", a.plan);
  fmt::print("  jobs           {} ({} design points × {} routes){}\n", plan.jobs(),
             plan.points.size(), plan.routes_per_point(),
             opt.shard ? fmt::format(", shard {}/{}", opt.shard->index, opt.shard->count) : "");
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const std::size_t ran = last->done - last->resumed;
  fmt::print("  ran            {} jobs ({} done before) in {:.1f} s: {:.2f} jobs/s on {} {}\n", ran,
             last->resumed, wall, wall > 0 ? static_cast<double>(ran) / wall : 0.0,
             campaign::mpi_size() > 1 ? campaign::mpi_size() - 1 : opt.threads,
             campaign::mpi_size() > 1 ? "worker ranks" : "threads");
  fmt::print("  peak memory    {:.1f} MB (this process)\n",
             static_cast<double>(ru.ru_maxrss) / 1024.0);
  if (opt.shard)
    fmt::print("  outputs        {}/rows/ (combine the shards with `iwdsim campaign merge`)\n",
               a.out);
  else
    fmt::print("  outputs        {}/ (campaign.csv, campaign.json, timing.csv, report.html)\n",
               a.out);
  return kExitOk;
}

int do_merge(const CampaignArgs& a) {
  if (a.merge_out.empty()) {
    io::Diagnostics d;
    d.add({"command line", "-o", 0, "no output folder", "-o DIR: where the merged files go"});
    throw io::InputError(d);
  }
  std::vector<std::filesystem::path> dirs(a.merge_dirs.begin(), a.merge_dirs.end());
  campaign::merge_shards(dirs, a.merge_out);
  fmt::print(
      "iwdsim campaign merge: {} shards into {}/ (campaign.csv, campaign.json, "
      "timing.csv, report.html)\n",
      dirs.size(), a.merge_out);
  return kExitOk;
}

}  // namespace

void register_campaign(CLI::App& app, int& status) {
  auto args = std::make_shared<CampaignArgs>();
  CLI::App* c = app.add_subcommand(
      "campaign", "Run a plan's jobs (design points × routes) and aggregate their figures");
  c->add_option("plan", args->plan, "Campaign plan YAML file");
  c->add_option("-o,--out", args->out, "Campaign folder (resumed when it exists)");
  c->add_option("-j,--jobs", args->threads, "Sessions run at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--shard", args->shard, "Share of the jobs to run: I/N, the I-th of N");
  c->add_flag("--keep-runs", args->keep_runs, "Keep every job's full outputs in DIR/runs/ as well");
  CLI::App* m = c->add_subcommand("merge", "Combine the folders of --shard runs into one");
  m->add_option("dirs", args->merge_dirs, "Shard folders")->required();
  m->add_option("-o,--out", args->merge_out, "Output folder of the merged files");
  m->callback([args, &status] { status = guarded([&] { return do_merge(*args); }); });
  c->callback([args, c, &status] {
    if (c->got_subcommand("merge")) return;
    const bool lead = campaign::mpi_rank() == 0;
    if (lead) {
      status = guarded([&] { return do_campaign(*args); });
      // Under MPI an error on rank 0 ends the other ranks, which wait for jobs.
      if (status != kExitOk && campaign::mpi_size() > 1) campaign::mpi_abort(status);
      return;
    }
    // The other ranks: a plan they cannot read, rank 0 reads neither and tells it once.
    try {
      status = do_campaign(*args);
    } catch (const io::InputError&) {
      status = kExitBadInput;
    }
  });
}

}  // namespace iwdsim::cli
