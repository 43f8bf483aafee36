// GPS tracks as routes (docs/routes.md §8): reading GPX and CSV, the PROJ projection, and the
// scenario's `route: { gps: ... }` mapping.
#include "io/gps_track.hpp"

#include <fmt/format.h>
#include <proj.h>

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/road_grid.hpp"
#include "io/csv.hpp"
#include "io/input_file.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxPointProblems = 20;  // then one "more problems" line, as the CSV readers do

// The name of an element without its namespace prefix ("gpx:trkpt" -> "trkpt").
std::string_view local_name(const pugi::xml_node& n) {
  const std::string_view name = n.name();
  const auto colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

pugi::xml_node child_named(const pugi::xml_node& n, std::string_view name) {
  for (pugi::xml_node c : n.children())
    if (c.type() == pugi::node_element && local_name(c) == name) return c;
  return {};
}

// Line of a byte offset of the text (1-based).
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') nl_.push_back(static_cast<std::ptrdiff_t>(i));
  }
  int line(std::ptrdiff_t offset) const {
    return static_cast<int>(std::lower_bound(nl_.begin(), nl_.end(), offset) - nl_.begin()) + 1;
  }

 private:
  std::vector<std::ptrdiff_t> nl_;
};

// Checks one point's numbers; each problem is one diagnostic at the point's line.
int check_point(const GpsPoint& p, const std::string& file, Diagnostics& diag) {
  int problems = 0;
  auto bad = [&](const char* key, double v, const char* allowed) {
    diag.add({file, key, p.line, fmt::format("{}", v), allowed});  // as written (shortest)
    ++problems;
  };
  if (!(p.lat_deg >= -90.0 && p.lat_deg <= 90.0))
    bad("lat", p.lat_deg, "a latitude in [-90, 90] degrees");
  if (!(p.lon_deg >= -180.0 && p.lon_deg <= 180.0))
    bad("lon", p.lon_deg, "a longitude in [-180, 180] degrees");
  if (!std::isfinite(p.ele_m)) bad("ele", p.ele_m, "a finite elevation [m]");
  if (!std::isnan(p.mu) && !(p.mu > 0.0 && p.mu <= 2.0)) bad("mu", p.mu, "a number in (0, 2]");
  if (!std::isnan(p.f) && !(p.f >= 0.0 && p.f <= 0.5)) bad("f", p.f, "a number in [0, 0.5]");
  return problems;
}

// A number in an attribute or element text; NaN (reported) when there is none or it is not one.
double gpx_number(const char* text, const std::string& file, const char* key, int line,
                  const char* what, Diagnostics& diag) {
  const std::optional<double> v = csv_cell_number(text);
  if (!v) {
    const std::string t = text;
    diag.add({file, key, line, t.empty() ? "no value" : "'" + t + "' (not a number)", what});
    return std::nan("");
  }
  return *v;
}

// One trkpt / rtept element.
GpsPoint read_gpx_point(const pugi::xml_node& n, int line, const std::string& file,
                        Diagnostics& diag) {
  GpsPoint p;
  p.line = line;
  p.lat_deg = gpx_number(n.attribute("lat").value(), file, "lat", line, "a latitude [deg]", diag);
  p.lon_deg = gpx_number(n.attribute("lon").value(), file, "lon", line, "a longitude [deg]", diag);
  const pugi::xml_node ele = child_named(n, "ele");
  if (!ele)
    diag.add({file, "ele", line, "no <ele> (elevation)", "every point with its elevation [m]"});
  else
    p.ele_m = gpx_number(ele.child_value(), file, "ele", line, "an elevation [m]", diag);
  if (const pugi::xml_node ext = child_named(n, "extensions")) {
    for (const char* key : {"mu", "f"}) {
      const pugi::xml_node e = ext.child(fmt::format("iwdsim:{}", key).c_str());
      if (!e) continue;
      (key[0] == 'm' ? p.mu : p.f) =
          gpx_number(e.child_value(), file, key, line, "a number [-]", diag);
    }
  }
  return p;
}

