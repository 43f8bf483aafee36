// The window's 3D view and dashboard, drawn headless (SDL's offscreen EGL driver, llvmpipe)
// from a fixed state: the road appears where the camera projection of the centre line says,
// the sky lies above the horizon, and the speed dial's needle points at the state's speed.
#include <gtest/gtest.h>

#include <SDL.h>
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>

#include <cstdlib>
#include <memory>

#include "core/units.hpp"
#include "core/vehicle_params.hpp"
#include "io/diagnostics.hpp"
#include "io/road_file.hpp"
#include "road/statistical_route.hpp"
#include "window/dashboard.hpp"
#include "window/leak_check.hpp"
#include "window/png.hpp"
#include "window/renderer.hpp"

using namespace iwdsim;

namespace {

constexpr int kW = 960, kH = 540;

struct GlContext {
  SDL_Window* win = nullptr;
  SDL_GLContext ctx = nullptr;
  GlContext() {
    setenv("SDL_VIDEODRIVER", "offscreen", 0);
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    win = SDL_CreateWindow("test", 0, 0, kW, kH, SDL_WINDOW_OPENGL | SDL_WINDOW_HIDDEN);
    if (win) ctx = SDL_GL_CreateContext(win);
    if (ctx) SDL_GL_MakeCurrent(win, ctx);
  }
  ~GlContext() {
    window::pin_loaded_libraries_for_leak_check();  // before SDL unloads the GL driver
    if (ctx) SDL_GL_DeleteContext(ctx);
    if (win) SDL_DestroyWindow(win);
    SDL_Quit();
  }
};

struct Rgb {
  int r, g, b;
};
Rgb pixel(const std::vector<unsigned char>& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 3;
  return {img[i], img[i + 1], img[i + 2]};
}

std::shared_ptr<const core::Route> soil_route() {
  io::Diagnostics diag;
  const road::RoadDef def = io::load_road("soil-compacted", ".", diag);
  return road::make_statistical_route(def, 1, 2000.0);
}

}  // namespace

TEST(View, RoadWhereTheCentreLineProjectsSkyAboveTheHorizon) {
  GlContext gl;
  ASSERT_TRUE(gl.ctx) << "no OpenGL 3.3 core context: " << SDL_GetError();
  const core::VehicleModel model(core::paper_8x8(), {});
  const auto route = soil_route();
  window::RoadLook look;
  look.surface = "soil";
  window::RoadScene road(*route, look);
  const double s0 = 300.0;
  const bool changed = road.update(s0);
  const road::PlanPoint c = road.centre(s0);
  window::VehiclePose pose;
  pose.position = {c.x_m, c.y_m, c.z_m};
  pose.yaw_rad = c.heading_rad;
  pose.pitch_rad = std::atan(route->at(s0).grade);
  window::Renderer renderer(model);
  const window::Camera cam = window::make_camera(window::CameraMode::kDriver, pose, model, kW, kH);
  renderer.draw(cam, road, changed, pose, nullptr, false, kW, kH);
  const auto img = window::Renderer::read_pixels(kW, kH);
  window::write_png(std::string(IWDSIM_BINARY_DIR) + "/test-out/window/view-driver.png", kW, kH,
                    img);
  // Along the centre line 15 to 120 m ahead: soil (red over blue, not green as the grass).
  int checked = 0, road_px = 0;
  for (double s = s0 + 15.0; s <= s0 + 120.0; s += 5.0) {
    const road::PlanPoint p = road.centre(s);
    glm::vec2 px;
    if (!cam.project({p.x_m, p.y_m, p.z_m}, kW, kH, px)) continue;
    if (px.x < 2 || px.x >= kW - 2 || px.y < 2 || px.y >= kH - 2) continue;
    const Rgb q = pixel(img, static_cast<int>(px.x), static_cast<int>(px.y));
    ++checked;
    if (q.r > q.b + 15 && q.r >= q.g)
      ++road_px;
    else
      ADD_FAILURE() << "s " << s << " m at pixel (" << px.x << ", " << px.y << "): " << q.r << ","
                    << q.g << "," << q.b;
  }
  EXPECT_GE(checked, 15);
  EXPECT_EQ(road_px, checked);
  // Sky: the top rows are blue, brighter in blue than in red.
  for (int x = 10; x < kW; x += 100) {
    const Rgb q = pixel(img, x, 5);
    EXPECT_GT(q.b, q.r + 30) << "x " << x;
  }
  // The horizon of a level camera is near mid-height: above it sky, some rows below it ground.
  glm::vec2 far_px;
  ASSERT_TRUE(cam.project(cam.eye + glm::dvec3(3000.0 * std::cos(c.heading_rad + 0.5),
                                               3000.0 * std::sin(c.heading_rad + 0.5), 0.0),
                          kW, kH, far_px));
  const int hx = static_cast<int>(far_px.x), hy = static_cast<int>(far_px.y);
  ASSERT_GT(hy, 40);
  ASSERT_LT(hy, kH - 40);
  const Rgb above = pixel(img, hx, hy - 30), below = pixel(img, hx, hy + 40);
  EXPECT_GT(above.b, above.g) << "sky above the horizon";
  EXPECT_GT(below.g, below.b) << "ground below the horizon";
}

TEST(View, SpeedDialNeedlePointsAtTheSpeed) {
  GlContext gl;
  ASSERT_TRUE(gl.ctx) << SDL_GetError();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui_ImplSDL2_InitForOpenGL(gl.win, gl.ctx);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  for (const double kmh : {23.0, 61.0}) {
    window::DashboardData d;
    d.live.speed_mps = core::kmh_to_mps(kmh);
    d.dial_max_kmh = 100;
    glViewport(0, 0, kW, kH);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::GetIO().DisplaySize = ImVec2(kW, kH);
    ImGui::NewFrame();
    window::draw_dashboard(d, kW, kH);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const auto img = window::Renderer::read_pixels(kW, kH);
    const window::DialGeometry g = window::speed_dial_geometry(kW, kH);
    // Red needle pixels along the speed's angle, none along an angle 40 km/h away.
    const auto red_along = [&](double v) {
      const float a = g.angle_of(v, d.dial_max_kmh);
      int red = 0;
      for (float f = 0.3f; f < 0.85f; f += 0.05f) {
        const Rgb q = pixel(img, static_cast<int>(g.cx + f * g.radius * std::cos(a)),
                            static_cast<int>(g.cy - f * g.radius * std::sin(a)));
        red += q.r > 180 && q.g < 100 && q.b < 100;
      }
      return red;
    };
    EXPECT_GE(red_along(kmh), 9) << kmh << " km/h";
    EXPECT_EQ(red_along(kmh + 40.0), 0) << kmh << " km/h";
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
}
