// Scenario files (docs/interface.md).
#include "io/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/vehicle_model.hpp"
#include "driver/auto_driver.hpp"
#include "driver/open_loop.hpp"
#include "io/csv.hpp"
#include "io/gps_track.hpp"
#include "io/motor_file.hpp"
#include "io/opendrive_file.hpp"
#include "io/result_dir.hpp"
#include "io/road_file.hpp"
#include "io/route_csv.hpp"
#include "io/trace_csv.hpp"
#include "io/vehicle_file.hpp"
#include "io/yaml_reader.hpp"
#include "road/statistical_route.hpp"
#include "sim/stop_rules.hpp"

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
    d.from_file = true;
    if (n.Scalar().empty()) {
      parent.problem(key, "'' (an empty path)", "a " + key + " file path or mapping");
      return d;
    }
    const std::size_t before = diag.items().size();
    d.file = load_yaml_file(resolve(base, n.Scalar()), diag);
    if (diag.items().size() == before && (!d.file.root.IsDefined() || d.file.root.IsNull()))
      diag.add({d.file.name, "", 0, "an empty file (no YAML document, or only comments)",
                "a " + key + " mapping"});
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

// Physical ranges of a run (docs/interface.md "Scenario files"): distances at most 10 000 km,
// as `iwdsim route --length-m`; simulated time at most one day, the bound of every batch run
// (sim::kMaxRunTime_s).
constexpr double kMaxDistance_m = 1e7;
constexpr double kMaxRunTime_s = sim::kMaxRunTime_s;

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
       .range = Range::open_closed(0.0, kMaxDistance_m), .doc = "length of the constant road",
       .required = true},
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
       .range = Range::open_closed(0.0, kMaxDistance_m), .doc = "length of the generated route",
       .absent = "endless"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<RouteSeed>& route_seed_params() {
  // clang-format off
  static const core::ParamTable<RouteSeed> t = {
      {.key = "seed", .unit = "-", .member = &RouteSeed::seed,
       .range = Range::closed(0, kMaxSeed), .doc = "seed of the generated route"},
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
      // Tolerances (docs/model.md §5): at their upper bounds together, with 10 ms frames, the
      // shipped scenarios' energy balance errors stay below 7e-5 (paper run 1.6e-5, demo
      // 6.3e-5). Beyond, the error control lets go: on the paper run atol 1e-2 gives 3.6e-6,
      // 3e-2 2.1e-4, and 0.1 or anything larger (1e30 included) 1.05e-2 — every step a whole
      // frame; rtol 1e-2 gives 6.8e-4 there and 4.3e-3 on the demo. atol scales every state
      // group: at 1e-3 velocities to 1 mm/s, positions to 0.1 m, temperatures to 0.1 K, energy
      // integrals to 1 kJ. At least 1e-14, far below any velocity that matters: at 1e-300 the
      // standing start (every velocity exactly 0) fails the error test at once (exit 3).
      // rtol at least 1e-10, a million times double precision's rounding.
      // Longer frames need tighter tolerances still; the run's own check warns when the balance
      // does not close (sim/run_checks.hpp).
      {.key = "rtol", .unit = "-", .member = &D::rtol, .range = Range::closed(1e-10, 1e-3),
       .doc = "relative tolerance"},
      {.key = "atol", .unit = "-", .member = &D::atol, .range = Range::closed(1e-14, 1e-3),
       .doc = "absolute tolerance of velocities [m/s, rad/s]; positions, temperatures ×100, "
              "energies ×1e6"},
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
       .range = Range::open_closed(0.0, kMaxDistance_m), .doc = "stop after this distance",
       .absent = "none"},
      {.key = "time_s", .unit = "s", .member = &StopSpec::time_s,
       .range = Range::open_closed(0.0, kMaxRunTime_s), .doc = "stop after this time",
       .absent = "none"},
  };
  // clang-format on
  return t;
}

