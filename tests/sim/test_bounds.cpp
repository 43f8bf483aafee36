// Every batch run ends (docs/interface.md "stop"): a vehicle that does not move stops with
// "no progress" after 120 s, a run without stop.time_s at the default limit, a vehicle that rolls
// back down a grade with "rolled back" and a negative signed distance (docs/model.md §1), while
// an open-ended run (iwdsim drive) keeps no bound of ours. Expectations are hand-computed: the
// rules' own numbers and the closed form of a mass rolling on a grade. Each test has a ctest
// timeout of 60 s (tests/bounds_timeouts.cmake), so a run that never ends fails.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"
#include "sim/stop_rules.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kTruck = std::string(IWDSIM_SOURCE_DIR) + "/vehicles/truck-4x4.yaml";
constexpr double kG = 9.80665;

// A scenario file of the 4x4 truck with the given route, driver, solver, stop and initial
// sections (YAML flow mappings), loaded as a run would load it.
sim::Scenario truck_scenario(const std::string& name, const std::string& route,
                             const std::string& driver, const std::string& stop,
                             const std::string& extra = "", const io::Overrides& overrides = {}) {
  const fs::path d = test::scratch("bounds-" + name);
  const fs::path f = d / "s.yaml";
  test::write_text(f, "vehicle: " + kTruck + "\nroute: " + route + "\ndriver: " + driver +
                          "\nstop: " + stop + "\n" + extra);
  return io::load_scenario(f, overrides);
}

struct Row {
  double t, s, vx, v;
};

// Runs a session to its end, recording (t, s, vx, |v|) after every frame (and at the start).
std::vector<Row> run_to_end(sim::Session& session) {
  std::vector<Row> rows;
  auto record = [&] {
    const core::StateView y = session.state();
    rows.push_back({session.time_s(), y.distance_m(), y.vx_mps(), y.speed_mps()});
  };
  record();
  while (!session.done()) {
    session.step();
    record();
  }
  return rows;
}

// ∫|v| dt and ∫ sign(vx)|v| dt by the trapezoid rule over the rows.
std::pair<double, double> integrals(const std::vector<Row>& rows) {
  double path = 0.0, signed_s = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double dt = rows[i].t - rows[i - 1].t;
    path += 0.5 * dt * (rows[i].v + rows[i - 1].v);
    auto sv = [](const Row& r) { return r.vx >= 0 ? r.v : -r.v; };
    signed_s += 0.5 * dt * (sv(rows[i]) + sv(rows[i - 1]));
  }
  return {path, signed_s};
}

// Effective mass along the road of the truck-4x4 file: body + 4 wheels of
// J = J_wheel + i_g² J_rotor = 20 + 144 · 0.08 kg·m² at r_d = 0.5 m.
double truck_effective_mass_kg() {
  return 12000.0 + 4.0 * (20.0 + 144.0 * 0.08) / (0.5 * 0.5);
}

}  // namespace

TEST(Bounds, DefaultTimeLimitIsTenSecondsPerMetreAndAtLeast600) {
  sim::Scenario s;
  s.route = std::make_shared<core::ConstantRoute>(core::RoadPoint{}, 1e9);
  s.stop.distance_m = 30.0;
  EXPECT_EQ(sim::default_time_limit_s(s), 600.0);
  s.stop.distance_m = 100.0;
  EXPECT_EQ(sim::default_time_limit_s(s), 1000.0);
  s.stop.distance_m = std::numeric_limits<double>::infinity();
  s.route = std::make_shared<core::ConstantRoute>(core::RoadPoint{}, 200.0);  // the route's end
  EXPECT_EQ(sim::default_time_limit_s(s), 2000.0);
  s.stop.convergence = sim::ConvergenceSpec{};
  s.stop.convergence->max_distance_m = 150.0;  // convergence gives up first
  EXPECT_EQ(sim::default_time_limit_s(s), 1500.0);
}

TEST(Bounds, StandingVehicleWithADistanceStopEndsWithNoProgressAfter120s) {
  const sim::Scenario s = truck_scenario("standing", "{ constant: { length_m: 5000 } }",
                                         "{ type: open_loop, h: [[0, 0]] }", "{ distance_m: 1000 }",
                                         "solver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }\n");
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "no progress");
  // The mark stays at (0 s, 0 m): the rule fires at the first frame end at or after 120 s.
  EXPECT_NEAR(session.time_s(), 120.0, 1e-6);
  EXPECT_LT(session.time_s(), sim::default_time_limit_s(s));  // 10 000 s
  EXPECT_LT(std::fabs(session.state().distance_m()), 1.0);
}

