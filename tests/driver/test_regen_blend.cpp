// Brake blending (docs/model.md §8, "Regeneration within what the battery accepts"): the
// regeneration the drivers ask is kept within what the battery accepts, and the friction brakes
// get the wheel torque it gave up. Against hand computation on the paper's 8x8 with a battery:
// its loss formula (docs/model.md §2.3) makes the terminal power a quadratic in the motor torque,
// solved here in closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/battery.hpp"
#include "core/driver.hpp"
#include "core/simulator.hpp"
#include "core/state_view.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"
#include "driver/auto_driver.hpp"
#include "driver/regen_blend.hpp"
#include "io/diagnostics.hpp"
#include "io/motor_file.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"
#include "sim/handling_maps.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

constexpr double kSpeed_mps = 10.0;

core::VehicleDef eight_by_eight_with_battery(double soc, double charge_limit_w) {
  core::VehicleDef v = core::paper_8x8();
  v.battery.present = true;
  v.battery.round_trip_efficiency = 0.95;
  v.battery.auxiliary_power_w = 2000.0;
  v.battery.soc_max = 0.98;
  v.battery.soc_initial = soc;
  v.battery.max_charge_power_w = charge_limit_w;
  return v;
}

struct Blended {
  core::DriverInput in;
  double h_hand = 0.0, brake_hand = 0.0;  // what the hand computation expects
};

// The pedals blended for `foot` at 10 m/s, and the hand values: every motor regenerates at the
// same speed ω (10 m/s, r_d 0.63 m, i_g 10: above the corner speed N_max/M_max = 62.5 rad/s, so
// the envelope there is N_max/ω), torque T = h (N_max/ω) s(ω_w), s the smooth sign over 1 rad/s.
// The electrical power of a motor at −x (x > 0) is −x ω (1 − k_p) + k_c x² + k_i ω^1.5 + k_w ω³
// + P_0, so the terminal power 8 P_el + P_aux = −P_charge is a quadratic in x, whose smaller root
// is the torque the battery accepts. The brakes get the wheel torque given up, 8 i_g (|T| − x)/η_g
// (the wheels drive the motors), over their torque at full demand, 8 · 20 000 N·m · s(ω_w).
Blended blend(const core::VehicleDef& v, double charge_w, const core::DriverInput& foot) {
  const core::VehicleModel m(v, {});
  std::vector<double> y = m.initial_state(kSpeed_mps);
  const core::Observation obs{0.0,     0.01, 0,      core::StateView(y.data(), m.layout()),
                              nullptr, &m,   nullptr};
  Blended b;
  b.in = driver::blend_regeneration(obs, foot);
  const double w_wheel = kSpeed_mps / 0.63, w = 10.0 * w_wheel;
  const double s = w_wheel / std::sqrt(w_wheel * w_wheel + 1.0);
  const double limit = 62500.0 / w;
  const double t_abs = -foot.motor_command * limit * s;
  const double kc = 0.012, ki = 0.15, kw = 4.0e-6, p0 = 300.0, kp = 0.02;
  const double c = ki * std::pow(w, 1.5) + kw * w * w * w + p0 + (2000.0 + charge_w) / 8.0;
  const double bq = (1.0 - kp) * w;
  const double x = (bq - std::sqrt(bq * bq - 4.0 * kc * c)) / (2.0 * kc);
  b.h_hand = -x / (limit * s);
  b.brake_hand = foot.brake + 8.0 * 10.0 * (t_abs - x) / 0.97 / (8.0 * 20000.0 * s);
  return b;
}

TEST(RegenBlend, AtSocMaxTheMotorsRegenerateOnlyWhatTheAuxiliaryLoadAndTheirLossesTake) {
  const core::VehicleDef v = eight_by_eight_with_battery(0.98, 160e3);
  const core::DriverInput foot{-0.6, 0.01, 0.1};
  const Blended b = blend(v, 0.0, foot);  // no charge accepted at soc_max
  std::printf("at soc_max: h %.6f -> %.6f (hand %.6f), brake 0.1 -> %.6f (hand %.6f)\n",
              foot.motor_command, b.in.motor_command, b.h_hand, b.in.brake, b.brake_hand);
  EXPECT_NEAR(b.in.motor_command, b.h_hand, 1e-9 * std::fabs(b.h_hand));
  EXPECT_LT(b.in.motor_command, 0.0);  // the auxiliary load and the losses still take some
  EXPECT_GT(b.in.motor_command, -0.02);
  EXPECT_NEAR(b.in.brake, b.brake_hand, 1e-9);
  EXPECT_EQ(b.in.steer_wheel_rad, foot.steer_wheel_rad);
}

