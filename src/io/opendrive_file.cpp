// OpenDRIVE files as routes (docs/routes.md, "Importing OpenDRIVE"): the XML read with pugixml,
// every problem located at its line; the chain of roads resolved through links and junctions;
// the header's geoReference checked with PROJ.
#include "io/opendrive_file.hpp"

#include <fmt/format.h>
#include <proj.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <stdexcept>

#include "core/road_grid.hpp"
#include "io/input_file.hpp"
#include "io/json_file.hpp"
#include "io/number_format.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

// Longest road read [m] (100 km): it bounds the sampling's work and memory.
constexpr double kMaxRoadLength_m = 1e5;
// The sharpest plan-view curvature taken [1/m] (radius 1 m), as route files allow.
constexpr double kMaxCurvature_per_m = 1.0;

// A link of a road's end to a road or a junction.
struct Link {
  bool junction = false;
  std::string id;
  bool to_end = false;  // contactPoint="end"
  int line = 0;
};

struct RoadEntry {
  road::OpenDriveRoad road;
  std::optional<Link> predecessor, successor;
  std::string junction = "-1";  // the junction a connecting road belongs to
  int line = 0;
  std::vector<std::pair<double, std::set<int>>> border_lanes;  // lanes given by border, not width
};

struct Connection {
  std::string incoming, connecting;
  bool to_end = false;  // contactPoint on the connecting road
  int line = 0;
};

struct Junction {
  std::vector<Connection> connections;
  int line = 0;
};

// The parsed file: roads and junctions by id.
struct Network {
  std::map<std::string, RoadEntry> roads;
  std::map<std::string, Junction> junctions;
  std::string geo_reference;
  int geo_line = 0;
};

class XmlReader {
 public:
  XmlReader(const std::string& text, std::string name, Diagnostics& diag)
      : text_(text), name_(std::move(name)), diag_(diag) {}

  int line(const pugi::xml_node& n) const {
    const std::ptrdiff_t off = n.offset_debug();
    return off < 0 ? 0 : text_position(text_, static_cast<std::size_t>(off)).line;
  }
  void problem(const pugi::xml_node& n, const std::string& path, const std::string& found,
               const std::string& allowed) {
    diag_.add({name_, path, line(n), found, allowed});
  }
  void problem_at(int line, const std::string& path, const std::string& found,
                  const std::string& allowed) {
    diag_.add({name_, path, line, found, allowed});
  }
  // A finite number attribute; `def` when absent (a problem when there is none).
  double number(const pugi::xml_node& n, const char* attr, const std::string& path,
                std::optional<double> def = std::nullopt) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
      if (def) return *def;
      problem(n, path + "." + attr, "no value (missing attribute)", "a finite number");
      return NAN;
    }
    const char* v = a.value();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(v, &end);
    while (end && (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')) ++end;
    if (end == v || *end != '\0' || !std::isfinite(x) || errno == ERANGE) {
      problem(n, path + "." + attr, fmt::format("'{}'", std::string(v).substr(0, 40)),
              "a finite number");
      return NAN;
    }
    return x;
  }
  const std::string& name() const { return name_; }
  Diagnostics& diag() { return diag_; }

 private:
  const std::string& text_;
  std::string name_;
  Diagnostics& diag_;
};

std::string road_path(const std::string& id) {
  return "road[id=" + id + "]";
}

