// The motor's thermal network (docs/model.md §4.2–§4.3): winding and stator nodes against the
// closed form of the linear two-node system, with and without the copper resistance rising with
// temperature; the inverter's cold plate and coolant node against their steady state by hand, in
// both loop orders; the derating law.
//
// The nodes are integrated through the model's own right-hand side (VehicleModel::derivatives)
// by the project's integrator (core::integrate_ode), with the vehicle held at a stall and every
// state but the motor's thermal nodes frozen: the coolant inlet is "held" at its temperature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/motor_loss.hpp"
#include "core/road_grid.hpp"
#include "core/simulator.hpp"
#include "core/state_view.hpp"
#include "core/thermal.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"

using namespace iwdsim;

namespace {

// The issue's two-node motor: C_w 4.6 kJ/K, C_s 38.5 kJ/K, R_ws 0.02 K/W, R_sc 0.003 K/W.
constexpr double kCw = 4600.0, kCs = 38500.0, kRws = 0.02, kRsc = 0.003;
constexpr double kCoolantC = 65.0, kCopperW = 3000.0, kStatorW = 500.0;

// Closed form of the two-node system with the coolant held at T_c, from T_w = T_s = T_c at t = 0.
// With x = T − T_c and the copper loss P_cu(T_w) = P_ref + g·x_w (g = P_ref/(234.5 + T_ref) with
// the coefficient, T_ref = T_c; g = 0 without it) the system is linear, x' = A x + b:
//   A = [[(−1/R_ws + g)/C_w, 1/(R_ws C_w)], [1/(R_ws C_s), (−1/R_ws − 1/R_sc)/C_s]],
//   b = [P_ref/C_w, P_s/C_s].
// x(t) = x_∞ + c1 v1 e^(λ1 t) + c2 v2 e^(λ2 t), x_∞ = −A⁻¹ b, λ the eigenvalues of A, v_k =
// (a12, λ_k − a11) its eigenvectors, c from x(0) = 0.
struct TwoNode {
  double a11, a12, a21, a22, b1, b2;
  double xs1, xs2, l1, l2, c1, c2;
  explicit TwoNode(double g) {
    a11 = (-1.0 / kRws + g) / kCw;
    a12 = 1.0 / (kRws * kCw);
    a21 = 1.0 / (kRws * kCs);
    a22 = (-1.0 / kRws - 1.0 / kRsc) / kCs;
    b1 = kCopperW / kCw;
    b2 = kStatorW / kCs;
    const double det = a11 * a22 - a12 * a21, tr = a11 + a22;
    xs1 = -(a22 * b1 - a12 * b2) / det;
    xs2 = -(-a21 * b1 + a11 * b2) / det;
    const double d = std::sqrt(tr * tr / 4.0 - det);
    l1 = tr / 2.0 + d;
    l2 = tr / 2.0 - d;
    const double v1w = a12, v1s = l1 - a11, v2w = a12, v2s = l2 - a11;
    const double den = v1w * v2s - v2w * v1s;
    c1 = (-xs1 * v2s + xs2 * v2w) / den;
    c2 = (-v1w * xs2 + v1s * xs1) / den;
  }
  double winding_c(double t) const {
    return kCoolantC + xs1 + c1 * a12 * std::exp(l1 * t) + c2 * a12 * std::exp(l2 * t);
  }
  double steady_c() const { return kCoolantC + xs1; }
};

// The paper 8x8 at a stall on level ground: every motor at T = 1000 N·m (h = 1, ω = 0) with a
// loss formula of k_c T² = 3 kW copper and P_0 = 0.5 kW to the stator (k_i, k_w, k_p = 0).
core::VehicleDef stall_vehicle(bool copper_coefficient) {
  core::VehicleDef v = core::paper_8x8();
  v.cooling.winding_model = true;
  v.cooling.derating = false;
  v.cooling.winding_capacity_jpk = kCw;
  v.cooling.stator_capacity_jpk = kCs;
  v.cooling.r_winding_stator_kpw = kRws;
  v.cooling.r_stator_coolant_kpw = kRsc;
  v.cooling.initial_c = kCoolantC;
  core::MotorLossDef& l = v.motor.loss;
  l.k_c = kCopperW / (1000.0 * 1000.0);
  l.k_i = l.k_w = l.k_p = 0.0;
  l.p0_w = kStatorW;
  l.copper_temperature_coefficient = copper_coefficient;
  l.copper_reference_c = kCoolantC;
  return v;
}

// The subsystem of the states `free` of a model at a frozen state y0 and input: the model's
// right-hand side, the other states held.
struct Frozen final : core::OdeFunction {
  const core::VehicleModel& model;
  std::vector<double> y;
  std::vector<int> free;
  core::FrameInputs fi;
  std::vector<double> ydot;
  Frozen(const core::VehicleModel& m, std::vector<double> y0, std::vector<int> idx,
         const core::FrameInputs& in)
      : model(m), y(std::move(y0)), free(std::move(idx)), fi(in), ydot(y.size()) {}
  void rhs(double, const double* x, double* xd) override {
    for (std::size_t k = 0; k < free.size(); ++k) y[static_cast<std::size_t>(free[k])] = x[k];
    model.derivatives(fi, y.data(), ydot.data(), nullptr);
    for (std::size_t k = 0; k < free.size(); ++k) xd[k] = ydot[static_cast<std::size_t>(free[k])];
  }
};

struct Stall {
  core::VehicleModel model;
  core::ConstantRoute route{{}, 1e6};
  core::RoadGrid road{route};
  core::FrameInputs fi;
  std::vector<double> y0;
  explicit Stall(const core::VehicleDef& v) : model(v, core::Environment{}) {
    y0 = model.initial_state(0.0);
    core::DriverInput in;
    in.motor_command = 1.0;
    model.prepare_frame(in, road, y0.data(), 0.01, fi);
  }
  // Integrates the states `free` from 0 to each time of `times`; returns the states there.
  std::vector<std::vector<double>> integrate(const std::vector<int>& free,
                                             const std::vector<double>& times) {
    std::vector<double> x;
    for (int i : free) x.push_back(y0[static_cast<std::size_t>(i)]);
    Frozen f(model, y0, free, fi);
    std::vector<std::vector<double>> out;
    double t = 0.0;
    for (double t1 : times) {
      core::integrate_ode(f, t, t1, x, 1e-11, 1e-9);
      t = t1;
      out.push_back(x);
    }
    return out;
  }
};

void check_two_node(bool copper_coefficient, const double issue[3]) {
  Stall s(stall_vehicle(copper_coefficient));
  const core::StateLayout& l = s.model.layout();
  ASSERT_GE(l.winding, 0);
  // Motor 0's winding and stator; its coolant node is not among the free states: held at 65 °C.
  const auto x = s.integrate({l.winding, l.winding + 1}, {60.0, 300.0, 6000.0});
  const TwoNode cf(copper_coefficient ? kCopperW / (core::kCopperInferredZeroC + kCoolantC) : 0.0);
  const double times[3] = {60.0, 300.0, 6000.0};
  for (int k = 0; k < 3; ++k) {
    const double model_c = core::k_to_c(x[static_cast<std::size_t>(k)][0]);
    const double closed_c = k < 2 ? cf.winding_c(times[k]) : cf.steady_c();
    std::printf(
        "copper coefficient %s, t = %6.0f s: model %.6f °C, closed form %.6f °C, "
        "residual %.2e K, issue %.2f °C\n",
        copper_coefficient ? "on " : "off", times[k], model_c, closed_c, model_c - closed_c,
        issue[k]);
    // Residuals of the integrator at rtol 1e-11: at most 2e-9 K; the bound is 10x that.
    EXPECT_NEAR(model_c, closed_c, 2e-8);
    // The issue's figures, rounded to its digits.
    EXPECT_NEAR(closed_c, issue[k], k < 2 ? 0.005 : 0.05);
  }
}

}  // namespace

