// Automatic driver (SPEC §7) on the preset roads: stays within half a lane of the centre line,
// never drives faster than it planned, and keeps every wheel's lateral friction use within its
// k_μ where it plans (steady turns, checked in test_handling_map.cpp) and below sliding in the
// transients between (see the note at the assertions).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/simulator.hpp"
#include "core/units.hpp"
#include "driver/auto_driver.hpp"
#include "io/diagnostics.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"

using namespace iwdsim;

namespace {

struct DriveResult {
  double max_lateral_m = 0, max_lateral_use = 0, max_over_plan_mps = -1e9, avg_kmh = 0;
};

DriveResult drive(const std::string& preset, const std::string& qualification, std::uint64_t seed,
                  double length_m, std::shared_ptr<const driver::HandlingMap> map) {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road(preset, ".", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  const auto route = road::make_statistical_route(def, seed, length_m + 100.0);
  const core::VehicleModel model(core::paper_8x8(), {});
  core::Simulator sim(model, *route, {}, model.initial_state(0.0));
  driver::AutoDriver drv(driver::auto_driver_preset(qualification), *route, std::move(map));
  DriveResult r;
  core::Outputs out;
  while (sim.state()[core::kDistance] < length_m) {
    const core::DriverInput in = drv.command(sim);
    // The limit the driver planned for where it is now, against the speed it has now.
    const double v = std::hypot(sim.state()[core::kVx], sim.state()[core::kVy]);
    r.max_over_plan_mps = std::max(r.max_over_plan_mps, v - drv.planned_speed_mps());
    r.max_lateral_m = std::max(r.max_lateral_m, std::fabs(drv.lateral_offset_m()));
    sim.step_frame(in);
    sim.evaluate(out);
    if (sim.state()[core::kVx] > 2.0)  // starting from rest the slip limiter owns the wheels
      for (int i = 0; i < model.layout().n_wheels; ++i) {
        const auto& w = out.wheel[i];
        if (w.fz_n > 0)
          r.max_lateral_use = std::max(r.max_lateral_use, std::fabs(w.fy_n) / (w.mu * w.fz_n));
      }
    if (sim.time_s() > 3600) break;
  }
  r.avg_kmh = sim.state()[core::kDistance] / sim.time_s() * 3.6;
  return r;
}

}  // namespace

TEST(AutoDriver, StaysOnThePresetRoadsBelowItsPlan) {
  const core::VehicleModel model(core::paper_8x8(), {});
  const auto map = std::make_shared<const driver::HandlingMap>(driver::HandlingMap::measure(model));
  std::printf(
      "road              driver   avg km/h  max |lateral| m  max v - v_plan m/s  max wheel lateral "
      "use (k_mu)\n");
  struct Case {
    const char* road;
    const char* driver;
  };
  std::vector<Case> cases;
  for (const char* road : {"soil-compacted", "highway-dry", "highway-wet", "secondary-paved",
                           "gravel", "offroad-track"})
    cases.push_back({road, "average"});
  for (const char* q : {"novice", "expert"})
    for (const char* road : {"soil-compacted", "offroad-track"}) cases.push_back({road, q});
  for (const Case& c : cases) {
    const DriveResult r = drive(c.road, c.driver, 3, 1500.0, map);
    const double k_mu = driver::auto_driver_preset(c.driver).k_mu;
    std::printf("%-16s  %-7s  %8.2f  %15.3f  %18.3f  %10.3f (%.2f)\n", c.road, c.driver, r.avg_kmh,
                r.max_lateral_m, r.max_over_plan_mps, r.max_lateral_use, k_mu);
    EXPECT_LT(r.max_lateral_m, 1.75) << c.road << " " << c.driver;  // half a 3.5 m lane
    // The driver holds 6 % (at least 0.25 m/s) below its plan; what is left of tracking error
    // measured up to 0.07 m/s over seeds 1-5 (novice, off-road track, crawling through its
    // tightest turns).
    EXPECT_LT(r.max_over_plan_mps, 0.1) << c.road << " " << c.driver;
    // Where the driver plans, no wheel uses more than k_μ laterally in the steady turn
    // (HandlingMap.SpeedLimitGivesTheWheelUseAskedFor). In the transients between — yaw
    // acceleration in S-bends, the turn-in of this vehicle under braking, the driver's own
    // corrections — single wheels go beyond k_μ (issue 4 left open for it; docs/validation.md);
    // asserted here is that none slides.
    EXPECT_LT(r.max_lateral_use, 1.0) << c.road << " " << c.driver;
  }
}
