// Traction motor torque envelope, paper eq. (2) with the ω_max ramp of docs/model.md §2.1, and
// the reduction gear with efficiency in the direction of power flow (docs/model.md §2).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Smooth sign of x with width eps: x/√(x² + eps²) ∈ (−1, 1), C∞, cheaper than tanh(x/eps).
inline double smooth_sign(double x, double eps) {
  return x / std::sqrt(x * x + eps * eps);
}

/// The §2.1 ramp at the mechanical limit: 1 below the last `cutoff_ramp_fraction` of ω_max,
/// falling linearly to 0 at ω_max, 0 above.
inline double motor_speed_ramp(const MotorDef& m, double w_abs_radps) {
  if (w_abs_radps >= m.max_speed_radps) return 0.0;
  const double ramp_start = m.max_speed_radps * (1.0 - m.cutoff_ramp_fraction);
  if (w_abs_radps > ramp_start)
    return (m.max_speed_radps - w_abs_radps) / (m.max_speed_radps - ramp_start);
  return 1.0;
}

/// Whether `m` is a datasheet motor (docs/motors.md): its envelope is its peak curves.
inline bool has_datasheet_envelope(const MotorDef& m) {
  return !m.ratings.peak_motoring.empty();
}

/// Peak torque of a datasheet motor at rotor speed |ω| and bus voltage V_bus = r·V_data [N·m]
/// (docs/motors.md, "Voltage"): T(ω) = T_data(min(|ω|/r, ω_last)), the data curve's speeds
/// scaled by r (at 0.9·V_data the corner speed is 10 % lower), its last point held beyond its
/// last speed, times the §2.1 ramp to 0 at ω_max (never above the data's max speed).
inline double datasheet_torque_limit_nm(const MotorDef& m, const TorqueCurve& c, double omega_radps,
                                        double voltage_ratio) {
  const double w = std::fabs(omega_radps);
  const double ramp = motor_speed_ramp(m, w);
  if (ramp == 0.0) return 0.0;
  const double s = voltage_ratio == 1.0 ? w : std::min(w / voltage_ratio, c.speed_radps.back());
  return ramp * curve_torque_nm(c, s);
}

/// Largest torque magnitude the motor can give at rotor speed |ω_m| [N·m] (eq. (2) with h = 1):
/// M_max below the corner speed N_max/M_max, N_max/|ω| above it, ramping linearly to 0 over the
/// last `cutoff_ramp_fraction` of ω_max (continuous, so that an adaptive integrator does not
/// crawl). A datasheet motor: its peak curve (motoring, or generating when `generating`) at the
/// bus voltage `voltage_ratio`·V_data (datasheet_torque_limit_nm).
inline double motor_torque_limit_nm(const MotorDef& m, double omega_motor_radps,
                                    bool generating = false, double voltage_ratio = 1.0) {
  if (has_datasheet_envelope(m))
    return datasheet_torque_limit_nm(
        m, generating ? m.ratings.peak_generating : m.ratings.peak_motoring, omega_motor_radps,
        voltage_ratio);
  const double w = std::fabs(omega_motor_radps);
  const double corner = m.max_power_w / m.max_torque_nm;
  double t = w < corner ? m.max_torque_nm : m.max_power_w / w;
  const double ramp_start = m.max_speed_radps * (1.0 - m.cutoff_ramp_fraction);
  if (w >= m.max_speed_radps) return 0.0;
  if (w > ramp_start) t *= (m.max_speed_radps - w) / (m.max_speed_radps - ramp_start);
  return t;
}

/// Motor shaft torque for control h ∈ [−1, 1] [N·m]. h > 0 drives forward; h < 0 brakes
/// regeneratively against the direction of rotation with the same envelope (a datasheet motor:
/// its generating curve), its sign smoothed over `regen_omega_eps_radps` of wheel speed so that
/// it fades to 0 at standstill instead of driving the vehicle backwards. `voltage_ratio`:
/// V_bus/V_data for a datasheet motor (1 otherwise, and for a motor described by parameters).
inline double motor_torque_nm(const MotorDef& m, double gear_ratio, double h,
                              double omega_wheel_radps, double voltage_ratio = 1.0) {
  const double limit =
      motor_torque_limit_nm(m, gear_ratio * omega_wheel_radps, h < 0.0, voltage_ratio);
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
