// Scenario files (docs/interface.md).
#include "io/scenario.hpp"

#include <fmt/format.h>

#include <cmath>

#include "driver/auto_driver.hpp"
#include "driver/open_loop.hpp"
#include "io/csv.hpp"
#include "io/road_file.hpp"
#include "io/route_csv.hpp"
#include "io/vehicle_file.hpp"
#include "io/yaml_reader.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

fs::path resolve(const fs::path& base, const std::string& p) {
  const fs::path q(p);
  return q.is_absolute() ? q : base / q;
}

/// A sub-document that is either inline or a file path: returns the reader and keeps the file.
struct SubDoc {
  YamlFile file;
  bool from_file = false;
};

SubDoc sub_document(MapReader& parent, const std::string& key, const fs::path& base,
                    const Overrides& overrides, Diagnostics& diag) {
  SubDoc d;
  YAML::Node n = parent.node(key);
  if (n.IsScalar()) {
    d.file = load_yaml_file(resolve(base, n.Scalar()), diag);
    d.from_file = true;
  } else {
    d.file.root = n;
    d.file.name = parent.file();
    d.file.dir = base;
  }
  if (d.file.root.IsDefined() && !d.file.root.IsNull()) {
    // Overrides address keys through the scenario (vehicle.mass_kg) whether inline or not.
    apply_overrides(d.file.root, key + ".", overrides, diag);
  }
  return d;
}

std::vector<std::pair<double, double>> time_table(MapReader& m, const std::string& key,
                                                  Range range) {
  std::vector<std::pair<double, double>> out;
  const auto rows = m.table(key, 2, 1, false);
  for (const auto& r : rows) {
    if (!out.empty() && r[0] < out.back().first) {
      m.problem(key, fmt::format("t_s {:g} after {:g}", r[0], out.back().first),
                "rows [t_s, value] with non-decreasing t_s");
      break;
    }
    if (!range.contains(r[1])) {
      m.problem(key, fmt::format("value {:g} at t_s {:g}", r[1], r[0]), range.describe());
      break;
    }
    out.emplace_back(r[0], r[1]);
  }
  return out;
}

void read_replay(MapReader& d, const fs::path& base, DriverSpec& spec) {
  const std::string f = d.string("file");
  if (f.empty()) return;
  Diagnostics& diag = d.diagnostics();
  const fs::path path = resolve(base, f);
  const CsvTable t = read_csv(path, diag);
  const int ct = t.column("t_s"), ch = t.column("h"), cs = t.column("steer_wheel_rad"),
            cb = t.column("brake");
  if (!t.header.empty() && (ct < 0 || ch < 0 || cs < 0)) {
    diag.add({path.string(), "", 1, "no t_s, h or steer_wheel_rad column",
              "a timeseries.csv written by iwdsim run"});
    return;
  }
  for (const auto& row : t.rows) {
    spec.replay_t_s.push_back(row[ct]);
    spec.replay_inputs.push_back({row[ch], row[cs], cb >= 0 ? row[cb] : 0.0});
  }
  if (spec.replay_t_s.empty() && diag.empty())
    diag.add({path.string(), "", 0, "no rows", "a recorded time series with at least one row"});
}

