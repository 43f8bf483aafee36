// Route export: route CSV and OpenDRIVE plan view / elevation / material (docs/model.md §6.3,
// docs/routes.md §4).
#include "io/route_export.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "io/interrupt.hpp"
#include "io/result_dir.hpp"
#include "road/opendrive_geometry.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

void commit_tmp(const fs::path& tmp, const fs::path& file) {
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string());
  }
}

fs::path tmp_name(const fs::path& file) {
  return temp_beside(file);
}

std::string num(double v) {
  return fmt::format("{}", v);
}

// Walks along one plan-view record in steps of `step` [m], calling visit(s, x, y) at u = 0, step,
// 2·step, … ℓ; positions by 4-point Gauss–Legendre quadrature of cos ψ, sin ψ on each step
// (ψ quadratic in u), so the cost is linear in the record length.
template <class Visit>
void walk_record(const XodrRoad::Geometry& g, double step, Visit visit) {
  static constexpr double kX[2] = {0.3399810435848563, 0.8611363115940526};
  static constexpr double kW[2] = {0.6521451548625461, 0.3478548451374538};
  const double c = (g.curv_end_per_m - g.curv_start_per_m) / g.length_m;
  auto psi = [&](double v) { return g.hdg_rad + g.curv_start_per_m * v + 0.5 * c * v * v; };
  double x = g.x_m, y = g.y_m, u = 0.0;
  visit(g.s_m, x, y);
  while (u < g.length_m - 1e-12) {
    const double h = std::min(step, g.length_m - u), mid = u + 0.5 * h;
    for (int i = 0; i < 2; ++i)
      for (double sign : {-1.0, 1.0}) {
        const double a = psi(mid + sign * kX[i] * 0.5 * h);
        x += 0.5 * h * kW[i] * std::cos(a);
        y += 0.5 * h * kW[i] * std::sin(a);
      }
    u += h;
    visit(g.s_m + u, x, y);
  }
}

// The road as write_route_xodr writes it: plan view, elevation, materials of lane −1.
XodrRoad parse_road(const pugi::xml_node& rd) {
  XodrRoad r;
  r.length_m = rd.attribute("length").as_double();
  for (auto g : rd.child("planView").children("geometry")) {
    XodrRoad::Geometry q{g.attribute("s").as_double(),
                         g.attribute("x").as_double(),
                         g.attribute("y").as_double(),
                         g.attribute("hdg").as_double(),
                         g.attribute("length").as_double(),
                         0.0,
                         0.0};
    if (auto arc = g.child("arc"))
      q.curv_start_per_m = q.curv_end_per_m = arc.attribute("curvature").as_double();
    if (auto sp = g.child("spiral")) {
      q.curv_start_per_m = sp.attribute("curvStart").as_double();
      q.curv_end_per_m = sp.attribute("curvEnd").as_double();
    }
    r.plan.push_back(q);
  }
  for (auto e : rd.child("elevationProfile").children("elevation"))
    r.elevation.push_back({e.attribute("s").as_double(), e.attribute("a").as_double(),
                           e.attribute("b").as_double(), e.attribute("c").as_double(),
                           e.attribute("d").as_double()});
  for (auto lane : rd.child("lanes").child("laneSection").child("right").children("lane"))
    if (lane.attribute("id").as_int() == -1) {
      r.lane_width_m = lane.child("width").attribute("a").as_double();
      for (auto m : lane.children("material"))
        r.materials.push_back({m.attribute("sOffset").as_double(),
                               m.attribute("friction").as_double(),
                               m.attribute("surface").as_string()});
    }
  return r;
}

}  // namespace

bool route_has_bank(const core::Route& route) {
  const core::TableRoute* table = dynamic_cast<const core::TableRoute*>(&route);
  if (const auto* laned = dynamic_cast<const road::LanedRoute*>(&route)) table = &laned->table();
  if (!table) return false;  // constant and generated roads are flat across
  for (const core::RoadPoint& p : table->points())
    if (p.bank_rad != 0.0) return true;
  return false;
}

