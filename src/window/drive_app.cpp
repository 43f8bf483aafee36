// `iwdsim drive` (docs/drive.md).
#include "window/drive_app.hpp"

#include <SDL.h>
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>

#include "core/motor.hpp"
#include "core/steering_torque.hpp"
#include "core/units.hpp"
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
#include "sim/realtime.hpp"
#include "sim/session.hpp"
#include "window/dashboard.hpp"
#include "window/leak_check.hpp"
#include "window/png.hpp"

namespace iwdsim::window {

namespace fs = std::filesystem;

namespace {

/// The window and its OpenGL 3.3 core context (current on no thread until the painter takes
/// it); torn down in reverse order. Each part is released by its own member, so a constructor
/// that fails half-way (no display, no OpenGL 3.3) releases what it had made (context, window,
/// SDL) before the error leaves it.
class Window {
 public:
  Window(int width, int height, const std::string& title) {
    input::set_sdl_input_hints();
    // SDL_Quit from here on, even after a failed SDL_Init: it quits what SDL_Init did start.
    sdl_.on = true;
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS | SDL_INIT_TIMER | SDL_INIT_JOYSTICK |
                 SDL_INIT_GAMECONTROLLER) != 0)
      throw Unavailable(fmt::format("no display for the window ({})", SDL_GetError()));
    SDL_InitSubSystem(SDL_INIT_HAPTIC);  // force feedback where there is any
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    win_.reset(SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                width, height, SDL_WINDOW_OPENGL | SDL_WINDOW_SHOWN));
    if (!win_) throw Unavailable(fmt::format("cannot open a window ({})", SDL_GetError()));
    ctx_.reset(SDL_GL_CreateContext(win_.get()));
    if (!ctx_)
      throw Unavailable(fmt::format(
          "no OpenGL 3.3 core context on this display ({}); the window needs OpenGL 3.3",
          SDL_GetError()));
    if (epoxy_gl_version() < 33)
      throw Unavailable(fmt::format("OpenGL {}.{} on this display; the window needs 3.3",
                                    epoxy_gl_version() / 10, epoxy_gl_version() % 10));
    SDL_GL_MakeCurrent(win_.get(), ctx_.get());
    SDL_GL_SetSwapInterval(0);                // the pacer paces; no vsync headless anyway
    SDL_GL_MakeCurrent(win_.get(), nullptr);  // the context belongs to the painter's thread
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  SDL_Window* sdl() const { return win_.get(); }
  SDL_GLContext gl() const { return ctx_.get(); }
  void size(int& w, int& h) const { SDL_GL_GetDrawableSize(win_.get(), &w, &h); }

  struct Unavailable : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

 private:
  struct Sdl {  // SDL_Quit when on
    bool on = false;
    Sdl() = default;
    Sdl(const Sdl&) = delete;
    Sdl& operator=(const Sdl&) = delete;
    ~Sdl() {
      if (!on) return;
      pin_loaded_libraries_for_leak_check();  // before SDL unloads the GL driver
      SDL_Quit();
    }
  };
  struct DestroyWindow {
    void operator()(SDL_Window* w) const {
      pin_loaded_libraries_for_leak_check();  // before SDL unloads the GL driver
      SDL_DestroyWindow(w);
    }
  };
  struct DeleteContext {
    void operator()(void* c) const { SDL_GL_DeleteContext(c); }  // SDL_GLContext is void*
  };
  // Declared in the order they are made, so destroyed in reverse: context, window, SDL.
  Sdl sdl_;
  std::unique_ptr<SDL_Window, DestroyWindow> win_;
  std::unique_ptr<void, DeleteContext> ctx_;
};

