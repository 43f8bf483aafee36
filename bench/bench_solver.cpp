// Solver throughput (docs/performance.md): one right-hand side of the paper 8x8 at four
// representative states, one frame, and the two reference runs — the 200 s open-loop manoeuvre
// (bench/scenarios/openloop-200s.yaml) and the paper scenario, seed 1 — in-process, one thread,
// no recording. Counters: ns per right-hand side, right-hand sides and steps per frame, rejected
// steps per accepted step, and the run loop's realtime factor (simulated s per s inside
// Simulator::step_frame, as summary.json reports it).
//
// Uses only interfaces that earlier commits have too, so that scripts/bench-solver.sh can build
// this same file against a baseline commit and run both side by side.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/simulator.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

std::string source(const char* rel) {
  return std::string(IWDSIM_SOURCE_DIR) + "/" + rel;
}

const io::Scenario& openloop() {
  static const io::Scenario s =
      io::load_scenario(source("bench/scenarios/openloop-200s.yaml"), {}, 1);
  return s;
}

const io::Scenario& paper() {
  static const io::Scenario s =
      io::load_scenario(source("scenarios/paper-8x8-soil.yaml"), {{"output.rate_hz", "0"}}, 1);
  return s;
}

// The paper scenario with the motor's thermal network (docs/model.md §4.2–§4.3): winding and
// stator nodes, copper loss rising with temperature, derating, and the inverter model with its
// cold plate and coolant node; against BM_PaperSeed1 for the cost per frame.
const io::Scenario& paper_thermal() {
  static const io::Scenario s = io::load_scenario(source("scenarios/paper-8x8-soil.yaml"),
                                                  {{"output.rate_hz", "0"},
                                                   {"vehicle.cooling.winding_model", "true"},
                                                   {"vehicle.inverter.dc_voltage_v", "600"}},
                                                  1);
  return s;
}

// The paper scenario with the motor read from its datasheet (motors/paper-62kw.yaml: the peak
// curves and the loss map, docs/motors.md) and the winding network of docs/model.md §4.2–§4.3
// (copper loss rising with temperature, derating; the map holds the inverter, so no inverter
// node): against BM_PaperSeed1 for what a datasheet motor with its thermal network costs.
const io::Scenario& paper_datasheet_thermal() {
  static const io::Scenario s =
      io::load_scenario(source("scenarios/paper-datasheet.yaml"),
                        {{"output.rate_hz", "0"}, {"vehicle.cooling.winding_model", "true"}}, 1);
  return s;
}

struct RhsCase {
  const char* name;
  double speed_mps;   // forward speed
  double wheel_slip;  // longitudinal slip of every wheel, (ω r − v)/v
  core::DriverInput in;
};

// Standstill, low speed with wheel spin, cruising on part throttle in a gentle turn, hard
// regenerative and friction braking.
const RhsCase kCases[] = {
    {"standstill", 0.0, 0.0, {0.0, 0.0, 0.0}},
    {"low_speed_slip", 2.0, 0.15, {1.0, 0.0, 0.0}},
    {"cruising", 15.0, 0.01, {0.3, 0.3, 0.0}},
    {"hard_braking", 15.0, -0.05, {-1.0, 0.0, 1.0}},
};

void BM_Rhs(benchmark::State& state) {
  const RhsCase& c = kCases[state.range(0)];
  state.SetLabel(c.name);
  sim::HandlingMaps maps;
  sim::Session session(openloop(), maps);
  const core::VehicleModel& model = session.model();
  std::vector<double> y = model.initial_state(c.speed_mps);
  const core::StateLayout& l = model.layout();
  const double r = model.def().tyre.rolling_radius_m;
  for (int i = 0; i < l.n_wheels; ++i) y[l.wheels + i] = c.speed_mps * (1.0 + c.wheel_slip) / r;
  core::Simulator sim(model, session.route(), openloop().solver, y);
  sim.set_input(c.in);
  std::vector<double> ydot(y.size());
  for (auto _ : state) {
    model.derivatives(sim.frame_inputs(), y.data(), ydot.data(), nullptr);
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
  // The benchmark's Time column is the ns per right-hand side.
}
BENCHMARK(BM_Rhs)->DenseRange(0, 3)->MinTime(0.5);

// One 10 ms frame at cruising speed, the pedal changing a little every frame as the automatic
// driver's does.
void BM_Frame(benchmark::State& state) {
  sim::HandlingMaps maps;
  sim::Session session(openloop(), maps);
  const core::VehicleModel& model = session.model();
  core::Simulator sim(model, session.route(), openloop().solver, model.initial_state(15.0));
  long k = 0;
  for (auto _ : state) {
    sim.step_frame({0.3 + 0.01 * static_cast<double>(k++ % 2), 0.0, 0.0});
    benchmark::DoNotOptimize(sim.state().data());
  }
  const core::SolverStats st = sim.stats();
  const auto frames = static_cast<double>(st.frames);
  state.counters["rhs_per_frame"] = static_cast<double>(st.rhs_evals) / frames;
  state.counters["steps_per_frame"] = static_cast<double>(st.steps) / frames;
  state.counters["us_per_frame"] = 1e6 * st.wall_s / frames;
}
BENCHMARK(BM_Frame)->MinTime(1.0);

void run(benchmark::State& state, const io::Scenario& s) {
  core::SolverStats last;
  double wall = 0.0;
  long runs = 0;
  sim::HandlingMaps maps;  // one measurement for all the runs
  for (auto _ : state) {
    sim::Session session(s, maps);
    while (!session.done()) session.step();
    last = session.finish().solver;
    wall += last.wall_s;
    ++runs;
  }
  const auto frames = static_cast<double>(last.frames);
  state.counters["run_loop_realtime_factor"] = last.sim_s * static_cast<double>(runs) / wall;
  state.counters["rhs_per_frame"] = static_cast<double>(last.rhs_evals) / frames;
  state.counters["steps_per_frame"] = static_cast<double>(last.steps) / frames;
  state.counters["rejected_per_step"] =
      static_cast<double>(last.rejected_steps) / static_cast<double>(last.steps);
  state.counters["ns_per_rhs_in_loop"] =
      1e9 * wall / static_cast<double>(runs) / static_cast<double>(last.rhs_evals);
  state.counters["us_per_frame"] = 1e6 * wall / static_cast<double>(runs) / frames;
}

void BM_OpenLoop200s(benchmark::State& state) {
  run(state, openloop());
}
BENCHMARK(BM_OpenLoop200s)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_PaperSeed1(benchmark::State& state) {
  run(state, paper());
}
BENCHMARK(BM_PaperSeed1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PaperThermalSeed1(benchmark::State& state) {
  run(state, paper_thermal());
}
BENCHMARK(BM_PaperThermalSeed1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PaperDatasheetThermalSeed1(benchmark::State& state) {
  run(state, paper_datasheet_thermal());
}
BENCHMARK(BM_PaperDatasheetThermalSeed1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