const core::ParamTable<ConvergenceSpec>& convergence_params() {
  using D = ConvergenceSpec;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "window_m", .unit = "m", .member = &D::window_m,
       .range = Range::open_closed(0.0, kMaxDistance_m),
       .doc = "distance window over which the running average must hold"},
      {.key = "tolerance_kmh", .unit = "km/h", .member = &D::tolerance_kmh,
       .range = Range::open_closed(0.0, 100.0), .doc = "allowed max − min of the running average"},
      {.key = "min_distance_m", .unit = "m", .member = &D::min_distance_m,
       .range = Range::closed(0.0, kMaxDistance_m), .doc = "never stop before this distance"},
      {.key = "max_distance_m", .unit = "m", .member = &D::max_distance_m,
       .range = Range::open_closed(0.0, kMaxDistance_m), .doc = "give up after this distance"},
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

// The driver's input channels: key (an open-loop table, a replay column), where an open-loop
// table goes, the allowed values.
struct InputChannel {
  const char* key;
  std::vector<std::pair<double, double>> DriverSpec::*table;
  Range range;
};
const InputChannel kInputChannels[] = {
    {"h", &DriverSpec::h, Range::closed(-1.0, 1.0)},
    {"steer_wheel_rad", &DriverSpec::steer_wheel_rad, Range::closed(-20.0, 20.0)},
    {"brake", &DriverSpec::brake, Range::closed(0.0, 1.0)},
};

/// A problem of one sample of driver input: which column, what was found, what is allowed.
struct SampleProblem {
  std::string column, found, allowed;
};

/// The checks of one sample of driver inputs, the same for a row of an open-loop table and a
/// row of a replay file: t_s finite and not before the previous sample's, each value in its
/// channel's range.
std::vector<SampleProblem> check_input_sample(
    double t_s, std::optional<double> previous_t_s,
    const std::vector<std::pair<const InputChannel*, double>>& values) {
  std::vector<SampleProblem> out;
  if (!std::isfinite(t_s))
    out.push_back({"t_s", core::format_number(t_s), "a finite time [s]"});
  else if (previous_t_s && t_s < *previous_t_s)
    out.push_back({"t_s",
                   fmt::format("{} after {} (out of time order)", core::format_number(t_s),
                               core::format_number(*previous_t_s)),
                   "rows in time order: t_s not decreasing"});
  for (const auto& [c, v] : values)
    if (!c->range.contains(v))
      out.push_back(
          {c->key, fmt::format("{} (at t_s {})", core::format_number(v), core::format_number(t_s)),
           c->range.describe()});
  return out;
}

constexpr int kMaxSampleProblems = 20;  // per table or file: the rest would only repeat

std::vector<std::pair<double, double>> time_table(MapReader& m, const InputChannel& c) {
  std::vector<std::pair<double, double>> out;
  const auto rows = m.table(c.key, 2, 1, false);
  const YAML::Node n = m.yaml().IsMap() ? m.yaml()[c.key] : YAML::Node();
  if (rows.empty() || !n.IsSequence() || rows.size() != n.size()) return out;  // shape: reported
  int problems = 0;
  std::optional<double> previous;
  for (std::size_t i = 0; i < rows.size() && problems < kMaxSampleProblems; ++i) {
    const double t = rows[i][0], v = rows[i][1];
    const auto found = check_input_sample(t, previous, {{&c, v}});
    for (const auto& p : found)
      m.diagnostics().add(
          {m.file(),
           // the element's own path ([i][0] the time, [i][1] the value), as --set names it
           m.key_path(c.key) + "[" + std::to_string(i) + "][" + (p.column == "t_s" ? "0" : "1") +
               "]",
           n[i].Mark().line + 1, p.found, p.allowed});
    problems += static_cast<int>(found.size());
    if (found.empty()) out.emplace_back(t, v);
    if (std::isfinite(t)) previous = previous ? std::max(*previous, t) : t;
  }
  return out;
}

