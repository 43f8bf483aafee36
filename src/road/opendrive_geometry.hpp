// OpenDRIVE road geometry, pure math (docs/routes.md, "Importing OpenDRIVE"): the plan-view
// records (line, arc, spiral, poly3, paramPoly3) as functions of the arc length along them, the
// cubic records of elevation, superelevation, lane offset and lane width, the centre line of a
// chosen lane, and the sampling of a chain of roads into a tabulated route. Frames as OpenDRIVE's
// (inertial x, y; heading counter-clockwise from +x; t lateral, left positive). The file reader is
// io/opendrive_file.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/route.hpp"

namespace iwdsim::road {

/// Position, heading and curvature of a point of a plan-view curve.
struct PlanPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double curvature_per_m = 0.0;  ///< positive turning left [1/m]
};

/// The coefficients of an OpenDRIVE paramPoly3: U(p) = aU + bU p + cU p² + dU p³ and V(p) alike,
/// in the record's local frame (u along its start heading, v to the left); p in [0, p_end].
struct ParamPoly3 {
  double au = 0, bu = 0, cu = 0, du = 0;
  double av = 0, bv = 0, cv = 0, dv = 0;
  double p_end = 1.0;  ///< 1 for pRange="normalized", the record's length for "arcLength"
};

/// Arc length of a paramPoly3 over p in [0, p_end] [m], by adaptive Gauss–Legendre quadrature of
/// |(U', V')| (error below 1e-9 m for road-like curves).
double param_poly3_length_m(const ParamPoly3& c);

/// One plan-view record (`<geometry>`). `at(u)` takes the arc length u [m] from the record's
/// start, clamped to [0, length_m]. line and arc are closed-form; a spiral's position is Gauss–
/// Legendre quadrature of its heading (quadratic in u; error < 1e-9 m) from nodes tabulated at
/// construction; poly3 and paramPoly3 map u to their parameter through a table of their arc
/// length (a node about every metre), refined by Newton steps (< 1e-9 m). A paramPoly3 whose own
/// arc length differs from the record's length is stretched to it.
class PlanGeometry {
 public:
  enum class Kind { line, arc, spiral, poly3, param_poly3 };
  struct Start {
    double s_m, x_m, y_m, heading_rad, length_m;
  };
  static PlanGeometry line(const Start& st);
  static PlanGeometry arc(const Start& st, double curvature_per_m);
  static PlanGeometry spiral(const Start& st, double curv_start_per_m, double curv_end_per_m);
  /// poly3: v(u) = a + b u + c u² + d u³ in the local frame, u the local abscissa.
  static PlanGeometry poly3(const Start& st, double a, double b, double c, double d);
  static PlanGeometry param_poly3(const Start& st, const ParamPoly3& c);

  PlanPose at(double u_m) const;
  Kind kind() const { return kind_; }
  double s_m() const { return st_.s_m; }
  double length_m() const { return st_.length_m; }

 private:
  PlanGeometry(Kind k, const Start& st) : kind_(k), st_(st) {}
  PlanPose spiral_at(double u) const;
  PlanPose parametric_at(double u) const;
  void tabulate();      // arc length table of poly3 / paramPoly3
  void spiral_nodes();  // positions of a spiral at nodes
  double param_of(double u) const;

  Kind kind_;
  Start st_;
  double k0_ = 0.0, k1_ = 0.0;  // arc, spiral
  ParamPoly3 c_;                // poly3 (as U = p, V = poly) and paramPoly3
  std::vector<double> p_nodes_, arc_nodes_;
  double arc_scale_ = 1.0;  // the record's length over the curve's own arc length
  double h_ = 1.0;          // spiral node spacing [m]
  std::vector<double> xs_, ys_;
};

/// Cubic records a + b·ds + c·ds² + d·ds³, ds = s − s_m, each in force from its s_m to the next
/// (elevation, superelevation, lane offset, lane width). No record: 0.
struct CubicRecord {
  double s_m = 0.0, a = 0.0, b = 0.0, c = 0.0, d = 0.0;
};
struct CubicProfile {
  std::vector<CubicRecord> records;  ///< sorted by s_m
  /// Value (deriv 0), first (1) or second (2) derivative with respect to s at s_m.
  double at(double s_m, int deriv = 0) const;
};

/// One lane section: from s_m, the widths of its lanes by id (not 0), in road s.
struct LaneSection {
  double s_m = 0.0;
  std::map<int, CubicProfile> widths;
  std::set<int> not_drivable;  ///< lanes whose type is no road surface (drivable_lane_type)
};

/// Whether an OpenDRIVE lane `type` is road surface a vehicle may be on: driving, shoulder,
/// parking, stop, restricted, bidirectional, entry, exit, onRamp, offRamp, connectingRamp,
/// slipLane (not border, sidewalk, walking, curb, median, biking, rail, tram, none, ...).
bool drivable_lane_type(const std::string& type);