TEST(RegenBlend, WithAChargeLimitTheBatteryGetsThatLimitAndTheBrakesTheRest) {
  const core::VehicleDef v = eight_by_eight_with_battery(0.5, 50e3);
  const core::DriverInput foot{-0.6, 0.0, 0.1};  // 8 × 37.5 kW at the shafts
  const Blended b = blend(v, 50e3, foot);
  std::printf("50 kW: h %.6f -> %.6f (hand %.6f), brake 0.1 -> %.6f (hand %.6f)\n",
              foot.motor_command, b.in.motor_command, b.h_hand, b.in.brake, b.brake_hand);
  EXPECT_NEAR(b.in.motor_command, b.h_hand, 1e-9 * std::fabs(b.h_hand));
  EXPECT_NEAR(b.in.brake, b.brake_hand, 1e-9);
  // The model then cuts nothing: its factor at the blended h is 1, and the terminal power is the
  // limit.
  const core::VehicleModel m(v, {});
  const core::ConstantRoute road({}, 1e6);
  core::Simulator sim(m, road, {}, m.initial_state(kSpeed_mps));
  sim.set_input(b.in);
  core::Outputs out;
  sim.evaluate(out);
  EXPECT_NEAR(out.battery_power_w, -50e3, 1e-3);
  EXPECT_GT(out.battery_torque_scale, 1.0 - 1e-9);
}