TEST(ThermalNetwork, TwoNodeMotorMatchesTheClosedFormWithoutCopperCoefficient) {
  const double issue[3] = {94.12, 128.85, 135.5};
  check_two_node(false, issue);
}

TEST(ThermalNetwork, TwoNodeMotorMatchesTheClosedFormWithCopperResistanceRising) {
  const double issue[3] = {95.89, 142.40, 156.6};
  check_two_node(true, issue);
}

TEST(ThermalNetwork, CopperShareScalesAndOnlyIt) {
  // The drive's loss at the stall, with the winding at 150 °C: copper × (234.5 + 150)/(234.5 +
  // 65), the stator's 0.5 kW unchanged (by hand: 3000 × 384.5/299.5 = 3851.42 W).
  core::VehicleDef v = stall_vehicle(true);
  Stall s(v);
  std::vector<double> y = s.y0;
  for (int k = 0; k < s.model.layout().n_motors; ++k)
    y[static_cast<std::size_t>(s.model.layout().winding + 2 * k)] = core::c_to_k(150.0);
  std::vector<double> yd(y.size());
  core::Outputs out;
  s.model.derivatives(s.fi, y.data(), yd.data(), &out);
  const double copper = 3000.0 * 384.5 / 299.5;
  std::printf("copper at 150 °C: %.4f W (hand %.4f W), total %.4f W\n",
              out.wheel[0].motor_copper_loss_w, copper, out.wheel[0].motor_loss_w);
  EXPECT_NEAR(out.wheel[0].motor_copper_loss_w, copper, 1e-9);
  EXPECT_NEAR(out.wheel[0].motor_loss_w, copper + kStatorW, 1e-9);
  EXPECT_DOUBLE_EQ(core::copper_resistance_factor(v.motor.loss, 65.0), 1.0);
}

