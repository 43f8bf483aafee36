// `iwdsim run SCENARIO.yaml [-o DIR] [--seed N] [--set key.path=value ...]` (docs/interface.md).
#include <fmt/format.h>

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <optional>

#include "cli/commands.hpp"
#include "core/units.hpp"
#include "io/batch.hpp"
#include "io/diagnostics.hpp"
#include "io/output_path.hpp"
#include "io/scenario.hpp"
#include "report/report.hpp"
#include "sim/run_checks.hpp"

namespace iwdsim::cli {

namespace {

struct RunArgs {
  std::string scenario;
  std::string out = "out";
  std::optional<std::string> seed;  // checked by parse_seed: CLI11 would wrap -1
  std::vector<std::string> sets;
};

int do_run(const RunArgs& a) {
  const std::optional<std::uint64_t> seed = parse_seed(a.seed);
  const io::Overrides sets = parse_sets(a.sets);
  io::check_output_folder(a.out);  // before the simulation: a run found unwritable at its end
  const io::Scenario s = io::load_scenario(a.scenario, sets, seed);
  if (s.driver.type == sim::DriverKind::kHuman) {
    io::Diagnostics d;
    d.add({a.scenario, "driver.type", s.driver.line, "'human'",
           "auto, open_loop or replay in a batch run; a person drives with `iwdsim drive " +
               a.scenario + "`"});
    throw io::InputError(d);
  }
  io::BatchOptions opt;
  sim::HandlingMaps maps;
  opt.handling_maps = &maps;
  const bool tty = isatty(fileno(stderr));
  opt.progress = [tty](const io::Progress& p) {
    fmt::print(stderr, "{}  t = {:8.1f} s   s = {:9.1f} m   {:5.1f} %{}", tty ? "\r" : "", p.t_s,
               p.distance_m, 100.0 * p.fraction, tty ? "" : "\n");
  };
  opt.before_commit = [](const std::filesystem::path& dir) { report::write_report(dir); };
  io::BatchResult r;
  try {
    r = io::run_batch(s, a.out, opt);
  } catch (const core::NumericalError& e) {
    print_numerical_failure(e);
    return kExitNumerical;
  }
  if (tty) fmt::print(stderr, "\r{:60}\r", "");
  const auto& j = r.summary;
  fmt::print("iwdsim run {}\n", a.scenario);
  fmt::print("  vehicle        {}\n", s.vehicle.name);
  fmt::print("  route          {}\n", s.route_description);
  fmt::print("  stopped        {} after {:.1f} s, {:.1f} m\n", j["stop_reason"].get<std::string>(),
             j["duration_s"].get<double>(), j["distance_m"].get<double>());
  fmt::print("  speed          average {:.2f} km/h, max {:.2f} km/h\n",
             j["average_speed_kmh"].get<double>(), j["max_speed_kmh"].get<double>());
  const auto& e = j["energy"];
  fmt::print(
      "  energy         motors {:.3f} kWh mech, {:.3f} kWh electric, regen {:.3f} kWh, "
      "losses {:.3f} kWh, {:.3f} kWh/km\n",
      e["motor_mech_kwh"].get<double>(), e["motor_elec_kwh"].get<double>(),
      e["regen_kwh"].get<double>(), e["loss_kwh"].get<double>(), e["kwh_per_km"].get<double>());
  fmt::print("  energy balance relative error {:.2e}\n", e["balance_error"].get<double>());
  if (j.contains("battery")) {  // docs/model.md §8
    const auto& b = j["battery"];
    fmt::print(
        "  battery        {:.4f} kWh/km at the battery ({:.4f} kWh/mi), {:.3f} kWh drawn, state "
        "of charge {:.4f} → {:.4f}, balance error {:.2e}\n",
        b["kwh_per_km"].get<double>(), b["kwh_per_km"].get<double>() * 1.609344,
        b["drawn_kwh"].get<double>(), b["soc_initial"].get<double>(), b["soc_final"].get<double>(),
        b["balance_error"].get<double>());
  }
  if (!j["coolant"].is_null() && j["coolant"].contains("heat_balance_error"))
    fmt::print("  coolant        max motor outlet {:.2f} °C, max radiator {:.2f} °C\n",
               j["coolant"]["max_motor_outlet_c"].get<double>(),
               j["coolant"]["max_radiator_c"].get<double>());
  else if (!j["coolant"].is_null())
    fmt::print("  coolant        none (cooling.enabled: false)\n");
  const auto& so = j["solver"];
  fmt::print(
      "  solver         {} steps ({} rejected), {} rhs evaluations, {:.3f} s wall, "
      "{:.0f}x real time\n",
      so["steps"].get<long>(), so["rejected_steps"].get<long>(), so["rhs_evals"].get<long>(),
      so["wall_s"].get<double>(), so["realtime_factor"].get<double>());
  fmt::print(
      "  outputs        {}/ (summary.json, timeseries.csv, requirements.csv, report.html, "
      "manifest.json)\n",
      a.out);
  // The run's own checks that failed: the result stands (exit 0), told beside it.
  std::fputs(sim::warning_lines(r.result.warnings).c_str(), stderr);
  return kExitOk;
}

}  // namespace

std::optional<std::uint64_t> parse_seed(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  const std::string& t = *text;
  long long v = -1;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0 ||
      v > io::kMaxSeed) {
    io::Diagnostics d;
    d.add({"command line", "--seed", 0, "'" + t + "'",
           fmt::format("a whole number in [0, {}] (as a scenario's route.seed)", io::kMaxSeed)});
    throw io::InputError(d);
  }
  return static_cast<std::uint64_t>(v);
}

io::Overrides parse_sets(const std::vector<std::string>& sets) {
  io::Overrides o;
  io::Diagnostics diag;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      diag.add({"--set " + s, "", 0, "no key before '='", "KEY.PATH=VALUE"});
      continue;
    }
    o.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  diag.throw_if_any();
  return o;
}

void register_run(CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* c = app.add_subcommand("run", "Run a scenario in batch and write its outputs");
  c->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  c->add_option("-o,--out", args->out, "Output folder (default: out)");
  c->add_option("--seed", args->seed, "Seed of the generated route (overrides the scenario's)");
  c->add_option("--set", args->sets, "Override of a scenario key: key.path=value (repeatable)");
  c->callback([args, &status] { status = guarded([&] { return do_run(*args); }); });
}

}  // namespace iwdsim::cli
