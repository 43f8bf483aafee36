// The simulation session (docs/architecture.md): one vehicle on one route with one driver,
// advanced a frame at a time through core::Simulator. Batch runs, the real-time window and
// campaigns all step the same Session and get the same statistics and results.
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/driver.hpp"
#include "core/simulator.hpp"
#include "sim/frame.hpp"
#include "sim/handling_maps.hpp"
#include "sim/run_result.hpp"
#include "sim/scenario.hpp"
#include "sim/statistics.hpp"
#include "sim/stop_rules.hpp"

namespace iwdsim::road {
class RouteGeometry;
}

namespace iwdsim::sim {

/// The driver a scenario names (auto, open loop, replay); an automatic driver gets its
/// vehicle's handling map from `maps`.
std::unique_ptr<core::Driver> make_driver(const Scenario& s, const core::VehicleModel& model,
                                          const std::shared_ptr<const core::Route>& route,
                                          HandlingMaps& maps);

class Session {
 public:
  /// Everything of a session that decides what comes next (opaque; copyable).
  struct Snapshot;

  /// A session of scenario `s`: builds the vehicle model (throws std::invalid_argument for an
  /// invalid vehicle), the driver and the stop rules. Model and route are held by shared
  /// ownership, so nothing the session refers to can go away under it. An automatic driver gets
  /// its map from `maps`, the caller's cache (shared by the sessions it runs).
  Session(const Scenario& s, HandlingMaps& maps);
  /// Makes a driver for the session's model and route (a front end's own, e.g. a person's).
  using DriverFactory = std::function<std::unique_ptr<core::Driver>(
      const core::VehicleModel&, const std::shared_ptr<const core::Route>&)>;
  /// A session whose driver `make` builds instead of the scenario's.
  Session(const Scenario& s, const DriverFactory& make);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Observers see every frame from the next one on; `observer` must outlive the session.
  void add_observer(FrameObserver& observer);

  /// True once a stop rule has said so (then stop_reason() says why).
  bool done() const { return !stop_reason_.empty(); }
  const std::string& stop_reason() const { return stop_reason_; }

  /// Advances one frame with the session's own driver.
  void step();
  /// Advances one frame with `input` from the caller (a person, a script).
  void step(const core::DriverInput& input);

  /// The observation a driver gets at the present frame start.
  core::Observation observation() const;

  /// Ends the run (observers' on_finish) and returns its result; the session can still be
  /// restored from a snapshot and run on.
  RunResult finish();

  Snapshot snapshot() const;
  void restore(const Snapshot& snap);

  double time_s() const { return sim_->time_s(); }
  long frames() const { return frames_; }
  core::StateView state() const { return sim_->view(); }
  /// The model at the present state under the inputs held over the last frame.
  const core::Outputs& outputs() const { return outputs_; }
  const core::DriverInput& last_input() const { return last_input_; }
  const RunStatistics& statistics() const { return *stats_; }
  const core::VehicleModel& model() const { return *model_; }
  const core::Route& route() const { return *route_; }
  const core::Driver& driver() const { return *driver_; }
  const core::Simulator& simulator() const { return *sim_; }
  const Scenario& scenario() const { return scenario_; }
  /// Share of the way to the nearest stop [0, 1].
  double progress() const;
  /// Wall time spent in the session's steps so far [s].
  double wall_s() const { return wall_s_; }

 private:
  /// Where the road ends on either side of the route's line (the run's off-road check).
  RoadEdges road_edges() const;
  StopContext stop_context() const;
  /// Shows the observers the frame that starts now (`event`: on_frame_start or on_finish).
  void notify_frame_start(void (FrameObserver::*event)(const FrameStart&));
  void check_stop();
  /// Where the centre of mass is from the route's centre line (the run's checks): into `fe`'s
  /// lateral_offset_m and route_s_m.
  void project_on_route(FrameEnd& fe);

  Scenario scenario_;
  std::shared_ptr<const core::VehicleModel> model_;
  std::shared_ptr<const core::Route> route_;
  std::unique_ptr<core::Simulator> sim_;
  std::unique_ptr<core::Driver> driver_;
  std::vector<std::unique_ptr<StopRule>> stops_;
  std::unique_ptr<RunStatistics> stats_;
  /// The route's centre line, for the offset of the run's checks: a cache that decides nothing
  /// of the run (rebuilt when a restore goes back before what it keeps).
  std::unique_ptr<road::RouteGeometry> geometry_;
  std::vector<FrameObserver*> observers_;
  std::vector<double> y0_;
  core::Outputs outputs_;
  core::Outputs start_outputs_;   // scratch of FrameStart::outputs
  bool start_evaluated_ = false;  // start_outputs_ holds this frame start's outputs
  core::DriverInput last_input_;
  long frames_ = 0;
  std::string stop_reason_;
  double wall_s_ = 0.0;
};

struct Session::Snapshot {
  core::SimulatorState simulator;
  std::shared_ptr<const core::Driver> driver;
  std::vector<std::shared_ptr<const StopRule>> stops;
  RunStatistics statistics;
  std::vector<std::any> observers;
  core::Outputs outputs;
  core::DriverInput last_input;
  long frames = 0;
  std::string stop_reason;
};

}  // namespace iwdsim::sim
