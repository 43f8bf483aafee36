// The simulation session (docs/architecture.md).
#include "sim/session.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/units.hpp"
#include "driver/auto_driver.hpp"
#include "driver/open_loop.hpp"
#include "driver/trace_driver.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::sim {

std::unique_ptr<core::Driver> make_driver(const Scenario& s, const core::VehicleModel& model,
                                          const std::shared_ptr<const core::Route>& route,
                                          HandlingMaps& maps) {
  if (s.driver.type == DriverKind::kAuto)
    return std::make_unique<driver::AutoDriver>(s.driver.auto_params, *route, maps.get(model));
  if (s.driver.type == DriverKind::kHuman)
    throw std::invalid_argument(
        "a human driver needs the real-time simulator: `iwdsim drive`, not a batch run");
  if (s.driver.type == DriverKind::kTrace)
    return std::make_unique<driver::TraceDriver>(s.driver.trace_params, s.driver.trace);
  if (s.driver.type == DriverKind::kReplay)
    return std::make_unique<driver::ReplayDriver>(s.driver.replay_t_s, s.driver.replay_inputs);
  return std::make_unique<driver::OpenLoopDriver>(driver::TimeTable(s.driver.h),
                                                  driver::TimeTable(s.driver.steer_wheel_rad),
                                                  driver::TimeTable(s.driver.brake));
}

EnergyBalance energy_balance(const core::VehicleModel& m, const std::vector<double>& y0,
                             const std::vector<double>& y1) {
  const core::StateView a(y0.data(), m.layout()), b(y1.data(), m.layout());
  auto d = [&](core::EnergyState k) { return b.energy_j(k) - a.energy_j(k); };
  EnergyBalance e;
  e.motor_mech_j = d(core::kEMotorMech);
  e.kinetic_change_j = m.kinetic_energy_j(y1.data()) - m.kinetic_energy_j(y0.data());
  e.gear_j = d(core::kEGearLoss);
  e.rolling_j = d(core::kERolling);
  e.aero_j = d(core::kEAero);
  e.slip_j = d(core::kESlip);
  e.turning_j = d(core::kETurning);
  e.grade_j = d(core::kEGrade);
  e.brake_j = d(core::kEBrake);
  const double sinks[] = {e.kinetic_change_j, e.gear_j,    e.rolling_j, e.aero_j,
                          e.slip_j,           e.turning_j, e.grade_j,   e.brake_j};
  double out = 0, throughput = std::fabs(e.motor_mech_j);
  for (double x : sinks) {
    out += x;
    throughput += std::fabs(x);
  }
  e.residual_j = e.motor_mech_j - out;
  e.relative_error = throughput > 0 ? e.residual_j / (0.5 * throughput) : 0.0;
  return e;
}

Session::Session(const Scenario& s, HandlingMaps& maps)
    : Session(s, [&](const core::VehicleModel& m, const std::shared_ptr<const core::Route>& r) {
        return make_driver(s, m, r, maps);
      }) {}

Session::Session(const Scenario& s, const DriverFactory& make)
    : scenario_(s),
      model_(std::make_shared<const core::VehicleModel>(s.vehicle, s.environment)),
      route_(s.route) {
  if (!route_) throw std::invalid_argument("Session: the scenario has no route");
  sim_ = std::make_unique<core::Simulator>(*model_, *route_, s.solver,
                                           model_->initial_state(s.initial_speed_mps));
  y0_ = sim_->state();
  stops_ = make_stop_rules(s);
  driver_ = make(*model_, route_);
  stats_ = std::make_unique<RunStatistics>(
      *model_, analysis::make_config(s.vehicle, s.environment.ambient_c), sim_->view(),
      road_edges());
  // A trace run keeps the driven speed on the 10 Hz basis of its drive-quality metrics.
  if (s.driver.trace) stats_->log_speed(analysis::kDriveQualityPeriod_s, sim_->view());
  geometry_ = std::make_unique<road::RouteGeometry>(*route_);
  sim_->evaluate(outputs_);
  check_stop();
}

Session::~Session() = default;

void Session::add_observer(FrameObserver& observer) {
  observers_.push_back(&observer);
}

core::Observation Session::observation() const {
  core::Observation o;
  o.t_s = sim_->time_s();
  o.frame_s = sim_->settings().frame_s;
  o.frame = frames_;
  o.state = sim_->view();
  o.outputs = &outputs_;
  o.model = model_.get();
  o.route = route_.get();
  return o;
}

RoadEdges Session::road_edges() const {
  // Two lanes of lane_width_m, one each way: half the road's width is one lane's; an imported
  // road has its own lanes along the route.
  RoadEdges e;
  e.half_width_m = scenario_.lane_width_m;
  if (const auto* laned = dynamic_cast<const road::LanedRoute*>(route_.get()))
    e.lanes = &laned->widths();
  return e;
}

