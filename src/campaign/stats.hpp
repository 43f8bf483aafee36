// Statistics of a figure over the routes of a design point (docs/campaigns.md "Statistics"):
// mean, standard deviation, percentiles (Hyndman–Fan type 7) and the Student-t confidence
// interval of the mean.
#pragma once

#include <cstddef>
#include <vector>

namespace iwdsim::campaign {

struct Summary {
  std::size_t n = 0;  ///< finite values summarised
  double mean = 0.0;  ///< arithmetic mean
  double sd = 0.0;    ///< sample standard deviation (n − 1 in the denominator); 0 for n < 2
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;  ///< percentiles, Hyndman–Fan type 7
  double min = 0.0, max = 0.0;
  /// Student-t 95 % confidence interval of the mean: mean ± t(0.975, n − 1) · sd / √n. For n < 2
  /// both bounds are the mean (no interval can be told from one value).
  double ci95_low = 0.0, ci95_high = 0.0;
};

/// Percentile q ∈ [0, 1] of `sorted` (ascending, non-empty), Hyndman and Fan (1996) type 7 —
/// the default of R's quantile() and NumPy's percentile(): h = (n − 1) q, linear between the
/// order statistics ⌊h⌋ and ⌊h⌋ + 1.
double percentile_type7(const std::vector<double>& sorted, double q);

/// Quantile p of Student's t distribution with `dof` degrees of freedom (Boost.Math).
double student_t_quantile(double p, double dof);

/// Half width of the 95 % confidence interval of the mean of n values with standard deviation
/// sd: t(0.975, n − 1) · sd / √n (0 for n < 2).
double ci95_half_width(std::size_t n, double sd);

/// Summary of the finite values of `values` (in the given order: the sums are taken in it, so
/// that the result depends on the values' order only, never on how they were computed). NaN
/// values (failed jobs) are left out; with none left every figure is NaN and n is 0.
Summary summarise(const std::vector<double>& values);

}  // namespace iwdsim::campaign
