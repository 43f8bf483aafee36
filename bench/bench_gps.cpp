// Speed of the GPS track import (docs/routes.md §8): a generated 100 km track, a point every
// 5 m (20 001 points), read from GPX or CSV, projected with PROJ, smoothed and tabulated every
// 0.5 m (200 001 rows). docs/routes.md §8.5 quotes the figures; the bound is 2 s.
#include <benchmark/benchmark.h>
#include <geodesic.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/gps_track.hpp"

namespace {

namespace fs = std::filesystem;

// A winding 100 km road from (48° N, 11° E): the azimuth swings ±60° over 3 km, the elevation
// ±30 m over 4 km; the points are stepped along geodesics.
fs::path write_track(bool gpx) {
  const fs::path file =
      fs::temp_directory_path() / (gpx ? "iwdsim-bench-100km.gpx" : "iwdsim-bench-100km.csv");
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1 / 298.257223563);
  std::ofstream out(file);
  out << (gpx ? "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\"><trk><trkseg>\n" : "lat,lon,ele\n");
  double lat = 48.0, lon = 11.0;
  for (int i = 0; i <= 20000; ++i) {
    const double s = 5.0 * i;
    const double ele = 500.0 + 30.0 * std::sin(2 * M_PI * s / 4000.0);
    char buf[160];
    if (gpx)
      std::snprintf(buf, sizeof buf, "<trkpt lat=\"%.9f\" lon=\"%.9f\"><ele>%.2f</ele></trkpt>\n",
                    lat, lon, ele);
    else
      std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.2f\n", lat, lon, ele);
    out << buf;
    const double az = 45.0 + 60.0 * std::sin(2 * M_PI * s / 3000.0);
    double a2 = 0;
    geod_direct(&g, lat, lon, az, 5.0, &lat, &lon, &a2);
  }
  if (gpx) out << "</trkseg></trk></gpx>\n";
  return file;
}

void import(benchmark::State& state, bool gpx) {
  const fs::path file = write_track(gpx);
  iwdsim::road::SmoothingParams p;  // the scenario's defaults, on the road grid
  double length = 0;
  for (auto _ : state) {
    iwdsim::io::Diagnostics diag;
    const auto r = iwdsim::io::import_gps_route(file, p, 0.8, 0.015, diag);
    if (!r.route)
      state.SkipWithError(diag.to_string().c_str());
    else
      length = r.route->length_m();
    benchmark::DoNotOptimize(length);
  }
  state.counters["length_km"] = length / 1e3;
  fs::remove(file);
}

void BM_GpsImport100kmGpx(benchmark::State& state) {
  import(state, true);
}
void BM_GpsImport100kmCsv(benchmark::State& state) {
  import(state, false);
}
BENCHMARK(BM_GpsImport100kmGpx)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GpsImport100kmCsv)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
