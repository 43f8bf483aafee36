// The automatic driver's knowledge of a vehicle (docs/model.md §7, handling map), measured once
// per distinct vehicle and shared, immutable, by every session and thread that drives it.
#pragma once

#include <future>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "core/vehicle_model.hpp"
#include "driver/handling_map.hpp"

namespace iwdsim::sim {

/// Thread-safe cache of handling maps keyed by vehicle definition and environment. The first
/// caller for a vehicle measures its map; callers for the same vehicle meanwhile wait for it.
class HandlingMaps {
 public:
  /// The map of `model`'s vehicle, measured on first request.
  std::shared_ptr<const driver::HandlingMap> get(const core::VehicleModel& model);
  /// How many maps were measured (one per distinct vehicle).
  int measured() const;

  /// One cache for the whole process, used by sessions that are given none.
  static HandlingMaps& process();

 private:
  struct Entry {
    core::VehicleDef vehicle;
    core::Environment environment;
    std::shared_future<std::shared_ptr<const driver::HandlingMap>> map;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace iwdsim::sim
