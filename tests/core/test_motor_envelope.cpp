// A datasheet motor's envelope in the vehicle model (docs/motors.md, "Voltage"): its peak curve
// read at the motor's speed, scaled by the internal-resistance battery's terminal voltage (the
// open-circuit voltage less the sag I·R of the frame start, docs/model.md §4.3 "Bus voltage")
// over the data voltage; at V_data (no battery) the curve itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/motor.hpp"
#include "sim_fixture.hpp"

namespace iwdsim {
namespace {

// The truck with a datasheet motor: 1000 N·m to 100 rad/s, then down to 250 N·m at 400 rad/s
// (its top speed), at 400 V.
core::VehicleDef datasheet_truck() {
  core::VehicleDef v = test::truck_4x4();
  core::MotorDef& m = v.motor;
  m.max_speed_radps = 400.0;
  m.ratings.data_voltage_v = 400.0;
  m.ratings.peak_motoring = {{0.0, 100.0, 400.0}, {1000.0, 1000.0, 250.0}};
  m.ratings.peak_generating = m.ratings.peak_motoring;
  return v;
}

// Hand value of the curve above [N·m]: linear between its points.
double curve_nm(double w) {
  return w <= 100.0 ? 1000.0 : 1000.0 - 750.0 * (w - 100.0) / 300.0;
}

// torque / h of every driven wheel, against the curve at ω_m / r. With an internal-resistance
// battery r = (V_oc − I R)/V_data, I the current at the frame start under the inputs of the
// frame that ended (the battery's quadratic, by hand, from that terminal power); `v_oc` [V].
void expect_envelope(const core::VehicleDef& v, double r, double v_oc = 0.0) {
  test::Run run(v, {}, 7.5);  // 15 rad/s at the wheel, 150 rad/s at the rotor
  run.run(0.05, [](double) { return core::DriverInput{1.0, 0.0, 0.0}; });
  core::Outputs out;
  if (v_oc > 0.0) {
    run.sim->evaluate(out);  // the frame that ended, at its end: the next frame's sag
    const double rb = v.battery.internal_resistance_ohm, p = out.battery_power_w;
    const double i = (v_oc - std::sqrt(v_oc * v_oc - 4.0 * rb * p)) / (2.0 * rb);
    r = (v_oc - rb * i) / v.motor.ratings.data_voltage_v;
    std::printf("terminal %.3f kW, I %.4f A: V_bus/V_data %.9f\n", p / 1e3, i, r);
    EXPECT_GT(i, 100.0);
  }
  run.sim->set_input({1.0, 0.0, 0.0});
  run.sim->evaluate(out);
  for (int i = 0; i < 4; ++i) {
    const core::WheelOutputs& o = out.wheel[static_cast<std::size_t>(i)];
    ASSERT_GT(o.h, 0.5);
    EXPECT_NEAR(o.motor_torque_nm / o.h, curve_nm(o.motor_speed_radps / r), 1e-9)
        << "wheel " << i << " at " << o.motor_speed_radps << " rad/s";
  }
  EXPECT_EQ(out.battery_torque_scale, 1.0);
}

TEST(MotorEnvelope, DatasheetCurveAtTheDataVoltageWithoutABattery) {
  expect_envelope(datasheet_truck(), 1.0);
}

TEST(MotorEnvelope, DatasheetCurveScalesWithTheBatterysTerminalVoltage) {
  core::VehicleDef v = datasheet_truck();
  core::BatteryDef& b = v.battery;
  b.present = true;
  b.loss_model = core::BatteryDef::LossModel::kInternalResistance;
  b.internal_resistance_ohm = 0.01;
  b.ocv_soc = {0.0, 1.0};
  b.ocv_v = {360.0, 360.0};  // 0.9 · V_data: the corner speed at 90 rad/s
  b.capacity_j = 3.6e9;
  b.max_discharge_power_w = 1e6;
  expect_envelope(v, 0.9, 360.0);
  // The hand check of the rule at 0.9: the corner 10 % lower, the data's torque at ω/0.9 above.
  EXPECT_EQ(core::datasheet_torque_limit_nm(v.motor, v.motor.ratings.peak_motoring, 89.9, 0.9),
            1000.0);
  EXPECT_NEAR(core::datasheet_torque_limit_nm(v.motor, v.motor.ratings.peak_motoring, 180.0, 0.9),
              curve_nm(200.0), 1e-9);
}

}  // namespace
}  // namespace iwdsim
