// `iwdsim size PLAN.yaml -o DIR [-j N]`: the smallest design that meets targets over a route
// ensemble (docs/sizing.md).
#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "campaign/sizing.hpp"
#include "cli/commands.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"
#include "io/output_path.hpp"
#include "io/result_dir.hpp"

namespace iwdsim::cli {

namespace {

struct SizeArgs {
  std::string plan;
  std::string out;
  int threads = 0;  // 0: every core
};

int do_size(const SizeArgs& a) {
  if (a.plan.empty()) {
    io::Diagnostics d;
    d.add({"command line", "PLAN", 0, "no plan file", "iwdsim size PLAN.yaml -o DIR"});
    throw io::InputError(d);
  }
  if (a.out.empty()) {
    io::Diagnostics d;
    d.add({"command line", "-o", 0, "no output folder", "-o DIR: the sizing's result folder"});
    throw io::InputError(d);
  }
  const int threads = a.threads > 0
                          ? a.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const campaign::SizingPlan plan = campaign::load_sizing_plan(a.plan);
  // The folder is refused before any job runs (one it cannot write with a located line, as a
  // run's); checked again once its lock is held.
  io::check_output_folder(a.out);
  campaign::check_sizing_dir(a.out);
  io::ResultDir dir(a.out);
  campaign::check_sizing_dir(a.out);

  const bool tty = isatty(fileno(stderr));
  const auto t0 = std::chrono::steady_clock::now();
  sim::HandlingMaps maps;  // one per candidate vehicle, shared over the whole sizing
  const campaign::Sizing s = campaign::run_sizing(plan, threads, maps, [tty](const std::string& l) {
    fmt::print(stderr, "{}{}{}", tty ? "\r" : "", l, tty ? "   " : "\n");
  });
  if (tty) fmt::print(stderr, "\n");
  io::write_file_atomic(dir.path() / "sizing.json", campaign::sizing_json(plan, s));
  io::checkpoint("between-files");
  io::write_file_atomic(dir.path() / "sizing.csv", campaign::sizing_csv(plan, s));
  dir.commit(io::sha256_hex("iwdsim size\nplan " + plan.routes.hash), "size");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const auto& c : s.cases)
    for (const auto& w : c.warnings)
      fmt::print(stderr, "warning: {}{}\n",
                 c.swept_value ? fmt::format("{} = {}: ", plan.swept->key, *c.swept_value) : "", w);
  fmt::print("iwdsim size {}\n", a.plan);
  fmt::print("{}", campaign::sizing_summary(plan, s));
  fmt::print("  wall time      {:.1f} s\n", wall);
  fmt::print("  outputs        {}/ (sizing.json, sizing.csv)\n", a.out);
  return kExitOk;
}

}  // namespace

void register_size(CLI::App& app, int& status) {
  auto args = std::make_shared<SizeArgs>();
  CLI::App* c = app.add_subcommand(
      "size", "Find the smallest value of a design variable that meets targets over routes");
  c->add_option("plan", args->plan, "Sizing plan YAML file");
  c->add_option("-o,--out", args->out, "Result folder of the sizing (required)");
  c->add_option("-j,--jobs", args->threads, "Sessions run at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  c->callback([args, &status] { status = guarded([&] { return do_size(*args); }); });
}

}  // namespace iwdsim::cli
