// `iwdsim drive` (docs/drive.md): the drive loop.
#include "window/drive_app.hpp"

#include <SDL.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/units.hpp"
#include "driver/auto_driver.hpp"
#include "driver/human_driver.hpp"
#include "input/controls.hpp"
#include "input/devices.hpp"
#include "input/input_map.hpp"
#include "input/virtual_device.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/interrupt.hpp"
#include "io/result_dir.hpp"
#include "io/timeseries_recorder.hpp"
#include "report/report.hpp"
#include "road/route_geometry.hpp"
#include "sim/live_figures.hpp"
#include "sim/realtime.hpp"
#include "sim/session.hpp"
#include "window/ghost.hpp"
#include "window/painter.hpp"
#include "window/window.hpp"

namespace iwdsim::window {

namespace fs = std::filesystem;

namespace {

/// A drive refused before it starts (exit status 2): the whole message, error and hint lines.
struct Refused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The q-quantile of `v` (nearest rank) [same unit]; 0 for an empty list.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  const auto it = v.begin() + static_cast<std::ptrdiff_t>(std::min(k, v.size() - 1));
  std::nth_element(v.begin(), it, v.end());
  return *it;
}

/// The pacing and drawing figures of a drive (the soak benchmark's, docs/drive.md).
void write_drive_stats(const fs::path& file, const sim::PacerStats& p,
                       const Painter::Timing& pictures, const std::vector<double>& physics_ms,
                       double first_frame_s, double loop_wall_s) {
  const std::vector<double>& render_ms = pictures.render_ms;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  nlohmann::ordered_json j;
  j["wall_s"] = loop_wall_s;
  j["physics_frames"] = p.frames;
  j["late_frames"] = p.late_frames;
  j["resyncs"] = p.resyncs;
  j["max_lag_ms"] = 1e3 * p.max_lag_s;
  j["pictures_asked"] = p.renders;
  j["pictures_drawn"] = render_ms.size();
  j["pictures_replaced"] = pictures.replaced;  // asked for while the previous was being drawn
  j["render_hz"] = loop_wall_s > 0 ? static_cast<double>(render_ms.size()) / loop_wall_s : 0.0;
  j["render_ms_median"] = quantile(render_ms, 0.5);
  j["render_ms_p99"] = quantile(render_ms, 0.99);
  j["render_ms_max"] = quantile(render_ms, 1.0);
  j["physics_ms_median"] = quantile(physics_ms, 0.5);
  j["physics_ms_p99"] = quantile(physics_ms, 0.99);
  j["first_frame_s"] = first_frame_s;
  j["cpu_s"] = cpu_s;  // the whole process, all threads (llvmpipe draws on its own threads)
  j["cpu_share_of_one_core"] = loop_wall_s > 0 ? cpu_s / loop_wall_s : 0.0;
  j["max_rss_mb"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  io::AtomicFile f(file);
  f.stream() << j.dump(2) << "\n";
  f.commit();
}

/// The scenario as a drive runs it: the person ends the drive (endless routes, no stop rule).
sim::Scenario open_ended(sim::Scenario s) {
  s.stop.open_end = true;
  return s;
}

/// The ghost of --ghost (none without it); Refused when its timeseries.csv does not serve.
Ghost load_ghost(const fs::path& run_dir) {
  Ghost ghost;
  std::string why;
  if (run_dir.empty() || ghost.load(run_dir / "timeseries.csv", why)) return ghost;
  // The CSV reader's diagnostics are whole "error: ..." lines already.
  if (why.rfind("error: ", 0) != 0) why = "error: " + why + "\n";
  throw Refused(fmt::format(
      "{}  hint: --ghost names the folder of an earlier run or drive (its timeseries.csv); "
      "got {}\n",
      why, run_dir.string()));
}

/// How the devices are read; a bad device name or input map throws io::InputError (before any
/// window opens).
input::DeviceOptions device_options(const DriveOptions& opt) {
  input::DeviceOptions o;
  o.kind = input::parse_device_kind(opt.input);
  if (!opt.input_map.empty()) o.wheel_map = input::load_input_map(opt.input_map);
  return o;
}

/// The window; Refused without a display or OpenGL 3.3.
std::unique_ptr<Window> open_window(const DriveOptions& opt, const std::string& vehicle) {
  try {
    return std::make_unique<Window>(opt.width, opt.height, "iwdsim drive — " + vehicle);
  } catch (const Window::Unavailable& e) {
    throw Refused(fmt::format(
        "error: {}\n  hint: `iwdsim drive` needs a display with OpenGL 3.3 (set DISPLAY, or "
        "SDL_VIDEODRIVER=offscreen for a headless EGL display); `iwdsim run` runs the same "
        "scenario in batch without a window\n",
        e.what()));
  }
}

/// The run's files as the drive writes them: the result folder built aside (swapped in at the
/// end, as `iwdsim run` does), timeseries.csv at the scenario's rate and inputs.csv, each
/// watching the session from its first frame.
struct Recording {
  Recording(sim::Session& session, const fs::path& out)
      : result(out), inputs(result.path() / "inputs.csv") {
    const sim::Scenario& s = session.scenario();
    if (s.output.rate_hz > 0) {
      timeseries = std::make_unique<io::TimeseriesRecorder>(
          result.path() / "timeseries.csv", session.model(), session.driver(),
          std::max(1L, std::lround(1.0 / (s.output.rate_hz * s.solver.frame_s))));
      session.add_observer(*timeseries);
    }
    session.add_observer(inputs);
  }
  io::ResultDir result;
  std::unique_ptr<io::TimeseriesRecorder> timeseries;
  io::InputsRecorder inputs;
};

/// The route's plan view for the dashboard's map: x and y every 10 m over the first 5 km (or
/// the whole route) [m].
void plan_view(const core::Route& route, std::vector<float>& x, std::vector<float>& y) {
  road::RouteGeometry g(route);
  const double len = std::min(std::isfinite(route.length_m()) ? route.length_m() : 5000.0, 5000.0);
  for (double s = 0; s <= len; s += 10.0) {
    const auto p = g.at(s);
    x.push_back(static_cast<float>(p.x_m));
    y.push_back(static_cast<float>(p.y_m));
  }
}

/// The drive: a session stepped in real time with a person's (or the autopilot's, or a
/// script's) input, pictures of it handed to the painter, and the run's files at the end.
/// Members are made in the order of the checks of docs/interface.md ("`iwdsim drive`: its
/// contract"): the session, the ghost, the devices' options, the result folder (refused when it
/// is another's or locked), then the window; what fails leaves nothing behind.
class DriveLoop {
 public:
  DriveLoop(const sim::Scenario& scenario, const DriveOptions& opt);
  DriveLoop(const DriveLoop&) = delete;
  DriveLoop& operator=(const DriveLoop&) = delete;
  /// Runs until quit, the scenario's end or a signal; the exit status (0, 3).
  int run();

 private:
  /// A snapshot to go back to, with what the dashboard shows of who drove.
  struct Saved {
    sim::Session::Snapshot snapshot;
    bool autopilot_drove = false;
  };

  std::unique_ptr<core::Driver> make_driver(const core::VehicleModel& model,
                                            const std::shared_ptr<const core::Route>& route);
  std::optional<input::VirtualDevice> attach_virtual_device();
  /// Sets the virtual device's axes for simulated time t_s [s].
  void move_virtual_device(input::VirtualDevice& v, double t_s) const;
  void say(const std::string& message);
  void poll_events();
  void act(const input::Controls& c);
  void go_back(const Saved& saved);
  void rewind();
  void restart();
  /// One physics frame with the controls of now (throws core::NumericalError).
  void step_frame();
  void keep_snapshot();
  int numerical_failure(const core::NumericalError& e);
  void post_picture(bool wait);
  Picture make_picture();
  void place_vehicle(Picture& pic);
  void fill_dashboard(DashboardData& dash, CameraMode camera);
  int finish();

  const DriveOptions& opt_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  const sim::Scenario scenario_;
  // The person's controls, and the automatic driver to hand them to.
  const std::shared_ptr<driver::HumanControls> controls_;
  sim::HandlingMaps handling_maps_;  // the autopilot's map, measured once for the drive
  sim::Session session_;
  const core::VehicleModel& model_;
  const Ghost ghost_;
  const input::DeviceOptions device_options_;
  Recording recording_;
  const std::unique_ptr<Window> window_;
  Painter painter_;
  /// The route's centre line (the physics thread's own): where along it the vehicle is.
  road::RouteGeometry centre_line_;
  sim::SteadyClock steady_;
  sim::FakeClock fake_;
  sim::Clock& clock_;
  sim::RealtimePacer pacer_;
  std::optional<input::VirtualDevice> virtual_device_;
  input::DeviceManager devices_;
  const input::PedalMap pedals_;
  const double steer_max_rad_;
  CameraMode camera_;
  const Saved start_;
  std::deque<Saved> history_;  // one a second, the last 20 s
  double next_snapshot_s_ = 1.0;
  /// The automatic driver drove the last frame (the human driver hands it every frame in which
  /// the controls' autopilot is on: the drive always gives it one).
  bool autopilot_drove_ = false;
  bool quit_ = false;
  std::vector<double> wheel_spin_rad_;  // drawn wheel angles, advanced by each picture
  double last_picture_t_s_ = 0.0, route_s_m_ = 0.0;
  double physics_s_ = 0.0;  // wall time in physics frames [s]
  long physics_frames_ = 0;
  std::vector<double> physics_ms_;  // wall time of each physics frame [ms] (for --stats)
  std::vector<DriveOptions::Shot> shots_;
  std::string message_;
  double message_until_s_ = 0.0;  // on the loop's clock [s]
  std::vector<float> map_x_, map_y_;
  std::chrono::steady_clock::time_point loop_started_{};
};

DriveLoop::DriveLoop(const sim::Scenario& scenario, const DriveOptions& opt)
    : opt_(opt),
      scenario_(open_ended(scenario)),
      controls_(
          std::make_shared<driver::HumanControls>(driver::HumanControls{{}, opt.autopilot, {}})),
      session_(scenario_,
               [this](const core::VehicleModel& m, const std::shared_ptr<const core::Route>& r) {
                 return make_driver(m, r);
               }),
      model_(session_.model()),
      ghost_(load_ghost(opt.ghost)),
      device_options_(device_options(opt)),
      recording_(session_, opt.out),
      window_(open_window(opt, scenario_.vehicle.name)),
      painter_(*window_, model_, *scenario_.route, road_look(scenario_), window_->offscreen()),
      centre_line_(*scenario_.route),
      clock_(opt.fake_clock ? static_cast<sim::Clock&>(fake_) : steady_),
      pacer_(clock_,
             [&] {
               sim::PacerSettings ps;
               ps.frame_s = scenario_.solver.frame_s;
               return ps;
             }()),
      virtual_device_(attach_virtual_device()),
      devices_(device_options_),
      steer_max_rad_(input::steering_wheel_range_rad(model_.steering())),
      camera_(opt.camera),
      start_{session_.snapshot(), false},
      wheel_spin_rad_(model_.wheels().size(), 0.0),
      shots_(opt.screenshots) {
  plan_view(*scenario_.route, map_x_, map_y_);
}

std::unique_ptr<core::Driver> DriveLoop::make_driver(
    const core::VehicleModel& model, const std::shared_ptr<const core::Route>& route) {
  // The autopilot: the scenario's automatic driver, with its vehicle's handling map.
  auto autopilot = std::make_unique<driver::AutoDriver>(scenario_.driver.auto_params, *route,
                                                        handling_maps_.get(model));
  return std::make_unique<driver::HumanDriver>(opt_.script ? "script" : opt_.input, controls_,
                                               std::move(autopilot));
}

// A virtual device moved by a fixed script: steering weaving slowly about the centre, the
// accelerator at 0.6 then 0.4, a touch of the brake (for tests of the whole input path).
std::optional<input::VirtualDevice> DriveLoop::attach_virtual_device() {
  std::optional<input::VirtualDevice> v;
  if (opt_.virtual_device == "wheel") v = input::VirtualDevice::wheel();
  if (opt_.virtual_device == "gamepad") v = input::VirtualDevice::gamepad();
  if (v) move_virtual_device(*v, 0.0);
  return v;
}

void DriveLoop::move_virtual_device(input::VirtualDevice& v, double t) const {
  const auto raw = [](double share) {  // share of an axis's travel → raw value
    return static_cast<Sint16>(std::lround(-32768.0 + std::clamp(share, 0.0, 1.0) * 65535.0));
  };
  const double steer = 0.08 * std::sin(0.35 * t);  // share of full right lock, ±
  const double throttle = t < 20.0 ? 0.6 : 0.4, brake = t > 25.0 && t < 27.0 ? 0.3 : 0.0;
  if (opt_.virtual_device == "wheel") {
    v.set_axis(0, raw(0.5 + 0.5 * steer));
    v.set_axis(1, raw(brake > 0 ? 0.0 : throttle));
    v.set_axis(2, raw(brake));
  } else {
    v.set_axis(SDL_CONTROLLER_AXIS_LEFTX, raw(0.5 + 0.5 * steer));
    v.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT,
                  static_cast<int>(std::lround((brake > 0 ? 0.0 : throttle) * 32767)));
    v.set_trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT, static_cast<int>(std::lround(brake * 32767)));
  }
  SDL_JoystickUpdate();
}

