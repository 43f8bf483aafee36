// OpenDRIVE road geometry (docs/routes.md, "Importing OpenDRIVE"): plan-view records, cubic
// profiles, lane centres and the sampling of a chain of roads.
#include "road/opendrive_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace iwdsim::road {

namespace {

// 8-point Gauss–Legendre nodes and weights on [−1, 1] (the positive half).
constexpr double kGlX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                            0.9602898564975363};
constexpr double kGlW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                            0.1012285362903763};

// ∫_a^b f by 8-point Gauss–Legendre.
template <class F>
double gauss8(F f, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) sum += kGlW[i] * (f(mid - half * kGlX[i]) + f(mid + half * kGlX[i]));
  return sum * half;
}

struct Derivs {
  double du, dv, ddu, ddv;
};

Derivs derivs(const ParamPoly3& c, double p) {
  return {c.bu + p * (2 * c.cu + 3 * c.du * p), c.bv + p * (2 * c.cv + 3 * c.dv * p),
          2 * c.cu + 6 * c.du * p, 2 * c.cv + 6 * c.dv * p};
}

double speed(const ParamPoly3& c, double p) {
  const Derivs d = derivs(c, p);
  return std::hypot(d.du, d.dv);
}

// ∫_a^b |r'(p)| dp, pieces doubled until two estimates agree to 1e-12 of the length.
double arc_between(const ParamPoly3& c, double a, double b) {
  auto f = [&](double p) { return speed(c, p); };
  auto with = [&](int n) {
    double sum = 0.0;
    const double h = (b - a) / n;
    for (int i = 0; i < n; ++i) sum += gauss8(f, a + i * h, a + (i + 1) * h);
    return sum;
  };
  double prev = with(1);
  for (int n = 2; n <= 1 << 12; n *= 2) {
    const double next = with(n);
    if (std::abs(next - prev) <= 1e-12 * std::max(1.0, std::abs(next))) return next;
    prev = next;
  }
  return prev;
}

}  // namespace

double param_poly3_length_m(const ParamPoly3& c) {
  return arc_between(c, 0.0, c.p_end);
}

PlanGeometry PlanGeometry::line(const Start& st) {
  return PlanGeometry(Kind::line, st);
}

PlanGeometry PlanGeometry::arc(const Start& st, double curvature_per_m) {
  PlanGeometry g(Kind::arc, st);
  g.k0_ = g.k1_ = curvature_per_m;
  return g;
}

PlanGeometry PlanGeometry::spiral(const Start& st, double curv_start_per_m, double curv_end_per_m) {
  PlanGeometry g(Kind::spiral, st);
  g.k0_ = curv_start_per_m;
  g.k1_ = curv_end_per_m;
  g.spiral_nodes();
  return g;
}

PlanGeometry PlanGeometry::poly3(const Start& st, double a, double b, double c, double d) {
  PlanGeometry g(Kind::poly3, st);
  g.c_ = {0.0, 1.0, 0.0, 0.0, a, b, c, d, st.length_m};
  g.tabulate();
  return g;
}

PlanGeometry PlanGeometry::param_poly3(const Start& st, const ParamPoly3& c) {
  PlanGeometry g(Kind::param_poly3, st);
  g.c_ = c;
  g.tabulate();
  return g;
}

// Arc length at nodes about every metre of the curve (at least 8, at most kMaxNodes), each piece
// by 8-point Gauss–Legendre. A poly3's abscissa runs up to the record's length (u <= arc length).
void PlanGeometry::tabulate() {
  constexpr double kMaxNodes = 1e6;
  const int n = static_cast<int>(std::clamp(std::ceil(st_.length_m), 8.0, kMaxNodes));
  auto f = [&](double p) { return speed(c_, p); };
  p_nodes_.assign(1, 0.0);
  arc_nodes_.assign(1, 0.0);
  for (int i = 1; i <= n; ++i) {
    const double p = c_.p_end * i / n;
    arc_nodes_.push_back(arc_nodes_.back() + gauss8(f, p_nodes_.back(), p));
    p_nodes_.push_back(p);
  }
  const double total = arc_nodes_.back();
  arc_scale_ = kind_ == Kind::poly3 || !(total > 0.0) ? 1.0 : st_.length_m / total;
}

