// Trace-following driver (docs/model.md §7.1).
#include "driver/trace_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "core/motor.hpp"
#include "core/units.hpp"
#include "driver/regen_blend.hpp"

namespace iwdsim::driver {

using core::Range;

const core::ParamTable<TraceDriverParams>& trace_driver_params() {
  using D = TraceDriverParams;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "preview_s", .unit = "s", .member = &D::preview_s, .range = Range::closed(0.0, 2.0),
       .doc = "how far ahead on the trace the driver aims (speed and acceleration at t + preview)"},
      {.key = "speed_gain_per_s", .unit = "1/s", .member = &D::speed_gain_per_s,
       .range = Range::closed(0.0, 20.0), .doc = "acceleration asked per m/s of speed error"},
      {.key = "integral_gain_per_s2", .unit = "1/s²", .member = &D::integral_gain_per_s2,
       .range = Range::closed(0.0, 20.0), .doc = "integral action per m/s of error and second"},
      {.key = "integral_limit_mps2", .unit = "m/s²", .member = &D::integral_limit_mps2,
       .range = Range::closed(0.0, 5.0), .doc = "largest acceleration the integral may add"},
      {.key = "brake_gain", .unit = "-", .member = &D::brake_gain, .range = Range::closed(0.0, 5.0),
       .doc = "friction brake per unit of force demand beyond full regeneration"},
      {.key = "pedal_rate_per_s", .unit = "1/s", .member = &D::pedal_rate_per_s,
       .range = Range::open_closed(0.0, 100.0), .doc = "fastest change of h and of brake"},
      {.key = "hold_brake", .unit = "-", .member = &D::hold_brake, .range = Range::closed(0.0, 1.0),
       .doc = "friction brake held while the trace stands still"},
  };
  // clang-format on
  return t;
}

std::vector<std::string> validate(const TraceDriverParams& p) {
  return core::to_strings(core::check_fields(trace_driver_params(), p, "driver"));
}

std::vector<core::ParamInfo> trace_driver_param_list() {
  std::vector<core::ParamInfo> rows;
  core::list_fields(trace_driver_params(), TraceDriverParams{}, "driver", rows);
  return rows;
}

TraceDriver::TraceDriver(TraceDriverParams p, std::shared_ptr<const core::Trace> trace)
    : p_(p), trace_(std::move(trace)) {
  core::require_valid("trace driver", validate(p_));
  if (!trace_) throw std::invalid_argument("TraceDriver: no trace");
}

std::vector<std::string> TraceDriver::channel_names() const {
  return {kTraceSpeedColumn, kTargetSpeedColumn, kBandLowColumn, kBandHighColumn};
}

void TraceDriver::channels(double* out) const {
  out[0] = core::mps_to_kmh(trace_mps_);
  out[1] = core::mps_to_kmh(target_mps_);
  out[2] = core::mps_to_kmh(band_lo_mps_);
  out[3] = core::mps_to_kmh(band_hi_mps_);
}

