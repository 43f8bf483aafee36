// The drive's window (window/window.hpp).
#include "window/window.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <string_view>

#include "input/devices.hpp"
#include "window/leak_check.hpp"

namespace iwdsim::window {

namespace {

bool is_offscreen(const char* video_driver) {
  return video_driver && std::string_view(video_driver) == "offscreen";
}

}  // namespace

Window::Sdl::~Sdl() {
  if (!on) return;
  pin_loaded_libraries_for_leak_check();  // before SDL unloads the GL driver
  SDL_Quit();
}

void Window::DestroyWindow::operator()(SDL_Window* w) const {
  pin_loaded_libraries_for_leak_check();  // before SDL unloads the GL driver
  SDL_DestroyWindow(w);
}

Window::Window(int width, int height, const std::string& title) {
  input::set_sdl_input_hints();
  // SDL_Quit from here on, even after a failed SDL_Init: it quits what SDL_Init did start.
  sdl_.on = true;
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS | SDL_INIT_TIMER | SDL_INIT_JOYSTICK |
               SDL_INIT_GAMECONTROLLER) != 0)
    throw Unavailable(fmt::format("no display for the window ({})", SDL_GetError()));
  // With SDL_VIDEODRIVER set (even to a list) SDL tries only the drivers it names; unset or
  // empty, it tries them all and ends at the offscreen one when no display answers.
  const char* asked = SDL_GetHint(SDL_HINT_VIDEODRIVER);
  if ((!asked || !*asked) && offscreen())
    throw Unavailable(
        "no display for the window (no X or Wayland display answers: DISPLAY and "
        "WAYLAND_DISPLAY are unset or unreachable; SDL offered only its offscreen driver, which "
        "has no window and no keyboard)");
  SDL_InitSubSystem(SDL_INIT_HAPTIC);  // force feedback where there is any
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  win_.reset(SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                              height, SDL_WINDOW_OPENGL | SDL_WINDOW_SHOWN));
  if (!win_) throw Unavailable(fmt::format("cannot open a window ({})", SDL_GetError()));
  ctx_.reset(SDL_GL_CreateContext(win_.get()));
  if (!ctx_)
    throw Unavailable(
        fmt::format("no OpenGL 3.3 core context on this display ({}); the window needs OpenGL 3.3",
                    SDL_GetError()));
  if (epoxy_gl_version() < 33)
    throw Unavailable(fmt::format("OpenGL {}.{} on this display; the window needs 3.3",
                                  epoxy_gl_version() / 10, epoxy_gl_version() % 10));
  SDL_GL_MakeCurrent(win_.get(), ctx_.get());
  SDL_GL_SetSwapInterval(0);                // the pacer paces; no vsync headless anyway
  SDL_GL_MakeCurrent(win_.get(), nullptr);  // the context belongs to the painter's thread
}

bool Window::offscreen() const {
  return is_offscreen(SDL_GetCurrentVideoDriver());
}

}  // namespace iwdsim::window
