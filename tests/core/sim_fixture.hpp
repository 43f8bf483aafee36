// Small helpers for core tests: run a vehicle on a constant road under constant inputs.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>

#include "core/simulator.hpp"
#include "core/vehicle_model.hpp"
#include "core/vehicle_params.hpp"

namespace iwdsim::test {

/// A two-axle 4x4 truck: 12 t, wheelbase 4 m, front axle steered.
inline core::VehicleDef truck_4x4() {
  core::VehicleDef v;
  v.name = "truck-4x4";
  v.mass_kg = 12000;
  v.yaw_inertia_kgm2 = 30000;
  v.cg_x_from_rear_m = 1.8;
  v.cg_height_m = 1.2;
  v.wheel_inertia_kgm2 = 20;
  core::AxleDef front, rear;
  front.x_from_rear_m = 4.0;
  front.steered = true;
  front.track_m = 2.0;
  rear.x_from_rear_m = 0.0;
  rear.track_m = 2.0;
  v.axles = {front, rear};
  v.tyre.rolling_radius_m = 0.5;
  return v;
}

/// Runs `seconds` of frames; `input(t)` gives the driver input at each frame start;
/// `each(t, sim)` is called after each frame.
struct Run {
  std::unique_ptr<core::VehicleModel> model;
  std::unique_ptr<core::ConstantRoute> route;
  std::unique_ptr<core::Simulator> sim;

  Run(const core::VehicleDef& def, core::RoadPoint road, double v0_mps, core::SolverSettings s = {},
      core::Environment env = {})
      : model(std::make_unique<core::VehicleModel>(def, env)),
        route(std::make_unique<core::ConstantRoute>(road, 1e9)),
        sim(std::make_unique<core::Simulator>(*model, *route, s, model->initial_state(v0_mps))) {}

  void run(double seconds, const std::function<core::DriverInput(double)>& input,
           const std::function<void(double, const core::Simulator&)>& each = {}) {
    const long frames = std::lround(seconds / sim->settings().frame_s);
    for (long k = 0; k < frames; ++k) {
      sim->step_frame(input(sim->time_s()));
      if (each) each(sim->time_s(), *sim);
    }
  }
  const std::vector<double>& y() const { return sim->state(); }
};

}  // namespace iwdsim::test
