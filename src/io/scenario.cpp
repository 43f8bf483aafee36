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

// Parameter tables of the scenario's own sections (their structs belong to the run); the
// vehicle's, the road's and the driver's are declared with their definition structs.

struct RouteLength {
  double length_m = std::numeric_limits<double>::infinity();
};
struct RouteSeed {
  long seed = 1;  // long, not int: GCC 12 -O3 then sees no access beyond it in read_fields
};

const core::ParamTable<RouteLength>& constant_length_params() {
  // clang-format off
  static const core::ParamTable<RouteLength> t = {
      {.key = "length_m", .unit = "m", .member = &RouteLength::length_m,
       .range = Range::positive(), .doc = "length of the constant road", .required = true},
  };
  // clang-format on
  return t;
}

const core::ParamTable<core::RoadPoint>& constant_road_params() {
  using D = core::RoadPoint;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "mu", .unit = "-", .member = &D::mu, .range = Range::open_closed(0.0, 2.0),
       .doc = "maximum tyre–road friction μ_max"},
      {.key = "f", .unit = "-", .member = &D::f, .range = Range::closed(0.0, 0.5),
       .doc = "rolling-resistance coefficient"},
      {.key = "grade", .unit = "-", .member = &D::grade, .range = Range::open(-1.0, 1.0),
       .doc = "tan α, positive uphill"},
      {.key = "curvature_per_m", .unit = "1/m", .member = &D::curvature_per_m,
       .range = Range::closed(-1.0, 1.0), .doc = "plan-view curvature, positive turning left"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<RouteLength>& route_length_params() {
  // clang-format off
  static const core::ParamTable<RouteLength> t = {
      {.key = "length_m", .unit = "m", .member = &RouteLength::length_m,
       .range = Range::positive(), .doc = "length of the generated route", .absent = "endless"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<RouteSeed>& route_seed_params() {
  // clang-format off
  static const core::ParamTable<RouteSeed> t = {
      {.key = "seed", .unit = "-", .member = &RouteSeed::seed,
       .range = Range::closed(0, 2147483647), .doc = "seed of the generated route"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<core::Environment>& environment_params() {
  // clang-format off
  static const core::ParamTable<core::Environment> t = {
      {.key = "ambient_c", .unit = "°C", .member = &core::Environment::ambient_c,
       .range = Range::closed(-50.0, 60.0), .doc = "ambient air temperature"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<core::SolverSettings>& solver_params() {
  using D = core::SolverSettings;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "rtol", .unit = "-", .member = &D::rtol, .range = Range::open_closed(0.0, 0.1),
       .doc = "relative tolerance"},
      {.key = "atol", .unit = "-", .member = &D::atol, .range = Range::positive(),
       .doc = "absolute tolerance of velocities [m/s, rad/s]; others scaled"},
      // At least 0.1 ms: shorter frames make a run of minutes take days (docs/model.md §5).
      {.key = "frame_s", .unit = "s", .member = &D::frame_s, .range = Range::closed(1e-4, 1.0),
       .doc = "frame length: inputs held constant over it"},
      {.key = "max_steps_per_frame", .unit = "-", .member = &D::max_steps_per_frame,
       .range = Range::closed(1, 100000000), .doc = "more steps in one frame is a failure"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<StopSpec>& stop_params() {
  // clang-format off
  static const core::ParamTable<StopSpec> t = {
      {.key = "distance_m", .unit = "m", .member = &StopSpec::distance_m,
       .range = Range::positive(), .doc = "stop after this distance", .absent = "none"},
      {.key = "time_s", .unit = "s", .member = &StopSpec::time_s, .range = Range::positive(),
       .doc = "stop after this time", .absent = "none"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<ConvergenceSpec>& convergence_params() {
  using D = ConvergenceSpec;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "window_m", .unit = "m", .member = &D::window_m, .range = Range::positive(),
       .doc = "distance window over which the running average must hold"},
      {.key = "tolerance_kmh", .unit = "km/h", .member = &D::tolerance_kmh,
       .range = Range::positive(), .doc = "allowed max − min of the running average"},
      {.key = "min_distance_m", .unit = "m", .member = &D::min_distance_m,
       .range = Range::non_negative(), .doc = "never stop before this distance"},
      {.key = "max_distance_m", .unit = "m", .member = &D::max_distance_m,
       .range = Range::positive(), .doc = "give up after this distance"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<OutputSpec>& output_params() {
  // clang-format off
  static const core::ParamTable<OutputSpec> t = {
      {.key = "rate_hz", .unit = "Hz", .member = &OutputSpec::rate_hz,
       .range = Range::closed(0.0, 1000.0), .doc = "timeseries.csv rows per second; 0: none"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<Scenario>& initial_params() {
  // clang-format off
  static const core::ParamTable<Scenario> t = {
      {.key = "speed_kmh", .unit = "km/h", .member = &Scenario::initial_speed_mps,
       .range = Range::closed(0.0, 200.0), .doc = "speed at t = 0", .scale = {1.0, 3.6}},
  };
  // clang-format on
  return t;
}

// The open-loop driver's tables [[t_s, value], ...]: key, where it goes, range of the value.
struct OpenLoopColumn {
  const char* key;
  std::vector<std::pair<double, double>> DriverSpec::*table;
  Range range;
};
const OpenLoopColumn kOpenLoopColumns[] = {
    {"h", &DriverSpec::h, Range::closed(-1.0, 1.0)},
    {"steer_wheel_rad", &DriverSpec::steer_wheel_rad, Range::closed(-20.0, 20.0)},
    {"brake", &DriverSpec::brake, Range::closed(0.0, 1.0)},
};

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
    RouteLength l;
    read_fields(c, constant_length_params(), l);
    const double length = l.length_m;
    core::RoadPoint p;
    read_fields(c, constant_road_params(), p);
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
  RouteLength l;  // endless unless given
  read_fields(r, route_length_params(), l);
  const double length = l.length_m;
  RouteSeed file_seed;
  read_fields(r, route_seed_params(), file_seed);
  s.seed = seed ? *seed : static_cast<std::uint64_t>(file_seed.seed);
  if (!r.diagnostics().empty()) return nullptr;
  s.route_description = fmt::format(
      "{} road, {}, seed {}", road_name,
      std::isfinite(length) ? fmt::format("{:g} m", length) : std::string("endless"), s.seed);
  s.road_surface = def.surface;
  s.lane_width_m = def.lane_width_m;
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
  if (vdoc.file.root.IsDefined())
    s.resolved = YAML::Dump(doc.root) + "\n--- # vehicle\n" + YAML::Dump(vdoc.file.root) + "\n";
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
    s.driver.type = d.string("type", "open_loop", {"auto", "open_loop", "replay", "human"});
    if (s.driver.type == "auto" || s.driver.type == "human") {
      // A person's autopilot is an automatic driver of the same keys.
      const std::string q = d.string("qualification", "average", {"novice", "average", "expert"});
      driver::AutoDriverParams p = driver::auto_driver_preset(q);
      read_fields(d, driver::auto_driver_params(), p);  // absent keys keep the preset
      s.driver.auto_params = p;
      if (s.driver.type == "human") {
        s.driver.human_device = d.string("device", "keyboard", {"keyboard", "gamepad", "wheel"});
        if (d.has("input_map")) s.driver.human_input_map = resolve(doc.dir, d.string("input_map"));
        s.driver.line = d.line();
      }
    } else if (s.driver.type == "open_loop") {
      for (const OpenLoopColumn& c : kOpenLoopColumns)
        s.driver.*c.table = time_table(d, c.key, c.range);
    } else {
      read_replay(d, doc.dir, s.driver);
    }
    d.finish();
  }
  {
    MapReader e = m.map("environment");
    read_fields(e, environment_params(), s.environment);
    e.finish();
  }
  {
    MapReader so = m.map("solver");
    read_fields(so, solver_params(), s.solver);
    so.finish();
  }
  {
    MapReader st = m.map("stop", true);
    read_fields(st, stop_params(), s.stop);
    if (st.has("convergence")) {
      MapReader c = st.map("convergence");
      ConvergenceSpec cv;
      read_fields(c, convergence_params(), cv);
      c.finish();
      s.stop.convergence = cv;
    }
    if (!st.has("distance_m") && !st.has("time_s") && !st.has("convergence") && m.has("stop"))
      st.problem("", "no stop condition", "distance_m, time_s and/or convergence");
    st.finish();
  }
  {
    MapReader o = m.map("output");
    read_fields(o, output_params(), s.output);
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
    read_fields(i, initial_params(), s);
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

}  // namespace iwdsim::io
