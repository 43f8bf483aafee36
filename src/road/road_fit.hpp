// Road statistics estimated from measured roads (`iwdsim road fit`, docs/routes.md "Fitting road
// statistics"): the empirical marginals of curvature and grade as quantile tables, their
// correlation functions fitted by least squares to the empirical autocorrelation, and the check
// of a fitted road against the measured one by routes generated from it.
#pragma once

#include <string>
#include <vector>

#include "core/route.hpp"
#include "road/correlation_fit.hpp"
#include "road/road_def.hpp"

namespace iwdsim::road {

/// Spacing at which a measured road is sampled [m]: the 1 m nodes of the generated routes'
/// geometry (docs/routes.md §3).
inline constexpr double kFitStep_m = 1.0;

struct FitOptions {
  double max_lag_m = 500.0;  ///< largest lag of the autocorrelation fitted [m]
  int fit_lags = 100;        ///< lags of the least squares, evenly spaced on (0, max_lag_m]
  int quantiles = 101;       ///< values of each quantile table (probabilities i/(M−1))
  /// Cut-offs written into the fitted road [m]: not estimated (the harmonics above them are
  /// the vehicle model's business, docs/model.md §6.1), but fitted with.
  double curvature_cutoff_wavelength_m = 25.0;
  double grade_cutoff_wavelength_m = 30.0;
};

/// Shortest total measured length a fit accepts [m]: 4 × max_lag_m, so that the autocorrelation
/// at the largest lag is still averaged over 3/4 of the road.
double min_fit_length_m(const FitOptions& o);

/// A function of s sampled every kFitStep_m on each measured road (one vector per road).
using Samples = std::vector<std::vector<double>>;
Samples sample_curvature(const std::vector<const core::Route*>& routes);
Samples sample_grade(const std::vector<const core::Route*>& routes);

/// Pooled mean and (population) standard deviation.
struct Moments {
  double mean = 0.0, sd = 0.0;
};
Moments moments(const Samples& x);
/// Empirical autocorrelation at integer lags [m] (multiples of kFitStep_m), pooled over the
/// roads: Σ (x_i − m)(x_{i+τ} − m) / (pairs · sd²), no pair across two roads. 0 when sd = 0.
std::vector<double> autocorrelation(const Samples& x, const std::vector<double>& lags_m);
/// `m` quantiles of the pooled values at probabilities i/(m−1) (linear between order statistics).
std::vector<double> quantile_table(const Samples& x, int m);

/// The fit of one function (curvature or grade).
struct LineFit {
  bool constant = false;  ///< every value equal (a straight or level road): no correlation fit
  Moments moments;
  std::vector<double> quantiles;
  std::vector<double> lags_m, autocorrelation;  ///< the empirical values fitted
  CorrelationFit exponential, exponential_cosine;
  CorrelationDef correlation;  ///< the chosen one
};
/// Fits the marginal and the correlation. The model: exponential_cosine when its mean squared
/// residual is below 0.8 of the exponential's (it has one parameter more), else exponential.
LineFit fit_line(const Samples& x, double cutoff_wavelength_m, const FitOptions& o);

/// What the generator needs from measured roads; μ and f are not seen in geometry and come from
/// `surface` (its friction, resistance, μ–f correlation, surface label, lane width, harmonics).
struct RoadFit {
  LineFit curvature, grade;
  bool flat = false;      ///< every grade 0: the fitted road has no grade
  double length_m = 0.0;  ///< total measured length
  RoadDef road;           ///< the fitted road
};
RoadFit fit_road(const std::vector<const core::Route*>& routes, const RoadDef& surface,
                 const FitOptions& o);

/// One statistic of the check: the measured value and the 2.5–97.5 % band of generated routes.
struct CheckRow {
  std::string function;   ///< "curvature" or "grade"
  std::string statistic;  ///< e.g. "sd", "|k| q90", "autocorrelation 50 m"
  std::string unit;
  double measured = 0.0, lo = 0.0, median = 0.0, hi = 0.0;
  bool inside() const { return measured >= lo && measured <= hi; }
};
/// A curve of the check: the measured values and the band of the generated routes at each x.
struct CheckCurve {
  std::string function, what, x_unit;
  std::vector<double> x, measured, lo, hi, target;  ///< target: the fitted ρ (autocorrelation)
};
struct FitCheck {
  int routes = 0;
  double length_m = 0.0;
  std::vector<CheckRow> rows;
  std::vector<CheckCurve> curves;
  int inside() const;
};
/// Statistics of the check (per function): mean, sd, |x| quantiles 50/90/99 %, autocorrelation
/// at 10, 50 and 200 m; curves: autocorrelation on (0, max_lag_m] and the |x| quantile function.
/// `routes` routes of the measured total length, seeds 1…routes, drawn from `fitted`.
FitCheck check_fit(const RoadDef& fitted, const std::vector<const core::Route*>& measured,
                   int routes, double max_lag_m);

}  // namespace iwdsim::road
