// The dashboard (docs/drive.md): instruments drawn with Dear ImGui's draw lists over the 3D
// view — speed dial, distance, running average, motor torque bars against the envelope,
// coolant temperatures against their limit, energy per km, friction and slip limiter per wheel,
// a route map, the road ahead, and the simulator's own timing.
#pragma once

#include <string>
#include <vector>

#include "sim/live_figures.hpp"

namespace iwdsim::window {

/// Everything the dashboard shows, filled once per drawn frame: the run's live figures as sim
/// computed them, and what only the window knows (the route ahead, the view, its timing).
struct DashboardData {
  sim::LiveFigures live;                    ///< the session's figures (sim/live_figures.hpp)
  double dial_max_kmh = 120;                ///< the speed dial's full scale [km/h]
  double remaining_m = -1;                  ///< to the route's end [m]; < 0: endless route
  std::vector<float> map_x, map_y;          ///< the route's plan view (x, y every 10 m) [m]
  std::vector<float> ahead_k, ahead_grade;  ///< curvature [1/m] and grade [-] every 10 m ahead
  // The simulator itself.
  double physics_us_per_frame = 0, render_fps = 0, time_scale = 1;
  long late_frames = 0, frames = 0;
  bool paused = false, autopilot = false;
  std::string camera, device, message;
  /// Leave out what depends on the wall clock (physics time per frame, drawing rate, late
  /// frames), so that a picture of a fixed state is the same on every run (the golden images of
  /// tests/window/test_golden.cpp).
  bool hide_wall_time = false;
};

/// Draws the dashboard into the current ImGui frame of a width × height window.
void draw_dashboard(const DashboardData& d, int width, int height);

/// Geometry of the speed dial, so tests can find its needle: centre, radius and the angle of a
/// speed (screen radians, 0 = right, counter-clockwise positive with y up).
struct DialGeometry {
  float cx, cy, radius;
  float angle_of(double kmh, double max_kmh) const;
};
DialGeometry speed_dial_geometry(int width, int height);

}  // namespace iwdsim::window
