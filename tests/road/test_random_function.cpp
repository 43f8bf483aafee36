// Tests of the harmonic random functions and the marginal transforms (docs/model.md §6.1,
// docs/routes.md §1–§2) against closed forms and quadratures of the spectral densities, written
// here independently of the library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "road/random_function.hpp"
#include "spectral_truth.hpp"

namespace iwdsim::road {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CosTurns, MatchesStdCosOverTheRangeOfRouteArguments) {
  double max_err = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double t = -5e4 + i * 0.5000123;  // up to ±5e4 turns (Ω s for 100 km routes)
    max_err = std::max(max_err, std::abs(cos_turns(t) - std::cos(2.0 * kPi * t)));
  }
  std::printf("max |cos_turns - cos| = %.3g\n", max_err);
  EXPECT_LT(max_err, 1e-10);  // printed ~1e-11 (mostly the rounding of 2πt in std::cos)
}

using testing::truth_correlation;

struct EnsembleCase {
  const char* name;
  CorrelationDef c;
};

// 200 realisations of 2 km each, sampled every 2 m: mean, variance and correlation at several
// lags against the truth, with a tolerance of 5 standard errors of the ensemble average
// (standard error from the spread of the 200 independent per-route estimates).
class HarmonicEnsemble : public ::testing::TestWithParam<EnsembleCase> {};

TEST_P(HarmonicEnsemble, MomentsAndCorrelationMatchTheSpectrum) {
  const CorrelationDef c = GetParam().c;
  constexpr int kRoutes = 200, kPoints = 1000;
  constexpr double kDs = 2.0;
  const std::vector<int> lags = {0, 5, 10, 20, 40, 75, 150};  // in samples (0…300 m)
  std::vector<double> g(kPoints + 150);
  std::vector<std::vector<double>> est(lags.size() + 1);  // mean, then C(τ) per lag
  for (int r = 0; r < kRoutes; ++r) {
    const HarmonicProcess proc(c, 64, 1000 + r, 7);
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = proc(static_cast<double>(i) * kDs);
    double m = 0;
    for (int i = 0; i < kPoints; ++i) m += g[i];
    est[0].push_back(m / kPoints);
    for (std::size_t l = 0; l < lags.size(); ++l) {
      double cl = 0;
      for (int i = 0; i < kPoints; ++i) cl += g[i] * g[i + lags[l]];
      est[l + 1].push_back(cl / kPoints);
    }
  }
  auto check = [&](const std::vector<double>& e, double truth, const char* what, double lag_m) {
    double mean = 0, var = 0;
    for (double x : e) mean += x;
    const double n = static_cast<double>(e.size());
    mean /= n;
    for (double x : e) var += (x - mean) * (x - mean);
    const double se = std::sqrt(var / (n - 1) / n);
    std::printf(
        "%-22s %-12s lag %6.1f m: ensemble %+.5f truth %+.5f residual %+.5f = %+.2f SE"
        " (SE %.4f)\n",
        GetParam().name, what, lag_m, mean, truth, mean - truth, (mean - truth) / se, se);
    EXPECT_LT(se, 0.05) << "sampling error too large for a meaningful test";
    EXPECT_LE(std::abs(mean - truth), 5.0 * se) << what << " lag " << lag_m;
  };
  check(est[0], 0.0, "mean", 0.0);
  for (std::size_t l = 0; l < lags.size(); ++l)
    check(est[l + 1], truth_correlation(c, lags[l] * kDs), l == 0 ? "variance" : "correlation",
          lags[l] * kDs);
}

