// Speed of `iwdsim road fit` (docs/routes.md "Fitting road statistics"): fitting 100 km of
// measured road (marginals, autocorrelation at 100 lags, both correlation models for curvature
// and grade), and the per-road plan of an empirical marginal (Mehler correction).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "io/road_file.hpp"
#include "road/road_fit.hpp"
#include "road/statistical_route.hpp"

namespace {

// 100 km of straights and arcs (mean 60 m, half straight) and level/sloped stretches (150 m),
// every metre.
iwdsim::core::TableRoute measured_100km() {
  std::mt19937_64 rng(7);
  auto u = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<double> s;
  std::vector<iwdsim::core::RoadPoint> p;
  double k = 0, g = 0, k_end = 0, g_end = 0;
  for (int i = 0; i <= 100000; ++i) {
    if (i >= k_end) {
      k_end = i + 1 - 60.0 * std::log(1.0 - u());
      k = u() < 0.5 ? 0.0 : (u() < 0.5 ? -1.0 : 1.0) / (40.0 + 460.0 * u());
    }
    if (i >= g_end) {
      g_end = i + 1 - 150.0 * std::log(1.0 - u());
      g = u() < 0.5 ? 0.0 : (u() < 0.5 ? -1.0 : 1.0) * (0.01 + 0.05 * u());
    }
    s.push_back(i);
    p.push_back({k, g, 0.6, 0.02});
  }
  return {std::move(s), std::move(p)};
}

void BM_RoadFit100km(benchmark::State& state) {
  const iwdsim::core::TableRoute road = measured_100km();
  iwdsim::io::Diagnostics diag;
  const iwdsim::road::RoadDef surface = iwdsim::io::load_road("gravel", ".", diag);
  const std::vector<const iwdsim::core::Route*> routes = {&road};
  for (auto _ : state)
    benchmark::DoNotOptimize(iwdsim::road::fit_road(routes, surface, {}).road.harmonics);
}
BENCHMARK(BM_RoadFit100km)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PlanEmpiricalRoad(benchmark::State& state) {
  const iwdsim::core::TableRoute road = measured_100km();
  iwdsim::io::Diagnostics diag;
  const iwdsim::road::RoadDef surface = iwdsim::io::load_road("gravel", ".", diag);
  const std::vector<const iwdsim::core::Route*> routes = {&road};
  const iwdsim::road::RoadDef fitted = iwdsim::road::fit_road(routes, surface, {}).road;
  for (auto _ : state) benchmark::DoNotOptimize(iwdsim::road::plan_road(fitted).k_gaussian);
}
BENCHMARK(BM_PlanEmpiricalRoad)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
