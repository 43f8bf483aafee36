// Open-loop and replay drivers (docs/model.md §7).
#include "driver/open_loop.hpp"

#include <algorithm>
#include <stdexcept>

namespace iwdsim::driver {

TimeTable::TimeTable(std::vector<std::pair<double, double>> points) : pts_(std::move(points)) {
  for (std::size_t i = 1; i < pts_.size(); ++i)
    if (!(pts_[i].first >= pts_[i - 1].first))
      throw std::invalid_argument("TimeTable: times must not decrease");
}

double TimeTable::at(double t) const {
  if (pts_.empty()) return 0.0;
  if (t <= pts_.front().first) return pts_.front().second;
  if (t >= pts_.back().first) return pts_.back().second;
  const auto it = std::upper_bound(pts_.begin(), pts_.end(), t,
                                   [](double x, const auto& p) { return x < p.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  if (b.first == a.first) return b.second;
  return a.second + (t - a.first) / (b.first - a.first) * (b.second - a.second);
}

core::DriverInput OpenLoopDriver::command(const core::Observation& obs) {
  const double t = obs.t_s;
  return {h_.at(t), steer_.at(t), brake_.at(t)};
}

ReplayDriver::ReplayDriver(std::vector<double> t_s, std::vector<core::DriverInput> inputs)
    : t_(std::move(t_s)), in_(std::move(inputs)) {
  if (t_.size() != in_.size() || t_.empty())
    throw std::invalid_argument("ReplayDriver: needs one input per time, at least one");
}

core::DriverInput ReplayDriver::command(const core::Observation& obs) {
  // Row times were written with finite precision: accept a row up to a micro-second early.
  const double t = obs.t_s + 1e-6;
  while (next_ + 1 < t_.size() && t_[next_ + 1] <= t) ++next_;
  return in_[next_];
}

}  // namespace iwdsim::driver