INSTANTIATE_TEST_SUITE_P(
    Models, HarmonicEnsemble,
    ::testing::Values(
        EnsembleCase{"soil_curvature_expcos", {CorrelationModel::exponential_cosine, 80, 300, 25}},
        EnsembleCase{"friction_exponential", {CorrelationModel::exponential, 50, INFINITY, 10}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(SpectralCdf, ClosedFormInverseInvertsAndTheCdfIsTheIntegralOfTheDensity) {
  const CorrelationDef ec{CorrelationModel::exponential_cosine, 80, 300, 25};
  const CorrelationDef ex{CorrelationModel::exponential, 50, INFINITY, 10};
  double max_inv = 0, max_int = 0;
  for (const auto& c : {ec, ex}) {
    for (int i = 0; i < 999; ++i) {
      const double p = (i + 0.5) / 1000.0;
      max_inv = std::max(max_inv, std::abs(spectral_cdf(c, inverse_spectral_cdf(c, p)) - p));
    }
    // F(ω) against Simpson's rule of the one-sided density on [0, 0.3 rad/m].
    const double a = 1.0 / c.correlation_length_m;
    const double b = c.model == CorrelationModel::exponential_cosine ? 2 * kPi / c.wavelength_m : 0;
    auto dens = [&](double w) {
      return (a / (a * a + (w - b) * (w - b)) + a / (a * a + (w + b) * (w + b))) / kPi;
    };
    const int n = 20000;
    const double h = 0.3 / n;
    double integral = 0;
    for (int i = 0; i <= n; ++i)
      integral += ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2)) * dens(i * h);
    max_int = std::max(max_int, std::abs(integral * h / 3 - spectral_cdf(c, 0.3)));
  }
  std::printf("max |F(F^-1(p)) - p| = %.3g, max |F - integral of density| = %.3g\n", max_inv,
              max_int);
  EXPECT_LT(max_inv, 1e-12);
  EXPECT_LT(max_int, 1e-9);
}

TEST(HarmonicProcess, FrequenciesRespectTheCutOffAndAreStratified) {
  const CorrelationDef c{CorrelationModel::exponential_cosine, 80, 300, 25};
  const double wc = 2 * kPi / 25.0;
  for (int seed = 0; seed < 200; ++seed) {
    const auto w = HarmonicProcess(c, 64, seed, 1).frequencies_radpm();
    ASSERT_EQ(w.size(), 64u);
    for (std::size_t j = 0; j < w.size(); ++j) {
      ASSERT_GE(w[j], 0.0);
      ASSERT_LE(w[j], wc) << "seed " << seed << " harmonic " << j;
      if (j > 0) {
        ASSERT_GE(w[j], w[j - 1]) << "strata must be ordered";
      }
    }
  }
}

TEST(HarmonicProcess, SameSeedSameStreamIdenticalOtherwiseDifferent) {
  const CorrelationDef c{CorrelationModel::exponential, 50, INFINITY, 10};
  const HarmonicProcess a(c, 64, 42, 3), b(c, 64, 42, 3), other_seed(c, 64, 43, 3),
      other_stream(c, 64, 42, 4);
  int differ_seed = 0, differ_stream = 0;
  for (int i = 0; i < 1000; ++i) {
    const double s = i * 13.7;
    ASSERT_EQ(a(s), b(s));  // bit-identical
    differ_seed += std::abs(a(s) - other_seed(s)) > 1e-3;
    differ_stream += std::abs(a(s) - other_stream(s)) > 1e-3;
  }
  EXPECT_GT(differ_seed, 900);
  EXPECT_GT(differ_stream, 900);
}

// Kolmogorov–Smirnov distance of a sample from a distribution function.
template <class Cdf>
double ks_distance(std::vector<double> x, Cdf cdf) {
  std::sort(x.begin(), x.end());
  double d = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    const double fi = static_cast<double>(i);
    d = std::max({d, f - fi / n, (fi + 1) / n - f});
  }
  return d;
}

// One value per realisation (4000 independent seeds) at a fixed s: an iid sample of the marginal.
std::vector<double> marginal_sample(const BoundedDef& def, double s) {
  const MarginalTransform t(def);
  std::vector<double> x;
  for (int seed = 0; seed < 4000; ++seed)
    x.push_back(t(HarmonicProcess(def.correlation, 64, seed, 3)(s)));
  return x;
}

TEST(MarginalTransform, UniformMarginalPassesKolmogorovSmirnov) {
  const BoundedDef mu{0.31, 0.85};
  const auto x = marginal_sample(mu, 777.0);
  for (double v : x) ASSERT_TRUE(v >= 0.31 && v <= 0.85);
  const double d = ks_distance(x, [](double v) { return (v - 0.31) / (0.85 - 0.31); });
  const double crit = 1.95 / std::sqrt(static_cast<double>(x.size()));  // α = 0.001
  std::printf("uniform KS distance %.4f, critical value (α=0.001) %.4f\n", d, crit);
  EXPECT_LT(d, crit);
}

TEST(MarginalTransform, BetaMarginalPassesKolmogorovSmirnov) {
  BoundedDef f{0.015, 0.14};
  f.marginal = Marginal::beta;
  f.beta_a = 2.0;
  f.beta_b = 5.0;
  const auto x = marginal_sample(f, 321.0);
  for (double v : x) ASSERT_TRUE(v >= 0.015 && v <= 0.14);
  // Beta(2, 5) CDF in closed form: I_u(2, 5) = 1 − (1−u)^5 (1 + 5u) ... derived by parts:
  // I_u(2,5) = 1 − (1 − u)^6 − 6u(1 − u)^5.
  auto cdf = [](double v) {
    const double u = (v - 0.015) / (0.14 - 0.015);
    return 1.0 - std::pow(1 - u, 6) - 6 * u * std::pow(1 - u, 5);
  };
  const double d = ks_distance(x, cdf);
  const double crit = 1.95 / std::sqrt(static_cast<double>(x.size()));
  std::printf("beta(2,5) KS distance %.4f, critical value (α=0.001) %.4f\n", d, crit);
  EXPECT_LT(d, crit);
  const MarginalTransform t(f);
  EXPECT_NEAR(t.mean(), 0.015 + 0.125 * 2.0 / 7.0, 1e-15);
}

TEST(MarginalTransform, GaussianCorrelationForUniformMarginalsIsTheClosedForm) {
  // For uniform marginals corr(Φ(G1), Φ(G2)) = (6/π) asin(ρ/2)  ⇒  ρ = 2 sin(π r / 6).
  const MarginalTransform u1(BoundedDef{0.31, 0.85}), u2(BoundedDef{0.015, 0.14});
  double max_err = 0;
  for (double r : {-0.9, -0.5, -0.2, 0.3, 0.7}) {
    const double rho = gaussian_correlation_for(u1, u2, r);
    max_err = std::max(max_err, std::abs(rho - 2 * std::sin(kPi * r / 6)));
  }
  std::printf("max |rho - 2 sin(pi r/6)| = %.3g\n", max_err);
  EXPECT_LT(max_err, 1e-6);
}

}  // namespace
}  // namespace iwdsim::road
