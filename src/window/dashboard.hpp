// The dashboard (docs/drive.md): instruments drawn with Dear ImGui's draw lists over the 3D
// view — speed dial, distance, running average, motor torque bars against the envelope,
// coolant temperatures against their limit, energy per km, friction and slip limiter per wheel,
// a route map, the road ahead, and the simulator's own timing.
#pragma once

#include <string>
#include <vector>

namespace iwdsim::window {

/// Everything the dashboard shows, filled once per drawn frame.
struct DashboardData {
  double speed_kmh = 0, max_speed_kmh = 120, average_kmh = 0;
  double distance_m = 0, remaining_m = -1;  ///< remaining < 0: endless route
  double time_s = 0;
  struct Motor {
    std::string name;
    double torque_nm = 0, limit_nm = 1, power_kw = 0, rpm = 0;
    double h = 0, h_commanded = 0;  ///< after and before the slip limiter
    double mu = 0, use = 0;         ///< friction under the wheel and the share used
  };
  std::vector<Motor> motors;
  bool cooling = false;
  double t1_c = 0, t3_c = 0, t4_c = 0, limit_c = 65, ambient_c = 40;
  std::vector<double> t2_c;
  double kwh_per_km = 0;
  std::vector<float> map_x, map_y;  ///< route plan view [m]
  float vehicle_x = 0, vehicle_y = 0, vehicle_yaw = 0;
  std::vector<float> ahead_k, ahead_grade;  ///< curvature [1/m] and grade [-] every 10 m ahead
  double h = 0, brake = 0, steer_wheel_rad = 0, steer_max_rad = 1, steering_torque_nm = 0;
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
