// `iwdsim drive` (docs/drive.md): a person drives the scenario's vehicle in real time through
// the same session, physics and outputs as a batch run.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/vehicle_model.hpp"
#include "input/force_feedback.hpp"
#include "sim/scenario.hpp"
#include "window/renderer.hpp"

namespace iwdsim::window {

struct DriveOptions {
  std::filesystem::path out = "out";
  std::string input = "keyboard";  ///< keyboard | gamepad | wheel
  std::filesystem::path input_map;
  std::filesystem::path ghost;  ///< a run folder whose timeseries.csv is drawn as a ghost
  int width = 1280, height = 720;
  CameraMode camera = CameraMode::kDriver;
  bool autopilot = false;  ///< start with the automatic driver at the controls
  // For tests and demonstrations.
  bool fake_clock = false;  ///< one physics frame per loop iteration, as fast as it goes
  double quit_at_s = -1.0;  ///< end the drive at this simulated time [s] (< 0: never)
  /// Pacing and drawing figures written here at the end (JSON; the soak benchmark's).
  std::filesystem::path stats;
  /// Screenshots (simulated time [s], PNG file, camera), taken at the first drawing after it.
  struct Shot {
    double t_s;
    std::filesystem::path file;
    CameraMode camera;
  };
  std::vector<Shot> screenshots;
  /// A virtual SDL device (wheel or gamepad) attached at the start and moved by a fixed script
  /// of time, read through the real input path (tests without hardware).
  std::string virtual_device;
  /// Scripted input of a test: the input of the frame starting at t [s]; used instead of the
  /// devices when set.
  std::function<core::DriverInput(double)> script;
  /// Force feedback to send the steering torque to, every physics frame, instead of the active
  /// device's own (tests: an input::FakeForceFeedback that records what it was sent).
  std::shared_ptr<input::ForceFeedback> force_feedback;
  /// Leave the wall-clock figures (physics time per frame, drawing rate, late frames) off the
  /// dashboard, so that screenshots of a fixed state are reproducible (golden images).
  bool hide_wall_time = false;
};

/// Runs the drive; returns the exit status (0, or 2 for a missing display or OpenGL below 3.3,
/// with a message on stderr). Writes the run's files into options.out on quit or at the end.
int run_drive(const sim::Scenario& scenario, const DriveOptions& options);

}  // namespace iwdsim::window
