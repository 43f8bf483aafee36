// Steering torque from the tyres' aligning moments, for force feedback (docs/model.md §1.3):
// trail (mechanical + pneumatic) × lateral force + patch turning moment, through the steering law.
#include "core/steering_torque.hpp"

#include <algorithm>
#include <cmath>

#include "core/steering.hpp"
#include "core/tyre.hpp"

namespace iwdsim::core {

double saturation_slip(const SteeringFeelDef& def, const TyreDef& tyre) {
  if (def.saturation_slip > 0.0) return def.saturation_slip;
  // φ'(0) is the slip curve's φ(σ)/σ at σ = 0: 1/sigma0 (exponential), B·C (magic formula).
  return 3.0 / slip_curve_over_slip(tyre, 0.0);
}

double pneumatic_trail_m(const SteeringFeelDef& def, double sigma_sat, double slip) {
  return def.pneumatic_trail_m * std::max(0.0, 1.0 - slip / sigma_sat);
}

SteeringTorque steering_torque(const SteeringFeelDef& def, const VehicleModel& model,
                               double steer_wheel_rad, const Outputs& out) {
  SteeringTorque st;
  const double sigma_sat = saturation_slip(def, model.def().tyre);
  const auto rates = steer_angle_rates(model.steering(), steer_wheel_rad);
  const auto& wheels = model.wheels();
  double sum = 0.0;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const WheelInfo& w = wheels[i];
    const AxleSteer& a = rates[static_cast<std::size_t>(w.axle)];
    const double rate = w.left ? a.left_rad : a.right_rad;
    if (rate == 0.0) continue;  // unsteered, on the pole or at the limit
    const WheelOutputs& o = out.wheel[i];
    // F_y acts t_m + t_p behind the steering axis: moment −t F_y about the vertical; the patch
    // resists its rotation with M_c, so the road puts −M_c on the wheel.
    const double trail = def.mechanical_trail_m + pneumatic_trail_m(def, sigma_sat, o.slip);
    st.kingpin_nm[i] = -trail * o.fy_n - o.turning_moment_nm;
    st.rate[i] = rate;
    sum += rate * st.kingpin_nm[i];
  }
  // Virtual work through a lossless linkage: M_sw dδ_sw = Σ M_k,i dδ_i; the assist carries its
  // share of it.
  st.steering_wheel_nm = (1.0 - def.assist) * sum;
  return st;
}

double steering_torque_nm(const SteeringFeelDef& def, const VehicleModel& model,
                          double steer_wheel_rad, const Outputs& out) {
  return steering_torque(def, model, steer_wheel_rad, out).steering_wheel_nm;
}

double steering_torque_nm(const SteeringFeelDef& def, const VehicleModel& model,
                          const FrameInputs& fi, const Outputs& out) {
  return steering_torque_nm(def, model, fi.driver.steer_wheel_rad, out);
}

}  // namespace iwdsim::core
