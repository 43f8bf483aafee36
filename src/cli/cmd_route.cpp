// `iwdsim route`: generates a typical route from a road type and writes it as route CSV and
// optionally OpenDRIVE, printing the realised statistics beside their targets (docs/model.md §6,
// docs/interface.md).
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"
#include "io/output_path.hpp"
#include "io/result_dir.hpp"
#include "io/road_file.hpp"
#include "io/route_export.hpp"
#include "io/scenario.hpp"
#include "road/route_geometry.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::cli {

namespace {

struct RouteOptions {
  std::string road, road_file, scenario, out, xodr;
  double length_m = 0.0, spacing_m = 1.0;
  bool length_given = false;
  std::optional<std::string> seed;  // default 1; checked by parse_seed
};

// Sample statistics of one route function.
struct Sample {
  double sum = 0, sum2 = 0, min = INFINITY, max = -INFINITY;
  long n = 0;
  void add(double v) {
    sum += v, sum2 += v * v, ++n;
    min = std::min(min, v), max = std::max(max, v);
  }
  double mean() const { return sum / static_cast<double>(n); }
  double std() const {
    return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean() * mean()));
  }
};

// The length and spacing options against their limits (io::kMaxRouteLength_m, kMaxRouteRows).
void check_length_and_spacing(const RouteOptions& o, io::Diagnostics& diag) {
  // Bounded so that the command ends: the geometry is integrated every metre whatever the
  // spacing, and every row is written (io::kMaxRouteLength_m, io::kMaxRouteRows).
  // The allowed range in full, "finite" for a non-finite value: "a number > 0" would not say
  // why inf is refused.
  if (!(o.length_m > 0.0 && o.length_m <= io::kMaxRouteLength_m))
    diag.add({"command line", "--length-m", 0, fmt::format("{:g}", o.length_m),
              fmt::format("a {}number in (0, {:g}] (10 000 km)",
                          std::isfinite(o.length_m) ? "" : "finite ", io::kMaxRouteLength_m)});
  if (!(o.spacing_m > 0.0) || !std::isfinite(o.spacing_m))
    diag.add({"command line", "--spacing-m", 0, fmt::format("{:g}", o.spacing_m),
              std::isfinite(o.spacing_m) ? "a number > 0" : "a finite number > 0"});
  else if (o.length_m > 0.0 && o.length_m <= io::kMaxRouteLength_m &&
           !(o.length_m / o.spacing_m + 2.0 <= io::kMaxRouteRows))
    diag.add({"command line", "--spacing-m", 0,
              fmt::format("{:g} ({:.3g} rows over {:g} m)", o.spacing_m,
                          o.length_m / o.spacing_m + 1.0, o.length_m),
              fmt::format("a spacing giving at most {:g} rows", io::kMaxRouteRows)});
  else if (o.length_m > 0.0 && o.length_m <= io::kMaxRouteLength_m && o.spacing_m > o.length_m)
    diag.add({"command line", "--spacing-m", 0,
              fmt::format("{:g} (longer than the route, --length-m {:g})", o.spacing_m, o.length_m),
              fmt::format("a number in (0, {:g}]: at most the route's length", o.length_m)});
}

