// GPS tracks as routes (docs/routes.md §8): GPX 1.0/1.1 and CSV tracks of latitude, longitude
// and elevation, projected onto a local transverse Mercator plane with PROJ, smoothed
// (road/track_smoothing) and tabulated as a core::TableRoute; the scenario key
// `route: { gps: ... }` (docs/interface.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "io/diagnostics.hpp"
#include "io/yaml_reader.hpp"
#include "road/track_smoothing.hpp"

namespace iwdsim::io {

/// At most this many points in a track (GPX trkpt/rtept, CSV rows): a day of 1 Hz logging is
/// 86 400; a million points at 5 m is 5000 km of road.
inline constexpr std::size_t kMaxTrackPoints = 1'000'000;
/// A GPX file is at most 256 MiB (a million points at up to ~250 bytes each).
inline constexpr std::uintmax_t kMaxGpxBytes = 256u << 20;
/// A track is at most this long in plan [m] (2000 km): its table has a row every 0.5 m, and the
/// import holds about a dozen numbers per row (some 0.5 GB at the limit).
inline constexpr double kMaxTrackLength_m = 2e6;
/// No point of a track may lie farther than this east–west from the track's central meridian
/// [m]: the transverse Mercator plane's scale there is 1 + (x/R)²/2, 4.9·10⁻⁴ at 200 km.
inline constexpr double kMaxTrackHalfWidth_m = 200e3;

/// One point as read: geodetic WGS 84 latitude and longitude [deg], elevation [m]; μ and f [-]
/// from the point's extensions or columns, NaN when not given; `line` its line in the file.
struct GpsPoint {
  double lat_deg = 0.0, lon_deg = 0.0, ele_m = 0.0;
  double mu = std::numeric_limits<double>::quiet_NaN();
  double f = std::numeric_limits<double>::quiet_NaN();
  int line = 0;
};

/// Reads a track: GPX when the name ends in .gpx (any case), CSV otherwise. Every problem is
/// recorded in `diag` at its file and line; the points are returned only when there was none.
std::vector<GpsPoint> read_gps_track(const std::filesystem::path& file, Diagnostics& diag);
/// The same from GPX text in memory (`name` is the file shown in diagnostics).
std::vector<GpsPoint> parse_gpx(const std::string& text, const std::string& name,
                                Diagnostics& diag);

/// The local plane of a track: transverse Mercator on WGS 84, scale 1 on the central meridian,
/// centred on the middle of the track's latitude and (unwrapped) longitude ranges.
struct TrackPlane {
  double lat0_deg = 0.0, lon0_deg = 0.0;
  std::vector<road::TrackPoint> points;  ///< x east, y north, z the elevation [m]
};

/// Projects the points with PROJ. Refuses (in `diag`, at `file` and the point's line) a point
/// beyond kMaxTrackHalfWidth_m of the central meridian; returns the plane only without problems.
TrackPlane project_track(const std::vector<GpsPoint>& points, const std::string& file,
                         Diagnostics& diag);

/// A GPS route as a scenario gives it, and what the import measured (for the description).
struct GpsRoute {
  std::shared_ptr<const core::TableRoute> route;  ///< null when there were problems
  road::SmoothedTrack track;                      ///< the table's source (s_m and road emptied)
  std::size_t points = 0;                         ///< points read
  std::string surface;                            ///< the surface label (preset's, or "asphalt")
  double lane_width_m = 0.0;                      ///< the preset's, or 0 when none was named
  double mu = 0.0, f = 0.0;                       ///< where the track gives none [-]
};

/// Reads the mapping of `route: { gps: { file, surface | mu, f, smoothing: {...} } }`;
/// relative paths against `base`. Problems go to the reader's diagnostics.
GpsRoute read_gps_route(MapReader& g, const std::filesystem::path& base);

/// The whole import of a file with the given smoothing and surface (tests, benchmarks): read,
/// project, smooth, tabulate. Problems in `diag`, then a null route.
GpsRoute import_gps_route(const std::filesystem::path& file, const road::SmoothingParams& p,
                          double mu, double f, Diagnostics& diag);

/// The smoothing keys (`route.gps.smoothing`): window_m, elevation_window_m, degree.
const core::ParamTable<road::SmoothingParams>& gps_smoothing_params();

}  // namespace iwdsim::io