std::shared_ptr<const core::Route> read_route(MapReader& r, const fs::path& base, Scenario& s,
                                              std::optional<std::uint64_t> seed) {
  const int kinds = r.has("constant") + r.has("file") + r.has("road");
  if (kinds != 1) {
    r.problem("", kinds == 0 ? "no route kind" : "more than one route kind",
              "exactly one of constant, file, road");
    return nullptr;
  }
  if (r.has("constant")) {
    MapReader c = r.map("constant");
    core::RoadPoint p;
    const double length = c.number("length_m", Range::positive());
    p.mu = c.number("mu", Range::open_closed(0, 2), 0.8);
    p.f = c.number("f", Range::closed(0, 0.5), 0.015);
    p.grade = c.number("grade", {-1, 1, true, true}, 0.0);
    p.curvature_per_m = c.number("curvature_per_m", Range::closed(-1, 1), 0.0);
    c.finish();
    s.route_description = fmt::format("constant road, {:g} m, mu {:g}, f {:g}, grade {:g}", length,
                                      p.mu, p.f, p.grade);
    return std::make_shared<core::ConstantRoute>(p, length);
  }
  if (r.has("file")) {
    const std::string f = r.string("file");
    auto route = read_route_csv(resolve(base, f), r.diagnostics());
    s.route_description = "route file " + f;
    return route;
  }
  // A typical route generated from a road type (docs/model.md §6.1): a preset name, a road file or
  // an inline road mapping; without length_m the route is endless (generated as the vehicle goes).
  road::RoadDef def;
  std::string road_name;
  const YAML::Node rn = r.node("road");
  if (rn.IsMap()) {
    MapReader inline_road(rn, r.file(), r.key_path("road"), r.diagnostics());
    def = io::read_road(inline_road);
    road_name = def.name;
  } else if (rn.IsScalar()) {
    road_name = rn.Scalar();
    def = io::load_road(road_name, base, r.diagnostics());
  } else {
    r.problem("road", describe_node(rn), "a road preset name, a road file path or a road mapping");
    return nullptr;
  }
  double length = std::numeric_limits<double>::infinity();
  if (r.has("length_m")) length = r.number("length_m", Range::positive());
  const int file_seed = r.integer("seed", 0, 2147483647, 1);
  s.seed = seed ? *seed : static_cast<std::uint64_t>(file_seed);
  if (!r.diagnostics().empty()) return nullptr;
  s.route_description = fmt::format(
      "{} road, {}, seed {}", road_name,
      std::isfinite(length) ? fmt::format("{:g} m", length) : std::string("endless"), s.seed);
  return road::make_statistical_route(def, s.seed, length);
}

}  // namespace

Scenario load_scenario(const fs::path& file, const Overrides& overrides,
                       std::optional<std::uint64_t> seed) {
  Diagnostics diag;
  YamlFile doc = load_yaml_file(file, diag);
  Scenario s;
  s.file = file.string();
  if (!diag.empty()) throw InputError(diag);
  // Overrides of scenario keys other than the sub-documents.
  Overrides top;
  for (const auto& o : overrides)
    if (o.first.rfind("vehicle.", 0) != 0) top.push_back(o);
  apply_overrides(doc.root, "", top, diag);
  MapReader m(doc.root, doc.name, "", diag);
  if (!doc.root.IsMap()) {
    diag.add({doc.name, "", 1, describe_node(doc.root), "a scenario mapping"});
    throw InputError(diag);
  }
  if (!m.has("vehicle"))
    m.problem("vehicle", "no value (missing key)", "a vehicle file path or mapping");
  SubDoc vdoc = sub_document(m, "vehicle", doc.dir, overrides, diag);
  if (vdoc.file.root.IsDefined() && !vdoc.file.root.IsNull()) {
    MapReader v(vdoc.file.root, vdoc.file.name, "vehicle", diag);
    s.vehicle = read_vehicle(v);
  }
  {
    MapReader r = m.map("route", true);
    if (r.valid() && m.has("route")) s.route = read_route(r, doc.dir, s, seed);
    r.finish();
  }
  {
    MapReader d = m.map("driver", true);
    s.driver.type = d.string("type", "open_loop", {"auto", "open_loop", "replay"});
    if (s.driver.type == "auto") {
      const std::string q = d.string("qualification", "average", {"novice", "average", "expert"});
      driver::AutoDriverParams p = driver::auto_driver_preset(q);
      read_fields(d, driver::auto_driver_params(), p);  // absent keys keep the preset
      s.driver.auto_params = p;
    } else if (s.driver.type == "open_loop") {
      s.driver.h = time_table(d, "h", Range::closed(-1, 1));
      s.driver.steer_wheel_rad = time_table(d, "steer_wheel_rad", Range::closed(-20, 20));
      s.driver.brake = time_table(d, "brake", Range::closed(0, 1));
    } else {
      read_replay(d, doc.dir, s.driver);
    }
    d.finish();
  }
  {
    MapReader e = m.map("environment");
    s.environment.ambient_c = e.number("ambient_c", Range::closed(-50, 60), 40.0);
    e.finish();
  }
  {
    MapReader so = m.map("solver");
    s.solver.rtol = so.number("rtol", Range::open_closed(0, 0.1), s.solver.rtol);
    s.solver.atol = so.number("atol", Range::positive(), s.solver.atol);
    s.solver.frame_s = so.number("frame_s", Range::open_closed(0, 1), s.solver.frame_s);
    s.solver.max_steps_per_frame = so.integer("max_steps_per_frame", 1, 100000000,
                                              static_cast<int>(s.solver.max_steps_per_frame));
    so.finish();
  }
  {
    MapReader st = m.map("stop", true);
    if (st.has("distance_m")) s.stop.distance_m = st.number("distance_m", Range::positive());
    if (st.has("time_s")) s.stop.time_s = st.number("time_s", Range::positive());
    if (st.has("convergence")) {
      MapReader c = st.map("convergence");
      ConvergenceSpec cv;
      cv.window_m = c.number("window_m", Range::positive(), cv.window_m);
      cv.tolerance_kmh = c.number("tolerance_kmh", Range::positive(), cv.tolerance_kmh);
      cv.min_distance_m = c.number("min_distance_m", Range::non_negative(), cv.min_distance_m);
      cv.max_distance_m = c.number("max_distance_m", Range::positive(), cv.max_distance_m);
      c.finish();
      s.stop.convergence = cv;
    }
    if (!st.has("distance_m") && !st.has("time_s") && !st.has("convergence") && m.has("stop"))
      st.problem("", "no stop condition", "distance_m, time_s and/or convergence");
    st.finish();
  }
  {
    MapReader o = m.map("output");
    s.output.rate_hz = o.number("rate_hz", Range::closed(0, 1000), s.output.rate_hz);
    if (s.output.rate_hz > 0 && std::isfinite(s.solver.frame_s)) {
      const double frames_per_row = 1.0 / (s.output.rate_hz * s.solver.frame_s);
      if (std::fabs(frames_per_row - std::round(frames_per_row)) > 1e-9 || frames_per_row < 0.5)
        o.problem(
            "rate_hz", fmt::format("{:g}", s.output.rate_hz),
            fmt::format("a rate whose period is a whole number of frames of {:g} s (e.g. {:g})",
                        s.solver.frame_s, 1.0 / (2 * s.solver.frame_s)));
    }
    o.finish();
  }
  {
    MapReader i = m.map("initial");
    s.initial_speed_mps = i.number("speed_kmh", Range::closed(0, 200), 0.0) / 3.6;
    i.finish();
  }
  if (seed) s.seed = *seed;  // --seed (the route's own seed otherwise)
  m.finish();
  diag.throw_if_any();
  return s;
}

