// Road description files (SPEC §6.2): validated reading and preset lookup (SPEC §8 errors).
#include "io/road_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace iwdsim::io {

namespace {

using road::CorrelationDef;
using road::CorrelationModel;

CorrelationDef read_correlation(MapReader& parent, const std::string& key) {
  MapReader m = parent.map(key, true);
  CorrelationDef c;
  if (!parent.has(key)) return c;
  const std::string model = m.string("model", std::nullopt, {"exponential", "exponential_cosine"});
  c.model = model == "exponential_cosine" ? CorrelationModel::exponential_cosine
                                          : CorrelationModel::exponential;
  c.correlation_length_m = m.number("correlation_length_m", Range::positive());
  if (c.model == CorrelationModel::exponential_cosine)
    c.wavelength_m = m.number("wavelength_m", Range::positive());
  else if (!m.yaml()["model"].IsScalar() || m.yaml()["model"].Scalar() != "exponential")
    m.accept("wavelength_m");  // the model is already reported wrong; no second line for this
  c.cutoff_wavelength_m = m.number("cutoff_wavelength_m", Range::positive());
  m.accept("source");
  m.finish();
  return c;
}

// A bounded quantity named `q` ("mu" or "f"): keys q_min, q_max, marginal, beta_a, beta_b.
road::BoundedDef read_bounded(MapReader& parent, const std::string& key, const std::string& q,
                              Range range) {
  MapReader m = parent.map(key, true);
  road::BoundedDef b;
  if (!parent.has(key)) return b;
  b.min = m.number(q + "_min", range);
  b.max = m.number(q + "_max", range);
  if (b.min >= b.max)
    m.problem(q + "_max", fmt::format("{:g} (not above {}_min = {:g})", b.max, q, b.min),
              fmt::format("a number > {}_min", q));
  const std::string marginal = m.string("marginal", "uniform", {"uniform", "beta"});
  b.marginal = marginal == "beta" ? road::Marginal::beta : road::Marginal::uniform;
  if (b.marginal == road::Marginal::beta) {
    b.beta_a = m.number("beta_a", Range::closed(1.0, 1e3));
    b.beta_b = m.number("beta_b", Range::closed(1.0, 1e3));
  }
  b.correlation = read_correlation(m, "correlation");
  m.accept("source");
  m.finish();
  return b;
}

}  // namespace

road::RoadDef read_road(MapReader& m) {
  road::RoadDef r;
  r.name = m.string("name");
  m.accept("description");
  m.accept("source");
  r.surface = m.string("surface", "asphalt");
  r.harmonics = m.integer("harmonics", 4, 1024, 64);

  MapReader k = m.map("curvature", true);
  if (m.has("curvature")) {
    r.curvature.sigma_k_per_m = k.number("sigma_k_per_m", Range::non_negative());
    r.curvature.min_radius_m = k.number("min_radius_m", Range::positive());
    r.curvature.correlation = read_correlation(k, "correlation");
    k.accept("source");
    k.finish();
  }

  r.grade = {};
  if (m.has("grade")) {
    MapReader g = m.map("grade");
    r.grade.sigma_grade = g.number("sigma_grade", Range::non_negative());
    r.grade.max_abs_grade = g.number("max_abs_grade", Range::closed(0.0, 1.0));
    if (r.grade.sigma_grade > 0.0 && !(r.grade.max_abs_grade > 0.0))
      g.problem("max_abs_grade", fmt::format("{:g}", r.grade.max_abs_grade),
                "a number > 0 when sigma_grade > 0");
    if (r.grade.sigma_grade > 0.0 || g.has("correlation"))
      r.grade.correlation = read_correlation(g, "correlation");
    g.accept("source");
    g.finish();
  } else {
    m.accept("grade");
  }

  r.mu = read_bounded(m, "friction", "mu", Range::open_closed(0.0, 2.0));
  r.f = read_bounded(m, "resistance", "f", Range::closed(0.0, 1.0));
  r.mu_f_correlation = m.number("mu_f_correlation", Range{-1.0, 1.0, true, true}, 0.0);
  m.finish();
  return r;
}

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("IWDSIM_DATA_DIR"); env && *env) return fs::path(env);
#ifdef IWDSIM_DATA_DIR
  if (std::error_code ec; fs::is_directory(fs::path(IWDSIM_DATA_DIR) / "roads", ec))
    return fs::path(IWDSIM_DATA_DIR);
#endif
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path d = exe.parent_path(); !ec && !d.empty() && d != d.parent_path();
       d = d.parent_path()) {
    if (fs::is_directory(d / "roads", ec)) return d;
    if (fs::is_directory(d / "share" / "iwdsim" / "roads", ec)) return d / "share" / "iwdsim";
  }
  return fs::current_path(ec);
}

std::vector<std::string> road_presets() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(data_dir() / "roads", ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

road::RoadDef load_road(const std::string& preset_or_path, const std::filesystem::path& base_dir,
                        Diagnostics& diag) {
  namespace fs = std::filesystem;
  const bool is_preset = preset_or_path.find('/') == std::string::npos &&
                         !preset_or_path.ends_with(".yaml") && !preset_or_path.empty();
  fs::path file;
  if (is_preset) {
    file = data_dir() / "roads" / (preset_or_path + ".yaml");
    if (std::error_code ec; !fs::is_regular_file(file, ec)) {
      std::string known;
      for (const auto& n : road_presets()) known += (known.empty() ? "" : ", ") + n;
      diag.add(
          {"road", "road", 0, "unknown preset '" + preset_or_path + "'",
           "one of " +
               (known.empty() ? "(none found in " + (data_dir() / "roads").string() + ")" : known) +
               ", or a path to a road .yaml file"});
      return {};
    }
  } else {
    file = fs::path(preset_or_path);
    if (file.is_relative()) file = base_dir / file;
  }
  const YamlFile y = load_yaml_file(file, diag);
  if (!y.root.IsDefined() || y.root.IsNull()) {
    if (diag.empty()) diag.add({y.name, "", 0, "an empty file", "a road description mapping"});
    return {};
  }
  MapReader m(y.root, y.name, "", diag);
  if (!m.valid()) return {};
  return read_road(m);
}

}  // namespace iwdsim::io
