// Typical route from road statistics: four harmonic processes and their transforms
// (docs/model.md §6.1, docs/routes.md §2).
#include "road/statistical_route.hpp"

#include "road/correlation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace iwdsim::road {

namespace {
enum Stream : std::uint64_t { kCurvature = 1, kGrade = 2, kMu = 3, kF = 4 };
}

RoadPlan plan_road(const RoadDef& road) {
  core::require_valid("road", validate(road));
  RoadPlan p{road, road.curvature.correlation, road.grade.correlation, {}, {}};
  if (road.curvature.marginal == LineMarginal::empirical) {
    p.k_quantiles = QuantileTransform(road.curvature.quantiles_per_m);
    p.k_gaussian = gaussian_correlation_for_marginal(p.k_quantiles, road.curvature.correlation);
  }
  if (road.grade.marginal == LineMarginal::empirical) {
    p.grade_quantiles = QuantileTransform(road.grade.quantiles);
    p.grade_gaussian = gaussian_correlation_for_marginal(p.grade_quantiles, road.grade.correlation);
  }
  return p;
}

StatisticalRoute::StatisticalRoute(const RoadDef& road, std::uint64_t seed, double length_m)
    : StatisticalRoute(plan_road(road), seed, length_m) {}

StatisticalRoute::StatisticalRoute(const RoadPlan& plan, std::uint64_t seed, double length_m)
    : road_(plan.road), seed_(seed), length_m_(length_m) {
  const RoadDef& road = plan.road;
  if (!(length_m > 0.0)) throw std::invalid_argument("StatisticalRoute: length_m must be > 0");
  const int n = road.harmonics;
  g_k_ = HarmonicProcess(plan.k_gaussian, n, seed, kCurvature);
  if (road.grade.live()) g_grade_ = HarmonicProcess(plan.grade_gaussian, n, seed, kGrade);
  g_mu_ = HarmonicProcess(road.mu.correlation, n, seed, kMu);
  g_f_ = HarmonicProcess(road.f.correlation, n, seed, kF);
  t_mu_ = MarginalTransform(road.mu);
  t_f_ = MarginalTransform(road.f);
  q_k_ = plan.k_quantiles;
  q_grade_ = plan.grade_quantiles;
  k_max_ = 1.0 / road.curvature.min_radius_m;
  rho_g_ = gaussian_correlation_for(t_mu_, t_f_, road.mu_f_correlation);
  rho_c_ = std::sqrt(1.0 - rho_g_ * rho_g_);
}

core::RoadPoint StatisticalRoute::at(double s) const {
  if (std::isfinite(length_m_)) s = std::clamp(s, 0.0, length_m_);
  core::RoadPoint p;
  const double gk = g_k_(s);
  const double k = q_k_.quantiles().empty() ? road_.curvature.sigma_k_per_m * gk : q_k_(gk);
  p.curvature_per_m = std::clamp(k, -k_max_, k_max_);
  if (g_grade_.size() > 0) {
    if (q_grade_.quantiles().empty()) {
      const double gm = road_.grade.max_abs_grade;
      p.grade = std::clamp(road_.grade.sigma_grade * g_grade_(s), -gm, gm);
    } else {
      p.grade = q_grade_(g_grade_(s));
    }
  }
  const double gmu = g_mu_(s);
  p.mu = t_mu_(gmu);
  p.f = t_f_(rho_g_ == 0.0 ? g_f_(s) : rho_g_ * gmu + rho_c_ * g_f_(s));
  return p;
}

std::unique_ptr<core::Route> make_statistical_route(const RoadDef& road, std::uint64_t seed,
                                                    double length_m) {
  return std::make_unique<StatisticalRoute>(road, seed, length_m);
}

double clipped_gaussian_std(double sigma, double limit) {
  if (sigma <= 0.0) return 0.0;
  const double c = limit / sigma;
  const double phi = std::exp(-0.5 * c * c) / std::sqrt(2.0 * std::numbers::pi);
  const double tail = 0.5 * std::erfc(c / std::numbers::sqrt2);  // P(Z > c)
  // E[clip(Z, ±c)²] = (1 − 2 tail) − 2 c φ(c) + 2 c² tail
  return sigma * std::sqrt((1.0 - 2.0 * tail) - 2.0 * c * phi + 2.0 * c * c * tail);
}

ExpectedStats expected_stats(const RoadDef& road) {
  const MarginalTransform mu(road.mu), f(road.f);
  ExpectedStats e{
      clipped_gaussian_std(road.curvature.sigma_k_per_m, 1.0 / road.curvature.min_radius_m),
      clipped_gaussian_std(road.grade.sigma_grade, road.grade.max_abs_grade),
      mu.mean(),
      std::sqrt(mu.variance()),
      f.mean(),
      std::sqrt(f.variance())};
  if (road.curvature.marginal == LineMarginal::empirical) {
    const QuantileTransform q(road.curvature.quantiles_per_m);
    e.k_mean_per_m = q.mean();
    e.k_std_per_m = std::sqrt(q.variance());
  }
  if (road.grade.marginal == LineMarginal::empirical) {
    const QuantileTransform q(road.grade.quantiles);
    e.grade_mean = q.mean();
    e.grade_std = std::sqrt(q.variance());
  }
  return e;
}

}  // namespace iwdsim::road
