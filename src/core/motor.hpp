// Traction motor torque envelope, paper eq. (2) with the ω_max ramp of docs/model.md §2.1, and
// the reduction gear with efficiency in the direction of power flow (docs/model.md §2).
#pragma once

#include <cmath>

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Smooth sign of x with width eps: x/√(x² + eps²) ∈ (−1, 1), C∞, cheaper than tanh(x/eps).
inline double smooth_sign(double x, double eps) {
  return x / std::sqrt(x * x + eps * eps);
}

/// Largest torque magnitude the motor can give at rotor speed |ω_m| [N·m] (eq. (2) with h = 1):
/// M_max below the corner speed N_max/M_max, N_max/|ω| above it, ramping linearly to 0 over the
/// last `cutoff_ramp_fraction` of ω_max (continuous, so that an adaptive integrator does not
/// crawl).
inline double motor_torque_limit_nm(const MotorDef& m, double omega_motor_radps) {
  const double w = std::fabs(omega_motor_radps);
  const double corner = m.max_power_w / m.max_torque_nm;
  double t = w < corner ? m.max_torque_nm : m.max_power_w / w;
  const double ramp_start = m.max_speed_radps * (1.0 - m.cutoff_ramp_fraction);
  if (w >= m.max_speed_radps) return 0.0;
  if (w > ramp_start) t *= (m.max_speed_radps - w) / (m.max_speed_radps - ramp_start);
  return t;
}

/// Motor shaft torque for control h ∈ [−1, 1] [N·m]. h > 0 drives forward; h < 0 brakes
/// regeneratively against the direction of rotation with the same envelope, its sign smoothed
/// over `regen_omega_eps_radps` of wheel speed so that it fades to 0 at standstill instead of
/// driving the vehicle backwards.
inline double motor_torque_nm(const MotorDef& m, double gear_ratio, double h,
                              double omega_wheel_radps) {
  const double limit = motor_torque_limit_nm(m, gear_ratio * omega_wheel_radps);
  if (h >= 0.0) return h * limit;
  return h * limit * smooth_sign(omega_wheel_radps, m.regen_omega_eps_radps);
}

/// Width of the smoothing of the direction of power flow through the gear near standstill [rad/s
/// of wheel speed]: a hard switch between η and 1/η at ω = 0 makes the right-hand side jump, and a
/// vehicle held still on a grade by its motors then chatters across it at ever smaller steps.
inline constexpr double kGearFlowOmegaEps_radps = 0.1;

/// Torque at the wheel from motor torque through the gear [N·m]: i_g·η·M when the motor drives
/// the wheel (power M·ω ≥ 0), i_g·M/η when the wheel drives the motor (regeneration). Within
/// kGearFlowOmegaEps_radps of standstill the exponent of η goes smoothly (C¹) from +1 to −1, so
/// the torque is continuous through ω = 0 and the gear loss stays >= 0; outside it is exact.
inline double wheel_torque_nm(const GearDef& g, double motor_torque_nm, double omega_wheel_radps) {
  const double x = omega_wheel_radps / kGearFlowOmegaEps_radps;
  const double dir = motor_torque_nm >= 0.0 ? 1.0 : -1.0;
  double factor;
  if (x >= 1.0 || x <= -1.0) {
    factor = (x > 0.0) == (dir > 0.0) ? g.efficiency : 1.0 / g.efficiency;
  } else {
    factor = std::pow(g.efficiency, dir * 0.5 * x * (3.0 - x * x));
  }
  return g.ratio * motor_torque_nm * factor;
}

}  // namespace iwdsim::core