void write_route_csv(const fs::path& file, const core::Route& route, road::RouteGeometry& geometry,
                     double length_m, double spacing_m) {
  if (!(length_m > 0.0) || !(length_m <= kMaxRouteLength_m) || !(spacing_m > 0.0) ||
      !(length_m / spacing_m + 2.0 <= kMaxRouteRows))
    throw std::invalid_argument(
        fmt::format("write_route_csv: length_m must be in (0, {:g}], spacing_m > 0, at most {:g} "
                    "rows",
                    kMaxRouteLength_m, kMaxRouteRows));
  // Streamed row by row (constant memory for any length; the geometry forgets what is written).
  const fs::path tmp = tmp_name(file);
  try {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error("cannot write " + tmp.string());
    fmt::memory_buffer out;
    const bool banked = route_has_bank(route);
    fmt::format_to(std::back_inserter(out),
                   "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad{}\n",
                   banked ? ",bank_rad" : "");
    const auto flush = [&] {
      os.write(out.data(), static_cast<std::streamsize>(out.size()));
      out.clear();
    };
    const auto n = static_cast<std::size_t>(std::floor(length_m / spacing_m + 1e-9));
    std::size_t rows = 0;
    auto row = [&](double s) {
      if (++rows % 1000 == 0) checkpoint("simulation");  // a long route ends on SIGINT/SIGTERM
      const core::RoadPoint p = route.at(s);
      const road::PlanPoint g = geometry.at(s);
      const double v[] = {s,     p.curvature_per_m, p.grade, p.mu, p.f, g.x_m, g.y_m,
                          g.z_m, g.heading_rad};
      static constexpr const char* kColumns[] = {
          "s_m", "curvature_per_m", "grade", "mu", "f", "x_m", "y_m", "z_m", "heading_rad"};
      for (std::size_t c = 0; c < std::size(v); ++c)
        if (!std::isfinite(v[c]))  // a row no reader would take back: nothing is written
          throw NonFiniteRouteValue(fmt::format(
              "{}: line {} (s_m = {:g}), column {}: found {}; allowed a finite number (the "
              "road's statistics give no finite route here); no route file was written",
              file.string(), rows + 1, s, kColumns[c], v[c]));
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{}", s, p.curvature_per_m,
                     p.grade, p.mu, p.f, g.x_m, g.y_m, g.z_m, g.heading_rad);
      if (banked) fmt::format_to(std::back_inserter(out), ",{}", p.bank_rad);
      out.push_back('\n');
      if (out.size() > (1u << 16)) flush();
      geometry.forget_before(s - 2.0);
    };
    for (std::size_t i = 0; i <= n; ++i) row(static_cast<double>(i) * spacing_m);
    if (static_cast<double>(n) * spacing_m < length_m - 1e-9) row(length_m);
    flush();
    if (!os) throw std::runtime_error("cannot write " + tmp.string());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);  // nothing half-written is left
    throw;
  }
  commit_tmp(tmp, file);
}

