// Road type: the parameter table of every definition struct, and the validation a road passes
// before a route is drawn from it (docs/model.md §6.1, §6.2).
#include "road/road_def.hpp"

#include <algorithm>
#include <cmath>

namespace iwdsim::road {

using core::ParamTable;
using core::Range;

// Fields: key (unit in the name), unit, member, allowed range, doc; then whether a road file
// must give the key, and when the key exists at all. Defaults: the struct's.

const ParamTable<RoadDef>& road_params() {
  using D = RoadDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "harmonics", .unit = "-", .member = &D::harmonics, .range = Range::closed(4, 1024),
       .doc = "N, harmonics per random function (docs/model.md §6.1: 16…64)"},
      // 2 m: below the narrowest lane of road-design guides (about 2.5 m on low-volume rural
      // roads), still a one-vehicle soil or forest track; 10 m: above any marked lane (3.75 m on
      // motorways), room for an unmarked hardstand track. Beyond either it is a slip of unit or of
      // meaning (the whole road's width, not a lane's).
      {.key = "lane_width_m", .unit = "m", .member = &D::lane_width_m,
       .range = Range::closed(2.0, 10.0),
       .doc = "width of each of the two driving lanes (drive view, OpenDRIVE export); 2 m: a "
              "one-vehicle track, 10 m: an unmarked hardstand"},
      {.key = "mu_f_correlation", .unit = "-", .member = &D::mu_f_correlation,
       .range = Range::open(-1.0, 1.0),
       .doc = "Pearson correlation of μ and f at the same s; 0 = independent"},
  };
  // clang-format on
  return t;
}

namespace {
bool curvature_gaussian(const CurvatureDef& k) {
  return k.marginal == LineMarginal::gaussian;
}
bool curvature_empirical(const CurvatureDef& k) {
  return k.marginal == LineMarginal::empirical;
}
bool grade_gaussian(const GradeDef& g) {
  return g.marginal == LineMarginal::gaussian;
}
bool grade_empirical(const GradeDef& g) {
  return g.marginal == LineMarginal::empirical;
}
}  // namespace

const ParamTable<CurvatureDef>& curvature_params() {
  using D = CurvatureDef;
  // clang-format off
  static const ParamTable<D> t = {
      // At most 1 1/m, the most any curvature may be (min_radius_m >= 1 m).
      {.key = "sigma_k_per_m", .unit = "1/m", .member = &D::sigma_k_per_m,
       .range = Range::closed(0.0, 1.0),
       .doc = "σ_k, standard deviation of the curvature before the radius limit (marginal: "
              "gaussian)", .required = true, .when = curvature_gaussian},
      // At least 1 m: the centre line is integrated on 1 m nodes (RouteGeometry::kStep_m),
      // which turn by at most 1 rad each then, and route files and constant roads allow
      // |curvature| <= 1 1/m.
      {.key = "min_radius_m", .unit = "m", .member = &D::min_radius_m,
       .range = Range::closed(1.0, 1e7),
       .doc = "R_min: the curvature is clipped to ±1/R_min", .required = true},
      {.key = "quantiles_per_m", .unit = "1/m", .member = &D::quantiles_per_m,
       .range = Range::closed(-1.0, 1.0),
       .doc = "quantiles of k at probabilities i/(M-1), non-decreasing, 2 to 10001 values "
              "(marginal: empirical only)", .required = true, .when = curvature_empirical},
  };
  // clang-format on
  return t;
}

const ParamTable<GradeDef>& grade_params() {
  using D = GradeDef;
  // clang-format off
  static const ParamTable<D> t = {
      // At most 1, the most |tan α| may be.
      {.key = "sigma_grade", .unit = "-", .member = &D::sigma_grade, .range = Range::closed(0.0, 1.0),
       .doc = "standard deviation of tan α before the limit; without grade: a flat road "
              "(marginal: gaussian)", .required = true, .when = grade_gaussian},
      {.key = "max_abs_grade", .unit = "-", .member = &D::max_abs_grade,
       .range = Range::closed(0.0, 1.0), .doc = "limit of |tan α| (> 0 when sigma_grade > 0)",
       .required = true, .when = grade_gaussian},
      // Below 1 in magnitude, as a route file's grade column.
      {.key = "quantiles", .unit = "-", .member = &D::quantiles, .range = Range::open(-1.0, 1.0),
       .doc = "quantiles of tan α at probabilities i/(M-1), non-decreasing, 2 to 10001 values "
              "(marginal: empirical only)", .required = true, .when = grade_empirical},
  };
  // clang-format on
  return t;
}

