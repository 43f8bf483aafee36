// libFuzzer target of the GPX reader (docs/fuzzing.md, docs/routes.md §8): every input is parsed
// as GPX text in memory (io::parse_gpx); a track it accepts is projected (io::project_track, PROJ)
// and, when at least 1 m long, smoothed into a route (road::smooth_track) whose functions are
// sampled. Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the
// documented refusals (diagnostics, InputError, invalid_argument) are normal (fuzz_common.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "io/gps_track.hpp"
#include "road/track_smoothing.hpp"

namespace {

using namespace iwdsim;

void as_gpx(const std::string& text) {
  io::Diagnostics diag;
  const std::vector<io::GpsPoint> pts = io::parse_gpx(text, "fuzz.gpx", diag);
  (void)diag.to_string();
  if (pts.empty()) return;
  const io::TrackPlane plane = io::project_track(pts, "fuzz.gpx", diag);
  if (!diag.empty()) return;
  double length = 0.0;
  for (std::size_t i = 1; i < plane.points.size(); ++i)
    length += std::hypot(plane.points[i].x_m - plane.points[i - 1].x_m,
                         plane.points[i].y_m - plane.points[i - 1].y_m);
  if (!(length >= 1.0) || length > 2e5) return;  // as import_gps_route; a bounded table
  const road::SmoothedTrack t = road::smooth_track(plane.points, road::SmoothingParams{});
  const auto route = road::to_table_route(t, 0.8, 0.015);
  const double len = route->length_m();
  for (double s : {-1.0, 0.0, 0.25, len / 2, len, len + 1.0}) (void)route->at(s);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] { as_gpx(text); });
  return 0;
}