namespace {

// The stall with the inverter model: steady state of every per-motor node of motor 0 with the
// loop's inlet T1 held at 65 °C (its own coolant node, cold plate, winding, stator, node 2i).
void check_inverter_steady(core::InverterDef::Order order) {
  core::VehicleDef v = stall_vehicle(false);
  v.inverter.present = true;
  v.inverter.coolant_order = order;
  Stall s(v);
  const core::StateLayout& l = s.model.layout();
  ASSERT_GE(l.inverter, 0);
  const int n = l.n_motors;
  const auto x = s.integrate({l.inverter, l.inverter + n, l.winding, l.winding + 1, l.thermal + 1},
                             {20000.0})[0];
  // By hand: I = 1000/2.5 = 400 A; P_inv = 1.2·400 + 0.003·400² + 0.003·600·400 = 480 + 480 + 720
  // = 1680 W. The formula's P_0 is dropped with the inverter model, so the motor's heat is its
  // copper, 3000 W. ṁ_i c = ρ c V̇ / 8 = 1045 · 3450 · (40/60000) / 8 = 300.4375 W/K.
  const double p_inv = 1680.0, p_motor = 3000.0;
  const double mc = 1045.0 * 3450.0 * (40.0 / 60000.0) / 8.0;
  const bool first = order == core::InverterDef::Order::kBeforeMotor;
  const double t_ic = first ? kCoolantC + p_inv / mc : kCoolantC + (p_motor + p_inv) / mc;
  const double t_2 = first ? kCoolantC + (p_inv + p_motor) / mc : kCoolantC + p_motor / mc;
  const double t_plate = t_ic + p_inv * 0.01;
  const double t_stator = t_2 + p_motor * kRsc, t_winding = t_stator + p_motor * kRws;
  const double model[5] = {core::k_to_c(x[0]), core::k_to_c(x[1]), core::k_to_c(x[2]),
                           core::k_to_c(x[3]), core::k_to_c(x[4])};
  const double hand[5] = {t_plate, t_ic, t_winding, t_stator, t_2};
  const char* names[5] = {"cold plate", "inverter coolant", "winding", "stator", "motor node 2i"};
  for (int k = 0; k < 5; ++k) {
    std::printf("inverter %s motor, %s: model %.6f °C, hand %.6f °C, residual %.2e K\n",
                first ? "before" : "after", names[k], model[k], hand[k], model[k] - hand[k]);
    EXPECT_NEAR(model[k], hand[k], 2e-8);  // residuals at most 2.2e-9 K
  }
  std::vector<double> y = s.y0, yd(y.size());
  core::Outputs out;
  s.model.derivatives(s.fi, y.data(), yd.data(), &out);
  EXPECT_NEAR(out.wheel[0].inverter_loss_w, p_inv, 1e-9);
  EXPECT_NEAR(out.wheel[0].motor_loss_w, p_inv + p_motor, 1e-9);
}

}  // namespace

