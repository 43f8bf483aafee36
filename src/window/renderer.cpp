// The 3D view (docs/drive.md).
#include "window/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace iwdsim::window {

namespace {

const char* kSceneVert = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
layout(location = 2) in vec3 a_col;
layout(location = 3) in float a_wet;
uniform mat4 u_model;
uniform mat4 u_viewproj;
uniform vec3 u_eye_mod;  // the eye's world position modulo 1024 m (for procedural texture)
out vec3 v_nrm;
out vec3 v_col;
out float v_wet;
out vec3 v_rel;
out vec3 v_tex;
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  v_rel = p.xyz;
  v_tex = p.xyz + u_eye_mod;
  v_nrm = mat3(u_model) * a_nrm;
  v_col = a_col;
  v_wet = a_wet;
  gl_Position = u_viewproj * p;
}
)";

const char* kSceneFrag = R"(#version 330 core
in vec3 v_nrm;
in vec3 v_col;
in float v_wet;
in vec3 v_rel;
in vec3 v_tex;
uniform vec3 u_sun;
uniform vec3 u_fog;
uniform float u_alpha;
uniform float u_texture;  // 1: grain on the ground and the road, 0: none (vehicle)
out vec4 o_col;
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }
float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}
void main() {
  vec3 n = normalize(v_nrm);
  vec3 to_eye = normalize(-v_rel);
  if (dot(n, to_eye) < 0.0) n = -n;
  float grain = u_texture * (0.75 * noise(v_tex.xy * 1.7) + 0.25 * noise(v_tex.xy * 0.13) - 0.5);
  vec3 base = v_col * (1.0 + 0.35 * grain);
  float diffuse = max(dot(n, u_sun), 0.0);
  vec3 c = base * (0.42 + 0.68 * diffuse);
  vec3 h = normalize(u_sun + to_eye);
  c += v_wet * 0.55 * pow(max(dot(n, h), 0.0), 40.0) * vec3(1.0, 0.97, 0.9);
  c += v_wet * 0.12 * pow(1.0 - max(dot(n, to_eye), 0.0), 4.0) * u_fog;  // reflected sky
  float d = length(v_rel);
  float fog = 1.0 - exp(-pow(d / 1400.0, 1.6));
  o_col = vec4(mix(c, u_fog, fog), u_alpha);
}
)";

const char* kSkyVert = R"(#version 330 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_ndc = p;
  gl_Position = vec4(p, 0.999, 1.0);
}
)";

const char* kSkyFrag = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inv_viewproj;
uniform vec3 u_fog;
out vec4 o_col;
void main() {
  vec4 far = u_inv_viewproj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w);
  float up = dir.z;
  vec3 zenith = vec3(0.30, 0.50, 0.82);
  vec3 ground = vec3(0.36, 0.46, 0.30);
  vec3 c = up >= 0.0 ? mix(u_fog, zenith, pow(clamp(up, 0.0, 1.0), 0.55))
                     : mix(u_fog, ground, clamp(-up * 12.0, 0.0, 1.0));
  o_col = vec4(c, 1.0);
}
)";

const glm::vec3 kFog(0.78f, 0.84f, 0.90f);

glm::dmat4 body_to_world(const VehiclePose& v) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), v.position);
  m = glm::rotate(m, v.yaw_rad, glm::dvec3(0, 0, 1));
  m = glm::rotate(m, -v.pitch_rad, glm::dvec3(0, 1, 0));
  if (v.roll_rad != 0.0) m = glm::rotate(m, v.roll_rad, glm::dvec3(1, 0, 0));
  return m;
}

}  // namespace

const char* camera_name(CameraMode m) {
  switch (m) {
    case CameraMode::kDriver:
      return "driver's eye";
    case CameraMode::kChase:
      return "chase";
    case CameraMode::kTop:
      return "top";
  }
  return "";
}

bool Camera::project(const glm::dvec3& p, int width, int height, glm::vec2& px) const {
  const glm::vec4 c = proj * view * glm::vec4(glm::vec3(p - eye), 1.0f);
  if (c.w <= 1e-6f) return false;
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  px = {(ndc.x * 0.5f + 0.5f) * static_cast<float>(width),
        (1.0f - (ndc.y * 0.5f + 0.5f)) * static_cast<float>(height)};
  return true;
}

Camera make_camera(CameraMode mode, const VehiclePose& v, const core::VehicleModel& model,
                   int width, int height) {
  const core::CabDef& eye = model.def().cab;
  Camera c;
  const glm::dmat4 b = body_to_world(v);
  const double aspect = static_cast<double>(width) / std::max(height, 1);
  double fovy = 55.0;
  glm::dvec3 target{0.0}, up{0, 0, 1};
  if (mode == CameraMode::kDriver) {
    double front = -1e9;
    for (const auto& w : model.wheels()) front = std::max(front, w.x_m);
    const double x = eye.eye_x_from_rear_m >= 0
                         ? eye.eye_x_from_rear_m - model.def().cg_x_from_rear_m
                         : front + 0.8;  // in the cab, ahead of the axle
    c.eye = glm::dvec3(b * glm::dvec4(x, eye.eye_y_m, eye.eye_height_m, 1.0));
    target = glm::dvec3(b * glm::dvec4(x + 30.0, eye.eye_y_m, eye.eye_height_m - 1.6, 1.0));
  } else if (mode == CameraMode::kChase) {
    c.eye = glm::dvec3(b * glm::dvec4(-22.0, 0.0, 8.0, 1.0));
    target = glm::dvec3(b * glm::dvec4(8.0, 0.0, 1.5, 1.0));
  } else {
    fovy = 50.0;
    c.eye = v.position + glm::dvec3(0, 0, 140.0);
    target = v.position;
    up = glm::dvec3(std::cos(v.yaw_rad), std::sin(v.yaw_rad), 0.0);  // heading up on screen
  }
  c.view = glm::mat4(glm::lookAt(glm::dvec3(0.0), target - c.eye, up));
  c.proj = glm::mat4(glm::perspective(glm::radians(fovy), aspect, 0.3, 4000.0));
  return c;
}

