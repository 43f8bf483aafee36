// Input-map files and the raw-to-Controls mapping (docs/input.md, Input maps).
#include "input/input_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace iwdsim::input {

using io::MapReader;
using io::Range;

namespace {

constexpr const char* kAxisKeys[] = {"steering", "throttle", "brake", "pedals"};

/// The four axis slots of a map, in kAxisKeys order.
std::array<const AxisMap*, 4> axis_slots(const InputMap& m) {
  return {&m.steering, &m.throttle, &m.brake, &m.pedals};
}

/// The keys every axis mapping has; the caller reads its own extra keys and calls finish().
AxisMap read_axis(MapReader& r) {
  AxisMap a;
  const Range raw = Range::closed(-32768, 32767);
  a.axis = r.integer("axis", 0, kMaxAxisIndex);
  a.line = r.line_of("axis");
  a.min = r.number("min", raw, -32768.0);
  a.max = r.number("max", raw, 32767.0);
  if (!(a.max > a.min))
    r.problem(r.has("max") ? "max" : "min", fmt::format("min {:g}, max {:g}", a.min, a.max),
              "max > min (raw values of the two ends)");
  a.invert = r.boolean("invert", false);
  a.dead_zone = r.number("dead_zone", {0.0, 0.5, false, true}, 0.0);
  return a;
}

/// A pedal axis of its own (throttle or brake).
AxisMap read_pedal_axis(MapReader& m, const std::string& key) {
  MapReader r = m.map(key, true);
  if (!m.has(key) || !r.valid()) return {};
  AxisMap a = read_axis(r);
  r.finish();
  return a;
}

std::string file_label(const InputMap& m) {
  return m.file.empty() ? std::string("built-in map '") + m.name + "'" : m.file;
}

}  // namespace

InputMap generic_wheel_map() {
  InputMap m;
  m.name = "generic wheel";
  m.steering.axis = 0;
  m.lock_to_lock_deg = 900.0;
  m.throttle.axis = 1;
  m.brake.axis = 2;
  for (int i = 0; i < kActionCount; ++i) m.buttons[static_cast<std::size_t>(i)] = i;
  return m;
}

InputMap read_input_map(MapReader& m) {
  InputMap map;
  map.file = m.file();
  map.name = m.string("name", "input map");
  map.device = m.string("device", "");
  {
    MapReader r = m.map("steering", true);
    if (m.has("steering") && r.valid()) {
      map.steering = read_axis(r);
      if (r.has("lock_to_lock_deg"))
        map.lock_to_lock_deg = r.number("lock_to_lock_deg", Range::open_closed(0, 3600));
      r.finish();
    }
  }
  const bool separate = m.has("throttle") || m.has("brake");
  if (m.has("pedals")) {
    map.combined_pedals = true;
    MapReader r = m.map("pedals");
    if (r.valid()) {
      map.pedals = read_axis(r);
      if (!r.boolean("combined", true))
        r.problem("combined", "false", "true (separate pedal axes are throttle: and brake:)");
      r.finish();
    }
    if (separate)
      m.problem("pedals", "pedals together with throttle/brake",
                "either pedals (one combined axis) or throttle and brake (one axis each)");
    m.accept("throttle");
    m.accept("brake");
  } else if (!separate) {
    m.problem("throttle", "no value (missing key)",
              "throttle and brake (one axis each), or pedals (one combined axis)");
    m.accept("brake");
  } else {
    map.throttle = read_pedal_axis(m, "throttle");
    map.brake = read_pedal_axis(m, "brake");
  }

  // No two controls on one axis: that is what a combined pedal axis is for.
  const auto slots = axis_slots(map);
  for (std::size_t i = 0; i < slots.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (slots[i]->mapped() && slots[i]->axis == slots[j]->axis)
        m.diagnostics().add(
            {m.file(), m.key_path(std::string(kAxisKeys[i]) + ".axis"), slots[i]->line,
             fmt::format("axis {}, which {} uses too", slots[i]->axis, kAxisKeys[j]),
             "an axis no other control uses (one axis for both pedals is "
             "pedals: { combined: true })"});

  MapReader b = m.map("buttons");
  for (int i = 0; i < kActionCount; ++i) {
    const std::string key(action_name(static_cast<Action>(i)));
    const auto k = static_cast<std::size_t>(i);
    if (!b.has(key)) {
      b.accept(key);
      continue;
    }
    map.buttons[k] = b.integer(key, 0, kMaxButtonIndex);
    map.button_lines[k] = b.line_of(key);
    for (std::size_t j = 0; j < k; ++j)
      if (map.buttons[j] == map.buttons[k])
        b.problem(key,
                  fmt::format("button {}, which {} uses too", map.buttons[k],
                              action_name(static_cast<Action>(j))),
                  "a button no other action uses");
  }
  b.finish();
  m.finish();
  return map;
}

namespace {

InputMap read_document(const io::YamlFile& y, io::Diagnostics& diag) {
  InputMap map;
  if (!diag.empty()) return map;
  if (!y.root.IsDefined() || y.root.IsNull()) {
    diag.add({y.name, "", 0, "an empty file", "an input map (docs/input.md)"});
    return map;
  }
  MapReader m(y.root, y.name, "", diag);
  if (m.valid()) map = read_input_map(m);
  return map;
}

}  // namespace

InputMap load_input_map_string(const std::string& text, const std::string& name) {
  io::Diagnostics diag;
  InputMap map = read_document(io::load_yaml_string(text, name, diag), diag);
  diag.throw_if_any();
  return map;
}

InputMap load_input_map(const std::filesystem::path& file) {
  io::Diagnostics diag;
  InputMap map = read_document(io::load_yaml_file(file, diag), diag);
  diag.throw_if_any();
  return map;
}

void check_against_device(const InputMap& map, int n_axes, int n_buttons,
                          const std::string& device_name) {
  io::Diagnostics diag;
  const auto slots = axis_slots(map);
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i]->mapped() && slots[i]->axis >= n_axes)
      diag.add({file_label(map), std::string(kAxisKeys[i]) + ".axis", slots[i]->line,
                fmt::format("axis {} ('{}' has {} axes)", slots[i]->axis, device_name, n_axes),
                n_axes > 0 ? fmt::format("an axis of this device, 0 to {}", n_axes - 1)
                           : std::string("a device with axes")});
  for (std::size_t k = 0; k < map.buttons.size(); ++k)
    if (map.buttons[k] >= n_buttons)
      diag.add(
          {file_label(map), "buttons." + std::string(action_name(static_cast<Action>(k))),
           map.button_lines[k],
           fmt::format("button {} ('{}' has {} buttons)", map.buttons[k], device_name, n_buttons),
           n_buttons > 0 ? fmt::format("a button of this device, 0 to {}", n_buttons - 1)
                         : std::string("no button (this device has none)")});
  diag.throw_if_any();
}

