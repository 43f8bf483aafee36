// The drive's painter (docs/drive.md, Real time): pictures of the latest state, drawn on a
// thread of their own.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/route.hpp"
#include "core/vehicle_model.hpp"
#include "window/dashboard.hpp"
#include "window/renderer.hpp"
#include "window/scene.hpp"
#include "window/window.hpp"

namespace iwdsim::window {

/// One picture: everything the drawing needs, copied from the session when the picture is
/// asked for, so that the physics goes on while it is drawn.
struct Picture {
  double route_s_m = 0.0;  ///< the vehicle's place along the route [m]
  VehiclePose pose;
  std::optional<VehiclePose> ghost;
  CameraMode camera = CameraMode::kDriver;
  std::filesystem::path shot;  ///< a PNG of this picture is written here (empty: none)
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
  /// `win`, `model` and `route` must outlive the painter.
  Painter(const Window& win, const core::VehicleModel& model, const core::Route& route,
          RoadLook look, bool finish_each);
  ~Painter() { stop(); }
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  /// Hands a picture over; with `wait`, returns once it is drawn (and its PNG written).
  /// Rethrows a failure of the drawing thread.
  void post(Picture p, bool wait);
  /// Draws what is still waiting, stops the thread and rethrows a failure of the drawing.
  void finish();

  /// What the drawing took (the --stats of docs/drive.md, Soak benchmark).
  struct Timing {
    std::vector<double> render_ms;  ///< wall time of each picture, drawing to swap [ms]
    std::chrono::steady_clock::time_point first_shown{};  ///< the first picture's swap
    std::int64_t replaced = 0;  ///< pictures replaced before they were drawn
  };
  Timing timing() const;

 private:
  void stop();
  void run(const core::Route& route, RoadLook look);
  void draw(Picture& p, Renderer& renderer, RoadScene& road);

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
  Timing timing_;
  // The drawing thread's own.
  double fps_ = 0.0;
  bool drawn_any_ = false;
  std::chrono::steady_clock::time_point last_drawn_{};
};

}  // namespace iwdsim::window