void DriveLoop::say(const std::string& message) {
  message_ = message;
  message_until_s_ = clock_.now_s() + 2.0;
}

// The window's own events: quit, time scale; every event also goes to the devices.
void DriveLoop::poll_events() {
  SDL_Event ev;
  while (SDL_PollEvent(&ev)) {
    devices_.handle_event(ev);
    if (ev.type == SDL_QUIT) quit_ = true;
    if (ev.type == SDL_KEYDOWN && !ev.key.repeat) {
      const SDL_Keycode k = ev.key.keysym.sym;
      if (k == SDLK_q) quit_ = true;
      if (k >= SDLK_1 && k <= SDLK_5) {
        const double scales[] = {0.25, 0.5, 1.0, 2.0, 4.0};
        pacer_.set_time_scale(scales[k - SDLK_1]);
        say(fmt::format("time x{:g}", scales[k - SDLK_1]));
      }
    }
  }
  for (const input::Notice& n : devices_.take_notices()) say(n.text);
}

// The actions of the keyboard's keys and the devices' buttons (docs/drive.md, Keys).
void DriveLoop::act(const input::Controls& c) {
  using input::Action;
  if (c.was_pressed(Action::kQuit)) quit_ = true;
  if (c.was_pressed(Action::kPause)) pacer_.set_paused(!pacer_.paused());
  if (c.was_pressed(Action::kCamera))
    camera_ = static_cast<CameraMode>((static_cast<int>(camera_) + 1) % 3);
  if (c.was_pressed(Action::kAutopilot)) {
    controls_->autopilot = !controls_->autopilot;
    if (!controls_->autopilot) devices_.seed(session_.last_input(), pedals_, steer_max_rad_);
    say(controls_->autopilot ? "autopilot on" : "you have the controls");
  }
  if (c.was_pressed(Action::kRewind)) rewind();
  if (c.was_pressed(Action::kRestart)) restart();
}