/// An earlier run's positions against time (the ghost).
struct Ghost {
  std::vector<double> t, x, y, yaw, s;
  bool load(const fs::path& file, std::string& why) {
    io::Diagnostics diag;
    const io::CsvTable tab = io::read_csv(file, diag);
    if (!diag.empty()) {
      why = diag.to_string();
      return false;
    }
    const int ct = tab.column("t_s"), cx = tab.column("x_m"), cy = tab.column("y_m"),
              cp = tab.column("yaw_rad"), cs = tab.column("s_m");
    if (ct < 0 || cx < 0 || cy < 0 || cp < 0 || cs < 0) {
      why = file.string() + ": no t_s, x_m, y_m, yaw_rad, s_m columns (a timeseries.csv)";
      return false;
    }
    for (std::size_t i = 0; i < tab.rows.size(); ++i) {  // numbers are finite (read_csv)
      const auto& r = tab.rows[i];
      if (!t.empty() && !(r[ct] > t.back())) {
        why = fmt::format("{}: data row {}: t_s = {} after {}; allowed times that increase",
                          file.string(), i + 1, r[ct], t.back());
        return false;
      }
      t.push_back(r[ct]);
      x.push_back(r[cx]);
      y.push_back(r[cy]);
      yaw.push_back(r[cp]);
      s.push_back(r[cs]);
    }
    if (t.empty()) why = file.string() + ": no data rows";
    return !t.empty();
  }
  bool at(double time, double& gx, double& gy, double& gyaw, double& gs) const {
    if (t.empty() || time > t.back()) return false;
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    const std::size_t j = it == t.begin() ? 1 : static_cast<std::size_t>(it - t.begin());
    if (j >= t.size()) return false;
    const double w = std::clamp((time - t[j - 1]) / std::max(t[j] - t[j - 1], 1e-9), 0.0, 1.0);
    gx = x[j - 1] + w * (x[j] - x[j - 1]);
    gy = y[j - 1] + w * (y[j] - y[j - 1]);
    gyaw = yaw[j - 1] + w * std::remainder(yaw[j] - yaw[j - 1], 2 * M_PI);
    gs = s[j - 1] + w * (s[j] - s[j - 1]);
    return true;
  }
};

}  // namespace

namespace {

/// Dear ImGui as a drawing layer over OpenGL (the dashboard takes no mouse or keyboard input).
class ImGuiLayer {
 public:
  ImGuiLayer() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
      ImGui::DestroyContext();
      throw std::runtime_error("cannot start Dear ImGui's OpenGL 3 backend");
    }
  }
  ~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
};

/// One picture: everything the drawing needs, copied from the session when the picture is
/// asked for, so that the physics goes on while it is drawn.
struct Picture {
  double route_s_m = 0.0;  ///< the vehicle's place along the route [m]
  VehiclePose pose;
  std::optional<VehiclePose> ghost;
  CameraMode camera = CameraMode::kDriver;
  fs::path shot;  ///< a PNG of this picture is written here (empty: none)
  DashboardData dash;
};

/// Draws pictures on a thread of its own, which holds the window's OpenGL context while it
/// runs: a drawing slower than a physics frame (software rendering takes tens of milliseconds)
/// delays no frame. A picture posted while another still waits replaces it: the latest state is
/// the one worth drawing (docs/drive.md, Real time).
class Painter {
 public:
  /// Starts the thread; returns once the shaders are built (rethrows their failure).
  /// `finish_each`: wait for each picture to be complete (SDL's offscreen surface needs it).
  Painter(const Window& win, const core::VehicleModel& model, const core::Route& route,
          RoadLook look, bool finish_each)
      : win_(win), model_(model), finish_each_(finish_each) {
    thread_ = std::thread([this, &route, look] { run(route, look); });
    std::unique_lock lk(m_);
    cv_.wait(lk, [this] { return ready_ || error_; });
    if (error_) {
      lk.unlock();
      thread_.join();
      std::rethrow_exception(error_);
    }
  }
  ~Painter() { stop(); }
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  /// Hands a picture over; with `wait`, returns once it is drawn (and its PNG written).
  /// Rethrows a failure of the drawing thread.
  void post(Picture p, bool wait) {
    std::unique_lock lk(m_);
    if (error_) std::rethrow_exception(error_);
    if (pending_) ++figures_.replaced;
    pending_ = std::move(p);
    const std::uint64_t ticket = ++posted_;
    cv_.notify_all();
    if (!wait) return;
    cv_.wait(lk, [&] { return drawn_ >= ticket || error_; });
    if (error_) std::rethrow_exception(error_);
  }
  /// Draws what is still waiting, stops the thread and rethrows a failure of the drawing.
  void finish() {
    stop();
    std::lock_guard lk(m_);
    if (error_) std::rethrow_exception(error_);
  }