/// One OpenDRIVE road as iwdsim uses it.
struct OpenDriveRoad {
  std::string id;
  double length_m = 0.0;
  std::vector<PlanGeometry> plan;  ///< sorted by s_m
  CubicProfile elevation;          ///< z(s) [m]
  CubicProfile superelevation;     ///< roll φ(s) [rad], positive with the left side higher
  CubicProfile lane_offset;        ///< lateral shift of the centre lane [m], left positive
  std::vector<LaneSection> sections;
  /// Curvature added over each plan record [1/m] (close_headings): one per record.
  std::vector<double> closure_per_m;

  /// Closes the heading gaps between plan records: where a record's end heading misses the next
  /// record's start heading by Δψ (rounding in the file, or a fitted export) with |Δψ| <=
  /// `max_gap_rad`, a constant curvature Δψ/ℓ is added over that record, so that the centre line
  /// integrated from the curvature (the route) follows the file's headings. A larger gap is a
  /// kink in the file and is left as it is.
  void close_headings(double max_gap_rad = 0.05);
  /// The reference line at road s [m] (clamped to [0, length_m]), its curvature with the closure.
  PlanPose reference_at(double s_m) const;
  /// The section in force at s [m].
  const LaneSection& section_at(double s_m) const;
  /// Lateral offset t of lane `lane`'s centre line [m] (0: the reference line shifted by the
  /// lane offset), or its first / second derivative in s. The lane must be in the section.
  double lane_centre_t(int lane, double s_m, int deriv = 0) const;
  /// Width of lane `lane` at s [m] (0 for lane 0).
  double lane_width_m(int lane, double s_m) const;
  /// Sum of the widths of every lane at s [m].
  double road_width_m(double s_m) const;
  /// Lateral offsets t of the road's outer edges at s [m]: the left (lanes > 0) and the right
  /// (lanes < 0), the reference line shifted by the lane offset and by the lanes outwards from
  /// it up to the first that is not drivable (a border, a sidewalk).
  double left_edge_t(double s_m) const;
  double right_edge_t(double s_m) const;
  /// Plan point of lane `lane`'s centre at road s [m].
  PlanPose lane_point(int lane, double s_m) const;
};

/// One road of a chain, driven along its s (forward) or against it (reversed), on one lane.
struct ChainPart {
  const OpenDriveRoad* road = nullptr;
  bool reversed = false;
  int lane = -1;  ///< the lane's id in the road's own numbering
};

/// The chosen lane's width and the road's total width along the route, tabulated on the route's
/// samples (linear between them): for the drive's road ribbon and an off-road check.
struct LaneWidths {
  std::vector<double> s_m;           ///< route arc length [m]
  std::vector<double> lane_width_m;  ///< width of the followed lane [m]
  std::vector<double> road_width_m;  ///< sum of the widths of the road's lanes [m]
  /// From the followed lane's centre to the road's outer edge on the driver's left and right
  /// (the road's own left and right swapped on a reversed road) [m], >= 0 on a valid lane.
  std::vector<double> left_m, right_m;
  double lane_width_at(double s_m) const;
  double road_width_at(double s_m) const;
  double left_at(double s_m) const;
  double right_at(double s_m) const;
};

/// A route sampled from a chain of roads: the road functions on the samples and the lane widths.
struct SampledChain {
  std::shared_ptr<const core::TableRoute> route;
  LaneWidths widths;
  std::vector<PlanPose> points;  ///< the lane centre at every sample (inertial frame)
};

/// Samples the chain's lane centre every about `step_m` [m] of road s (the step of each road
/// divides its length), the route's s being the arc length along the lane centre: curvature
/// (k + φ')/|P'|, φ = atan2(t', 1 − k t), which is k/(1 − k t) for a constant offset t; grade
/// dz/ds of the elevation over |P'|; bank the superelevation (sign turned on a reversed road, whose
/// left is the road's right); μ and f given. Throws std::invalid_argument for an empty chain,
/// std::domain_error where the lane lies beyond the reference line's centre of curvature
/// (1 − k t <= 0).
SampledChain sample_chain(const std::vector<ChainPart>& chain, double step_m, double mu, double f);

/// A route sampled from OpenDRIVE roads: the table route's functions, with the lane widths and
/// the lane centre's points beside them for the window and an off-road check.
class LanedRoute final : public core::Route {
 public:
  explicit LanedRoute(SampledChain chain) : chain_(std::move(chain)) {}
  core::RoadPoint at(double s_m) const override { return chain_.route->at(s_m); }
  double length_m() const override { return chain_.route->length_m(); }
  const core::TableRoute& table() const { return *chain_.route; }
  const LaneWidths& widths() const { return chain_.widths; }
  const std::vector<PlanPose>& points() const { return chain_.points; }

 private:
  SampledChain chain_;
};

}  // namespace iwdsim::road
