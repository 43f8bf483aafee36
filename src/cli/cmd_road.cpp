// `iwdsim road fit FILE... -o ROAD.yaml`: road statistics estimated from measured roads, written
// as a road file, and checked against routes generated from it (docs/routes.md "Fitting road
// statistics", docs/interface.md).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/measured_road.hpp"
#include "io/output_path.hpp"
#include "io/result_dir.hpp"
#include "io/road_file.hpp"
#include "io/road_file_write.hpp"
#include "report/road_fit_page.hpp"
#include "road/road_fit.hpp"

namespace iwdsim::cli {

namespace {

namespace fs = std::filesystem;

struct FitCommand {
  std::vector<std::string> files;
  std::string out, surface, name, report;
  std::optional<double> mu_min, mu_max, f_min, f_max;
  road::FitOptions fit;
  int check_routes = 100;
};

void check_options(const FitCommand& o, io::Diagnostics& diag) {
  auto bad = [&](const char* option, double v, const std::string& allowed) {
    diag.add({"command line", option, 0, fmt::format("{:g}", v), allowed});
  };
  if (o.files.empty())
    diag.add({"command line", "FILE", 0, "no measured road",
              "one or more measured roads (route CSV files, .csv)"});
  if (!(o.fit.max_lag_m >= 10.0 && o.fit.max_lag_m <= 1e5))
    bad("--max-lag-m", o.fit.max_lag_m, "a number in [10, 1e+05]");
  if (!(o.fit.quantiles >= 2 && o.fit.quantiles <= static_cast<int>(road::kMaxQuantiles)))
    bad("--quantiles", o.fit.quantiles, "a whole number in [2, 10001]");
  if (!(o.fit.curvature_cutoff_wavelength_m >= 2.0 && o.fit.curvature_cutoff_wavelength_m <= 1e7))
    bad("--cutoff-wavelength-m", o.fit.curvature_cutoff_wavelength_m, "a number in [2, 1e+07]");
  if (!(o.fit.grade_cutoff_wavelength_m >= 2.0 && o.fit.grade_cutoff_wavelength_m <= 1e7))
    bad("--grade-cutoff-wavelength-m", o.fit.grade_cutoff_wavelength_m, "a number in [2, 1e+07]");
  if (!(o.check_routes >= 0 && o.check_routes <= 10000))
    bad("--check-routes", o.check_routes, "a whole number in [0, 10000]");
  const bool all_flags = o.mu_min && o.mu_max && o.f_min && o.f_max;
  if (o.surface.empty() && !all_flags)
    diag.add({"command line", "--surface", 0,
              "no --surface and not all of --mu-min, --mu-max, "
              "--f-min, --f-max",
              "--surface PRESET (friction and resistance of a road preset), or all four flags"});
  if (!o.surface.empty())
    if (const std::string allowed = io::unknown_road_preset(o.surface); !allowed.empty())
      diag.add({"command line", "--surface", 0, "unknown preset '" + o.surface + "'", allowed});
}

// Friction and resistance (and surface label, lanes, harmonics): a preset's, then the flags.
road::RoadDef surface_of(const FitCommand& o, io::Diagnostics& diag, std::string& from) {
  road::RoadDef r;
  from = "the flags";
  if (!o.surface.empty()) {
    r = io::load_road(o.surface, fs::current_path(), diag);
    from = "preset " + o.surface;
  }
  if (o.mu_min) r.mu.min = *o.mu_min;
  if (o.mu_max) r.mu.max = *o.mu_max;
  if (o.f_min) r.f.min = *o.f_min;
  if (o.f_max) r.f.max = *o.f_max;
  if (o.mu_min || o.mu_max || o.f_min || o.f_max) from += " (bounds from the flags)";
  return r;
}

int run_fit(const FitCommand& o) {
  io::Diagnostics diag;
  check_options(o, diag);
  diag.throw_if_any();
  io::check_output_file(o.out, "-o");
  const fs::path report =
      o.report.empty() ? fs::path(o.out).replace_extension(".fit.html") : fs::path(o.report);
  if (o.check_routes > 0) io::check_output_file(report, "--report");
  std::string from;
  road::RoadDef surface = surface_of(o, diag, from);
  diag.throw_if_any();

  std::vector<std::shared_ptr<const core::TableRoute>> roads;
  std::vector<const core::Route*> routes;
  std::vector<io::FitSource> sources;
  for (const std::string& f : o.files) {
    auto file_roads = io::load_measured_roads(f, diag);
    if (file_roads.empty()) continue;
    double file_length_m = 0.0;
    for (auto& r : file_roads) {
      file_length_m += r->length_m() - r->s_m().front();
      routes.push_back(r.get());
      roads.push_back(std::move(r));
    }
    sources.push_back({f, io::sha256_file(f), file_length_m});
  }
  diag.throw_if_any();
  double length = 0.0;
  for (const auto* r : routes) length += r->length_m();
  if (!(length >= road::min_fit_length_m(o.fit)))
    diag.add({"command line", "FILE", 0, fmt::format("{:g} m of measured road", length),
              fmt::format("at least {:g} m (4 × --max-lag-m {:g})", road::min_fit_length_m(o.fit),
                          o.fit.max_lag_m)});
  diag.throw_if_any();

  surface.name = o.name.empty() ? fs::path(o.out).stem().string() : o.name;
  const road::RoadFit fit = road::fit_road(routes, surface, o.fit);
  const std::vector<std::string> problems = road::validate(fit.road);
  if (!problems.empty())
    for (const auto& p : problems)
      diag.add({"command line", "FILE", 0, "a fit that is no valid road: " + p,
                "measured roads within the road file's ranges (docs/routes.md §5)"});
  diag.throw_if_any();
  io::write_road_file(o.out, io::fitted_road_text(fit, o.fit, sources, from));
  fmt::print("road fit: {} file(s), {:g} m -> {}\n", sources.size(), fit.length_m, o.out);
  auto say = [](const char* name, const road::LineFit& f, const road::CorrelationDef& c) {
    fmt::print(
        "{:<10} mean {:.5g}, sd {:.5g}; correlation {} length {:.4g} m{}; rms residual "
        "{:.4f}\n",
        name, f.moments.mean, f.moments.sd,
        c.model == road::CorrelationModel::exponential ? "exponential" : "exponential_cosine",
        c.correlation_length_m,
        c.model == road::CorrelationModel::exponential
            ? std::string()
            : fmt::format(", wavelength {:.4g} m", c.wavelength_m),
        c.model == road::CorrelationModel::exponential ? f.exponential.rms_residual
                                                       : f.exponential_cosine.rms_residual);
  };
  say("curvature", fit.curvature, fit.road.curvature.correlation);
  if (fit.flat)
    fmt::print("grade      0 everywhere: a flat road\n");
  else
    say("grade", fit.grade, fit.road.grade.correlation);
  if (o.check_routes > 0) {
    const road::FitCheck check = road::check_fit(fit.road, routes, o.check_routes, o.fit.max_lag_m);
    io::write_file_atomic(report,
                          report::road_fit_page(check, fit, "Road fit: " + fit.road.name, o.out));
    fmt::print(
        "check: {} of {} statistics inside the 2.5–97.5 % band of {} generated routes -> {}\n",
        check.inside(), check.rows.size(), check.routes, report.string());
  }
  return kExitOk;
}

}  // namespace

void register_road(CLI::App& app, int& status) {
  CLI::App* road = app.add_subcommand("road", "Fit road statistics to measured roads (`road fit`)");
  road->require_subcommand(1);
  auto o = std::make_shared<FitCommand>();
  CLI::App* fit = road->add_subcommand(
      "fit", "Fit road statistics (marginals, correlation functions) to measured roads");
  fit->add_option("FILE", o->files,
                  "Measured roads: route CSV (.csv), GPS track (.gpx), OpenDRIVE (.xodr)");
  fit->add_option("-o,--output", o->out, "Road file to write (.yaml)")->required();
  fit->add_option("--surface", o->surface, "Road preset whose friction and resistance to use");
  fit->add_option("--mu-min", o->mu_min, "Lowest maximum friction [-] (instead of the preset's)");
  fit->add_option("--mu-max", o->mu_max, "Highest maximum friction [-]");
  fit->add_option("--f-min", o->f_min, "Lowest rolling-resistance coefficient [-]");
  fit->add_option("--f-max", o->f_max, "Highest rolling-resistance coefficient [-]");
  fit->add_option("--name", o->name, "The road's name (default: the output file's stem)");
  fit->add_option("--max-lag-m", o->fit.max_lag_m,
                  "Largest lag of the autocorrelation fitted [m] (default 500)");
  fit->add_option("--quantiles", o->fit.quantiles, "Values of each quantile table (default 101)");
  fit->add_option("--cutoff-wavelength-m", o->fit.curvature_cutoff_wavelength_m,
                  "Curvature's cut-off wavelength [m] (default 25)");
  fit->add_option("--grade-cutoff-wavelength-m", o->fit.grade_cutoff_wavelength_m,
                  "Grade's cut-off wavelength [m] (default 30)");
  fit->add_option("--report", o->report,
                  "Check page to write (default: the output with extension .fit.html)");
  fit->add_option("--check-routes", o->check_routes,
                  "Generated routes of the check (default 100; 0: no check)");
  fit->callback([o, &status] { status = guarded([&] { return run_fit(*o); }); });
}

}  // namespace iwdsim::cli