void read_plan_view(XmlReader& x, const pugi::xml_node& rd, RoadEntry& e) {
  const std::string path = road_path(e.road.id) + ".planView.geometry";
  for (const pugi::xml_node g : rd.child("planView").children("geometry")) {
    const road::PlanGeometry::Start st{x.number(g, "s", path), x.number(g, "x", path),
                                       x.number(g, "y", path), x.number(g, "hdg", path),
                                       x.number(g, "length", path)};
    // Within the road (to rounding), so that the sampling's work is bounded by the road's.
    const double most = e.road.length_m * (1 + 1e-6) + 1e-3;
    if (!(st.length_m >= 0.0 && st.length_m <= most)) {
      if (!std::isnan(st.length_m))
        x.problem(g, path + ".length", text_number(st.length_m),
                  "a length in [0, " + text_number(e.road.length_m) + "] (the road's)");
      continue;
    }
    if (std::isnan(st.s_m + st.x_m + st.y_m + st.heading_rad)) continue;
    pugi::xml_node kind = g.first_child();
    while (kind && kind.type() != pugi::node_element) kind = kind.next_sibling();
    const std::string k = kind ? kind.name() : "";
    auto curvature = [&](const char* attr) {
      const double c = x.number(kind, attr, path + "." + k);
      if (std::abs(c) > kMaxCurvature_per_m)
        x.problem(kind, path + "." + k + "." + attr, text_number(c),
                  "a curvature in [-1, 1] 1/m (a radius of at least 1 m)");
      return std::abs(c) <= kMaxCurvature_per_m ? c : NAN;
    };
    if (k == "line") {
      e.road.plan.push_back(road::PlanGeometry::line(st));
    } else if (k == "arc") {
      const double c = curvature("curvature");
      if (!std::isnan(c)) e.road.plan.push_back(road::PlanGeometry::arc(st, c));
    } else if (k == "spiral") {
      const double k0 = curvature("curvStart"), k1 = curvature("curvEnd");
      if (!std::isnan(k0 + k1)) e.road.plan.push_back(road::PlanGeometry::spiral(st, k0, k1));
    } else if (k == "poly3") {
      const std::string p = path + ".poly3";
      e.road.plan.push_back(
          road::PlanGeometry::poly3(st, x.number(kind, "a", p), x.number(kind, "b", p),
                                    x.number(kind, "c", p), x.number(kind, "d", p)));
    } else if (k == "paramPoly3") {
      const std::string p = path + ".paramPoly3";
      road::ParamPoly3 c{x.number(kind, "aU", p), x.number(kind, "bU", p), x.number(kind, "cU", p),
                         x.number(kind, "dU", p), x.number(kind, "aV", p), x.number(kind, "bV", p),
                         x.number(kind, "cV", p), x.number(kind, "dV", p), 1.0};
      const std::string range = kind.attribute("pRange").as_string("normalized");
      if (range == "arcLength") {
        c.p_end = st.length_m;
      } else if (range != "normalized") {
        x.problem(kind, p + ".pRange", "'" + range + "'", "one of arcLength, normalized");
        continue;
      }
      e.road.plan.push_back(road::PlanGeometry::param_poly3(st, c));
    } else {
      x.problem(kind ? kind : g, path,
                k.empty() ? "no geometry type" : "unknown geometry type '" + k + "'",
                "one of line, arc, spiral, poly3, paramPoly3");
    }
  }
  if (e.road.plan.empty())
    x.problem(rd, road_path(e.road.id) + ".planView", "no geometry", "at least one geometry");
  std::stable_sort(e.road.plan.begin(), e.road.plan.end(),
                   [](const auto& a, const auto& b) { return a.s_m() < b.s_m(); });
  e.road.close_headings();
}

// Cubic records `name` under `parent`, at s = base + the attribute `s_attr`.
road::CubicProfile read_cubics(XmlReader& x, const pugi::xml_node& parent, const char* name,
                               const char* s_attr, double base, const std::string& path) {
  road::CubicProfile prof;
  for (const pugi::xml_node r : parent.children(name)) {
    const std::string p = path + "." + name;
    prof.records.push_back({base + x.number(r, s_attr, p), x.number(r, "a", p, 0.0),
                            x.number(r, "b", p, 0.0), x.number(r, "c", p, 0.0),
                            x.number(r, "d", p, 0.0)});
  }
  std::stable_sort(prof.records.begin(), prof.records.end(),
                   [](const auto& a, const auto& b) { return a.s_m < b.s_m; });
  return prof;
}

