// The automatic driver's knowledge of a vehicle (docs/model.md §7, handling map), measured once
// per distinct vehicle and shared, immutable, by every session and thread that drives it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <utility>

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
///
/// There is no cache of the process: whoever runs sessions makes one and hands it to them (the
/// command line one per command, the window one per drive, a campaign one per campaign, a test
/// its own). It holds at most `capacity` distinct vehicles, the least recently requested dropped
/// first; a map handed out lives on with its sessions (shared ownership), and a vehicle
/// requested again after its map was dropped is measured again, to the same bytes (the
/// measurement is deterministic).
class HandlingMaps {
 public:
  /// How a map is measured (driver::HandlingMap::measure; tests put in one that fails).
  using Measure = std::function<driver::HandlingMap(const core::VehicleModel&)>;
  /// Distinct vehicles held by default: more than a campaign's or a sizing's vehicles at once
  /// (a map is a few kB).
  static constexpr std::size_t kDefaultCapacity = 64;
  explicit HandlingMaps(Measure measure = default_measure, std::size_t capacity = kDefaultCapacity);

  /// The map of `model`'s vehicle, measured on first request (or first after a failure, or
  /// after the vehicle was dropped as the least recently requested).
  std::shared_ptr<const driver::HandlingMap> get(const core::VehicleModel& model);
  /// How many maps are held or being measured (one per distinct vehicle, at most capacity();
  /// failed ones are not).
  int measured() const;
  std::size_t capacity() const { return capacity_; }

 private:
  struct Entry {
    core::VehicleDef vehicle;
    core::Environment environment;
    std::shared_future<std::shared_ptr<const driver::HandlingMap>> map;
    std::uint64_t id = 0;  // tells this entry from a later one of the same vehicle
  };
  static driver::HandlingMap default_measure(const core::VehicleModel& model);
  Measure measure_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // most recently requested first
  std::uint64_t next_id_ = 0;
};

}  // namespace iwdsim::sim