void DriveLoop::go_back(const Saved& saved) {
  session_.restore(saved.snapshot);
  autopilot_drove_ = saved.autopilot_drove;
  route_s_m_ = 0.0;  // project afresh from the restored distance
  pacer_.resync();
}

void DriveLoop::rewind() {
  const double target = session_.time_s() - 10.0;
  const auto at = [](const Saved& s) { return s.snapshot.simulator.t_s; };
  // Back to the latest snapshot at least 10 s ago; the oldest one kept is as far as it goes.
  while (history_.size() > 1 && at(history_.back()) > target + 1e-9) history_.pop_back();
  const bool to_start = history_.empty() || at(history_.back()) > target + 1e-9;
  if (to_start && !history_.empty() && at(history_.front()) > 1.0 + 1e-9)
    go_back(history_.front());  // the start is no longer within reach
  else
    go_back(to_start ? start_ : history_.back());
  next_snapshot_s_ = std::floor(session_.time_s() + 1e-9) + 1.0;
  say(fmt::format("rewound to {:.0f} s", session_.time_s()));
}

void DriveLoop::restart() {
  history_.clear();
  go_back(start_);
  next_snapshot_s_ = 1.0;
  say("restarted");
}

void DriveLoop::step_frame() {
  if (virtual_device_) move_virtual_device(*virtual_device_, session_.time_s());
  const input::Controls c = devices_.sample(scenario_.solver.frame_s);
  act(c);
  if (quit_) return;
  controls_->input = opt_.script ? opt_.script(session_.time_s())
                                 : input::to_driver_input(c, pedals_, steer_max_rad_);
  const auto w0 = std::chrono::steady_clock::now();
  session_.step();  // a core::NumericalError ends the drive (run())
  autopilot_drove_ = controls_->autopilot;
  // Force feedback: what the tyres put on the steering wheel, every frame.
  (opt_.force_feedback ? *opt_.force_feedback : devices_.force_feedback())
      .set_torque(sim::steering_torque_nm(session_));
  const double step_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  physics_s_ += step_s;
  if (!opt_.stats.empty()) physics_ms_.push_back(1e3 * step_s);
  ++physics_frames_;
  io::checkpoint("simulation");  // SIGINT, SIGTERM: the previous result stays
  pacer_.frame_done();
  keep_snapshot();
  if (opt_.quit_at_s >= 0 && session_.time_s() >= opt_.quit_at_s - 1e-9) quit_ = true;
}

