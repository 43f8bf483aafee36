// Drive-quality metrics (docs/model.md §7.2).
#include "analysis/drive_quality.hpp"

#include <algorithm>
#include <cmath>

namespace iwdsim::analysis {

namespace {

std::vector<double> moving_average_5(const std::vector<double>& x) {
  const long n = static_cast<long>(x.size());
  std::vector<double> y(x.size());
  for (long i = 0; i < n; ++i) {
    const long h = std::min({2L, i, n - 1 - i});  // half window, shortened at the ends
    double sum = 0.0;
    for (long k = i - h; k <= i + h; ++k) sum += x[static_cast<std::size_t>(k)];
    y[static_cast<std::size_t>(i)] = sum / static_cast<double>(2 * h + 1);
  }
  return y;
}

double rating_pct(double driven, double target) {
  return target != 0.0 ? (driven - target) / target * 100.0 : 0.0;
}

}  // namespace

std::vector<double> j2951_filter(const std::vector<double>& v) {
  std::vector<double> y = moving_average_5(moving_average_5(v));
  constexpr double kTruncate_mps = 0.03;
  for (double& x : y)
    if (x <= kTruncate_mps) x = 0.0;
  return y;
}

DriveTerms j2951_terms(const std::vector<double>& v, const RoadLoad& load) {
  DriveTerms t;
  const std::size_t n = v.size();
  const double dt = kDriveQualityPeriod_s;
  for (std::size_t i = 0; i < n; ++i) {
    double a = 0.0;
    if (n >= 2) {
      if (i == 0)
        a = (v[1] - v[0]) / dt;
      else if (i + 1 == n)
        a = (v[n - 1] - v[n - 2]) / dt;
      else
        a = (v[i + 1] - v[i - 1]) / (2.0 * dt);
    }
    const double d = i >= 1 ? v[i] * dt : 0.0;
    const double f_inertia = load.mass_eff_kg * a;
    const double f = load.a_n + load.b_nspm * v[i] + load.c_ns2pm2 * v[i] * v[i] + f_inertia;
    t.cycle_energy_j += std::max(f, 0.0) * d;
    t.inertial_work_j += std::max(f_inertia, 0.0) * d;
    t.distance_m += d;
    t.abs_speed_change += std::fabs(a) * dt;
  }
  return t;
}

DriveQuality drive_quality(const core::Trace& trace, const std::vector<double>& driven_mps,
                           const RoadLoad& load) {
  DriveQuality q;
  const std::size_t n = driven_mps.size();
  q.samples = static_cast<long>(n);
  std::vector<double> target(n);
  for (std::size_t i = 0; i < n; ++i)
    target[i] = trace.speed_at(static_cast<double>(i) * kDriveQualityPeriod_s);
  const std::vector<double> vd = j2951_filter(driven_mps), vt = j2951_filter(target);
  q.driven = j2951_terms(vd, load);
  q.target = j2951_terms(vt, load);
  q.er_pct = rating_pct(q.driven.cycle_energy_j, q.target.cycle_energy_j);
  q.dr_pct = rating_pct(q.driven.distance_m, q.target.distance_m);
  // With no driven cycle energy (ER = −100 %: the vehicle did not move) the economy is not
  // defined: given as 0, like a rating whose target term is 0 (docs/model.md §7.2).
  q.eer_pct = q.driven.cycle_energy_j > 0.0
                  ? (1.0 - (1.0 + q.dr_pct / 100.0) / (1.0 + q.er_pct / 100.0)) * 100.0
                  : 0.0;
  q.ascr_pct = rating_pct(q.driven.abs_speed_change, q.target.abs_speed_change);
  q.iwr_pct = rating_pct(q.driven.inertial_work_j, q.target.inertial_work_j);
  double sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) sq += (vd[i] - vt[i]) * (vd[i] - vt[i]);
  q.rmsse_mps = n > 0 ? std::sqrt(sq / static_cast<double>(n)) : 0.0;
  // The EPA band on the speeds as driven (not filtered): each sample outside counts its period.
  bool outside_before = false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [lo, hi] =
        core::speed_band_mps(trace, static_cast<double>(i) * kDriveQualityPeriod_s);
    const double v = driven_mps[i];
    const double miss = std::max(lo - v, v - hi);
    const bool outside = miss > 0.0;
    if (outside) {
      q.time_outside_band_s += kDriveQualityPeriod_s;
      q.worst_excursion_mps = std::max(q.worst_excursion_mps, miss);
      if (!outside_before) ++q.band_excursions;
    }
    outside_before = outside;
  }
  return q;
}

}  // namespace iwdsim::analysis
