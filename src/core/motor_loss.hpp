// Motor losses, the heat for the cooling loop (docs/model.md §2.3): five-term formula or a loss
// map.
#pragma once

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Loss split for the optional winding model (docs/model.md §4.2): copper loss heats the winding,
/// the rest (iron, windage, fixed, inverter) the stator.
struct MotorLoss {
  double total_w = 0.0;
  double copper_w = 0.0;
  /// The share of total_w the five-term formula calls inverter loss, a·P_0 + k_p |T ω| [W]; 0
  /// for a map. With the separate inverter model (docs/model.md §4.3) the drive drops it.
  double inverter_w = 0.0;
};

/// Losses of motor `m` at shaft torque T [N·m] and rotor speed ω [rad/s]:
/// P = k_c T² + k_i |ω|^1.5 + k_w |ω|³ + a·P_0 + k_p |T ω|, where a = min(1, |ω|/1 rad/s + |T|/1
/// N·m) makes the fixed loss vanish when the drive is idle at standstill (P_loss = 0 there). With a
/// loss map, the map value (bilinear in |T|, |ω|, clamped at the edges). With an efficiency map
/// (docs/model.md §2.4), η at the output-power fraction |T ω| / max_power (linear, clamped):
/// |T ω| (1/η − 1) motoring, |T ω| (1 − η) generating. Copper share of a map: k_c T² capped at
/// the total.
MotorLoss motor_loss(const MotorDef& m, double torque_nm, double omega_radps);

/// Electrical power drawn by the motor [W] (negative when generating): P_el = T ω + P_loss.
inline double motor_electrical_power_w(double torque_nm, double omega_radps, double loss_w) {
  return torque_nm * omega_radps + loss_w;
}

}  // namespace iwdsim::core
