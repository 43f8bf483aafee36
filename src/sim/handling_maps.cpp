// Shared handling maps (docs/model.md §7).
#include "sim/handling_maps.hpp"

#include <stdexcept>

namespace iwdsim::sim {

HandlingMaps::HandlingMaps(Measure measure) : measure_(std::move(measure)) {
  if (!measure_) throw std::invalid_argument("HandlingMaps: needs a way to measure a map");
}

driver::HandlingMap HandlingMaps::default_measure(const core::VehicleModel& model) {
  return driver::HandlingMap::measure(model);
}

std::shared_ptr<const driver::HandlingMap> HandlingMaps::get(const core::VehicleModel& model) {
  std::promise<std::shared_ptr<const driver::HandlingMap>> promise;
  std::shared_future<std::shared_ptr<const driver::HandlingMap>> map;
  bool measure = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.vehicle == model.def() && e.environment == model.environment()) {
        map = e.map;
        measure = false;
        break;
      }
    if (measure) {
      map = promise.get_future().share();
      entries_.push_back({model.def(), model.environment(), map});
    }
  }
  if (measure) {  // outside the lock: other vehicles' maps can be measured meanwhile
    try {
      promise.set_value(std::make_shared<const driver::HandlingMap>(measure_(model)));
    } catch (...) {
      // Not cached: the entry goes before the waiters hear of the failure, so a request after
      // this one measures again instead of rethrowing it.
      {
        std::lock_guard<std::mutex> lock(mutex_);
        // The only entry of this vehicle: none is added beside it while it is there.
        std::erase_if(entries_, [&](const Entry& e) {
          return e.vehicle == model.def() && e.environment == model.environment();
        });
      }
      promise.set_exception(std::current_exception());
    }
  }
  return map.get();  // rethrows a failure to the caller and to those who waited for it
}

int HandlingMaps::measured() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(entries_.size());
}

HandlingMaps& HandlingMaps::process() {
  static HandlingMaps maps;
  return maps;
}

}  // namespace iwdsim::sim