// `iwdsim route --scenario S.yaml`: the scenario's route (a file, a constant road, a generated
// one, an OpenDRIVE import) written as the route CSV and, with --xodr, OpenDRIVE; --length-m
// defaults to a finite route's length.
int run_route_scenario(RouteOptions o) {
  io::Diagnostics diag;
  if (!o.road.empty() || !o.road_file.empty())
    diag.add({"command line", "--scenario", 0, "--scenario with --road or --road-file",
              "exactly one of --road PRESET, --road-file ROAD.yaml or --scenario S.yaml"});
  diag.throw_if_any();
  const io::Scenario s = io::load_scenario(o.scenario, {}, parse_seed(o.seed));
  if (!o.length_given) {
    if (!std::isfinite(s.route->length_m()))
      diag.add({"command line", "--length-m", 0, "none, and the scenario's route is endless",
                "--length-m L for an endless route"});
    o.length_m = s.route->length_m();
  }
  diag.throw_if_any();
  check_length_and_spacing(o, diag);
  diag.throw_if_any();
  io::check_output_file(o.out, "-o");
  if (!o.xodr.empty()) io::check_output_file(o.xodr, "--xodr");
  const core::Route& route = *s.route;
  road::RouteGeometry geometry(route);
  io::remove_stale_temps(o.out);
  if (!o.xodr.empty()) io::remove_stale_temps(o.xodr);
  io::write_route_csv(o.out, route, geometry, o.length_m, o.spacing_m);
  io::checkpoint("between-files");
  const road::PlanPoint end = geometry.at(o.length_m);
  std::optional<io::XodrFit> fit;
  if (!o.xodr.empty()) {
    road::RouteGeometry fresh(route);
    fit = io::write_route_xodr(o.xodr, route, fresh, o.length_m, {s.road_surface, s.lane_width_m});
  }
  fmt::print("route: scenario {} ({}), {:g} m -> {}\n", o.scenario, s.route_description, o.length_m,
             o.out);
  fmt::print("end point x {:.1f} m, y {:.1f} m, z {:.1f} m\n", end.x_m, end.y_m, end.z_m);
  if (fit)
    fmt::print(
        "opendrive: {} plan-view records -> {}; max position error {:.3g} m (bound {:g} m)\n",
        fit->records, o.xodr, fit->max_position_error_m, fit->tolerance_m);
  return kExitOk;
}

