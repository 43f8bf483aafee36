// The 3D view (docs/drive.md): sky and horizon, terrain, the road, the vehicle and a ghost,
// seen from the driver's eye, a chase camera or from above. OpenGL 3.3 core.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"
#include "window/gl_util.hpp"
#include "window/scene.hpp"

namespace iwdsim::window {

enum class CameraMode { kDriver, kChase, kTop };
const char* camera_name(CameraMode m);

/// Where the vehicle is and what its wheels do, for drawing.
struct VehiclePose {
  glm::dvec3 position{0.0};               ///< centre of mass on the ground, world frame [m]
  double yaw_rad = 0.0, pitch_rad = 0.0;  ///< heading; nose up on a climb
  double roll_rad = 0.0;                  ///< about the heading, left side up for > 0
  std::vector<double> wheel_steer_rad, wheel_spin_rad;
};

/// A camera: eye, view and projection (eye-relative: the eye is at the origin of the view).
struct Camera {
  glm::dvec3 eye{0.0};
  glm::mat4 view{1.0f}, proj{1.0f};
  /// Pixel position (x right, y down) of world point `p` in a width × height viewport; false
  /// when the point is behind the camera.
  bool project(const glm::dvec3& p, int width, int height, glm::vec2& px) const;
};

/// The camera `mode` for the vehicle at `v`; the driver's eye from the vehicle's `cab`.
Camera make_camera(CameraMode mode, const VehiclePose& v, const core::VehicleModel& model,
                   int width, int height);

class Renderer {
 public:
  /// Needs a current OpenGL 3.3 core context; throws std::runtime_error when shaders fail.
  Renderer(const core::VehicleModel& model);
  ~Renderer();

  /// Draws the frame into the current framebuffer (width × height pixels).
  void draw(const Camera& cam, RoadScene& road, bool road_changed, const VehiclePose& vehicle,
            const VehiclePose* ghost, bool draw_vehicle, int width, int height);

  /// RGB pixels of the current framebuffer, top row first.
  static std::vector<unsigned char> read_pixels(int width, int height);

 private:
  void draw_vehicle_(const Camera& cam, const VehiclePose& v, float alpha);
  Program scene_, sky_;
  Mesh road_, ground_, body_, wheel_;
  GLuint sky_vao_ = 0;
  const core::VehicleModel& model_;
  glm::dvec3 road_origin_{0.0};
};

}  // namespace iwdsim::window
