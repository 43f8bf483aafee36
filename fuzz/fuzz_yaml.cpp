// libFuzzer target of the YAML loaders (docs/fuzzing.md): every input is tried as a vehicle file, a
// road file and an input map (from memory: io::load_yaml_string) and as a scenario file (written to
// the per-process scratch folder: io::load_scenario reads only files). What a loader accepts is
// used as a run would use it: a vehicle builds its core::VehicleModel, a road its statistical
// route, an input map is checked against a device and maps raw values, a scenario's route is
// sampled and its drivers are built. Only crashes, sanitizer reports, leaks, timeouts and
// out-of-memory are findings; the loaders' documented exceptions for bad input are normal
// (fuzz_common.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/vehicle_model.hpp"
#include "driver/open_loop.hpp"
#include "fuzz_common.hpp"
#include "input/input_map.hpp"
#include "io/road_file.hpp"
#include "io/scenario.hpp"
#include "io/vehicle_file.hpp"
#include "io/yaml_reader.hpp"
#include "road/statistical_route.hpp"

namespace {

using namespace iwdsim;

void sample(const core::Route& route) {
  const double len = route.length_m();
  for (double s : {0.0, 0.5, 1.0, 10.0, 100.0, 1000.0, len, -1.0, len + 1.0})
    if (std::isfinite(s)) (void)route.at(s);
}

void as_vehicle(const std::string& text) {
  io::Diagnostics diag;
  const io::YamlFile f = io::load_yaml_string(text, "fuzz-vehicle.yaml", diag, fuzz::scratch());
  if (!diag.empty() || !f.root.IsDefined() || f.root.IsNull()) return;
  io::MapReader m(f.root, f.name, "", diag);
  const core::VehicleDef v = io::read_vehicle(m);
  (void)diag.to_string();
  if (diag.empty()) (void)core::VehicleModel(v, core::Environment{});
}

void as_road(const std::string& text) {
  io::Diagnostics diag;
  const io::YamlFile f = io::load_yaml_string(text, "fuzz-road.yaml", diag, fuzz::scratch());
  if (!diag.empty() || !f.root.IsDefined() || f.root.IsNull()) return;
  io::MapReader m(f.root, f.name, "", diag);
  const road::RoadDef r = io::read_road(m);
  (void)diag.to_string();
  if (!diag.empty()) return;
  sample(*road::make_statistical_route(r, 1, 2000.0));
  sample(*road::make_statistical_route(r, 7, std::numeric_limits<double>::infinity()));
}

void as_input_map(const std::string& text) {
  const input::InputMap map = input::load_input_map_string(text, "fuzz-map.yaml");
  input::RawJoystick raw;
  raw.axes = {-32768, -1, 0, 1, 32767, 12345, -23456, 7};
  raw.buttons = {true, false, true, true, false, true, false, true};
  (void)input::apply_map(map, raw);
  raw.axes.assign(64, 32767);
  raw.buttons.assign(128, true);
  (void)input::apply_map(map, raw);
  input::check_against_device(map, 6, 12, "fuzz wheel");
}

void as_scenario(const std::string& text) {
  const auto path = fuzz::write_scratch("scenarios/fuzz-scenario.yaml", text);
  const io::Scenario s = io::load_scenario(path, {});
  if (s.route) sample(*s.route);
  core::Observation obs;
  if (s.driver.type == sim::DriverKind::kOpenLoop) {
    driver::OpenLoopDriver d{driver::TimeTable(s.driver.h),
                             driver::TimeTable(s.driver.steer_wheel_rad),
                             driver::TimeTable(s.driver.brake)};
    for (double t : {0.0, 0.25, 1.0, 30.0, 1e6}) {
      obs.t_s = t;
      (void)d.command(obs);
    }
  } else if (s.driver.type == sim::DriverKind::kReplay) {
    driver::ReplayDriver d(s.driver.replay_t_s, s.driver.replay_inputs);
    for (double t : {0.0, 0.25, 1.0, 30.0, 1e6}) {
      obs.t_s = t;
      (void)d.command(obs);
    }
  }
}

}  // namespace

// The files a fuzzed scenario may name beside it (scenarios/route.csv, scenarios/inputs.csv), as
// the seed corpus's scenario-replay.yaml does.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  fuzz::write_scratch("scenarios/route.csv",
                      "s_m,curvature_per_m,grade,mu,f\n0,0,0,0.8,0.015\n100,0.001,0.01,0.7,0.02\n");
  fuzz::write_scratch("scenarios/inputs.csv",
                      "t_s,h,steer_wheel_rad,brake\n0,0,0,0\n0.01,0.5,0.1,0\n0.02,-0.5,0,0.2\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] { as_vehicle(text); });
  fuzz::guarded([&] { as_road(text); });
  fuzz::guarded([&] { as_input_map(text); });
  fuzz::guarded([&] { as_scenario(text); });
  return 0;
}
