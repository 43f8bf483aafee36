// Benchmark: the paper's 8x8 on a 200 s open-loop manoeuvre, rtol 1e-6, 10 ms frames,
// single-threaded, no recording. Prints the realtime factor and the right-hand-side cost.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>

#include "core/simulator.hpp"
#include "core/vehicle_params.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

// 200 s: accelerate, lane changes at speed, a long curve, regenerative and friction braking.
sim::Scenario manoeuvre() {
  sim::Scenario sc;
  sc.vehicle = core::paper_8x8();
  sc.route = std::make_shared<const core::ConstantRoute>(core::RoadPoint{0, 0, 0.8, 0.015}, 1e9);
  sc.solver.rtol = 1e-6;
  sc.solver.frame_s = 0.01;
  sc.stop.time_s = 200.0;
  sc.output.rate_hz = 0;
  sc.driver.type = sim::DriverKind::kOpenLoop;
  sc.driver.h = {{0, 0},      {1, 1},      {30, 1},    {31, 0.3},  {90, 0.3},
                 {91, -0.5},  {110, -0.5}, {111, 0.6}, {150, 0.6}, {151, -0.8},
                 {170, -0.8}, {171, 0.4},  {200, 0.4}};
  sc.driver.steer_wheel_rad = {{0, 0},      {40, 0},    {41, 1.2}, {43, -1.2}, {45, 0},
                               {60, 0},     {62, 1.5},  {80, 1.5}, {82, 0},    {120, 0},
                               {121, -1.0}, {123, 1.0}, {125, 0}};
  sc.driver.brake = {{0, 0}, {160, 0}, {161, 0.2}, {168, 0.2}, {169, 0}};
  return sc;
}

// The whole session (driver, integrator, statistics), as a batch run steps it.
void BM_Paper8x8OpenLoop200s(benchmark::State& state) {
  const sim::Scenario sc = manoeuvre();
  core::SolverStats last;
  sim::HandlingMaps maps;
  for (auto _ : state) {
    sim::Session session(sc, maps);
    while (!session.done()) session.step();
    last = session.finish().solver;
    benchmark::DoNotOptimize(session.state().data());
  }
  // Simulated seconds per wall second, averaged over all iterations.
  state.counters["realtime_factor"] =
      benchmark::Counter(200.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rhs_evals"] = static_cast<double>(last.rhs_evals);
  state.counters["steps"] = static_cast<double>(last.steps);
  state.counters["rhs_evals_per_frame"] = static_cast<double>(last.rhs_evals) / 20000.0;
}
BENCHMARK(BM_Paper8x8OpenLoop200s)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Cost of one right-hand-side evaluation of the 8x8 (40 states) at speed in a turn.
void BM_Paper8x8Rhs(benchmark::State& state) {
  const core::VehicleModel model(core::paper_8x8(), {});
  const core::ConstantRoute route({0, 0, 0.8, 0.015}, 1e9);
  std::vector<double> y = model.initial_state(15.0);
  std::vector<double> ydot(y.size());
  core::FrameInputs fi;
  core::RoadGrid road(route);
  model.prepare_frame({0.5, 1.0, 0.0}, road, y.data(), 0.01, fi);
  y[core::kYawRate] = 0.1;
  for (auto _ : state) {
    model.derivatives(fi, y.data(), ydot.data(), nullptr);
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_Paper8x8Rhs);

}  // namespace

BENCHMARK_MAIN();