int run_route(const RouteOptions& o) {
  if (!o.scenario.empty()) return run_route_scenario(o);
  io::Diagnostics diag;
  if (o.road.empty() == o.road_file.empty())
    diag.add({"command line", "--road", 0,
              o.road.empty() ? "neither --road nor --road-file" : "both --road and --road-file",
              "exactly one of --road PRESET or --road-file ROAD.yaml"});
  if (!o.length_given)
    diag.add({"command line", "--length-m", 0, "none", "--length-m L with --road or --road-file"});
  else
    check_length_and_spacing(o, diag);
  diag.throw_if_any();
  diag.throw_if_any();
  const std::uint64_t seed = parse_seed(o.seed).value_or(1);
  io::check_output_file(o.out, "-o");
  if (!o.xodr.empty()) io::check_output_file(o.xodr, "--xodr");
  const std::string which = o.road.empty() ? o.road_file : o.road;
  if (const std::string allowed = io::unknown_road_preset(o.road);
      !o.road.empty() && !allowed.empty()) {
    diag.add({"command line", "--road", 0, "unknown preset '" + o.road + "'", allowed});
    diag.throw_if_any();
  }
  const road::RoadDef def = io::load_road(which, std::filesystem::current_path(), diag);
  diag.throw_if_any();

  const road::StatisticalRoute route(def, seed, o.length_m);
  road::RouteGeometry geometry(route);  // forgets what it has written (constant memory)
  // Each file is written under a private temporary name beside it and renamed when complete;
  // those of killed runs are removed here, those of an interrupted one as it unwinds.
  io::remove_stale_temps(o.out);
  if (!o.xodr.empty()) io::remove_stale_temps(o.xodr);
  io::write_route_csv(o.out, route, geometry, o.length_m, o.spacing_m);
  io::checkpoint("between-files");
  const road::PlanPoint end = geometry.at(o.length_m);  // the end is still held
  std::optional<io::XodrFit> fit;
  if (!o.xodr.empty()) {
    road::RouteGeometry fresh(route);
    fit = io::write_route_xodr(o.xodr, route, fresh, o.length_m, {def.surface, def.lane_width_m});
  }

  Sample k, g, mu, f;
  double c_muf = 0;
  for (double s = 0.0; s <= o.length_m; s += o.spacing_m) {
    const core::RoadPoint p = route.at(s);
    k.add(p.curvature_per_m), g.add(p.grade), mu.add(p.mu), f.add(p.f);
    c_muf += p.mu * p.f;
  }
  const double r_muf = (c_muf / static_cast<double>(mu.n) - mu.mean() * f.mean()) /
                       std::max(mu.std() * f.std(), 1e-300);
  const road::ExpectedStats t = road::expected_stats(def);
  fmt::print("route: road {}, seed {}, {:g} m, {} rows -> {}\n", def.name, seed, o.length_m, k.n,
             o.out);
  fmt::print("{:<18} {:>12} {:>12} {:>12} {:>12}   {:>12} {:>12}\n", "function", "mean", "target",
             "std", "target", "min", "max");
  auto line = [](const char* name, const Sample& s, double tm, double ts) {
    fmt::print("{:<18} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g}   {:>12.5g} {:>12.5g}\n", name,
               s.mean(), tm, s.std(), ts, s.min, s.max);
  };
  line("curvature_per_m", k, t.k_mean_per_m, t.k_std_per_m);
  line("grade", g, t.grade_mean, t.grade_std);
  line("mu", mu, t.mu_mean, t.mu_std);
  line("f", f, t.f_mean, t.f_std);
  // An empirical grade is bounded by its table's ends.
  const std::vector<double>& gq = def.grade.quantiles;
  const double grade_limit = def.grade.marginal == road::LineMarginal::empirical
                                 ? std::max(std::abs(gq.front()), std::abs(gq.back()))
                                 : def.grade.max_abs_grade;
  fmt::print(
      "limits: |k| <= {:.5g} 1/m (R_min {:g} m), |grade| <= {:g}, mu in [{:g}, {:g}], f in "
      "[{:g}, {:g}]\n",
      1.0 / def.curvature.min_radius_m, def.curvature.min_radius_m, grade_limit, def.mu.min,
      def.mu.max, def.f.min, def.f.max);
  fmt::print("corr(mu, f) {:.3f} (target {:.3f}); end point x {:.1f} m, y {:.1f} m, z {:.1f} m\n",
             r_muf, def.mu_f_correlation, end.x_m, end.y_m, end.z_m);
  fmt::print(
      "(targets are ensemble values; one route differs by its sampling error, which "
      "shrinks with length)\n");
  if (fit)
    fmt::print(
        "opendrive: {} plan-view records -> {}; max position error {:.3g} m (bound {:g} m)\n",
        fit->records, o.xodr, fit->max_position_error_m, fit->tolerance_m);
  return kExitOk;
}

}  // namespace

void register_route(CLI::App& app, int& status) {
  auto opts = std::make_shared<RouteOptions>();
  CLI::App* cmd = app.add_subcommand("route", "Generate a typical route from road statistics");
  auto* road = cmd->add_option("--road", opts->road, "Road preset name (see roads/)");
  auto* file = cmd->add_option("--road-file", opts->road_file, "Road description YAML file");
  road->excludes(file);
  auto* scen = cmd->add_option("--scenario", opts->scenario,
                               "Scenario whose route to write (e.g. route: { opendrive: ... })");
  scen->excludes(road);
  scen->excludes(file);
  cmd->add_option("--length-m", opts->length_m,
                  "Route length [m] (with --scenario: the route's own length by default)");
  cmd->add_option("--seed", opts->seed, "Random seed (the route is reproducible from it)");
  cmd->add_option("-o,--output", opts->out, "Route CSV file to write")->required();
  cmd->add_option("--xodr", opts->xodr, "OpenDRIVE file of the geometry to write as well");
  cmd->add_option("--spacing-m", opts->spacing_m, "Row spacing of the CSV [m] (default: 1)");
  cmd->callback([opts, cmd, &status] {
    opts->length_given = cmd->count("--length-m") > 0;
    status = guarded([&] { return run_route(*opts); });
  });
}

}  // namespace iwdsim::cli