XodrFit write_route_xodr(const fs::path& file, const core::Route& route,
                         road::RouteGeometry& geometry, double length_m, const XodrLanes& lanes,
                         double tolerance_m) {
  if (!(length_m > 0.0) || !(length_m <= kMaxRouteLength_m))
    throw std::invalid_argument(
        fmt::format("write_route_xodr: length_m must be in (0, {:g}]", kMaxRouteLength_m));
  if (!(lanes.lane_width_m > 0.0) || !std::isfinite(lanes.lane_width_m))
    throw std::invalid_argument("write_route_xodr: lane_width_m must be finite > 0");
  // Curvature at 1 m nodes (and at the end).
  std::vector<double> s_nodes, k_nodes;
  for (double s = 0.0; s < length_m - 1e-9; s += 1.0) s_nodes.push_back(s);
  s_nodes.push_back(length_m);
  for (double s : s_nodes) k_nodes.push_back(route.at(s).curvature_per_m);

  // Greedy segmentation: extend a record while the linear curvature between its end nodes keeps
  // max|Δk|·ℓ²/2 <= tolerance at every interior node; at most 500 m per record. Then the record
  // is checked against the centre line every 0.25 m and shortened until it keeps the tolerance,
  // so the bound holds on the samples whatever k(s) does between nodes.
  auto record = [&](std::size_t a, std::size_t b) {
    const road::PlanPoint p = geometry.at(s_nodes[a]);
    return XodrRoad::Geometry{s_nodes[a], p.x_m,     p.y_m, p.heading_rad, s_nodes[b] - s_nodes[a],
                              k_nodes[a], k_nodes[b]};
  };
  auto record_error = [&](const XodrRoad::Geometry& g) {
    double e = 0.0;
    walk_record(g, 0.25, [&](double s, double x, double y) {
      const road::PlanPoint b = geometry.at(s);
      e = std::max(e, std::hypot(x - b.x_m, y - b.y_m));
    });
    return e;
  };
  std::vector<XodrRoad::Geometry> records;
  for (std::size_t a = 0; a + 1 < s_nodes.size();) {
    throw_if_interrupted();
    std::size_t b = a + 1;
    while (b + 1 < s_nodes.size() && s_nodes[b + 1] - s_nodes[a] <= 500.0) {
      const std::size_t c = b + 1;
      const double len = s_nodes[c] - s_nodes[a];
      double dk = 0.0;
      for (std::size_t i = a + 1; i < c; ++i) {
        const double w = (s_nodes[i] - s_nodes[a]) / len;
        dk = std::max(dk, std::abs(k_nodes[i] - (k_nodes[a] + w * (k_nodes[c] - k_nodes[a]))));
      }
      if (dk * len * len / 2.0 > tolerance_m) break;
      b = c;
    }
    while (b > a + 1 && record_error(record(a, b)) > tolerance_m) b = a + (b - a) / 2;
    records.push_back(record(a, b));
    a = b;
  }

  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto odr = doc.append_child("OpenDRIVE");
  auto header = odr.append_child("header");
  header.append_attribute("revMajor") = 1;
  header.append_attribute("revMinor") = 6;
  header.append_attribute("name") = "iwdsim route";
  header.append_attribute("version") = "1";
  header.append_attribute("vendor") = "iwdsim";
  auto rd = odr.append_child("road");
  rd.append_attribute("name") = "route";
  rd.append_attribute("length") = num(length_m).c_str();
  rd.append_attribute("id") = "1";
  rd.append_attribute("junction") = "-1";
  rd.append_child("link");
  auto type = rd.append_child("type");
  type.append_attribute("s") = "0";
  type.append_attribute("type") = "rural";

  XodrFit fit;
  fit.tolerance_m = tolerance_m;
  auto plan = rd.append_child("planView");
  for (const XodrRoad::Geometry& r : records) {
    auto g = plan.append_child("geometry");
    g.append_attribute("s") = num(r.s_m).c_str();
    g.append_attribute("x") = num(r.x_m).c_str();
    g.append_attribute("y") = num(r.y_m).c_str();
    g.append_attribute("hdg") = num(r.hdg_rad).c_str();
    g.append_attribute("length") = num(r.length_m).c_str();
    if (r.curv_start_per_m == 0.0 && r.curv_end_per_m == 0.0) {
      g.append_child("line");
    } else if (r.curv_start_per_m == r.curv_end_per_m) {
      g.append_child("arc").append_attribute("curvature") = num(r.curv_start_per_m).c_str();
    } else {
      auto sp = g.append_child("spiral");
      sp.append_attribute("curvStart") = num(r.curv_start_per_m).c_str();
      sp.append_attribute("curvEnd") = num(r.curv_end_per_m).c_str();
    }
    ++fit.records;
  }

  // Elevation: cubic Hermite records every 5 m.
  auto elev = rd.append_child("elevationProfile");
  for (double s0 = 0.0; s0 < length_m - 1e-9; s0 += 5.0) {
    const double s1 = std::min(s0 + 5.0, length_m), h = s1 - s0;
    const double z0 = geometry.at(s0).z_m, z1 = geometry.at(s1).z_m;
    const double g0 = route.at(s0).grade, g1 = route.at(s1).grade;
    const double d0 = g0 / std::sqrt(1 + g0 * g0), d1 = g1 / std::sqrt(1 + g1 * g1);
    const double c = (3 * (z1 - z0) / h - 2 * d0 - d1) / h;
    const double d = (d0 + d1 - 2 * (z1 - z0) / h) / (h * h);
    auto e = elev.append_child("elevation");
    e.append_attribute("s") = num(s0).c_str();
    e.append_attribute("a") = num(z0).c_str();
    e.append_attribute("b") = num(d0).c_str();
    e.append_attribute("c") = num(c).c_str();
    e.append_attribute("d") = num(d).c_str();
  }
  rd.append_child("lateralProfile");

  auto lsec = rd.append_child("lanes").append_child("laneSection");
  lsec.append_attribute("s") = "0";
  auto add_lane = [&](pugi::xml_node side, int id) {
    auto lane = side.append_child("lane");
    lane.append_attribute("id") = id;
    lane.append_attribute("type") = id == 0 ? "none" : "driving";
    lane.append_attribute("level") = "false";
    lane.append_child("link");
    if (id == 0) return;
    auto w = lane.append_child("width");
    for (const char* k : {"sOffset", "a", "b", "c", "d"})
      w.append_attribute(k) = std::string_view(k) == "a" ? num(lanes.lane_width_m).c_str() : "0";
    for (double s0 = 0.0; s0 < length_m - 1e-9; s0 += 10.0) {
      auto m = lane.append_child("material");
      m.append_attribute("sOffset") = num(s0).c_str();
      m.append_attribute("surface") = lanes.surface.c_str();
      m.append_attribute("friction") = num(route.at(s0).mu).c_str();
      m.append_attribute("roughness") = "0";
    }
  };
  add_lane(lsec.append_child("left"), 1);
  add_lane(lsec.append_child("center"), 0);
  add_lane(lsec.append_child("right"), -1);

  // Measure the plan-view error by reading back what was built, every 0.25 m.
  const XodrRoad back = parse_road(rd);
  for (const XodrRoad::Geometry& g : back.plan)
    fit.max_position_error_m = std::max(fit.max_position_error_m, record_error(g));
  auto ud = rd.append_child("userData");
  ud.append_attribute("code") = "iwdsim:planViewError";
  ud.append_attribute("value") =
      fmt::format("max position error {:.3g} m (measured every 0.25 m); enforced bound {:g} m",
                  fit.max_position_error_m, tolerance_m)
          .c_str();

  const fs::path tmp = tmp_name(file);
  if (!doc.save_file(tmp.c_str(), "  ")) throw std::runtime_error("cannot write " + tmp.string());
  commit_tmp(tmp, file);
  return fit;
}

