// Statistics of a campaign (docs/campaigns.md "Statistics") against independent values:
// NumPy's percentiles, published Student-t quantiles, the t-interval formula by hand, and the
// interval's coverage over many normal samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "campaign/plan.hpp"
#include "campaign/stats.hpp"

namespace iwdsim::campaign {
namespace {

TEST(CampaignStats, PercentilesAreNumPysDefault) {
  // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]; and of
  // [15, 20, 35, 40, 50]: [16., 35., 48.] (linear interpolation, Hyndman–Fan type 7).
  const Summary a = summarise({4, 1, 3, 2});
  EXPECT_NEAR(a.p5, 1.15, 1e-12);
  EXPECT_NEAR(a.p50, 2.5, 1e-12);
  EXPECT_NEAR(a.p95, 3.85, 1e-12);
  const Summary b = summarise({50, 15, 40, 20, 35});
  EXPECT_NEAR(b.p5, 16.0, 1e-12);
  EXPECT_NEAR(b.p50, 35.0, 1e-12);
  EXPECT_NEAR(b.p95, 48.0, 1e-12);
  EXPECT_EQ(b.min, 15.0);
  EXPECT_EQ(b.max, 50.0);
}

TEST(CampaignStats, StudentTQuantilesMatchPublishedTables) {
  // Two-sided 95 % critical values (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 5), 2.570581836, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262157163, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-5);
}

TEST(CampaignStats, ConfidenceIntervalIsTheTFormulaByHand) {
  // x = 5.1, 4.9, 5.6, 5.8, 6.0, 5.3, 5.5: sum 38.2, mean 5.457142857; squares about the mean
  // sum to Σx² − (Σx)²/7 = 209.36 − 208.462857143 = 0.897142857, s² = 0.149523810,
  // s = 0.386683...; t(0.975, 6) = 2.446911851;
  // half width t s / √7 = 0.357622...
  const Summary s = summarise({5.1, 4.9, 5.6, 5.8, 6.0, 5.3, 5.5});
  const double mean = 38.2 / 7.0, sd = std::sqrt((209.36 - 38.2 * 38.2 / 7.0) / 6.0);
  const double hw = 2.446911851 * sd / std::sqrt(7.0);
  std::printf("mean %.3e, sd %.3e, low %.3e, high %.3e off the hand values\n", s.mean - mean,
              s.sd - sd, s.ci95_low - (mean - hw), s.ci95_high - (mean + hw));
  EXPECT_NEAR(s.mean, mean, 1e-14);
  EXPECT_NEAR(s.sd, sd, 1e-13);
  // The published t to nine digits: 2e-11 off, at most.
  EXPECT_NEAR(s.ci95_low, mean - hw, 2e-10);
  EXPECT_NEAR(s.ci95_high, mean + hw, 2e-10);
  EXPECT_EQ(s.n, 7u);
}

TEST(CampaignStats, IntervalCoversTheTrueMeanNinetyFivePercentOfTheTime) {
  // 4000 samples of 6 values from N(10, 2²): the interval holds 10 in 95 % of them; the binomial
  // standard error of the share is 0.34 %, so ±1.4 % is four of them.
  std::mt19937_64 gen(20261215);
  auto normal = [&gen] {  // Box–Muller from the generator's raw bits
    const double u1 = (static_cast<double>(gen() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  };
  int covered = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x;
    for (int i = 0; i < 6; ++i) x.push_back(10.0 + 2.0 * normal());
    const Summary s = summarise(x);
    covered += s.ci95_low <= 10.0 && 10.0 <= s.ci95_high;
  }
  const double share = covered / static_cast<double>(trials);
  std::printf("coverage %.4f\n", share);
  EXPECT_NEAR(share, 0.95, 0.014);
}

TEST(CampaignStats, NonFiniteValuesAreLeftOutAndNoneLeftIsNaN) {
  const double nan = std::nan("");
  const Summary s = summarise({1.0, nan, 3.0});
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  const Summary e = summarise({nan});
  EXPECT_EQ(e.n, 0u);
  EXPECT_TRUE(std::isnan(e.mean));
  const Summary one = summarise({4.0});
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_EQ(one.ci95_low, 4.0);
  EXPECT_EQ(one.ci95_high, 4.0);
}

TEST(CampaignLatinHypercube, OnePointPerStratumOfEveryVariable) {
  const std::vector<LhsVariable> vars = {{"a", 8.0, 12.0}, {"b", 10.0, 80.0}};
  const std::size_t n = 17;
  const auto pts = latin_hypercube(vars, n, 5);
  ASSERT_EQ(pts.size(), n);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    std::vector<int> per_stratum(n, 0);
    for (const auto& p : pts) {
      const double u = (p[v] - vars[v].min) / (vars[v].max - vars[v].min);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++per_stratum[static_cast<std::size_t>(u * static_cast<double>(n))];
    }
    for (int c : per_stratum) EXPECT_EQ(c, 1);
  }
  EXPECT_EQ(latin_hypercube(vars, n, 5), pts);  // its own generator: the same again
  EXPECT_NE(latin_hypercube(vars, n, 6), pts);
}

}  // namespace
}  // namespace iwdsim::campaign
