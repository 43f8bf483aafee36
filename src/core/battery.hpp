// Traction battery (docs/model.md §8): terminal power to the power drawn from storage, with a
// round-trip efficiency or an internal resistance behind an open-circuit voltage.
#pragma once

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// One operating point of the battery.
struct BatteryPower {
  double internal_w = 0.0;  ///< power drawn from storage, P_i (negative while charging) [W]
  double loss_w = 0.0;      ///< P_i − P_t >= 0, heat in the battery [W]
};

/// Open-circuit voltage at state of charge `soc` [V]: the table, linear, clamped at its ends.
double battery_ocv_v(const BatteryDef& b, double soc);

/// Storage power for terminal power `terminal_w` (> 0 discharging) at state of charge `soc`:
/// round trip: P_i = P_t/√η_rt discharging, P_t·√η_rt charging; internal resistance: the current
/// I = (V − √(V² − 4 R P_t)) / (2 R) of the open-circuit voltage V, P_i = V I, loss I² R.
BatteryPower battery_power(const BatteryDef& b, double terminal_w, double soc);

/// dSOC/dt [1/s] for storage power `internal_w`: −P_i / capacity.
inline double battery_soc_rate_per_s(const BatteryDef& b, double internal_w) {
  return -internal_w / b.capacity_j;
}

}  // namespace iwdsim::core
