// Named access to the flat state vector of a VehicleModel (docs/model.md §1, §2, §4): the only
// place outside the model that knows where each state lives. Frames: ISO 8855 body axes.
#pragma once

#include <cmath>

#include "core/vehicle_model.hpp"

namespace iwdsim::core {

/// Read-only view of one state vector `y` laid out as `layout` describes. Cheap to copy; valid
/// while the vector it points into is.
class StateView {
 public:
  StateView() = default;
  StateView(const double* y, const StateLayout& layout) : y_(y), l_(&layout) {}

  // Body (docs/model.md §1).
  double vx_mps() const { return y_[kVx]; }               ///< forward velocity, body axes [m/s]
  double vy_mps() const { return y_[kVy]; }               ///< lateral velocity, body axes [m/s]
  double yaw_rate_radps() const { return y_[kYawRate]; }  ///< r [rad/s], left positive
  double x_m() const { return y_[kX]; }                   ///< position, route frame [m]
  double y_m() const { return y_[kY]; }                   ///< position, route frame [m]
  double yaw_rad() const { return y_[kYaw]; }             ///< heading θ, route frame [rad]
  double distance_m() const { return y_[kDistance]; }  ///< signed arc length s along the route [m]
  double speed_mps() const { return std::hypot(y_[kVx], y_[kVy]); }  ///< |v| [m/s]

  // Wheels (docs/model.md §2).
  int n_wheels() const { return l_->n_wheels; }
  double wheel_omega_radps(int wheel) const { return y_[l_->wheels + wheel]; }  ///< ω_i [rad/s]

  // Cooling loop (docs/model.md §4); only when has_cooling().
  bool has_cooling() const { return l_->thermal >= 0; }
  int n_motors() const { return l_->n_motors; }
  /// T1, node 1: the pipe from the radiator to the motors [K].
  double pipe_to_motors_k() const { return y_[l_->thermal]; }
  /// T2i, node 2i: the coolant in motor i, its outlet [K].
  double motor_outlet_k(int motor) const { return y_[l_->thermal + 1 + motor]; }
  /// T3, node 3: the pipe from the motors to the radiator, the radiator's inlet [K].
  double pipe_to_radiator_k() const { return y_[l_->thermal + l_->n_motors + 1]; }
  /// T4, node 4: the radiator [K].
  double radiator_k() const { return y_[l_->thermal + l_->n_motors + 2]; }
  /// Coolant node k in the order T1, T2[0..n_motors), T3, T4 [K].
  double coolant_node_k(int k) const { return y_[l_->thermal + k]; }
  int n_coolant_nodes() const { return l_->n_motors + 3; }

  // Winding model (docs/model.md §4.2); only when has_windings().
  bool has_windings() const { return l_->winding >= 0; }
  double winding_k(int motor) const { return y_[l_->winding + 2 * motor]; }     ///< [K]
  double stator_k(int motor) const { return y_[l_->winding + 2 * motor + 1]; }  ///< [K]

  // Inverters (docs/model.md §4.3); only when has_inverters().
  bool has_inverters() const { return l_->inverter >= 0; }
  /// Cold plate of motor i's inverter [K].
  double inverter_plate_k(int motor) const { return y_[l_->inverter + motor]; }
  /// Coolant node of motor i's inverter [K].
  double inverter_coolant_k(int motor) const { return y_[l_->inverter + l_->n_motors + motor]; }

  // Battery (docs/model.md §8); only when has_battery().
  bool has_battery() const { return l_->battery >= 0; }
  double battery_soc() const { return y_[l_->battery + kSoc]; }  ///< state of charge [-]
  /// Battery integral `b` (BatteryState other than kSoc) [J].
  double battery_j(BatteryState b) const { return y_[l_->battery + b]; }

  /// Energy integral `e` (EnergyState) [J].
  double energy_j(EnergyState e) const { return y_[l_->energy + e]; }

  const double* data() const { return y_; }
  const StateLayout& layout() const { return *l_; }

 private:
  const double* y_ = nullptr;
  const StateLayout* l_ = nullptr;
};

}  // namespace iwdsim::core
