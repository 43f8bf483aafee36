// Traction battery (docs/model.md §8): terminal power to the power drawn from storage, with a
// round-trip efficiency or an internal resistance behind an open-circuit voltage; the limits of
// the terminal power over a frame, which keep the state of charge within its bounds.
#pragma once

#include "core/motor_loss.hpp"
#include "core/vehicle_params.hpp"

namespace iwdsim::core {

class StateView;
class VehicleModel;

/// One operating point of the battery.
struct BatteryPower {
  double internal_w = 0.0;  ///< power drawn from storage, P_i (negative while charging) [W]
  double loss_w = 0.0;      ///< P_i − P_t >= 0, heat in the battery [W]
};

/// Open-circuit voltage at state of charge `soc` [V]: the table, linear, clamped at its ends.
double battery_ocv_v(const BatteryDef& b, double soc);

/// Lowest open-circuit voltage over the states of charge [soc_lo, soc_hi] [V] (a piecewise-linear
/// table has it at an end or at a table point inside).
double battery_ocv_min_v(const BatteryDef& b, double soc_lo, double soc_hi);

/// Storage power for terminal power `terminal_w` (> 0 discharging) at state of charge `soc`:
/// round trip: P_i = P_t/√η_rt discharging, P_t·√η_rt charging; internal resistance: the current
/// I = (V − √(V² − 4 R P_t)) / (2 R) of the open-circuit voltage V, P_i = V I, loss I² R.
BatteryPower battery_power(const BatteryDef& b, double terminal_w, double soc);

/// dSOC/dt [1/s] for storage power `internal_w`: −P_i / capacity.
inline double battery_soc_rate_per_s(const BatteryDef& b, double internal_w) {
  return -internal_w / b.capacity_j;
}

/// The terminal power allowed over one frame [W] (docs/model.md §8, "Power limits").
struct BatteryLimits {
  double discharge_w = 0.0;  ///< most terminal power drawn (motors + auxiliary)
  double charge_w = 0.0;     ///< most terminal power fed back (regeneration), >= 0
};

/// The limits of a frame of `frame_s` that starts at state of charge `soc`: drawn, the discharge
/// limit, and no more than makes the storage give, over the whole frame, the charge it holds above
/// soc_min (at the lowest open-circuit voltage on the way down); fed back, the charge limit, 0 at
/// or above soc_max, and no more than fills the storage to a state of charge of 1 over the frame
/// (charging, |P_i| <= |P_t| in both loss models). Holding the terminal power within them keeps
/// the state of charge in [soc_min, 1] over the frame.
BatteryLimits battery_frame_limits(const BatteryDef& b, double soc, double frame_s);

/// The battery's factor k ∈ [0, 1] on every motor torque (docs/model.md §8, "Power limits"): 1
/// when the terminal power P_t(k) = P_aux + Σ_i (k T_i ω_i + P_loss(k T_i, ω_i)) of the motor
/// torques `torque_nm` [N·m] at rotor speeds `omega_motor_radps` [rad/s] (`n_motors` of each) is
/// within [−limits.charge_w, limits.discharge_w] at k = 1; else the largest k that keeps it
/// inside (bisection, 50 halvings; 0 when even k = 0 is outside). The one rule of the model's cut
/// (vehicle_model.cpp battery_torque_limit) and of the drivers' brake blending
/// (driver/regen_blend.hpp).
double battery_torque_factor(const VehicleDef& v, const BatteryLimits& limits, int n_motors,
                             const double* torque_nm, const double* omega_motor_radps);

/// The same factor with the drive's loss given by `loss_w(j, T, ω)` [W] for motor j (the vehicle
/// model's, which adds the winding temperature and the inverter of docs/model.md §4.3).
template <class LossW>
double battery_torque_factor(const VehicleDef& v, const BatteryLimits& limits, int n_motors,
                             const double* torque_nm, const double* omega_motor_radps,
                             LossW&& loss_w) {
  auto terminal_w = [&](double k) {
    double p = v.battery.auxiliary_power_w;
    for (int i = 0; i < n_motors; ++i)
      p += motor_electrical_power_w(k * torque_nm[i], omega_motor_radps[i],
                                    loss_w(i, k * torque_nm[i], omega_motor_radps[i]));
    return p;
  };
  const double p_full = terminal_w(1.0);
  const double hi = limits.discharge_w, lo = -limits.charge_w;
  if (!(p_full > hi || p_full < lo)) return 1.0;
  // Bisection on k (the terminal power is monotonic in k on either side): 50 halvings, the last
  // k inside the limit.
  const double target = p_full > hi ? hi : lo;
  const bool over = p_full > hi;
  double k_in = 0.0, k_out = 1.0;
  if (over ? terminal_w(0.0) > hi : terminal_w(0.0) < lo) k_out = 0.0;
  for (int it = 0; it < 50 && k_out > 0.0; ++it) {
    const double k = 0.5 * (k_in + k_out);
    const double p = terminal_w(k);
    ((over ? p > target : p < target) ? k_out : k_in) = k;
  }
  return k_in;
}

/// Terminal power the battery must give even when every motor torque is 0 [W]: the auxiliary
/// load and the drive's losses at zero torque at the wheel speeds of `y`
/// (VehicleModel::drive_loss_w: the copper share at the winding temperature, the inverter), which
/// the vehicle's battery power limits cannot scale away.
double battery_idle_demand_w(const VehicleModel& m, const StateView& y);

}  // namespace iwdsim::core
