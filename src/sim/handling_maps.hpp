// The automatic driver's knowledge of a vehicle (docs/model.md §7, handling map), measured once
// per distinct vehicle and shared, immutable, by every session and thread that drives it.
#pragma once

#include <functional>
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
/// Only maps are kept, never failures: a measurement that throws (std::bad_alloc, a numerical
/// failure) is rethrown to its caller and to the callers that were waiting for it, and the
/// vehicle's entry is dropped, so the next request measures again. A failure that the vehicle
/// itself causes then costs one measurement per request, as it would without the cache; a
/// passing one no longer poisons every later session of the process.
class HandlingMaps {
 public:
  /// How a map is measured (driver::HandlingMap::measure; tests put in one that fails).
  using Measure = std::function<driver::HandlingMap(const core::VehicleModel&)>;
  explicit HandlingMaps(Measure measure = default_measure);

  /// The map of `model`'s vehicle, measured on first request (or first after a failure).
  std::shared_ptr<const driver::HandlingMap> get(const core::VehicleModel& model);
  /// How many maps are held or being measured (one per distinct vehicle; failed ones are not).
  int measured() const;

  /// One cache for the whole process, used by sessions that are given none.
  static HandlingMaps& process();

 private:
  struct Entry {
    core::VehicleDef vehicle;
    core::Environment environment;
    std::shared_future<std::shared_ptr<const driver::HandlingMap>> map;
  };
  static driver::HandlingMap default_measure(const core::VehicleModel& model);
  Measure measure_;
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace iwdsim::sim
