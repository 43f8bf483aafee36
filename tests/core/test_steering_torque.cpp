// Steering torque for force feedback (docs/model.md §1.3) against independent truth: zero straight
// ahead, a steady 4x4 turn hand-computed from the recorded wheel outputs with a closed-form
// steering rate, the fall of the torque as the front axle saturates on μ 0.3, and the 8x8's two
// axles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/steering.hpp"
#include "core/steering_torque.hpp"
#include "sim_fixture.hpp"

using namespace iwdsim;

namespace {

// Hand-derived rate of a wheel's angle for the pole law of docs/model.md §1.2, written in
// τ = tan(δ_sw/i) rather than in the code's curvature: tan δ = (l/l_1) τ / (1 ∓ τ B/(2 l_1)), so
// dδ/dδ_sw = (l/l_1)(1 + τ²) / (i [(1 ∓ τ B/(2 l_1))² + ((l/l_1) τ)²]) (− left, + right); l the
// axle's distance ahead of the pole, l_1 the first steered axle's. For the two-axle truck l = l_1
// = the wheelbase and the rate → 1/i for small angles.
double rate_closed_form(double ratio, double l1, double l, double track, double sw, bool left) {
  const double tau = std::tan(sw / ratio);
  const double q = l / l1;
  const double den = 1.0 + (left ? -1.0 : 1.0) * tau * track / (2.0 * l1);
  return q * (1.0 + tau * tau) / (ratio * (den * den + q * q * tau * tau));
}

// Hand computation of M_sw from recorded wheel outputs: −(1 − a) Σ rate [(t_m + t_p) F_y + M_c],
// t_p = t_p0 max(0, 1 − σ/σ_sat).
struct HandWheel {
  double rate, fy, slip, m_c;
};
double hand_torque(const core::SteeringFeelDef& d, double sigma_sat,
                   const std::vector<HandWheel>& wheels) {
  double sum = 0;
  for (const HandWheel& w : wheels) {
    const double tp = d.pneumatic_trail_m * std::max(0.0, 1.0 - w.slip / sigma_sat);
    sum += w.rate * ((d.mechanical_trail_m + tp) * w.fy + w.m_c);
  }
  return -(1.0 - d.assist) * sum;
}

// Holds `speed` with a P controller for `settle_s`, then the last throttle for `hold_s` more, all
// at constant steering: a steady turn under constant inputs. Returns the run; `out` the outputs.
test::Run steady_turn(const core::VehicleDef& v, double mu, double speed, double sw,
                      core::Outputs& out, double settle_s = 40.0, double hold_s = 20.0) {
  test::Run run(v, {0.0, 0.0, mu, 0.015}, speed);
  const core::Simulator* sim = run.sim.get();
  double h = 0.0;
  run.run(settle_s, [&](double) {
    const double e = speed - sim->state()[core::kVx];
    h = std::clamp(0.02 + 0.5 * e, -1.0, 1.0);
    return core::DriverInput{h, sw, 0.0};
  });
  run.run(hold_s, [&](double) { return core::DriverInput{h, sw, 0.0}; });
  run.sim->evaluate(out);
  return run;
}

}  // namespace

