// Automatic driver (SPEC §7).
#include "driver/auto_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/motor.hpp"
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

double AutoDriver::local_limit(const core::RoadPoint& rp) const {
  // v_lim(s) = min(v_max, √(k_μ μ g/|k|), √(a_y,max/|k|)) (SPEC §7).
  double v = core::kmh_to_mps(p_.v_max_kmh);
  const double k = std::fabs(rp.curvature_per_m);
  if (k > 1e-9) {
    v = std::min(v, std::sqrt(p_.k_mu * rp.mu * core::kGravity_mps2 / k));
    v = std::min(v, std::sqrt(p_.ay_max_mps2 / k));
  }
  return v;
}

double AutoDriver::planned_speed(double s) {
  // Speed profile ahead, computed backwards from the horizon (the distance needed to brake from
  // v_max): v(s_i) = min(v_lim(s_i), √(v(s_i+1)² + 2 a_i Δs)), with the deceleration a_i the
  // smaller of a_dec and what the friction budget k_μ μ g leaves beside the lateral
  // acceleration v² |k| of the curve (friction circle). Then v(s) interpolates the profile.
  const double v_max = core::kmh_to_mps(p_.v_max_kmh);
  const long horizon = static_cast<long>(std::ceil(v_max * v_max / (2 * p_.a_dec_mps2))) + 2;
  const long s0 = static_cast<long>(std::floor(std::max(s, 0.0)));
  while (grid_s0_ < s0 && !grid_.empty()) {
    grid_.pop_front();
    ++grid_s0_;
  }
  if (grid_.empty()) grid_s0_ = s0;
  const double end = route_.length_m();
  while (static_cast<long>(grid_.size()) < horizon + 2) {
    const double sg = static_cast<double>(grid_s0_ + static_cast<long>(grid_.size()));
    if (sg > end) {  // past the end of a finite route the driver keeps its speed (the run stops)
      grid_.push_back({v_max, 1.0, 0.0});
      continue;
    }
    const core::RoadPoint rp = route_.at(sg);
    grid_.push_back(
        {local_limit(rp), p_.k_mu * rp.mu * core::kGravity_mps2, std::fabs(rp.curvature_per_m)});
  }
  constexpr double kMinDecel = 0.1;  // some braking is always possible [m/s²]
  const std::size_t n = grid_.size();
  profile_.resize(n);
  profile_[n - 1] = grid_[n - 1].v_lim_mps;
  for (std::size_t i = n - 1; i-- > 0;) {
    const GridPoint& g = grid_[i];
    const double vn = profile_[i + 1];
    const double a_lat = vn * vn * g.k_abs;
    const double a = std::min(
        p_.a_dec_mps2,
        std::sqrt(std::max(g.g_mu_mps2 * g.g_mu_mps2 - a_lat * a_lat, kMinDecel * kMinDecel)));
    profile_[i] = std::min(g.v_lim_mps, std::sqrt(vn * vn + 2.0 * a));
  }
  const double u = std::clamp(s - static_cast<double>(grid_s0_), 0.0, static_cast<double>(n - 1));
  const auto i = std::min(static_cast<std::size_t>(u), n - 2);
  const double w = u - static_cast<double>(i);
  return profile_[i] + w * (profile_[i + 1] - profile_[i]);
}

