// libFuzzer target of the CSV loaders (docs/fuzzing.md): every input is written to the
// per-process scratch folder (the CSV readers read only files) and read by the generic numeric
// reader (io::read_csv), as a route file (io::read_route_csv, then sampled), as a speed trace
// (io::read_trace_csv, then sampled with its band and its road) and, when it has a t_s column, as
// the replay file of a scenario (driver: { type: replay, file: ... }; then its ReplayDriver is
// built and asked).
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the loaders'
// documented exceptions for bad input are normal (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/route.hpp"
#include "driver/open_loop.hpp"
#include "fuzz_common.hpp"
#include "io/csv.hpp"
#include "io/route_csv.hpp"
#include "io/scenario.hpp"
#include "io/trace_csv.hpp"

namespace {

using namespace iwdsim;

// A valid scenario that replays the fuzzed file.
constexpr const char* kReplayScenario = R"(vehicle: ../vehicles/truck-4x4.yaml
route: { constant: { length_m: 100, mu: 0.8, f: 0.015, grade: 0 } }
driver: { type: replay, file: fuzz.csv }
stop: { time_s: 1 }
output: { rate_hz: 0 }
)";

bool as_csv(const std::filesystem::path& file) {
  io::Diagnostics diag;
  const io::CsvTable t = io::read_csv(file, diag);
  (void)diag.to_string();
  for (const char* c : {"s_m", "h", ""}) (void)t.column(c);
  return t.column("t_s") >= 0;
}

void as_route(const std::filesystem::path& file) {
  io::Diagnostics diag;
  const auto route = io::read_route_csv(file, diag);
  (void)diag.to_string();
  if (!route) return;
  const double len = route->length_m();
  for (double s : {-1.0, 0.0, 0.5, 1.0, 10.0, 1000.0, len / 2, len, len + 1.0}) (void)route->at(s);
}

void as_trace(const std::filesystem::path& file) {
  io::Diagnostics diag;
  const auto trace = io::read_trace_csv(file, diag);
  (void)diag.to_string();
  if (!trace) return;
  const double end = trace->end_s();
  for (double t : {-1.0, 0.0, 0.05, 1.0, end / 2, end, end + 1.0}) {
    (void)trace->speed_at(t);
    (void)trace->accel_at(t);
    (void)trace->distance_at(t);
    (void)core::speed_band_mps(*trace, t);
  }
  const core::TraceGradeRoute road(*trace, core::RoadPoint{});
  const double len = trace->length_m();
  for (double s : {-1.0, 0.0, len / 2, len, len + 1.0}) (void)road.at(s);
}

void as_replay(const std::filesystem::path& scenario) {
  const io::Scenario s = io::load_scenario(scenario, {});
  driver::ReplayDriver d(s.driver.replay_t_s, s.driver.replay_inputs);
  core::Observation obs;
  for (double t : {-1.0, 0.0, 0.01, 0.5, 1.0, 60.0, 1e9}) {
    obs.t_s = t;
    (void)d.command(obs);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto scenario = fuzz::write_scratch("scenarios/fuzz-replay.yaml", kReplayScenario);
  const auto file = fuzz::write_scratch("scenarios/fuzz.csv",
                                        std::string(reinterpret_cast<const char*>(data), size));
  bool has_time = false;
  fuzz::guarded([&] { has_time = as_csv(file); });
  fuzz::guarded([&] { as_route(file); });
  fuzz::guarded([&] { as_trace(file); });
  // Reading the scenario and its vehicle costs ten times the CSV: only where a replay file is
  // possible at all (without t_s the replay reader only adds one diagnostic).
  if (has_time) fuzz::guarded([&] { as_replay(scenario); });
  return 0;
}