void read_lanes(XmlReader& x, const pugi::xml_node& rd, RoadEntry& e) {
  const std::string path = road_path(e.road.id) + ".lanes";
  const pugi::xml_node lanes = rd.child("lanes");
  e.road.lane_offset = read_cubics(x, lanes, "laneOffset", "s", 0.0, path);
  for (const pugi::xml_node sec : lanes.children("laneSection")) {
    road::LaneSection ls;
    ls.s_m = x.number(sec, "s", path + ".laneSection");
    std::set<int> borders;
    for (const char* side : {"left", "right"})
      for (const pugi::xml_node lane : sec.child(side).children("lane")) {
        const int id = lane.attribute("id").as_int(0);
        const std::string lp = fmt::format("{}.laneSection.{}.lane[id={}]", path, side, id);
        if (id == 0 || (id > 0) != (std::string(side) == "left")) {
          x.problem(
              lane, lp + ".id", fmt::format("'{}'", lane.attribute("id").value()),
              std::string("a whole number ") + (id > 0 ? "< 0 on the right" : "> 0 on the left"));
          continue;
        }
        if (!lane.child("width") && lane.child("border")) borders.insert(id);
        ls.widths[id] = read_cubics(x, lane, "width", "sOffset", ls.s_m, lp);
        if (!road::drivable_lane_type(lane.attribute("type").as_string("driving")))
          ls.not_drivable.insert(id);
      }
    if (!borders.empty()) e.border_lanes.emplace_back(ls.s_m, borders);
    e.road.sections.push_back(std::move(ls));
  }
  std::stable_sort(e.road.sections.begin(), e.road.sections.end(),
                   [](const auto& a, const auto& b) { return a.s_m < b.s_m; });
}

std::optional<Link> read_link(XmlReader& x, const pugi::xml_node& n, const std::string& path) {
  if (!n) return std::nullopt;
  Link l;
  const std::string type = n.attribute("elementType").as_string("road");
  if (type != "road" && type != "junction") {
    x.problem(n, path + ".elementType", "'" + type + "'", "one of road, junction");
    return std::nullopt;
  }
  l.junction = type == "junction";
  l.id = n.attribute("elementId").as_string();
  const std::string cp = n.attribute("contactPoint").as_string("start");
  if (!l.junction && cp != "start" && cp != "end")
    x.problem(n, path + ".contactPoint", "'" + cp + "'", "one of start, end");
  l.to_end = cp == "end";
  l.line = x.line(n);
  return l;
}

void read_road(XmlReader& x, const pugi::xml_node& rd, Network& net) {
  RoadEntry e;
  e.road.id = rd.attribute("id").as_string();
  e.line = x.line(rd);
  const std::string path = road_path(e.road.id);
  if (net.roads.count(e.road.id)) {
    x.problem(rd, path, "a second road with id '" + e.road.id + "'", "one road per id");
    return;
  }
  e.road.length_m = x.number(rd, "length", path);
  if (!(e.road.length_m > 0.0 && e.road.length_m <= kMaxRoadLength_m)) {
    if (!std::isnan(e.road.length_m))
      x.problem(rd, path + ".length", text_number(e.road.length_m),
                fmt::format("a length in (0, {:g}] m", kMaxRoadLength_m));
    return;
  }
  e.junction = rd.attribute("junction").as_string("-1");
  e.predecessor = read_link(x, rd.child("link").child("predecessor"), path + ".link.predecessor");
  e.successor = read_link(x, rd.child("link").child("successor"), path + ".link.successor");
  read_plan_view(x, rd, e);
  e.road.elevation = read_cubics(x, rd.child("elevationProfile"), "elevation", "s", 0.0,
                                 path + ".elevationProfile");
  e.road.superelevation = read_cubics(x, rd.child("lateralProfile"), "superelevation", "s", 0.0,
                                      path + ".lateralProfile");
  read_lanes(x, rd, e);
  net.roads.emplace(e.road.id, std::move(e));
}

