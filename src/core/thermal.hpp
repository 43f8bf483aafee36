// The motor's thermal network beyond the coolant loop (docs/model.md §4.2–§4.3): copper loss
// rising with the winding temperature, the inverter's losses, and thermal derating of the torque
// limit.
#pragma once

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Inferred zero-resistance temperature of annealed copper [°C below 0]: R(T) ∝ 234.5 + T
/// (IEEE Std 112; IEC 60034-1 rounds it to 235).
inline constexpr double kCopperInferredZeroC = 234.5;

/// R(T_w)/R(T_ref) = (234.5 + T_w)/(234.5 + T_ref) of the copper share, at winding temperature
/// T_w [°C]; 1 when the loss model's copper_temperature_coefficient is off.
inline double copper_resistance_factor(const MotorLossDef& d, double winding_c) {
  if (!d.copper_temperature_coefficient) return 1.0;
  return (kCopperInferredZeroC + winding_c) / (kCopperInferredZeroC + d.copper_reference_c);
}

/// Inverter loss [W] at motor torque T [N·m] and DC bus voltage V_dc [V]: with I = |T|/k_t [A],
/// a·I + b·I² (conduction) + k_sw·V_dc·I (switching). Zero at zero torque; a stall has it.
inline double inverter_loss_w(const InverterDef& d, double torque_nm, double dc_voltage_v) {
  const double i = (torque_nm < 0.0 ? -torque_nm : torque_nm) / d.torque_constant_nmpa;
  return (d.conduction_v + d.conduction_ohm * i + d.switching_factor * dc_voltage_v) * i;
}

/// The same at the fixed key V_dc = inverter.dc_voltage_v (a vehicle without a battery voltage).
inline double inverter_loss_w(const InverterDef& d, double torque_nm) {
  return inverter_loss_w(d, torque_nm, d.dc_voltage_v);
}

/// Whether the vehicle's separate inverter model is on: an `inverter` section, and a loss model
/// that does not already hold the inverter (MotorLossDef::map_includes_inverter).
inline bool inverter_model_on(const VehicleDef& v) {
  return v.inverter.present && !v.motor.loss.map_includes_inverter;
}

/// Thermal derating factor of the torque limit at winding temperature T_w [°C], in [0, 1]:
/// 1 up to derate_start_c, falling linearly to 0 at winding_limit_c (continuous, kinks at both
/// ends), as motor controllers derate.
inline double derate_factor(const CoolingDef& c, double winding_c) {
  if (winding_c <= c.derate_start_c) return 1.0;
  if (winding_c >= c.winding_limit_c) return 0.0;
  return (c.winding_limit_c - winding_c) / (c.winding_limit_c - c.derate_start_c);
}

}  // namespace iwdsim::core
