// Route: tabulated route functions, linear interpolation in s (docs/model.md §6.3).
#include "core/route.hpp"

#include <algorithm>
#include <stdexcept>

namespace iwdsim::core {

TableRoute::TableRoute(std::vector<double> s_m, std::vector<RoadPoint> points)
    : s_(std::move(s_m)), points_(std::move(points)) {
  if (s_.empty() || s_.size() != points_.size())
    throw std::invalid_argument("TableRoute: s and points must be non-empty and of equal size");
  for (std::size_t i = 1; i < s_.size(); ++i)
    if (!(s_[i] > s_[i - 1])) throw std::invalid_argument("TableRoute: s must increase strictly");
}

RoadPoint TableRoute::at(double s) const {
  if (s <= s_.front()) return points_.front();
  if (s >= s_.back()) return points_.back();
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - s_.begin()) - 1;
  const double w = (s - s_[i]) / (s_[i + 1] - s_[i]);
  const RoadPoint& a = points_[i];
  const RoadPoint& b = points_[i + 1];
  auto lerp = [w](double x, double y) { return x + w * (y - x); };
  return {lerp(a.curvature_per_m, b.curvature_per_m), lerp(a.grade, b.grade), lerp(a.mu, b.mu),
          lerp(a.f, b.f), lerp(a.bank_rad, b.bank_rad)};
}

}  // namespace iwdsim::core
