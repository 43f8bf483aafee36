// Open-loop driver (docs/model.md §7): h(t), δ_sw(t) and brake(t) from tables of [t_s, value],
// linearly interpolated, sampled once per frame at its start, held beyond the ends.
#pragma once

#include <utility>
#include <vector>

#include "core/driver.hpp"

namespace iwdsim::driver {

/// Piecewise-linear function of time from (t_s, value) points with increasing t_s.
class TimeTable {
 public:
  TimeTable() = default;
  explicit TimeTable(std::vector<std::pair<double, double>> points);
  double at(double t_s) const;  ///< 0 for an empty table
  bool empty() const { return pts_.empty(); }

 private:
  std::vector<std::pair<double, double>> pts_;
};

class OpenLoopDriver final : public core::Driver {
 public:
  OpenLoopDriver(TimeTable h, TimeTable steer_wheel_rad, TimeTable brake)
      : h_(std::move(h)), steer_(std::move(steer_wheel_rad)), brake_(std::move(brake)) {}
  core::DriverInput command(const core::Observation& obs) override;
  std::string describe() const override { return "open_loop"; }
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<OpenLoopDriver>(*this);
  }

 private:
  TimeTable h_, steer_, brake_;
};

/// Replays inputs recorded in an earlier run's timeseries.csv (columns t_s, h, steer_wheel_rad,
/// brake): each row holds the input applied from its time on, so a run recorded at the frame
/// rate is reproduced exactly; coarser records are held between rows.
class ReplayDriver final : public core::Driver {
 public:
  ReplayDriver(std::vector<double> t_s, std::vector<core::DriverInput> inputs);
  core::DriverInput command(const core::Observation& obs) override;
  std::string describe() const override { return "replay"; }
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<ReplayDriver>(*this);
  }
  double end_s() const { return t_.empty() ? 0.0 : t_.back(); }

 private:
  std::vector<double> t_;
  std::vector<core::DriverInput> in_;
  std::size_t next_ = 0;
};

}  // namespace iwdsim::driver
