// Vehicle definitions: the paper's 8x8 (Table 1, SPEC §9) and cross-field validation.
#include "core/vehicle_params.hpp"

#include <cmath>
#include <string>

namespace iwdsim::core {

VehicleDef paper_8x8() {
  VehicleDef v;
  v.name = "paper-8x8";
  const double x[4] = {4.625, 3.083, 1.542, 0.0};
  for (int i = 0; i < 4; ++i) {
    AxleDef a;
    a.x_from_rear_m = x[i];
    a.steered = i < 2;
    v.axles.push_back(a);
  }
  return v;
}

std::vector<std::string> validate(const VehicleDef& v) {
  std::vector<std::string> p;
  if (v.axles.size() < 2 || v.axles.size() > 6) p.push_back("a vehicle needs 2 to 6 axles");
  bool any_steered = false, any_unsteered = false, any_driven = false;
  for (std::size_t i = 0; i < v.axles.size(); ++i) {
    any_steered = any_steered || v.axles[i].steered;
    any_unsteered = any_unsteered || !v.axles[i].steered;
    any_driven = any_driven || v.axles[i].driven;
    if (i > 0 && !(v.axles[i].x_from_rear_m < v.axles[i - 1].x_from_rear_m))
      p.push_back("axles must be listed front to rear with strictly decreasing x_from_rear_m");
  }
  if (!any_steered) p.push_back("at least one axle must be steered");
  if (!any_unsteered && !v.steering.pole_given)
    p.push_back(
        "with every axle steered the steering pole must be given (steering.pole_x_from_rear_m)");
  if (!any_driven) p.push_back("at least one axle must be driven");
  const MotorDef& m = v.motor;
  if (!(m.max_speed_radps > m.max_power_w / m.max_torque_nm))
    p.push_back("motor.max_speed must exceed the corner speed max_power / max_torque");
  const auto& lm = m.loss;
  if (!lm.map_loss_w.empty() || !lm.map_speed_radps.empty() || !lm.map_torque_nm.empty()) {
    if (lm.map_torque_nm.size() < 2 || lm.map_speed_radps.size() < 2 ||
        lm.map_loss_w.size() != lm.map_torque_nm.size() * lm.map_speed_radps.size())
      p.push_back("the loss map needs >= 2 torques, >= 2 speeds and one loss per (torque, speed)");
  }
  return p;
}

}  // namespace iwdsim::core
