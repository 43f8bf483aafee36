// The run's own checks (sim/run_checks.hpp, docs/interface.md "Warnings"): a balance that does
// not close, a wheel that carries no load, a vehicle beside the road are told as warnings in the
// result that `run` and `drive` both take from Session::finish.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "io/scenario.hpp"
#include "sim/run_checks.hpp"
#include "sim/session.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kTruck = std::string(IWDSIM_SOURCE_DIR) + "/vehicles/truck-4x4.yaml";

sim::RunResult run(const std::string& name, const std::string& text,
                   const io::Overrides& sets = {}) {
  const fs::path d = test::scratch("run-checks-" + name);
  test::write_text(d / "s.yaml", text);
  sim::HandlingMaps maps;
  sim::Session s(io::load_scenario(d / "s.yaml", sets), maps);
  while (!s.done()) s.step();
  return s.finish();
}

bool has(const std::vector<std::string>& warnings, const std::string& part) {
  for (const auto& w : warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

std::string all(const std::vector<std::string>& warnings) {
  std::string s;
  for (const auto& w : warnings) s += w + "\n";
  return s;
}

}  // namespace

TEST(RunChecks, BalancesBeyondTheThresholdAreWarnedAndNaNToo) {
  sim::RunResult r;
  r.energy.relative_error = 0.9 * sim::kMaxBalanceError;
  r.heat = sim::HeatBalance{};
  EXPECT_TRUE(sim::run_warnings(r, {}, {}, sim::RoadEdges{3.5}).empty());
  r.energy.relative_error = -0.19;  // what atol 1e30 left unsaid
  r.heat->relative_error = std::nan("");
  const auto w = sim::run_warnings(r, {}, {}, sim::RoadEdges{3.5});
  ASSERT_EQ(w.size(), 2u) << all(w);
  EXPECT_EQ(w[0],
            "energy balance error -0.19 (energy.balance_error) beyond 0.001: the energy figures "
            "do not add up; tighten solver.rtol or solver.atol");
  EXPECT_NE(w[1].find("coolant heat balance error nan (coolant.heat_balance_error) beyond 0.001"),
            std::string::npos)
      << w[1];
  EXPECT_EQ(sim::warning_lines({"a", "b"}), "warning: a\nwarning: b\n");
}

// A high centre of mass in a tight turn at speed lifts the inner wheels, and the turn takes the
// vehicle off a straight road; straight ahead on its lane it gets no warning.
TEST(RunChecks, LiftedWheelsAndLeavingTheRoadAreWarned) {
  const std::string base = "vehicle: " + kTruck +
                           "\nroute: { constant: { length_m: 5000, mu: 1.0 } }\n"
                           "initial: { speed_kmh: 40 }\nstop: { time_s: 8 }\n"
                           "output: { rate_hz: 0 }\n";
  const sim::RunResult turn =
      run("turn",
          base + "driver: { type: open_loop, h: [[0, 0.3]], steer_wheel_rad: [[0, 0], [1, 4]] }\n",
          {{"vehicle.cg_height_m", "2.5"}});
  EXPECT_TRUE(has(turn.warnings, "wheel 1L lifted (fz <= 0) for ")) << all(turn.warnings);
  EXPECT_TRUE(has(turn.warnings, "wheel 2L lifted")) << all(turn.warnings);
  EXPECT_FALSE(has(turn.warnings, "wheel 1R")) << all(turn.warnings);  // the outer wheels bear
  EXPECT_TRUE(has(turn.warnings,
                  "vehicle off the road: its centre of mass was more than 3.5 m (half the road's "
                  "width: two lanes of lane_width_m) from the route's centre line for "))
      << all(turn.warnings);
  const sim::RunResult straight =
      run("straight", base + "driver: { type: open_loop, h: [[0, 0.3]] }\n");
  EXPECT_TRUE(straight.warnings.empty()) << all(straight.warnings);
}

// The automatic driver follows the paper's road: no warning there (its balance error is 1e-7).
TEST(RunChecks, TheAutomaticDriverOnAWindingRoadGetsNone) {
  const sim::RunResult r = run(
      "auto", "vehicle: " + kTruck +
                  "\nroute: { road: soil-compacted, length_m: 300, seed: 2 }\n"
                  "driver: { type: auto }\nstop: { distance_m: 300 }\noutput: { rate_hz: 0 }\n");
  EXPECT_TRUE(r.warnings.empty()) << all(r.warnings);
  EXPECT_LT(std::fabs(r.energy.relative_error), 1e-5);
}

// An imported road's edges (docs/routes.md §7): the followed lane's centre may be off the
// road's middle, so the road ends at its own distances left and right, linear between samples.
TEST(RunChecks, AnImportedRoadEndsAtItsOwnEdges) {
  road::LaneWidths w;
  w.s_m = {0.0, 100.0};
  w.lane_width_m = {3.0, 3.0};
  w.road_width_m = {9.0, 11.0};
  w.left_m = {1.5, 3.5};  // at s = 50: 2.5 m to the left edge
  w.right_m = {7.5, 7.5};
  sim::RoadEdges e;
  e.half_width_m = 3.5;
  e.lanes = &w;
  EXPECT_FALSE(e.beyond(50.0, 2.4));
  EXPECT_TRUE(e.beyond(50.0, 2.6));
  EXPECT_FALSE(e.beyond(50.0, -7.4));  // more than one lane to the right: still on the road
  EXPECT_TRUE(e.beyond(50.0, -7.6));
  EXPECT_TRUE(sim::RoadEdges{3.5}.beyond(50.0, -3.6));  // two lanes about the line otherwise
  sim::RunTally t;
  t.time_s = 10.0;
  t.off_road_s = 2.0;
  t.max_offset_m = 8.0;
  const auto warned = sim::run_warnings(sim::RunResult{}, t, {}, e);
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("beyond the road's edges (the widths of its lanes in the OpenDRIVE "
                           "file) for 2.00 s"),
            std::string::npos)
      << warned[0];
}
