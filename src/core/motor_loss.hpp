// Motor losses, the heat for the cooling loop (docs/model.md §2.3): five-term formula or a loss
// map.
#pragma once

#include <vector>

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Loss split for the optional winding model (docs/model.md §4.2): copper loss heats the winding,
/// the rest (iron, windage, fixed, inverter) the stator.
struct MotorLoss {
  double total_w = 0.0;
  double copper_w = 0.0;
};

/// Losses of motor `m` at shaft torque T [N·m] and rotor speed ω [rad/s]:
/// P = k_c T² + k_i |ω|^1.5 + k_w |ω|³ + a·P_0 + k_p |T ω|, where a = min(1, |ω|/1 rad/s + |T|/1
/// N·m) makes the fixed loss vanish when the drive is idle at standstill (P_loss = 0 there). With a
/// loss map, the map value (bilinear in |T|, |ω|, clamped at the edges). With an efficiency map
/// (docs/model.md §2.4), η at the output-power fraction |T ω| / max_power (linear, clamped):
/// |T ω| (1/η − 1) motoring, |T ω| (1 − η) generating. Copper share of a map: k_c T² capped at
/// the total. With a datasheet's loss grid (docs/motors.md, "The map"): bilinear in (|ω|, T
/// with the sign of T·ω), clamped at the edges; its copper share grid_copper_w the same way, or
/// k_c T², capped at the total; both at copper_reference_c.
MotorLoss motor_loss(const MotorDef& m, double torque_nm, double omega_radps);

/// Turns a datasheet's efficiency grid into losses, once, at load (docs/motors.md,
/// "Efficiencies"): `cells` (η, row-major [speed][torque], speeds >= 0 strictly increasing,
/// torques strictly increasing) become |T ω| (1/η − 1) where T ω > 0 (motoring) and
/// |T ω| (1 − η) where T ω < 0 (generating). Then the stall rule: the 0 N·m column's cells are
/// placeholders and take, at the same speed, the losses of the lowest nonzero-torque column of
/// the same sign, so a zero column with columns on both sides stands twice in the result (once
/// for each sign: `torque_nm` gets a second 0); and the 0 rpm row's cells take the losses of the
/// lowest nonzero-speed row at the same torque. `copper` (losses [W] of the input's shape, or
/// empty) gets the same columns; its cells are data and keep their values.
void efficiency_grid_to_losses(const std::vector<double>& speed_radps,
                               std::vector<double>& torque_nm, std::vector<double>& cells,
                               std::vector<double>& copper);

/// Electrical power drawn by the motor [W] (negative when generating): P_el = T ω + P_loss.
inline double motor_electrical_power_w(double torque_nm, double omega_radps, double loss_w) {
  return torque_nm * omega_radps + loss_w;
}

}  // namespace iwdsim::core
