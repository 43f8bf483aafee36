// Thermal derating on a long climb (docs/model.md §4.3): the paper's 8x8 with the winding model
// and the paper motor's losses, driven at 9 km/h up a constant grade of 40 % (tan α = 0.4) for
// 300 s. Each motor then gives about 740 N·m (74 % of its peak) below the corner speed, where
// the copper loss dominates. Without derating the windings pass their 155 °C limit within about
// 90 s; with it the torque falls, the vehicle stalls on the grade after about 75 s and is held
// there on the brake at full motor command, and the windings stay below the limit for the whole
// 300 s; the run reports the time derated and the torque cut. The heat and energy balances close
// with the thermal network and the inverter model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/units.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

constexpr double kGrade = 0.4, kClimb_s = 300.0, kTarget_mps = 2.5;

struct Climb {
  sim::RunResult result;
  double max_winding_c = -1e9;
  double min_factor = 1.0;
};

Climb climb(bool derating, bool inverter) {
  sim::Scenario sc;
  sc.vehicle = core::paper_8x8();
  sc.vehicle.cooling.winding_model = true;
  sc.vehicle.cooling.derating = derating;
  sc.vehicle.inverter.present = inverter;
  core::RoadPoint road;
  road.grade = kGrade;
  sc.route = std::make_shared<const core::ConstantRoute>(road, 1e6);
  sc.stop.time_s = kClimb_s;
  // The whole climb, also once a derated vehicle has stalled on the grade (its driver holds it
  // there on the brake at full motor command): no roll-back stop.
  sc.stop.open_end = true;
  sim::HandlingMaps maps;
  sim::Session session(sc, maps);
  Climb c;
  while (!session.done()) {
    // The test's driver: hold kTarget_mps (the motors' torque that holds it up the grade, 0.77,
    // plus a proportional term); once the motors cannot hold the vehicle, the brake keeps it
    // from rolling back down.
    const double v = session.state().vx_mps();
    core::DriverInput in;
    in.motor_command = std::clamp(0.77 + 0.5 * (kTarget_mps - v), 0.0, 1.0);
    in.brake = std::clamp(-20.0 * v, 0.0, 1.0);
    session.step(in);
    const core::StateView y = session.state();
    for (int m = 0; m < y.n_motors(); ++m)
      c.max_winding_c = std::max(c.max_winding_c, core::k_to_c(y.winding_k(m)));
    for (int i = 0; i < y.n_wheels(); ++i)
      c.min_factor = std::min(c.min_factor, session.outputs().wheel[i].derate_factor);
  }
  c.result = session.finish();
  return c;
}

}  // namespace

TEST(Derating, LongClimbPassesTheWindingLimitWithoutDeratingAndStaysBelowWithIt) {
  const Climb hot = climb(false, false);
  const Climb derated = climb(true, false);
  const double limit_c = core::CoolingDef{}.winding_limit_c;
  std::printf(
      "40 %% grade, %.0f s at %.1f km/h: peak torque %.0f N·m; max winding without "
      "derating %.1f °C, with %.1f °C (limit %.0f °C)\n",
      kClimb_s, core::mps_to_kmh(kTarget_mps), hot.result.duty.motors[0].peak_torque_nm,
      hot.max_winding_c, derated.max_winding_c, limit_c);
  EXPECT_GT(hot.result.duty.motors[0].peak_torque_nm, 700.0);  // near peak at low speed
  EXPECT_GT(hot.max_winding_c, limit_c);
  EXPECT_LT(derated.max_winding_c, limit_c);
  EXPECT_EQ(hot.result.duty.derated_any_s, 0.0);
  EXPECT_EQ(hot.min_factor, 1.0);
  const analysis::UnitResults& u = derated.result.duty.motors[0];
  std::printf(
      "derated: time derated %.1f s (any motor %.1f s), largest torque cut %.0f N·m, "
      "∫cut dt %.0f N·m·s, lowest factor %.3f, distance %.0f m (without: %.0f m)\n",
      u.derated_s, derated.result.duty.derated_any_s, u.max_torque_cut_nm, u.torque_cut_nms,
      derated.min_factor, derated.result.distance_m, hot.result.distance_m);
  EXPECT_TRUE(derated.result.duty_config.derating);
  EXPECT_GT(derated.result.duty.derated_any_s, 10.0);
  EXPECT_GE(derated.result.duty.derated_any_s, u.derated_s);
  EXPECT_LE(derated.result.duty.derated_any_s, kClimb_s);
  EXPECT_GT(u.max_torque_cut_nm, 100.0);
  EXPECT_LE(u.max_torque_cut_nm, 1000.0);
  EXPECT_GT(u.torque_cut_nms, 0.0);
  EXPECT_LE(u.torque_cut_nms, u.max_torque_cut_nm * u.derated_s * (1 + 1e-12));
  EXPECT_LT(derated.min_factor, 1.0);
  EXPECT_LT(derated.result.distance_m, hot.result.distance_m);
}

TEST(Derating, HeatAndEnergyBalancesCloseWithTheThermalNetworkAndTheInverters) {
  const Climb c = climb(false, true);
  const sim::RunResult& r = c.result;
  ASSERT_TRUE(r.heat);
  std::printf(
      "thermal network + inverters: heat balance error %.2e (losses %.3f kWh, stored "
      "%.3f kWh, rejected %.3f kWh), energy balance error %.2e\n",
      r.heat->relative_error, r.heat->loss_j / 3.6e6, r.heat->stored_j / 3.6e6,
      r.heat->rejected_j / 3.6e6, r.energy.relative_error);
  // Linear invariants are kept exactly by Runge–Kutta methods: the residual is rounding.
  EXPECT_LT(std::fabs(r.heat->relative_error), 1e-10);
  EXPECT_LT(std::fabs(r.energy.relative_error), 5e-7);
  EXPECT_GT(r.heat->stored_j, 0.0);
}
