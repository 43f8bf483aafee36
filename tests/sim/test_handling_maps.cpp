// The shared handling maps (docs/model.md §7): one measurement per vehicle, and a measurement
// that fails is not kept, so the next request measures again.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "core/vehicle_params.hpp"
#include "sim/handling_maps.hpp"

using namespace iwdsim;

TEST(HandlingMaps, OneMeasurementPerVehicle) {
  int calls = 0;
  sim::HandlingMaps maps([&calls](const core::VehicleModel& m) {
    ++calls;
    return driver::HandlingMap::measure(m);
  });
  const core::VehicleModel model(core::paper_8x8(), {});
  const auto a = maps.get(model);
  const auto b = maps.get(core::VehicleModel(core::paper_8x8(), {}));  // an equal vehicle
  EXPECT_EQ(a, b);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(maps.measured(), 1);
}

TEST(HandlingMaps, AFailedMeasurementIsNotCachedAndTheNextRequestRetries) {
  int calls = 0;
  sim::HandlingMaps maps([&calls](const core::VehicleModel& m) -> driver::HandlingMap {
    if (++calls == 1) throw std::bad_alloc();  // a passing failure, not the vehicle's
    return driver::HandlingMap::measure(m);
  });
  const core::VehicleModel model(core::paper_8x8(), {});
  EXPECT_THROW(maps.get(model), std::bad_alloc);
  EXPECT_EQ(maps.measured(), 0) << "the failure is not kept";
  const auto map = maps.get(model);
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(calls, 2);
  EXPECT_GT(map->curvature_limit(10.0, 0.5, 0.8), 0.0);
  EXPECT_EQ(maps.get(model), map);  // and now the map is kept
  EXPECT_EQ(calls, 2);
}

TEST(HandlingMaps, AFailureThatRecursIsRethrownEachTime) {
  int calls = 0;
  sim::HandlingMaps maps([&calls](const core::VehicleModel&) -> driver::HandlingMap {
    ++calls;
    throw std::runtime_error("this vehicle cannot be measured");
  });
  const core::VehicleModel model(core::paper_8x8(), {});
  for (int i = 0; i < 3; ++i) EXPECT_THROW(maps.get(model), std::runtime_error);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(maps.measured(), 0);
}
