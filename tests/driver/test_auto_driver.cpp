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
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

struct DriveResult {
  double max_lateral_m = 0, max_lateral_use = 0, max_over_plan_mps = -1e9, avg_kmh = 0;
  double max_speed_over_kmu_mps = 0;  // fastest speed at which a wheel used more than k_μ
};

DriveResult drive(const std::string& preset, const std::string& qualification, std::uint64_t seed,
                  double length_m, sim::HandlingMaps& maps) {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road(preset, ".", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  sim::Scenario sc;
  sc.vehicle = core::paper_8x8();
  sc.route = road::make_statistical_route(def, seed, length_m + 100.0);
  sc.driver.type = sim::DriverKind::kAuto;
  sc.driver.auto_params = driver::auto_driver_preset(qualification);
  sc.stop.distance_m = length_m;
  sc.stop.time_s = 3600.0;
  sim::Session session(sc, maps);
  const auto& drv = dynamic_cast<const driver::AutoDriver&>(session.driver());
  const auto& model = session.model();
  DriveResult r;
  const double k_mu = sc.driver.auto_params.k_mu;
  bool started = false;
  while (!session.done()) {
    const double v0 = session.state().speed_mps();
    session.step();
    // The limit the driver planned at the frame start, against the speed it had there.
    r.max_over_plan_mps = std::max(r.max_over_plan_mps, v0 - drv.planned_speed_mps());
    r.max_lateral_m = std::max(r.max_lateral_m, std::fabs(drv.lateral_offset_m()));
    const core::StateView y = session.state();
    const core::Outputs& out = session.outputs();
    // Starting from rest the slip limiter owns the wheels: counted from the first 2 m/s on, at
    // every speed above a walk (crawls through the tightest bends included).
    started = started || y.vx_mps() > 2.0;
    if (started && y.vx_mps() > 0.3)
      for (int i = 0; i < model.layout().n_wheels; ++i) {
        const auto& w = out.wheel[i];
        if (!(w.fz_n > 0)) continue;
        const double use = std::fabs(w.fy_n) / (w.mu * w.fz_n);
        r.max_lateral_use = std::max(r.max_lateral_use, use);
        if (use > k_mu)
          r.max_speed_over_kmu_mps = std::max(r.max_speed_over_kmu_mps, y.speed_mps());
      }
  }
  r.avg_kmh = session.state().distance_m() / session.time_s() * 3.6;
  return r;
}

// Average speeds [km/h] on seed 3, 1500 m, as measured when the test was written.
double reference_kmh(const std::string& road, const std::string& q) {
  struct Row {
    const char* road;
    double average, expert, novice;
  };
  static const Row rows[] = {
      {"soil-compacted", 32.99, 37.65, 24.18}, {"highway-dry", 77.03, 77.20, 76.40},
      {"highway-wet", 76.36, 76.88, 75.25},    {"secondary-paved", 66.86, 72.78, 55.94},
      {"gravel", 39.26, 44.57, 32.37},         {"offroad-track", 8.97, 15.08, 4.80}};
  for (const Row& r : rows)
    if (road == r.road) return q == "average" ? r.average : q == "expert" ? r.expert : r.novice;
  ADD_FAILURE() << "no reference for " << road;
  return 0.0;
}

}  // namespace

TEST(AutoDriver, StaysOnThePresetRoadsBelowItsPlan) {
  sim::HandlingMaps maps;  // one map for the 18 runs
  std::printf(
      "road              driver   avg km/h  max |lateral| m  max v - v_plan m/s  max wheel lateral "
      "use (k_mu)  fastest v with use > k_mu\n");
  const std::vector<const char*> roads = {"soil-compacted",  "highway-dry", "highway-wet",
                                          "secondary-paved", "gravel",      "offroad-track"};
  for (const char* q : {"average", "expert", "novice"})
    for (const char* road : roads) {
      const DriveResult r = drive(road, q, 3, 1500.0, maps);
      const double k_mu = driver::auto_driver_preset(q).k_mu;
      std::printf("%-16s  %-7s  %8.2f  %15.3f  %18.3f  %10.3f (%.2f)  %.2f\n", road, q, r.avg_kmh,
                  r.max_lateral_m, r.max_over_plan_mps, r.max_lateral_use, k_mu,
                  r.max_speed_over_kmu_mps);
      EXPECT_LT(r.max_lateral_m, 1.75) << road << " " << q;  // half a 3.5 m lane
      // Progress: at least 80 % of the average speed this driver reached when the test was
      // written (a driver that stands still or crawls everywhere would keep every other bound).
      EXPECT_GE(r.avg_kmh, 0.8 * reference_kmh(road, q)) << road << " " << q;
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
  EXPECT_EQ(maps.measured(), 1);  // shared by all 18 runs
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
  sim::HandlingMaps maps;  // the sessions' drivers are the test's inputs: no map is measured
  for (const double mu : {0.3, 0.6}) {
    core::RoadPoint rp;
    rp.mu = mu;
    // Steering wheel turned until the path is as tight as the bend (bisection on the angle).
    double lo = 0.0, hi = 8.0, use = 0.0, k = 0.0;
    for (int it = 0; it < 30; ++it) {
      const double sw = 0.5 * (lo + hi);
      sim::Scenario sc;
      sc.vehicle = core::paper_8x8();
      sc.route = std::make_shared<const core::ConstantRoute>(rp, 1e6);
      sc.initial_speed_mps = 1.0;
      sc.stop.time_s = 2.0;  // 200 frames: steady at this speed
      sim::Session s2(sc, maps);
      while (!s2.done()) {
        const double v = s2.state().vx_mps();
        s2.step({std::clamp(0.1 + 2.0 * (1.0 - v), -1.0, 1.0), sw, 0.0});
      }
      const core::Outputs& out = s2.outputs();
      k = s2.state().yaw_rate_radps() / s2.state().speed_mps();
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