// A file key of a scenario (route.file, driver.file): a non-empty path, resolved against the
// scenario's folder. Empty when absent or refused (reported).
std::optional<fs::path> file_key(MapReader& m, const std::string& key, const fs::path& base,
                                 const std::string& what) {
  const std::string f = m.string(key);
  if (!m.has(key)) return std::nullopt;
  if (f.empty()) {
    m.problem(key, "'' (an empty path)", "a path to " + what);
    return std::nullopt;
  }
  return resolve(base, f);
}

void read_replay(MapReader& d, const fs::path& base, DriverSpec& spec) {
  const auto path = file_key(d, "file", base, "the timeseries.csv of an earlier run");
  if (!path) return;
  Diagnostics& diag = d.diagnostics();
  const std::string name = path->string();
  const std::size_t before = diag.items().size();
  int ct = -1, ch = -1, cs = -1, cb = -1, problems = 0;
  std::optional<double> previous;
  const bool read = read_csv_rows(
      *path, diag,
      [&](const std::vector<std::string>& header) {
        auto col = [&](const char* k) {
          for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == k) return static_cast<int>(i);
          return -1;
        };
        ct = col("t_s"), ch = col("h"), cs = col("steer_wheel_rad"), cb = col("brake");
        if (ct >= 0 && ch >= 0 && cs >= 0) return true;
        diag.add({name, "", 1, "no t_s, h or steer_wheel_rad column",
                  "a timeseries.csv written by iwdsim run"});
        return false;
      },
      [&](const std::vector<double>& row, int line) {
        const double t = row[ct];
        const core::DriverInput in{row[ch], row[cs], cb >= 0 ? row[cb] : 0.0};
        const auto found = check_input_sample(t, previous,
                                              {{&kInputChannels[0], in.motor_command},
                                               {&kInputChannels[1], in.steer_wheel_rad},
                                               {&kInputChannels[2], in.brake}});
        for (const auto& p : found) diag.add({name, p.column, line, p.found, p.allowed});
        problems += static_cast<int>(found.size());
        if (std::isfinite(t)) previous = previous ? std::max(*previous, t) : t;
        if (found.empty()) {
          spec.replay_t_s.push_back(t);
          spec.replay_inputs.push_back(in);
        }
        if (problems < kMaxSampleProblems) return true;
        diag.add({name, "", line, "more problems (the first 20 are shown)", "a file without them"});
        return false;
      });
  if (read && diag.items().size() == before && spec.replay_t_s.empty())
    diag.add({name, "", 0, "no rows", "a recorded time series with at least one row"});
}

