// Cooling loop, paper eq. (3) (docs/model.md §4), and motor losses (§2.3), against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/cooling.hpp"
#include "core/motor_loss.hpp"
#include "core/simulator.hpp"
#include "core/units.hpp"
#include "sim_fixture.hpp"

using namespace iwdsim;

TEST(Cooling, EffectivenessCheckValue) {
  // Cross-flow, both fluids unmixed: NTU = 1, Z = 0.5 → ε = 0.5448 (textbook check value).
  const double e = core::effectiveness_crossflow_unmixed(1.0, 0.5);
  std::printf("eps(NTU=1, Z=0.5) = %.6f\n", e);
  EXPECT_NEAR(e, 0.5448, 5e-5);
  // Z → 0 gives 1 − exp(−NTU) for any exchanger.
  EXPECT_NEAR(core::effectiveness_crossflow_unmixed(2.0, 1e-9), 1 - std::exp(-2.0), 1e-6);
}

namespace {

// Integrates the loop alone with constant heat per motor and a fixed radiator capacity.
struct LoopOde final : core::OdeFunction {
  core::CoolingLoop loop;
  std::vector<double> q;
  double eps_cmin = 0, t_amb = 0;
  void rhs(double, const double* y, double* yd) override {
    const int n = loop.motors;
    const double qrad = eps_cmin * (y[n + 1] - t_amb);
    core::cooling_derivatives(loop, y[0], y + 1, y[n + 1], y[n + 2], q.data(), qrad, yd, yd + 1,
                              yd + n + 1, yd + n + 2);
  }
};

}  // namespace

TEST(Cooling, SingleNodeStepResponse) {
  // The coolant node of one motor with its inflow held at T_in and a step of heat Q:
  // T2(t) = T_in + Q/(ṁ_i c) (1 − exp(−t/τ)), τ = c ρ V_DM / (ṁ_i c).
  struct Node final : core::OdeFunction {
    core::CoolingLoop loop;
    double q = 5000.0, t_in = 300.0;
    void rhs(double, const double* y, double* yd) override {
      double d1, d3, d4;
      core::cooling_derivatives(loop, t_in, y, t_in, t_in, &q, 0.0, &d1, yd, &d3, &d4);
    }
  } f;
  f.loop = core::make_cooling_loop(core::CoolingDef{}, 1);
  const double mc = f.loop.mdot_c_wpk, tau = f.loop.cap_motor_jpk / mc;
  std::vector<double> y{300.0};
  double worst = 0, t = 0;
  for (int k = 1; k <= 40; ++k) {
    const double t1 = 0.25 * tau * k;
    core::integrate_ode(f, t, t1, y, 1e-10, 1e-10);
    t = t1;
    const double expect = 300.0 + f.q / mc * (1 - std::exp(-t / tau));
    worst = std::max(worst, std::fabs(y[0] - expect) / (f.q / mc));
  }
  std::printf("single node: tau = %.3f s, worst error / rise = %.2e\n", tau, worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(Cooling, LoopSteadyStateMatchesClosedForm) {
  // Steady state: heat rejected = total heat; T_out,rad... T3 = T_amb + Q/(εC_min);
  // each motor outlet T2_i = T1 + Q_i/(ṁ_i c), T1 = T4 = T3 − Q/(ṁ c).
  core::CoolingDef d;
  LoopOde f;
  const int n = 8;
  f.loop = core::make_cooling_loop(d, n);
  f.q.assign(n, 0.0);
  for (int i = 0; i < n; ++i) f.q[i] = 1000.0 + 100.0 * i;
  f.t_amb = core::c_to_k(40);
  f.eps_cmin = core::radiator_eps_cmin_wpk(d, 1.2, 10.0, f.loop.mdot_c_wpk);
  std::vector<double> y(n + 3, f.t_amb);
  core::integrate_ode(f, 0, 3000, y, 1e-10, 1e-10);
  double Q = 0;
  for (double x : f.q) Q += x;
  const double mc = f.loop.mdot_c_wpk;
  const double t3 = f.t_amb + Q / f.eps_cmin;
  const double t1 = t3 - Q / mc;
  double worst = std::fabs(y[n + 1] - t3);
  for (int i = 0; i < n; ++i)
    worst = std::max(worst, std::fabs(y[1 + i] - (t1 + f.q[i] / (mc / n))));
  worst = std::max(worst, std::fabs(y[0] - t1));
  std::printf("loop steady state: eps*Cmin = %.1f W/K, T3 = %.3f C, worst |T - closed| = %.2e K\n",
              f.eps_cmin, core::k_to_c(t3), worst);
  EXPECT_LT(worst, 1e-7);  // residual 8.3e-9 K
}

TEST(MotorLoss, FormulaValues) {
  const core::MotorDef d;
  // 1000 N·m at 500 rpm: k_c T² = 12000, k_i ω^1.5, k_w ω³, P0, k_p T ω.
  const double w = core::rpm_to_radps(500), T = 1000;
  const double expect =
      0.012 * T * T + 0.15 * std::pow(w, 1.5) + 4e-6 * w * w * w + 300 + 0.02 * T * w;
  const auto l = core::motor_loss(d, T, w);
  EXPECT_NEAR(l.total_w, expect, 1e-9);
  const double eff = T * w / (T * w + l.total_w);
  std::printf("loss at 1000 N·m, 500 rpm: %.1f W, efficiency %.3f\n", l.total_w, eff);
  EXPECT_NEAR(eff, 0.80, 0.01);                           // docs/model.md §2.3: ≈ 80 %
  EXPECT_EQ(core::motor_loss(d, 0.0, 0.0).total_w, 0.0);  // idle at standstill
  EXPECT_NEAR(core::motor_loss(d, -T, -w).total_w, l.total_w, 1e-9);  // symmetric (generating)
  // Peak efficiency over the envelope ≈ 95.5 %.
  core::MotorDef m;
  double best = 0;
  for (double rpm = 100; rpm < 4000; rpm += 10)
    for (double t = 10; t <= 1000; t += 10) {
      const double om = core::rpm_to_radps(rpm);
      if (t * om > m.max_power_w) continue;
      const double p = t * om;
      best = std::max(best, p / (p + core::motor_loss(d, t, om).total_w));
    }
  std::printf("peak efficiency %.4f\n", best);
  EXPECT_NEAR(best, 0.955, 0.005);
}

TEST(MotorLoss, MapInterpolatesLossesBilinearly) {
  core::MotorDef d;
  d.loss.map_torque_nm = {0, 1000};
  d.loss.map_speed_radps = {0, 100};
  d.loss.map_loss_w = {100, 300, 1100, 2300};
  EXPECT_NEAR(core::motor_loss(d, 500, 50).total_w, 0.25 * (100 + 300 + 1100 + 2300), 1e-9);
  EXPECT_NEAR(core::motor_loss(d, 2000, 50).total_w, 0.5 * (1100 + 2300), 1e-9);  // clamped
}