// The points of the track segments (all <trk>, all <trkseg>, in order), else of the routes.
std::vector<pugi::xml_node> gpx_point_nodes(const pugi::xml_node& gpx) {
  std::vector<pugi::xml_node> out;
  for (const char* outer : {"trk", "rte"}) {
    for (pugi::xml_node t : gpx.children()) {
      if (local_name(t) != outer) continue;
      if (outer[0] == 'r') {
        for (pugi::xml_node q : t.children())
          if (local_name(q) == "rtept") out.push_back(q);
        continue;
      }
      for (pugi::xml_node seg : t.children())
        if (local_name(seg) == "trkseg")
          for (pugi::xml_node q : seg.children())
            if (local_name(q) == "trkpt") out.push_back(q);
    }
    if (!out.empty()) break;
  }
  return out;
}

// The bounds on the number of points, once the points are in.
void check_count(std::size_t n, bool over, const std::string& file, int line, Diagnostics& diag) {
  if (over)
    diag.add({file, "", line, fmt::format("more than {} points", kMaxTrackPoints),
              fmt::format("a track of 2 to {} points (io::kMaxTrackPoints)", kMaxTrackPoints)});
  else if (n < 2)
    diag.add({file, "", line, n == 0 ? "no track points" : "a single point",
              "a track of at least 2 points (trkpt of trk/trkseg, or rtept of rte)"});
}

bool ends_with_gpx(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gpx";
}

}  // namespace

std::vector<GpsPoint> parse_gpx(const std::string& text, const std::string& name,
                                Diagnostics& diag) {
  const std::size_t before = diag.items().size();
  const LineIndex lines(text);
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(text.data(), text.size());
  if (!ok) {
    diag.add({name, "", lines.line(ok.offset), fmt::format("malformed XML ({})", ok.description()),
              "a GPX 1.0 or 1.1 file"});
    return {};
  }
  const pugi::xml_node gpx = doc.document_element();
  if (local_name(gpx) != "gpx") {
    diag.add({name, "", gpx ? lines.line(gpx.offset_debug()) : 1,
              gpx ? fmt::format("root element <{}>", gpx.name()) : "no root element",
              "a GPX file (root element <gpx>)"});
    return {};
  }
  const std::vector<pugi::xml_node> nodes = gpx_point_nodes(gpx);
  std::vector<GpsPoint> pts;
  int problems = 0;
  for (const pugi::xml_node& n : nodes) {
    if (pts.size() == kMaxTrackPoints) break;
    const std::size_t was = diag.items().size();
    pts.push_back(read_gpx_point(n, lines.line(n.offset_debug()), name, diag));
    problems += static_cast<int>(diag.items().size() - was) + check_point(pts.back(), name, diag);
    if (problems >= kMaxPointProblems) {
      diag.add({name, "", pts.back().line, "more problems (the first 20 are shown)",
                "a file without them"});
      return {};
    }
  }
  const bool over = nodes.size() > kMaxTrackPoints;
  check_count(
      pts.size(), over, name,
      over ? lines.line(nodes[kMaxTrackPoints].offset_debug()) : lines.line(gpx.offset_debug()),
      diag);
  if (diag.items().size() != before) return {};
  return pts;
}

namespace {

// Index of the first header cell that is one of `names` (case and blanks aside), or −1.
int csv_column(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string h(trimmed(header[i]));
    std::transform(h.begin(), h.end(), h.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* n : names)
      if (h == n) return static_cast<int>(i);
  }
  return -1;
}

