// Brake blending (docs/model.md §8, "Regeneration within what the battery accepts"): the
// friction brakes take over, in the same frame, the regenerative braking the battery cannot take.
#pragma once

#include "core/driver.hpp"

namespace iwdsim::driver {

/// The pedals `foot` asked for, with the regeneration kept within what the battery accepts over
/// the frame that starts at `obs`: when h < 0 and the vehicle has a battery, the motor torques of
/// h at the frame start's wheel speeds (without the slip limiter) get the battery's factor k
/// (core::battery_torque_factor, the model's own rule, with the limits of
/// core::battery_frame_limits: the charge power limit, none at or above soc_max, the auxiliary
/// load and the motors' losses counted); h becomes k h, and the friction brakes add the wheel
/// torque (1 − k) h took away, as a share of their torque at full demand there (brake capped at
/// 1). Otherwise `foot` unchanged (a vehicle without a battery, driving, or k = 1).
core::DriverInput blend_regeneration(const core::Observation& obs, const core::DriverInput& foot);

}  // namespace iwdsim::driver
