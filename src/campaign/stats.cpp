// Statistics of a figure over routes (docs/campaigns.md "Statistics").
#include "campaign/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace iwdsim::campaign {

double percentile_type7(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  if (n == 1) return sorted[0];
  const double h = static_cast<double>(n - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= n) return sorted[n - 1];
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

double student_t_quantile(double p, double dof) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

double ci95_half_width(std::size_t n, double sd) {
  if (n < 2) return 0.0;
  return student_t_quantile(0.975, static_cast<double>(n - 1)) * sd /
         std::sqrt(static_cast<double>(n));
}

Summary summarise(const std::vector<double>& values) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Summary s;
  s.n = v.size();
  if (v.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.sd = s.p5 = s.p50 = s.p95 = s.min = s.max = s.ci95_low = s.ci95_high = nan;
    return s;
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0.0;  // two-pass: no cancellation for values far from zero
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.p5 = percentile_type7(v, 0.05);
  s.p50 = percentile_type7(v, 0.50);
  s.p95 = percentile_type7(v, 0.95);
  const double hw = ci95_half_width(s.n, s.sd);
  s.ci95_low = s.mean - hw;
  s.ci95_high = s.mean + hw;
  return s;
}

}  // namespace iwdsim::campaign