road::PlanPoint XodrRoad::at(double s) const {
  if (plan.empty()) return {};
  s = std::clamp(s, 0.0, length_m);
  auto it = std::upper_bound(plan.begin(), plan.end(), s,
                             [](double v, const Geometry& g) { return v < g.s_m; });
  const Geometry& g = it == plan.begin() ? plan.front() : *(it - 1);
  const double u = std::clamp(s - g.s_m, 0.0, g.length_m);
  const double c = (g.curv_end_per_m - g.curv_start_per_m) / g.length_m;
  auto psi = [&](double v) { return g.hdg_rad + g.curv_start_per_m * v + 0.5 * c * v * v; };
  // 8-point Gauss–Legendre nodes and weights on [−1, 1].
  static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const int pieces = std::max(1, static_cast<int>(std::ceil(u / 2.0)));
  const double h = u / pieces;
  double x = g.x_m, y = g.y_m;
  for (int p = 0; p < pieces; ++p) {
    const double mid = (p + 0.5) * h;
    for (int i = 0; i < 4; ++i)
      for (double sign : {-1.0, 1.0}) {
        const double a = psi(mid + sign * kX[i] * 0.5 * h);
        x += 0.5 * h * kW[i] * std::cos(a);
        y += 0.5 * h * kW[i] * std::sin(a);
      }
  }
  double z = 0.0;
  if (!elevation.empty()) {
    auto e = std::upper_bound(elevation.begin(), elevation.end(), s,
                              [](double v, const Elevation& r) { return v < r.s_m; });
    const Elevation& r = e == elevation.begin() ? elevation.front() : *(e - 1);
    const double ds = s - r.s_m;
    z = r.a + ds * (r.b + ds * (r.c + ds * r.d));
  }
  return {x, y, z, psi(u)};
}

double XodrRoad::friction_at(double s) const {
  if (materials.empty()) return 0.0;
  auto it = std::upper_bound(materials.begin(), materials.end(), s,
                             [](double v, const Material& m) { return v < m.s_m; });
  return (it == materials.begin() ? materials.front() : *(it - 1)).friction;
}

XodrRoad read_route_xodr(const fs::path& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(file.c_str());
  if (!ok)
    throw std::runtime_error(file.string() + ": not readable XML (" + ok.description() + ")");
  const pugi::xml_node rd = doc.child("OpenDRIVE").child("road");
  if (!rd) throw std::runtime_error(file.string() + ": no OpenDRIVE road");
  return parse_road(rd);
}

}  // namespace iwdsim::io
