// Route geometry by Runge–Kutta integration of k(s), grade(s) and Hermite interpolation
// (docs/model.md §6, docs/routes.md §3).
#include "road/route_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace iwdsim::road {

RouteGeometry::RouteGeometry(const core::Route& route) : route_(route) {
  const core::RoadPoint p = route_.at(0.0);
  nodes_.push_back({0.0, 0.0, 0.0, 0.0, p.curvature_per_m, dz_of(0.0)});
  psi0_ = 0.0;
  dz0_ = nodes_.front().dz;
}

void RouteGeometry::forget_before(double s_m) {
  while (nodes_.size() > 2 && static_cast<double>(first_ + 1) * kStep_m <= s_m) {
    nodes_.pop_front();
    ++first_;
  }
}

const RouteGeometry::Node& RouteGeometry::node(std::size_t i) const {
  if (i < first_)
    throw std::out_of_range("RouteGeometry: arc length " +
                            std::to_string(static_cast<double>(i) * kStep_m) +
                            " m lies before the part already forgotten");
  return nodes_[i - first_];
}

double RouteGeometry::dz_of(double s) const {
  const double g = route_.at(s).grade;
  return g / std::sqrt(1.0 + g * g);
}

void RouteGeometry::extend_to(double s_m) {
  if (!std::isfinite(s_m)) throw std::invalid_argument("RouteGeometry: s must be finite");
  const auto needed = static_cast<std::size_t>(std::ceil(s_m / kStep_m)) + 1;
  const double h = kStep_m;
  while (first_ + nodes_.size() < needed) {
    const Node a = nodes_.back();
    const double s0 = (static_cast<double>(first_ + nodes_.size()) - 1) * h;
    const core::RoadPoint pm = route_.at(s0 + 0.5 * h);
    const core::RoadPoint pe = route_.at(s0 + h);
    const double dzm = pm.grade / std::sqrt(1.0 + pm.grade * pm.grade);
    const double dze = pe.grade / std::sqrt(1.0 + pe.grade * pe.grade);
    // Classical RK4; k and dz depend on s only, so stages 2 and 3 share the mid-point values.
    const double k1 = a.k, k2 = pm.curvature_per_m, k4 = pe.curvature_per_m;
    const double psi2 = a.psi + 0.5 * h * k1;
    const double psi3 = a.psi + 0.5 * h * k2;
    const double psi4 = a.psi + h * k2;
    Node b;
    b.psi = a.psi + h / 6.0 * (k1 + 4.0 * k2 + k4);
    b.x =
        a.x +
        h / 6.0 * (std::cos(a.psi) + 2.0 * std::cos(psi2) + 2.0 * std::cos(psi3) + std::cos(psi4));
    b.y =
        a.y +
        h / 6.0 * (std::sin(a.psi) + 2.0 * std::sin(psi2) + 2.0 * std::sin(psi3) + std::sin(psi4));
    b.z = a.z + h / 6.0 * (a.dz + 4.0 * dzm + dze);
    b.k = k4;
    b.dz = dze;
    nodes_.push_back(b);
  }
}

PlanPoint RouteGeometry::at(double s) {
  if (s < 0.0) return {s * std::cos(psi0_), s * std::sin(psi0_), s * dz0_, psi0_};
  extend_to(s + kStep_m);
  const double q = s / kStep_m;
  const auto i = static_cast<std::size_t>(q);
  const Node& a = node(i);
  const Node& b = node(i + 1);
  const double t = q - static_cast<double>(i), h = kStep_m;
  // Cubic Hermite basis on [0, 1].
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
               h11 = t3 - t2;
  auto herm = [&](double va, double da, double vb, double db) {
    return h00 * va + h10 * h * da + h01 * vb + h11 * h * db;
  };
  PlanPoint p;
  p.heading_rad = herm(a.psi, a.k, b.psi, b.k);
  p.x_m = herm(a.x, std::cos(a.psi), b.x, std::cos(b.psi));
  p.y_m = herm(a.y, std::sin(a.psi), b.y, std::sin(b.psi));
  p.z_m = herm(a.z, a.dz, b.z, b.dz);
  return p;
}

RouteGeometry::Projection RouteGeometry::project(double x, double y, double s_guess,
                                                 double window_m) {
  const double lo_s = std::max(static_cast<double>(first_) * kStep_m, s_guess - window_m);
  const double hi_s = std::max(lo_s, s_guess + window_m);
  extend_to(hi_s + kStep_m);
  const auto lo = static_cast<std::size_t>(std::floor(lo_s / kStep_m));
  const auto hi = static_cast<std::size_t>(std::ceil(hi_s / kStep_m));
  // Nearest node within the window, then Newton refinement on the interpolated centre line.
  // One pass of a deque iterator over the window (it runs every frame: no bounds checks or
  // index arithmetic per node).
  node(lo);  // throws for a window before the forgotten part
  auto node_it = nodes_.cbegin() + static_cast<std::ptrdiff_t>(lo - first_);
  std::size_t best = lo;
  double best_d2 = 1e300;
  for (std::size_t i = lo; i <= hi; ++i, ++node_it) {
    const double dx = x - node_it->x, dy = y - node_it->y;
    if (const double d = dx * dx + dy * dy; d < best_d2) best_d2 = d, best = i;
  }
  double s = static_cast<double>(best) * kStep_m;
  for (int it = 0; it < 20; ++it) {
    const PlanPoint c = at(s);
    const double tx = std::cos(c.heading_rad), ty = std::sin(c.heading_rad);
    const double dx = x - c.x_m, dy = y - c.y_m;
    const double along = dx * tx + dy * ty;
    const double lateral = -dx * ty + dy * tx;
    // Curvature of the nearest node (it only scales the Newton step; no route evaluation).
    const double k = node(static_cast<std::size_t>(std::lround(s / kStep_m))).k;
    const double denom = std::max(0.1, 1.0 - k * lateral);
    const double step = std::clamp(along / denom, -kStep_m, kStep_m);
    s = std::max(s + step, static_cast<double>(first_) * kStep_m);
    if (std::abs(step) < 1e-10) break;
  }
  const PlanPoint c = at(s);
  const double lateral =
      -(x - c.x_m) * std::sin(c.heading_rad) + (y - c.y_m) * std::cos(c.heading_rad);
  return {s, lateral};
}

}  // namespace iwdsim::road