TEST(ThermalNetwork, InverterNodesReachTheirSteadyStateByHandBeforeTheMotor) {
  check_inverter_steady(core::InverterDef::Order::kBeforeMotor);
}

TEST(ThermalNetwork, InverterNodesReachTheirSteadyStateByHandAfterTheMotor) {
  check_inverter_steady(core::InverterDef::Order::kAfterMotor);
}

TEST(ThermalNetwork, CombinedMapTurnsTheInverterModelOff) {
  core::VehicleDef v = stall_vehicle(false);
  v.inverter.present = true;
  v.motor.loss.map_torque_nm = {0.0, 2000.0};
  v.motor.loss.map_speed_radps = {0.0, 500.0};
  v.motor.loss.map_loss_w = {100.0, 100.0, 5100.0, 5100.0};
  v.motor.loss.map_includes_inverter = true;
  Stall s(v);
  EXPECT_FALSE(s.model.inverter_model());
  EXPECT_LT(s.model.layout().inverter, 0);
  std::vector<double> y = s.y0, yd(y.size());
  core::Outputs out;
  s.model.derivatives(s.fi, y.data(), yd.data(), &out);
  EXPECT_NEAR(out.wheel[0].motor_loss_w, 2600.0, 1e-9);  // the map's own value at 1000 N·m
  EXPECT_EQ(out.wheel[0].inverter_loss_w, 0.0);
}

TEST(ThermalNetwork, DerateFactorFallsLinearlyToZeroAtTheLimit) {
  core::CoolingDef c;  // 140 °C to 155 °C
  EXPECT_EQ(core::derate_factor(c, 100.0), 1.0);
  EXPECT_EQ(core::derate_factor(c, 140.0), 1.0);
  EXPECT_NEAR(core::derate_factor(c, 145.0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(core::derate_factor(c, 152.0), 0.2, 1e-15);
  EXPECT_EQ(core::derate_factor(c, 155.0), 0.0);
  EXPECT_EQ(core::derate_factor(c, 200.0), 0.0);
  // In the model: the stall's torque with the windings at 150 °C is a third of 1000 N·m.
  core::VehicleDef v = stall_vehicle(false);
  v.cooling.derating = true;
  Stall s(v);
  std::vector<double> y = s.y0, yd(y.size());
  for (int k = 0; k < s.model.layout().n_motors; ++k)
    y[static_cast<std::size_t>(s.model.layout().winding + 2 * k)] = core::c_to_k(150.0);
  core::Outputs out;
  s.model.derivatives(s.fi, y.data(), yd.data(), &out);
  EXPECT_NEAR(out.wheel[0].motor_torque_nm, 1000.0 / 3.0, 1e-9);
  EXPECT_NEAR(out.wheel[0].derate_factor, 1.0 / 3.0, 1e-15);
}