// Positions of a spiral at nodes every h_ [m], over which its heading turns by at most 0.25 rad
// (nodes at most 5 m apart).
void PlanGeometry::spiral_nodes() {
  const double k_max = std::max(std::abs(k0_), std::abs(k1_));
  const double h_max = std::min(5.0, 0.25 / std::max(k_max, 1e-12));
  const int n = std::max(1, static_cast<int>(std::ceil(st_.length_m / h_max)));
  h_ = st_.length_m > 0.0 ? st_.length_m / n : 1.0;
  const double c = st_.length_m > 0.0 ? (k1_ - k0_) / st_.length_m : 0.0;
  auto psi = [&](double v) { return st_.heading_rad + k0_ * v + 0.5 * c * v * v; };
  xs_.assign(1, st_.x_m);
  ys_.assign(1, st_.y_m);
  for (int i = 0; i < n; ++i) {
    xs_.push_back(xs_.back() +
                  gauss8([&](double v) { return std::cos(psi(v)); }, i * h_, (i + 1) * h_));
    ys_.push_back(ys_.back() +
                  gauss8([&](double v) { return std::sin(psi(v)); }, i * h_, (i + 1) * h_));
  }
}

// The parameter p at which the curve's arc length is u / arc_scale: the table's piece, then
// Newton steps on its Gauss–Legendre arc length.
double PlanGeometry::param_of(double u) const {
  const double a = u / arc_scale_;
  auto it = std::upper_bound(arc_nodes_.begin(), arc_nodes_.end(), a);
  std::size_t i =
      it == arc_nodes_.begin() ? 0 : static_cast<std::size_t>(it - arc_nodes_.begin()) - 1;
  i = std::min(i, p_nodes_.size() - 2);
  auto f = [&](double p) { return speed(c_, p); };
  double p = p_nodes_[i];
  for (int k = 0; k < 30; ++k) {
    const double miss = arc_nodes_[i] + gauss8(f, p_nodes_[i], p) - a;
    if (!(std::abs(miss) > 1e-11)) break;
    p -= miss / std::max(speed(c_, p), 1e-9);
  }
  return p;
}

PlanPose PlanGeometry::spiral_at(double u) const {
  const double c = st_.length_m > 0.0 ? (k1_ - k0_) / st_.length_m : 0.0;
  auto psi = [&](double v) { return st_.heading_rad + k0_ * v + 0.5 * c * v * v; };
  const auto i = std::min(static_cast<std::size_t>(u / h_), xs_.size() - 1);
  const double u0 = static_cast<double>(i) * h_;
  const double x = xs_[i] + gauss8([&](double v) { return std::cos(psi(v)); }, u0, u);
  const double y = ys_[i] + gauss8([&](double v) { return std::sin(psi(v)); }, u0, u);
  return {x, y, psi(u), k0_ + c * u};
}

PlanPose PlanGeometry::parametric_at(double u) const {
  const double p = param_of(u);
  const double cu = c_.au + p * (c_.bu + p * (c_.cu + p * c_.du));
  const double cv = c_.av + p * (c_.bv + p * (c_.cv + p * c_.dv));
  const Derivs d = derivs(c_, p);
  const double ch = std::cos(st_.heading_rad), sh = std::sin(st_.heading_rad);
  const double sp = std::max(std::hypot(d.du, d.dv), 1e-12);
  // Curvature of the curve; the record's arc length is stretched by arc_scale, so is its radius.
  const double k = (d.du * d.ddv - d.dv * d.ddu) / (sp * sp * sp) / arc_scale_;
  return {st_.x_m + ch * cu - sh * cv, st_.y_m + sh * cu + ch * cv,
          st_.heading_rad + std::atan2(d.dv, d.du), k};
}

PlanPose PlanGeometry::at(double u_m) const {
  const double u = std::clamp(u_m, 0.0, st_.length_m);
  switch (kind_) {
    case Kind::line:
      return {st_.x_m + u * std::cos(st_.heading_rad), st_.y_m + u * std::sin(st_.heading_rad),
              st_.heading_rad, 0.0};
    case Kind::arc: {
      // chord 2 sin(ku/2)/k along the mean heading: no cancellation for small k.
      const double half = 0.5 * k0_ * u;
      const double chord = std::abs(half) < 1e-12 ? u : 2.0 * std::sin(half) / k0_;
      const double mean = st_.heading_rad + half;
      return {st_.x_m + chord * std::cos(mean), st_.y_m + chord * std::sin(mean),
              st_.heading_rad + k0_ * u, k0_};
    }
    case Kind::spiral:
      return spiral_at(u);
    case Kind::poly3:
    case Kind::param_poly3:
      return parametric_at(u);
  }
  return {};
}

double CubicProfile::at(double s_m, int deriv) const {
  if (records.empty()) return 0.0;
  auto it = std::upper_bound(records.begin(), records.end(), s_m,
                             [](double v, const CubicRecord& r) { return v < r.s_m; });
  const CubicRecord& r = it == records.begin() ? records.front() : *(it - 1);
  const double ds = s_m - r.s_m;
  if (deriv == 0) return r.a + ds * (r.b + ds * (r.c + ds * r.d));
  if (deriv == 1) return r.b + ds * (2 * r.c + 3 * r.d * ds);
  return 2 * r.c + 6 * r.d * ds;
}