void read_junction(XmlReader& x, const pugi::xml_node& jn, Network& net) {
  Junction j;
  j.line = x.line(jn);
  const std::string id = jn.attribute("id").as_string();
  for (const pugi::xml_node c : jn.children("connection")) {
    const std::string cp = c.attribute("contactPoint").as_string("start");
    if (cp != "start" && cp != "end")
      x.problem(c, "junction[id=" + id + "].connection.contactPoint", "'" + cp + "'",
                "one of start, end");
    j.connections.push_back({c.attribute("incomingRoad").as_string(),
                             c.attribute("connectingRoad").as_string(), cp == "end", x.line(c)});
  }
  net.junctions[id] = std::move(j);
}

// The header's geoReference, checked by building it with PROJ.
void read_geo_reference(XmlReader& x, const pugi::xml_node& header, Network& net) {
  const pugi::xml_node geo = header.child("geoReference");
  if (!geo) return;
  std::string s = geo.text().as_string();
  const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  s = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  net.geo_reference = s;
  net.geo_line = x.line(geo);
  if (s.empty()) return;
  PJ_CONTEXT* ctx = proj_context_create();
  proj_log_level(ctx, PJ_LOG_NONE);
  PJ* pj = proj_create(ctx, s.c_str());
  if (!pj) {
    const int err = proj_context_errno(ctx);
    const char* why = proj_context_errno_string(ctx, err);
    x.problem(geo, "header.geoReference",
              fmt::format("'{}', which PROJ refuses ({})", s.substr(0, 120), why ? why : "invalid"),
              "a PROJ string or CRS that PROJ can build (proj_create), or no geoReference");
  } else {
    proj_destroy(pj);
  }
  proj_context_destroy(ctx);
}

bool parse_network(const std::string& text, XmlReader& x, Network& net) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!ok) {
    const TextPosition p =
        text_position(text, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, ok.offset)));
    Diagnostic d{x.name(), "", p.line, fmt::format("malformed XML ({})", ok.description()),
                 "an OpenDRIVE file (XML)"};
    d.column = p.column;
    x.diag().add(std::move(d));
    return false;
  }
  const pugi::xml_node odr = doc.child("OpenDRIVE");
  if (!odr) {
    x.diag().add({x.name(), "", 1, "no OpenDRIVE element", "an OpenDRIVE file"});
    return false;
  }
  read_geo_reference(x, odr.child("header"), net);
  for (const pugi::xml_node rd : odr.children("road")) read_road(x, rd, net);
  for (const pugi::xml_node jn : odr.children("junction")) read_junction(x, jn, net);
  return true;
}

}  // namespace

namespace {

struct Step {
  const RoadEntry* e;
  bool reversed;
};

class ChainBuilder {
 public:
  ChainBuilder(const Network& net, XmlReader& x, const RequestPlace& where)
      : net_(net), x_(x), where_(where) {}

  // The chain through the named roads, connecting roads inserted; empty on a problem.
  std::vector<Step> build(const std::vector<std::string>& ids) {
    for (const std::string& id : ids)
      if (!net_.roads.count(id)) {
        std::string known;
        int n = 0;
        for (const auto& [rid, e] : net_.roads)
          if (n++ < 20) known += (known.empty() ? "'" : ", '") + rid + "'";
        x_.diag().add({where_.file, where_.key_path, where_.line,
                       "road '" + id + "', which " + x_.name() + " does not have",
                       known.empty() ? "a file with roads" : "a road of the file: " + known});
        return {};
      }
    chain_.push_back({&net_.roads.at(ids[0]), false});
    for (std::size_t k = 1; k < ids.size(); ++k)
      if (!next(ids[k])) return {};
    return chain_;
  }