  struct Figures {
    std::vector<double> render_ms;  ///< wall time of each picture, drawing to swap [ms]
    std::chrono::steady_clock::time_point first_shown{};  ///< the first picture's swap
    std::int64_t replaced = 0;  ///< pictures replaced before they were drawn
  };
  Figures figures() const {
    std::lock_guard lk(m_);
    return figures_;
  }

 private:
  void stop() {
    {
      std::lock_guard lk(m_);
      stop_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  void run(const core::Route& route, RoadLook look) {
    try {
      if (SDL_GL_MakeCurrent(win_.sdl(), win_.gl()) != 0)
        throw std::runtime_error(fmt::format("cannot draw: {}", SDL_GetError()));
      Renderer renderer(model_);
      RoadScene road(route, look);
      ImGuiLayer imgui;
      {
        std::lock_guard lk(m_);
        ready_ = true;
      }
      cv_.notify_all();
      for (;;) {
        Picture p;
        std::uint64_t ticket = 0;
        {
          std::unique_lock lk(m_);
          cv_.wait(lk, [this] { return stop_ || pending_.has_value(); });
          if (!pending_) break;
          p = std::move(*pending_);
          pending_.reset();
          ticket = posted_;
        }
        const auto t0 = std::chrono::steady_clock::now();
        draw(p, renderer, road);
        const auto t1 = std::chrono::steady_clock::now();
        {
          std::lock_guard lk(m_);
          drawn_ = ticket;
          if (figures_.render_ms.empty()) figures_.first_shown = t1;
          figures_.render_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
        cv_.notify_all();
      }
    } catch (...) {
      std::lock_guard lk(m_);
      error_ = std::current_exception();
    }
    cv_.notify_all();
    SDL_GL_MakeCurrent(win_.sdl(), nullptr);
    // SDL keeps the current context in thread-local data, which it frees by itself only on the
    // threads it created; this one is a std::thread.
    SDL_TLSCleanup();
  }

  void draw(Picture& p, Renderer& renderer, RoadScene& road) {
    int w = 0, h = 0;
    win_.size(w, h);
    const bool changed = road.update(p.route_s_m);
    const Camera cam = make_camera(p.camera, p.pose, model_, w, h);
    renderer.draw(cam, road, changed, p.pose, p.ghost ? &*p.ghost : nullptr,
                  p.camera != CameraMode::kDriver, w, h);
    const auto now = std::chrono::steady_clock::now();
    const double since_s = std::chrono::duration<double>(now - last_drawn_).count();
    if (drawn_any_ && since_s > 0) fps_ = fps_ > 0 ? 0.9 * fps_ + 0.1 / since_s : 1.0 / since_s;
    last_drawn_ = now;
    drawn_any_ = true;
    p.dash.render_fps = fps_;
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    io.DeltaTime = fps_ > 0 ? static_cast<float>(1.0 / fps_) : 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    draw_dashboard(p.dash, w, h);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!p.shot.empty()) write_png(p.shot, w, h, Renderer::read_pixels(w, h));
    SDL_GL_SwapWindow(win_.sdl());
    // A swap of SDL's offscreen (EGL pbuffer) surface does not complete the frame: without
    // this, Mesa queues every frame's commands and the process grows by tens of MB a second.
    if (finish_each_) glFinish();
  }

  const Window& win_;
  const core::VehicleModel& model_;
  const bool finish_each_;
  std::thread thread_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  bool ready_ = false, stop_ = false;
  std::exception_ptr error_;
  std::optional<Picture> pending_;
  std::uint64_t posted_ = 0, drawn_ = 0;
  Figures figures_;
  // The drawing thread's own.
  double fps_ = 0.0;
  bool drawn_any_ = false;
  std::chrono::steady_clock::time_point last_drawn_{};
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
                       const Painter::Figures& pictures, const std::vector<double>& physics_ms,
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

}  // namespace

int run_drive(const sim::Scenario& scenario_in, const DriveOptions& opt) {
  const auto started = std::chrono::steady_clock::now();
  sim::Scenario scenario = scenario_in;
  scenario.stop.open_end = true;  // endless routes and no stop rule: the person ends the drive
  // The person's controls, and the automatic driver to hand them to.
  auto controls = std::make_shared<driver::HumanControls>();
  controls->autopilot = opt.autopilot;
  const std::string device = opt.script ? "script" : opt.input;
  sim::Scenario auto_spec = scenario;
  auto_spec.driver.type = "auto";
  sim::HandlingMaps maps;  // the autopilot's map, measured once for the drive
  sim::Session session(scenario, [&](const core::VehicleModel& m,
                                     const std::shared_ptr<const core::Route>& r) {
    auto a = sim::make_driver(auto_spec, m, r, maps);
    std::unique_ptr<driver::AutoDriver> autopilot(dynamic_cast<driver::AutoDriver*>(a.release()));
    return std::make_unique<driver::HumanDriver>(device, controls, std::move(autopilot));
  });
  // The session's driver is replaced by a copy on every restore: look it up at each use.
  const auto human = [&session]() -> const driver::HumanDriver& {
    return dynamic_cast<const driver::HumanDriver&>(session.driver());
  };
  const core::VehicleModel& model = session.model();

  Ghost ghost;
  if (!opt.ghost.empty()) {
    std::string why;
    if (!ghost.load(opt.ghost / "timeseries.csv", why)) {
      // The CSV reader's diagnostics are whole "error: ..." lines already.
      if (why.rfind("error: ", 0) != 0) why = "error: " + why + "\n";
      std::fprintf(stderr,
                   "%s  hint: --ghost names the folder of an earlier run or drive (its "
                   "timeseries.csv); got %s\n",
                   why.c_str(), opt.ghost.c_str());
      return 2;
    }
  }

  // Bad device names and input maps are refused before any window opens.
  input::DeviceOptions dev_opt;
  dev_opt.kind = input::parse_device_kind(opt.input);
  if (!opt.input_map.empty()) dev_opt.wheel_map = input::load_input_map(opt.input_map);
  std::unique_ptr<Window> win;
  try {
    win =
        std::make_unique<Window>(opt.width, opt.height, "iwdsim drive — " + scenario.vehicle.name);
  } catch (const Window::Unavailable& e) {
    std::fprintf(stderr,
                 "error: %s\n  hint: `iwdsim drive` needs a display with OpenGL 3.3 (set DISPLAY, "
                 "or SDL_VIDEODRIVER=offscreen for a headless EGL display); `iwdsim run` runs the "
                 "same scenario in batch without a window\n",
                 e.what());
    return 2;
  }

  io::ResultDir result(opt.out);  // built aside, swapped in at the end (as `iwdsim run` does)
  std::unique_ptr<io::TimeseriesRecorder> recorder;
  if (scenario.output.rate_hz > 0) {
    recorder = std::make_unique<io::TimeseriesRecorder>(
        result.path() / "timeseries.csv", model, session.driver(),
        std::max(1L, std::lround(1.0 / (scenario.output.rate_hz * scenario.solver.frame_s))));
    session.add_observer(*recorder);
  }
  io::InputsRecorder inputs(result.path() / "inputs.csv");
  session.add_observer(inputs);

  const char* video_driver = SDL_GetCurrentVideoDriver();
  const bool offscreen = video_driver && std::string_view(video_driver) == "offscreen";
  Painter painter(*win, model, *scenario.route, road_look(scenario), offscreen);
  road::RouteGeometry plan(*scenario.route);  // the physics thread's own, for projections

  sim::SteadyClock steady;
  sim::FakeClock fake;
  sim::Clock& clock = opt.fake_clock ? static_cast<sim::Clock&>(fake) : steady;
  sim::PacerSettings ps;
  ps.frame_s = scenario.solver.frame_s;
  sim::RealtimePacer pacer(clock, ps);

  // A virtual device moved by a fixed script: steering weaving slowly about the centre, the
  // accelerator at 0.6 then 0.4, a touch of the brake (for tests of the whole input path).
  std::optional<input::VirtualDevice> vdev;
  if (opt.virtual_device == "wheel") vdev = input::VirtualDevice::wheel();
  if (opt.virtual_device == "gamepad") vdev = input::VirtualDevice::gamepad();
  const auto move_virtual = [&](double t) {
    const auto raw = [](double share) {  // share of an axis's travel → raw value
      return static_cast<Sint16>(std::lround(-32768.0 + std::clamp(share, 0.0, 1.0) * 65535.0));
    };
    const double steer = 0.08 * std::sin(0.35 * t);  // share of full right lock, ±
    const double throttle = t < 20.0 ? 0.6 : 0.4, brake = t > 25.0 && t < 27.0 ? 0.3 : 0.0;
    if (opt.virtual_device == "wheel") {
      vdev->set_axis(0, raw(0.5 + 0.5 * steer));
      vdev->set_axis(1, raw(brake > 0 ? 0.0 : throttle));
      vdev->set_axis(2, raw(brake));
    } else {
      vdev->set_axis(SDL_CONTROLLER_AXIS_LEFTX, raw(0.5 + 0.5 * steer));
      vdev->set_trigger(SDL_CONTROLLER_AXIS_TRIGGERRIGHT,
                        static_cast<int>(std::lround((brake > 0 ? 0.0 : throttle) * 32767)));
      vdev->set_trigger(SDL_CONTROLLER_AXIS_TRIGGERLEFT,
                        static_cast<int>(std::lround(brake * 32767)));
    }
    SDL_JoystickUpdate();
  };
  if (vdev) move_virtual(0.0);
  input::DeviceManager devices(dev_opt);
  const input::PedalMap pedals;
  const double steer_max = input::steering_wheel_range_rad(model.steering());
  CameraMode camera = opt.camera;
  std::deque<sim::Session::Snapshot> history;  // one a second, the last 20 s
  const sim::Session::Snapshot start = session.snapshot();
  double next_snapshot_s = 1.0;
  std::vector<double> spin(model.wheels().size(), 0.0);
  double last_render_t = 0.0, route_s = 0.0, physics_s = 0.0;
  long physics_frames = 0;
  std::vector<DriveOptions::Shot> shots = opt.screenshots;
  std::string message;
  double message_until = 0.0;
  std::vector<double> physics_ms;  // wall time of each physics frame [ms]
  const auto loop_started = std::chrono::steady_clock::now();
  // Route plan for the map: the first 5 km (or the whole route).
  std::vector<float> map_x, map_y;
  {
    road::RouteGeometry g(*scenario.route);
    const double len = std::min(
        std::isfinite(scenario.route->length_m()) ? scenario.route->length_m() : 5000.0, 5000.0);
    for (double s = 0; s <= len; s += 10.0) {
      const auto p = g.at(s);
      map_x.push_back(static_cast<float>(p.x_m));
      map_y.push_back(static_cast<float>(p.y_m));
    }
  }
  const auto say = [&](const std::string& m) {
    message = m;
    message_until = clock.now_s() + 2.0;
  };

  // What the next picture shows, from the session's present state.
  const auto make_picture = [&]() -> Picture {
    const core::StateView y = session.state();
    const auto pr = plan.project(y.x_m(), y.y_m(), route_s > 0 ? route_s : y.distance_m(), 30.0);
    route_s = pr.s_m;
    const road::PlanPoint c = plan.at(route_s);
    const core::RoadPoint rp = scenario.route->at(route_s);
    Picture pic;
    pic.route_s_m = route_s;
    VehiclePose& pose = pic.pose;
    pose.position = {y.x_m(), y.y_m(), c.z_m};
    pose.yaw_rad = y.yaw_rad();
    pose.pitch_rad = std::atan(rp.grade);
    const core::Outputs& out = session.outputs();
    const double dt_sim = session.time_s() - last_render_t;
    last_render_t = session.time_s();
    for (std::size_t i = 0; i < spin.size(); ++i) {
      spin[i] = std::fmod(spin[i] + y.wheel_omega_radps(static_cast<int>(i)) * dt_sim, 2 * M_PI);
      pose.wheel_steer_rad.push_back(out.wheel[i].steer_rad);
      pose.wheel_spin_rad.push_back(spin[i]);
    }
    {
      double gx, gy, gyaw, gs;
      if (ghost.at(session.time_s(), gx, gy, gyaw, gs)) {
        VehiclePose& g = pic.ghost.emplace();
        g.position = {gx, gy, plan.at(gs).z_m};
        g.yaw_rad = gyaw;
        g.pitch_rad = std::atan(scenario.route->at(gs).grade);
      }
    }
    pic.camera = camera;
    for (auto it = shots.begin(); it != shots.end(); ++it)
      if (session.time_s() >= it->t_s - 1e-9) {
        pic.shot = it->file;
        pic.camera = it->camera;
        shots.erase(it);
        break;
      }
    // Dashboard.
    DashboardData& dash = pic.dash;
    dash.map_x = map_x;
    dash.map_y = map_y;
    dash.time_s = session.time_s();
    dash.speed_kmh = core::mps_to_kmh(y.speed_mps());
    dash.max_speed_kmh = 10.0 * std::ceil(core::mps_to_kmh(model.def().motor.max_speed_radps /
                                                           model.def().gear.ratio *
                                                           model.def().tyre.rolling_radius_m) /
                                          10.0);
    dash.average_kmh = core::mps_to_kmh(session.statistics().running_average_mps());
    dash.distance_m = y.distance_m();
    dash.remaining_m = std::isfinite(scenario.route->length_m())
                           ? std::max(0.0, scenario.route->length_m() - route_s)
                           : -1.0;
    dash.motors.clear();
    for (std::size_t i = 0; i < model.wheels().size(); ++i) {
      const auto& wi = model.wheels()[i];
      if (wi.motor < 0) continue;
      const auto& wo = out.wheel[i];
      DashboardData::Motor m;
      m.name = wi.name;
      m.torque_nm = wo.motor_torque_nm;
      m.limit_nm = core::motor_torque_limit_nm(model.def().motor, wo.motor_speed_radps);
      m.power_kw = wo.motor_torque_nm * wo.motor_speed_radps / 1e3;
      m.rpm = core::radps_to_rpm(wo.motor_speed_radps);
      m.h = wo.h;
      m.h_commanded = session.last_input().h;
      m.mu = wo.mu;
      m.use = wo.fz_n > 0 ? std::hypot(wo.fx_n, wo.fy_n) / (wo.mu * wo.fz_n) : 0.0;
      dash.motors.push_back(m);
    }
    dash.cooling = y.has_cooling();
    if (dash.cooling) {
      dash.t1_c = core::k_to_c(y.pipe_to_motors_k());
      dash.t3_c = core::k_to_c(y.pipe_to_radiator_k());
      dash.t4_c = core::k_to_c(y.radiator_k());
      dash.t2_c.clear();
      for (int k = 0; k < y.n_motors(); ++k) dash.t2_c.push_back(core::k_to_c(y.motor_outlet_k(k)));
      dash.ambient_c = scenario.environment.ambient_c;
      dash.limit_c = session.statistics().config().target_outlet_c;
    }
    dash.kwh_per_km = y.distance_m() > 1.0
                          ? (y.energy_j(core::kEMotorElec) / 3.6e6) / (y.distance_m() / 1e3)
                          : 0.0;
    dash.vehicle_x = static_cast<float>(y.x_m());
    dash.vehicle_y = static_cast<float>(y.y_m());
    dash.vehicle_yaw = static_cast<float>(y.yaw_rad());
    dash.ahead_k.clear();
    dash.ahead_grade.clear();
    for (double s = route_s; s < route_s + 300.0; s += 10.0) {
      const core::RoadPoint a = scenario.route->at(s);
      dash.ahead_k.push_back(static_cast<float>(a.curvature_per_m));
      dash.ahead_grade.push_back(static_cast<float>(a.grade));
    }
    dash.h = session.last_input().h;
    dash.brake = session.last_input().brake;
    dash.steer_wheel_rad = session.last_input().steer_wheel_rad;
    dash.steer_max_rad = steer_max;
    // What the person feels: the tyres' torque on the steering wheel (an output only).
    dash.hide_wall_time = opt.hide_wall_time;
    dash.steering_torque_nm = core::steering_torque_nm(model.def().steering_feel, model,
                                                       session.last_input().steer_wheel_rad, out);
    dash.physics_us_per_frame =
        physics_frames ? 1e6 * physics_s / static_cast<double>(physics_frames) : 0.0;
    const double now = clock.now_s();
    dash.time_scale = pacer.time_scale();
    dash.late_frames = static_cast<long>(pacer.stats().late_frames);
    dash.frames = static_cast<long>(pacer.stats().frames);
    dash.paused = pacer.paused();
    dash.autopilot = human().autopilot_active();
    dash.camera = camera_name(pic.camera);
    dash.device = devices.active_name();
    dash.message = now < message_until ? message : "";
    return pic;
  };

  bool quit = false;
  // The actions of the keyboard's keys and the devices' buttons (docs/drive.md, Keys).
  const auto act = [&](const input::Controls& c) {
    using input::Action;
    if (c.was_pressed(Action::kQuit)) quit = true;
    if (c.was_pressed(Action::kPause)) pacer.set_paused(!pacer.paused());
    if (c.was_pressed(Action::kCamera))
      camera = static_cast<CameraMode>((static_cast<int>(camera) + 1) % 3);
    if (c.was_pressed(Action::kAutopilot) && human().has_autopilot()) {
      controls->autopilot = !controls->autopilot;
      if (!controls->autopilot) devices.seed(session.last_input(), pedals, steer_max);
      say(controls->autopilot ? "autopilot on" : "you have the controls");
    }
    if (c.was_pressed(Action::kRewind)) {
      const double target = session.time_s() - 10.0;
      // Back to the latest snapshot at least 10 s ago; the oldest one kept is as far as it goes.
      while (history.size() > 1 && history.back().simulator.t_s > target + 1e-9) history.pop_back();
      const bool to_start = history.empty() || history.back().simulator.t_s > target + 1e-9;
      if (to_start && !history.empty() && history.front().simulator.t_s > 1.0 + 1e-9)
        session.restore(history.front());  // the start is no longer within reach
      else
        session.restore(to_start ? start : history.back());
      route_s = 0.0;  // project afresh from the restored distance
      next_snapshot_s = std::floor(session.time_s() + 1e-9) + 1.0;
      pacer.resync();
      say(fmt::format("rewound to {:.0f} s", session.time_s()));
    }
    if (c.was_pressed(Action::kRestart)) {
      history.clear();
      session.restore(start);
      route_s = 0.0;
      next_snapshot_s = 1.0;
      pacer.resync();
      say("restarted");
    }
  };
  // The first picture builds the shaders and fonts (about 0.1 s on llvmpipe): the schedule
  // starts once it is on the screen, so that the drive does not begin with late frames.
  painter.post(make_picture(), true);
  pacer.resync();
  while (!quit && io::interrupt_signal() == 0) {
    SDL_Event ev;
    while (SDL_PollEvent(&ev)) {
      devices.handle_event(ev);
      if (ev.type == SDL_QUIT) quit = true;
      if (ev.type == SDL_KEYDOWN && !ev.key.repeat) {
        const SDL_Keycode k = ev.key.keysym.sym;
        if (k == SDLK_q) quit = true;
        if (k >= SDLK_1 && k <= SDLK_5) {
          const double scales[] = {0.25, 0.5, 1.0, 2.0, 4.0};
          pacer.set_time_scale(scales[k - SDLK_1]);
          say(fmt::format("time x{:g}", scales[k - SDLK_1]));
        }
      }
    }
    for (const input::Notice& n : devices.take_notices()) say(n.text);
    if (pacer.paused()) act(devices.sample(0.0));  // the buttons still work while paused
    if (quit) break;
    switch (pacer.next()) {
      case sim::RealtimePacer::Action::kStep: {
        if (session.done()) {
          quit = true;
          break;
        }
        const double dt = scenario.solver.frame_s;
        if (vdev) move_virtual(session.time_s());
        const input::Controls c = devices.sample(dt);
        act(c);
        if (quit) break;
        controls->input = opt.script ? opt.script(session.time_s())
                                     : input::to_driver_input(c, pedals, steer_max);
        const auto w0 = std::chrono::steady_clock::now();
        try {
          session.step();
        } catch (const core::NumericalError& e) {
          // Keep what reproduces the failure: the inputs so far (a replay of inputs.csv).
          recorder.reset();  // no half timeseries.csv
          inputs.commit();
          result.commit(io::run_id("drive", scenario), "drive");
          std::fprintf(stderr,
                       "error: numerical failure at t = %.6f s: %s\n  %s/inputs.csv holds the "
                       "inputs up to here; replay it with `iwdsim run` to see the failure again\n",
                       e.t_s, e.what(), opt.out.c_str());
          return 3;
        }
        // Force feedback: what the tyres put on the steering wheel, every frame.
        (opt.force_feedback ? *opt.force_feedback : devices.force_feedback())
            .set_torque(core::steering_torque_nm(model.def().steering_feel, model,
                                                 session.last_input().steer_wheel_rad,
                                                 session.outputs()));
        const double step_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        physics_s += step_s;
        if (!opt.stats.empty()) physics_ms.push_back(1e3 * step_s);
        ++physics_frames;
        io::checkpoint("simulation");  // SIGINT, SIGTERM: the previous result stays
        pacer.frame_done();
        if (session.time_s() >= next_snapshot_s - 1e-9) {
          history.push_back(session.snapshot());
          if (history.size() > 20) history.pop_front();
          next_snapshot_s += 1.0;
        }
        if (opt.quit_at_s >= 0 && session.time_s() >= opt.quit_at_s - 1e-9) quit = true;
        break;
      }
      case sim::RealtimePacer::Action::kRender: {
        Picture pic = make_picture();
        const bool wait = opt.fake_clock || !pic.shot.empty();
        painter.post(std::move(pic), wait);
        pacer.render_done();
        break;
      }
      case sim::RealtimePacer::Action::kIdle:
        break;
    }
  }

  painter.finish();
  io::throw_if_interrupted();  // SIGINT, SIGTERM: the previous result stays
  if (!opt.stats.empty()) {
    const Painter::Figures pictures = painter.figures();
    const double first_s =
        pictures.render_ms.empty()
            ? -1.0
            : std::chrono::duration<double>(pictures.first_shown - started).count();
    write_drive_stats(
        opt.stats, pacer.stats(), pictures, physics_ms, first_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_started).count());
  }
  // The run's files, as `iwdsim run` writes them, and inputs.csv; the summary names the device
  // that drove at the end (the keyboard if the requested one was missing or unplugged).
  if (!opt.script) controls->device = devices.active_label();
  sim::RunResult r = session.finish();
  r.solver.wall_s = physics_s;
  if (recorder) recorder->commit();
  inputs.commit();
  io::write_run_outputs(session, r, result.path());
  report::write_report(result.path());
  result.commit(io::run_id("drive", scenario), "drive");
  std::printf("iwdsim drive: %.1f s, %.1f m, average %.2f km/h; %lld late frames of %lld\n",
              r.duration_s, r.distance_m, core::mps_to_kmh(r.average_speed_mps()),
              static_cast<long long>(pacer.stats().late_frames),
              static_cast<long long>(pacer.stats().frames));
  std::printf(
      "  outputs        %s/ (summary.json, timeseries.csv, inputs.csv, route.csv, "
      "requirements.csv, report.html)\n",
      opt.out.c_str());
  std::fputs(sim::warning_lines(r.warnings).c_str(), stderr);  // the run's own checks
  return 0;
}

}  // namespace iwdsim::window