TEST(Bounds, ConvergenceStopWithoutMotionEnds) {
  const sim::Scenario s = truck_scenario(
      "convergence", "{ constant: { length_m: 5000 } }", "{ type: open_loop, h: [[0, 0]] }",
      "{ convergence: { window_m: 100, tolerance_kmh: 0.5, min_distance_m: 0 } }",
      "solver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }\n");
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "no progress");
  EXPECT_NEAR(session.time_s(), 120.0, 1e-6);
  const sim::RunResult r = session.finish();
  ASSERT_TRUE(r.convergence.has_value());
  EXPECT_FALSE(r.convergence->converged);
}

// (A pedal rate of 1e-12 per second held the truck still once; the driver's ranges refuse it
// now, so the road gives no grip instead: μ = 1e-6 moves the truck less than 1 mm in 120 s.)
TEST(Bounds, AutomaticDriverWithoutGripEndsWithNoProgress) {
  const sim::Scenario s =
      truck_scenario("no-grip", "{ constant: { length_m: 5000, mu: 1.0e-6 } }",
                     "{ type: auto, qualification: average }", "{ distance_m: 1000 }",
                     "solver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }\n");
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "no progress");
  EXPECT_NEAR(session.time_s(), 120.0, 1e-6);
}

// A crawl that gains more than 1 m every 120 s but cannot reach 100 m in the default limit of
// max(600, 10 · 100) = 1000 s: on the flat at low wheel speed the rolling-resistance moment is
// viscous (f N r_d ω/√(ω² + ε²), ε = 0.1 rad/s, docs/model.md §3.3), so a constant small h
// holds a steady crawl where Σ i_g η_g M_max h = f m g r_d s(ω): h = 0.01676 gives
// s(ω) = 0.7071, ω = ε = 0.1 rad/s, v = ω r_d = 0.05 m/s (6 m per 120 s, about 50 m in 1000 s).
TEST(Bounds, RunWithoutTimeStopEndsAtTheDefaultLimit) {
  const sim::Scenario s = truck_scenario(
      "crawl", "{ constant: { length_m: 5000, f: 0.015 } }",
      "{ type: open_loop, h: [[0, 0.01676]] }", "{ distance_m: 100 }",
      "solver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }\n", {{"vehicle.aero.cda_m2", "0"}});
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  const std::vector<Row> rows = run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "default time limit reached");
  EXPECT_NEAR(session.time_s(), 1000.0, 1e-6);
  // The crawl is the hand-computed one.
  const double h = 0.01676, torque = 4 * 12 * 0.97 * 800 * h;
  const double sw = torque / (0.015 * 12000 * kG * 0.5);
  const double v_expected = 0.1 * sw / std::sqrt(1 - sw * sw) * 0.5;
  EXPECT_NEAR(rows.back().v, v_expected, 0.01 * v_expected);
  EXPECT_GT(session.state().distance_m(), 1000.0 / 120.0);
  EXPECT_LT(session.state().distance_m(), 100.0);
}

// A mass released on a 30 % grade (brakes off, motors idle, f = 0, no drag) rolls back with
// a = g sin α · m / m_eff (the wheels' inertia rides along): s(t) = −a t²/2 < 0 and equal to
// −∫|v| dt, until s < −1 m ends the run with "rolled back". (The first frame starts at vx = 0
// and counts forwards, docs/model.md §1: 2 · a Δt²/2 = 0.27 mm, inside the tolerances.)
TEST(Bounds, TruckOnA30PercentGradeRollsBackWithNegativeDistance) {
  const sim::Scenario s =
      truck_scenario("rollback", "{ constant: { length_m: 5000, grade: 0.3, f: 0, mu: 0.8 } }",
                     "{ type: open_loop, h: [[0, 0]], brake: [[0, 0]] }", "{ distance_m: 2000 }",
                     "output: { rate_hz: 0 }\n", {{"vehicle.aero.cda_m2", "0"}});
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  const std::vector<Row> rows = run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "rolled back");
  const double sin_a = 0.3 / std::sqrt(1.0 + 0.3 * 0.3);
  const double a = kG * sin_a * 12000.0 / truck_effective_mass_kg();  // 2.7043 m/s²
  const double t = session.time_s(), s_end = session.state().distance_m();
  EXPECT_LT(s_end, -1.0);
  EXPECT_GT(s_end, -1.0 - a * t * 0.01 - 1e-9);  // within one 10 ms frame of the threshold
  EXPECT_NEAR(t, std::sqrt(2.0 / a), 0.02);
  EXPECT_NEAR(s_end, -0.5 * a * t * t, 2e-3 * std::fabs(s_end));
  const auto [path, signed_s] = integrals(rows);
  EXPECT_NEAR(s_end, -path, 1e-3 * path);
  EXPECT_NEAR(s_end, signed_s, 1e-3 * path);
  EXPECT_LT(session.state().vx_mps(), 0.0);
  const sim::RunResult r = session.finish();
  EXPECT_LT(r.distance_m, 0.0);
  EXPECT_LT(r.average_speed_mps(), 0.0);  // net progress, not a speed
}

