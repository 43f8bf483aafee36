// Route geometry: plan position, heading and elevation of the centre line by integration of
// k(s) and grade(s) (docs/model.md §6, docs/routes.md §3): ψ = ∫k ds, x = ∫cos ψ ds,
// y = ∫sin ψ ds, z = ∫grade/√(1+grade²) ds.
#pragma once

#include <deque>
#include <vector>

#include "core/route.hpp"

namespace iwdsim::road {

/// A point of the centre line. Frame: x, y plan (ISO 8855 ground frame, start of the route at the
/// origin heading along +x), z up; heading ψ counter-clockwise from +x.
struct PlanPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double heading_rad = 0.0;
};

/// Integrates a route's k(s) and grade(s) once, on nodes every `kStep_m`, with the classical
/// Runge–Kutta method (error below 1 mm over 10 km for road-like curvature), and interpolates
/// between nodes by cubic Hermite polynomials using the exact derivatives at the nodes.
/// The nodes are extended lazily up to the largest s asked for, so endless routes work (memory
/// 48 bytes per metre kept; forget_before drops what lies behind). Because of that, `at` and
/// `project` are not const and an instance must not be shared between threads without a lock. The
/// route must outlive this object. Below s = 0 the centre line continues straight along the start
/// heading; beyond the end of a finite route it follows the route's held end values (an arc of the
/// end curvature).
class RouteGeometry {
 public:
  static constexpr double kStep_m = 1.0;  ///< node spacing [m]
  explicit RouteGeometry(const core::Route& route);
  explicit RouteGeometry(core::Route&&) = delete;  // the route must outlive the geometry

  /// Centre-line point at arc length `s_m` [m].
  PlanPoint at(double s_m);

  /// Nearest point of the centre line to the plan point (x, y) [m].
  struct Projection {
    double s_m;        ///< arc length of the nearest centre-line point [m]
    double lateral_m;  ///< signed distance of (x, y) from the centre line, left positive [m]
  };
  /// Takes the closest 1 m node within ±`window_m` [m] of `s_guess_m` and refines it by Newton
  /// steps on (P − C(s))·T(s) = 0 to < 1e-9 m. Where the road passes twice within the window
  /// (hairpins), the closer branch wins: keep the guess good and the window small.
  Projection project(double x_m, double y_m, double s_guess_m, double window_m = 50.0);

  /// Arc length up to which nodes exist now [m].
  double integrated_to_m() const {
    return (static_cast<double>(first_ + nodes_.size()) - 1) * kStep_m;
  }

  /// Arc length from which nodes are kept [m] (0 until forget_before drops some).
  double kept_from_m() const { return static_cast<double>(first_) * kStep_m; }

  /// Drops the nodes before `s_m` [m] so that a user moving along the route keeps constant
  /// memory; `at` and `project` then throw std::out_of_range for what lies before them.
  void forget_before(double s_m);

 private:
  struct Node {
    double psi, x, y, z;  // state
    double k, dz;         // derivatives ψ' and z' at the node
  };
  void extend_to(double s_m);
  double dz_of(double s_m) const;
  const Node& node(std::size_t i) const;
  const core::Route& route_;
  std::deque<Node> nodes_;  // nodes first_, first_ + 1, ...
  std::size_t first_ = 0;
  double psi0_ = 0.0, dz0_ = 0.0;  // start direction, for s < 0
};

}  // namespace iwdsim::road
