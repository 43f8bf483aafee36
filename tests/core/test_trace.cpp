// Speed traces (docs/model.md §7.1): linear interpolation of speed, the segment's acceleration,
// the trace's own distance, its speed range over a window, and the straight road whose grade
// follows the trace's grade against that distance.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/trace.hpp"

namespace iwdsim::core {
namespace {

// 0 → 10 m/s over 10 s, 10 m/s until 20 s, standing still from 30 s to 40 s after a stop.
// Distance by hand: 50 m by 10 s, 150 m by 20 s, 200 m by 30 s (and at 40 s).
Trace sample_trace() {
  return Trace({{0, 0, 0.0}, {10, 10, 0.02}, {20, 10, 0.04}, {30, 0, -0.01}, {40, 0, 0.05}});
}

TEST(Trace, InterpolatesSpeedAccelerationAndDistance) {
  const Trace t = sample_trace();
  EXPECT_EQ(t.end_s(), 40.0);
  EXPECT_EQ(t.length_m(), 200.0);
  EXPECT_EQ(t.speed_at(5.0), 5.0);
  EXPECT_EQ(t.speed_at(25.0), 5.0);
  EXPECT_EQ(t.speed_at(-1.0), 0.0);  // held beyond the ends
  EXPECT_EQ(t.accel_at(0.0), 1.0);
  EXPECT_EQ(t.accel_at(10.0), 0.0);  // the segment starting at the sample
  EXPECT_EQ(t.accel_at(25.0), -1.0);
  EXPECT_EQ(t.accel_at(40.0), 0.0);
  EXPECT_EQ(t.distance_at(5.0), 12.5);    // ½ · 5 · 5
  EXPECT_EQ(t.distance_at(25.0), 187.5);  // 150 + 5 · (10 + 5)/2
  EXPECT_EQ(t.distance_at(99.0), 200.0);
}

TEST(Trace, SpeedRangeHoldsTheSamplesInsideTheWindow) {
  const Trace t = sample_trace();
  EXPECT_EQ(t.speed_range(9.0, 11.0), (std::pair<double, double>{9.0, 10.0}));
  EXPECT_EQ(t.speed_range(29.0, 31.0), (std::pair<double, double>{0.0, 1.0}));
  EXPECT_EQ(t.speed_range(-1.0, 1.0), (std::pair<double, double>{0.0, 1.0}));  // clipped
  const auto [lo, hi] = speed_band_mps(t, 10.5);  // window [9.5, 11.5]: 9.5 … 10
  EXPECT_NEAR(lo, 9.5 - 0.89408, 1e-12);
  EXPECT_NEAR(hi, 10.0 + 0.89408, 1e-12);
}

TEST(Trace, RefusesWhatTheReaderRefuses) {
  EXPECT_THROW(Trace({{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Trace({{0, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(Trace({{1, 0, 0}, {2, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(Trace({{0, 0, 0}, {1, -1, 0}}), std::invalid_argument);
  EXPECT_THROW(Trace({{0, 0, 0}, {1, 1, 1.0}}), std::invalid_argument);
  // Physical ranges: speeds up to 150 m/s, times up to one day.
  EXPECT_THROW(Trace({{0, 0, 0}, {1, 1e308, 0}}), std::invalid_argument);
  EXPECT_THROW(Trace({{0, 0, 0}, {1e9, 1, 0}}), std::invalid_argument);
  EXPECT_NO_THROW(Trace({{0, 0, 0}, {86400, 150, 0}}));
}

TEST(Trace, RangeProblemsNameTheValueAndItsBound) {
  EXPECT_TRUE(trace_range_problems({86400.0, 150.0, 0.0}).empty());
  const auto speed = trace_range_problems({1.0, std::nextafter(150.0, 200.0), 0.0});
  ASSERT_EQ(speed.size(), 1u);
  EXPECT_EQ(speed[0].value, TraceRangeProblem::Value::kSpeed);
  EXPECT_EQ(speed[0].allowed, "a speed in [0, 150] m/s (540 km/h)");
  const auto both = trace_range_problems({1e9, 1e308, 0.0});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].value, TraceRangeProblem::Value::kTime);
  EXPECT_EQ(both[0].found, "1e+09 s");
  EXPECT_EQ(both[1].found, "1e+308 m/s");
}

// The road's grade against distance is the trace's: 0.02 at 50 m, 0.04 at 150 m, between them
// linear; at the stop (200 m) the first sample's grade holds (−0.01), not the later 0.05 of the
// standing trace. μ and f are the base road's, curvature 0, the road endless.
TEST(Trace, GradeRouteFollowsTheTracesGradeAgainstItsDistance) {
  const Trace t = sample_trace();
  const TraceGradeRoute r(t, RoadPoint{0.3, 0.0, 0.7, 0.02});
  EXPECT_TRUE(std::isinf(r.length_m()));
  EXPECT_EQ(r.at(0.0).grade, 0.0);
  EXPECT_NEAR(r.at(25.0).grade, 0.01, 1e-15);
  EXPECT_NEAR(r.at(100.0).grade, 0.03, 1e-15);
  EXPECT_EQ(r.at(200.0).grade, -0.01);
  EXPECT_EQ(r.at(500.0).grade, -0.01);
  EXPECT_EQ(r.at(100.0).curvature_per_m, 0.0);
  EXPECT_EQ(r.at(100.0).mu, 0.7);
  EXPECT_EQ(r.at(100.0).f, 0.02);
}

}  // namespace
}  // namespace iwdsim::core
