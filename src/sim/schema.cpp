// Names of the output contract (docs/interface.md).
#include "sim/schema.hpp"

namespace iwdsim::sim::schema {

std::pair<std::string, std::string> wheel_column_parts(WheelColumn c) {
  switch (c) {
    case WheelColumn::kOmega:
      return {"omega_", "_radps"};
    case WheelColumn::kMotorTorque:
      return {"motor_torque_", "_nm"};
    case WheelColumn::kMotorSpeed:
      return {"motor_speed_", "_rpm"};
    case WheelColumn::kLoad:
      return {"fz_", "_n"};
    case WheelColumn::kForceX:
      return {"fx_", "_n"};
    case WheelColumn::kForceY:
      return {"fy_", "_n"};
    case WheelColumn::kSlip:
      return {"slip_", ""};
    case WheelColumn::kMotorLoss:
      return {"motor_loss_", "_w"};
    case WheelColumn::kCoolantOutlet:
      return {"t2_", "_c"};
    case WheelColumn::kWinding:
      return {"t_winding_", "_c"};
    case WheelColumn::kStator:
      return {"t_stator_", "_c"};
    case WheelColumn::kInverterPlate:
      return {"t_inverter_", "_c"};
    case WheelColumn::kInverterCoolant:
      return {"t_inverter_coolant_", "_c"};
  }
  return {"", ""};
}

std::string wheel_column(WheelColumn c, const std::string& wheel) {
  const auto [prefix, suffix] = wheel_column_parts(c);
  return prefix + wheel + suffix;
}

std::vector<std::string> timeseries_columns(const core::VehicleModel& model,
                                            const std::vector<std::string>& driver_channels) {
  std::vector<std::string> c = base_columns();
  const auto& wheels = model.wheels();
  for (const auto& w : wheels)
    for (WheelColumn k : kEveryWheel) c.push_back(wheel_column(k, w.name));
  const core::StateLayout& l = model.layout();
  if (l.thermal >= 0) {
    c.push_back(kT1);
    for (const auto& w : wheels)
      if (w.motor >= 0) c.push_back(wheel_column(WheelColumn::kCoolantOutlet, w.name));
    c.push_back(kT3);
    c.push_back(kT4);
    c.push_back(kRadiatorHeat);
    if (l.winding >= 0)
      for (const auto& w : wheels)
        if (w.motor >= 0) {
          c.push_back(wheel_column(WheelColumn::kWinding, w.name));
          c.push_back(wheel_column(WheelColumn::kStator, w.name));
        }
    if (l.inverter >= 0)
      for (const auto& w : wheels)
        if (w.motor >= 0) {
          c.push_back(wheel_column(WheelColumn::kInverterPlate, w.name));
          c.push_back(wheel_column(WheelColumn::kInverterCoolant, w.name));
        }
  }
  if (l.battery >= 0)
    for (const char* k : {kBatterySoc, kBatteryPower, kBatteryLoss, kBatteryTorqueScale})
      c.push_back(k);
  for (const auto& ch : driver_channels) c.push_back(ch);
  return c;
}

}  // namespace iwdsim::sim::schema
