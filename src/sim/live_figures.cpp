// The live figures of a run (sim/live_figures.hpp).
#include "sim/live_figures.hpp"

#include <cmath>

#include "core/motor.hpp"
#include "core/steering_torque.hpp"
#include "core/units.hpp"
#include "sim/session.hpp"

namespace iwdsim::sim {

namespace {

void add_motors(const Session& session, LiveFigures& f) {
  const core::VehicleModel& model = session.model();
  const core::Outputs& out = session.outputs();
  for (std::size_t i = 0; i < model.wheels().size(); ++i) {
    const core::WheelInfo& wi = model.wheels()[i];
    if (wi.motor < 0) continue;
    const core::WheelOutputs& wo = out.wheel[i];
    LiveFigures::Motor m;
    m.wheel = wi.name;
    m.torque_nm = wo.motor_torque_nm;
    m.torque_limit_nm = core::motor_torque_limit_nm(model.def().motor, wo.motor_speed_radps);
    m.power_kw = wo.motor_torque_nm * wo.motor_speed_radps / 1e3;
    m.speed_rpm = core::radps_to_rpm(wo.motor_speed_radps);
    m.motor_command = wo.h;
    m.mu = wo.mu;
    m.friction_use = wo.fz_n > 0 ? std::hypot(wo.fx_n, wo.fy_n) / (wo.mu * wo.fz_n) : 0.0;
    f.motors.push_back(m);
  }
}

void add_cooling(const Session& session, LiveFigures& f) {
  const core::StateView y = session.state();
  f.cooling = y.has_cooling();
  if (!f.cooling) return;
  f.motor_inlet_c = core::k_to_c(y.pipe_to_motors_k());
  for (int k = 0; k < y.n_motors(); ++k)
    f.motor_outlet_c.push_back(core::k_to_c(y.motor_outlet_k(k)));
  f.radiator_inlet_c = core::k_to_c(y.pipe_to_radiator_k());
  f.radiator_c = core::k_to_c(y.radiator_k());
  f.ambient_c = session.scenario().environment.ambient_c;
  f.outlet_limit_c = session.statistics().config().target_outlet_c;
}

}  // namespace

double steering_torque_nm(const Session& session) {
  const core::VehicleModel& model = session.model();
  return core::steering_torque_nm(model.def().steering_feel, model,
                                  session.last_input().steer_wheel_rad, session.outputs());
}

LiveFigures live_figures(const Session& session) {
  const core::StateView y = session.state();
  const core::VehicleDef& def = session.model().def();
  LiveFigures f;
  f.time_s = session.time_s();
  f.x_m = y.x_m();
  f.y_m = y.y_m();
  f.yaw_rad = y.yaw_rad();
  f.speed_mps = y.speed_mps();
  f.distance_m = y.distance_m();
  f.average_speed_mps = session.statistics().running_average_mps();
  f.top_speed_mps = def.motor.max_speed_radps / def.gear.ratio * def.tyre.rolling_radius_m;
  f.energy_per_km_kwh =
      y.distance_m() > 1.0 ? (y.energy_j(core::kEMotorElec) / 3.6e6) / (y.distance_m() / 1e3) : 0.0;
  const core::DriverInput& in = session.last_input();
  f.motor_command = in.motor_command;
  f.brake = in.brake;
  f.steer_wheel_rad = in.steer_wheel_rad;
  f.steering_torque_nm = steering_torque_nm(session);
  add_motors(session, f);
  add_cooling(session, f);
  return f;
}

}  // namespace iwdsim::sim