 private:
  bool push(const std::string& id, bool reversed, int line, const std::string& via) {
    for (const Step& s : chain_)
      if (s.e->road.id == id) {
        std::string path;
        for (const Step& t : chain_) path += t.e->road.id + " -> ";
        x_.diag().add({x_.name(), via, line,
                       "a junction loop: road '" + id + "' comes again (" + path + id + ")",
                       "a chain that takes each road once"});
        return false;
      }
    chain_.push_back({&net_.roads.at(id), reversed});
    return true;
  }

  bool next(const std::string& id) {
    const RoadEntry& cur = *chain_.back().e;
    const bool rev = chain_.back().reversed;
    const std::optional<Link>& link = rev ? cur.predecessor : cur.successor;
    const std::string lpath =
        road_path(cur.road.id) + (rev ? ".link.predecessor" : ".link.successor");
    if (!link) {
      x_.diag().add({x_.name(), lpath, cur.line,
                     "no link at the road's " + std::string(rev ? "start" : "end") +
                         " (the chain goes on to road '" + id + "')",
                     "a link to road '" + id + "' or to a junction that leads there"});
      return false;
    }
    if (!link->junction) {
      if (link->id != id) {
        x_.diag().add({x_.name(), lpath + ".elementId", link->line,
                       "road '" + link->id + "' (the chain names road '" + id + "' next)",
                       "a link to the next road of the chain"});
        return false;
      }
      return push(id, link->to_end, link->line, lpath);
    }
    return through_junction(cur, *link, id);
  }

  bool through_junction(const RoadEntry& cur, const Link& link, const std::string& id) {
    const std::string jpath = "junction[id=" + link.id + "]";
    const auto jit = net_.junctions.find(link.id);
    if (jit == net_.junctions.end()) {
      x_.diag().add({x_.name(), road_path(cur.road.id) + ".link", link.line,
                     "junction '" + link.id + "', which the file does not have",
                     "a link to a junction of the file"});
      return false;
    }
    const Junction& j = jit->second;
    const RoadEntry& target = net_.roads.at(id);
    if (target.junction == link.id) {  // the chain names the connecting road itself
      for (const Connection& c : j.connections)
        if (c.incoming == cur.road.id && c.connecting == id)
          return push(id, c.to_end, c.line, jpath);
    }
    std::vector<const Connection*> found;
    std::string from;
    for (const Connection& c : j.connections) {
      if (c.incoming != cur.road.id) continue;
      const auto r = net_.roads.find(c.connecting);
      if (r == net_.roads.end()) {
        x_.diag().add({x_.name(), jpath + ".connection.connectingRoad", c.line,
                       "road '" + c.connecting + "', which the file does not have",
                       "a connecting road of the file"});
        return false;
      }
      const std::optional<Link>& far = c.to_end ? r->second.predecessor : r->second.successor;
      const std::string to = far && !far->junction ? far->id : "?";
      from += (from.empty() ? "" : ", ") + c.connecting + " to " + to;
      if (far && !far->junction && far->id == id) found.push_back(&c);
    }
    if (found.size() != 1) {
      const bool none = found.empty();
      std::string names;
      for (const Connection* c : found)
        names += (names.empty() ? "'" : ", '") + c->connecting + "'";
      x_.diag().add(
          {x_.name(), jpath, j.line,
           none ? fmt::format("no connection from road '{}' to road '{}' (from it: {})",
                              cur.road.id, id, from.empty() ? "none" : from)
                : fmt::format("an ambiguous junction: connecting roads {} each lead from road "
                              "'{}' to road '{}'",
                              names, cur.road.id, id),
           none ? "a junction that connects the chain's roads"
                : "roads: naming one of them between '" + cur.road.id + "' and '" + id + "'"});
      return false;
    }
    const Connection& c = *found.front();
    const RoadEntry& conn = net_.roads.at(c.connecting);
    if (!push(c.connecting, c.to_end, j.line, jpath)) return false;
    const Link& far = *(c.to_end ? conn.predecessor : conn.successor);
    return push(id, far.to_end, j.line, jpath);
  }

