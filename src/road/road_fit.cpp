// Road statistics from measured roads and the check of a fitted road by generated routes
// (docs/routes.md "Fitting road statistics").
#include "road/road_fit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "road/statistical_route.hpp"

namespace iwdsim::road {

namespace {

Samples sample(const std::vector<const core::Route*>& routes,
               const std::function<double(const core::RoadPoint&)>& f) {
  Samples out;
  for (const core::Route* r : routes) {
    const double length = r->length_m();
    if (!std::isfinite(length)) throw std::invalid_argument("road fit: an endless route");
    const auto n = static_cast<std::size_t>(std::floor(length / kFitStep_m)) + 1;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = f(r->at(static_cast<double>(i) * kFitStep_m));
    out.push_back(std::move(x));
  }
  return out;
}

// The p-quantile (p in [0, 1]) of sorted values, linear between order statistics.
double quantile_sorted(const std::vector<double>& v, double p) {
  const double x = p * static_cast<double>(v.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), v.size() - 1);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

std::vector<double> pooled_sorted(const Samples& x, bool absolute) {
  std::vector<double> all;
  for (const auto& part : x)
    for (double v : part) all.push_back(absolute ? std::abs(v) : v);
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

double min_fit_length_m(const FitOptions& o) {
  return 4.0 * o.max_lag_m;
}

Samples sample_curvature(const std::vector<const core::Route*>& routes) {
  return sample(routes, [](const core::RoadPoint& p) { return p.curvature_per_m; });
}
Samples sample_grade(const std::vector<const core::Route*>& routes) {
  return sample(routes, [](const core::RoadPoint& p) { return p.grade; });
}

Moments moments(const Samples& x) {
  double n = 0.0, sum = 0.0;
  for (const auto& part : x)
    for (double v : part) sum += v, n += 1.0;
  const double mean = sum / n;
  double ss = 0.0;
  for (const auto& part : x)
    for (double v : part) ss += (v - mean) * (v - mean);
  return {mean, std::sqrt(ss / n)};
}

std::vector<double> autocorrelation(const Samples& x, const std::vector<double>& lags_m) {
  const Moments m = moments(x);
  std::vector<double> r(lags_m.size(), 0.0);
  if (!(m.sd > 0.0)) return r;
  for (std::size_t l = 0; l < lags_m.size(); ++l) {
    const auto lag = static_cast<std::size_t>(std::lround(lags_m[l] / kFitStep_m));
    double sum = 0.0, pairs = 0.0;
    for (const auto& part : x) {
      for (std::size_t i = 0; i + lag < part.size(); ++i)
        sum += (part[i] - m.mean) * (part[i + lag] - m.mean);
      if (part.size() > lag) pairs += static_cast<double>(part.size() - lag);
    }
    r[l] = pairs > 0.0 ? sum / pairs / (m.sd * m.sd) : 0.0;
  }
  return r;
}

std::vector<double> quantile_table(const Samples& x, int m) {
  const std::vector<double> all = pooled_sorted(x, false);
  std::vector<double> q(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) q[i] = quantile_sorted(all, static_cast<double>(i) / (m - 1));
  return q;
}

LineFit fit_line(const Samples& x, double cutoff_wavelength_m, const FitOptions& o) {
  LineFit f;
  f.moments = moments(x);
  f.quantiles = quantile_table(x, o.quantiles);
  f.constant = f.quantiles.front() == f.quantiles.back();
  for (int l = 1; l <= o.fit_lags; ++l) {
    const double lag = std::round(o.max_lag_m * l / o.fit_lags / kFitStep_m) * kFitStep_m;
    if (lag > 0.0 && (f.lags_m.empty() || lag > f.lags_m.back())) f.lags_m.push_back(lag);
  }
  f.autocorrelation = autocorrelation(x, f.lags_m);
  f.correlation = {CorrelationModel::exponential, o.max_lag_m,
                   std::numeric_limits<double>::infinity(), cutoff_wavelength_m};
  if (f.constant) return f;
  f.exponential = fit_correlation(f.lags_m, f.autocorrelation, CorrelationModel::exponential,
                                  cutoff_wavelength_m);
  f.exponential_cosine = fit_correlation(f.lags_m, f.autocorrelation,
                                         CorrelationModel::exponential_cosine, cutoff_wavelength_m);
  const double e = f.exponential.rms_residual, c = f.exponential_cosine.rms_residual;
  f.correlation =
      c * c < 0.8 * e * e ? f.exponential_cosine.correlation : f.exponential.correlation;
  return f;
}

RoadFit fit_road(const std::vector<const core::Route*>& routes, const RoadDef& surface,
                 const FitOptions& o) {
  RoadFit r;
  for (const core::Route* route : routes) r.length_m += route->length_m();
  if (!(r.length_m >= min_fit_length_m(o)))
    throw std::invalid_argument("road fit: the measured roads are shorter than 4 × max_lag_m");
  const Samples k = sample_curvature(routes), g = sample_grade(routes);
  r.curvature = fit_line(k, o.curvature_cutoff_wavelength_m, o);
  r.grade = fit_line(g, o.grade_cutoff_wavelength_m, o);
  r.flat = r.grade.constant && r.grade.quantiles.front() == 0.0;

  RoadDef& d = r.road;
  d = surface;
  d.curvature = {};
  d.curvature.marginal = LineMarginal::empirical;
  d.curvature.quantiles_per_m = r.curvature.quantiles;
  const double k_max = std::max(-r.curvature.quantiles.front(), r.curvature.quantiles.back());
  // The radius limit is the table's own (1…1e7 m, the file's range).
  d.curvature.min_radius_m = std::clamp(1.0 / k_max, 1.0, 1e7);
  d.curvature.correlation = r.curvature.correlation;
  d.grade = {};
  if (!r.flat) {
    d.grade.marginal = LineMarginal::empirical;
    d.grade.quantiles = r.grade.quantiles;
    d.grade.correlation = r.grade.correlation;
  }
  return r;
}

int FitCheck::inside() const {
  int n = 0;
  for (const auto& row : rows) n += row.inside() ? 1 : 0;
  return n;
}

namespace {

constexpr double kCheckLags_m[] = {10.0, 50.0, 200.0};
constexpr double kAbsQuantiles[] = {0.5, 0.9, 0.99};

// The statistics of one function, in the order of the check's rows; then the curves' values.
std::vector<double> statistics(const Samples& x) {
  const Moments m = moments(x);
  std::vector<double> s = {m.mean, m.sd};
  const std::vector<double> a = pooled_sorted(x, true);
  for (double p : kAbsQuantiles) s.push_back(quantile_sorted(a, p));
  for (double v : autocorrelation(x, {std::begin(kCheckLags_m), std::end(kCheckLags_m)}))
    s.push_back(v);
  return s;
}

std::vector<double> curve_lags(double max_lag_m) {
  std::vector<double> lags;
  for (int l = 1; l <= 50; ++l) {
    const double lag = std::round(max_lag_m * l / 50.0);
    if (lag > 0.0 && (lags.empty() || lag > lags.back())) lags.push_back(lag);
  }
  return lags;
}

std::vector<double> curve_probabilities() {
  std::vector<double> p;
  for (int i = 0; i <= 40; ++i) p.push_back(0.5 + 0.0125 * i);  // 0.5 … 1
  return p;
}

// Values of one function: statistics, autocorrelation curve, |x| quantile curve.
std::vector<double> profile(const Samples& x, const std::vector<double>& lags) {
  std::vector<double> v = statistics(x);
  for (double r : autocorrelation(x, lags)) v.push_back(r);
  const std::vector<double> a = pooled_sorted(x, true);
  for (double p : curve_probabilities()) v.push_back(quantile_sorted(a, p));
  return v;
}

}  // namespace

FitCheck check_fit(const RoadDef& fitted, const std::vector<const core::Route*>& measured,
                   int routes, double max_lag_m) {
  FitCheck c;
  c.routes = routes;
  for (const core::Route* r : measured) c.length_m += r->length_m();
  const std::vector<double> lags = curve_lags(max_lag_m), probs = curve_probabilities();
  const bool graded = fitted.grade.live();
  std::vector<std::vector<double>> measured_profile;
  measured_profile.push_back(profile(sample_curvature(measured), lags));
  if (graded) measured_profile.push_back(profile(sample_grade(measured), lags));
  // generated[f][v]: the values of every route, for function f and value v.
  std::vector<std::vector<std::vector<double>>> generated(measured_profile.size());
  for (std::size_t f = 0; f < generated.size(); ++f)
    generated[f].resize(measured_profile[f].size());
  const RoadPlan plan = plan_road(fitted);
  for (int seed = 1; seed <= routes; ++seed) {
    const StatisticalRoute route(plan, static_cast<std::uint64_t>(seed), c.length_m);
    const std::vector<const core::Route*> one = {&route};
    for (std::size_t f = 0; f < generated.size(); ++f) {
      const std::vector<double> v =
          profile(f == 0 ? sample_curvature(one) : sample_grade(one), lags);
      for (std::size_t i = 0; i < v.size(); ++i) generated[f][i].push_back(v[i]);
    }
  }
  const char* names[] = {"mean", "sd", "q50", "q90", "q99", "ac10", "ac50", "ac200"};
  for (std::size_t f = 0; f < generated.size(); ++f) {
    const std::string fn = f == 0 ? "curvature" : "grade";
    const std::string unit = f == 0 ? "1/m" : "-";
    const std::string abs = f == 0 ? "|k|" : "|grade|";
    auto band = [&](std::size_t i, double& lo, double& mid, double& hi) {
      std::vector<double> v = generated[f][i];
      std::sort(v.begin(), v.end());
      lo = quantile_sorted(v, 0.025), mid = quantile_sorted(v, 0.5), hi = quantile_sorted(v, 0.975);
    };
    for (std::size_t i = 0; i < 8; ++i) {
      CheckRow row{fn, names[i], i < 5 ? unit : "-", measured_profile[f][i], 0, 0, 0};
      if (i >= 2 && i < 5) row.statistic = abs + " " + names[i];
      if (i >= 5)
        row.statistic = "autocorrelation " + std::to_string(int(kCheckLags_m[i - 5])) + " m";
      band(i, row.lo, row.median, row.hi);
      c.rows.push_back(row);
    }
    CheckCurve ac{fn, "autocorrelation", "m", lags, {}, {}, {}, {}};
    CheckCurve qf{fn, abs + " quantile [" + unit + "]", "probability", probs, {}, {}, {}, {}};
    const CorrelationDef& target = f == 0 ? fitted.curvature.correlation : fitted.grade.correlation;
    ac.target = CutoffCorrelation(target.cutoff_wavelength_m, lags)(target);
    for (std::size_t j = 0; j < lags.size() + probs.size(); ++j) {
      double lo = 0, mid = 0, hi = 0;
      band(8 + j, lo, mid, hi);
      CheckCurve& cv = j < lags.size() ? ac : qf;
      cv.measured.push_back(measured_profile[f][8 + j]);
      cv.lo.push_back(lo);
      cv.hi.push_back(hi);
    }
    c.curves.push_back(std::move(ac));
    c.curves.push_back(std::move(qf));
  }
  return c;
}

}  // namespace iwdsim::road
