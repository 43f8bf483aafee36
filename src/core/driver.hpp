// Driver interface (SPEC §7): every driver — automatic, open loop, replay, a person — turns the
// situation at a frame start into one normalised DriverInput, held over the frame (SPEC §5).
#pragma once

#include <string>
#include <vector>

#include "core/vehicle_model.hpp"

namespace iwdsim::core {

class Simulator;

class Driver {
 public:
  virtual ~Driver() = default;
  /// Input for the frame that starts at sim.time_s(). Called exactly once per frame, in order.
  virtual DriverInput command(const Simulator& sim) = 0;
  /// Short description for the summary ("open_loop", "auto average", …).
  virtual std::string describe() const = 0;
  /// Names (with units) of extra quantities the driver records each frame, e.g. its planned speed.
  virtual std::vector<std::string> channel_names() const { return {}; }
  /// Values of those quantities after the last command(), in channel_names() order.
  virtual void channels(double* /*out*/) const {}
};

}  // namespace iwdsim::core
