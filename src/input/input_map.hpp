// Input-map files (docs/input.md, Input maps): which joystick axis and button of a steering wheel
// or other joystick drives what, read and validated like every iwdsim file (io::MapReader), and
// the pure mapping from raw joystick values to Controls.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "input/controls.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::input {

/// One joystick axis and how its raw value (SDL: −32768 … 32767) is read.
struct AxisMap {
  int axis = -1;           ///< joystick axis index; −1: not mapped
  double min = -32768.0;   ///< raw value at one end (left lock, pedal released)
  double max = 32767.0;    ///< raw value at the other end (right lock, pedal fully down); > min
  bool invert = false;     ///< the axis runs the other way (released pedal reads max)
  double dead_zone = 0.0;  ///< share of the travel [0, 0.5) read as 0 (around the centre for a
                           ///< steering or combined axis, at rest for a pedal)
  int line = 0;            ///< line of the axis's mapping in its file (for diagnostics)
  bool mapped() const { return axis >= 0; }
};

/// A whole input map.
struct InputMap {
  std::string name;    ///< shown in messages
  std::string file;    ///< file it came from, as shown in diagnostics ("" if built in)
  std::string device;  ///< part of a device's name that picks it (case-insensitive); "" any
  AxisMap steering;    ///< required
  double lock_to_lock_deg =
      0.0;                  ///< > 0: steering is a wheel of this rotation [deg]; 0: normalised
  AxisMap throttle, brake;  ///< separate pedal axes (combined_pedals false)
  AxisMap pedals;  ///< one combined axis: the half towards min is throttle, towards max brake
  bool combined_pedals = false;
  std::array<int, kActionCount> buttons{-1, -1, -1, -1, -1, -1};  ///< per Action; −1: none
  std::array<int, kActionCount> button_lines{};                   ///< for diagnostics
};

/// Largest axis and button numbers a map may name (Linux evdev has 64 absolute axes).
inline constexpr int kMaxAxisIndex = 63;
inline constexpr int kMaxButtonIndex = 127;

/// The generic wheel map: the built-in twin of inputs/generic-wheel.yaml (a test keeps them equal):
/// steering axis 0 (900° wheel), throttle axis 1, brake axis 2, full raw range, buttons 0–5.
InputMap generic_wheel_map();

/// Reads an input-map mapping; every problem is recorded in m's diagnostics.
InputMap read_input_map(io::MapReader& m);
/// Loads and validates an input-map file; throws io::InputError listing every problem.
InputMap load_input_map(const std::filesystem::path& file);
/// The same from text (tests); `name` is the file name shown in diagnostics.
InputMap load_input_map_string(const std::string& text, const std::string& name);

/// Checks a map against an opened device's counts of axes and buttons; problems name the map's
/// file, key and line. Throws io::InputError.
void check_against_device(const InputMap& map, int n_axes, int n_buttons,
                          const std::string& device_name);

/// A steering axis's position ∈ [−1, 1] from a raw value (clipped; inversion and dead zone
/// applied).
double read_bipolar(const AxisMap& a, double raw);
/// A pedal's position ∈ [0, 1] from a raw value (clipped; inversion and dead zone applied).
double read_pedal(const AxisMap& a, double raw);

/// Raw values of one joystick at one instant.
struct RawJoystick {
  std::vector<std::int16_t> axes;
  std::vector<bool> buttons;
};

/// Controls from raw values through a map: steer normalised, or an angle [rad] = position × half
/// the lock-to-lock angle when lock_to_lock_deg > 0; pedals; held action buttons (pressed edges
/// are the DeviceManager's). Axes or buttons beyond the raw arrays read as rest / up.
Controls apply_map(const InputMap& map, const RawJoystick& raw);

}  // namespace iwdsim::input
