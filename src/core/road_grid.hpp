// Road under the wheels (docs/model.md §1, route functions §6): the route functions sampled on a
// fixed grid of arc length and interpolated linearly, so that the right-hand side of the vehicle
// ODE needs no route evaluation. The grid is aligned to absolute s (samples at k·Δ), so what a
// wheel sees does not depend on frame timing, and it slides with the vehicle (memory bounded by
// the wheelbase).
#pragma once

#include <cmath>
#include <vector>

#include "core/route.hpp"

namespace iwdsim::core {

class RoadGrid {
 public:
  static constexpr double kStep_m = 0.5;  ///< grid spacing Δ [m]

  /// Samples of `route` (which must outlive the grid).
  explicit RoadGrid(const Route& route) : route_(&route) {}
  explicit RoadGrid(Route&&) = delete;  // the route must outlive the grid
  RoadGrid(const RoadGrid& o) { *this = o; }
  RoadGrid& operator=(const RoadGrid& o) {
    route_ = o.route_;
    k0_ = o.k0_;
    head_ = o.head_;
    pts_ = o.pts_;
    live_ = pts_.empty() ? nullptr : pts_.data() + head_;  // into this grid's own samples
    s0_units_ = o.s0_units_;
    u_max_ = o.u_max_;
    return *this;
  }

  /// Makes sure samples cover [s_lo, s_hi] [m]; drops samples behind s_lo.
  void cover(double s_lo, double s_hi);

  /// Road functions at s [m]: linear between grid samples inside the covered span, the route's
  /// exact value outside it.
  RoadPoint at(double s_m) const {
    const double u = s_m * (1.0 / kStep_m) - s0_units_;
    if (!(u >= 0.0) || !(u < u_max_)) [[unlikely]]
      return outside(s_m);
    const auto i = static_cast<std::size_t>(u);
    const double w = u - static_cast<double>(i);
    const RoadPoint& a = live_[i];
    const RoadPoint& b = live_[i + 1];
    return {a.curvature_per_m + w * (b.curvature_per_m - a.curvature_per_m),
            a.grade + w * (b.grade - a.grade), a.mu + w * (b.mu - a.mu), a.f + w * (b.f - a.f),
            a.bank_rad + w * (b.bank_rad - a.bank_rad)};
  }

  const Route& route() const { return *route_; }

 private:
  [[gnu::noinline, gnu::cold]] RoadPoint outside(double s_m) const;

  const Route* route_;
  long k0_ = 0;                 // grid index of pts_[head_]
  std::size_t head_ = 0;        // first live sample; the dead ones are dropped now and then
  std::vector<RoadPoint> pts_;  // samples at (k0_ + i − head_)·Δ
  // Cached for at(): first live sample, k0_ as a double, and the last interpolable u.
  const RoadPoint* live_ = nullptr;
  double s0_units_ = 0.0;
  double u_max_ = -1.0;
};

}  // namespace iwdsim::core