TEST(SteeringTorque, SteeringLawRateIsTheClosedFormAndTheCentralDifference) {
  // 4x4: one steered axle, pole on the rear axle (l = l_1 = 4 m, track 2 m, ratio 10).
  const core::VehicleModel m4(test::truck_4x4(), {});
  double worst_cf = 0;
  for (double sw : {-3.0, -0.7, 0.0, 0.3, 1.1, 4.0}) {
    const auto r = core::steer_angle_rates(m4.steering(), sw);
    worst_cf =
        std::max({worst_cf, std::fabs(r[0].left_rad - rate_closed_form(10, 4, 4, 2, sw, true)),
                  std::fabs(r[0].right_rad - rate_closed_form(10, 4, 4, 2, sw, false))});
    EXPECT_EQ(r[1].left_rad, 0.0);
  }
  // 8x8 with a rear-steered axle behind the pole: central difference of the steering law itself.
  core::VehicleDef v = core::paper_8x8();
  v.axles[3].steered = true;
  v.steering.pole_given = true;
  v.steering.pole_x_from_rear_m = 1.542;
  const core::VehicleModel m8(v, {});
  double worst_cd = 0;
  const double hstep = 1e-6;
  for (double sw : {-2.5, -0.4, 0.0, 0.2, 1.7, 3.0}) {
    const auto r = core::steer_angle_rates(m8.steering(), sw);
    const auto p = core::steer_angles(m8.steering(), sw + hstep);
    const auto n = core::steer_angles(m8.steering(), sw - hstep);
    for (std::size_t j = 0; j < r.size(); ++j) {
      worst_cd = std::max(
          {worst_cd, std::fabs(r[j].mean_rad - (p[j].mean_rad - n[j].mean_rad) / (2 * hstep)),
           std::fabs(r[j].left_rad - (p[j].left_rad - n[j].left_rad) / (2 * hstep)),
           std::fabs(r[j].right_rad - (p[j].right_rad - n[j].right_rad) / (2 * hstep))});
    }
    EXPECT_LT(r[3].mean_rad, 0.0);  // behind the pole: the other way
  }
  // Beyond the stop (0.6 rad mean on the first axle, δ_sw = 6 rad) the wheels no longer follow.
  const auto stop = core::steer_angle_rates(m8.steering(), 7.0);
  EXPECT_EQ(stop[0].left_rad, 0.0);
  std::printf("steering rate: closed form (4x4) %.2e, central difference (8x8) %.2e\n", worst_cf,
              worst_cd);
  EXPECT_LT(worst_cf, 1e-15);
  EXPECT_LT(worst_cd, 1e-8);
}

TEST(SteeringTorque, DefaultsAreValidAndSaturationFollowsTheSlipCurve) {
  core::SteeringFeelDef d;
  EXPECT_TRUE(core::validate(d).empty());
  core::TyreDef t;
  EXPECT_DOUBLE_EQ(core::saturation_slip(d, t), 3 * 0.08);  // 3/φ'(0) = 3 σ0
  t.slip_curve = core::TyreDef::SlipCurve::kMagicFormula;
  EXPECT_DOUBLE_EQ(core::saturation_slip(d, t), 3 / (10 * 1.6));  // 3/(B C)
  d.saturation_slip = 0.3;
  EXPECT_DOUBLE_EQ(core::saturation_slip(d, t), 0.3);
  EXPECT_DOUBLE_EQ(core::pneumatic_trail_m(d, 0.3, 0.0), 0.04);
  EXPECT_DOUBLE_EQ(core::pneumatic_trail_m(d, 0.3, 0.15), 0.02);
  EXPECT_EQ(core::pneumatic_trail_m(d, 0.3, 0.5), 0.0);
  d.assist = 1.0;
  d.mechanical_trail_m = -0.01;
  d.saturation_slip = -1;
  EXPECT_EQ(core::validate(d).size(), 3u);
}

TEST(SteeringTorque, ZeroStraightAhead) {
  // δ_sw = 0 on a symmetric state: straight running under throttle, 4x4 and 8x8.
  const core::SteeringFeelDef d;
  for (const core::VehicleDef& v : {test::truck_4x4(), core::paper_8x8()}) {
    test::Run run(v, {0.0, 0.0, 0.8, 0.015}, 10.0);
    run.run(5.0, [](double) { return core::DriverInput{0.2, 0.0, 0.0}; });
    core::Outputs out;
    run.sim->evaluate(out);
    const double msw = core::steering_torque_nm(d, *run.model, run.sim->frame_inputs(), out);
    // Scale: one front wheel at full friction on its trail, through 1/ratio and the assist.
    const double scale = (1 - d.assist) * (d.mechanical_trail_m + d.pneumatic_trail_m) * 0.8 *
                         out.wheel[0].fz_n / v.steering.ratio;
    std::printf("straight ahead (%s): M_sw = %.3e N·m, |M_sw|/scale = %.3e\n", v.name.c_str(), msw,
                std::fabs(msw) / scale);
    EXPECT_LT(std::fabs(msw), 1e-9 * scale);
  }
}

