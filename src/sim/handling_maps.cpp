// Shared handling maps (docs/model.md §7).
#include "sim/handling_maps.hpp"

#include <stdexcept>

namespace iwdsim::sim {

HandlingMaps::HandlingMaps(Measure measure, std::size_t capacity)
    : measure_(std::move(measure)), capacity_(capacity) {
  if (!measure_) throw std::invalid_argument("HandlingMaps: needs a way to measure a map");
  if (capacity_ < 1) throw std::invalid_argument("HandlingMaps: needs room for one vehicle");
}

driver::HandlingMap HandlingMaps::default_measure(const core::VehicleModel& model) {
  return driver::HandlingMap::measure(model);
}

std::shared_ptr<const driver::HandlingMap> HandlingMaps::get(const core::VehicleModel& model) {
  std::promise<std::shared_ptr<const driver::HandlingMap>> promise;
  std::shared_future<std::shared_ptr<const driver::HandlingMap>> map;
  bool measure = true;
  std::uint64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto e = entries_.begin(); e != entries_.end(); ++e)
      if (e->vehicle == model.def() && e->environment == model.environment()) {
        map = e->map;
        measure = false;
        entries_.splice(entries_.begin(), entries_, e);  // now the most recently requested
        break;
      }
    if (measure) {
      map = promise.get_future().share();
      id = next_id_++;
      entries_.push_front({model.def(), model.environment(), map, id});
      // The least recently requested go; their waiters hold the future, their sessions the map.
      while (entries_.size() > capacity_) entries_.pop_back();
    }
  }
  if (measure) {  // outside the lock: other vehicles' maps can be measured meanwhile
    try {
      promise.set_value(std::make_shared<const driver::HandlingMap>(measure_(model)));
    } catch (...) {
      // Not cached: the entry goes before the waiters hear of the failure, so a request after
      // this one measures again instead of rethrowing it. By its id: once dropped as the least
      // recently requested, the vehicle may have an entry of a later request.
      {
        std::lock_guard<std::mutex> lock(mutex_);
        std::erase_if(entries_, [id](const Entry& e) { return e.id == id; });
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

}  // namespace iwdsim::sim