// With an inverter and a hot winding the blending plans with the model's own drive loss (docs/
// model.md §4.3): copper at the winding temperature, the inverter instead of the formula's
// a·P_0 + k_p |T ω|, and the derated torque. Hand: per motor at −x (x > 0), ω = 158.73 rad/s, the
// terminal sees −x ω + k_c f_cu x² + k_i ω^1.5 + k_w ω³ + (a + k_sw V_dc) x/k_t + b x²/k_t², f_cu
// = (234.5 + T_w)/(234.5 + 20); 8 of them and the auxiliary load give −50 kW, a quadratic in x.
TEST(RegenBlend, WithAnInverterAndAHotWindingThePlannedLimitIsTheModels) {
  core::VehicleDef v = eight_by_eight_with_battery(0.5, 50e3);
  v.cooling.winding_model = true;
  v.inverter.present = true;
  const double t_w = 147.5;  // °C: derated to (155 − 147.5)/(155 − 140) = 0.5
  const core::VehicleModel m(v, {});
  ASSERT_TRUE(m.inverter_model());
  std::vector<double> y = m.initial_state(kSpeed_mps);
  for (int k = 0; k < m.layout().n_motors; ++k)
    y[static_cast<std::size_t>(m.layout().winding + 2 * k)] = core::c_to_k(t_w);
  const core::DriverInput foot{-0.6, 0.0, 0.1};
  const core::Observation obs{0.0,     0.01, 0,      core::StateView(y.data(), m.layout()),
                              nullptr, &m,   nullptr};
  const core::DriverInput in = driver::blend_regeneration(obs, foot);
  // By hand.
  const double w_wheel = kSpeed_mps / 0.63, w = 10.0 * w_wheel;
  const double s = w_wheel / std::sqrt(w_wheel * w_wheel + 1.0);
  const double limit = 0.5 * 62500.0 / w;  // derated envelope
  const double f_cu = (234.5 + t_w) / (234.5 + 20.0);
  const double kt = 2.5, a = 1.2, b = 0.003, ksw = 0.003, vdc = 600.0;
  const double qa = 0.012 * f_cu + b / (kt * kt);
  const double qb = w - (a + ksw * vdc) / kt;
  const double qc = 0.15 * std::pow(w, 1.5) + 4.0e-6 * w * w * w + (2000.0 + 50e3) / 8.0;
  const double x = (qb - std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
  const double h_hand = -x / (limit * s);
  std::printf("inverter, winding %.1f C: h -0.6 -> %.9f (hand %.9f)\n", t_w, in.motor_command,
              h_hand);
  EXPECT_NEAR(in.motor_command, h_hand, 1e-9 * std::fabs(h_hand));
  // The model's own factor under the foot's h is the one the blending planned: k = h'/h.
  const core::ConstantRoute road({}, 1e6);
  core::Simulator sim(m, road, {}, y);
  sim.set_input(foot);
  core::Outputs out;
  sim.evaluate(out);
  const double k_planned = in.motor_command / foot.motor_command;
  EXPECT_NEAR(out.battery_torque_scale, k_planned, 1e-9 * k_planned);
  // And under the blended h the model cuts nothing, the terminal power at the limit.
  sim.set_input(in);
  sim.evaluate(out);
  EXPECT_GT(out.battery_torque_scale, 1.0 - 1e-9);
  EXPECT_NEAR(out.battery_power_w, -50e3, 1e-3);
  // The idle demand counts the drive's losses at zero torque as the model does: with the
  // inverter model the formula's P_0 is the inverter's, gone at zero torque.
  const double idle = core::battery_idle_demand_w(m, core::StateView(y.data(), m.layout()));
  EXPECT_NEAR(idle, 2000.0 + 8.0 * (0.15 * std::pow(w, 1.5) + 4.0e-6 * w * w * w), 1e-9);
}

// The drivers plan with the envelope the model applies: a datasheet motor (motors/paper-62kw.yaml,
// 650 V) on a 325 V battery, above base speed: the planned maximum torque is the model's at
// h = 1, about half the data's (T = 62 500 r/ω, r = V_bus/V_data).
TEST(RegenBlend, DriversPlanWithTheEnvelopeAtTheModelsBusVoltage) {
  io::Diagnostics diag;
  core::VehicleDef v = core::paper_8x8();
  v.motor =
      io::read_motor_datasheet(std::string(IWDSIM_SOURCE_DIR) + "/motors/paper-62kw.yaml", diag)
          .motor;
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  v.battery.present = true;
  v.battery.loss_model = core::BatteryDef::LossModel::kInternalResistance;
  v.battery.internal_resistance_ohm = 0.01;
  v.battery.ocv_soc = {0.0, 1.0};
  v.battery.ocv_v = {325.0, 325.0};
  v.battery.max_discharge_power_w = 1.5e6;
  v.battery.max_charge_power_w = 1.5e6;  // no battery cut: the envelope alone
  v.battery.capacity_j = 3.6e8;
  v.battery.soc_initial = 0.5;
  v.battery.auxiliary_power_w = 20000.0;
  const core::VehicleModel m(v, {});
  const core::ConstantRoute road({}, 1e6);
  core::Simulator sim(m, road, {}, m.initial_state(kSpeed_mps));
  core::Outputs out;
  sim.evaluate(out);  // what a driver observes at the first frame start
  const core::Observation obs{0.0, 0.01, 0, sim.view(), &out, &m, nullptr};
  const double w_wheel = kSpeed_mps / 0.63;
  const double planned = driver::planned_motor_torque_nm(obs, 1.0, w_wheel);
  const double planned_regen = driver::planned_motor_torque_nm(obs, -1.0, w_wheel);
  sim.set_input({1.0, 0.0, 0.0});
  core::Outputs model;
  sim.evaluate(model);
  std::printf("planned %.9f N·m, model %.9f N·m (at V_data %.6f)\n", planned,
              model.wheel[0].motor_torque_nm, 62500.0 / (10.0 * w_wheel));
  EXPECT_NEAR(planned, model.wheel[0].motor_torque_nm, 1e-9 * planned);
  EXPECT_LT(planned, 0.51 * 62500.0 / (10.0 * w_wheel));
  sim.set_input({-1.0, 0.0, 0.0});
  sim.evaluate(model);
  EXPECT_NEAR(planned_regen, model.wheel[0].motor_torque_nm, 1e-9 * std::fabs(planned_regen));
}

TEST(RegenBlend, LeavesThePedalsAloneWhereTheBatteryTakesEverythingOrThereIsNone) {
  const core::DriverInput brake_soft{-0.05, 0.0, 0.0};  // 8 × 3.1 kW: within 160 kW
  const core::DriverInput drive{0.7, 0.0, 0.0};
  const core::VehicleDef with = eight_by_eight_with_battery(0.5, 160e3);
  for (const core::DriverInput& foot : {brake_soft, drive}) {
    const core::DriverInput out = blend(with, 160e3, foot).in;
    EXPECT_EQ(out.motor_command, foot.motor_command);
    EXPECT_EQ(out.brake, foot.brake);
  }
  // No battery: regeneration is not limited, the brakes are the driver's.
  const core::DriverInput hard{-1.0, 0.0, 0.2};
  const core::DriverInput out = blend(core::paper_8x8(), 0.0, hard).in;
  EXPECT_EQ(out.motor_command, hard.motor_command);
  EXPECT_EQ(out.brake, hard.brake);
}

}  // namespace