TEST(SteeringTorque, SteadyTurnOfATwoAxleTruckIsTheHandComputedTorque) {
  core::VehicleDef v = test::truck_4x4();
  v.cooling.enabled = false;
  const double speed = 10.0, sw = 0.8, mu = 0.9;
  const core::SteeringFeelDef d;
  const double sigma_sat = 3 * v.tyre.sigma0;  // 3/φ'(0) of the exponential curve
  core::Outputs out;
  test::Run run = steady_turn(v, mu, speed, sw, out);
  std::vector<double> ydot;
  run.sim->evaluate(out, &ydot);
  const core::SteeringTorque st = core::steering_torque(d, *run.model, sw, out);
  // By hand from the recorded wheel outputs: front wheels 0 (1L) and 1 (1R), closed-form rates.
  std::vector<HandWheel> hw;
  for (int i = 0; i < 2; ++i)
    hw.push_back({rate_closed_form(10, 4, 4, 2, sw, i == 0), out.wheel[i].fy_n, out.wheel[i].slip,
                  out.wheel[i].turning_moment_nm});
  const double hand = hand_torque(d, sigma_sat, hw);
  const double res = std::fabs(st.steering_wheel_nm - hand) / std::fabs(hand);
  std::printf(
      "4x4 steady turn: v %.3f m/s, a_y %.3f m/s², dv/dt %.1e, dr/dt %.1e; slip 1L %.4f 1R %.4f, "
      "F_y 1L %.1f 1R %.1f N, M_c 1L %.2f 1R %.2f N·m; rates %.6f %.6f\n",
      run.y()[core::kVx], run.y()[core::kYawRate] * run.y()[core::kVx], ydot[core::kVx],
      ydot[core::kYawRate], out.wheel[0].slip, out.wheel[1].slip, out.wheel[0].fy_n,
      out.wheel[1].fy_n, out.wheel[0].turning_moment_nm, out.wheel[1].turning_moment_nm, st.rate[0],
      st.rate[1]);
  std::printf("4x4 steady turn: M_sw = %.6f N·m, by hand %.6f N·m, residual %.2e\n",
              st.steering_wheel_nm, hand, res);
  EXPECT_LT(st.steering_wheel_nm, 0.0);  // self-aligning: against the left turn
  EXPECT_LT(res, 1e-14);
  EXPECT_NEAR(st.rate[0], rate_closed_form(10, 4, 4, 2, sw, true), 1e-15);

  // Mirror turn: the torque changes sign.
  core::Outputs mirror_out;
  test::Run mirror = steady_turn(v, mu, speed, -sw, mirror_out);
  const double mirror_msw = core::steering_torque_nm(d, *mirror.model, -sw, mirror_out);
  const double res_mirror =
      std::fabs(mirror_msw + st.steering_wheel_nm) / std::fabs(st.steering_wheel_nm);
  std::printf("4x4 mirror turn: M_sw = %.6f N·m, residual of antisymmetry %.2e\n", mirror_msw,
              res_mirror);
  EXPECT_LT(res_mirror, 1e-12);

  // Magnitude from the motion alone, without patch moments: the front axle carries m a_y b/L of
  // the lateral force (b = 1.8 m from the centre of mass to the rear axle, L = 4 m), on the trail
  // t_m + t_p of its mean slip, through dδ/dδ_sw ≈ 1/i.
  v.tyre.turning_moment = false;
  core::Outputs no_mc;
  test::Run plain = steady_turn(v, mu, speed, sw, no_mc);
  const double msw = core::steering_torque_nm(d, *plain.model, sw, no_mc);
  const double ay = plain.y()[core::kYawRate] * plain.y()[core::kVx];
  const double mean_slip = 0.5 * (no_mc.wheel[0].slip + no_mc.wheel[1].slip);
  const double est =
      -(1 - d.assist) / 10.0 *
      (d.mechanical_trail_m + d.pneumatic_trail_m * std::max(0.0, 1.0 - mean_slip / sigma_sat)) *
      v.mass_kg * ay * 1.8 / 4.0;
  const double res_est = std::fabs(msw - est) / std::fabs(est);
  std::printf(
      "4x4 steady turn without patch moments: a_y %.4f m/s², M_sw = %.5f N·m, from m a_y b/L "
      "%.5f N·m, residual %.2e\n",
      ay, msw, est, res_est);
  EXPECT_LT(res_est, 0.05);
}

