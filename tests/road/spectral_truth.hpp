// Independent truths for the statistical tests: spectral-density quadrature and ensemble
// statistics with their standard errors (docs/model.md §6.1).
#pragma once

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "road/road_def.hpp"

namespace iwdsim::road::testing {

/// Ensemble correlation of a unit process, by Simpson quadrature of the one-sided spectral
/// density p(ω) on [0, ω_c], normalised: ρ(τ) = ∫ cos ωτ p dω / ∫ p dω.
inline double truth_correlation(const CorrelationDef& c, double tau) {
  constexpr double kPi = std::numbers::pi;
  const double a = 1.0 / c.correlation_length_m;
  const double b = c.model == CorrelationModel::exponential_cosine ? 2 * kPi / c.wavelength_m : 0;
  const double wc = 2 * kPi / c.cutoff_wavelength_m;
  auto p = [&](double w) {
    return a / (a * a + (w - b) * (w - b)) + a / (a * a + (w + b) * (w + b));
  };
  const int n = 400000;
  const double h = wc / n;
  double num = 0, den = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = i * h;
    const double sw = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    num += sw * p(w) * std::cos(w * tau);
    den += sw * p(w);
  }
  return num / den;
}

/// Average of independent per-realisation estimates and its standard error.
struct EnsembleMean {
  double mean, se;
};
inline EnsembleMean ensemble_mean(const std::vector<double>& e) {
  const double n = static_cast<double>(e.size());
  double mean = 0, var = 0;
  for (double x : e) mean += x;
  mean /= n;
  for (double x : e) var += (x - mean) * (x - mean);
  return {mean, std::sqrt(var / (n - 1) / n)};
}

/// Prints the residual in units of the standard error; true when within `k_se` of them.
inline bool within_se(const char* what, const EnsembleMean& m, double truth, double k_se = 5.0) {
  std::printf("%-40s ensemble %+.6g truth %+.6g residual %+.3g = %+.2f SE (SE %.3g)\n", what,
              m.mean, truth, m.mean - truth, (m.mean - truth) / m.se, m.se);
  return std::abs(m.mean - truth) <= k_se * m.se;
}

}  // namespace iwdsim::road::testing
