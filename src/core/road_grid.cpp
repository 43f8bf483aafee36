// Road under the wheels: sliding grid of route samples (docs/model.md §1).
#include "core/road_grid.hpp"

namespace iwdsim::core {

RoadPoint RoadGrid::outside(double s_m) const {
  return route_->at(s_m);
}

void RoadGrid::cover(double s_lo, double s_hi) {
  const long lo = static_cast<long>(std::floor(s_lo / kStep_m));
  const long hi = static_cast<long>(std::ceil(s_hi / kStep_m));
  auto live = [&] { return static_cast<long>(pts_.size() - head_); };
  if (live() == 0 || lo < k0_ || lo > k0_ + live()) {
    pts_.clear();
    head_ = 0;
    k0_ = lo;
  }
  while (k0_ < lo && live() > 0) {
    ++head_;
    ++k0_;
  }
  if (head_ > 1024) {  // drop what is behind the vehicle
    pts_.erase(pts_.begin(), pts_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  while (k0_ + live() <= hi)
    pts_.push_back(route_->at(static_cast<double>(k0_ + live()) * kStep_m));
  live_ = pts_.data() + head_;
  s0_units_ = static_cast<double>(k0_);
  u_max_ = static_cast<double>(live()) - 1.0;
}

}  // namespace iwdsim::core