TEST(SteeringTorque, FallsAsTheFrontAxleSaturatesOnLowFriction) {
  // Ramp the steering wheel slowly at constant speed on μ 0.3: quasi-steady turns of rising a_y.
  // The 4x4 understeers, so the front axle reaches σ_sat first; its pneumatic trail goes as the
  // force saturates and the torque falls while a_y still rises: the front tyres letting go.
  core::VehicleDef v = test::truck_4x4();
  v.cooling.enabled = false;
  const double speed = 10.0, mu = 0.3;
  const core::SteeringFeelDef d;
  const double sigma_sat = core::saturation_slip(d, v.tyre);
  EXPECT_DOUBLE_EQ(sigma_sat, 0.24);
  test::Run run(v, {0.0, 0.0, mu, 0.015}, speed);
  const core::Simulator* sim = run.sim.get();
  const double rate = 0.05, t_end = 50.0;  // rad/s at the steering wheel, s
  struct Row {
    double sw, torque, slip_front, slip_rear, ay;
  };
  std::vector<Row> rows;
  core::Outputs out;
  run.run(
      t_end,
      [&](double t) {
        const double e = speed - sim->state()[core::kVx];
        return core::DriverInput{std::clamp(0.02 + 0.5 * e, -1.0, 1.0), rate * t, 0.0};
      },
      [&](double, const core::Simulator& s) {
        s.evaluate(out);
        rows.push_back({s.frame_inputs().driver.steer_wheel_rad,
                        -core::steering_torque_nm(d, *run.model, s.frame_inputs(), out),
                        0.5 * (out.wheel[0].slip + out.wheel[1].slip),
                        0.5 * (out.wheel[2].slip + out.wheel[3].slip),
                        s.state()[core::kYawRate] * s.state()[core::kVx]});
      });
  // torque = −M_sw, what the driver holds: positive in this left turn.
  std::size_t peak = 0, sat = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].torque > rows[peak].torque) peak = k;
    if (sat == rows.size() && rows[k].slip_front >= sigma_sat) sat = k;
  }
  ASSERT_LT(sat, rows.size());
  // Rising: non-decreasing (to 1e-9 N·m) from the start up to the peak.
  double worst_drop = 0;
  for (std::size_t k = 1; k <= peak; ++k)
    worst_drop = std::max(worst_drop, rows[k - 1].torque - rows[k].torque);
  const Row &p = rows[peak], &s = rows[sat];
  std::printf(
      "low-μ sweep: peak %.3f N·m at δ_sw %.3f rad, front slip %.4f (%.2f σ_sat), rear %.4f, a_y "
      "%.3f; at front slip σ_sat = %.2f: %.3f N·m (%.1f %% below the peak) at δ_sw %.3f, rear "
      "slip %.4f, a_y %.3f; largest drop before the peak %.1e N·m; end %.3f N·m, a_y %.3f\n",
      p.torque, p.sw, p.slip_front, p.slip_front / sigma_sat, p.slip_rear, p.ay, sigma_sat,
      s.torque, 100 * (1 - s.torque / p.torque), s.sw, s.slip_rear, s.ay, worst_drop,
      rows.back().torque, rows.back().ay);
  EXPECT_GT(p.torque, 0.0);
  EXPECT_LT(worst_drop, 1e-9);
  EXPECT_LT(p.slip_front, 0.75 * sigma_sat);  // the peak comes well before saturation
  EXPECT_LT(s.torque, 0.9 * p.torque);        // and the torque has fallen by then
  EXPECT_GT(s.ay, p.ay);                      // while the lateral acceleration still rises
  EXPECT_GT(s.slip_front, s.slip_rear);       // the front axle goes first
}