namespace {

struct AutoRun {
  double max_over_plan_mps = -1e9, avg_kmh = 0.0, brake_kwh = 0.0, charged_kwh = 0.0;
  double min_torque_scale = 1.0;  // the model's factor at the frame starts
};

// The average driver takes the paper's 8x8, with a battery that gives 600 kW and takes
// `charge_limit_w`, 1500 m along
// secondary-paved (seed 3): the speed at every frame start against the plan, the friction
// brakes' and the battery's energy, and the model's factor under each frame's input.
AutoRun auto_run(double charge_limit_w, sim::HandlingMaps& maps) {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road("secondary-paved", ".", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  sim::Scenario sc;
  sc.vehicle = eight_by_eight_with_battery(0.9, charge_limit_w);
  sc.vehicle.battery.max_discharge_power_w = 600e3;
  sc.route = road::make_statistical_route(def, 3, 1600.0);
  sc.driver.type = sim::DriverKind::kAuto;
  sc.driver.auto_params = driver::auto_driver_preset("average");
  sc.stop.distance_m = 1500.0;
  sc.stop.time_s = 3600.0;
  sim::Session session(sc, maps);
  const auto& drv = dynamic_cast<const driver::AutoDriver&>(session.driver());
  AutoRun r;
  const core::StateView start = session.state();
  const double e_brake0 = start.energy_j(core::kEBrake),
               e_charged0 = start.battery_j(core::kECharged);
  while (!session.done()) {
    const double v0 = session.state().speed_mps();
    session.step();
    r.max_over_plan_mps = std::max(r.max_over_plan_mps, v0 - drv.planned_speed_mps());
  }
  const core::StateView y = session.state();
  r.brake_kwh = (y.energy_j(core::kEBrake) - e_brake0) / 3.6e6;
  r.charged_kwh = (y.battery_j(core::kECharged) - e_charged0) / 3.6e6;
  const sim::RunResult res = session.finish();
  r.avg_kmh = core::mps_to_kmh(res.average_speed_mps());
  return r;
}

}  // namespace

TEST(RegenBlend, TheAutomaticDriverBrakesAsPlannedWhenTheBatteryTakesNoCharge) {
  // A battery that takes no charge (a charge limit of 0, as at soc_max): the automatic driver's
  // regeneration goes to the friction brakes, without its reaction delay, and it keeps below its
  // plan as it does with a battery that takes every charge (StaysOnThePresetRoadsBelowItsPlan).
  sim::HandlingMaps maps;
  const AutoRun full = auto_run(0.0, maps), room = auto_run(160e3, maps);
  std::printf(
      "8x8 with a battery on secondary-paved: no charge taken %.2f km/h, max v - v_plan %.3f m/s, "
      "brakes %.4f kWh, charged %.3g kWh; with room %.2f km/h, %.3f m/s, brakes %.4f kWh, charged "
      "%.4f kWh\n",
      full.avg_kmh, full.max_over_plan_mps, full.brake_kwh, full.charged_kwh, room.avg_kmh,
      room.max_over_plan_mps, room.brake_kwh, room.charged_kwh);
  EXPECT_LE(full.max_over_plan_mps, 0.0);
  EXPECT_LE(room.max_over_plan_mps, 0.0);
  EXPECT_NEAR(full.avg_kmh, room.avg_kmh, 0.01 * room.avg_kmh);
  EXPECT_GT(room.charged_kwh, 0.05);
  EXPECT_LT(full.charged_kwh, 1e-12);
  EXPECT_GT(full.brake_kwh, room.brake_kwh + 0.5 * room.charged_kwh);
}
