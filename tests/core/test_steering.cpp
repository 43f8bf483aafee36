// Multi-axle Ackermann steering (docs/model.md §1.2): geometry, and a steady low-speed circle
// against the yaw rate v/R of the pole geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/steering.hpp"
#include "core/units.hpp"
#include "sim_fixture.hpp"

using namespace iwdsim;

TEST(Steering, StraightAheadIsExactlyZero) {
  const core::VehicleModel m(core::paper_8x8(), {});
  for (const auto& a : core::steer_angles(m.steering(), 0.0)) {
    EXPECT_EQ(a.mean_rad, 0.0);
    EXPECT_EQ(a.left_rad, 0.0);
    EXPECT_EQ(a.right_rad, 0.0);
  }
  EXPECT_TRUE(std::isinf(core::steering_radius_m(m.steering(), 0.0)));
}

TEST(Steering, EveryWheelNormalPassesThroughOnePole) {
  // Each wheel's axis (perpendicular to its heading) must pass through the turn centre
  // (x_p, R) for the pole geometry, for front axles and for axles behind the pole.
  core::VehicleDef v = core::paper_8x8();
  v.axles[3].steered = true;  // a rear-steered axle behind the pole (x_p = 1.542 given)
  v.steering.pole_given = true;
  v.steering.pole_x_from_rear_m = 1.542;
  const core::VehicleModel m(v, {});
  const double sw = 2.0;  // rad at the steering wheel
  const double R = core::steering_radius_m(m.steering(), sw);
  const auto ang = core::steer_angles(m.steering(), sw);
  double worst = 0;
  for (std::size_t j = 0; j < v.axles.size(); ++j) {
    if (!v.axles[j].steered) continue;
    const double dx = v.axles[j].x_from_rear_m - 1.542;
    for (int side = 0; side < 2; ++side) {
      const double yw = (side == 0 ? 0.5 : -0.5) * v.axles[j].track_m;
      const double d = side == 0 ? ang[j].left_rad : ang[j].right_rad;
      // Turn centre at (x_p, R) in axle-relative coordinates: wheel direction ⟂ to (x_p−x, R−y).
      const double dot = std::cos(d) * (-dx) + std::sin(d) * (R - yw);
      worst = std::max(worst, std::fabs(dot) / std::hypot(dx, R - yw));
    }
  }
  std::printf(
      "Ackermann: worst |cos| between wheel heading and ray to the pole = %.2e (R = %.3f m)\n",
      worst, R);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(ang[3].mean_rad, 0.0);  // behind the pole: the other way
  EXPECT_GT(ang[0].mean_rad, 0.0);
}

namespace {

// Steady circle at `speed` with a speed-holding P controller; returns r·R/vx at the end.
double circle_ratio(const core::VehicleDef& v, double steer_wheel_rad, double speed) {
  test::Run run(v, {0.0, 0.0, 0.9, 0.015}, speed);
  const core::Simulator* sim = run.sim.get();
  run.run(40.0, [&](double) {
    const double e = speed - sim->state()[core::kVx];
    return core::DriverInput{std::clamp(0.02 + 0.5 * e, -1.0, 1.0), steer_wheel_rad, 0.0};
  });
  const double R = core::steering_radius_m(run.model->steering(), steer_wheel_rad);
  return run.y()[core::kYawRate] * R / run.y()[core::kVx];
}

}  // namespace

TEST(Steering, TwoAxleSteadyCircleYawRateIsVOverR) {
  core::VehicleDef v = test::truck_4x4();
  v.tyre.turning_moment = false;
  v.cooling.enabled = false;
  const double ratio = circle_ratio(v, 3.6, 1.5);
  std::printf("4x4 steady circle: r R / v = %.5f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.01);
}

TEST(Steering, EightByEightTurnsWiderThanThePoleGeometry) {
  // The unsteered axles 3 and 4 scrub and the patches resist turning, so the 8x8 turns wider
  // than the pole geometry: r R / v < 1. This states the figure; it is physics, not an error.
  core::VehicleDef v = core::paper_8x8();
  v.cooling.enabled = false;
  const double with_moment = circle_ratio(v, 3.0, 1.5);
  v.tyre.turning_moment = false;
  const double without = circle_ratio(v, 3.0, 1.5);
  std::printf("8x8 steady circle: r R / v = %.4f with patch moments, %.4f without\n", with_moment,
              without);
  EXPECT_LT(with_moment, without);
  EXPECT_LT(with_moment, 1.0);
  EXPECT_GT(with_moment, 0.5);
}
