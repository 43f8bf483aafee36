// Correlation fits (docs/routes.md §2, "Fitting road statistics"): tabulated cut-off
// correlation, Nelder–Mead least squares, Mehler's link for empirical marginals.
#include "road/correlation_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace iwdsim::road {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kCells = 1000;
constexpr int kMehlerTerms = 60;
constexpr double kMinLength_m = 1.0, kMaxLength_m = 1e7, kMinWavelength_m = 2.0;

// Nelder–Mead on up to two parameters, deterministic: standard coefficients (reflection 1,
// expansion 2, contraction 1/2, shrink 1/2), a fixed number of iterations.
template <class F>
std::pair<std::array<double, 2>, double> nelder_mead(const F& f, std::array<double, 2> x0, int dim,
                                                     double step, int iterations) {
  std::array<std::array<double, 2>, 3> p{};
  std::array<double, 3> v{};
  for (int i = 0; i <= dim; ++i) {
    p[i] = x0;
    if (i > 0) p[i][i - 1] += step;
    v[i] = f(p[i]);
  }
  const int n = dim + 1;
  for (int it = 0; it < iterations; ++it) {
    // Order: best first.
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (v[b] < v[a]) std::swap(v[a], v[b]), std::swap(p[a], p[b]);
    std::array<double, 2> c{0.0, 0.0};
    for (int i = 0; i < dim; ++i)
      for (int k = 0; k < dim; ++k) c[k] += p[i][k] / dim;
    auto along = [&](double t) {
      std::array<double, 2> x{};
      for (int k = 0; k < dim; ++k) x[k] = c[k] + t * (p[dim][k] - c[k]);
      return x;
    };
    const auto r = along(-1.0);
    const double vr = f(r);
    if (vr < v[0]) {
      const auto e = along(-2.0);
      const double ve = f(e);
      if (ve < vr)
        p[dim] = e, v[dim] = ve;
      else
        p[dim] = r, v[dim] = vr;
    } else if (vr < v[dim - 1]) {
      p[dim] = r, v[dim] = vr;
    } else {
      const auto k = along(vr < v[dim] ? -0.5 : 0.5);
      const double vk = f(k);
      if (vk < std::min(vr, v[dim])) {
        p[dim] = k, v[dim] = vk;
      } else {
        for (int i = 1; i < n; ++i) {
          for (int q = 0; q < dim; ++q) p[i][q] = p[0][q] + 0.5 * (p[i][q] - p[0][q]);
          v[i] = f(p[i]);
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (v[i] < v[best]) best = i;
  return {p[best], v[best]};
}

CorrelationDef def_of(CorrelationModel model, const std::array<double, 2>& x, double cutoff_m) {
  CorrelationDef c;
  c.model = model;
  c.correlation_length_m = std::clamp(std::exp(x[0]), kMinLength_m, kMaxLength_m);
  if (model == CorrelationModel::exponential_cosine)
    c.wavelength_m = std::clamp(std::exp(x[1]), kMinWavelength_m, kMaxLength_m);
  c.cutoff_wavelength_m = cutoff_m;
  return c;
}

}  // namespace

CutoffCorrelation::CutoffCorrelation(double cutoff_wavelength_m, std::vector<double> lags_m)
    : lags_(std::move(lags_m)) {
  const double wc = 2.0 * kPi / cutoff_wavelength_m;
  edges_.resize(kCells + 1);
  for (int i = 0; i <= kCells; ++i) edges_[i] = wc * i / kCells;
  cos_.resize(lags_.size() * kCells);
  for (std::size_t l = 0; l < lags_.size(); ++l)
    for (int i = 0; i < kCells; ++i)
      cos_[l * kCells + static_cast<std::size_t>(i)] =
          std::cos(0.5 * (edges_[i] + edges_[i + 1]) * lags_[l]);
}

std::vector<double> CutoffCorrelation::operator()(const CorrelationDef& c) const {
  std::vector<double> w(kCells);
  double prev = 0.0;
  for (int i = 0; i < kCells; ++i) {
    const double next = spectral_cdf(c, edges_[i + 1]);
    w[i] = next - prev;
    prev = next;
  }
  std::vector<double> rho(lags_.size(), 0.0);
  for (std::size_t l = 0; l < lags_.size(); ++l) {
    const double* row = &cos_[l * kCells];
    double sum = 0.0;
    for (int i = 0; i < kCells; ++i) sum += row[i] * w[i];
    rho[l] = sum / prev;
  }
  return rho;
}

MehlerLink::MehlerLink(const QuantileTransform& t) {
  const std::vector<double> d = hermite_coefficients(t, kMehlerTerms);
  double total = 0.0;
  for (int n = 1; n <= kMehlerTerms; ++n) total += d[n] * d[n];
  if (!(total > 0.0)) return;  // a constant: nothing to correct
  w_.resize(kMehlerTerms);
  for (int n = 1; n <= kMehlerTerms; ++n) w_[n - 1] = d[n] * d[n] / total;
}

double MehlerLink::operator()(double rho) const {
  if (w_.empty()) return rho;
  double sum = 0.0, p = 1.0;
  for (double w : w_) {
    p *= rho;
    sum += w * p;
  }
  return sum;
}

CorrelationFit fit_correlation(const std::vector<double>& lags_m, const std::vector<double>& target,
                               CorrelationModel model, double cutoff_wavelength_m,
                               const MehlerLink& link, const CorrelationDef* start) {
  const CutoffCorrelation table(cutoff_wavelength_m, lags_m);
  auto sse = [&](const std::array<double, 2>& x) {
    const std::vector<double> rho = table(def_of(model, x, cutoff_wavelength_m));
    double s = 0.0;
    for (std::size_t l = 0; l < rho.size(); ++l) {
      const double r = link(rho[l]) - target[l];
      s += r * r;
    }
    return s;
  };
  // Starts: where the target first falls below 1/e (the envelope's length) and, for the cosine,
  // four times its first zero (a quarter wave) and neighbours of it.
  double e_fold = lags_m.back(), zero = lags_m.back();
  for (std::size_t l = 0; l < lags_m.size(); ++l)
    if (target[l] < std::exp(-1.0)) {
      e_fold = std::max(lags_m[l], kMinLength_m);
      break;
    }
  for (std::size_t l = 0; l < lags_m.size(); ++l)
    if (target[l] <= 0.0) {
      zero = std::max(lags_m[l], kMinWavelength_m);
      break;
    }
  std::vector<std::array<double, 2>> starts;
  if (start) {
    starts.push_back({std::log(start->correlation_length_m),
                      std::log(std::min(start->wavelength_m, kMaxLength_m))});
  } else {
    for (double f : {1.0, 2.0})
      starts.push_back({std::log(e_fold * f), std::log(std::max(4.0 * zero, kMinWavelength_m))});
    if (model == CorrelationModel::exponential_cosine)
      starts.push_back({std::log(e_fold), std::log(std::max(2.0 * zero, kMinWavelength_m))});
  }
  const int dim = model == CorrelationModel::exponential_cosine ? 2 : 1;
  std::pair<std::array<double, 2>, double> best{starts.front(), INFINITY};
  for (const auto& x0 : starts) {
    auto r = nelder_mead(sse, x0, dim, 0.3, 80);
    r = nelder_mead(sse, r.first, dim, 0.05, 40);  // a restart, against early collapse
    if (r.second < best.second) best = r;
  }
  return {def_of(model, best.first, cutoff_wavelength_m),
          std::sqrt(best.second / static_cast<double>(std::max<std::size_t>(1, lags_m.size())))};
}

CorrelationDef gaussian_correlation_for_marginal(const QuantileTransform& t,
                                                 const CorrelationDef& target) {
  const MehlerLink link(t);
  if (link.identity()) return target;
  const bool cosine = target.model == CorrelationModel::exponential_cosine;
  double range_m = 4.0 * target.correlation_length_m;
  if (cosine) range_m = std::min(range_m, 8.0 * target.wavelength_m);
  constexpr int kLags = 64;
  std::vector<double> lags(kLags);
  for (int l = 0; l < kLags; ++l) lags[l] = range_m * (l + 1) / kLags;
  const std::vector<double> wanted = CutoffCorrelation(target.cutoff_wavelength_m, lags)(target);
  return fit_correlation(lags, wanted, target.model, target.cutoff_wavelength_m, link, &target)
      .correlation;
}

}  // namespace iwdsim::road