void DriveLoop::keep_snapshot() {
  if (session_.time_s() < next_snapshot_s_ - 1e-9) return;
  history_.push_back({session_.snapshot(), autopilot_drove_});
  if (history_.size() > 20) history_.pop_front();
  next_snapshot_s_ += 1.0;
}

// Keeps what reproduces the failure: the inputs so far (a replay of inputs.csv).
int DriveLoop::numerical_failure(const core::NumericalError& e) {
  recording_.timeseries.reset();  // no half timeseries.csv
  recording_.inputs.commit();
  recording_.result.commit(io::run_id("drive", scenario_), "drive");
  std::fprintf(stderr,
               "error: numerical failure at t = %.6f s: %s\n  %s/inputs.csv holds the inputs up "
               "to here; replay it with `iwdsim run` to see the failure again\n",
               e.t_s, e.what(), opt_.out.c_str());
  return 3;
}

void DriveLoop::post_picture(bool wait) {
  Picture pic = make_picture();
  // On the fake clock, and for a screenshot, the picture shows the state it was made from.
  const bool drawn_first = wait || opt_.fake_clock || !pic.shot.empty();
  painter_.post(std::move(pic), drawn_first);
}

// What the next picture shows, from the session's present state.
Picture DriveLoop::make_picture() {
  Picture pic;
  place_vehicle(pic);
  pic.camera = camera_;
  for (auto it = shots_.begin(); it != shots_.end(); ++it)
    if (session_.time_s() >= it->t_s - 1e-9) {
      pic.shot = it->file;
      pic.camera = it->camera;
      shots_.erase(it);
      break;
    }
  fill_dashboard(pic.dash, pic.camera);
  return pic;
}

