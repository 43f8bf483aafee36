// Ensemble tests of typical routes (docs/model.md §6.1): bounds, moments, correlations and the
// μ–f correlation of whole routes against closed forms, and reproducibility from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "road/statistical_route.hpp"
#include "spectral_truth.hpp"

namespace iwdsim::road {
namespace {

using testing::ensemble_mean;
using testing::truth_correlation;
using testing::within_se;
constexpr double kPi = std::numbers::pi;

// Std of a N(0, σ²) variable clipped to ±c, by Simpson quadrature of the Gaussian density.
double clipped_std_by_quadrature(double sigma, double c) {
  const int n = 200000;
  const double lo = -10 * sigma, h = 20 * sigma / n;
  double m2 = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = lo + i * h;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double v = std::clamp(x, -c, c);
    m2 += w * v * v * std::exp(-0.5 * x * x / (sigma * sigma));
  }
  return std::sqrt(m2 * h / 3 / (sigma * std::sqrt(2 * kPi)));
}

RoadDef soil_road() {
  RoadDef r;  // the defaults are the soil road of docs/model.md §6.2
  r.mu_f_correlation = -0.4;
  return r;
}

// 200 routes of 2 km, sampled every 2 m.
TEST(StatisticalRouteEnsemble, SoilRoadStatisticsMatchTheirTargets) {
  const RoadDef road = soil_road();
  constexpr int kRoutes = 200, kPoints = 1000;
  constexpr double kDs = 2.0;
  const double k_max = 1.0 / road.curvature.min_radius_m;
  const double mu_mean = 0.5 * (0.31 + 0.85), mu_var = std::pow(0.85 - 0.31, 2) / 12;
  const double f_mean = 0.5 * (0.015 + 0.14), f_var = std::pow(0.14 - 0.015, 2) / 12;
  const std::vector<int> lags = {5, 10, 25, 50, 100};  // samples: 10…200 m
  std::vector<double> k_var, mu_m, mu_v, f_m, f_v, muf;
  std::vector<std::vector<double>> mu_c(lags.size());
  double k_abs_max = 0, mu_lo = 1, mu_hi = 0, f_lo = 1, f_hi = 0, grade_abs_max = 0;
  std::vector<core::RoadPoint> p(kPoints + 100);
  for (int r = 0; r < kRoutes; ++r) {
    const StatisticalRoute route(road, 5000 + r, 2200.0);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = route.at(static_cast<double>(i) * kDs);
    double kv = 0, mm = 0, mv = 0, fm = 0, fv = 0, c = 0;
    for (int i = 0; i < kPoints; ++i) {
      const auto& q = p[i];
      k_abs_max = std::max(k_abs_max, std::abs(q.curvature_per_m));
      grade_abs_max = std::max(grade_abs_max, std::abs(q.grade));
      mu_lo = std::min(mu_lo, q.mu), mu_hi = std::max(mu_hi, q.mu);
      f_lo = std::min(f_lo, q.f), f_hi = std::max(f_hi, q.f);
      kv += q.curvature_per_m * q.curvature_per_m;
      mm += q.mu, mv += (q.mu - mu_mean) * (q.mu - mu_mean);
      fm += q.f, fv += (q.f - f_mean) * (q.f - f_mean);
      c += (q.mu - mu_mean) * (q.f - f_mean);
    }
    k_var.push_back(kv / kPoints);
    mu_m.push_back(mm / kPoints), mu_v.push_back(mv / kPoints);
    f_m.push_back(fm / kPoints), f_v.push_back(fv / kPoints);
    muf.push_back(c / kPoints / std::sqrt(mu_var * f_var));
    for (std::size_t l = 0; l < lags.size(); ++l) {
      double cl = 0;
      for (int i = 0; i < kPoints; ++i) cl += (p[i].mu - mu_mean) * (p[i + lags[l]].mu - mu_mean);
      mu_c[l].push_back(cl / kPoints / mu_var);
    }
  }
  std::printf("max |k| %.6f 1/m (limit %.6f), mu in [%.4f, %.4f], f in [%.4f, %.4f]\n", k_abs_max,
              k_max, mu_lo, mu_hi, f_lo, f_hi);
  EXPECT_LE(k_abs_max, k_max);
  EXPECT_GT(k_abs_max, 0.99 * k_max) << "sigma_k 0.02 must reach the radius limit";
  EXPECT_EQ(grade_abs_max, 0.0);
  EXPECT_GE(mu_lo, 0.31);
  EXPECT_LE(mu_hi, 0.85);
  EXPECT_GE(f_lo, 0.015);
  EXPECT_LE(f_hi, 0.14);
  const double k_std = clipped_std_by_quadrature(0.02, k_max);
  EXPECT_TRUE(within_se("curvature variance [1/m^2]", ensemble_mean(k_var), k_std * k_std));
  EXPECT_NEAR(expected_stats(road).k_std_per_m, k_std, 1e-9);
  EXPECT_TRUE(within_se("mu mean", ensemble_mean(mu_m), mu_mean));
  EXPECT_TRUE(within_se("mu variance", ensemble_mean(mu_v), mu_var));
  EXPECT_TRUE(within_se("f mean", ensemble_mean(f_m), f_mean));
  EXPECT_TRUE(within_se("f variance", ensemble_mean(f_v), f_var));
  EXPECT_TRUE(within_se("corr(mu, f) at lag 0", ensemble_mean(muf), -0.4));
  for (std::size_t l = 0; l < lags.size(); ++l) {
    // Uniform marginals: corr(Φ(G(s)), Φ(G(s+τ))) = (6/π) asin(ρ_G(τ)/2).
    const double tau = lags[l] * kDs;
    const double truth = 6 / kPi * std::asin(0.5 * truth_correlation(road.mu.correlation, tau));
    const std::string what = "mu correlation at lag " + std::to_string(static_cast<int>(tau));
    EXPECT_TRUE(within_se(what.c_str(), ensemble_mean(mu_c[l]), truth));
  }
}

TEST(StatisticalRouteEnsemble, GradeIsClippedGaussianWithItsTargetStd) {
  RoadDef road = soil_road();
  road.mu_f_correlation = 0.0;
  road.grade = {0.06, 0.12, {CorrelationModel::exponential, 150, INFINITY, 30}};
  std::vector<double> v;
  double g_max = 0;
  for (int r = 0; r < 200; ++r) {
    const StatisticalRoute route(road, 9000 + r, 2000.0);
    double acc = 0;
    for (int i = 0; i < 500; ++i) {
      const double g = route.at(i * 4.0).grade;
      g_max = std::max(g_max, std::abs(g));
      acc += g * g;
    }
    v.push_back(acc / 500);
  }
  const double sd = clipped_std_by_quadrature(0.06, 0.12);
  EXPECT_LE(g_max, 0.12);
  EXPECT_TRUE(within_se("grade variance", ensemble_mean(v), sd * sd));
}

TEST(StatisticalRoute, SameSeedIdenticalDifferentSeedsDifferent) {
  const RoadDef road = soil_road();
  const auto a = make_statistical_route(road, 7, 5000.0);
  const auto b = make_statistical_route(road, 7, 5000.0);
  const auto c = make_statistical_route(road, 8, 5000.0);
  int differ = 0;
  for (int i = 0; i <= 5000; ++i) {
    const auto pa = a->at(i * 1.0), pb = b->at(i * 1.0), pc = c->at(i * 1.0);
    ASSERT_EQ(pa.curvature_per_m, pb.curvature_per_m);
    ASSERT_EQ(pa.grade, pb.grade);
    ASSERT_EQ(pa.mu, pb.mu);
    ASSERT_EQ(pa.f, pb.f);
    differ +=
        std::abs(pa.mu - pc.mu) > 1e-3 && std::abs(pa.curvature_per_m - pc.curvature_per_m) > 1e-5;
  }
  EXPECT_GT(differ, 4000);
}

TEST(StatisticalRoute, FiniteRouteHoldsItsEndValuesEndlessRouteContinues) {
  const RoadDef road = soil_road();
  const StatisticalRoute finite(road, 3, 1000.0);
  const StatisticalRoute endless(road, 3, INFINITY);
  EXPECT_EQ(finite.length_m(), 1000.0);
  EXPECT_TRUE(std::isinf(endless.length_m()));
  EXPECT_EQ(finite.at(1500.0).mu, finite.at(1000.0).mu);
  EXPECT_EQ(finite.at(-5.0).mu, finite.at(0.0).mu);
  EXPECT_EQ(endless.at(700.0).mu, finite.at(700.0).mu);  // same seed, same functions
  EXPECT_NE(endless.at(1500.0).mu, endless.at(1000.0).mu);
  const auto far = endless.at(1.0e7);  // 10 000 km on: still inside the bounds
  EXPECT_TRUE(far.mu >= 0.31 && far.mu <= 0.85);
}

}  // namespace
}  // namespace iwdsim::road
