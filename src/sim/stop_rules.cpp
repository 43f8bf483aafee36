// Stop rules (docs/interface.md "stop").
#include "sim/stop_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/battery.hpp"

namespace iwdsim::sim {

std::optional<std::string> DistanceStop::check(const StopContext& c) {
  if (c.state.distance_m() >= limit_m_) return reason_;
  return std::nullopt;
}

double DistanceStop::fraction(const StopContext& c) const {
  return c.state.distance_m() / limit_m_;
}

std::optional<std::string> TimeStop::check(const StopContext& c) {
  if (c.t_s >= limit_s_ - 1e-9) return reason_;
  return std::nullopt;
}

std::optional<std::string> NoProgressStop::check(const StopContext& c) {
  const double s = c.state.distance_m();
  if (!started_) {
    started_ = true;
    mark_t_s_ = c.t_s;
    mark_s_m_ = furthest_m_ = s;
  }
  furthest_m_ = std::max(furthest_m_, s);
  if (furthest_m_ >= mark_s_m_ + min_gain_m_) {
    mark_t_s_ = c.t_s;
    mark_s_m_ = furthest_m_;
  } else if (c.t_s - mark_t_s_ >= window_s_ - 1e-9) {
    return std::string(kReason);
  }
  return std::nullopt;
}

std::optional<std::string> RollBackStop::check(const StopContext& c) {
  const double s = c.state.distance_m();
  furthest_m_ = std::max(furthest_m_, s);
  if (s < furthest_m_ - behind_m_ || s < -behind_start_m_) return std::string(kReason);
  return std::nullopt;
}

double TimeStop::fraction(const StopContext& c) const {
  return c.t_s / limit_s_;
}

std::optional<std::string> ConvergenceStop::check(const StopContext& c) {
  const double d = c.state.distance_m(), t = c.t_s;
  if (d < next_sample_m_ || t <= 0) return std::nullopt;
  next_sample_m_ = d + 1.0;
  samples_.emplace_back(d, c.statistics->running_average_mps() * 3.6);
  while (!samples_.empty() && samples_.front().first < d - spec_.window_m) samples_.pop_front();
  if (d < spec_.min_distance_m || d < spec_.window_m) return std::nullopt;
  double lo = 1e300, hi = -1e300;
  for (const auto& p : samples_) {
    lo = std::min(lo, p.second);
    hi = std::max(hi, p.second);
  }
  if (hi - lo < spec_.tolerance_kmh) {
    settled_at_m_ = d;
    return fmt::format("running average speed settled within {:g} km/h over {:g} m",
                       spec_.tolerance_kmh, spec_.window_m);
  }
  return std::nullopt;
}

namespace {

// Where the run stops by distance [m] (+∞ when nothing stops it by distance).
double stop_distance_m(const Scenario& s) {
  double d = std::min(s.stop.distance_m, s.route->length_m());
  if (s.stop.convergence) d = std::min(d, s.stop.convergence->max_distance_m);
  return d;
}

}  // namespace

double default_time_limit_s(const Scenario& s) {
  return std::min(std::max(600.0, 10.0 * stop_distance_m(s)), kMaxRunTime_s);
}

std::optional<std::string> BatteryEmptyStop::frame_overload(const StopContext& c) const {
  if (!(frame_limit_w_ >= 0.0)) return std::nullopt;  // before the first frame
  const core::BatteryDef& b = vehicle_->battery;
  const double dt = c.t_s - frame_start_s_;
  const double drawn_j = c.state.battery_j(core::kEDischarged) - discharged_j_;
  const double allowed_j = frame_limit_w_ * dt;
  if (!(dt > 0.0) || drawn_j <= allowed_j * (1.0 + kEnergyTolerance) + kEnergyTolerance_j)
    return std::nullopt;
  const bool charge_left = frame_limit_w_ < b.max_discharge_power_w;
  return fmt::format(
      "{}: from t = {:g} s to {:g} s the terminal gave {:.4g} kW on average, beyond the {:.4g} kW "
      "that frame allowed ({}): the auxiliary load and the motors' losses at zero torque rose "
      "within the frame beyond what the drives could pay by generating (state of charge now "
      "{:.4f}); a shorter solver.frame_s follows them",
      kOverloaded, frame_start_s_, c.t_s, drawn_j / dt / 1e3, frame_limit_w_ / 1e3,
      charge_left
          ? fmt::format("the charge left above battery.soc_min = {:g}", b.soc_min)
          : fmt::format("battery.max_discharge_power_kw = {:g}", b.max_discharge_power_w / 1e3),
      c.state.battery_soc());
}

std::optional<std::string> BatteryEmptyStop::check(const StopContext& c) {
  const core::BatteryDef& b = vehicle_->battery;
  const double soc = c.state.battery_soc();
  lowest_ = std::min(lowest_, soc);
  // The frame just ended first: its overload is the reason, whatever the state of charge.
  if (auto overload = frame_overload(c)) return overload;
  if (soc <= b.soc_min + kSocTolerance)
    return fmt::format("{}: state of charge {:.4f} at or below battery.soc_min = {:g}", kReason,
                       soc, b.soc_min);
  const core::BatteryLimits next = core::battery_frame_limits(b, soc, frame_s_);
  const double idle_w = core::battery_idle_demand_w(*model_, c.state);
  if (idle_w <= next.discharge_w) {
    frame_limit_w_ = next.discharge_w;  // the limit VehicleModel::prepare_frame gives the frame
    frame_start_s_ = c.t_s;
    discharged_j_ = c.state.battery_j(core::kEDischarged);
    return std::nullopt;
  }
  if (next.discharge_w < b.max_discharge_power_w)
    return fmt::format(
        "{}: state of charge {:.6f}: the charge left above battery.soc_min = {:g} gives at most "
        "{:.4g} kW over a frame, less than the auxiliary load and the motors' losses at zero "
        "torque, {:.4g} kW",
        kReason, soc, b.soc_min, next.discharge_w / 1e3, idle_w / 1e3);
  return fmt::format(
      "{}: the auxiliary load and the motors' losses at zero torque need {:.4g} kW, {:.3g} W "
      "beyond battery.max_discharge_power_kw = {:g}",
      kOverloaded, idle_w / 1e3, idle_w - b.max_discharge_power_w, b.max_discharge_power_w / 1e3);
}

std::vector<std::unique_ptr<StopRule>> make_stop_rules(const Scenario& s) {
  const double stop_distance = stop_distance_m(s);
  // A trace run ends with its trace (docs/model.md §7.1), or at stop.time_s when that is sooner.
  double time_s = s.stop.time_s;
  std::string time_reason = TimeStop::kTimeReached;
  if (s.driver.trace && s.driver.trace->end_s() <= time_s) {
    time_s = s.driver.trace->end_s();
    time_reason = TimeStop::kEndOfTrace;
  }
  if (!std::isfinite(stop_distance) && !std::isfinite(time_s) && !s.stop.open_end)
    throw std::runtime_error("the run has no end: give stop.distance_m or stop.time_s");
  std::vector<std::unique_ptr<StopRule>> rules;
  if (s.vehicle.battery.present)
    rules.push_back(std::make_unique<BatteryEmptyStop>(
        std::make_shared<const core::VehicleDef>(s.vehicle), s.solver.frame_s));
  if (s.stop.convergence) rules.push_back(std::make_unique<ConvergenceStop>(*s.stop.convergence));
  if (std::isfinite(stop_distance)) {
    std::string reason;
    if (s.stop.convergence && stop_distance >= s.stop.convergence->max_distance_m)
      reason = "running average speed did not settle before convergence.max_distance_m";
    else
      reason = s.route->length_m() <= s.stop.distance_m ? "end of route" : "distance reached";
    rules.push_back(std::make_unique<DistanceStop>(stop_distance, std::move(reason)));
  }
  if (s.stop.open_end) {  // a person ends it (iwdsim drive): no bound of ours
    if (std::isfinite(time_s)) rules.push_back(std::make_unique<TimeStop>(time_s, time_reason));
    return rules;
  }
  rules.push_back(std::make_unique<RollBackStop>());
  if (std::isfinite(time_s)) {
    rules.push_back(std::make_unique<TimeStop>(time_s, time_reason));
  } else {
    rules.push_back(std::make_unique<NoProgressStop>());
    rules.push_back(std::make_unique<TimeStop>(default_time_limit_s(s), TimeStop::kDefaultLimit));
  }
  return rules;
}

}  // namespace iwdsim::sim