double read_bipolar(const AxisMap& a, double raw) {
  double n = std::clamp(2.0 * (raw - a.min) / (a.max - a.min) - 1.0, -1.0, 1.0);
  if (std::isnan(n)) return 0.0;
  if (a.invert) n = -n;
  const double m = std::abs(n);
  if (m <= a.dead_zone) return 0.0;
  return std::copysign((m - a.dead_zone) / (1.0 - a.dead_zone), n);
}

double read_pedal(const AxisMap& a, double raw) {
  double n = std::clamp((raw - a.min) / (a.max - a.min), 0.0, 1.0);
  if (std::isnan(n)) return 0.0;
  if (a.invert) n = 1.0 - n;
  if (n <= a.dead_zone) return 0.0;
  return (n - a.dead_zone) / (1.0 - a.dead_zone);
}

Controls apply_map(const InputMap& map, const RawJoystick& raw) {
  const auto have = [&](const AxisMap& a) {
    return a.mapped() && static_cast<std::size_t>(a.axis) < raw.axes.size();
  };
  const auto value = [&](const AxisMap& a) {
    return static_cast<double>(raw.axes[static_cast<std::size_t>(a.axis)]);
  };
  Controls c;
  const double pos = have(map.steering) ? read_bipolar(map.steering, value(map.steering)) : 0.0;
  if (map.lock_to_lock_deg > 0.0) {
    c.is_angle = true;
    c.steer = pos * core::deg_to_rad(0.5 * map.lock_to_lock_deg);
  } else {
    c.steer = pos;
  }
  if (map.combined_pedals) {
    const double n = have(map.pedals) ? read_bipolar(map.pedals, value(map.pedals)) : 0.0;
    c.throttle = std::max(0.0, -n);
    c.brake = std::max(0.0, n);
  } else {
    c.throttle = have(map.throttle) ? read_pedal(map.throttle, value(map.throttle)) : 0.0;
    c.brake = have(map.brake) ? read_pedal(map.brake, value(map.brake)) : 0.0;
  }
  for (std::size_t k = 0; k < map.buttons.size(); ++k) {
    const int b = map.buttons[k];
    c.held[k] = b >= 0 && static_cast<std::size_t>(b) < raw.buttons.size() &&
                raw.buttons[static_cast<std::size_t>(b)];
  }
  return c;
}

}  // namespace iwdsim::input