void OpenDriveRoad::close_headings(double max_gap_rad) {
  closure_per_m.assign(plan.size(), 0.0);
  for (std::size_t i = 0; i + 1 < plan.size(); ++i) {
    const double end = plan[i].at(plan[i].length_m()).heading_rad;
    const double start = plan[i + 1].at(0.0).heading_rad;
    const double gap = std::remainder(start - end, 2.0 * std::numbers::pi);
    if (std::abs(gap) <= max_gap_rad && plan[i].length_m() > 0.0)
      closure_per_m[i] = gap / plan[i].length_m();
  }
}

PlanPose OpenDriveRoad::reference_at(double s_m) const {
  if (plan.empty()) return {};
  const double s = std::clamp(s_m, 0.0, length_m);
  auto it = std::upper_bound(plan.begin(), plan.end(), s,
                             [](double v, const PlanGeometry& g) { return v < g.s_m(); });
  const std::size_t i = it == plan.begin() ? 0 : static_cast<std::size_t>(it - plan.begin()) - 1;
  PlanPose p = plan[i].at(s - plan[i].s_m());
  if (i < closure_per_m.size()) p.curvature_per_m += closure_per_m[i];
  return p;
}

const LaneSection& OpenDriveRoad::section_at(double s_m) const {
  auto it = std::upper_bound(sections.begin(), sections.end(), s_m,
                             [](double v, const LaneSection& l) { return v < l.s_m; });
  return it == sections.begin() ? sections.front() : *(it - 1);
}

double OpenDriveRoad::lane_centre_t(int lane, double s_m, int deriv) const {
  double t = lane_offset.at(s_m, deriv);
  if (lane == 0 || sections.empty()) return t;
  const LaneSection& sec = section_at(s_m);
  const int side = lane > 0 ? 1 : -1;
  for (int k = side; k != lane; k += side) t += side * sec.widths.at(k).at(s_m, deriv);
  return t + side * 0.5 * sec.widths.at(lane).at(s_m, deriv);
}

double OpenDriveRoad::lane_width_m(int lane, double s_m) const {
  if (lane == 0 || sections.empty()) return 0.0;
  return section_at(s_m).widths.at(lane).at(s_m);
}

double OpenDriveRoad::road_width_m(double s_m) const {
  if (sections.empty()) return 0.0;
  double w = 0.0;
  for (const auto& entry : section_at(s_m).widths) w += entry.second.at(s_m);
  return w;
}

bool drivable_lane_type(const std::string& type) {
  static const std::set<std::string> kDrivable = {
      "driving", "shoulder", "parking", "stop",    "restricted",     "bidirectional",
      "entry",   "exit",     "onRamp",  "offRamp", "connectingRamp", "slipLane"};
  return kDrivable.count(type) > 0;
}

namespace {

// The offset t of the outer edge on `side` (+1 left, −1 right): the lanes from the centre
// outwards while they are drivable.
double edge_t(const OpenDriveRoad& r, double s_m, int side) {
  double t = r.lane_offset.at(s_m);
  if (r.sections.empty()) return t;
  const LaneSection& sec = r.section_at(s_m);
  for (int k = side;; k += side) {
    const auto w = sec.widths.find(k);
    if (w == sec.widths.end() || sec.not_drivable.count(k)) break;
    t += side * w->second.at(s_m);
  }
  return t;
}

}  // namespace

double OpenDriveRoad::left_edge_t(double s_m) const {
  return edge_t(*this, s_m, 1);
}

double OpenDriveRoad::right_edge_t(double s_m) const {
  return edge_t(*this, s_m, -1);
}

PlanPose OpenDriveRoad::lane_point(int lane, double s_m) const {
  PlanPose p = reference_at(s_m);
  const double t = lane_centre_t(lane, s_m), dt = lane_centre_t(lane, s_m, 1);
  const double g = 1.0 - p.curvature_per_m * t;
  p.x_m -= t * std::sin(p.heading_rad);
  p.y_m += t * std::cos(p.heading_rad);
  p.heading_rad += std::atan2(dt, g);
  p.curvature_per_m /= g;  // for a constant offset; sample_chain adds the turn of the offset
  return p;
}

namespace {

double lerp_at(const std::vector<double>& s, const std::vector<double>& v, double x) {
  if (s.empty()) return 0.0;
  if (x <= s.front()) return v.front();
  if (x >= s.back()) return v.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), x) - s.begin()) - 1;
  const double w = (x - s[i]) / (s[i + 1] - s[i]);
  return v[i] + w * (v[i + 1] - v[i]);
}

