// Driver interface (docs/model.md §7): every driver — automatic, open loop, replay, a person —
// turns one observation at a frame start into one normalised DriverInput, held over the frame
// (docs/model.md §5). Drivers never see the integrator.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"

namespace iwdsim::core {

/// What a driver sees at the start of a frame. Built by the session once per frame; every
/// pointer is valid for the duration of the command() call only.
struct Observation {
  double t_s = 0.0;      ///< simulated time at the frame start [s]
  double frame_s = 0.0;  ///< length of the frame the input will be held over [s]
  long frame = 0;        ///< index of the frame that starts now (0 for the first)
  StateView state;       ///< the state at the frame start
  /// What the vehicle does now: the model evaluated at this state under the inputs held over
  /// the frame that just ended (wheel torques, loads, forces). Of the first frame: under zero
  /// inputs.
  const Outputs* outputs = nullptr;
  const VehicleModel* model = nullptr;  ///< the vehicle (immutable)
  const Route* route = nullptr;         ///< the road ahead (immutable)
};

/// The battery's voltage sag I·R the model holds over the frame that starts at `obs` [V]
/// (FrameInputs::battery_sag_v): from the terminal power of obs.outputs, the model at the frame
/// start under the inputs of the frame that ended, as the Simulator computes it; 0 without
/// outputs or when the model does not use the battery's voltage.
inline double frame_battery_sag_v(const Observation& obs) {
  if (!obs.outputs || !obs.model->uses_battery_voltage()) return 0.0;
  return obs.model->battery_sag_v(obs.state.data(), obs.outputs->battery_power_w);
}

class Driver {
 public:
  virtual ~Driver() = default;
  /// Input for the frame that starts at obs.t_s. Called exactly once per frame, in order.
  virtual DriverInput command(const Observation& obs) = 0;
  /// Short description for the summary ("open_loop", "auto average", …).
  virtual std::string describe() const = 0;
  /// Names (with units) of extra quantities the driver records each frame, e.g. its planned speed.
  virtual std::vector<std::string> channel_names() const { return {}; }
  /// Values of those quantities after the last command(), in channel_names() order.
  virtual void channels(double* /*out*/) const {}
  /// A copy of the driver with all of its state (for session snapshots: pause, rewind, branch).
  virtual std::unique_ptr<Driver> clone() const = 0;
};

}  // namespace iwdsim::core
