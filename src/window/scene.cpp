// Road and vehicle geometry for the window (docs/drive.md).
#include "window/scene.hpp"

#include <algorithm>
#include <cmath>

#include "road/opendrive_geometry.hpp"

namespace iwdsim::window {

namespace {

void tri(std::vector<Vertex>& v, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 col,
         float wet = 0.0f) {
  glm::vec3 n = glm::cross(b - a, c - a);
  const float l = glm::length(n);
  n = l > 0 ? n / l : glm::vec3(0, 0, 1);
  for (const glm::vec3& p : {a, b, c})
    v.push_back({p.x, p.y, p.z, n.x, n.y, n.z, col.r, col.g, col.b, wet});
}

// Quad a-b-c-d counter-clockwise seen from the side its normal points to.
void quad(std::vector<Vertex>& v, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 col,
          float wet = 0.0f) {
  tri(v, a, b, c, col, wet);
  tri(v, a, c, d, col, wet);
}

// Axis-aligned box from lo to hi.
void box(std::vector<Vertex>& v, glm::vec3 lo, glm::vec3 hi, glm::vec3 col) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                          {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  quad(v, p[4], p[5], p[6], p[7], col);         // top
  quad(v, p[0], p[3], p[2], p[1], col * 0.6f);  // bottom
  quad(v, p[1], p[2], p[6], p[5], col);         // front (+x)
  quad(v, p[0], p[4], p[7], p[3], col);         // back
  quad(v, p[3], p[7], p[6], p[2], col * 0.9f);  // left (+y)
  quad(v, p[0], p[1], p[5], p[4], col * 0.9f);  // right
}

}  // namespace

RoadLook road_look(const sim::Scenario& scenario) {
  RoadLook look;
  look.surface = scenario.road_surface;
  look.lane_width_m = scenario.lane_width_m;
  return look;
}

glm::vec3 surface_colour(const std::string& surface, double mu, float& wet) {
  const float m = static_cast<float>(std::clamp(mu, 0.0, 1.2));
  if (surface == "soil") {
    // Dry compacted soil is light brown; slippery wet soil darker and glossy.
    const float dry = std::clamp((m - 0.3f) / 0.55f, 0.0f, 1.0f);
    wet = 0.6f * (1.0f - dry);
    return glm::mix(glm::vec3(0.30f, 0.22f, 0.14f), glm::vec3(0.55f, 0.43f, 0.29f), dry);
  }
  if (surface == "gravel") {
    const float dry = std::clamp((m - 0.35f) / 0.4f, 0.0f, 1.0f);
    wet = 0.4f * (1.0f - dry);
    return glm::mix(glm::vec3(0.42f, 0.40f, 0.36f), glm::vec3(0.62f, 0.58f, 0.50f), dry);
  }
  // Asphalt: wet (μ below about 0.6) darker with a sheen.
  const float dry = std::clamp((m - 0.45f) / 0.35f, 0.0f, 1.0f);
  wet = 1.0f - dry;
  return glm::mix(glm::vec3(0.13f, 0.13f, 0.15f), glm::vec3(0.26f, 0.26f, 0.28f), dry);
}

RoadScene::RoadScene(const core::Route& route, RoadLook look)
    : route_(route),
      look_(std::move(look)),
      geometry_(route),
      laned_(dynamic_cast<const road::LanedRoute*>(&route)) {}

bool RoadScene::update(double s_m) {
  const double s = std::max(s_m, 0.0);
  // Rebuilt when less than 300 m of road is left ahead (and the route goes on), or the vehicle
  // went back. The geometry keeps what lies behind (48 bytes a metre), so that a rewind, a
  // restart or a ghost behind can be drawn.
  const double end = std::isfinite(route_.length_m()) ? route_.length_m() + 50.0 : 1e300;
  if (s >= built_from_ + look_.behind_m * 0.5 && (s + 300.0 <= built_to_ || built_to_ >= end))
    return false;
  const double to = std::min(s + look_.ahead_m, end);
  build(std::max(0.0, s - look_.behind_m), std::max(to, s + 1.0));
  return true;
}

RoadScene::CrossSection RoadScene::cross_section(double s_m) const {
  return cross_section(s_m, route_.at(s_m).bank_rad);
}

RoadScene::CrossSection RoadScene::cross_section(double s_m, double bank_rad) const {
  CrossSection c;
  c.tan_bank = std::tan(bank_rad);
  if (laned_) {
    // An imported road: its own lanes around the followed one, whose borders are marked where
    // another lane lies beyond them.
    const road::LaneWidths& w = laned_->widths();
    c.left_m = std::max(w.left_at(s_m), 0.5);
    c.right_m = std::max(w.right_at(s_m), 0.5);
    const double half = 0.5 * w.lane_width_at(s_m);
    c.n_marks = 0;
    if (c.left_m - half > 0.5) c.marks[c.n_marks++] = half;
    if (c.right_m - half > 0.5) c.marks[c.n_marks++] = -half;
  } else {
    c.left_m = c.right_m = look_.lane_width_m;  // one lane each side of the centre line
    c.marks[0] = 0.0;
    c.n_marks = 1;
  }
  return c;
}

void RoadScene::build(double s_from, double s_to) {
  verts_.clear();
  const road::PlanPoint o = geometry_.at(s_from);
  origin_ = {o.x_m, o.y_m, o.z_m};
  const bool paved = look_.surface != "soil" && look_.surface != "gravel";
  struct Section {
    glm::dvec3 c;   // centre, relative to origin
    glm::dvec3 n;   // left normal in the plan
    glm::vec3 col;  // surface colour
    float wet;
    double s;
    CrossSection x;
  };
  std::vector<Section> sec;
  for (double s = s_from; s <= s_to + 1e-9; s += look_.step_m) {
    const road::PlanPoint p = geometry_.at(s);
    Section x;
    x.c = {p.x_m - origin_.x, p.y_m - origin_.y, p.z_m - origin_.z};
    x.n = {-std::sin(p.heading_rad), std::cos(p.heading_rad), 0.0};
    const core::RoadPoint road = route_.at(s);
    x.col = surface_colour(look_.surface, road.mu, x.wet);
    x.s = s;
    x.x = cross_section(s, road.bank_rad);
    sec.push_back(x);
  }
  // A point `lateral` [m] left of the centre line, `dz` above the surface there: the surface
  // tilted by the bank (docs/model.md §1, φ > 0 with the left side higher) across the road, and
  // the verges hung from its edges.
  const auto at = [](const Section& x, double lateral, double dz) {
    const double lifted = std::clamp(lateral, -x.x.right_m, x.x.left_m) * x.x.tan_bank;
    const glm::dvec3 p = x.c + lateral * x.n + glm::dvec3(0, 0, dz + lifted);
    return glm::vec3(p);
  };
  // Lateral position `beyond` [m] outside the edge on `side` (+1 left, −1 right).
  const auto edge = [](const Section& x, double side, double beyond) {
    return side > 0 ? x.x.left_m + beyond : -(x.x.right_m + beyond);
  };
  const glm::vec3 shoulder(0.50f, 0.47f, 0.40f), grass(0.30f, 0.45f, 0.20f),
      grass_far(0.34f, 0.48f, 0.24f), line(0.92f, 0.92f, 0.88f);
  for (std::size_t i = 0; i + 1 < sec.size(); ++i) {
    const Section& a = sec[i];
    const Section& b = sec[i + 1];
    const double al = a.x.left_m, ar = a.x.right_m, bl = b.x.left_m, br = b.x.right_m;
    // The surface (two strips so the colour can follow μ across the section).
    quad(verts_, at(a, -ar, 0), at(b, -br, 0), at(b, 0, 0), at(a, 0, 0), a.col, a.wet);
    quad(verts_, at(a, 0, 0), at(b, 0, 0), at(b, bl, 0), at(a, al, 0), a.col, a.wet);
    if (paved) {
      // Edge lines, and dashed lane lines (3 m of line, 9 m gap).
      const double e = 0.15, z = 0.01;
      quad(verts_, at(a, al - 0.3 - e, z), at(b, bl - 0.3 - e, z), at(b, bl - 0.3, z),
           at(a, al - 0.3, z), line);
      quad(verts_, at(a, -ar + 0.3, z), at(b, -br + 0.3, z), at(b, -br + 0.3 + e, z),
           at(a, -ar + 0.3 + e, z), line);
      if (std::fmod(a.s, 12.0) < 3.0)
        for (int k = 0; k < std::min(a.x.n_marks, b.x.n_marks); ++k) {
          const double ma = a.x.marks[static_cast<std::size_t>(k)];
          const double mb = b.x.marks[static_cast<std::size_t>(k)];
          quad(verts_, at(a, ma - e / 2, z), at(b, mb - e / 2, z), at(b, mb + e / 2, z),
               at(a, ma + e / 2, z), line);
        }
    } else {
      // Wheel ruts: darker, glossier strips where traffic has compacted the road.
      const glm::vec3 rut = a.col * 0.78f;
      for (const double side : {-1.0, 1.0})
        for (const double from_edge : {0.9, -1.0}) {  // near the edge, and near the middle
          const double ya = from_edge > 0 ? edge(a, side, -0.9) : side * 0.9;
          const double yb = from_edge > 0 ? edge(b, side, -0.9) : side * 0.9;
          quad(verts_, at(a, ya - 0.3, 0.005), at(b, yb - 0.3, 0.005), at(b, yb + 0.3, 0.005),
               at(a, ya + 0.3, 0.005), rut, std::min(1.0f, a.wet + 0.15f));
        }
    }
    // Shoulders 0.8 m, verges sloping 0.6 m down over 4 m, then grass out to 80 m.
    for (const double side : {-1.0, 1.0}) {
      const auto q = [&](double l0, double z0, double l1, double z1, glm::vec3 c) {
        const glm::vec3 a0 = at(a, edge(a, side, l0), z0), b0 = at(b, edge(b, side, l0), z0);
        const glm::vec3 a1 = at(a, edge(a, side, l1), z1), b1 = at(b, edge(b, side, l1), z1);
        if (side > 0)
          quad(verts_, a0, b0, b1, a1, c);
        else
          quad(verts_, a1, b1, b0, a0, c);
      };
      q(0.0, 0.0, 0.8, -0.05, shoulder);
      q(0.8, -0.05, 4.8, -0.65, grass);
      q(4.8, -0.65, 80.0, -0.9, grass_far);
    }
  }
  // Posts at fixed spacing on both sides: white with a black band and a reflector.
  const double first = std::ceil(s_from / look_.post_spacing_m) * look_.post_spacing_m;
  for (double s = first; s <= s_to; s += look_.post_spacing_m) {
    const road::PlanPoint p = geometry_.at(s);
    const CrossSection x = cross_section(s);
    const glm::dvec3 c{p.x_m - origin_.x, p.y_m - origin_.y, p.z_m - origin_.z};
    const glm::dvec3 n{-std::sin(p.heading_rad), std::cos(p.heading_rad), 0.0};
    const glm::dvec3 t{std::cos(p.heading_rad), std::sin(p.heading_rad), 0.0};
    for (const double side : {-1.0, 1.0}) {
      const double out = side > 0 ? x.left_m : x.right_m;
      const glm::dvec3 base =
          c + side * (out + 1.6) * n + glm::dvec3(0, 0, side * out * x.tan_bank);
      const auto post = [&](double z0, double z1, double half, glm::vec3 col) {
        const glm::vec3 lo = glm::vec3(base - half * t - half * n + glm::dvec3(0, 0, z0));
        const glm::vec3 dx = glm::vec3(2.0 * half * t), dy = glm::vec3(2.0 * half * n);
        const glm::vec3 dz(0, 0, static_cast<float>(z1 - z0));
        const glm::vec3 p0 = lo, p1 = lo + dx, p2 = lo + dx + dy, p3 = lo + dy;
        quad(verts_, p0 + dz, p1 + dz, p2 + dz, p3 + dz, col);
        quad(verts_, p0, p1, p1 + dz, p0 + dz, col * 0.85f);
        quad(verts_, p1, p2, p2 + dz, p1 + dz, col);
        quad(verts_, p2, p3, p3 + dz, p2 + dz, col * 0.85f);
        quad(verts_, p3, p0, p0 + dz, p3 + dz, col);
      };
      post(-0.3, 1.0, 0.07, glm::vec3(0.95f));
      post(0.75, 0.95, 0.075, glm::vec3(0.05f));
      post(0.80, 0.90, 0.076,
           side > 0 ? glm::vec3(0.95f, 0.25f, 0.1f) : glm::vec3(0.95f, 0.8f, 0.2f));
    }
  }
  built_from_ = s_from;
  built_to_ = s_to;
}

double RoadScene::surface_z_m(double s_m, double lateral_m) {
  const CrossSection x = cross_section(s_m);
  return geometry_.at(s_m).z_m + std::clamp(lateral_m, -x.right_m, x.left_m) * x.tan_bank;
}

VehicleMeshes vehicle_meshes(const core::VehicleModel& model) {
  VehicleMeshes m;
  double x_front = -1e9, x_rear = 1e9, y_half = 0.0;
  for (const auto& w : model.wheels()) {
    x_front = std::max(x_front, w.x_m);
    x_rear = std::min(x_rear, w.x_m);
    y_half = std::max(y_half, std::fabs(w.y_m));
  }
  const float r = static_cast<float>(model.def().tyre.rolling_radius_m);
  const float tw = static_cast<float>(model.def().tyre.width_m);
  const float xf = static_cast<float>(x_front), xr = static_cast<float>(x_rear);
  const float yb = static_cast<float>(y_half) + 0.5f * tw;
  const glm::vec3 olive(0.33f, 0.38f, 0.22f), dark(0.12f, 0.13f, 0.12f), glass(0.15f, 0.2f, 0.25f);
  box(m.body, {xr - 1.0f, -yb + 0.2f, r + 0.1f}, {xf + 1.6f, yb - 0.2f, r + 0.6f}, dark);  // frame
  box(m.body, {xf - 0.4f, -yb, r + 0.6f}, {xf + 1.7f, yb, r + 2.2f}, olive);               // cab
  box(m.body, {xf + 1.0f, -yb + 0.1f, r + 1.4f}, {xf + 1.75f, yb - 0.1f, r + 2.1f}, glass);
  box(m.body, {xr - 1.0f, -yb, r + 0.6f}, {xf - 0.6f, yb, r + 1.9f}, olive * 0.85f);  // body
  // Wheel: a 16-sided cylinder along y, with a light stripe on the sidewalls so spin shows.
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    const float a0 = 6.2831853f * static_cast<float>(i) / n;
    const float a1 = 6.2831853f * static_cast<float>(i + 1) / n;
    const glm::vec3 p0(r * std::cos(a0), 0, r * std::sin(a0)),
        p1(r * std::cos(a1), 0, r * std::sin(a1));
    const glm::vec3 hy(0, 0.5f * tw, 0);
    const glm::vec3 tread = i % 2 ? glm::vec3(0.08f) : glm::vec3(0.11f);
    quad(m.wheel, p0 - hy, p1 - hy, p1 + hy, p0 + hy, tread);
    const glm::vec3 side = i == 0 || i == n / 2 ? glm::vec3(0.85f, 0.8f, 0.2f) : glm::vec3(0.18f);
    tri(m.wheel, hy, p1 + hy, p0 + hy, side);
    tri(m.wheel, -hy, p0 - hy, p1 - hy, side);
  }
  return m;
}

}  // namespace iwdsim::window
