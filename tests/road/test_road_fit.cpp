// Road fit and empirical marginals (docs/routes.md §2 and "Fitting road statistics") against
// independent truths: the closed-form correlation of a uniform transform, the spectral
// quadrature of tests/road/spectral_truth.hpp, a preset's own parameters, and a measured road
// of straights and arcs drawn by a different generator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "io/road_file.hpp"
#include "road/correlation_fit.hpp"
#include "road/road_fit.hpp"
#include "road/statistical_route.hpp"
#include "spectral_truth.hpp"

namespace iwdsim::road {
namespace {

using testing::ensemble_mean;
using testing::truth_correlation;
using testing::within_se;

TEST(MehlerLink, UniformTransformHasTheClosedFormCorrelation) {
  // Y = Φ(G) (the table [0, 1]: uniform on [0, 1]) has ρ_Y = (6/π) asin(ρ_X / 2) in closed form
  // (docs/routes.md §2). The 60 Hermite terms of a smooth transform leave < 1e-6.
  const MehlerLink link(QuantileTransform({0.0, 1.0}));
  for (double rho : {-0.9, -0.3, 0.1, 0.5, 0.8, 0.95}) {
    const double truth = 6.0 / std::numbers::pi * std::asin(rho / 2.0);
    EXPECT_NEAR(link(rho), truth, 1e-6) << rho;
  }
  EXPECT_NEAR(link(1.0), 1.0, 1e-12);
}

TEST(QuantileTransform, MomentsAreThoseOfThePiecewiseLinearQuantileFunction) {
  // Table 0, 0, 0, 1 at p = 0, 1/3, 2/3, 1: Y = 0 on p < 2/3, then 3p − 2 up to 1. By hand:
  // E[Y] = ∫_{2/3}^1 (3p − 2) dp = 1/6; E[Y²] = ∫ (3p − 2)² dp = 1/9; Var = 1/9 − 1/36 = 1/12.
  const QuantileTransform q({0.0, 0.0, 0.0, 1.0});
  EXPECT_NEAR(q.mean(), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(q.variance(), 1.0 / 12.0, 1e-15);
  EXPECT_EQ(q(-1.0), 0.0);  // Φ(−1) = 0.16 < 2/3: on the spike
  EXPECT_NEAR(q(2.0), 3.0 * normal_cdf(2.0) - 2.0, 1e-15);
}

// A road whose curvature is the spiky table below, with an exponential correlation.
RoadDef spiky_road(int harmonics) {
  RoadDef r;
  r.harmonics = harmonics;
  r.curvature.marginal = LineMarginal::empirical;
  r.curvature.min_radius_m = 40.0;
  // 41 % straights, then arcs: quantiles at p = i/10.
  r.curvature.quantiles_per_m = {-0.025, -0.012, -0.006, 0.0,   0.0,  0.0,
                                 0.0,    0.004,  0.009,  0.015, 0.025};
  r.curvature.correlation = {CorrelationModel::exponential, 50.0,
                             std::numeric_limits<double>::infinity(), 10.0};
  return r;
}

TEST(EmpiricalMarginal, TransformedProcessHasTheTargetCorrelation) {
  // 12 routes of 10 km, N = 64. Each route's autocorrelation at a lag is one estimate; their
  // mean has the standard error sd/√12 (independent seeds), which also holds the harmonic
  // process's spread between routes. The truth: ρ_c of the target by quadrature of its
  // spectral density (spectral_truth.hpp). The Mehler fit of the Gaussian's lengths leaves a
  // model residual (the transform of an exponential is not an exponential), which
  // gaussian_correlation_for_marginal keeps small; allowed: 5 SE + 0.01.
  // 2 × 12 × 10 000 evaluations of the four processes (corrected and not), about 2 s in Debug.
  const RoadDef road = spiky_road(64);
  const RoadPlan plan = plan_road(road);
  const double lags[] = {5.0, 20.0, 50.0, 100.0};
  std::vector<std::vector<double>> est(4);
  std::vector<std::vector<double>> plain(4);  // the uncorrected Gaussian's, for comparison
  RoadPlan uncorrected = plan;
  uncorrected.k_gaussian = road.curvature.correlation;
  for (int seed = 1; seed <= 12; ++seed) {
    for (int which = 0; which < 2; ++which) {
      const StatisticalRoute route(which == 0 ? plan : uncorrected, seed, 10000.0);
      const std::vector<const core::Route*> one = {&route};
      const auto r = autocorrelation(sample_curvature(one), {std::begin(lags), std::end(lags)});
      for (int l = 0; l < 4; ++l) (which == 0 ? est : plain)[l].push_back(r[l]);
    }
  }
  for (int l = 0; l < 4; ++l) {
    const double truth = truth_correlation(road.curvature.correlation, lags[l]);
    const auto m = ensemble_mean(est[l]);
    char what[64];
    std::snprintf(what, sizeof what, "corrected, lag %g m", lags[l]);
    within_se(what, m, truth, 5.0);
    EXPECT_LE(std::abs(m.mean - truth), 0.01 + 5.0 * m.se);
    const auto p = ensemble_mean(plain[l]);
    std::snprintf(what, sizeof what, "uncorrected, lag %g m", lags[l]);
    within_se(what, p, truth, 5.0);  // printed: the correction is what matters
  }
  // The correction is needed: without it the spiky transform shortens the correlation.
  const double truth50 = truth_correlation(road.curvature.correlation, 50.0);
  EXPECT_LT(ensemble_mean(plain[2]).mean, truth50 - 0.03);
}

TEST(RoadFit, PresetRoutesGiveBackThePresetsParameters) {
  // Routes of soil-compacted (exponential-cosine, 80 m, 300 m, cut-off 25 m) with the radius
  // limit moved beyond 6 σ_k, so that k is the Gaussian itself and its correlation is the
  // preset's. 8 routes × 15 km = 120 km, fitted together with the preset's cut-off.
  // Tolerances from the sample size L = 1.2e5 m (Bartlett): the sample sd has relative standard
  // error sqrt(∫ρ² dτ / (2L)) with ∫_{-∞}^{∞} ρ² dτ = 1/(2α) + α/(2(α² + β²)) ≈ 50 m:
  // 1.45 %; allowed 4 SE = 6 %. The sample autocorrelation at lags ~ L_c has standard error
  // ≈ sqrt(∫ρ² / L) = sqrt(50 / 1.2e5) ≈ 0.020, and ∂ρ/∂ln L_c = ατ e^{-ατ} ≈ 0.37 at τ = L_c,
  // so ln L_c has a standard error ≈ 0.055; the wavelength sets the zero crossings, where
  // |∂ρ/∂ln λ| = βτ e^{-ατ} ≈ 0.6, so ln λ ≈ 0.03: allowed 3 SE = 17 % on L_c, 10 % on λ.
  // 120 000 evaluations, about 1.5 s in Debug.
  io::Diagnostics diag;
  RoadDef road = io::load_road("soil-compacted", ".", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  road.curvature.min_radius_m = 1.0 / (6.0 * road.curvature.sigma_k_per_m);
  std::vector<std::unique_ptr<StatisticalRoute>> routes;
  std::vector<const core::Route*> measured;
  for (int seed = 1; seed <= 8; ++seed) {
    routes.push_back(std::make_unique<StatisticalRoute>(road, seed, 15000.0));
    measured.push_back(routes.back().get());
  }
  FitOptions o;
  o.max_lag_m = 600.0;
  o.fit_lags = 60;
  o.curvature_cutoff_wavelength_m = road.curvature.correlation.cutoff_wavelength_m;
  const RoadFit fit = fit_road(measured, road, o);
  const CorrelationDef& c = fit.road.curvature.correlation;
  std::printf(
      "sd %.6g (truth %.6g); model %d, L_c %.4g m (80), wavelength %.4g m (300); rms "
      "residual exp %.4f, exp-cos %.4f\n",
      fit.curvature.moments.sd, road.curvature.sigma_k_per_m, static_cast<int>(c.model),
      c.correlation_length_m, c.wavelength_m, fit.curvature.exponential.rms_residual,
      fit.curvature.exponential_cosine.rms_residual);
  EXPECT_NEAR(fit.curvature.moments.sd / road.curvature.sigma_k_per_m, 1.0, 0.06);
  // The mean's SE: σ sqrt(∫ρ dτ / L), ∫_{-∞}^{∞} ρ = 2α/(α² + β²) ≈ 42 m: 1.9 % of σ;
  // 4 SE = 7.5 %.
  EXPECT_NEAR(fit.curvature.moments.mean / road.curvature.sigma_k_per_m, 0.0, 0.075);
  ASSERT_EQ(c.model, CorrelationModel::exponential_cosine);
  EXPECT_NEAR(std::log(c.correlation_length_m / 80.0), 0.0, 0.17);
  EXPECT_NEAR(std::log(c.wavelength_m / 300.0), 0.0, 0.10);
  // The 84 % quantile of a zero-mean Gaussian is 0.9945 σ_k: the table's p = 0.84 value (index
  // 84 of 101), within 4 SE of the sd's, the quantile's SE being about 1.3 times the sd's: 7.5 %.
  EXPECT_NEAR(fit.curvature.quantiles[84] / (0.9945 * road.curvature.sigma_k_per_m), 1.0, 0.075);
  EXPECT_TRUE(fit.flat);  // the soil preset has no grade
}

// A measured road from another generator: straights and circular arcs of exponential lengths
// (mean 60 m; half of them straight, arcs of radius 40…500 m either way), and a grade of
// level stretches and constant slopes (mean 150 m; half level, 1…6 % up or down), sampled
// every metre. Its curvature has a spike at 0 and an exponential autocorrelation e^{−τ/60}.
core::TableRoute straights_and_arcs(double length_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto segments = [&](double mean_m, auto value) {
    std::vector<double> v;
    while (static_cast<double>(v.size()) <= length_m) {
      const double len = -mean_m * std::log(1.0 - u());
      const double x = value();
      for (double s = 0; s < len && static_cast<double>(v.size()) <= length_m; s += 1.0)
        v.push_back(x);
    }
    return v;
  };
  const auto k = segments(60.0, [&] {
    if (u() < 0.5) return 0.0;
    const double r = 40.0 + 460.0 * u();
    return (u() < 0.5 ? -1.0 : 1.0) / r;
  });
  const auto g = segments(150.0, [&] {
    if (u() < 0.5) return 0.0;
    return (u() < 0.5 ? -1.0 : 1.0) * (0.01 + 0.05 * u());
  });
  std::vector<double> s;
  std::vector<core::RoadPoint> p;
  for (std::size_t i = 0; i < k.size() && i < g.size(); ++i) {
    s.push_back(static_cast<double>(i));
    p.push_back({k[i], g[i], 0.6, 0.02});
  }
  return core::TableRoute(std::move(s), std::move(p));
}

TEST(RoadFit, RoutesFromAFittedFileMatchTheMeasuredRoadWithinTheirBand) {
  // 4 km of straights and arcs, fitted; 100 routes of 4 km from the fitted file; the measured
  // statistics (mean, sd, |x| quantiles 50/90/99 %, autocorrelation at 10, 50, 200 m, for
  // curvature and grade: 16) must lie in the 2.5–97.5 % band of the generated ones for at
  // least 90 % of them. If the measured road were a draw of the fitted process, each would be
  // inside with probability 0.95. 100 × 4000 evaluations, about 3 s in Debug (4 km rather than
  // more: the band widens as the road shortens, and the test stays short under ASan).
  const core::TableRoute measured = straights_and_arcs(4000.0, 42);
  io::Diagnostics diag;
  const RoadDef surface = io::load_road("gravel", ".", diag);
  ASSERT_TRUE(diag.empty());
  FitOptions o;
  o.max_lag_m = 400.0;
  o.fit_lags = 40;
  const std::vector<const core::Route*> m = {&measured};
  const RoadFit fit = fit_road(m, surface, o);
  EXPECT_FALSE(fit.flat);
  EXPECT_EQ(fit.road.curvature.marginal, LineMarginal::empirical);
  // The spike: about half the table is exactly 0.
  int zeros = 0;
  for (double q : fit.road.curvature.quantiles_per_m) zeros += q == 0.0 ? 1 : 0;
  EXPECT_GT(zeros, 35);
  const FitCheck check = check_fit(fit.road, m, 100, o.max_lag_m);
  for (const auto& r : check.rows)
    std::printf("%-9s %-26s measured %+.4g band [%+.4g, %+.4g] %s\n", r.function.c_str(),
                r.statistic.c_str(), r.measured, r.lo, r.hi, r.inside() ? "" : "OUTSIDE");
  ASSERT_EQ(check.rows.size(), 16u);
  EXPECT_GE(check.inside(), 15);  // >= 90 % of 16
  // Against a Gaussian with the same sd the spike is missed: its |k| median is far above 0.
  const auto& q50 = check.rows[2];
  EXPECT_LT(q50.lo, 0.2 * fit.curvature.moments.sd);
}

}  // namespace
}  // namespace iwdsim::road
