// Steering torque for force feedback (docs/model.md §1.3) against independent truth; so far the
// steering law's rate dδ/dδ_sw against a closed form and a central difference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/steering.hpp"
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
