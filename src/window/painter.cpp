// The drive's painter (window/painter.hpp).
#include "window/painter.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "window/png.hpp"

namespace iwdsim::window {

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

}  // namespace

Painter::Painter(const Window& win, const core::VehicleModel& model, const core::Route& route,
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

void Painter::post(Picture p, bool wait) {
  std::unique_lock lk(m_);
  if (error_) std::rethrow_exception(error_);
  if (pending_) ++timing_.replaced;
  pending_ = std::move(p);
  const std::uint64_t ticket = ++posted_;
  cv_.notify_all();
  if (!wait) return;
  cv_.wait(lk, [&] { return drawn_ >= ticket || error_; });
  if (error_) std::rethrow_exception(error_);
}

void Painter::finish() {
  stop();
  std::lock_guard lk(m_);
  if (error_) std::rethrow_exception(error_);
}

Painter::Timing Painter::timing() const {
  std::lock_guard lk(m_);
  return timing_;
}

void Painter::stop() {
  {
    std::lock_guard lk(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Painter::run(const core::Route& route, RoadLook look) {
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
        if (timing_.render_ms.empty()) timing_.first_shown = t1;
        timing_.render_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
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

void Painter::draw(Picture& p, Renderer& renderer, RoadScene& road) {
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

}  // namespace iwdsim::window
