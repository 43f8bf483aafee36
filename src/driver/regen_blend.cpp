// Brake blending (docs/model.md §8, "Regeneration within what the battery accepts").
#include "driver/regen_blend.hpp"

#include <algorithm>
#include <array>

#include "core/battery.hpp"
#include "core/motor.hpp"
#include "core/vehicle_model.hpp"

namespace iwdsim::driver {

double planned_motor_torque_nm(const core::Observation& obs, double h, double omega_wheel_radps) {
  const core::VehicleModel& m = *obs.model;
  const double v_ratio = m.bus_voltage_ratio(obs.state.data(), core::frame_battery_sag_v(obs));
  return core::motor_torque_nm(m.def().motor, m.def().gear.ratio, h, omega_wheel_radps, v_ratio);
}

core::DriverInput blend_regeneration(const core::Observation& obs, const core::DriverInput& foot) {
  const core::VehicleModel& m = *obs.model;
  const core::StateView& y = obs.state;
  if (!y.has_battery() || !(foot.motor_command < 0.0)) return foot;
  const core::VehicleDef& d = m.def();
  const double h = std::max(foot.motor_command, -1.0);  // as the model clamps it
  // The frame's bus voltage as the model holds it: the envelope's V_bus/V_data and the
  // inverter's V_dc (docs/model.md §4.3).
  const double sag_v = core::frame_battery_sag_v(obs);
  const double v_ratio = m.bus_voltage_ratio(y.data(), sag_v);
  // The motors' torques at h and the wheel torques they give, at the frame start's wheel speeds.
  // Thermally derated as the model derates them (docs/model.md §4.3).
  std::array<double, core::kMaxWheels> t_motor{}, w_motor{}, omega_wheel{};
  std::array<int, core::kMaxWheels> motor_of{};
  const std::vector<core::WheelInfo>& wheels = m.wheels();
  int n = 0;
  for (std::size_t i = 0; i < wheels.size(); ++i)
    if (wheels[i].motor >= 0) {
      const double omega = y.wheel_omega_radps(static_cast<int>(i));
      t_motor[n] = core::motor_torque_nm(d.motor, d.gear.ratio, h, omega, v_ratio);
      const double derate = m.motor_derate(y.data(), wheels[i].motor);
      if (derate != 1.0) t_motor[n] *= derate;
      motor_of[n] = wheels[i].motor;
      w_motor[n] = d.gear.ratio * omega;
      omega_wheel[n++] = omega;
    }
  const core::BatteryLimits limits =
      core::battery_frame_limits(d.battery, y.battery_soc(), obs.frame_s);
  // The model's drive loss (copper at the winding temperature, the inverter): the limit planned
  // is the one the model enforces.
  const double k = core::battery_torque_factor(
      d, limits, n, t_motor.data(), w_motor.data(), [&](int j, double t, double w_m) {
        return m.drive_loss_w(y.data(), motor_of[j], t, w_m, sag_v);
      });
  if (k >= 1.0) return foot;
  // Wheel torque the factor takes away (> 0 while rolling forward: less braking) [N·m], and what
  // the friction brakes give at full demand at these wheel speeds (docs/model.md §2) [N·m].
  double lost_nm = 0.0;
  for (int j = 0; j < n; ++j)
    lost_nm += core::wheel_torque_nm(d.gear, k * t_motor[j], omega_wheel[j]) -
               core::wheel_torque_nm(d.gear, t_motor[j], omega_wheel[j]);
  double brake_full_nm = 0.0;
  for (std::size_t i = 0; i < wheels.size(); ++i)
    brake_full_nm +=
        wheels[i].brake_max_nm *
        core::smooth_sign(y.wheel_omega_radps(static_cast<int>(i)), d.motor.regen_omega_eps_radps);
  core::DriverInput out = foot;
  out.motor_command = k * h;
  if (lost_nm * brake_full_nm > 0.0)
    out.brake = std::clamp(foot.brake + lost_nm / brake_full_nm, 0.0, 1.0);
  return out;
}

}  // namespace iwdsim::driver
