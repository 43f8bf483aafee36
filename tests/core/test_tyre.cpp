// Friction-ellipse tyre (docs/model.md §3): bounded by μN, opposite the slip velocity, continuous
// through V_s = 0 and at standstill; turning-resistance moment (docs/model.md §3.4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/tyre.hpp"

using namespace iwdsim;

TEST(Tyre, NeverAboveMuNAndOppositeSlipVelocity) {
  core::TyreDef t;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> vel(-30, 30), mu(0.1, 1.2);
  double worst_ratio = 0, worst_cross = 0, worst_dot = 1;
  for (int k = 0; k < 100000; ++k) {
    const double m = mu(rng), u = vel(rng), w = vel(rng) * 0.3, wr = vel(rng);
    const auto f = core::tyre_force_per_load(t, m, u, w, wr);
    const double fmag = std::hypot(f.fx_per_n, f.fy_per_n);
    worst_ratio = std::max(worst_ratio, fmag / m);
    const double vsx = u - wr, vsy = w, vs = std::hypot(vsx, vsy);
    if (vs < 1e-9 || fmag < 1e-12) continue;
    // Unit vectors: force and slip velocity must be antiparallel.
    const double cross = (f.fx_per_n * vsy - f.fy_per_n * vsx) / (fmag * vs);
    const double dot = (f.fx_per_n * vsx + f.fy_per_n * vsy) / (fmag * vs);
    worst_cross = std::max(worst_cross, std::fabs(cross));
    worst_dot = std::min(worst_dot, -dot);
  }
  std::printf("tyre: max |F|/(mu N) = %.12f, max |sin angle| = %.2e, min -cos = %.15f\n",
              worst_ratio, worst_cross, worst_dot);
  EXPECT_LE(worst_ratio, 1.0 + 1e-12);  // residual: one rounding
  EXPECT_LT(worst_cross, 1e-12);
  EXPECT_GT(worst_dot, 1.0 - 1e-12);
}

TEST(Tyre, ContinuousThroughZeroSlipAndAtStandstill) {
  core::TyreDef t;
  // Across V_s = 0 at speed: force is a continuous, monotonic function of ω r − u.
  double prev = core::tyre_force_per_load(t, 0.8, 10.0, 0.0, 10.0 - 1e-3).fx_per_n;
  double max_jump = 0;
  for (int k = -999; k <= 1000; ++k) {
    const double d = 1e-6 * k;
    const double fx = core::tyre_force_per_load(t, 0.8, 10.0, 0.0, 10.0 + d).fx_per_n;
    max_jump = std::max(max_jump, std::fabs(fx - prev));
    EXPECT_GE(fx, prev - 1e-15);  // more wheel speed, more drive force
    prev = fx;
  }
  // Slope at V_s = 0 is μ/(σ0 V_ref): a step of 1e-6 m/s changes F/N by μ·1e-6/(σ0·10).
  const double slope_step = 0.8 * 1e-6 / (0.08 * 10.0);
  std::printf("tyre: max step across V_s = 0: %.3e (slope bound %.3e)\n", max_jump, slope_step);
  EXPECT_LT(max_jump, 1.01 * slope_step);
  // At standstill: u = ω r = 0 and V_s → 0 from any direction gives F → 0 linearly (v_min).
  const auto f0 = core::tyre_force_per_load(t, 0.8, 0.0, 0.0, 0.0);
  EXPECT_EQ(f0.fx_per_n, 0.0);
  EXPECT_EQ(f0.fy_per_n, 0.0);
  const auto f1 = core::tyre_force_per_load(t, 0.8, 1e-4, -1e-4, 0.0);
  const double expect = 0.8 * 1e-4 / (0.08 * t.v_min_mps);  // μ φ'(0) |V_s| / v_min per axis
  EXPECT_NEAR(-f1.fx_per_n, expect, 1e-3 * expect);
  EXPECT_NEAR(f1.fy_per_n, expect, 1e-3 * expect);
}

TEST(Tyre, SaturatesAtMuForLargeSlip) {
  core::TyreDef t;
  const auto f = core::tyre_force_per_load(t, 0.7, 10.0, 0.0, 0.0);  // locked wheel
  EXPECT_NEAR(-f.fx_per_n, 0.7 * (1 - std::exp(-1.0 / 0.08)), 1e-12);
}

TEST(Tyre, TurningMomentUsedUpBySlip) {
  core::TyreDef t;
  const double N = 30000, mu = 0.8, r = 0.5;
  const double m0 = 0.3 * mu * N * t.patch_length_m;
  // Pure spin: M_c → M0 (ε = 1 mm/s is negligible against c L r = 0.0525 m/s).
  const double pure = core::turning_moment_nm(t, mu, N, 0.0, r);
  EXPECT_NEAR(pure / m0, 1.0, 2e-4);
  // Slip velocity equal to c L r: M_c = M0/√2.
  const double clr = t.turning_c * t.patch_length_m * r;
  EXPECT_NEAR(core::turning_moment_nm(t, mu, N, clr, r) / m0, 1 / std::sqrt(2.0), 2e-4);
  EXPECT_LT(core::turning_moment_nm(t, mu, N, 0.0, -r), 0.0);  // opposes the rotation
}
