// The drive's window (docs/drive.md): an SDL window with an OpenGL 3.3 core context.
#pragma once

#include <SDL.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace iwdsim::window {

/// The window and its OpenGL 3.3 core context (current on no thread until the painter takes
/// it); torn down in reverse order. Each part is released by its own member, so a constructor
/// that fails half-way (no display, no OpenGL 3.3) releases what it had made (context, window,
/// SDL) before the error leaves it.
class Window {
 public:
  /// No display (SDL finds no video driver, or only its offscreen one without being asked for
  /// it), no window, or an OpenGL below 3.3.
  struct Unavailable : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

  /// Starts SDL (video, events, timer, joysticks, game controllers; haptics where there are
  /// any) and opens a width × height window titled `title`. Throws Unavailable. SDL's offscreen
  /// driver (EGL without a display) is taken only when SDL_VIDEODRIVER names it: SDL falls back
  /// to it by itself without a display, and a drive there has no window and no keyboard.
  Window(int width, int height, const std::string& title);
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  SDL_Window* sdl() const { return win_.get(); }
  SDL_GLContext gl() const { return ctx_.get(); }
  /// The drawable's size [px].
  void size(int& width, int& height) const { SDL_GL_GetDrawableSize(win_.get(), &width, &height); }
  /// True on SDL's offscreen driver (its surface needs each picture finished, Painter).
  bool offscreen() const;

 private:
  struct Sdl {  // SDL_Quit when on
    bool on = false;
    Sdl() = default;
    Sdl(const Sdl&) = delete;
    Sdl& operator=(const Sdl&) = delete;
    ~Sdl();
  };
  struct DestroyWindow {
    void operator()(SDL_Window* w) const;
  };
  struct DeleteContext {
    void operator()(void* c) const { SDL_GL_DeleteContext(c); }  // SDL_GLContext is void*
  };
  // Declared in the order they are made, so destroyed in reverse: context, window, SDL.
  Sdl sdl_;
  std::unique_ptr<SDL_Window, DestroyWindow> win_;
  std::unique_ptr<void, DeleteContext> ctx_;
};

}  // namespace iwdsim::window
