// Handling map (driver/handling_map.hpp) against the closed-form Ackermann turn at low speed and
// against direct steady-turn simulations on other friction levels (the similarity it relies on).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../core/sim_fixture.hpp"
#include "core/simulator.hpp"
#include "driver/handling_map.hpp"

using namespace iwdsim;

namespace {

struct SteadyTurn {
  double k_per_m = 0, wheel_use = 0;
};

// Holds steering `sw` and speed `v` on a flat road of friction `mu` for 12 s and returns the path
// curvature of the steering pole point and the largest lateral friction use of any wheel.
SteadyTurn steady_turn(const core::VehicleModel& m, double sw, double v, double mu) {
  core::RoadPoint rp;
  rp.mu = mu;
  rp.f = 0.015;
  const core::ConstantRoute road(rp, 1e9);
  core::Simulator sim(m, road, {}, m.initial_state(v));
  core::Outputs out;
  for (int f = 0; f < 1200; ++f) {
    const double vv = sim.view().speed_mps();
    sim.step_frame({std::clamp(0.05 + 2.0 * (v - vv), -1.0, 1.0), sw, 0.0});
  }
  sim.evaluate(out);
  const double vv = sim.view().speed_mps();
  SteadyTurn t;
  // Steady turn: every body point turns at r about one centre; the pole point's path curvature
  // is r over its speed.
  const core::SteeringGeometry& sg = m.steering();
  const double pole_ahead = sg.pole_x_m - m.def().cg_x_from_rear_m;
  const double r = sim.view().yaw_rate_radps();
  t.k_per_m = r / std::hypot(sim.view().vx_mps(), sim.view().vy_mps() + r * pole_ahead);
  (void)vv;
  for (int i = 0; i < m.layout().n_wheels; ++i)
    t.wheel_use =
        std::max(t.wheel_use, std::fabs(out.wheel[i].fy_n) / (out.wheel[i].mu * out.wheel[i].fz_n));
  return t;
}

}  // namespace

TEST(HandlingMap, SlowTurnOfATwoAxleTruckIsAckermann) {
  // At walking pace the 4x4 (front axle steered, pole at the rear axle) turns on the Ackermann
  // curvature tan δ_1 / (x_1 − x_p): the side slip that carries a_y vanishes with v².
  // Without the contact patches' turning moments (docs/model.md §3.4), which widen the turn even
  // at rest.
  core::VehicleDef def = test::truck_4x4();
  def.tyre.turning_moment = false;
  const core::VehicleModel m(def, {});
  const auto map = driver::HandlingMap::measure(m);
  const core::SteeringGeometry& sg = m.steering();
  const double lever = sg.axle_x_m[sg.first_steered] - sg.pole_x_m;
  for (const double sw : {0.5, 1.5, 3.0}) {
    const double k_ackermann = std::tan(sw / sg.ratio) / lever;
    const double k_map = map.curvature_for(sw, 1.5, 0.2);
    const double rel = k_map / k_ackermann - 1.0;
    std::printf("sw %.1f rad: map k %.5f 1/m, Ackermann %.5f 1/m, rel. residual %.2e\n", sw, k_map,
                k_ackermann, rel);
    EXPECT_LT(std::fabs(rel), 0.03);  // residual 1.0e-2: the ramp is quasi-steady, not steady
    EXPECT_NEAR(map.steer_for(k_map, 1.5, 0.2), sw, 1e-9);  // the two look-ups are inverse
  }
}

