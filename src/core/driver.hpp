// Driver interface (SPEC §7): every driver — automatic, open loop, replay, a person — turns the
// situation at a frame start into one normalised DriverInput, held over the frame (SPEC §5).
#pragma once

#include <string>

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
};

}  // namespace iwdsim::core
