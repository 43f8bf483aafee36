// A banked road (docs/model.md §1, "Bank angle"): the weight's share normal to the road is
// m g cos α cos φ and its lateral share m g cos α sin φ. Checked by hand at a state where the
// tyres give no lateral force (rolling straight, no slip angle), and over a run by the energy
// balance (tests/sim/test_bank_run.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/road_grid.hpp"
#include "core/route.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"

using namespace iwdsim;

namespace {

struct Evaluated {
  core::Outputs out;
  std::vector<double> ydot;
};

// One evaluation of the paper 8x8 rolling straight at 10 m/s, motors off, on road `p`.
Evaluated rolling_on(const core::RoadPoint& p) {
  const core::VehicleModel model(core::paper_8x8(), core::Environment{});
  const core::ConstantRoute route{p, 1e6};
  core::RoadGrid road{route};
  std::vector<double> y = model.initial_state(10.0);
  core::FrameInputs fi;
  model.prepare_frame(core::DriverInput{}, road, y.data(), 0.01, fi);
  Evaluated e;
  e.ydot.resize(y.size());
  model.derivatives(fi, y.data(), e.ydot.data(), &e.out);
  return e;
}

double total_load_n(const core::Outputs& out, int n_wheels) {
  double sum = 0.0;
  for (int i = 0; i < n_wheels; ++i) sum += out.wheel[static_cast<std::size_t>(i)].fz_n;
  return sum;
}

}  // namespace

TEST(BankAngle, WeightSplitsIntoNormalAndLateralSharesByHand) {
  const double m = core::paper_8x8().mass_kg, g = core::kGravity_mps2;
  for (const double grade : {0.0, 0.1}) {
    for (const double phi : {0.05, -0.1}) {
      core::RoadPoint p;
      p.grade = grade;
      p.bank_rad = phi;
      const Evaluated e = rolling_on(p);
      const double cos_a = 1.0 / std::sqrt(1.0 + grade * grade);
      const double load = total_load_n(e.out, 8), load_hand = m * g * cos_a * std::cos(phi);
      const double ay_hand = -g * cos_a * std::sin(phi);
      std::printf("grade %.2f, bank %+.2f rad: loads %.6f N (hand %.6f), a_y %.12f (hand %.12f)\n",
                  grade, phi, load, load_hand, e.out.ay_mps2, ay_hand);
      EXPECT_NEAR(load, load_hand, 1e-9 * load_hand);
      EXPECT_NEAR(e.out.ay_mps2, ay_hand, 1e-12);
      EXPECT_NEAR(e.ydot[core::kVy], ay_hand, 1e-12);  // r = 0: v̇y = a_y
    }
  }
}