core::DriverInput TraceDriver::command(const core::Observation& obs) {
  const core::VehicleModel& m = *obs.model;
  const core::VehicleDef& vd = m.def();
  const double t = obs.t_s, dt = obs.frame_s;
  const double v = obs.state.vx_mps();  // signed forward speed: rolling back is not speed
  // What the driver sees: the trace now (and its band, for the record only), and the target
  // at the end of the preview, the farthest the driver looks.
  trace_mps_ = trace_->speed_at(t);
  std::tie(band_lo_mps_, band_hi_mps_) = core::speed_band_mps(*trace_, t);
  const double tp = t + p_.preview_s;
  target_mps_ = trace_->speed_at(tp);
  const double a_ref = trace_->accel_at(tp);

  // The trace stands still and so does the vehicle: foot on the brake, nothing integrated.
  constexpr double kStill_mps = 1e-3, kStopped_mps = 0.5;
  if (target_mps_ < kStill_mps && a_ref <= 0.0 && v < kStopped_mps) {
    integral_mps2_ = 0.0;
    core::DriverInput cmd{0.0, 0.0, p_.hold_brake};
    const double dp = p_.pedal_rate_per_s * dt;
    cmd.motor_command =
        std::clamp(cmd.motor_command, last_.motor_command - dp, last_.motor_command + dp);
    cmd.brake = std::clamp(cmd.brake, last_.brake - dp, last_.brake + dp);
    last_ = cmd;
    return cmd;
  }

  // Feed-forward: the force that holds the vehicle on the trace where it is (docs/model.md
  // §7.1): inertia of body and wheels, drag at the target speed, rolling and grade of the road
  // under the vehicle.
  const double r_w = vd.tyre.rolling_radius_m;
  const double m_eff = vd.mass_kg + m.layout().n_wheels * m.wheel_inertia_kgm2() / (r_w * r_w);
  const core::RoadPoint road = obs.route->at(obs.state.distance_m());
  const double sec = std::sqrt(1.0 + road.grade * road.grade);
  const double cos_a = 1.0 / sec, sin_a = road.grade / sec;
  const double weight = vd.mass_kg * core::kGravity_mps2;
  const double f_res =
      0.5 * vd.aero.air_density_kgpm3 * vd.aero.cda_m2 * target_mps_ * target_mps_ +
      road.f * weight * cos_a + weight * sin_a;
  // Feedback: PI on the speed error.
  const double e = target_mps_ - v;
  const double a_cmd = a_ref + p_.speed_gain_per_s * e + integral_mps2_;
  const double f_need = m_eff * a_cmd + f_res;

  // What the controls can give: the motors' envelope force driving and regenerating at this
  // wheel speed (η driving, 1/η regenerating, regeneration fading near standstill; docs/model.md
  // §2.1), and the friction brakes' full force.
  const double omega_w = std::max(v, 0.1) / r_w;
  const auto wheel_force = [&](double h) {  // at the frame's bus voltage, as the model scales it
    const double t_motor = planned_motor_torque_nm(obs, h, omega_w);
    return m.layout().n_motors * core::wheel_torque_nm(vd.gear, t_motor, omega_w) / r_w;
  };
  const double f_env = wheel_force(1.0), f_regen = -wheel_force(-1.0);
  double f_brake = 0.0;
  for (const core::WheelInfo& w : m.wheels()) f_brake += w.brake_max_nm / r_w;
  core::DriverInput cmd;
  if (f_need >= 0.0) {
    cmd.motor_command = f_env > 0 ? std::min(f_need / f_env, 1.0) : 1.0;  // 0 at ω_max: ask all
  } else if (f_need >= -f_regen) {
    cmd.motor_command = f_regen > 0 ? std::max(f_need / f_regen, -1.0) : 0.0;
  } else {
    cmd.motor_command = -1.0;
    cmd.brake =
        f_brake > 0 ? std::clamp(p_.brake_gain * (-f_need - f_regen) / f_brake, 0.0, 1.0) : 0.0;
  }
  const double dp = p_.pedal_rate_per_s * dt;
  cmd.motor_command =
      std::clamp(cmd.motor_command, last_.motor_command - dp, last_.motor_command + dp);
  cmd.brake = std::clamp(cmd.brake, last_.brake - dp, last_.brake + dp);
  // Integral action, not wound up: it does not grow against a control at its end (full drive
  // asked for more speed, full brake for less).
  const bool saturated = (e > 0.0 && cmd.motor_command >= 1.0) || (e < 0.0 && cmd.brake >= 1.0);
  if (!saturated)
    integral_mps2_ = std::clamp(integral_mps2_ + p_.integral_gain_per_s2 * e * dt,
                                -p_.integral_limit_mps2, p_.integral_limit_mps2);
  // The pedals are the driver's; what the battery cannot take of the regeneration they ask goes
  // to the friction brakes in this frame (docs/model.md §8).
  last_ = cmd;
  return blend_regeneration(obs, cmd);
}

}  // namespace iwdsim::driver