std::vector<GpsPoint> read_csv_track(const fs::path& file, Diagnostics& diag) {
  const std::size_t before = diag.items().size();
  CsvReader in(file, "GPS track CSV file", diag, {true, kMaxTrackPoints + 2, kMaxCsvLineBytes});
  const std::string name = in.file_name();
  std::vector<std::string> row;
  if (!in.next(row)) {
    if (!in.failed())
      diag.add({name, "", 1, "an empty file", "a header line lat,lon,ele and one row per point"});
    return {};
  }
  const int cl = csv_column(row, {"lat", "lat_deg", "latitude"});
  const int cn = csv_column(row, {"lon", "lon_deg", "lng", "long", "longitude"});
  const int ce = csv_column(
      row, {"ele", "ele_m", "elevation", "elevation_m", "alt", "alt_m", "altitude", "altitude_m"});
  const int cm = csv_column(row, {"mu"}), cf = csv_column(row, {"f"});
  if (cl < 0 || cn < 0 || ce < 0) {
    diag.add({name, "", in.line(), "no latitude, longitude or elevation column",
              "a header naming lat (or latitude), lon (or longitude, lng) and ele (or elevation, "
              "alt); mu and f optional"});
    return {};
  }
  std::vector<GpsPoint> pts;
  int problems = 0;
  bool over = false;
  while (in.next(row)) {
    if (pts.size() == kMaxTrackPoints) {
      over = true;
      break;
    }
    GpsPoint p;
    p.line = in.line();
    auto cell = [&](int c, const char* key, double& out) {
      const std::optional<double> v = c < static_cast<int>(row.size())
                                          ? csv_cell_number(row[static_cast<std::size_t>(c)])
                                          : std::nullopt;
      if (v) return void(out = *v);
      diag.add({name, key, p.line, "no number", "a number in every row"});
      out = std::nan(""), ++problems;
    };
    cell(cl, "lat", p.lat_deg), cell(cn, "lon", p.lon_deg), cell(ce, "ele", p.ele_m);
    if (cm >= 0) cell(cm, "mu", p.mu);
    if (cf >= 0) cell(cf, "f", p.f);
    problems += check_point(p, name, diag);
    pts.push_back(p);
    if (problems >= kMaxPointProblems) {
      diag.add({name, "", p.line, "more problems (the first 20 are shown)", "a file without them"});
      return {};
    }
  }
  if (in.failed()) return {};
  check_count(pts.size(), over, name, over ? in.line() : 1, diag);
  if (diag.items().size() != before) return {};
  return pts;
}

}  // namespace

std::vector<GpsPoint> read_gps_track(const fs::path& file, Diagnostics& diag) {
  if (!ends_with_gpx(file)) return read_csv_track(file, diag);
  std::string text;
  if (!read_input_file(file, "GPX file", kMaxGpxBytes, text, diag)) return {};
  return parse_gpx(text, file.string(), diag);
}

TrackPlane project_track(const std::vector<GpsPoint>& points, const std::string& file,
                         Diagnostics& diag) {
  TrackPlane plane;
  if (points.empty()) return plane;
  // Centre: the middle of the latitude range and of the longitude range unwrapped along the
  // track (each longitude within 180° of the one before), so a track across the antimeridian
  // is centred on it.
  double lat_lo = 90, lat_hi = -90, lon = points.front().lon_deg, lon_lo = lon, lon_hi = lon;
  for (const GpsPoint& p : points) {
    lon += std::remainder(p.lon_deg - lon, 360.0);
    lon_lo = std::min(lon_lo, lon), lon_hi = std::max(lon_hi, lon);
    lat_lo = std::min(lat_lo, p.lat_deg), lat_hi = std::max(lat_hi, p.lat_deg);
  }
  plane.lat0_deg = 0.5 * (lat_lo + lat_hi);
  plane.lon0_deg = std::remainder(0.5 * (lon_lo + lon_hi), 360.0);
  PJ_CONTEXT* ctx = proj_context_create();
  // Geographic degrees (lon, lat) to transverse Mercator metres (x east, y north); PROJ reduces
  // λ − λ0 to (−180°, 180°], so the antimeridian needs nothing more.
  const std::string def = fmt::format(
      "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
      "+step +proj=tmerc +lat_0={:.17g} +lon_0={:.17g} +k_0=1 +x_0=0 +y_0=0 +ellps=WGS84",
      plane.lat0_deg, plane.lon0_deg);
  PJ* pj = proj_create(ctx, def.c_str());
  if (!pj) {
    const std::string why = proj_context_errno_string(ctx, proj_context_errno(ctx));
    proj_context_destroy(ctx);
    throw std::runtime_error("PROJ refused the track's projection: " + why);
  }
  plane.points.reserve(points.size());
  for (const GpsPoint& p : points) {
    const PJ_COORD c = proj_trans(pj, PJ_FWD, proj_coord(p.lon_deg, p.lat_deg, 0, 0));
    road::TrackPoint q;
    q.x_m = c.xy.x, q.y_m = c.xy.y, q.z_m = p.ele_m, q.mu = p.mu, q.f = p.f;
    if (!(std::abs(q.x_m) <= kMaxTrackHalfWidth_m))
      diag.add({file, "lon", p.line,
                fmt::format("a point {:.0f} km from the track's central "
                            "meridian {:g}°",
                            q.x_m / 1e3, plane.lon0_deg),
                fmt::format("a track within {:g} km east and west of the middle of its longitudes",
                            kMaxTrackHalfWidth_m / 1e3)});
    plane.points.push_back(q);
  }
  proj_destroy(pj);
  proj_context_destroy(ctx);
  return plane;
}

