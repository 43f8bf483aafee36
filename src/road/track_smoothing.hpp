// Routes from measured tracks (docs/routes.md §8): a polyline of plane points (x, y, z) [m] —
// a GPS track projected by io/gps_track — is resampled at uniform spacing over its plan-view
// chord length, smoothed by Savitzky–Golay filters of windows given in metres, and turned into
// the road functions of a core::TableRoute: curvature from the smoothed plane curve, grade from
// the smoothed elevation. Pure math, no files.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "core/route.hpp"

namespace iwdsim::road {

/// One measured point in a local plane: x east, y north, z up [m]. μ and f are the point's own
/// surface values [-] where the track gives them, NaN where the route's defaults apply.
struct TrackPoint {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double mu = std::numeric_limits<double>::quiet_NaN();
  double f = std::numeric_limits<double>::quiet_NaN();
};

/// Smoothing of a track (docs/routes.md §8.2). Defaults and ranges: gps_smoothing_params() in
/// io/gps_track.cpp, the one table of the scenario keys.
struct SmoothingParams {
  /// Window of the plan-view filter (x, y) [m]: a polynomial is fitted over this length.
  double window_m = 40.0;
  /// Window of the elevation filter (z) [m]; GPS elevation is noisier than position.
  double elevation_window_m = 200.0;
  /// Degree of the fitted polynomials [-] (2…6).
  int degree = 3;
  /// Spacing of the uniform resampling and of the route's table [m]: the road grid's
  /// (core::RoadGrid::kStep_m), so that the wheels read the table's own samples.
  double step_m = 0.5;
};

/// Points closer than this in plan to the previous kept point are dropped as duplicates [m].
inline constexpr double kDuplicateDistance_m = 0.01;

/// Savitzky–Golay weights: the `deriv`-th derivative, at sample `at` (0…n−1) of a window of `n`
/// uniform samples, of the least-squares polynomial of `degree` through them, per unit sample
/// spacing. n > degree >= deriv.
std::vector<double> savitzky_golay_weights(std::size_t n, int degree, int deriv, std::size_t at);

/// Savitzky–Golay filter of uniform samples `y` spaced `h_m` [m]: the `deriv`-th derivative
/// [unit of y / m^deriv] of the polynomial of `degree` fitted over the `half`·2+1 samples
/// centred on each; within `half` of an end, the polynomial fitted on the first (last) window
/// is evaluated there. y.size() >= 2·half + 1 > degree.
std::vector<double> savitzky_golay(const std::vector<double>& y, std::size_t half, int degree,
                                   int deriv, double h_m);

/// A track smoothed and resampled: the route's table and what the import measured.
struct SmoothedTrack {
  std::vector<double> s_m;            ///< arc length of the smoothed plan curve [m], step_m apart
  std::vector<core::RoadPoint> road;  ///< road functions at s_m (μ, f NaN where not given)
  double raw_length_m = 0.0;          ///< plan-view length of the polyline as measured [m]
  double length_m = 0.0;              ///< plan-view length of the smoothed curve [m]
  double gain_m = 0.0;                ///< elevation gain of the smoothed profile [m]
  std::size_t dropped_duplicates = 0;
  std::size_t window_samples = 0, elevation_window_samples = 0;  ///< 2·half + 1 as used
};

/// Smooths `points` (at least two distinct in plan; the caller checks the length is at least
/// 2·step_m). Curvature k = (x′y″ − y′x″)/(x′² + y′²)^{3/2}, positive turning left (counter-
/// clockwise seen from above); grade = z′/|(x′, y′)|, the rise per plan-view length (tan α);
/// derivatives of the fitted polynomials in the resampling parameter.
SmoothedTrack smooth_track(const std::vector<TrackPoint>& points, const SmoothingParams& p);

/// The table route of a smoothed track; μ, f NaN in it become `mu`, `f`.
std::unique_ptr<core::TableRoute> to_table_route(const SmoothedTrack& t, double mu, double f);

}  // namespace iwdsim::road
