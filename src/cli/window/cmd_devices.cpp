// `iwdsim devices`: the joysticks and game controllers SDL sees, and with --watch their live
// values, to make an input map (docs/input.md, Making a map). Headless: no video subsystem.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "core/units.hpp"
#include "input/devices.hpp"
#include "input/inventory.hpp"
#include "input/virtual_device.hpp"
#include "io/interrupt.hpp"

namespace iwdsim::cli {

namespace {

struct DevicesArgs {
  double watch_s = -1.0;  ///< < 0: no watch; 0: until interrupted
  std::string virtual_kind;
};

std::string sdl_version() {
  SDL_version v;
  SDL_GetVersion(&v);
  return fmt::format("SDL {}.{}.{}", v.major, v.minor, v.patch);
}

void print_list() {
  const auto devices = input::list_devices();
  if (devices.empty()) {
    fmt::print(
        "no joysticks or game controllers found ({}); plug one in and it shows here "
        "(`iwdsim devices --watch` notices it as it comes)\n",
        sdl_version());
    return;
  }
  fmt::print("{} joystick{} ({}):\n", devices.size(), devices.size() == 1 ? "" : "s",
             sdl_version());
  for (const auto& d : devices) fmt::print("{}", input::describe(d));
}

/// The open joysticks of the watch, by instance id.
struct Watched {
  SDL_JoystickID id;
  SDL_Joystick* joystick;
};

int index_of(SDL_JoystickID id) {
  for (int i = 0; i < SDL_NumJoysticks(); ++i)
    if (SDL_JoystickGetDeviceInstanceID(i) == id) return i;
  return -1;
}

void watch(double seconds, input::VirtualDevice* virtual_device) {
  using clock = std::chrono::steady_clock;
  const bool tty = isatty(fileno(stdout)) == 1;
  std::vector<Watched> open;
  auto open_index = [&](int i) {
    const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(i);
    for (const auto& w : open)
      if (w.id == id) return;
    if (SDL_Joystick* j = SDL_JoystickOpen(i)) open.push_back({id, j});
  };
  for (int i = 0; i < SDL_NumJoysticks(); ++i) open_index(i);
  fmt::print("watching{}; axes raw -32768 … 32767, buttons that are down, hats{}\n",
             seconds > 0 ? fmt::format(" for {:g} s", seconds) : std::string(" (Ctrl-C ends)"),
             tty ? "" : " (a line when something changes)");
  std::fflush(stdout);
  const auto start = clock::now();
  std::string last;
  bool quit = false, line_open = false;
  auto end_line = [&] {
    if (line_open) std::fputs("\n", stdout);
    line_open = false;
  };
  // SIGINT and SIGTERM end the watch (io/interrupt.hpp: main installs the handlers before SDL
  // starts, so SDL keeps them and sends no SDL_QUIT for them); the status says which (130, 143).
  while (!quit && io::interrupt_signal() == 0) {
    const double t = std::chrono::duration<double>(clock::now() - start).count();
    if (seconds > 0 && t >= seconds) break;
    if (virtual_device)  // something to watch move: axis 0 sweeps ±half over 2 s
      virtual_device->set_axis(0,
                               static_cast<Sint16>(std::lround(16384.0 * std::sin(core::kPi * t))));
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (e.type == SDL_QUIT) quit = true;
      if (e.type == SDL_JOYDEVICEADDED) {
        const std::size_t before = open.size();
        open_index(e.jdevice.which);
        if (open.size() > before) {
          end_line();
          const char* n = SDL_JoystickName(open.back().joystick);
          fmt::print("+ #{} {} connected\n", e.jdevice.which, n ? n : "?");
          last.clear();
        }
      }
      if (e.type == SDL_JOYDEVICEREMOVED)
        for (std::size_t k = 0; k < open.size(); ++k)
          if (open[k].id == e.jdevice.which) {
            end_line();
            const char* n = SDL_JoystickName(open[k].joystick);
            fmt::print("- {} disconnected\n", n ? n : "?");
            SDL_JoystickClose(open[k].joystick);
            open.erase(open.begin() + static_cast<std::ptrdiff_t>(k));
            last.clear();
            break;
          }
    }
    std::string line;
    for (const auto& w : open)
      line += (line.empty() ? "" : " | ") + input::live_values(index_of(w.id), w.joystick);
    if (line.empty()) line = "(nothing connected)";
    if (tty) {
      fmt::print("\r{}\x1b[K", line);
      line_open = true;
    } else if (line != last) {
      fmt::print("{}\n", line);
    }
    last = line;
    std::fflush(stdout);
    SDL_Delay(50);
  }
  end_line();
  for (const auto& w : open) SDL_JoystickClose(w.joystick);
}

int run_devices(const DevicesArgs& a) {
  input::SdlInput sdl;
  std::optional<input::VirtualDevice> virtual_device;
  if (a.virtual_kind == "wheel") {
    virtual_device = input::VirtualDevice::wheel();
    virtual_device->set_axis(1, -32768);  // pedals released (generic map: min at rest)
    virtual_device->set_axis(2, -32768);
  } else if (a.virtual_kind == "gamepad") {
    virtual_device = input::VirtualDevice::gamepad();
  }
  SDL_PumpEvents();
  print_list();
  if (!sdl.haptic()) fmt::print("(SDL's haptic subsystem did not start: haptic shows as no)\n");
  if (a.watch_s >= 0) watch(a.watch_s, virtual_device ? &*virtual_device : nullptr);
  return kExitOk;
}

}  // namespace

void register_devices(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "devices", "List the joysticks, wheels and game controllers SDL sees (to make an input map)");
  auto args = std::make_shared<DevicesArgs>();
  cmd->add_option("--watch", args->watch_s,
                  "Seconds to show their live axis, button and hat values for (none or 0: "
                  "until Ctrl-C)")
      ->expected(0, 1)
      ->default_str("0")
      ->type_name("[SECONDS]")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--virtual", args->virtual_kind,
                  "Virtual device to attach first: wheel or gamepad (tests without hardware; its "
                  "axis 0 sweeps while watched)")
      ->check(CLI::IsMember({"wheel", "gamepad"}));
  cmd->callback([args, &status] { status = guarded([&] { return run_devices(*args); }); });
}

}  // namespace iwdsim::cli
