// Route: road functions of arc length along the centre line (docs/model.md §6).
// A route gives curvature k(s), grade(s) = tan α, maximum friction μ(s) and rolling resistance
// f(s).
#pragma once

#include <limits>
#include <memory>
#include <vector>

namespace iwdsim::core {

/// Road properties at one point of the centre line.
struct RoadPoint {
  double curvature_per_m = 0.0;  ///< plan-view curvature k [1/m], positive turning left
  double grade = 0.0;            ///< tan α [-], positive uphill in the direction of travel
  double mu = 0.8;               ///< maximum tyre–road friction coefficient μ_max [-]
  double f = 0.015;              ///< rolling-resistance coefficient [-]
  /// Bank (superelevation) angle φ [rad]: roll of the road's cross-section about the direction
  /// of travel, positive with the left side higher (OpenDRIVE's sign). docs/model.md §1.
  double bank_rad = 0.0;
};

/// A route is an immutable set of functions of arc length s [m] (docs/model.md §6).
/// Implementations must be thread-compatible: `at` is const and has no hidden state.
class Route {
 public:
  virtual ~Route() = default;
  /// Road functions at arc length `s_m` [m]. Below 0 or beyond length_m() the value at the
  /// nearest end is returned (finite routes) or the function continues (endless routes).
  virtual RoadPoint at(double s_m) const = 0;
  /// Length of the route [m]; +infinity for an endless route.
  virtual double length_m() const = 0;
};

/// Constant road, e.g. a test track.
class ConstantRoute final : public Route {
 public:
  ConstantRoute(RoadPoint point, double length_m) : point_(point), length_m_(length_m) {}
  RoadPoint at(double) const override { return point_; }
  double length_m() const override { return length_m_; }

 private:
  RoadPoint point_;
  double length_m_;
};

/// Tabulated road (route file, docs/model.md §6.3), values linearly interpolated in s, held
/// beyond the ends.
class TableRoute final : public Route {
 public:
  /// `s_m` must be strictly increasing and the same size as `points` (at least one point).
  TableRoute(std::vector<double> s_m, std::vector<RoadPoint> points);
  RoadPoint at(double s_m) const override;
  double length_m() const override { return s_.back(); }
  const std::vector<double>& s_m() const { return s_; }
  const std::vector<RoadPoint>& points() const { return points_; }

 private:
  std::vector<double> s_;
  std::vector<RoadPoint> points_;
};

}  // namespace iwdsim::core
