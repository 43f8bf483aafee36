// The battery (docs/model.md §8): its storage power against hand computation, its state of
// charge against the closed form under a constant power, its power limits on the motors, and
// the limits of a frame that keep the state of charge within [soc_min, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/battery.hpp"
#include "core/state_view.hpp"
#include "core/thermal.hpp"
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

TEST(Battery, FrameLimitsAgainstHandValues) {
  // 1 kWh, round trip 0.81 (√η = 0.9), soc_min 0.05, 10 ms frames.
  core::BatteryDef rt = round_trip(0.81);
  rt.capacity_j = 3.6e6;
  rt.soc_min = 0.05;
  rt.soc_max = 0.98;
  rt.max_discharge_power_w = 160e3;
  rt.max_charge_power_w = 100e3;
  // Far from empty and full: the battery's own limits.
  auto l = core::battery_frame_limits(rt, 0.5, 0.01);
  EXPECT_EQ(l.discharge_w, 160e3);
  EXPECT_EQ(l.charge_w, 100e3);
  // 1e-4 above soc_min: 360 J left, 36 kW from storage over 10 ms, 0.9 · 36 kW at the terminal.
  l = core::battery_frame_limits(rt, 0.05 + 1e-4, 0.01);
  EXPECT_NEAR(l.discharge_w, 32400.0, 1e-6);
  EXPECT_EQ(core::battery_frame_limits(rt, 0.05, 0.01).discharge_w, 0.0);
  EXPECT_EQ(core::battery_frame_limits(rt, 0.04, 0.01).discharge_w, 0.0);
  // No charging at or above soc_max; 1e-5 below 1 (soc_max 1): 36 J of room, 3.6 kW over 10 ms.
  EXPECT_EQ(core::battery_frame_limits(rt, 0.98, 0.01).charge_w, 0.0);
  rt.soc_max = 1.0;
  EXPECT_NEAR(core::battery_frame_limits(rt, 1.0 - 1e-5, 0.01).charge_w, 3600.0, 1e-6);
  // Internal resistance, 400 V behind 0.1 Ω, 36 kW from storage: I = 36000/400 = 90 A, at the
  // terminal V I − I² R = 36000 − 810 W.
  core::BatteryDef ir = resistance(0.1, 400.0);
  ir.capacity_j = 3.6e6;
  ir.soc_min = 0.05;
  l = core::battery_frame_limits(ir, 0.05 + 1e-4, 0.01);
  EXPECT_NEAR(l.discharge_w, 35190.0, 1e-6);
  EXPECT_NEAR(core::battery_power(ir, l.discharge_w, 0.5).internal_w, 36000.0, 1e-6);
  // The voltage on the way down is the table's lowest over [soc_min, soc]: 250 V at the table
  // point 0.5, below both ends (V(0.05) = 295 V, V(0.6) = 280 V).
  ir.ocv_soc = {0.0, 0.5, 1.0};
  ir.ocv_v = {300.0, 250.0, 400.0};
  EXPECT_DOUBLE_EQ(core::battery_ocv_min_v(ir, 0.05, 0.6), 250.0);
  EXPECT_DOUBLE_EQ(core::battery_ocv_min_v(ir, 0.6, 0.8), 280.0);
  ir.max_discharge_power_w = 0.9 * 250.0 * 250.0 / 0.4;
  // 3.6 MJ · 0.55 over 1 s = 1.98 MW from storage: beyond the matched load at 250 V, so the
  // discharge limit holds.
  EXPECT_EQ(core::battery_frame_limits(ir, 0.6, 1.0).discharge_w, ir.max_discharge_power_w);
}

TEST(Battery, IdleDemandIsTheAuxiliaryLoadAndTheLossesAtZeroTorque) {
  // The truck's formula losses at zero torque: k_i ω^1.5 + k_w ω³ + p0 (active: ω >= 1 rad/s).
  core::VehicleDef v = standing_truck(round_trip(0.95));
  v.motor.loss = core::MotorLossDef{};
  v.battery.capacity_j = 3.6e8;
  v.battery.auxiliary_power_w = 2000.0;
  v.gear.ratio = 12.0;
  test::Run r(v, {}, 5.0);  // 5 m/s: ω = 10 rad/s at the wheel, 120 rad/s at the motor
  const core::StateView y = r.sim->view();
  const double w = v.gear.ratio * y.wheel_omega_radps(0);
  const double per_motor = 0.15 * w * std::sqrt(w) + 4e-6 * w * w * w + 300.0;
  const double idle = core::battery_idle_demand_w(*r.model, y);
  std::printf("idle demand at %.3f rad/s: %.6f W (hand %.6f W)\n", w, idle, 2000.0 + 4 * per_motor);
  EXPECT_NEAR(w, 120.0, 1e-12);
  EXPECT_NEAR(idle, 2000.0 + 4.0 * per_motor, 1e-9);
  // The model's terminal power with every torque 0 (h = 0) is the same.
  r.sim->set_input({});
  core::Outputs out;
  r.sim->evaluate(out);
  EXPECT_NEAR(out.battery_power_w, idle, 1e-9);
}

