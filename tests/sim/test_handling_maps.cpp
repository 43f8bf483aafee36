// The shared handling maps (docs/model.md §7): one measurement per vehicle, a measurement that
// fails is not kept, so the next request measures again, and the cache holds a bounded number
// of vehicles.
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

// The cache holds a bounded number of vehicles: the least recently requested goes first, a map
// handed out lives on with its holder, and a dropped vehicle is measured again.
TEST(HandlingMaps, HoldsAtMostItsCapacityDroppingTheLeastRecentlyRequested) {
  int calls = 0;
  driver::HandlingMapSettings quick;
  quick.speeds_mps = {5.0};
  sim::HandlingMaps maps(
      [&calls, &quick](const core::VehicleModel& m) {
        ++calls;
        return driver::HandlingMap::measure(m, quick);
      },
      2);
  EXPECT_EQ(maps.capacity(), 2u);
  auto vehicle = [](double mass_kg) {
    core::VehicleDef v = core::paper_8x8();
    v.mass_kg = mass_kg;
    return core::VehicleModel(v, {});
  };
  const core::VehicleModel a = vehicle(20000), b = vehicle(22000), c = vehicle(24000);
  const auto map_a = maps.get(a);
  const auto map_b = maps.get(b);
  EXPECT_EQ(maps.get(a), map_a);   // a is now the most recently requested
  const auto map_c = maps.get(c);  // drops b
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(maps.measured(), 2);
  EXPECT_EQ(maps.get(a), map_a);
  EXPECT_EQ(maps.get(c), map_c);
  EXPECT_EQ(calls, 3);
  EXPECT_GT(map_b->curvature_limit(5.0, 0.8, 0.8), 0.0) << "the map handed out lives on";
  const auto map_b2 = maps.get(b);  // measured again, to the same map
  EXPECT_EQ(calls, 4);
  EXPECT_NE(map_b2, map_b);
  EXPECT_EQ(map_b2->curvature_limit(5.0, 0.8, 0.8), map_b->curvature_limit(5.0, 0.8, 0.8));
  EXPECT_EQ(maps.measured(), 2);
  const auto measure = [](const core::VehicleModel& m) { return driver::HandlingMap::measure(m); };
  EXPECT_THROW(sim::HandlingMaps(measure, 0), std::invalid_argument);
}
