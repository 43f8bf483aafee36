// What the session shows its observers and stop rules at each frame (docs/architecture.md).
#pragma once

#include <any>
#include <functional>

#include "core/driver.hpp"
#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"

namespace iwdsim::sim {

/// A frame about to be stepped: the state at its start and the input held over it.
struct FrameStart {
  long index = 0;        ///< frame number, 0 for the first
  double t_s = 0.0;      ///< time at the frame start [s]
  double frame_s = 0.0;  ///< frame length [s]
  core::StateView state;
  const core::DriverInput* input = nullptr;  ///< held over the frame
  const core::Driver* driver = nullptr;      ///< the session's driver (for its channels)
  /// The model evaluated at this state under `input` (computed on the first call only).
  std::function<const core::Outputs&()> outputs;
};

/// A frame just completed: the state at its end.
struct FrameEnd {
  long frames = 0;  ///< frames completed so far
  double t_s = 0.0;
  double frame_s = 0.0;
  core::StateView state;
  /// The model at this state under the inputs held over the frame that ended.
  const core::Outputs* outputs = nullptr;
  const core::DriverInput* input = nullptr;
  /// Signed distance of the centre of mass from the route's centre line, left positive [m].
  double lateral_offset_m = 0.0;
  /// Arc length of the centre line's point nearest to the centre of mass [m].
  double route_s_m = 0.0;
};

/// Sees every frame of a session (recorders, analyses, a window). Observers that hold state
/// which the run decides (a recorder's rows) save and restore it with the session's snapshots.
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  virtual void on_frame_start(const FrameStart&) {}
  virtual void on_frame_end(const FrameEnd&) {}
  /// The run is over: `last` describes the final state under the last input.
  virtual void on_finish(const FrameStart& /*last*/) {}
  virtual std::any save() const { return {}; }
  virtual void restore(const std::any&) {}
};

}  // namespace iwdsim::sim
