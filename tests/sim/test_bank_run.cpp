// A banked road over a run (docs/model.md §1, "Bank angle"): the bank's work, in the grade's
// energy integral, must close the energy balance of summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "../cli/cli_fixture.hpp"
#include "core/route.hpp"
#include "io/scenario.hpp"
#include "sim/handling_maps.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

TEST(BankAngle, EnergyBalanceClosesOnABankedBend) {
  // The truck coasting through a left bend banked by 0.08 rad, on a route with the bank
  // changing along it: the bank's work (in the grade's integral) closes the balance.
  const std::filesystem::path d = test::scratch("bank-energy");
  test::write_text(d / "s.yaml", "vehicle: " + std::string(IWDSIM_SOURCE_DIR) +
                                     "/vehicles/truck-4x4.yaml\n"
                                     "route: { constant: { length_m: 400 } }\n"
                                     "driver: { type: open_loop, h: [[0, 0.3], [4, 0]] }\n"
                                     "initial: { speed_kmh: 40 }\n"
                                     "output: { rate_hz: 0 }\nstop: { time_s: 12 }\n");
  sim::Scenario s = io::load_scenario(d / "s.yaml", {});
  std::vector<double> at{0.0, 50.0, 150.0, 250.0, 400.0};
  std::vector<core::RoadPoint> points(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    points[i].curvature_per_m = i == 2 || i == 3 ? 1.0 / 80.0 : 0.0;
    points[i].bank_rad = i == 0 ? 0.0 : 0.08;
  }
  s.route = std::make_shared<core::TableRoute>(at, points);
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  while (!session.done()) session.step();
  const sim::RunResult r = session.finish();
  std::printf("energy balance on the banked bend: relative error %.3e, lateral speed %.4f m/s\n",
              r.energy.relative_error, session.state().vy_mps());
  EXPECT_LT(std::fabs(r.energy.relative_error), 5e-7);
}