namespace {
bool beta(const BoundedDef& b) {
  return b.marginal == Marginal::beta;
}
}  // namespace

const ParamTable<BoundedDef>& friction_params() {
  using D = BoundedDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "mu_min", .unit = "-", .member = &D::min, .range = Range::open_closed(0.0, 2.0),
       .doc = "lowest maximum friction μ_max", .required = true},
      {.key = "mu_max", .unit = "-", .member = &D::max, .range = Range::open_closed(0.0, 2.0),
       .doc = "highest maximum friction μ_max, above mu_min", .required = true},
      {.key = "beta_a", .unit = "-", .member = &D::beta_a, .range = Range::closed(1.0, 1e3),
       .doc = "Beta shape a (marginal: beta only)", .required = true, .when = beta},
      {.key = "beta_b", .unit = "-", .member = &D::beta_b, .range = Range::closed(1.0, 1e3),
       .doc = "Beta shape b (marginal: beta only)", .required = true, .when = beta},
  };
  // clang-format on
  return t;
}

const ParamTable<BoundedDef>& resistance_params() {
  using D = BoundedDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "f_min", .unit = "-", .member = &D::min, .range = Range::closed(0.0, 1.0),
       .doc = "lowest rolling-resistance coefficient f", .required = true},
      {.key = "f_max", .unit = "-", .member = &D::max, .range = Range::closed(0.0, 1.0),
       .doc = "highest rolling-resistance coefficient f, above f_min", .required = true},
      {.key = "beta_a", .unit = "-", .member = &D::beta_a, .range = Range::closed(1.0, 1e3),
       .doc = "Beta shape a (marginal: beta only)", .required = true, .when = beta},
      {.key = "beta_b", .unit = "-", .member = &D::beta_b, .range = Range::closed(1.0, 1e3),
       .doc = "Beta shape b (marginal: beta only)", .required = true, .when = beta},
  };
  // clang-format on
  return t;
}

// Lengths of the random functions (docs/model.md §6.1), bounded by what the route can show: its
// centre line is integrated on 1 m nodes and the wheels read it every 0.5 m, so a wavelength
// shorter than two nodes (2 m) is aliased and a correlation length below one node (1 m) is
// white noise at the route's resolution; and no route is longer than 1e7 m
// (io::kMaxRouteLength_m), beyond which a length is a constant over any route. Outside, the
// numbers fail as well: a correlation length of 1e-200 m makes α² overflow in the inverse
// spectral CDF and the route NaN (`iwdsim route` wrote `-nan` rows).
const ParamTable<CorrelationDef>& correlation_params() {
  using D = CorrelationDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "correlation_length_m", .unit = "m", .member = &D::correlation_length_m,
       .range = Range::closed(1.0, 1e7), .doc = "1/α: the envelope e^(−α|τ|) falls to 1/e",
       .required = true},
      {.key = "wavelength_m", .unit = "m", .member = &D::wavelength_m,
       .range = Range::closed(2.0, 1e7),
       .doc = "2π/β, wavelength of the cosine factor (model: exponential_cosine only)",
       .required = true,
       .when = [](const D& c) { return c.model == CorrelationModel::exponential_cosine; }},
      {.key = "cutoff_wavelength_m", .unit = "m", .member = &D::cutoff_wavelength_m,
       .range = Range::closed(2.0, 1e7), .doc = "2π/ω_c, shortest wavelength drawn",
       .required = true},
  };
  // clang-format on
  return t;
}

