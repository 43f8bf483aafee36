// Per-wheel motor commands (docs/model.md §2.2, "Per-wheel commands"): each wheel's motor takes
// its own h_i in place of the driver's single h. Checked by hand on the wheels' spin (eq. (2)) of
// the paper 8x8 rolling straight, where the two wheels of an axle differ only in their commands,
// and against the single command when every h_i is that command.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/road_grid.hpp"
#include "core/route.hpp"
#include "core/vehicle_model.hpp"

using namespace iwdsim;

namespace {

struct Evaluated {
  core::Outputs out;
  std::vector<double> ydot;
};

// One evaluation of `def` rolling straight at 2 m/s (below the motors' corner speed) on a flat
// road, with the slip limiter off, under `in`.
Evaluated rolling(const core::VehicleDef& def, const core::DriverInput& in) {
  const core::VehicleModel model(def, core::Environment{});
  const core::ConstantRoute route{core::RoadPoint{}, 1e6};
  core::RoadGrid road{route};
  std::vector<double> y = model.initial_state(2.0);
  core::FrameInputs fi;
  model.prepare_frame(in, road, y.data(), 0.01, fi);
  Evaluated e;
  e.ydot.resize(y.size());
  model.derivatives(fi, y.data(), e.ydot.data(), &e.out);
  return e;
}

core::VehicleDef unlimited_8x8() {
  core::VehicleDef def = core::paper_8x8();
  def.slip_limiter.enabled = false;
  return def;
}

core::DriverInput per_wheel(std::initializer_list<double> h) {
  core::DriverInput in;
  for (double x : h) in.wheel_command[static_cast<std::size_t>(in.n_wheel_commands++)] = x;
  return in;
}

}  // namespace

// Motoring below the corner speed: M_i = h_i M_max (eq. (2)); the wheels of one axle carry the
// same load and slip, so J_w (ω̇_L − ω̇_R) = i_g η_g M_max (h_L − h_R).
TEST(WheelCommands, EachMotorTakesItsOwnCommandByHand) {
  const core::VehicleDef def = unlimited_8x8();
  const core::DriverInput in = per_wheel({1.0, 0.5, 0.25, 0.75, 0.0, 0.6, 0.9, 0.1});
  const Evaluated e = rolling(def, in);
  const core::VehicleModel model(def, core::Environment{});
  const double j_w =
      def.wheel_inertia_kgm2 + def.gear.ratio * def.gear.ratio * def.motor.rotor_inertia_kgm2;
  const int w0 = model.layout().wheels;
  double worst = 0.0;
  for (int i = 0; i < 8; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double hand = in.wheel_command[k] * def.motor.max_torque_nm;
    worst = std::max(worst, std::abs(e.out.wheel[k].motor_torque_nm - hand));
    EXPECT_DOUBLE_EQ(e.out.wheel[k].h, in.wheel_command[k]);
  }
  std::printf("motor torques: worst |M_i - h_i M_max| = %.3g N m\n", worst);
  EXPECT_LT(worst, 1e-9);
  for (int axle = 0; axle < 4; ++axle) {
    const auto l = static_cast<std::size_t>(2 * axle), r = l + 1;
    const double lhs =
        j_w * (e.ydot[static_cast<std::size_t>(w0) + l] - e.ydot[static_cast<std::size_t>(w0) + r]);
    const double rhs = def.gear.ratio * def.gear.efficiency * def.motor.max_torque_nm *
                       (in.wheel_command[l] - in.wheel_command[r]);
    std::printf("axle %d: J_w (w'_L - w'_R) = %.9f N m, hand %.9f N m\n", axle + 1, lhs, rhs);
    EXPECT_NEAR(lhs, rhs, 1e-6 * std::abs(rhs) + 1e-9);
  }
}

// Every h_i equal to h gives the single command's derivatives bit for bit; so the outputs of a
// run without per-wheel commands keep their bytes.
TEST(WheelCommands, EqualCommandsAreTheSingleCommandBitForBit) {
  const core::VehicleDef def = core::paper_8x8();
  core::DriverInput single;
  single.motor_command = 0.6;
  single.steer_wheel_rad = 0.3;
  core::DriverInput each = per_wheel({0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6});
  each.motor_command = 0.6;
  each.steer_wheel_rad = 0.3;
  const Evaluated a = rolling(def, single), b = rolling(def, each);
  ASSERT_EQ(a.ydot.size(), b.ydot.size());
  EXPECT_EQ(0, std::memcmp(a.ydot.data(), b.ydot.data(), a.ydot.size() * sizeof(double)));
}

// Commands beyond [−1, 1] are held at the bounds, as the single command is; a count that is not
// the vehicle's number of wheels is refused.
TEST(WheelCommands, ClampedAndCountedPerWheel) {
  const core::VehicleDef def = unlimited_8x8();
  const Evaluated e = rolling(def, per_wheel({2.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}));
  EXPECT_DOUBLE_EQ(e.out.wheel[0].motor_torque_nm, def.motor.max_torque_nm);
  EXPECT_THROW(rolling(def, per_wheel({1.0, 1.0})), std::invalid_argument);
}
