// Road description files (docs/model.md §6.2): reading through the parameter tables of
// road/road_def and preset lookup (error lines of docs/interface.md).
#include "io/road_file.hpp"

#include <algorithm>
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
  read_fields(m, road::correlation_params(), c);  // wavelength_m with exponential_cosine only
  if (c.model != CorrelationModel::exponential_cosine &&
      (!m.has("model") || !m.yaml()["model"].IsScalar() ||
       m.yaml()["model"].Scalar() != "exponential"))
    m.accept("wavelength_m");  // the model is already reported wrong; no second line for this
  m.accept("source");
  m.finish();
  return c;
}

// A bounded quantity (friction μ or resistance f): keys from `table`, marginal, correlation.
road::BoundedDef read_bounded(MapReader& parent, const std::string& key,
                              const core::ParamTable<road::BoundedDef>& table) {
  MapReader m = parent.map(key, true);
  road::BoundedDef b;
  if (!parent.has(key)) return b;
  const std::string marginal = m.string("marginal", "uniform", {"uniform", "beta"});
  b.marginal = marginal == "beta" ? road::Marginal::beta : road::Marginal::uniform;
  read_fields(m, table, b);  // beta_a, beta_b with the beta marginal only
  b.correlation = read_correlation(m, "correlation");
  m.accept("source");
  m.finish();
  return b;
}

// `marginal:` of curvature or grade (gaussian by default).
road::LineMarginal read_line_marginal(MapReader& m) {
  return m.string("marginal", "gaussian", {"gaussian", "empirical"}) == "empirical"
             ? road::LineMarginal::empirical
             : road::LineMarginal::gaussian;
}

// A quantile table (marginal: empirical): each value in the table's range; a table that failed
// to read is {NaN}, which the checks across fields pass (docs/routes.md §5).
std::vector<double> read_quantiles(MapReader& m, const std::string& key, Range range) {
  std::vector<double> q = m.numbers(key, range, 2, road::kMaxQuantiles);
  if (q.empty()) q.push_back(std::nan(""));
  return q;
}

}  // namespace

road::RoadDef read_road(MapReader& m) {
  road::RoadDef r;
  r.name = m.string("name");
  m.accept("description");
  m.accept("source");
  r.surface = m.string("surface", "asphalt");
  read_fields(m, road::road_params(), r);

  MapReader k = m.map("curvature", true);
  if (m.has("curvature")) {
    r.curvature.marginal = read_line_marginal(k);
    read_fields(k, road::curvature_params(), r.curvature);
    if (r.curvature.marginal == road::LineMarginal::empirical)
      r.curvature.quantiles_per_m = read_quantiles(k, "quantiles_per_m", Range::closed(-1.0, 1.0));
    r.curvature.correlation = read_correlation(k, "correlation");
    k.accept("source");
    k.finish();
  }

  r.grade = {};
  if (m.has("grade")) {
    MapReader g = m.map("grade");
    r.grade.marginal = read_line_marginal(g);
    read_fields(g, road::grade_params(), r.grade);
    if (r.grade.marginal == road::LineMarginal::empirical)
      r.grade.quantiles = read_quantiles(g, "quantiles", Range::open(-1.0, 1.0));
    if (r.grade.live() || g.has("correlation"))
      r.grade.correlation = read_correlation(g, "correlation");
    g.accept("source");
    g.finish();
  } else {
    m.accept("grade");
  }

  r.mu = read_bounded(m, "friction", road::friction_params());
  r.f = read_bounded(m, "resistance", road::resistance_params());
  m.finish();
  // The checks across fields (the fields themselves were checked as read), with the line of
  // their key.
  for (const auto& p : road::check_across(r))
    m.diagnostics().add(
        {m.file(), m.key_path(p.key_path), m.line_of_path(p.key_path), p.found, p.allowed});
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

namespace {
bool is_preset_name(const std::string& s) {
  return s.find('/') == std::string::npos && !s.ends_with(".yaml") && !s.empty();
}
}  // namespace

std::string unknown_road_preset(const std::string& preset_or_path) {
  if (!is_preset_name(preset_or_path)) return {};
  std::error_code ec;
  if (std::filesystem::is_regular_file(data_dir() / "roads" / (preset_or_path + ".yaml"), ec))
    return {};
  std::string known;
  for (const auto& n : road_presets()) known += (known.empty() ? "" : ", ") + n;
  return "one of " +
         (known.empty() ? "(none found in " + (data_dir() / "roads").string() + ")" : known) +
         ", or a path to a road .yaml file";
}

road::RoadDef load_road(const std::string& preset_or_path, const std::filesystem::path& base_dir,
                        Diagnostics& diag) {
  namespace fs = std::filesystem;
  fs::path file;
  if (is_preset_name(preset_or_path)) {
    file = data_dir() / "roads" / (preset_or_path + ".yaml");
    if (const std::string allowed = unknown_road_preset(preset_or_path); !allowed.empty()) {
      diag.add({"road", "road", 0, "unknown preset '" + preset_or_path + "'", allowed});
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