// The vehicle (where along the route, its pose, its wheels) and the ghost.
void DriveLoop::place_vehicle(Picture& pic) {
  const core::StateView y = session_.state();
  const double hint_s_m = route_s_m_ > 0 ? route_s_m_ : y.distance_m();
  const road::RouteGeometry::Projection on = centre_line_.project(y.x_m(), y.y_m(), hint_s_m, 30.0);
  route_s_m_ = on.s_m;
  pic.route_s_m = route_s_m_;
  VehiclePose& pose = pic.pose;
  const core::RoadPoint road_here = scenario_.route->at(route_s_m_);
  // On the road's surface where the vehicle is: its height across a banked road, pitched by the
  // grade and rolled by the bank (docs/model.md §1; left side higher for φ > 0).
  pose.position = {y.x_m(), y.y_m(),
                   centre_line_.at(route_s_m_).z_m + on.lateral_m * std::tan(road_here.bank_rad)};
  pose.yaw_rad = y.yaw_rad();
  pose.pitch_rad = std::atan(road_here.grade);
  pose.roll_rad = road_here.bank_rad;
  const core::Outputs& out = session_.outputs();
  const double dt_s = session_.time_s() - last_picture_t_s_;
  last_picture_t_s_ = session_.time_s();
  for (std::size_t i = 0; i < wheel_spin_rad_.size(); ++i) {
    double& spin = wheel_spin_rad_[i];
    spin = std::fmod(spin + y.wheel_omega_radps(static_cast<int>(i)) * dt_s, 2 * M_PI);
    pose.wheel_steer_rad.push_back(out.wheel[i].steer_rad);
    pose.wheel_spin_rad.push_back(spin);
  }
  double gx, gy, gyaw, gs;
  if (ghost_.at(session_.time_s(), gx, gy, gyaw, gs)) {
    VehiclePose& g = pic.ghost.emplace();
    g.position = {gx, gy, centre_line_.at(gs).z_m};
    g.yaw_rad = gyaw;
    g.pitch_rad = std::atan(scenario_.route->at(gs).grade);
    g.roll_rad = scenario_.route->at(gs).bank_rad;
  }
}

