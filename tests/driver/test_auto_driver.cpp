// Automatic driver (docs/model.md §7) on the preset roads: stays within half a lane of the centre
// line, never drives faster than it planned, and keeps every wheel's lateral friction use within
// its k_μ, transients included, wherever any speed can (see
// NoviceCannotMeetItsKmuInTheTightestBends).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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
  double max_speed_over_kmu_mps = 0;  // fastest speed at which a wheel used more than k_μ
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
  const double k_mu = driver::auto_driver_preset(qualification).k_mu;
  bool started = false;
  while (sim.state()[core::kDistance] < length_m) {
    const core::DriverInput in = drv.command(sim);
    // The limit the driver planned for where it is now, against the speed it has now.
    const double v = std::hypot(sim.state()[core::kVx], sim.state()[core::kVy]);
    r.max_over_plan_mps = std::max(r.max_over_plan_mps, v - drv.planned_speed_mps());
    r.max_lateral_m = std::max(r.max_lateral_m, std::fabs(drv.lateral_offset_m()));
    sim.step_frame(in);
    sim.evaluate(out);
    // Starting from rest the slip limiter owns the wheels: counted from the first 2 m/s on, at
    // every speed above a walk (crawls through the tightest bends included).
    started = started || sim.state()[core::kVx] > 2.0;
    if (started && sim.state()[core::kVx] > 0.3)
      for (int i = 0; i < model.layout().n_wheels; ++i) {
        const auto& w = out.wheel[i];
        if (!(w.fz_n > 0)) continue;
        const double use = std::fabs(w.fy_n) / (w.mu * w.fz_n);
        r.max_lateral_use = std::max(r.max_lateral_use, use);
        if (use > k_mu)
          r.max_speed_over_kmu_mps = std::max(
              r.max_speed_over_kmu_mps, std::hypot(sim.state()[core::kVx], sim.state()[core::kVy]));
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
      "use (k_mu)  fastest v with use > k_mu\n");
  const std::vector<const char*> roads = {"soil-compacted",  "highway-dry", "highway-wet",
                                          "secondary-paved", "gravel",      "offroad-track"};
  for (const char* q : {"average", "expert", "novice"})
    for (const char* road : roads) {
      const DriveResult r = drive(road, q, 3, 1500.0, map);
      const double k_mu = driver::auto_driver_preset(q).k_mu;
      std::printf("%-16s  %-7s  %8.2f  %15.3f  %18.3f  %10.3f (%.2f)  %.2f\n", road, q, r.avg_kmh,
                  r.max_lateral_m, r.max_over_plan_mps, r.max_lateral_use, k_mu,
                  r.max_speed_over_kmu_mps);
      EXPECT_LT(r.max_lateral_m, 1.75) << road << " " << q;  // half a 3.5 m lane
      // The driver holds 6 % (at least 0.25 m/s) below its plan; the closest here (seed 3) is
      // 0.04 m/s below it. Over seeds 1-20 on all six roads the only excess is on the off-road
      // track's steepest descents (18-20 % on mud), where the wheels are at their friction
      // limit at the 1 m/s crawl: up to 0.16 m/s (docs/validation.md).
      EXPECT_LE(r.max_over_plan_mps, 0.0) << road << " " << q;
      if (std::string(q) == "novice" && std::string(road) == "offroad-track") {
        // The novice's k_μ = 0.4 is below the scrub of this vehicle's unsteered axles in the
        // track's tightest bends at any speed (NoviceCannotMeetItsKmuInTheTightestBends): there
        // it crawls, and only there (at the crawl speed of 1 m/s) does a wheel go beyond k_μ.
        EXPECT_LT(r.max_speed_over_kmu_mps, 1.25) << road << " " << q;
        EXPECT_LT(r.max_lateral_use, 1.0) << road << " " << q;  // and none slides
      } else {
        EXPECT_LE(r.max_lateral_use, k_mu) << road << " " << q;
      }
    }
}

// Independent of the driver: the paper's 8x8 turning steadily at 1 m/s on the off-road track's
// smallest radius (15 m) already uses more than the novice's k_μ = 0.4 on some wheel (the scrub
// of the axles the steering does not turn), on any friction level (the scrub's slip is set by
// the geometry).
TEST(AutoDriver, NoviceCannotMeetItsKmuInTheTightestBends) {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road("offroad-track", ".", diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  const double k_tight = 1.0 / def.curvature.min_radius_m;
  const core::VehicleModel model(core::paper_8x8(), {});
  for (const double mu : {0.3, 0.6}) {
    core::RoadPoint rp;
    rp.mu = mu;
    const core::ConstantRoute road(rp, 1e6);
    core::Outputs out;
    // Steering wheel turned until the path is as tight as the bend (bisection on the angle).
    double lo = 0.0, hi = 8.0, use = 0.0, k = 0.0;
    for (int it = 0; it < 30; ++it) {
      const double sw = 0.5 * (lo + hi);
      core::Simulator s2(model, road, {}, model.initial_state(1.0));
      for (int f = 0; f < 200; ++f) {  // 10 s: steady at this speed
        const double v = s2.state()[core::kVx];
        s2.step_frame({std::clamp(0.1 + 2.0 * (1.0 - v), -1.0, 1.0), sw, 0.0});
      }
      s2.evaluate(out);
      k = s2.state()[core::kYawRate] / std::hypot(s2.state()[core::kVx], s2.state()[core::kVy]);
      use = 0.0;
      for (int i = 0; i < model.layout().n_wheels; ++i) {
        const auto& w = out.wheel[i];
        ASSERT_GT(w.fz_n, 0.0) << "wheel " << i << " lifted";
        use = std::max(use, std::fabs(w.fy_n) / (w.mu * w.fz_n));
      }
      (k < k_tight ? lo : hi) = sw;
      if (hi - lo < 1e-3) break;
    }
    std::printf("mu %.1f: steady 1 m/s turn at k %.4f 1/m (R %.1f m): largest wheel use %.3f\n", mu,
                k, 1.0 / k, use);
    EXPECT_NEAR(k, k_tight, 0.02 * k_tight);
    EXPECT_GT(use, driver::auto_driver_preset("novice").k_mu);
  }
}
