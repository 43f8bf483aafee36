// OpenDRIVE plan-view geometry and lane centres (docs/routes.md, "Importing OpenDRIVE") against
// closed forms: the Fresnel integrals of a clothoid, the arc length of a parabola, the radius of
// a lane beside an arc, a closed circle; the curvature of a widening lane against the circle
// through three of its points. Residuals are printed; tolerances sit about ten times above them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "road/opendrive_geometry.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::road {
namespace {

constexpr double kPi = std::numbers::pi;

OpenDriveRoad one_record_road(PlanGeometry g, double length_m) {
  OpenDriveRoad r;
  r.id = "1";
  r.length_m = length_m;
  r.plan.push_back(std::move(g));
  return r;
}

TEST(OpenDriveGeometry, ClothoidEndsOnTheFresnelIntegrals) {
  // k from 0 to 0.01 1/m over 100 m: ψ = 5e-5 s², x = ∫cos ψ, y = ∫sin ψ (Fresnel integrals,
  // values to 1e-6 m from the tables of C and S).
  const PlanGeometry g = PlanGeometry::spiral({0, 0, 0, 0, 100}, 0.0, 0.01);
  const PlanPose e = g.at(100.0);
  const double dx = e.x_m - 97.528769, dy = e.y_m - 16.371405;
  std::printf("clothoid end residual: dx %.3g m, dy %.3g m (table rounded to 5e-7 m)\n", dx, dy);
  EXPECT_NEAR(e.x_m, 97.528769, 1e-6);
  EXPECT_NEAR(e.y_m, 16.371405, 1e-6);
  EXPECT_NEAR(e.heading_rad, 0.5, 1e-15);
  EXPECT_NEAR(e.curvature_per_m, 0.01, 1e-15);
  // Midway, a point of the same integrals from another start: the spiral from s = 50 on, shifted.
  const PlanGeometry rest =
      PlanGeometry::spiral({50, g.at(50).x_m, g.at(50).y_m, g.at(50).heading_rad, 50}, 0.005, 0.01);
  EXPECT_NEAR(rest.at(50).x_m, e.x_m, 1e-9);
  EXPECT_NEAR(rest.at(50).y_m, e.y_m, 1e-9);
}

TEST(OpenDriveGeometry, ParamPoly3LengthIsTheParabolasArc) {
  // v = 0.005 u², u in [0, 50]: ∫√(1 + (0.01u)²) du = (x√(1+x²) + asinh x)/(2a), a = 0.01, x = 0.5.
  const double truth = (0.5 * std::sqrt(1.25) + std::asinh(0.5)) / 0.02;
  ParamPoly3 c{0, 1, 0, 0, 0, 0, 0.005, 0, 50.0};
  const double len = param_poly3_length_m(c);
  std::printf("paramPoly3 length %.9f m, closed form %.9f m, residual %.3g m\n", len, truth,
              len - truth);
  EXPECT_NEAR(truth, 52.011441, 5e-7);
  EXPECT_NEAR(len, truth, 1e-12);
  // The same curve, normalized (p in [0, 1]: U = 50p, V = 12.5p²), and as a poly3.
  ParamPoly3 n{0, 50, 0, 0, 0, 0, 12.5, 0, 1.0};
  EXPECT_NEAR(param_poly3_length_m(n), truth, 1e-12);
  const PlanGeometry pp = PlanGeometry::param_poly3({0, 0, 0, 0, truth}, n);
  const PlanGeometry p3 = PlanGeometry::poly3({0, 0, 0, 0, truth}, 0, 0, 0.005, 0);
  double worst = 0.0;
  for (double u = 0; u <= truth; u += truth / 37) {
    const PlanPose a = pp.at(u), b = p3.at(u);
    worst = std::max(worst, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
    // On the parabola: y = 0.005 x², heading atan(0.01 x), curvature 0.01/(1 + (0.01x)²)^1.5.
    EXPECT_NEAR(a.y_m, 0.005 * a.x_m * a.x_m, 1e-9);
    EXPECT_NEAR(a.heading_rad, std::atan(0.01 * a.x_m), 1e-12);
    EXPECT_NEAR(a.curvature_per_m, 0.01 / std::pow(1 + 1e-4 * a.x_m * a.x_m, 1.5), 1e-12);
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(pp.at(truth).x_m, 50.0, 1e-8);
  EXPECT_NEAR(p3.at(truth).x_m, 50.0, 1e-8);
  // Arc length along the record is arc length: a point at u lies u along the curve.
  const double x = pp.at(20.0).x_m, a = 0.01 * x;
  EXPECT_NEAR((a * std::sqrt(1 + a * a) + std::asinh(a)) / 0.02, 20.0, 1e-8);
}

TEST(OpenDriveGeometry, RightLaneOfALeftArcRunsOutside) {
  // A left arc of radius 100 m; lane −1, 3.5 m wide: its centre 1.75 m right, at radius 101.75.
  OpenDriveRoad r = one_record_road(PlanGeometry::arc({0, 0, 0, 0, 100}, 0.01), 100);
  LaneSection sec;
  sec.widths[-1].records.push_back({0, 3.5, 0, 0, 0});
  sec.widths[1].records.push_back({0, 3.0, 0, 0, 0});
  r.sections.push_back(sec);
  double worst = 0.0;
  for (double s = 0; s <= 100; s += 2.5) {
    const PlanPose p = r.lane_point(-1, s);
    worst = std::max(worst, std::abs(std::hypot(p.x_m, p.y_m - 100.0) - 101.75));
  }
  const SampledChain c = sample_chain({{&r, false, -1}}, 0.5, 0.8, 0.015);
  std::printf("lane -1 radius residual %.3g m; length %.12g m (101.75 m)\n", worst,
              c.route->length_m());
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(c.route->length_m(), 101.75, 1e-11);
  EXPECT_NEAR(c.route->at(40).curvature_per_m, 1.0 / 101.75, 1e-12);
  EXPECT_NEAR(c.widths.lane_width_at(30), 3.5, 1e-12);
  EXPECT_NEAR(c.widths.road_width_at(30), 6.5, 1e-12);
  // Lane 1, left: at radius 98.5; driven against s (reversed), a right turn of radius 98.5.
  const SampledChain back = sample_chain({{&r, true, 1}}, 0.5, 0.8, 0.015);
  EXPECT_NEAR(back.route->length_m(), 98.5, 1e-9);
  EXPECT_NEAR(back.route->at(40).curvature_per_m, -1.0 / 98.5, 1e-12);
}

TEST(OpenDriveGeometry, FullCircleClosesOnItself) {
  const double len = 600.0 * kPi;  // radius 300 m
  const OpenDriveRoad r = one_record_road(PlanGeometry::arc({0, 10, -5, 0.3, len}, 1.0 / 300), len);
  const PlanPose a = r.reference_at(0), b = r.reference_at(len);
  const double gap = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const SampledChain c = sample_chain({{&r, false, 0}}, 0.5, 0.8, 0.015);
  // The route's own centre line, integrated from its curvature (RouteGeometry).
  RouteGeometry geo(*c.route);
  const PlanPoint end = geo.at(c.route->length_m());
  const double route_gap = std::hypot(end.x_m, end.y_m);
  std::printf("circle: record gap %.3g m, route length - 600 pi %.3g m, integrated gap %.3g m\n",
              gap, c.route->length_m() - len, route_gap);
  EXPECT_LT(gap, 1e-12);
  EXPECT_NEAR(c.route->length_m(), len, 5e-10);
  EXPECT_LT(route_gap, 1e-9);  // the brief asks 1 mm; the residual is far below
}

TEST(OpenDriveGeometry, WideningLaneCurvatureMatchesItsPoints) {
  // A lane whose width grows as a cubic beside a spiral: the sampled curvature (k + φ')/|P'|
  // against the circle through three lane points 0.01 m apart.
  OpenDriveRoad r = one_record_road(PlanGeometry::spiral({0, 0, 0, 0, 200}, 0.002, 0.02), 200);
  LaneSection sec;
  sec.widths[-1].records.push_back({0, 3.0, 0.0, 1e-4, -2e-7});
  r.sections.push_back(sec);
  r.lane_offset.records.push_back({0, 0.2, 0.001, 0, 0});
  const SampledChain c = sample_chain({{&r, false, -1}}, 0.5, 0.8, 0.015);
  double worst = 0.0;
  for (double s = 10; s < 190; s += 17) {
    const PlanPose p0 = r.lane_point(-1, s - 0.01), p1 = r.lane_point(-1, s),
                   p2 = r.lane_point(-1, s + 0.01);
    // Signed curvature of the circle through three points: 4·area / (|a||b||c|).
    const double ax = p1.x_m - p0.x_m, ay = p1.y_m - p0.y_m, bx = p2.x_m - p1.x_m,
                 by = p2.y_m - p1.y_m, cx = p2.x_m - p0.x_m, cy = p2.y_m - p0.y_m;
    const double k3 =
        2.0 * (ax * by - ay * bx) / (std::hypot(ax, ay) * std::hypot(bx, by) * std::hypot(cx, cy));
    // The sample at this road s: the table's s is the lane's arc length, found by its index.
    const std::size_t i = static_cast<std::size_t>(std::lround(s / 0.5));
    worst = std::max(worst, std::abs(c.route->points()[i].curvature_per_m - k3));
  }
  std::printf("widening lane: curvature residual %.3g 1/m (three-point circle)\n", worst);
  EXPECT_LT(worst, 2e-9);
}

TEST(OpenDriveGeometry, CubicProfileValueAndDerivatives) {
  CubicProfile p;
  p.records = {{0, 1, 0.5, 0, 0}, {10, 2, 0, 0.25, -0.01}};
  EXPECT_DOUBLE_EQ(p.at(4), 3.0);
  EXPECT_DOUBLE_EQ(p.at(12), 2 + 0.25 * 4 - 0.01 * 8);
  EXPECT_DOUBLE_EQ(p.at(12, 1), 2 * 0.25 * 2 - 0.03 * 4);
  EXPECT_DOUBLE_EQ(p.at(12, 2), 0.5 - 0.06 * 2);
  EXPECT_DOUBLE_EQ(CubicProfile{}.at(5), 0.0);
}

}  // namespace
}  // namespace iwdsim::road