namespace {

// Calls f(prefix, table, part) for every part of `r`, in the order a road file is read.
template <class F>
void for_each_part(const RoadDef& r, F&& f) {
  f("", road_params(), r);
  f("curvature", curvature_params(), r.curvature);
  f("curvature.correlation", correlation_params(), r.curvature.correlation);
  f("grade", grade_params(), r.grade);
  f("grade.correlation", correlation_params(), r.grade.correlation);
  f("friction", friction_params(), r.mu);
  f("friction.correlation", correlation_params(), r.mu.correlation);
  f("resistance", resistance_params(), r.f);
  f("resistance.correlation", correlation_params(), r.f.correlation);
}

void check_bounds(const BoundedDef& b, const char* section, const char* q,
                  std::vector<core::ParamProblem>& p) {
  if (b.min >= b.max)
    p.push_back({std::string(section) + "." + q + "_max",
                 core::format_number(b.max) + " (not above " + q +
                     "_min = " + core::format_number(b.min) + ")",
                 std::string("a number > ") + q + "_min"});
}

}  // namespace

std::vector<core::ParamProblem> check(const RoadDef& r) {
  std::vector<core::ParamProblem> p;
  for_each_part(r, [&p](const std::string& prefix, const auto& table, const auto& part) {
    for (auto& q : core::check_fields(table, part, prefix)) p.push_back(std::move(q));
  });
  for (auto& q : check_across(r)) p.push_back(std::move(q));
  return p;
}

namespace {
// A quantile table: every value read, 2 to kMaxQuantiles of them, non-decreasing, within ±limit.
std::vector<core::ParamProblem> check_quantiles(const std::vector<double>& q,
                                                const std::string& key, double limit) {
  std::vector<core::ParamProblem> p;
  for (double x : q)
    if (std::isnan(x)) return p;  // failed to read: reported by the reader
  if (q.size() < 2 || q.size() > kMaxQuantiles) {
    p.push_back({key, std::to_string(q.size()) + " values",
                 "a list of 2 to " + std::to_string(kMaxQuantiles) + " quantiles"});
    return p;
  }
  for (std::size_t i = 1; i < q.size(); ++i)
    if (q[i] < q[i - 1]) {
      p.push_back({key + "[" + std::to_string(i) + "]",
                   core::format_number(q[i]) + " (below " + key.substr(key.rfind('.') + 1) + "[" +
                       std::to_string(i - 1) + "] = " + core::format_number(q[i - 1]) + ")",
                   "a non-decreasing list (quantiles at probabilities i/(M-1))"});
      break;
    }
  // The radius limit in the same units as the table, with room for the rounding of 1/R_min.
  const double lo = q.front(), hi = q.back();
  if (std::max(-lo, hi) > limit * (1.0 + 1e-12))
    p.push_back({key, "a quantile of " + core::format_number(std::abs(lo) > hi ? lo : hi),
                 "quantiles within ±" + core::format_number(limit)});
  return p;
}
}  // namespace

std::vector<core::ParamProblem> check_across(const RoadDef& r) {
  std::vector<core::ParamProblem> p;
  if (r.curvature.marginal == LineMarginal::empirical)
    for (auto& q : check_quantiles(r.curvature.quantiles_per_m, "curvature.quantiles_per_m",
                                   1.0 / r.curvature.min_radius_m))
      p.push_back(std::move(q));
  if (r.grade.marginal == LineMarginal::empirical)
    for (auto& q : check_quantiles(r.grade.quantiles, "grade.quantiles", 1.0))
      p.push_back(std::move(q));
  if (r.grade.marginal == LineMarginal::gaussian && r.grade.sigma_grade > 0.0 &&
      !(r.grade.max_abs_grade > 0.0))
    p.push_back({"grade.max_abs_grade", core::format_number(r.grade.max_abs_grade),
                 "a number > 0 when sigma_grade > 0"});
  check_bounds(r.mu, "friction", "mu", p);
  check_bounds(r.f, "resistance", "f", p);
  return p;
}

std::vector<std::string> validate(const RoadDef& r) {
  return core::to_strings(check(r));
}

std::vector<core::ParamInfo> road_param_list() {
  std::vector<core::ParamInfo> out;
  for_each_part(RoadDef{}, [&out](const std::string& prefix, const auto& table, const auto& part) {
    core::list_fields(table, part, prefix, out);
  });
  return out;
}

}  // namespace iwdsim::road