Renderer::Renderer(const core::VehicleModel& model)
    : scene_(kSceneVert, kSceneFrag), sky_(kSkyVert, kSkyFrag), model_(model) {
  glGenVertexArrays(1, &sky_vao_);
  const VehicleMeshes vm = vehicle_meshes(model);
  body_.upload(vm.body);
  wheel_.upload(vm.wheel);
  // Far terrain: a 6 km square under everything, moved with the eye.
  std::vector<Vertex> g;
  const float h = 3000.0f;
  const glm::vec3 c(0.35f, 0.47f, 0.26f);
  for (const auto& p : {glm::vec3(-h, -h, 0), glm::vec3(h, -h, 0), glm::vec3(h, h, 0),
                        glm::vec3(-h, -h, 0), glm::vec3(h, h, 0), glm::vec3(-h, h, 0)})
    g.push_back({p.x, p.y, p.z, 0, 0, 1, c.r, c.g, c.b, 0});
  ground_.upload(g);
}

Renderer::~Renderer() {
  if (sky_vao_) glDeleteVertexArrays(1, &sky_vao_);
}

void Renderer::draw(const Camera& cam, RoadScene& road, bool road_changed,
                    const VehiclePose& vehicle, const VehiclePose* ghost, bool draw_vehicle,
                    int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(kFog.r, kFog.g, kFog.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const glm::mat4 vp = cam.proj * cam.view;
  // Sky and horizon.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(sky_.id());
  glUniformMatrix4fv(sky_.uniform("u_inv_viewproj"), 1, GL_FALSE, glm::value_ptr(glm::inverse(vp)));
  glUniform3fv(sky_.uniform("u_fog"), 1, glm::value_ptr(kFog));
  glBindVertexArray(sky_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(scene_.id());
  glUniformMatrix4fv(scene_.uniform("u_viewproj"), 1, GL_FALSE, glm::value_ptr(vp));
  const glm::vec3 sun = glm::normalize(glm::vec3(0.45f, 0.25f, 0.85f));
  glUniform3fv(scene_.uniform("u_sun"), 1, glm::value_ptr(sun));
  glUniform3fv(scene_.uniform("u_fog"), 1, glm::value_ptr(kFog));
  const glm::dvec3 eye_mod = glm::mod(cam.eye, glm::dvec3(1024.0));
  glUniform3fv(scene_.uniform("u_eye_mod"), 1, glm::value_ptr(glm::vec3(eye_mod)));
  glUniform1f(scene_.uniform("u_alpha"), 1.0f);
  glUniform1f(scene_.uniform("u_texture"), 1.0f);
  const GLint u_model = scene_.uniform("u_model");
  // Terrain a little below the road where the vehicle is, following the eye.
  {
    const glm::dvec3 at(cam.eye.x, cam.eye.y, vehicle.position.z - 1.2);
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(at - cam.eye));
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(m));
    ground_.draw();
  }
  if (road_changed) {
    road_.upload(road.vertices());
    road_origin_ = road.origin();
  }
  {
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(road_origin_ - cam.eye));
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(m));
    road_.draw();
  }
  glUniform1f(scene_.uniform("u_texture"), 0.0f);
  if (draw_vehicle) draw_vehicle_(cam, vehicle, 1.0f);
  if (ghost) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    draw_vehicle_(cam, *ghost, 0.35f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glUseProgram(0);
}

void Renderer::draw_vehicle_(const Camera& cam, const VehiclePose& v, float alpha) {
  const GLint u_model = scene_.uniform("u_model");
  glUniform1f(scene_.uniform("u_alpha"), alpha);
  const glm::dmat4 rel = glm::translate(glm::dmat4(1.0), -cam.eye) * body_to_world(v);
  glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(glm::mat4(rel)));
  body_.draw();
  const double r = model_.def().tyre.rolling_radius_m;
  for (std::size_t i = 0; i < model_.wheels().size(); ++i) {
    const auto& w = model_.wheels()[i];
    glm::dmat4 m = glm::translate(rel, glm::dvec3(w.x_m, w.y_m, r));
    if (i < v.wheel_steer_rad.size()) m = glm::rotate(m, v.wheel_steer_rad[i], glm::dvec3(0, 0, 1));
    if (i < v.wheel_spin_rad.size()) m = glm::rotate(m, v.wheel_spin_rad[i], glm::dvec3(0, 1, 0));
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(glm::mat4(m)));
    wheel_.draw();
  }
  glUniform1f(scene_.uniform("u_alpha"), 1.0f);
}

std::vector<unsigned char> Renderer::read_pixels(int width, int height) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  // GL's first row is the bottom one.
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(rgb.begin() + static_cast<std::ptrdiff_t>(y * row),
                     rgb.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     rgb.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
  return rgb;
}

}  // namespace iwdsim::window