TEST(SteeringTorque, EightByEightSumsBothSteeredAxles) {
  // The paper's 8x8 steers axles 1 and 2 about the pole at the mid-point of axles 3 and 4; the
  // second axle turns less, dδ_2/dδ_sw ≈ (l_2/l_1)/i, and its share is summed with its own rate.
  core::VehicleDef v = core::paper_8x8();
  v.cooling.enabled = false;
  const double speed = 8.0, sw = 1.0, mu = 0.8;
  core::Outputs out;
  test::Run run = steady_turn(v, mu, speed, sw, out);
  const core::SteeringFeelDef d;
  const core::SteeringTorque st = core::steering_torque(d, *run.model, sw, out);
  const double xp = 0.5 * 1.542, l1 = 4.625 - xp, l2 = 3.083 - xp;
  const double sigma_sat = 3 * v.tyre.sigma0;
  std::vector<HandWheel> axle1, axle2;
  double worst_rate = 0;
  for (int i = 0; i < 4; ++i) {
    const double rate = rate_closed_form(10, l1, i < 2 ? l1 : l2, 2.5, sw, i % 2 == 0);
    worst_rate = std::max(worst_rate, std::fabs(st.rate[i] - rate));
    (i < 2 ? axle1 : axle2)
        .push_back({rate, out.wheel[i].fy_n, out.wheel[i].slip, out.wheel[i].turning_moment_nm});
  }
  const double m1 = hand_torque(d, sigma_sat, axle1), m2 = hand_torque(d, sigma_sat, axle2);
  const double res = std::fabs(st.steering_wheel_nm - (m1 + m2)) / std::fabs(m1 + m2);
  // With the first axle's rate on both axles (one ratio for all) the torque would be larger.
  for (HandWheel& w : axle2) w.rate *= l1 / l2;
  const double one_ratio = m1 + hand_torque(d, sigma_sat, axle2);
  std::printf(
      "8x8 steady turn: M_sw = %.5f N·m, by hand %.5f = axle 1 %.5f + axle 2 %.5f (residual "
      "%.2e); rates 1L %.5f 1R %.5f 2L %.5f 2R %.5f (closed form within %.1e), axle 2/1 %.4f "
      "(l_2/l_1 = %.4f); with axle 1's rate on both %.5f N·m\n",
      st.steering_wheel_nm, m1 + m2, m1, m2, res, st.rate[0], st.rate[1], st.rate[2], st.rate[3],
      worst_rate, (st.rate[2] + st.rate[3]) / (st.rate[0] + st.rate[1]), l2 / l1, one_ratio);
  EXPECT_LT(res, 1e-14);
  EXPECT_LT(worst_rate, 1e-15);
  EXPECT_LT(st.rate[2], st.rate[0]);
  EXPECT_LT(st.rate[3], st.rate[1]);
  EXPECT_NEAR((st.rate[2] + st.rate[3]) / (st.rate[0] + st.rate[1]), l2 / l1, 0.01);
  EXPECT_LT(m1, 0.0);
  EXPECT_LT(m2, 0.0);
  EXPECT_GT(std::fabs(m2), 0.3 * std::fabs(m1));  // the second axle's share is no rounding error
  for (int i = 4; i < 8; ++i) EXPECT_EQ(st.rate[i], 0.0);
}