void DriveLoop::fill_dashboard(DashboardData& dash, CameraMode camera) {
  dash.live = sim::live_figures(session_);
  dash.dial_max_kmh = 10.0 * std::ceil(core::mps_to_kmh(dash.live.top_speed_mps) / 10.0);
  const core::Route& route = *scenario_.route;
  dash.remaining_m =
      std::isfinite(route.length_m()) ? std::max(0.0, route.length_m() - route_s_m_) : -1.0;
  dash.map_x = map_x_;
  dash.map_y = map_y_;
  for (double s = route_s_m_; s < route_s_m_ + 300.0; s += 10.0) {
    const core::RoadPoint a = route.at(s);
    dash.ahead_k.push_back(static_cast<float>(a.curvature_per_m));
    dash.ahead_grade.push_back(static_cast<float>(a.grade));
  }
  dash.hide_wall_time = opt_.hide_wall_time;
  dash.physics_us_per_frame =
      physics_frames_ ? 1e6 * physics_s_ / static_cast<double>(physics_frames_) : 0.0;
  dash.time_scale = pacer_.time_scale();
  dash.late_frames = static_cast<long>(pacer_.stats().late_frames);
  dash.frames = static_cast<long>(pacer_.stats().frames);
  dash.paused = pacer_.paused();
  dash.autopilot = autopilot_drove_;
  dash.camera = camera_name(camera);
  dash.device = devices_.active_name();
  dash.message = clock_.now_s() < message_until_s_ ? message_ : "";
}

int DriveLoop::run() {
  // The first picture builds the shaders and fonts (about 0.1 s on llvmpipe): the schedule
  // starts once it is on the screen, so that the drive does not begin with late frames.
  loop_started_ = std::chrono::steady_clock::now();
  post_picture(true);
  pacer_.resync();
  while (!quit_ && io::interrupt_signal() == 0) {
    poll_events();
    if (pacer_.paused()) act(devices_.sample(0.0));  // the buttons still work while paused
    if (quit_) break;
    switch (pacer_.next()) {
      case sim::RealtimePacer::Action::kStep:
        if (session_.done()) {
          quit_ = true;
          break;
        }
        try {
          step_frame();
        } catch (const core::NumericalError& e) {
          return numerical_failure(e);
        }
        break;
      case sim::RealtimePacer::Action::kRender:
        post_picture(false);
        pacer_.render_done();
        break;
      case sim::RealtimePacer::Action::kIdle:
        break;
    }
  }
  painter_.finish();
  io::throw_if_interrupted();  // SIGINT, SIGTERM: the previous result stays
  return finish();
}

// The run's files, as `iwdsim run` writes them, and inputs.csv; the summary names the device
// that drove at the end (the keyboard if the requested one was missing or unplugged).
int DriveLoop::finish() {
  if (!opt_.stats.empty()) {
    const Painter::Timing pictures = painter_.timing();
    const double first_s =
        pictures.render_ms.empty()
            ? -1.0
            : std::chrono::duration<double>(pictures.first_shown - started_).count();
    write_drive_stats(
        opt_.stats, pacer_.stats(), pictures, physics_ms_, first_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_started_).count());
  }
  if (!opt_.script) controls_->device = devices_.active_label();
  sim::RunResult r = session_.finish();
  r.solver.wall_s = physics_s_;
  if (recording_.timeseries) recording_.timeseries->commit();
  recording_.inputs.commit();
  io::write_run_outputs(session_, r, recording_.result.path());
  report::write_report(recording_.result.path());
  recording_.result.commit(io::run_id("drive", scenario_), "drive");
  std::printf("iwdsim drive: %.1f s, %.1f m, average %.2f km/h; %lld late frames of %lld\n",
              r.duration_s, r.distance_m, core::mps_to_kmh(r.average_speed_mps()),
              static_cast<long long>(pacer_.stats().late_frames),
              static_cast<long long>(pacer_.stats().frames));
  std::printf(
      "  outputs        %s/ (summary.json, timeseries.csv, inputs.csv, route.csv, "
      "requirements.csv, report.html)\n",
      opt_.out.c_str());
  std::fputs(sim::warning_lines(r.warnings).c_str(), stderr);  // the run's own checks
  return 0;
}

}  // namespace

int run_drive(const sim::Scenario& scenario, const DriveOptions& opt) {
  try {
    DriveLoop loop(scenario, opt);
    return loop.run();
  } catch (const Refused& e) {
    std::fputs(e.what(), stderr);
    return 2;
  }
}

}  // namespace iwdsim::window