std::shared_ptr<const core::Route> read_route(MapReader& r, const fs::path& base, Scenario& s,
                                              std::optional<std::uint64_t> seed) {
  const int kinds =
      r.has("constant") + r.has("file") + r.has("road") + r.has("opendrive") + r.has("gps");
  if (kinds != 1) {
    r.problem("", kinds == 0 ? "no route kind" : "more than one route kind",
              "exactly one of constant, file, road, opendrive, gps");
    return nullptr;
  }
  if (r.has("opendrive")) {  // docs/routes.md, "Importing OpenDRIVE"
    MapReader o = r.map("opendrive");
    if (!o.valid()) {
      r.problem("opendrive", describe_node(r.node("opendrive")), "a mapping with file and road");
      return nullptr;
    }
    auto od = read_opendrive_route(o, base, s.road_surface);
    if (!od) return nullptr;
    s.route_description = od->description;
    if (od->mean_lane_width_m > 0.0) s.lane_width_m = od->mean_lane_width_m;
    return od->route;
  }
  if (r.has("gps")) {  // a measured track (docs/routes.md, "Importing GPS tracks")
    MapReader g = r.map("gps");
    const GpsRoute gps = read_gps_route(g, base);
    if (!gps.route) return nullptr;
    s.route_description = fmt::format(
        "GPS track {}, {} points, {:.1f} m (as measured {:.1f} m), smoothing {} / {} samples, mu "
        "{:g}, f {:g}",
        g.string("file"), gps.points, gps.track.length_m, gps.track.raw_length_m,
        gps.track.window_samples, gps.track.elevation_window_samples, gps.mu, gps.f);
    s.road_surface = gps.surface;
    if (gps.lane_width_m > 0.0) s.lane_width_m = gps.lane_width_m;
    return gps.route;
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
    const auto f = file_key(r, "file", base, "a route CSV file");
    if (!f) return nullptr;
    auto route = read_route_csv(*f, r.diagnostics());
    s.route_description = "route file " + r.string("file");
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
    if (const std::string allowed = io::unknown_road_preset(road_name); !allowed.empty())
      r.problem("road", "unknown preset '" + road_name + "'", allowed);  // at the scenario's line
    else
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

int mark_line_of(const YAML::Node& n) {
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

// Builds the vehicle model as a run does and turns what it refuses into located lines: the
// model's problems are "KEY: found ...; allowed ..." (core::require_valid) or a sentence.
void check_buildable(MapReader& v, const core::VehicleDef& def, const core::Environment& env) {
  try {
    const core::VehicleModel model(def, env);
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    const std::string head = "invalid vehicle:";
    if (msg.rfind(head, 0) == 0) msg = msg.substr(head.size());
    while (!msg.empty() && msg.front() == ' ') msg.erase(0, 1);
    while (!msg.empty() && (msg.back() == ';' || msg.back() == ' ')) msg.pop_back();
    v.diagnostics().add({v.file(), v.path(), v.line(), msg, "a vehicle the model can be built of"});
  }
}

// A trace run follows its trace for at least one frame (docs/interface.md "Trace files"): a
// trace that ends before the first frame does would end the run with figures of nothing. Told
// at the scenario's driver.file, as the reader cannot know the frame.
void check_trace_length(MapReader& m, const Scenario& s) {
  if (!s.driver.trace || !std::isfinite(s.solver.frame_s)) return;
  const double end_s = s.driver.trace->end_s();
  if (end_s >= s.solver.frame_s) return;
  const YAML::Node d = m.node("driver");
  m.diagnostics().add(
      {m.file(), "driver.file", mark_line_of(d.IsMap() ? d["file"] : d),
       fmt::format("a trace of {} s (shorter than one frame, solver.frame_s = {:g} s)",
                   core::format_number(end_s), s.solver.frame_s),
       fmt::format("a trace whose last time is at least one frame, >= {:g} s", s.solver.frame_s)});
}

}  // namespace

namespace {

/// A scenario from its parsed document `doc` (problems of parsing already in `diag`), shown as
/// `shown` (Scenario::file).
Scenario scenario_from(YamlFile doc, Diagnostics& diag, const std::string& shown,
                       const Overrides& overrides, std::optional<std::uint64_t> seed) {
  Scenario s;
  s.file = shown;
  if (!diag.empty()) throw InputError(diag);
  // Overrides of scenario keys other than the sub-documents.
  Overrides top;
  for (const auto& o : overrides)
    if (o.first.rfind("vehicle.", 0) != 0) top.push_back(o);
  apply_overrides(doc.root, "", top, diag);
  if (!doc.root.IsMap()) {
    const bool empty = !doc.root.IsDefined() || doc.root.IsNull();
    diag.add(
        {doc.name, "", empty ? 0 : mark_line_of(doc.root),
         empty ? "an empty file (no YAML document, or only comments)" : describe_node(doc.root),
         "a scenario mapping"});
    throw InputError(diag);
  }
  MapReader m(doc.root, doc.name, "", diag);
  if (!m.has("vehicle"))
    m.problem("vehicle", "no value (missing key)", "a vehicle file path or mapping");
  SubDoc vdoc = sub_document(m, "vehicle", doc.dir, overrides, diag);
  if (vdoc.file.root.IsDefined())
    s.resolved = YAML::Dump(doc.root) + "\n--- # vehicle\n" + YAML::Dump(vdoc.file.root) + "\n";
  if (vdoc.file.root.IsDefined() && !vdoc.file.root.IsNull()) {
    MapReader v(vdoc.file.root, vdoc.file.name, "vehicle", diag);
    std::vector<fs::path> motor_files;
    if (v.valid()) s.vehicle = read_vehicle(v, vdoc.file.dir, &motor_files);
    // The bytes of a motor datasheet and of its CSV maps are inputs too: editing one changes
    // the run id (io::run_id). A vehicle without datasheet adds nothing (its ids stay).
    if (diag.empty())
      for (std::size_t k = 0; k < motor_files.size(); ++k)
        s.resolved +=
            fmt::format("--- # motor file {} sha256 {}\n", k, sha256_file(motor_files[k]));
  }
  // A trace run needs neither a route (a straight road with the trace's grade) nor a stop (the
  // trace's end): docs/interface.md "Scenario files".
  const YAML::Node dn = doc.root["driver"];
  const bool trace_run = dn.IsMap() && dn["type"].IsScalar() &&
                         sim::driver_kind_named(dn["type"].Scalar()) == sim::DriverKind::kTrace;
  {
    MapReader r = m.map("route", !trace_run);
    if (r.valid() && m.has("route")) s.route = read_route(r, doc.dir, s, seed);
    r.finish();
  }
  {
    MapReader d = m.map("driver", true);
    s.driver.type = sim::driver_kind_named(d.string("type", "open_loop", sim::driver_kind_names()))
                        .value_or(sim::DriverKind::kOpenLoop);
    if (s.driver.type == sim::DriverKind::kAuto || s.driver.type == sim::DriverKind::kHuman) {
      // A person's autopilot is an automatic driver of the same keys.
      const std::string q = d.string("qualification", "average", {"novice", "average", "expert"});
      driver::AutoDriverParams p = driver::auto_driver_preset(q);
      read_fields(d, driver::auto_driver_params(), p);  // absent keys keep the preset
      s.driver.auto_params = p;
      if (s.driver.type == sim::DriverKind::kHuman) {
        s.driver.human_device = d.string("device", "keyboard", {"keyboard", "gamepad", "wheel"});
        if (d.has("input_map")) s.driver.human_input_map = resolve(doc.dir, d.string("input_map"));
        s.driver.line = d.line();
      }
    } else if (s.driver.type == sim::DriverKind::kOpenLoop) {
      for (const InputChannel& c : kInputChannels) s.driver.*c.table = time_table(d, c);
    } else if (s.driver.type == sim::DriverKind::kTrace) {
      // A speed trace (docs/model.md §7.1), its path relative to the scenario.
      if (!d.has("file"))
        d.problem("file", "no value (missing key)", "a path to a speed-trace CSV file");
      if (const auto f = file_key(d, "file", doc.dir, "a speed-trace CSV file"))
        s.driver.trace = read_trace_csv(*f, diag);
      read_fields(d, driver::trace_driver_params(), s.driver.trace_params);
      // Without a route: a straight road whose grade follows the trace's against its distance.
      if (s.driver.trace && !m.has("route")) {
        const core::RoadPoint base;
        s.route = std::make_shared<core::TraceGradeRoute>(*s.driver.trace, base);
        s.route_description = fmt::format(
            "straight road{}, mu {:g}, f {:g}",
            s.driver.trace->has_grade() ? " with the trace's grade" : "", base.mu, base.f);
      }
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
  // A run needs a stop unless its trace or its route's end ends it (docs/interface.md "stop").
  const bool finite_route = s.route && std::isfinite(s.route->length_m());
  const bool stop_needed = !trace_run && !finite_route;
  {
    MapReader st = m.map("stop", stop_needed);
    read_fields(st, stop_params(), s.stop);
    if (st.has("convergence")) {
      MapReader c = st.map("convergence");
      ConvergenceSpec cv;
      read_fields(c, convergence_params(), cv);
      c.finish();
      s.stop.convergence = cv;
    }
    // A run is stepped a whole frame at a time: a stop time shorter than one frame would end it
    // before its first frame, with nothing simulated and figures of an empty run.
    if (std::isfinite(s.stop.time_s) && std::isfinite(s.solver.frame_s) &&
        s.stop.time_s < s.solver.frame_s)
      st.problem(
          "time_s",
          fmt::format("{} (shorter than one frame, solver.frame_s = {:g} s)",
                      core::format_number(s.stop.time_s), s.solver.frame_s),
          fmt::format("a number >= {:g} (solver.frame_s: at least one frame)", s.solver.frame_s));
    // A stop mapping given must hold a condition (an empty one is a slip), needed or not.
    if (!st.has("distance_m") && !st.has("time_s") && !st.has("convergence") && m.has("stop"))
      st.problem("", "no stop condition", "distance_m, time_s and/or convergence");
    st.finish();
  }
  check_trace_length(m, s);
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
  // What a run builds before it simulates, built here too, so that `check` accepts exactly what
  // `run` does: the vehicle model (its own checks beyond the fields') and the driver's tables.
  {
    MapReader v(vdoc.file.root, vdoc.file.name, "vehicle", diag);
    check_buildable(v, s.vehicle, s.environment);
  }
  if (!s.route) diag.add({doc.name, "route", m.line_of("route"), "no route", "a route"});
  diag.throw_if_any();
  return s;
}

}  // namespace

Scenario load_scenario(const fs::path& file, const Overrides& overrides,
                       std::optional<std::uint64_t> seed) {
  Diagnostics diag;
  YamlFile doc = load_yaml_file(file, diag);
  return scenario_from(std::move(doc), diag, file.string(), overrides, seed);
}

Scenario load_scenario_text(const std::string& text, const std::string& name, const fs::path& dir,
                            const Overrides& overrides, std::optional<std::uint64_t> seed) {
  Diagnostics diag;
  YamlFile doc = load_yaml_string(text, name, diag, dir);
  return scenario_from(std::move(doc), diag, name, overrides, seed);
}

std::string check_file(const fs::path& file) {
  Diagnostics diag;
  YamlFile doc = load_yaml_file(file, diag);
  diag.throw_if_any();
  if (!doc.root.IsDefined() || doc.root.IsNull()) {
    diag.add({doc.name, "", 0, "an empty file (no YAML document, or only comments)",
              "a scenario, vehicle or road file"});
    throw InputError(diag);
  }
  if (doc.root.IsMap() && doc.root["driver"].IsDefined()) {
    const Scenario s = load_scenario(file, {});
    return fmt::format("scenario: vehicle {}, {}, driver {}", s.vehicle.name, s.route_description,
                       sim::driver_kind_name(s.driver.type));
  }
  if (doc.root.IsMap() && doc.root["axles"].IsDefined()) {
    MapReader m(doc.root, doc.name, "", diag);
    const core::VehicleDef v = read_vehicle(m, doc.dir);
    diag.throw_if_any();
    check_buildable(m, v, core::Environment{});
    diag.throw_if_any();
    return fmt::format("vehicle {}: {} axles, {:g} kg", v.name, v.axles.size(), v.mass_kg);
  }
  if (doc.root.IsMap() && doc.root["format"].IsScalar() &&
      doc.root["format"].Scalar().rfind("iwdsim-motor", 0) == 0) {
    const MotorDatasheet d = read_motor_datasheet(file, diag);
    diag.throw_if_any();
    return fmt::format("motor datasheet {}: {:g} N·m, {:g} kW, {:g} rpm", d.name,
                       d.motor.max_torque_nm, d.motor.max_power_w / 1e3,
                       core::radps_to_rpm(d.motor.max_speed_radps));
  }
  if (doc.root.IsMap() && (doc.root["curvature"].IsDefined() || doc.root["friction"].IsDefined())) {
    MapReader m(doc.root, doc.name, "", diag);
    const road::RoadDef r = read_road(m);
    diag.throw_if_any();
    return fmt::format("road {}", r.name);
  }
  diag.add({doc.name, "", 1,
            "neither a scenario (driver:), a vehicle (axles:), a road (curvature:) nor a motor "
            "datasheet (format: iwdsim-motor-1)",
            "a scenario, vehicle, road or motor datasheet file"});
  throw InputError(diag);
}

}  // namespace iwdsim::io