  const Network& net_;
  XmlReader& x_;
  const RequestPlace& where_;
  std::vector<Step> chain_;
};

// Every section of every road must have the lane (and the lanes between it and the centre).
bool check_lanes(const std::vector<Step>& chain, int lane, XmlReader& x) {
  if (lane == 0) return true;
  for (const Step& s : chain) {
    const int id = s.reversed ? -lane : lane;
    const RoadEntry& e = *s.e;
    if (e.road.sections.empty()) {
      x.problem_at(e.line, road_path(e.road.id) + ".lanes",
                   fmt::format("no laneSection (lane {} is asked for)", id),
                   "a road with lanes, or lane: 0 (the reference line)");
      return false;
    }
    for (const road::LaneSection& sec : e.road.sections) {
      const int side = id > 0 ? 1 : -1;
      for (int k = side; k != id + side; k += side) {
        if (sec.widths.count(k) && !sec.widths.at(k).records.empty()) continue;
        std::string have;
        for (const auto& [lid, w] : sec.widths)
          have += (have.empty() ? "" : ", ") + std::to_string(lid);
        bool border = false;
        for (const auto& [bs, ids] : e.border_lanes) border |= bs == sec.s_m && ids.count(k);
        x.problem_at(e.line, road_path(e.road.id) + ".lanes.laneSection",
                     fmt::format("no lane {} with width records in the section at s = {}{}{}", k,
                                 text_number(sec.s_m),
                                 k == id ? "" : fmt::format(" (lane {} lies beyond it)", id),
                                 border ? " (it has border records, which are not read)" : ""),
                     "a lane of the section: " + (have.empty() ? std::string("none") : have));
        return false;
      }
    }
  }
  return true;
}

}  // namespace

namespace {

std::string describe(const OpenDriveRequest& req, const std::vector<std::string>& chain,
                     double length_m, const std::string& geo) {
  std::string roads;
  for (const std::string& id : chain) roads += (roads.empty() ? "" : " -> ") + id;
  std::string d =
      fmt::format("opendrive {}, road{} {}, lane {}, {:.6g} m, mu {:g}, f {:g}",
                  req.named.empty() ? req.shown : req.named, chain.size() == 1 ? "" : "s", roads,
                  req.lane, length_m, req.mu, req.f);
  if (!geo.empty()) d += ", geoReference " + geo;
  return d;
}

// The sampled route's values must be finite (a curve's polynomial may overflow).
bool check_finite(const road::SampledChain& c, const std::string& name, Diagnostics& diag) {
  const auto& pts = c.route->points();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const core::RoadPoint& p = pts[i];
    if (std::isfinite(p.curvature_per_m + p.grade + p.bank_rad) && std::abs(p.grade) < 1.0 &&
        std::isfinite(c.points[i].x_m + c.points[i].y_m))
      continue;
    diag.add(
        {name, "", 0,
         fmt::format("a lane centre with curvature {}, grade {}, bank {} rad at route s = {} m",
                     text_number(p.curvature_per_m), text_number(p.grade), text_number(p.bank_rad),
                     text_number(c.route->s_m()[i])),
         "finite values and |grade| < 1 along the chosen lane"});
    return false;
  }
  return true;
}

}  // namespace