// Up the grade at 30 km/h with the motors idle (f = 0.015, no drag): the truck slows at
// a_up = g (sin α + f cos α) m/m_eff, stops at s_max = v0²/(2 a_up), rolls back at
// a_down = g (sin α − f cos α) m/m_eff and ends 5 m below its furthest point; the signed
// distance is ∫ sign(vx)|v| dt, the path ∫|v| dt = 2 s_max − s_end.
TEST(Bounds, TruckThatCannotHoldTheGradeEndsFiveMetresBelowItsFurthestPoint) {
  const sim::Scenario s = truck_scenario(
      "rollback-up", "{ constant: { length_m: 5000, grade: 0.3, f: 0.015, mu: 0.8 } }",
      "{ type: open_loop, h: [[0, 0]], brake: [[0, 0]] }", "{ distance_m: 2000 }",
      "output: { rate_hz: 0 }\ninitial: { speed_kmh: 30 }\n", {{"vehicle.aero.cda_m2", "0"}});
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  const std::vector<Row> rows = run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "rolled back");
  const double cos_a = 1.0 / std::sqrt(1.09), sin_a = 0.3 * cos_a,
               k = 12000.0 / truck_effective_mass_kg();
  const double v0 = 30.0 / 3.6;
  const double a_up = kG * (sin_a + 0.015 * cos_a) * k, a_down = kG * (sin_a - 0.015 * cos_a) * k;
  const double s_max = v0 * v0 / (2.0 * a_up);  // 12.228 m
  double furthest = 0.0;
  for (const Row& r : rows) furthest = std::max(furthest, r.s);
  EXPECT_NEAR(furthest, s_max, 1e-3 * s_max);
  const double s_end = session.state().distance_m();
  EXPECT_LT(s_end, furthest - 5.0);
  EXPECT_GT(s_end, furthest - 5.0 - 0.1);  // one frame at < 7 m/s
  EXPECT_NEAR(session.time_s(), v0 / a_up + std::sqrt(2.0 * 5.0 / a_down), 0.05);
  const auto [path, signed_s] = integrals(rows);
  EXPECT_NEAR(signed_s, s_end, 1e-3 * path);
  EXPECT_NEAR(path, 2.0 * furthest - s_end, 1e-3 * path);
}

// The automatic driver on a grade beyond what the motors and the friction can hold
// (tan α = 0.95: sin α = 0.689 > μ cos α = 0.551) slides back and says so.
TEST(Bounds, AutomaticDriverOnAGradeItCannotClimbRollsBack) {
  const sim::Scenario s = truck_scenario(
      "auto-rollback", "{ constant: { length_m: 500, grade: 0.95, mu: 0.8 } }",
      "{ type: auto, qualification: average }", "{ distance_m: 200 }", "output: { rate_hz: 0 }\n");
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  run_to_end(session);
  EXPECT_EQ(session.stop_reason(), "rolled back");
  EXPECT_LT(session.state().distance_m(), 0.0);
  EXPECT_LT(session.time_s(), 60.0);
}

// iwdsim drive (stop.open_end): no default limit, no progress or roll-back rule; a person ends it.
TEST(Bounds, OpenEndedRunKeepsNoBoundOfOurs) {
  sim::Scenario s = truck_scenario("open-end", "{ constant: { length_m: 5000 } }",
                                   "{ type: open_loop, h: [[0, 0]] }", "{ distance_m: 1000 }",
                                   "solver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }\n");
  s.stop.open_end = true;
  s.stop.distance_m = std::numeric_limits<double>::infinity();
  s.route = std::make_shared<core::ConstantRoute>(core::RoadPoint{},
                                                  std::numeric_limits<double>::infinity());
  EXPECT_TRUE(sim::make_stop_rules(s).empty());
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  while (session.time_s() < 130.0) session.step();
  EXPECT_FALSE(session.done()) << session.stop_reason();
}