TEST(Battery, StateOfChargeStaysAboveItsMinimumOnATinyBattery) {
  // 1 Wh (3600 J) at full throttle through a 160 kW limit: 3060 J above soc_min would go in
  // 0.02 s, less than two frames of 10 ms. The first frame draws 160 kW (168.6 kW from storage,
  // √η = 0.9487), the second what is left above soc_min, then nothing.
  core::VehicleDef v = standing_truck(round_trip(0.9));
  v.battery.capacity_j = 3600.0;
  v.battery.auxiliary_power_w = 0.0;
  v.battery.max_discharge_power_w = 160e3;
  test::Run r(v, {}, 10.0);
  double lowest = 1.0;
  std::vector<double> soc;
  r.run(
      0.1,
      [](double) {
        return core::DriverInput{1.0, 0.0, 0.0};
      },
      [&](double, const core::Simulator& sim) {
        soc.push_back(sim.view().battery_soc());
        lowest = std::min(lowest, soc.back());
      });
  std::printf("SOC after frames 1, 2, 3: %.12f %.12f %.12f; lowest %.3g above soc_min\n", soc[0],
              soc[1], soc[2], lowest - 0.05);
  EXPECT_NEAR(soc[0], 0.9 - 160e3 * 0.01 / (std::sqrt(0.9) * 3600.0), 1e-9);
  EXPECT_NEAR(soc[1], 0.05, 1e-12);
  EXPECT_GE(lowest, 0.05 - 1e-12);
  EXPECT_NEAR(soc.back(), 0.05, 1e-12);
}

}  // namespace
// With an internal-resistance battery the inverter's switching loss uses the battery's terminal
// voltage, V_oc − I·R with the current of the frame start under the inputs of the frame that
// ended (docs/model.md §4.3, "Bus voltage"), not inverter.dc_voltage_v. The paper's 8x8 at
// 10 m/s with an inverter: before the first frame the terminal gives the auxiliary load and the
// idle losses (k_i ω^1.5 + k_w ω³ per motor; the formula's P_0 is the inverter's), I from the
// battery's quadratic; at h = 0.5 a motor gives T = 0.5 · 62 500/ω, I_m = T/k_t, and the
// inverter loses (a + b I_m + k_sw V_t) I_m.
TEST(Battery, InverterSwitchesAtTheTerminalVoltageOfThePreviousFrame) {
  core::VehicleDef v = core::paper_8x8();
  v.inverter.present = true;
  v.battery = resistance(0.2, 650.0);
  v.battery.capacity_j = 3.6e8;
  v.battery.soc_initial = 0.5;
  v.battery.auxiliary_power_w = 2000.0;
  test::Run r(v, {}, 10.0);
  ASSERT_TRUE(r.model->uses_battery_voltage());
  const double w = 10.0 * 10.0 / 0.63;  // rotor speed [rad/s]
  const double p0 = 2000.0 + 8.0 * (0.15 * std::pow(w, 1.5) + 4.0e-6 * w * w * w);
  const double i0 = (650.0 - std::sqrt(650.0 * 650.0 - 4.0 * 0.2 * p0)) / (2.0 * 0.2);
  const double v_t = 650.0 - 0.2 * i0;
  const double t = 0.5 * 62500.0 / w, im = t / 2.5;
  const double p_inv = (1.2 + 0.003 * im + 0.003 * v_t) * im;
  r.sim->set_input({0.5, 0.0, 0.0});
  core::Outputs out;
  r.sim->evaluate(out);
  std::printf("V_t %.6f V (I %.6f A), inverter %.6f W (hand %.6f W; at the key's 600 V %.6f W)\n",
              v_t, i0, out.wheel[0].inverter_loss_w, p_inv, core::inverter_loss_w(v.inverter, t));
  EXPECT_NEAR(out.wheel[0].motor_torque_nm, t, 1e-9 * t);
  EXPECT_NEAR(out.wheel[0].inverter_loss_w, p_inv, 1e-9 * p_inv);
  // A frame later the sag is the current at the frame's end under its inputs (h = 0.5).
  r.sim->step_frame({0.5, 0.0, 0.0});
  r.sim->evaluate(out);  // the frame's inputs at its end: the terminal power of the sag
  const core::StateView y = r.sim->view();
  const double p1 = out.battery_power_w;
  const double i1 = (650.0 - std::sqrt(650.0 * 650.0 - 4.0 * 0.2 * p1)) / (2.0 * 0.2);
  r.sim->set_input({0.8, 0.0, 0.0});
  r.sim->evaluate(out);
  const double w1 = 10.0 * y.wheel_omega_radps(0);
  const double t1 = 0.8 * 62500.0 / w1, im1 = t1 / 2.5;
  const double p_inv1 = (1.2 + 0.003 * im1 + 0.003 * (650.0 - 0.2 * i1)) * im1;
  EXPECT_GT(i1, 2.0 * i0);
  EXPECT_NEAR(out.wheel[0].inverter_loss_w, p_inv1, 1e-9 * p_inv1);
  // Without a battery voltage (round trip) the key's V_dc stays.
  v.battery = round_trip(0.95);
  v.battery.capacity_j = 3.6e8;
  v.battery.max_discharge_power_w = 1e6;  // no battery cut
  test::Run rt(v, {}, 10.0);
  EXPECT_FALSE(rt.model->uses_battery_voltage());
  rt.sim->set_input({0.5, 0.0, 0.0});
  rt.sim->evaluate(out);
  EXPECT_NEAR(out.wheel[0].inverter_loss_w, (1.2 + 0.003 * im + 0.003 * 600.0) * im, 1e-9 * p_inv);
}

}  // namespace iwdsim
