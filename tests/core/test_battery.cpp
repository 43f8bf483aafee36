// The battery (docs/model.md §8): its storage power against hand computation, its state of
// charge against the closed form under a constant power, and its power limits on the motors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/battery.hpp"
#include "core/state_view.hpp"
#include "sim_fixture.hpp"

namespace iwdsim {
namespace {

core::BatteryDef round_trip(double eta) {
  core::BatteryDef b;
  b.present = true;
  b.round_trip_efficiency = eta;
  return b;
}

core::BatteryDef resistance(double r_ohm, double v_oc) {
  core::BatteryDef b;
  b.present = true;
  b.loss_model = core::BatteryDef::LossModel::kInternalResistance;
  b.internal_resistance_ohm = r_ohm;
  b.ocv_soc = {0.0, 1.0};
  b.ocv_v = {v_oc, v_oc};
  b.max_discharge_power_w = 0.9 * v_oc * v_oc / (4.0 * r_ohm);  // below the matched load
  return b;
}

TEST(Battery, StoragePowerAgainstHandComputation) {
  // Round trip 0.81: √η = 0.9 each way.
  const auto rt = round_trip(0.81);
  EXPECT_NEAR(core::battery_power(rt, 9000.0, 0.5).internal_w, 10000.0, 1e-9);
  EXPECT_NEAR(core::battery_power(rt, -10000.0, 0.5).internal_w, -9000.0, 1e-9);
  EXPECT_NEAR(core::battery_power(rt, -10000.0, 0.5).loss_w, 1000.0, 1e-9);
  // 400 V behind 0.1 Ω giving 40 kW: I = (400 − √(400² − 4·0.1·40000)) / 0.2 = 102.6334 A,
  // loss I² R = 1053.36 W; charging 40 kW: I = (400 − √(400² + 16000)) / 0.2 = −97.6177 A.
  const auto ir = resistance(0.1, 400.0);
  const double i_dis = (400.0 - std::sqrt(144000.0)) / 0.2;
  const double i_chg = (400.0 - std::sqrt(176000.0)) / 0.2;
  const auto dis = core::battery_power(ir, 40000.0, 0.5);
  const auto chg = core::battery_power(ir, -40000.0, 0.5);
  std::printf("R_int: discharge %.6f A loss %.4f W; charge %.6f A loss %.4f W\n",
              dis.internal_w / 400, dis.loss_w, chg.internal_w / 400, chg.loss_w);
  EXPECT_NEAR(dis.internal_w, 400.0 * i_dis, 1e-7);
  EXPECT_NEAR(dis.loss_w, i_dis * i_dis * 0.1, 1e-7);
  EXPECT_NEAR(chg.internal_w, 400.0 * i_chg, 1e-7);
  EXPECT_NEAR(chg.loss_w, i_chg * i_chg * 0.1, 1e-7);
  // The open-circuit voltage table: linear between its points, clamped at its ends.
  core::BatteryDef t = ir;
  t.ocv_soc = {0.1, 0.9};
  t.ocv_v = {300.0, 400.0};
  EXPECT_DOUBLE_EQ(core::battery_ocv_v(t, 0.5), 350.0);
  EXPECT_DOUBLE_EQ(core::battery_ocv_v(t, 0.0), 300.0);
  EXPECT_DOUBLE_EQ(core::battery_ocv_v(t, 1.0), 400.0);
}

// A truck standing still with its drive idle: the efficiency-map motors lose nothing at zero
// power, so the battery gives exactly the auxiliary load.
core::VehicleDef standing_truck(const core::BatteryDef& b) {
  core::VehicleDef v = test::truck_4x4();
  v.cooling.enabled = false;
  v.motor.loss.efficiency_power_fraction = {0.0, 1.0};
  v.motor.loss.efficiency = {0.9, 0.95};
  v.battery = b;
  v.battery.capacity_j = 3.6e6;  // 1 kWh
  v.battery.soc_initial = 0.9;
  v.battery.auxiliary_power_w = 5000.0;
  return v;
}

TEST(Battery, StateOfChargeFollowsItsClosedFormUnderConstantPower) {
  const double t_end = 60.0, p = 5000.0, c = 3.6e6;
  // Round trip 0.9: dSOC/dt = −P / (√η C).
  {
    test::Run r(standing_truck(round_trip(0.9)), {}, 0.0);
    r.run(t_end, [](double) { return core::DriverInput{}; });
    const double expect = 0.9 - p * t_end / (std::sqrt(0.9) * c);
    const double soc = r.sim->view().battery_soc();
    std::printf("round trip: SOC %.12f, closed form %.12f, residual %.3g\n", soc, expect,
                soc - expect);
    EXPECT_NEAR(soc, expect, 3e-12);  // residual 2e-13
  }
  // Internal resistance, constant 350 V, 0.2 Ω: dSOC/dt = −V I / C.
  {
    test::Run r(standing_truck(resistance(0.2, 350.0)), {}, 0.0);
    r.run(t_end, [](double) { return core::DriverInput{}; });
    const double i = (350.0 - std::sqrt(350.0 * 350.0 - 4.0 * 0.2 * p)) / 0.4;
    const double expect = 0.9 - 350.0 * i * t_end / c;
    const double soc = r.sim->view().battery_soc();
    const core::StateView y = r.sim->view();
    std::printf(
        "internal resistance: SOC %.12f, closed form %.12f, residual %.3g; loss %.6f J "
        "against I²R t = %.6f J\n",
        soc, expect, soc - expect, y.battery_j(core::kEBatteryLoss), i * i * 0.2 * t_end);
    EXPECT_NEAR(soc, expect, 3e-12);  // residual 2e-13
    EXPECT_NEAR(y.battery_j(core::kEBatteryLoss), i * i * 0.2 * t_end, 1e-6 * i * i * 0.2 * t_end);
    EXPECT_NEAR(y.battery_j(core::kEAuxiliary), p * t_end, 1e-6 * p * t_end);
  }
}

TEST(Battery, DischargeLimitHoldsTheTerminalPower) {
  core::VehicleDef v = standing_truck(round_trip(0.95));
  v.battery.capacity_j = 3.6e8;
  v.battery.max_discharge_power_w = 50e3;  // against 4 × 62.5 kW of motors
  test::Run r(v, {}, 10.0);
  r.run(2.0, [](double) { return core::DriverInput{1.0, 0.0, 0.0}; });
  core::Outputs out;
  r.sim->evaluate(out);
  std::printf("full throttle at %.2f m/s: terminal %.6f kW, torque factor %.6f\n",
              r.sim->view().vx_mps(), out.battery_power_w / 1e3, out.battery_torque_scale);
  EXPECT_LT(out.battery_torque_scale, 0.5);
  EXPECT_LE(out.battery_power_w, 50e3 + 1e-6);
  EXPECT_GT(out.battery_power_w, 50e3 * (1.0 - 1e-9));
}

TEST(Battery, NoChargingAtTheHighestStateOfCharge) {
  core::VehicleDef v = standing_truck(round_trip(0.95));
  v.battery.auxiliary_power_w = 0.0;
  v.battery.soc_max = 0.9;  // soc_initial: full
  test::Run full(v, {}, 15.0);
  v.battery.soc_max = 0.95;
  test::Run room(v, {}, 15.0);
  const auto brake = [](double) { return core::DriverInput{-1.0, 0.0, 0.0}; };
  full.run(0.5, brake);
  room.run(0.5, brake);
  core::Outputs a, b;
  full.sim->evaluate(a);
  room.sim->evaluate(b);
  std::printf("regenerating at SOC max: terminal %.6g W (factor %.4f); below it: %.3f kW\n",
              a.battery_power_w, a.battery_torque_scale, b.battery_power_w / 1e3);
  EXPECT_GE(a.battery_power_w, -1e-6);
  EXPECT_LT(a.battery_torque_scale, 0.2);
  EXPECT_LT(b.battery_power_w, -50e3);  // with room it takes the regeneration
  EXPECT_LE(full.sim->view().battery_soc(), 0.9);
}

}  // namespace
}  // namespace iwdsim
