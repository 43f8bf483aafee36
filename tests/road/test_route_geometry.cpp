// Route geometry (docs/model.md §6, docs/routes.md §3) against closed forms: circle, sinusoidal
// curvature (Jacobi–Anger / Bessel series), constant grade; projection of points onto the centre
// line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "road/route_geometry.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::road {
namespace {

constexpr double kPi = std::numbers::pi;

// k(s) = A cos(ωs), constant grade g: a meandering road with a closed-form centre line.
class MeanderRoute final : public core::Route {
 public:
  MeanderRoute(double a, double w, double g) : a_(a), w_(w), g_(g) {}
  core::RoadPoint at(double s) const override { return {a_ * std::cos(w_ * s), g_, 0.5, 0.02}; }
  double length_m() const override { return INFINITY; }

 private:
  double a_, w_, g_;
};

// ψ = c sin θ, θ = ωs, c = A/ω. Jacobi–Anger: cos(c sin θ) = J0 + 2Σ J_2n cos 2nθ,
// sin(c sin θ) = 2Σ J_{2n+1} sin (2n+1)θ; integrated term by term.
struct MeanderTruth {
  double a, w, g;
  double j[64];  // J_n(A/ω)
  MeanderTruth(double a_, double w_, double g_) : a(a_), w(w_), g(g_) {
    for (int n = 0; n < 64; ++n) j[n] = std::cyl_bessel_j(static_cast<double>(n), a / w);
  }
  PlanPoint at(double s) const {
    double x = j[0] * s, y = 0;
    for (int n = 1; n < 30; ++n) x += 2 * j[2 * n] * std::sin(2 * n * w * s) / (2 * n * w);
    for (int n = 0; n < 30; ++n) {
      const int m = 2 * n + 1;
      y += 2 * j[m] * (1 - std::cos(m * w * s)) / (m * w);
    }
    return {x, y, s * g / std::sqrt(1 + g * g), a / w * std::sin(w * s)};
  }
};

TEST(RouteGeometry, MeanderMatchesBesselSeriesWithin1mmOver10km) {
  // Amplitude 1/30 m⁻¹ (the soil road's minimum radius), wavelength 300 m: ψ swings ±91°.
  const double a = 1.0 / 30, w = 2 * kPi / 300, g = 0.05;
  const MeanderRoute route(a, w, g);
  RouteGeometry geo(route);
  const MeanderTruth truth(a, w, g);
  double max_pos = 0, max_psi = 0, max_z = 0;
  for (int i = 0; i <= 40000; ++i) {
    const double s = i * 0.25 + 0.013;  // between nodes too
    const PlanPoint p = geo.at(s), t = truth.at(s);
    max_pos = std::max(max_pos, std::hypot(p.x_m - t.x_m, p.y_m - t.y_m));
    max_psi = std::max(max_psi, std::abs(p.heading_rad - t.heading_rad));
    max_z = std::max(max_z, std::abs(p.z_m - t.z_m));
  }
  std::printf("meander over 10 km: max position error %.3g m, heading %.3g rad, z %.3g m\n",
              max_pos, max_psi, max_z);
  EXPECT_LT(max_pos, 1e-4);  // required: 0.1 m; printed 6.3e-6 m
  EXPECT_LT(max_psi, 1e-8);  // printed 6.9e-10 rad
  EXPECT_LT(max_z, 1e-9);    // printed 4.2e-11 m
}

TEST(RouteGeometry, CircleOfMinimumRadiusClosesOnItself) {
  const double r = 30.0;
  const core::ConstantRoute route({1.0 / r, 0.0, 0.8, 0.015}, INFINITY);
  RouteGeometry geo(route);
  double max_err = 0;
  for (int i = 0; i <= 10000; ++i) {
    const double s = i * 1.0 + 0.5;
    const PlanPoint p = geo.at(s);
    max_err = std::max(max_err,
                       std::hypot(p.x_m - r * std::sin(s / r), p.y_m - r * (1 - std::cos(s / r))));
  }
  std::printf("circle R=30 m over 10 km: max position error %.3g m\n", max_err);
  EXPECT_LT(max_err, 1e-6);  // printed 9.7e-8 m
}

TEST(RouteGeometry, ProjectionRecoversArcLengthAndLateralOffset) {
  RoadDef road;
  const StatisticalRoute route(road, 11, 3000.0);
  RouteGeometry geo(route);
  double max_ds = 0, max_dl = 0;
  for (int i = 1; i < 280; ++i) {
    const double s = i * 10.0 + 0.37, lat = ((i % 7) - 3) * 1.1;  // within ±3.3 m, < R_min
    const PlanPoint c = geo.at(s);
    const double x = c.x_m - lat * std::sin(c.heading_rad),
                 y = c.y_m + lat * std::cos(c.heading_rad);
    const auto pr = geo.project(x, y, s + 4.0);  // guess 4 m off
    max_ds = std::max(max_ds, std::abs(pr.s_m - s));
    max_dl = std::max(max_dl, std::abs(pr.lateral_m - lat));
  }
  std::printf("projection: max |ds| %.3g m, max |d lateral| %.3g m\n", max_ds, max_dl);
  EXPECT_LT(max_ds, 1e-9);  // printed 2.3e-13 m (Newton stops at 1e-10 m steps)
  EXPECT_LT(max_dl, 1e-9);
}

TEST(RouteGeometry, BeforeTheStartTheLineContinuesStraight) {
  const core::ConstantRoute route({0.01, 0.1, 0.8, 0.015}, 100.0);
  RouteGeometry geo(route);
  const PlanPoint p = geo.at(-10.0);
  EXPECT_DOUBLE_EQ(p.x_m, -10.0);
  EXPECT_DOUBLE_EQ(p.y_m, 0.0);
  EXPECT_NEAR(p.z_m, -10.0 * 0.1 / std::sqrt(1.01), 1e-12);
}

}  // namespace
}  // namespace iwdsim::road