std::string check_file(const fs::path& file) {
  Diagnostics diag;
  YamlFile doc = load_yaml_file(file, diag);
  diag.throw_if_any();
  if (doc.root.IsMap() && doc.root["driver"].IsDefined()) {
    const Scenario s = load_scenario(file, {});
    return fmt::format("scenario: vehicle {}, {}, driver {}", s.vehicle.name, s.route_description,
                       s.driver.type);
  }
  if (doc.root.IsMap() && doc.root["axles"].IsDefined()) {
    MapReader m(doc.root, doc.name, "", diag);
    const core::VehicleDef v = read_vehicle(m);
    diag.throw_if_any();
    return fmt::format("vehicle {}: {} axles, {:g} kg", v.name, v.axles.size(), v.mass_kg);
  }
  if (doc.root.IsMap() && (doc.root["curvature"].IsDefined() || doc.root["friction"].IsDefined())) {
    MapReader m(doc.root, doc.name, "", diag);
    const road::RoadDef r = read_road(m);
    diag.throw_if_any();
    return fmt::format("road {}", r.name);
  }
  diag.add({doc.name, "", 1,
            "neither a scenario (driver:), a vehicle (axles:) nor a road (curvature:)",
            "a scenario, vehicle or road file"});
  throw InputError(diag);
}

std::unique_ptr<core::Driver> make_driver(const Scenario& s) {
  if (s.driver.type == "auto")
    return std::make_unique<driver::AutoDriver>(s.driver.auto_params, *s.route);
  if (s.driver.type == "replay")
    return std::make_unique<driver::ReplayDriver>(s.driver.replay_t_s, s.driver.replay_inputs);
  return std::make_unique<driver::OpenLoopDriver>(driver::TimeTable(s.driver.h),
                                                  driver::TimeTable(s.driver.steer_wheel_rad),
                                                  driver::TimeTable(s.driver.brake));
}

}  // namespace iwdsim::io
