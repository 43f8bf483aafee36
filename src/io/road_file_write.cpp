// Writing fitted road files (docs/routes.md "Fitting road statistics").
#include "io/road_file_write.hpp"

#include <fmt/format.h>

#include "io/csv.hpp"
#include "io/number_format.hpp"

namespace iwdsim::io {

namespace {

std::string num(double x) {
  return text_number(x);
}

std::string correlation_text(const road::CorrelationDef& c) {
  if (c.model == road::CorrelationModel::exponential_cosine)
    return fmt::format(
        "{{ model: exponential_cosine, correlation_length_m: {}, wavelength_m: {}, "
        "cutoff_wavelength_m: {} }}",
        num(c.correlation_length_m), num(c.wavelength_m), num(c.cutoff_wavelength_m));
  return fmt::format("{{ model: exponential, correlation_length_m: {}, cutoff_wavelength_m: {} }}",
                     num(c.correlation_length_m), num(c.cutoff_wavelength_m));
}

// A flow list, ten values a line.
std::string list_text(const std::vector<double>& v, const std::string& indent) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += i % 10 == 0 ? ",\n" + indent : ", ";
    s += num(v[i]);
  }
  return s + "]";
}

std::string fit_comment(const road::LineFit& f) {
  if (f.constant) return "  # every measured value equal: no correlation to fit\n";
  return fmt::format(
      "  # least squares on the autocorrelation at {} lags up to {} m: rms residual {:.4f} "
      "(exponential), {:.4f} (exponential_cosine)\n",
      f.lags_m.size(), num(f.lags_m.back()), f.exponential.rms_residual,
      f.exponential_cosine.rms_residual);
}

std::string bounded_text(const char* key, const char* q, const road::BoundedDef& b) {
  std::string s =
      fmt::format("{}:\n  {}_min: {}\n  {}_max: {}\n", key, q, num(b.min), q, num(b.max));
  if (b.marginal == road::Marginal::beta)
    s +=
        fmt::format("  marginal: beta\n  beta_a: {}\n  beta_b: {}\n", num(b.beta_a), num(b.beta_b));
  else
    s += "  marginal: uniform\n";
  return s + "  correlation: " + correlation_text(b.correlation) + "\n";
}

}  // namespace

std::string fitted_road_text(const road::RoadFit& fit, const road::FitOptions& options,
                             const std::vector<FitSource>& sources,
                             const std::string& surface_from) {
  const road::RoadDef& r = fit.road;
  std::string src = "iwdsim road fit of";
  for (std::size_t i = 0; i < sources.size(); ++i)
    src += fmt::format("{} {} ({} m, sha256 {})", i ? ";" : "", sources[i].file,
                       num(sources[i].length_m), sources[i].sha256);
  src += "; friction and resistance from " + surface_from;
  std::string s;
  s += "# Road statistics fitted by `iwdsim road fit` from measured roads (docs/routes.md,\n"
       "# \"Fitting road statistics\"): curvature and grade as empirical marginals (quantile\n"
       "# tables at probabilities i/(M-1)) with correlation functions fitted to their\n"
       "# autocorrelation; friction and resistance are not seen in geometry.\n";
  s += fmt::format(
      "# fit: {} quantiles, lags up to {} m, cut-offs {} m (curvature), {} m (grade)\n",
      options.quantiles, num(options.max_lag_m), num(options.curvature_cutoff_wavelength_m),
      num(options.grade_cutoff_wavelength_m));
  s += fmt::format("name: {}\n", r.name);
  s += fmt::format("description: fitted from {} m of measured road\n", num(fit.length_m));
  std::string quoted;  // a YAML double-quoted scalar
  for (char c : src) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  s += "source: \"" + quoted + "\"\n";
  s += fmt::format("surface: {}\nlane_width_m: {}\nharmonics: {}\n", r.surface, num(r.lane_width_m),
                   r.harmonics);
  s += fmt::format(
      "curvature:\n  # measured: mean {:.5g} 1/m, sd {:.5g} 1/m\n  marginal: empirical\n"
      "  min_radius_m: {}  # 1 / the largest |k| of the table [m]\n"
      "  quantiles_per_m: {}  # [1/m]\n  correlation: {}  # lengths [m]\n",
      fit.curvature.moments.mean, fit.curvature.moments.sd, num(r.curvature.min_radius_m),
      list_text(r.curvature.quantiles_per_m, "    "), correlation_text(r.curvature.correlation));
  s += fit_comment(fit.curvature);
  if (!fit.flat) {
    s += fmt::format(
        "grade:\n  # measured: mean {:.5g}, sd {:.5g} (tan of the slope angle)\n  marginal: "
        "empirical\n"
        "  quantiles: {}  # [-]\n  correlation: {}  # lengths [m]\n",
        fit.grade.moments.mean, fit.grade.moments.sd, list_text(r.grade.quantiles, "    "),
        correlation_text(r.grade.correlation));
    s += fit_comment(fit.grade);
  }
  s += bounded_text("friction", "mu", r.mu);
  s += bounded_text("resistance", "f", r.f);
  s += fmt::format("mu_f_correlation: {}\n", num(r.mu_f_correlation));
  return s;
}

void write_road_file(const std::filesystem::path& file, const std::string& text) {
  write_file_atomic(file, text);
}

}  // namespace iwdsim::io