// The lane centre at road s, in the road's direction: |P'| (= d s_lane / d s), its curvature.
struct LaneLocal {
  double stretch, curvature_per_m, g;  // g = 1 − k t
};

LaneLocal lane_local(const OpenDriveRoad& r, int lane, double s) {
  const double k = r.reference_at(s).curvature_per_m;
  const double t = r.lane_centre_t(lane, s), t1 = r.lane_centre_t(lane, s, 1);
  const double g = 1.0 - k * t;
  const double norm2 = g * g + t1 * t1;
  double dphi = 0.0;  // d/ds atan2(t', 1 − k t)
  if (t1 != 0.0) {
    const double t2 = r.lane_centre_t(lane, s, 2), h = 1e-3;
    const double dk = (r.reference_at(std::min(s + h, r.length_m)).curvature_per_m -
                       r.reference_at(std::max(s - h, 0.0)).curvature_per_m) /
                      (std::min(s + h, r.length_m) - std::max(s - h, 0.0));
    const double g1 = -dk * t - k * t1;
    dphi = (g * t2 - t1 * g1) / norm2;
  }
  const double stretch = std::sqrt(norm2);
  return {stretch, (k + dphi) / stretch, g};
}

}  // namespace

double LaneWidths::lane_width_at(double s) const {
  return lerp_at(s_m, lane_width_m, s);
}

double LaneWidths::road_width_at(double s) const {
  return lerp_at(s_m, road_width_m, s);
}

double LaneWidths::left_at(double s) const {
  return lerp_at(s_m, left_m, s);
}

double LaneWidths::right_at(double s) const {
  return lerp_at(s_m, right_m, s);
}

SampledChain sample_chain(const std::vector<ChainPart>& chain, double step_m, double mu, double f) {
  if (chain.empty() || !(step_m > 0.0))
    throw std::invalid_argument("sample_chain: an empty chain or a step <= 0");
  std::vector<double> s_route;
  std::vector<core::RoadPoint> pts;
  SampledChain out;
  double s_lane = 0.0;
  for (std::size_t part = 0; part < chain.size(); ++part) {
    const OpenDriveRoad& r = *chain[part].road;
    const int lane = chain[part].lane;
    const double dir = chain[part].reversed ? -1.0 : 1.0;
    const int n = std::max(1, static_cast<int>(std::ceil(r.length_m / step_m - 1e-9)));
    const double h = r.length_m / n;
    auto road_s = [&](int i) { return chain[part].reversed ? r.length_m - i * h : i * h; };
    double prev_stretch = lane_local(r, lane, road_s(0)).stretch;
    for (int i = part == 0 ? 0 : 1; i <= n; ++i) {
      const double s = road_s(i);
      const LaneLocal l = lane_local(r, lane, s);
      if (!(l.g > 0.0))  // the lane lies beyond the centre of curvature: no lane centre there
        throw std::domain_error(
            "road " + r.id + ", lane " + std::to_string(lane) + " at s = " + std::to_string(s) +
            " m lies beyond the centre of curvature (1 - k t = " + std::to_string(l.g) + ")");
      if (i > 0) {  // Simpson's rule for the lane's arc length over the step
        const double mid = lane_local(r, lane, 0.5 * (road_s(i - 1) + s)).stretch;
        s_lane += h * (prev_stretch + 4.0 * mid + l.stretch) / 6.0;
      }
      prev_stretch = l.stretch;
      core::RoadPoint p;
      p.curvature_per_m = dir * l.curvature_per_m;
      p.grade = dir * r.elevation.at(s, 1) / l.stretch;
      p.bank_rad = dir * r.superelevation.at(s);
      p.mu = mu;
      p.f = f;
      if (!s_route.empty() && !(s_lane > s_route.back())) continue;  // a zero-length joint
      s_route.push_back(s_lane);
      pts.push_back(p);
      out.widths.s_m.push_back(s_lane);
      out.widths.lane_width_m.push_back(r.lane_width_m(lane, s));
      out.widths.road_width_m.push_back(r.road_width_m(s));
      const double t_c = r.lane_centre_t(lane, s);
      const double to_left = r.left_edge_t(s) - t_c, to_right = t_c - r.right_edge_t(s);
      out.widths.left_m.push_back(chain[part].reversed ? to_right : to_left);
      out.widths.right_m.push_back(chain[part].reversed ? to_left : to_right);
      PlanPose q = r.lane_point(lane, s);
      if (chain[part].reversed) q.heading_rad += std::numbers::pi;
      q.curvature_per_m = p.curvature_per_m;
      out.points.push_back(q);
    }
  }
  if (s_route.size() < 2) throw std::invalid_argument("sample_chain: a chain of zero length");
  out.route = std::make_shared<core::TableRoute>(std::move(s_route), std::move(pts));
  return out;
}

}  // namespace iwdsim::road
