// Steering torque from the tyres' aligning moments, for force feedback (docs/model.md §1.3):
// trail (mechanical + pneumatic) × lateral force + patch turning moment, through the steering law.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/vehicle_model.hpp"
#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// σ_sat for this tyre: def.saturation_slip if > 0, else 3/φ'(0) of the tyre's slip curve [-].
double saturation_slip(const SteeringFeelDef& def, const TyreDef& tyre);

/// Pneumatic trail t_p = t_p0 · max(0, 1 − σ/σ_sat) at combined slip σ [m].
double pneumatic_trail_m(const SteeringFeelDef& def, double sigma_sat, double slip);

/// The torque and its parts. Moments about the vertical, positive turning left (ISO 8855).
struct SteeringTorque {
  /// M_sw, the torque the tyres put on the steering wheel after the assist [N·m]; positive turns
  /// it left. Self-aligning: opposite to the steer angle in a normal turn. The driver holds
  /// −M_sw.
  double steering_wheel_nm = 0.0;
  /// M_k,i = −(t_m + t_p(σ_i)) F_y,i − M_c,i, the moment the road puts on road wheel i about
  /// its steering axis [N·m] (0 for wheels that do not steer).
  std::array<double, kMaxWheels> kingpin_nm{};
  /// dδ_i/dδ_sw of wheel i from the steering law, exact [-] (0 for wheels that do not steer).
  std::array<double, kMaxWheels> rate{};
};

/// M_sw = (1 − assist) Σ_i (dδ_i/dδ_sw) M_k,i over every wheel, from the outputs `out` that the
/// model evaluated with steering-wheel angle `steer_wheel_rad` (docs/model.md §1.3).
SteeringTorque steering_torque(const SteeringFeelDef& def, const VehicleModel& model,
                               double steer_wheel_rad, const Outputs& out);

/// M_sw [N·m] of `steering_torque`.
double steering_torque_nm(const SteeringFeelDef& def, const VehicleModel& model,
                          double steer_wheel_rad, const Outputs& out);
/// The same with the steering-wheel angle of the frame's inputs that `out` was evaluated with.
double steering_torque_nm(const SteeringFeelDef& def, const VehicleModel& model,
                          const FrameInputs& fi, const Outputs& out);

}  // namespace iwdsim::core