std::optional<OpenDriveImport> read_opendrive_text(const std::string& text,
                                                   const OpenDriveRequest& req,
                                                   const RequestPlace& where, Diagnostics& diag) {
  const std::size_t before = diag.items().size();
  XmlReader x(text, req.shown, diag);
  Network net;
  if (!parse_network(text, x, net) || diag.items().size() != before) return std::nullopt;
  if (req.roads.empty()) return std::nullopt;
  ChainBuilder builder(net, x, where);
  const std::vector<Step> chain = builder.build(req.roads);
  if (chain.empty() || !check_lanes(chain, req.lane, x)) return std::nullopt;
  std::vector<road::ChainPart> parts;
  OpenDriveImport out;
  for (const Step& s : chain) {
    parts.push_back({&s.e->road, s.reversed, s.reversed ? -req.lane : req.lane});
    out.chain.push_back(s.e->road.id);
  }
  road::SampledChain sampled;
  try {
    sampled = road::sample_chain(parts, core::RoadGrid::kStep_m, req.mu, req.f);
  } catch (const std::domain_error& e) {
    diag.add({req.shown, "", 0, e.what(), "a lane within the radius of every curve it follows"});
    return std::nullopt;
  }
  if (!check_finite(sampled, req.shown, diag)) return std::nullopt;
  double w = 0.0;
  for (double v : sampled.widths.lane_width_m) w += v;
  out.mean_lane_width_m = w / static_cast<double>(sampled.widths.lane_width_m.size());
  out.geo_reference = net.geo_reference;
  out.route = std::make_shared<road::LanedRoute>(std::move(sampled));
  out.description = describe(req, out.chain, out.route->length_m(), net.geo_reference);
  return out;
}

std::optional<OpenDriveImport> read_opendrive(const OpenDriveRequest& req,
                                              const RequestPlace& where, Diagnostics& diag) {
  std::string text;
  if (!read_input_file(req.file, "OpenDRIVE file", kMaxOpenDriveBytes, text, diag))
    return std::nullopt;
  return read_opendrive_text(text, req, where, diag);
}

std::optional<OpenDriveImport> read_opendrive_route(MapReader& m, const fs::path& base,
                                                    std::string& surface_label) {
  OpenDriveRequest req;
  const std::size_t before = m.diagnostics().items().size();
  const std::string file = m.string("file");
  if (!m.has("file")) return std::nullopt;  // reported as a missing key
  if (file.empty()) {
    m.problem("file", "'' (an empty path)", "a path to an OpenDRIVE file");
    return std::nullopt;
  }
  req.file = fs::path(file).is_absolute() ? fs::path(file) : base / file;
  req.shown = req.file.string();
  req.named = file;
  RequestPlace where{m.file(), m.key_path("road"), m.line_of("road")};
  if (m.has("road") == m.has("roads")) {
    m.problem("", m.has("road") ? "both road and roads" : "neither road nor roads",
              "exactly one of road: ID or roads: [ID, ...]");
  } else if (m.has("road")) {
    req.roads.push_back(m.string("road"));
    if (req.roads.back().empty()) m.problem("road", "'' (an empty id)", "a road id of the file");
  } else {
    const YAML::Node list = m.node("roads");
    where = {m.file(), m.key_path("roads"), m.line_of("roads")};
    if (!list.IsSequence() || list.size() == 0)
      m.problem("roads", describe_node(list), "a list of road ids, [ID, ...]");
    else
      for (const YAML::Node& n : list) {
        if (n.IsScalar() && !n.Scalar().empty()) {
          req.roads.push_back(n.Scalar());
        } else {
          m.problem("roads", describe_node(n), "road ids (text or whole numbers)");
          break;
        }
      }
  }
  req.lane = m.integer("lane", -100, 100, -1);
  if (m.has("surface")) {
    const std::string preset = m.string("surface");
    if (const std::string allowed = unknown_road_preset(preset); !allowed.empty()) {
      m.problem("surface", "unknown preset '" + preset + "'", allowed);
    } else {
      const road::RoadDef def = load_road(preset, base, m.diagnostics());
      const road::ExpectedStats st = road::expected_stats(def);
      req.mu = st.mu_mean, req.f = st.f_mean;
      surface_label = def.surface;
    }
  }
  req.mu = m.number("mu", Range::open_closed(0.0, 2.0), req.mu);
  req.f = m.number("f", Range::closed(0.0, 0.5), req.f);
  m.finish();
  if (m.diagnostics().items().size() != before) return std::nullopt;
  return read_opendrive(req, where, m.diagnostics());
}

}  // namespace iwdsim::io
