// Automatic driver (SPEC §7).
#include "driver/auto_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/simulator.hpp"
#include "core/units.hpp"

namespace iwdsim::driver {

AutoDriverParams auto_driver_preset(const std::string& q) {
  AutoDriverParams p;
  p.qualification = q;
  if (q == "novice") {
    p.reaction_s = 0.6;
    p.preview_s = 0.6;
    p.k_mu = 0.4;
    p.ay_max_mps2 = 1.5;
    p.a_dec_mps2 = 1.0;
  } else if (q == "average") {
    p.reaction_s = 0.4;
    p.preview_s = 1.0;
    p.k_mu = 0.55;
    p.ay_max_mps2 = 2.5;
    p.a_dec_mps2 = 1.5;
  } else if (q == "expert") {
    p.reaction_s = 0.25;
    p.preview_s = 1.5;
    p.k_mu = 0.7;
    p.ay_max_mps2 = 3.5;
    p.a_dec_mps2 = 2.5;
  } else {
    throw std::invalid_argument("unknown driver qualification '" + q + "'");
  }
  return p;
}

AutoDriver::AutoDriver(AutoDriverParams p, const core::Route& route)
    : p_(std::move(p)), route_(route), geometry_(route) {}

double AutoDriver::local_limit(double s) const {
  // v_lim(s) = min(v_max, √(k_μ μ g/|k|), √(a_y,max/|k|)) (SPEC §7).
  const core::RoadPoint rp = route_.at(s);
  double v = core::kmh_to_mps(p_.v_max_kmh);
  const double k = std::fabs(rp.curvature_per_m);
  if (k > 1e-9) {
    v = std::min(v, std::sqrt(p_.k_mu * rp.mu * core::kGravity_mps2 / k));
    v = std::min(v, std::sqrt(p_.ay_max_mps2 / k));
  }
  return v;
}

double AutoDriver::planned_speed(double s) {
  // Backward smoothing: v(s) = min over s' ≥ s of √(v_lim(s')² + 2 a_dec (s' − s)), over the
  // distance needed to brake from v_max, on a 1 m grid kept as the vehicle goes.
  const double v_max = core::kmh_to_mps(p_.v_max_kmh);
  const long horizon = static_cast<long>(std::ceil(v_max * v_max / (2 * p_.a_dec_mps2))) + 2;
  const long s0 = static_cast<long>(std::floor(std::max(s, 0.0)));
  while (grid_s0_ < s0 && !grid_.empty()) {
    grid_.pop_front();
    ++grid_s0_;
  }
  if (grid_.empty()) grid_s0_ = s0;
  const double end = route_.length_m();
  while (static_cast<long>(grid_.size()) < horizon + 1) {
    const double sg = static_cast<double>(grid_s0_ + static_cast<long>(grid_.size()));
    // Past the end of a finite route the driver keeps its speed (the run stops there).
    grid_.push_back(sg > end ? v_max : local_limit(sg));
  }
  double v = v_max;
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    const double ds = static_cast<double>(grid_s0_) + static_cast<double>(i) - s;
    if (ds < -1.0) continue;
    v = std::min(v, std::sqrt(grid_[i] * grid_[i] + 2 * p_.a_dec_mps2 * std::max(ds, 0.0)));
  }
  return v;
}

core::DriverInput AutoDriver::command(const core::Simulator& sim) {
  const auto& y = sim.state();
  const core::VehicleModel& m = sim.model();
  const core::SteeringGeometry& sg = m.steering();
  const double frame = sim.settings().frame_s;
  const double yaw = y[core::kYaw];
  const double v = std::max(std::hypot(y[core::kVx], y[core::kVy]), 0.0);
  // Where the vehicle is on the route.
  const auto pr = geometry_.project(y[core::kX], y[core::kY], started_ ? s_route_ : y[core::kDistance]);
  started_ = true;
  s_route_ = pr.s_m;
  lateral_m_ = pr.lateral_m;

  // Steering: pure pursuit of the pole point (the body point without side slip in the Ackermann
  // geometry) towards a centre-line point one preview distance ahead.
  const double pole_ahead = sg.pole_x_m - m.def().cg_x_from_rear_m;  // pole relative to the CG
  const double px = y[core::kX] + pole_ahead * std::cos(yaw);
  const double py = y[core::kY] + pole_ahead * std::sin(yaw);
  const double look = std::max(p_.preview_min_m, p_.preview_s * v);
  const road::PlanPoint target = geometry_.at(s_route_ + pole_ahead + look);
  const double dx = target.x_m - px, dy = target.y_m - py;
  const double ld2 = dx * dx + dy * dy;
  // Lateral position of the target in the body frame: y_b = −sin ψ dx + cos ψ dy; κ = 2 y_b / L².
  const double yb = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  const double kappa = ld2 > 1e-6 ? 2.0 * yb / ld2 : 0.0;
  // Through the steering law: tan δ_1 = (x_1 − x_p) κ, δ_sw = i_steer δ_1.
  const double lever = sg.axle_x_m[sg.first_steered] - sg.pole_x_m;
  const double max1 = sg.max_steer_rad[sg.first_steered];
  const double steer = sg.ratio * std::clamp(std::atan(lever * kappa), -max1, max1);

  // Speed: aim at what is planned a reaction time ahead.
  planned_mps_ = planned_speed(y[core::kDistance]);
  local_limit_mps_ = local_limit(y[core::kDistance]);
  const double v_target = planned_speed(y[core::kDistance] + v * p_.reaction_s);
  const double e = v_target - y[core::kVx];
  // PI with conditional integration (anti-windup): no integration while saturated outward.
  double u = p_.kp_per_mps * e + p_.ki_per_m * integral_;
  const bool sat_hi = u >= 1.0 && e > 0, sat_lo = u <= -2.0 && e < 0;
  if (!sat_hi && !sat_lo) integral_ += e * frame;
  u = p_.kp_per_mps * e + p_.ki_per_m * integral_;
  core::DriverInput cmd;
  cmd.steer_wheel_rad = steer;
  cmd.h = std::clamp(u, -1.0, 1.0);
  // Demand beyond full regeneration goes to the friction brakes.
  cmd.brake = std::clamp(p_.brake_gain * (-1.0 - u), 0.0, 1.0);

  // Reaction delay: what the driver decided τ ago reaches the controls now.
  const std::size_t n_delay = static_cast<std::size_t>(std::lround(p_.reaction_s / frame));
  delay_.push_back(cmd);
  if (delay_.size() <= n_delay) return core::DriverInput{0.0, 0.0, 0.0};
  core::DriverInput out = delay_.front();
  delay_.pop_front();
  // Hands and feet move at a finite rate.
  const double dp = p_.pedal_rate_per_s * frame, ds = p_.steer_rate_radps * frame;
  out.h = std::clamp(out.h, last_.h - dp, last_.h + dp);
  out.brake = std::clamp(out.brake, last_.brake - dp, last_.brake + dp);
  out.steer_wheel_rad = std::clamp(out.steer_wheel_rad, last_.steer_wheel_rad - ds, last_.steer_wheel_rad + ds);
  last_ = out;
  return out;
}

}  // namespace iwdsim::driver
