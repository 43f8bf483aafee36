// Shared handling maps (docs/model.md §7).
#include "sim/handling_maps.hpp"

namespace iwdsim::sim {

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
      promise.set_value(
          std::make_shared<const driver::HandlingMap>(driver::HandlingMap::measure(model)));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return map.get();  // rethrows the measurement's failure to every caller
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