core::DriverInput AutoDriver::command(const core::Simulator& sim) {
  const auto& y = sim.state();
  const core::VehicleModel& m = sim.model();
  const core::SteeringGeometry& sg = m.steering();
  const double frame = sim.settings().frame_s;
  const double yaw = y[core::kYaw];
  const double v = std::max(std::hypot(y[core::kVx], y[core::kVy]), 0.0);
  // Where the vehicle is on the route.
  const auto pr =
      geometry_.project(y[core::kX], y[core::kY], started_ ? s_route_ : y[core::kDistance]);
  started_ = true;
  s_route_ = pr.s_m;
  lateral_m_ = pr.lateral_m;

  // The controls act a reaction time τ after the decision, so the driver steers for where the
  // vehicle will be then: the pose is predicted τ ahead on the current yaw rate (a skilled
  // driver's anticipation; the delay itself stays in the commands below).
  const double tau = p_.reaction_s;
  const double yaw_p = yaw + y[core::kYawRate] * tau;
  const double yaw_mid = yaw + 0.5 * y[core::kYawRate] * tau;
  const double vx = y[core::kVx], vy = y[core::kVy];
  const double xp = y[core::kX] + tau * (vx * std::cos(yaw_mid) - vy * std::sin(yaw_mid));
  const double yp = y[core::kY] + tau * (vx * std::sin(yaw_mid) + vy * std::cos(yaw_mid));
  // Steering: pure pursuit of the pole point (the body point without side slip in the Ackermann
  // geometry) towards a centre-line point one preview distance ahead.
  const double pole_ahead = sg.pole_x_m - m.def().cg_x_from_rear_m;  // pole relative to the CG
  const double px = xp + pole_ahead * std::cos(yaw_p);
  const double py = yp + pole_ahead * std::sin(yaw_p);
  const double look = std::max(p_.preview_min_m, p_.preview_s * v);
  const double s_pred = s_route_ + v * tau;
  const road::PlanPoint target = geometry_.at(s_pred + pole_ahead + look);
  const double dx = target.x_m - px, dy = target.y_m - py;
  const double ld2 = dx * dx + dy * dy;
  // Lateral position of the target in the body frame: y_b = −sin ψ dx + cos ψ dy; κ = 2 y_b / L².
  const double yb = -std::sin(yaw_p) * dx + std::cos(yaw_p) * dy;
  const double kappa = ld2 > 1e-6 ? 2.0 * yb / ld2 : 0.0;
  // Through the steering law: tan δ_1 = (x_1 − x_p) κ, δ_sw = i_steer δ_1.
  const double lever = sg.axle_x_m[sg.first_steered] - sg.pole_x_m;
  const double max1 = sg.max_steer_rad[sg.first_steered];
  const double steer = sg.ratio * std::clamp(std::atan(lever * kappa), -max1, max1);

  // The road where the vehicle is, for the local limit and the friction cap below.
  const core::RoadPoint here = route_.at(y[core::kDistance]);
  local_limit_mps_ = local_limit(here);
  planned_mps_ = std::min(planned_speed(y[core::kDistance]), local_limit_mps_);
  // Speed: aim at what is planned where the vehicle will be when the controls act, compared
  // with the speed it will have then (current acceleration held over τ).
  const double accel = started_speed_ ? (v - v_prev_) / frame : 0.0;
  v_prev_ = v;
  started_speed_ = true;
  const double v_target = planned_speed(y[core::kDistance] + v * tau);
  const double e = v_target - (v + accel * tau);
  // PI with conditional integration (anti-windup): no integration while saturated outward.
  double u = p_.kp_per_mps * e + p_.ki_per_m * integral_;
  const bool sat_hi = u >= 1.0 && e > 0, sat_lo = u <= -2.0 && e < 0;
  if (!sat_hi && !sat_lo) integral_ += e * frame;
  u = p_.kp_per_mps * e + p_.ki_per_m * integral_;
  core::DriverInput cmd;
  cmd.steer_wheel_rad = steer;
  // The driver uses at most k_μ of the friction for driving: what a curve takes laterally is not
  // available to accelerate (friction circle), so h > 0 is capped at the share of the motors'
  // envelope force that the remaining longitudinal friction (plus rolling resistance) allows.
  // Braking is not capped: slowing down when too fast is what a driver does (anti-lock keeps
  // the wheels turning).
  const double g_mu = p_.k_mu * here.mu * core::kGravity_mps2;
  const double a_lat = v * v * std::fabs(here.curvature_per_m);
  const double a_long =
      std::sqrt(std::max(g_mu * g_mu - a_lat * a_lat, 0.0)) + here.f * core::kGravity_mps2;
  const core::VehicleDef& vd = m.def();
  const double omega_m = vd.gear.ratio * std::max(v, 0.1) / vd.tyre.rolling_radius_m;
  const double f_env = m.layout().n_motors * vd.gear.ratio * vd.gear.efficiency *
                       core::motor_torque_limit_nm(vd.motor, omega_m) / vd.tyre.rolling_radius_m;
  const double h_cap = f_env > 0 ? std::clamp(a_long * vd.mass_kg / f_env, 0.05, 1.0) : 1.0;
  cmd.h = std::clamp(u, -1.0, h_cap);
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
  out.steer_wheel_rad =
      std::clamp(out.steer_wheel_rad, last_.steer_wheel_rad - ds, last_.steer_wheel_rad + ds);
  last_ = out;
  return out;
}

}  // namespace iwdsim::driver