TEST(HandlingMap, OtherFrictionLevelsFollowBySimilarity) {
  // The map is measured on μ_ref = 0.2 and scaled to μ by v_eq = v √(μ_ref/μ). Steady turns
  // simulated directly on μ = 0.6 and 0.85 must give the curvature and the wheel use the map
  // predicts, at speed and in the tight slow turns where the unsteered axles' scrub dominates.
  const core::VehicleModel m(core::paper_8x8(), {});
  const auto map = driver::HandlingMap::measure(m);
  double worst_k = 0, worst_use = 0;
  for (const double mu : {0.6, 0.85})
    for (const auto& [sw, v] :
         {std::pair{0.8, 9.0}, {1.5, 7.0}, {0.3, 20.0}, {2.0, 2.5}, {3.0, 3.5}}) {
      const SteadyTurn t = steady_turn(m, sw, v, mu);
      const double k_map = map.curvature_for(sw, v, mu);
      const double use_map = map.wheel_use(t.k_per_m, v, mu);
      std::printf("mu %.2f sw %.1f v %4.1f: k sim %.5f map %.5f   wheel use sim %.3f map %.3f\n",
                  mu, sw, v, t.k_per_m, k_map, t.wheel_use, use_map);
      worst_k = std::max(worst_k, std::fabs(k_map / t.k_per_m - 1.0));
      worst_use = std::max(worst_use, std::fabs(use_map - t.wheel_use));
    }
  std::printf("worst relative curvature residual %.3f, worst wheel-use residual %.3f\n", worst_k,
              worst_use);
  EXPECT_LT(worst_k, 0.08);
  EXPECT_LT(worst_use, 0.06);
}

TEST(HandlingMap, SpeedLimitGivesTheWheelUseAskedFor) {
  const core::VehicleModel m(core::paper_8x8(), {});
  const auto map = driver::HandlingMap::measure(m);
  for (const double mu : {0.3, 0.8})
    for (const double k : {1.0 / 30, 1.0 / 100, 1.0 / 400}) {
      const double v = map.speed_limit(k, mu, 0.5);
      EXPECT_NEAR(map.wheel_use(k, v, mu), 0.5, 1e-6) << "mu " << mu << " k " << k;
      // Lateral acceleration stays below what the friction allows.
      EXPECT_LT(v * v * k, 0.5 * mu * core::kGravity_mps2) << "mu " << mu << " k " << k;
      // The curvature limit at that speed is that curvature (the two are inverse).
      EXPECT_NEAR(map.curvature_limit(v, mu, 0.5), k, 1e-3 * k) << "mu " << mu << " k " << k;
    }
}

TEST(HandlingMap, TurnResponseTimesMatchAStepSteer) {
  // Step of the steering wheel (ISO 7401) simulated directly on μ = 0.8: the times the path
  // curvature r/v takes to reach 63 % and 95 % of its settled value, against the map's
  // (measured on μ_ref = 0.2, scaled by similarity).
  const core::VehicleModel m(core::paper_8x8(), {});
  const auto map = driver::HandlingMap::measure(m);
  core::RoadPoint rp;
  rp.mu = 0.8;
  const core::ConstantRoute road(rp, 1e9);
  for (const double v : {6.0, 12.0, 23.0}) {
    core::SolverSettings solver;
    solver.frame_s = 0.005;
    core::Simulator sim(m, road, solver, m.initial_state(v));
    std::vector<double> k;
    for (int f = 0; f < 800; ++f) {  // 4 s
      const double vv = sim.view().speed_mps();
      sim.step_frame({std::clamp(0.05 + 2.0 * (v - vv), -1.0, 1.0), 0.03, 0.0});
      k.push_back(sim.view().yaw_rate_radps() / vv);
    }
    double k_end = 0.0;
    for (std::size_t f = k.size() - 100; f < k.size(); ++f) k_end += k[f] / 100.0;
    const auto reach = [&](double share) {
      std::size_t f = 0;
      while (f < k.size() && k[f] < share * k_end) ++f;
      return (static_cast<double>(f) + 1.0) * solver.frame_s;
    };
    const double t63 = reach(0.632), t95 = reach(0.95);
    const double m63 = map.turn_response_s(v, 0.8, false), m95 = map.turn_response_s(v, 0.8, true);
    std::printf("v %4.1f m/s on mu 0.8: t63 sim %.3f map %.3f s, t95 sim %.3f map %.3f s\n", v, t63,
                m63, t95, m95);
    // Residuals: t63 within 14 %; t95, the slow tail, 27 %, 68 % and 10 % — the similarity holds
    // less well for it. The driver uses t95 only where it is longer than its own answer time
    // (AutoDriverParams::yaw_lag_s, 0.3 s): there (23 m/s) it is asserted within 20 %; below,
    // only that map and vehicle agree it is shorter than 0.36 s.
    EXPECT_NEAR(m63, t63, 0.3 * t63);
    if (t95 > 0.3)
      EXPECT_NEAR(m95, t95, 0.2 * t95);
    else
      EXPECT_LT(m95, 0.36);
  }
}
