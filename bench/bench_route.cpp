// Speed of typical routes (docs/model.md §6.1): evaluating all four route functions at a point,
// building the geometry, and writing a 100 km route CSV at 1 m spacing.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "io/road_file.hpp"
#include "io/route_export.hpp"
#include "road/route_geometry.hpp"
#include "road/statistical_route.hpp"

namespace {

iwdsim::road::RoadDef soil() {
  iwdsim::io::Diagnostics diag;
  return iwdsim::io::load_road("soil-compacted", ".", diag);
}

// All four functions k, grade, μ, f at one point (N = 64 harmonics each).
void BM_RouteAt(benchmark::State& state) {
  iwdsim::road::RoadDef road = soil();
  road.harmonics = static_cast<int>(state.range(0));
  road.grade.sigma_grade = 0.05;  // make the grade process live too
  road.grade.max_abs_grade = 0.2;
  road.mu_f_correlation = -0.3;
  const iwdsim::road::StatisticalRoute route(road, 1, INFINITY);
  double s = 12345.678;
  for (auto _ : state) {
    benchmark::DoNotOptimize(route.at(s));
    s += 0.37;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RouteAt)->Arg(16)->Arg(32)->Arg(64);

// The soil-compacted preset as shipped (no grade process, μ and f independent).
void BM_RouteAtSoilPreset(benchmark::State& state) {
  const iwdsim::road::StatisticalRoute route(soil(), 1, INFINITY);
  double s = 12345.678;
  for (auto _ : state) {
    benchmark::DoNotOptimize(route.at(s));
    s += 0.37;
  }
}
BENCHMARK(BM_RouteAtSoilPreset);

// Route construction from a seed (drawing 4·64 harmonics).
void BM_MakeRoute(benchmark::State& state) {
  const iwdsim::road::RoadDef road = soil();
  std::uint64_t seed = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(iwdsim::road::make_statistical_route(road, ++seed, 1e3));
}
BENCHMARK(BM_MakeRoute);

// Geometry at arbitrary points of an already integrated route.
void BM_GeometryAt(benchmark::State& state) {
  const iwdsim::road::StatisticalRoute route(soil(), 1, 1e4);
  iwdsim::road::RouteGeometry geo(route);
  geo.at(1e4);
  double s = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(geo.at(s));
    s = s > 9990 ? 0 : s + 7.31;
  }
}
BENCHMARK(BM_GeometryAt);

// The figure of docs/routes.md §6: a 100 km route integrated and written at 1 m spacing
// (100 001 rows).
void BM_WriteCsv100km(benchmark::State& state) {
  const iwdsim::road::RoadDef road = soil();
  const auto file = std::filesystem::temp_directory_path() / "iwdsim_bench_route.csv";
  for (auto _ : state) {
    const iwdsim::road::StatisticalRoute route(road, 1, 1e5);
    iwdsim::road::RouteGeometry geo(route);
    iwdsim::io::write_route_csv(file, route, geo, 1e5, 1.0);
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_WriteCsv100km)->Unit(benchmark::kMillisecond);

// OpenDRIVE export of a 10 km route.
void BM_WriteXodr10km(benchmark::State& state) {
  const iwdsim::road::RoadDef road = soil();
  const auto file = std::filesystem::temp_directory_path() / "iwdsim_bench_route.xodr";
  for (auto _ : state) {
    const iwdsim::road::StatisticalRoute route(road, 1, 1e4);
    iwdsim::road::RouteGeometry geo(route);
    benchmark::DoNotOptimize(
        iwdsim::io::write_route_xodr(file, route, geo, 1e4, {road.surface, road.lane_width_m}));
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_WriteXodr10km)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
