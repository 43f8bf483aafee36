// Normal loads by the load plane (docs/model.md §1.1) against hand-computed statics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/loads.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"
#include "sim_fixture.hpp"

using namespace iwdsim;

namespace {

struct Geometry {
  std::vector<double> x, y;
};

Geometry wheels_of(const core::VehicleModel& m) {
  Geometry g;
  for (const auto& w : m.wheels()) {
    g.x.push_back(w.x_m);
    g.y.push_back(w.y_m);
  }
  return g;
}

}  // namespace

TEST(Loads, TwoAxleTextbookSplitWithLoadTransfer) {
  // Static split N_f = W b/L, N_r = W a/L; longitudinal transfer ΔN = F h / L; lateral ΔN = F_y h /
  // B.
  const core::VehicleModel m(test::truck_4x4(), {});
  const Geometry g = wheels_of(m);
  const double W = 120000.0, h = 1.2, L = 4.0, a = 2.2, b = 1.8, B = 2.0;
  const double gx_all = 0.3, gy_all = 0.2;  // every tyre pushes forward-left by 0.3 N/N, 0.2 N/N
  std::vector<double> gx(4, gx_all), gy(4, gy_all), n(4);
  core::solve_normal_loads(4, g.x.data(), g.y.data(), gx.data(), gy.data(), W, h, n.data());
  // Hand statics: total Fx = 0.3 W, Fy = 0.2 W (forces are proportional to loads that sum to W).
  const double front = W * b / L - 0.3 * W * h / L, rear = W * a / L + 0.3 * W * h / L;
  const double d_lat = 0.2 * W * h / B;  // moved from left to right in total
  // The plane shares the lateral transfer equally between the axles (c2·y_i, same y on both):
  // d_lat/2 per axle.
  const double expect[4] = {front / 2 - d_lat / 2, front / 2 + d_lat / 2, rear / 2 - d_lat / 2,
                            rear / 2 + d_lat / 2};
  double worst = 0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, std::fabs(n[i] - expect[i]) / W);
  std::printf("two-axle loads: worst |N - hand| / W = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Loads, EightByEightLevelAndGradeStatics) {
  const core::VehicleModel m(core::paper_8x8(), {});
  const Geometry g = wheels_of(m);
  const double W = 25000 * core::kGravity_mps2, h = 1.4;
  std::vector<double> zero(8, 0.0), n(8);
  core::solve_normal_loads(8, g.x.data(), g.y.data(), zero.data(), zero.data(), W, h, n.data());
  // Level: the plane N = c0 + c1 x with Σ N = W and Σ N x = 0 (moment about the centre of mass).
  double sum = 0, mom = 0, sx = 0, sxx = 0;
  for (int i = 0; i < 8; ++i) {
    sum += n[i];
    mom += n[i] * g.x[i];
    sx += g.x[i];
    sxx += g.x[i] * g.x[i];
  }
  // Hand solution: c1 = −c0 Σx/Σx², c0 = W / (8 − (Σx)²/Σx²).
  const double c0 = W / (8 - sx * sx / sxx), c1 = -c0 * sx / sxx;
  double worst = 0;
  for (int i = 0; i < 8; ++i) worst = std::max(worst, std::fabs(n[i] - (c0 + c1 * g.x[i])) / W);
  std::printf("8x8 level loads: worst |N - hand| / W = %.2e, sum error %.2e, moment %.2e N·m\n",
              worst, sum / W - 1, mom);
  EXPECT_LT(worst, 1e-12);
  // Grade: standing on a 20 % grade held by the tyres, Σ Fx = W sin α... in the model the ground
  // force per load is the same on every wheel: g_x = tan α (static friction holding the vehicle).
  const double alpha = std::atan(0.2);
  std::vector<double> gx(8, std::tan(alpha));
  const double Wn = W * std::cos(alpha);
  core::solve_normal_loads(8, g.x.data(), g.y.data(), gx.data(), zero.data(), Wn, h, n.data());
  // Hand statics on the grade: Σ N = W cos α; Σ N x = −h W sin α.
  double sum2 = 0, mom2 = 0;
  for (int i = 0; i < 8; ++i) {
    sum2 += n[i];
    mom2 += n[i] * g.x[i];
  }
  // 8 c0 + c1 Σx = W cos α;  c0 Σx + c1 Σx² = −h W sin α.
  const double c1g = (-h * W * std::sin(alpha) * 8 - Wn * sx) / (8 * sxx - sx * sx);
  const double c0g = (Wn - c1g * sx) / 8;
  double worst2 = 0;
  for (int i = 0; i < 8; ++i) worst2 = std::max(worst2, std::fabs(n[i] - (c0g + c1g * g.x[i])) / W);
  std::printf("8x8 grade loads: worst |N - hand| / W = %.2e; rear/front axle = %.3f\n", worst2,
              (n[6] + n[7]) / (n[0] + n[1]));
  EXPECT_LT(worst2, 1e-12);
  EXPECT_NEAR(sum2, Wn, 1e-9 * W);
  EXPECT_NEAR(mom2, -h * W * std::sin(alpha), 1e-9 * W);
  EXPECT_GT(n[6], n[0]);  // uphill: the rear axle carries more
}

TEST(Loads, WheelLiftsInsteadOfNegativeLoad) {
  const core::VehicleModel m(test::truck_4x4(), {});
  const Geometry g = wheels_of(m);
  const double W = 120000.0, h = 1.2;
  // Every tyre pulls back with 2 N/N (a solver test, not a tyre): the transfer 2·1.2/4 = 0.6 W
  // exceeds the rear's static share 2.2/4 = 0.55 W, so the rear axle lifts.
  std::vector<double> gx(4, -2.0), gy(4, 0.0), n(4);
  const int lifted =
      core::solve_normal_loads(4, g.x.data(), g.y.data(), gx.data(), gy.data(), W, h, n.data());
  EXPECT_EQ(lifted, 2);
  EXPECT_EQ(n[2], 0.0);
  EXPECT_EQ(n[3], 0.0);
  EXPECT_NEAR(n[0] + n[1], W, 1e-9 * W);
}

TEST(Loads, SimulatedStandstillOnGradeMatchesStatics) {
  // The whole model at rest on a 10 % grade with the brakes on: loads from the simulation
  // against the hand statics of the two-axle truck, N_r = W cos α a/L + W sin α h/L.
  core::VehicleDef v = test::truck_4x4();
  v.cooling.enabled = false;
  v.tyre.turning_moment = false;
  test::Run run(v, {0.0, 0.1, 0.9, 0.0}, 0.0);
  run.run(20.0, [](double) { return core::DriverInput{0.0, 0.0, 1.0}; });
  core::Outputs out;
  run.sim->evaluate(out);
  const double alpha = std::atan(0.1), W = v.mass_kg * core::kGravity_mps2;
  const double rear = W * std::cos(alpha) * 2.2 / 4.0 + W * std::sin(alpha) * 1.2 / 4.0;
  const double sim_rear = out.wheel[2].fz_n + out.wheel[3].fz_n;
  std::printf("grade standstill: rear load %.1f N vs statics %.1f N (rel %.2e), creep %.2e m/s\n",
              sim_rear, rear, sim_rear / rear - 1, run.y()[core::kVx]);
  EXPECT_NEAR(sim_rear / rear, 1.0, 1e-6);  // residual 5.8e-8
}
