// A scenario as plain data (docs/interface.md "Scenario files"): vehicle, route, driver,
// environment, solver, stop rules and output. Read from YAML by io::load_scenario, or built in
// code; a Session runs it.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/route.hpp"
#include "core/simulator.hpp"
#include "core/trace.hpp"
#include "core/vehicle_params.hpp"
#include "driver/auto_driver.hpp"
#include "driver/trace_driver.hpp"
#include "road/road_def.hpp"

namespace iwdsim::sim {

/// Stop when the running average speed has settled (the paper's Figure 7 argument): its range
/// over the last `window_m` of distance is below `tolerance_kmh`.
struct ConvergenceSpec {
  double window_m = 1000.0;    ///< distance window over which the average must hold [m]
  double tolerance_kmh = 0.5;  ///< allowed max − min of the running average in the window [km/h]
  double min_distance_m = 2000.0;    ///< never stop before this distance [m]
  double max_distance_m = 100000.0;  ///< give up (and say so) after this distance [m]
};

/// When a run ends (whichever comes first).
struct StopSpec {
  double distance_m = std::numeric_limits<double>::infinity();
  double time_s = std::numeric_limits<double>::infinity();
  std::optional<ConvergenceSpec> convergence;
  bool open_end = false;  ///< the run may have no stop rule (a person at the controls ends it)
};

/// What a run records.
struct OutputSpec {
  double rate_hz = 50.0;  ///< timeseries.csv rows per second; 0 = no time series
};

/// Who drives a scenario: the scenario file's `driver.type` (docs/interface.md "Scenario
/// files").
enum class DriverKind { kAuto, kOpenLoop, kReplay, kHuman, kTrace };

/// The file's name of a kind ("auto", "open_loop", "replay", "human", "trace"): what the scenario
/// reader reads and what messages and summaries say.
const char* driver_kind_name(DriverKind k);
/// Every kind's name, in the order of DriverKind.
const std::vector<std::string>& driver_kind_names();
/// The kind of a name; nullopt for a name that is no kind.
std::optional<DriverKind> driver_kind_named(std::string_view name);

/// Driver description; the driver object is made by make_driver().
struct DriverSpec {
  DriverKind type = DriverKind::kOpenLoop;
  driver::AutoDriverParams auto_params;   ///< auto; for human: the autopilot's
  std::string human_device = "keyboard";  ///< human: keyboard | gamepad | wheel
  std::string human_input_map;            ///< human: axis map of a wheel (a path)
  int line = 0;                           ///< line of the driver mapping in its file
  std::vector<std::pair<double, double>> h, steer_wheel_rad, brake;  ///< open_loop tables
  std::vector<double> replay_t_s;
  std::vector<core::DriverInput> replay_inputs;
  std::shared_ptr<const core::Trace> trace;  ///< trace: the speed trace it follows
  driver::TraceDriverParams trace_params;    ///< trace
};

/// A validated scenario, ready to run.
struct Scenario {
  std::string file;
  core::VehicleDef vehicle;
  std::shared_ptr<const core::Route> route;
  std::string route_description;
  /// How the road looks, not what it does: copied from the road definition of a generated
  /// route (its road file's `surface` and `lane_width_m`, the one place they are given); a
  /// constant road or a route file has no road definition and keeps these defaults. Not keys of
  /// the scenario file.
  std::string road_surface = "asphalt";  ///< surface label of the road (how the window draws it)
  double lane_width_m = road::kDefaultLaneWidthM;  ///< each of the road's two lanes [m]
  std::uint64_t seed = 1;
  DriverSpec driver;
  core::Environment environment;
  core::SolverSettings solver;
  StopSpec stop;
  OutputSpec output;
  double initial_speed_mps = 0.0;
  /// The scenario as resolved (its YAML and its vehicle's, after --set), from which the run id
  /// of a result folder is hashed (io::run_id).
  std::string resolved;
};

}  // namespace iwdsim::sim