void Session::step() {
  const auto wall0 = std::chrono::steady_clock::now();
  const core::DriverInput in = driver_->command(observation());
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  step(in);
}

void Session::step(const core::DriverInput& in) {
  if (done()) throw std::logic_error("Session::step: the run has ended (" + stop_reason_ + ")");
  const auto wall0 = std::chrono::steady_clock::now();
  last_input_ = in;
  sim_->set_input(in);
  if (!observers_.empty()) {
    notify_frame_start(&FrameObserver::on_frame_start);
  }
  sim_->step_frame(in);
  ++frames_;
  sim_->evaluate(outputs_);
  FrameEnd fe;
  fe.frames = frames_;
  fe.t_s = sim_->time_s();
  fe.frame_s = sim_->settings().frame_s;
  fe.state = sim_->view();
  fe.outputs = &outputs_;
  fe.input = &last_input_;
  project_on_route(fe);
  stats_->add(fe);
  for (FrameObserver* o : observers_) o->on_frame_end(fe);
  check_stop();
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

void Session::notify_frame_start(void (FrameObserver::*event)(const FrameStart&)) {
  start_evaluated_ = false;
  FrameStart fs;
  fs.index = frames_;
  fs.t_s = sim_->time_s();
  fs.frame_s = sim_->settings().frame_s;
  fs.state = sim_->view();
  fs.input = &last_input_;
  fs.driver = driver_.get();
  fs.outputs = [this]() -> const core::Outputs& {  // evaluated once, for whoever asks first
    if (!start_evaluated_) sim_->evaluate(start_outputs_);
    start_evaluated_ = true;
    return start_outputs_;
  };
  for (FrameObserver* o : observers_) (o->*event)(fs);
}

void Session::project_on_route(FrameEnd& fe) {
  const core::StateView& y = fe.state;
  // Guess: the last frame's point of the centre line moved on by the distance travelled since
  // (the statistics keep it, so a restored session guesses as the original did). The window
  // (±50 m) holds the nearest point while the vehicle follows the road; one that left it is off
  // the road either way. Nodes well behind are dropped (constant memory on endless routes); a
  // restore to an earlier time rebuilds the centre line.
  constexpr double kWindow_m = 50.0, kKeep_m = 200.0;
  const RunTally& t = stats_->tally();
  const double guess = std::max(0.0, t.route_s_m + (y.distance_m() - t.at_distance_m));
  if (geometry_->kept_from_m() > 0.0 && guess - kWindow_m < geometry_->kept_from_m())
    geometry_ = std::make_unique<road::RouteGeometry>(*route_);
  const road::RouteGeometry::Projection p = geometry_->project(y.x_m(), y.y_m(), guess, kWindow_m);
  fe.lateral_offset_m = p.lateral_m;
  fe.route_s_m = p.s_m;
  if (guess - kKeep_m > geometry_->kept_from_m()) geometry_->forget_before(guess - kKeep_m);
}

StopContext Session::stop_context() const {
  return {sim_->time_s(), sim_->view(), stats_.get()};
}

void Session::check_stop() {
  const StopContext c = stop_context();
  for (auto& rule : stops_)
    if (auto why = rule->check(c)) {
      stop_reason_ = *why;
      return;
    }
}

double Session::progress() const {
  const StopContext c = stop_context();
  double f = 0.0;
  for (const auto& rule : stops_) f = std::max(f, rule->fraction(c));
  return f;
}

RunResult Session::finish() {
  if (!observers_.empty()) {
    // The final state under the last input, as the recorder's last row.
    sim_->set_input(last_input_);
    notify_frame_start(&FrameObserver::on_finish);
  }
  RunResult r;
  r.scenario_file = scenario_.file;
  r.route_description = scenario_.route_description;
  r.vehicle_name = scenario_.vehicle.name;
  r.driver = driver_->describe();
  r.seed = scenario_.seed;
  r.stop_reason = stop_reason_;
  const std::vector<double>& y1 = sim_->state();
  r.distance_m = sim_->view().distance_m();
  r.duration_s = sim_->time_s();
  r.max_speed_mps = stats_->max_speed_mps();
  if (scenario_.stop.convergence) {
    const ConvergenceSpec& c = *scenario_.stop.convergence;
    double at = -1.0;
    for (const auto& rule : stops_)
      if (const std::optional<double> settled = rule->settled_at_m()) at = *settled;
    r.convergence =
        ConvergenceOutcome{at >= 0, at >= 0 ? at : r.distance_m, c.window_m, c.tolerance_kmh};
  }
  const core::StateView a(y0_.data(), model_->layout()), b = sim_->view();
  auto d = [&](core::EnergyState k) { return b.energy_j(k) - a.energy_j(k); };
  r.motors = {d(core::kEMotorMech), d(core::kEMotorElec), d(core::kEMotorRegen),
              d(core::kEMotorLoss)};
  r.energy = energy_balance(*model_, y0_, y1);
  if (b.has_cooling()) {
    HeatBalance h;
    h.loss_j = d(core::kEMotorLoss);
    h.stored_j = model_->thermal_energy_j(y1.data()) - model_->thermal_energy_j(y0_.data());
    h.rejected_j = d(core::kEHeatRejected);
    const double scale =
        0.5 * (std::fabs(h.loss_j) + std::fabs(h.stored_j) + std::fabs(h.rejected_j));
    h.relative_error = scale > 0 ? (h.loss_j - h.stored_j - h.rejected_j) / scale : 0.0;
    r.heat = h;
  }
  if (b.has_battery()) {
    const core::BatteryDef& bd = model_->def().battery;
    auto db = [&](core::BatteryState k) { return b.battery_j(k) - a.battery_j(k); };
    BatteryResult br;
    br.capacity_j = bd.capacity_j;
    br.soc_initial = a.battery_soc();
    br.soc_final = b.battery_soc();
    br.soc_lowest = br.soc_final;
    for (const auto& rule : stops_)
      if (const std::optional<double> lowest = rule->lowest_soc())
        br.soc_lowest = std::min(br.soc_final, *lowest);
    br.drawn_j = bd.capacity_j * (br.soc_initial - br.soc_final);
    br.discharged_j = db(core::kEDischarged);
    br.charged_j = db(core::kECharged);
    br.loss_j = db(core::kEBatteryLoss);
    br.auxiliary_j = db(core::kEAuxiliary);
    br.motor_elec_j = d(core::kEMotorElec);
    br.residual_j = br.drawn_j - (br.motor_elec_j + br.auxiliary_j + br.loss_j);
    const double scale = 0.5 * (std::fabs(br.drawn_j) + std::fabs(br.motor_elec_j) +
                                std::fabs(br.auxiliary_j) + std::fabs(br.loss_j));
    br.relative_error = scale > 0 ? br.residual_j / scale : 0.0;
    r.battery = br;
  }
  r.solver = sim_->stats();
  r.solver.wall_s = wall_s_;
  r.duty = stats_->results();
  r.duty_config = stats_->config();
  // The run's own checks (sim/run_checks.hpp), the same for every front end.
  std::vector<std::string> wheels;
  for (const auto& w : model_->wheels()) wheels.push_back(w.name);
  r.warnings = run_warnings(r, stats_->tally(), wheels, road_edges());
  if (scenario_.driver.trace) {
    // SAE J2951's road load with the test mass (docs/model.md §7.2): A = f m g with the road's
    // rolling resistance at the start, B = 0, C = ½ ρ C_dA; m_e with the wheels' inertia.
    const core::VehicleDef& vd = model_->def();
    const double r_w = vd.tyre.rolling_radius_m;
    r.road_load.a_n = route_->at(0.0).f * vd.mass_kg * core::kGravity_mps2;
    r.road_load.c_ns2pm2 = 0.5 * vd.aero.air_density_kgpm3 * vd.aero.cda_m2;
    r.road_load.mass_eff_kg =
        vd.mass_kg + model_->layout().n_wheels * model_->wheel_inertia_kgm2() / (r_w * r_w);
    r.drive_quality =
        analysis::drive_quality(*scenario_.driver.trace, stats_->speed_log_mps(), r.road_load);
  }
  return r;
}

Session::Snapshot Session::snapshot() const {
  Snapshot s{sim_->snapshot(), driver_->clone(), {},      *stats_,     {},
             outputs_,         last_input_,      frames_, stop_reason_};
  for (const auto& rule : stops_) s.stops.push_back(rule->clone());
  for (const FrameObserver* o : observers_) s.observers.push_back(o->save());
  return s;
}

void Session::restore(const Snapshot& s) {
  if (s.observers.size() != observers_.size())
    throw std::invalid_argument("Session::restore: the snapshot has other observers");
  sim_->restore(s.simulator);
  driver_ = s.driver->clone();
  stops_.clear();
  for (const auto& rule : s.stops) stops_.push_back(rule->clone());
  *stats_ = s.statistics;
  for (std::size_t i = 0; i < observers_.size(); ++i) observers_[i]->restore(s.observers[i]);
  outputs_ = s.outputs;
  last_input_ = s.last_input;
  frames_ = s.frames;
  stop_reason_ = s.stop_reason;
}

}  // namespace iwdsim::sim
