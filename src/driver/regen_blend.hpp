// Brake blending (docs/model.md §8, "Regeneration within what the battery accepts"): the
// friction brakes take over, in the same frame, the regenerative braking the battery cannot take.
#pragma once

#include "core/driver.hpp"

namespace iwdsim::driver {

/// The pedals `foot` asked for, with the regeneration kept within what the battery accepts over
/// the frame that starts at `obs`: when h < 0 and the vehicle has a battery, the motor torques of
/// h at the frame start's wheel speeds (without the slip limiter, thermally derated as the model
/// derates them) get the battery's factor k (core::battery_torque_factor, the model's own rule,
/// with the limits of core::battery_frame_limits: the charge power limit, none at or above
/// soc_max, the auxiliary load and the drive's losses counted as the model counts them,
/// VehicleModel::drive_loss_w: copper at the winding temperature, the inverter); h becomes k h, and
/// the friction brakes add the wheel torque (1 − k) h took away, as a share of their torque at full
/// demand there (brake capped at 1). Otherwise `foot` unchanged (a vehicle without a battery,
/// driving, or k = 1).
core::DriverInput blend_regeneration(const core::Observation& obs, const core::DriverInput& foot);

/// The motor torque the drivers plan with at control h and wheel speed `omega_wheel_radps`
/// [N·m]: the model's envelope (core::motor_torque_nm) at the frame's bus voltage as the model
/// scales it (VehicleModel::bus_voltage_ratio with the frame's held sag,
/// core::frame_battery_sag_v; docs/motors.md, "Voltage"), before the slip limiter, the derating
/// and the battery's factor.
double planned_motor_torque_nm(const core::Observation& obs, double h, double omega_wheel_radps);

}  // namespace iwdsim::driver