const core::ParamTable<road::SmoothingParams>& gps_smoothing_params() {
  using D = road::SmoothingParams;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "window_m", .unit = "m", .member = &D::window_m, .range = Range::closed(1.0, 2000.0),
       .doc = "window of the plan-view Savitzky–Golay filter (x, y)"},
      {.key = "elevation_window_m", .unit = "m", .member = &D::elevation_window_m,
       .range = Range::closed(1.0, 5000.0), .doc = "window of the elevation filter (z)"},
      {.key = "degree", .unit = "-", .member = &D::degree, .range = Range::closed(2, 6),
       .doc = "degree of the fitted polynomials"},
  };
  // clang-format on
  return t;
}

GpsRoute import_gps_route(const fs::path& file, const road::SmoothingParams& p, double mu, double f,
                          Diagnostics& diag) {
  GpsRoute out;
  out.mu = mu, out.f = f;
  const std::size_t before = diag.items().size();
  const std::vector<GpsPoint> pts = read_gps_track(file, diag);
  if (diag.items().size() != before) return out;
  out.points = pts.size();
  const TrackPlane plane = project_track(pts, file.string(), diag);
  if (diag.items().size() != before) return out;
  double length = 0.0;
  for (std::size_t i = 1; i < plane.points.size(); ++i)
    length += std::hypot(plane.points[i].x_m - plane.points[i - 1].x_m,
                         plane.points[i].y_m - plane.points[i - 1].y_m);
  if (!(length >= 2.0 * p.step_m && length <= kMaxTrackLength_m)) {
    diag.add({file.string(), "", pts.front().line,
              fmt::format("a track {:g} m long in plan", length),
              fmt::format("a track {:g} m (two steps of the road grid) to {:g} km long",
                          2.0 * p.step_m, kMaxTrackLength_m / 1e3)});
    return out;
  }
  out.track = road::smooth_track(plane.points, p);
  out.route = road::to_table_route(out.track, mu, f);
  out.track.s_m.clear(), out.track.road.clear();
  return out;
}

GpsRoute read_gps_route(MapReader& g, const fs::path& base) {
  Diagnostics& diag = g.diagnostics();
  const std::size_t before = diag.items().size();
  const std::string file = g.string("file");
  if (g.has("file") && file.empty()) g.problem("file", "'' (an empty path)", "a path to a track");
  road::SmoothingParams sp;
  sp.step_m = core::RoadGrid::kStep_m;
  MapReader sm = g.map("smoothing");
  read_fields(sm, gps_smoothing_params(), sp);
  sm.finish();
  GpsRoute out;
  out.surface = "asphalt";
  core::RoadPoint surface;  // μ, f where neither the preset nor the keys say (constant road's)
  if (g.has("surface")) {
    const std::string preset = g.string("surface");
    if (const std::string allowed = unknown_road_preset(preset); !allowed.empty()) {
      g.problem("surface", "unknown preset '" + preset + "'", allowed);
    } else {
      const road::RoadDef def = load_road(preset, base, diag);
      const road::ExpectedStats st = road::expected_stats(def);
      surface.mu = st.mu_mean, surface.f = st.f_mean;
      out.surface = def.surface, out.lane_width_m = def.lane_width_m;
    }
  }
  surface.mu = g.number("mu", Range::open_closed(0.0, 2.0), surface.mu);
  surface.f = g.number("f", Range::closed(0.0, 0.5), surface.f);
  g.finish();
  if (diag.items().size() != before || file.empty()) return out;
  const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base / file;
  GpsRoute r = import_gps_route(path, sp, surface.mu, surface.f, diag);
  r.surface = out.surface, r.lane_width_m = out.lane_width_m;
  return r;
}

}  // namespace iwdsim::io
