// Drive-quality metrics (docs/model.md §7.2) against hand computations on short synthetic
// traces: the SAE J2951 terms and ratings, and the EPA band widened by ±1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/drive_quality.hpp"

namespace iwdsim::analysis {
namespace {

// Trace v_t(t) = 1 + t m/s over [0, 1] s: 11 samples V_i = 1 + 0.1 i (i = 0…10). A straight line
// passes the J2951 filter unchanged (centred averages, shortened symmetrically at the ends) and
// every a_i = 1 m/s² (central differences, one-sided at the ends). Driven: 1.5 m/s throughout,
// a = 0. Road load A = 100 N, B = 0, C = 2 N/(m/s)², m_e = 1000 kg.
//
// Target, with d_i = 0.1 V_i for i = 1…10 (ΣV_i = 1.1 + … + 2.0 = 15.5, ΣV_i³ = 41.075):
//   D_t   = 0.1 · 15.5                                   = 1.55 m
//   CE_t  = Σ (100 + 2 V_i² + 1000 · 1) · 0.1 V_i
//         = 0.1 (1100 · 15.5 + 2 · 41.075)               = 1713.215 J
//   IW_t  = Σ 1000 · 1 · 0.1 V_i = 100 · 15.5            = 1550 J
//   ASC_t = 11 samples · |1| · 0.1                       = 1.1 m/s
// Driven: D_d = 10 · 0.15 = 1.5 m; CE_d = 10 · (100 + 2 · 1.5²) · 0.15 = 156.75 J; IW_d = 0;
//   ASC_d = 0.
//   ER   = (156.75 − 1713.215)/1713.215 · 100   = −90.85054… %
//   DR   = (1.5 − 1.55)/1.55 · 100              = −3.225806… %
//   EER  = (1 − (1.5/1.55)/(156.75/1713.215)) · 100 = −957.703… %
//   ASCR = IWR = −100 %
//   RMSSE: errors 0.5 − 0.1 i, squares 0.25, 0.16, 0.09, 0.04, 0.01, 0, 0.01, … 0.25, sum 1.1,
//   mean 0.1 → √0.1 = 0.3162278 m/s.
// Band: the window [t − 1, t + 1] holds the whole trace at every sample: [1 − 0.89408,
// 2 + 0.89408] m/s; 1.5 is inside everywhere.
TEST(DriveQuality, J2951TermsAndRatingsMatchTheHandComputation) {
  const core::Trace trace({{0.0, 1.0, 0.0}, {1.0, 2.0, 0.0}});
  const std::vector<double> driven(11, 1.5);
  const RoadLoad load{100.0, 0.0, 2.0, 1000.0};
  const DriveQuality q = drive_quality(trace, driven, load);
  EXPECT_EQ(q.samples, 11);
  EXPECT_NEAR(q.target.distance_m, 1.55, 1e-12);
  EXPECT_NEAR(q.target.cycle_energy_j, 1713.215, 1e-9);
  EXPECT_NEAR(q.target.inertial_work_j, 1550.0, 1e-9);
  EXPECT_NEAR(q.target.abs_speed_change, 1.1, 1e-12);
  EXPECT_NEAR(q.driven.distance_m, 1.5, 1e-12);
  EXPECT_NEAR(q.driven.cycle_energy_j, 156.75, 1e-9);
  EXPECT_EQ(q.driven.inertial_work_j, 0.0);
  EXPECT_NEAR(q.driven.abs_speed_change, 0.0, 1e-12);
  EXPECT_NEAR(q.er_pct, -90.850535, 1e-5);
  EXPECT_NEAR(q.dr_pct, -3.2258065, 1e-6);
  EXPECT_NEAR(q.eer_pct, (1.0 - (1.5 / 1.55) / (156.75 / 1713.215)) * 100.0, 1e-9);
  EXPECT_NEAR(q.eer_pct, -957.7033, 1e-4);
  EXPECT_NEAR(q.ascr_pct, -100.0, 1e-9);
  EXPECT_NEAR(q.iwr_pct, -100.0, 1e-9);
  EXPECT_NEAR(q.rmsse_mps, 0.31622777, 1e-7);
  EXPECT_EQ(q.time_outside_band_s, 0.0);
  EXPECT_EQ(q.band_excursions, 0);
}

// Driving the trace exactly gives ratings of 0 and no speed error.
TEST(DriveQuality, DrivingTheTraceExactlyRatesZero) {
  const core::Trace trace(
      {{0.0, 0.0, 0.0}, {10.0, 10.0, 0.0}, {20.0, 10.0, 0.0}, {30.0, 0.0, 0.0}});
  std::vector<double> driven;
  for (int i = 0; i <= 300; ++i) driven.push_back(trace.speed_at(0.1 * i));
  const DriveQuality q = drive_quality(trace, driven, {500.0, 0.0, 3.6, 26000.0});
  EXPECT_EQ(q.er_pct, 0.0);
  EXPECT_EQ(q.dr_pct, 0.0);
  EXPECT_EQ(q.eer_pct, 0.0);
  EXPECT_EQ(q.ascr_pct, 0.0);
  EXPECT_EQ(q.iwr_pct, 0.0);
  EXPECT_EQ(q.rmsse_mps, 0.0);
  EXPECT_EQ(q.time_outside_band_s, 0.0);
  EXPECT_GT(q.target.cycle_energy_j, 0.0);
}

// A vehicle that stands while the trace drives: no driven cycle energy or distance, ER = DR =
// −100 %, and EER (0/0 by its formula) given as 0, a number (docs/model.md §7.2).
TEST(DriveQuality, StandingAgainstAMovingTraceRatesMinusOneHundredAndEerZero) {
  const core::Trace trace({{0.0, 0.0, 0.0}, {10.0, 10.0, 0.0}});
  const std::vector<double> driven(101, 0.0);
  const DriveQuality q = drive_quality(trace, driven, {500.0, 0.0, 3.6, 26000.0});
  EXPECT_EQ(q.driven.cycle_energy_j, 0.0);
  EXPECT_DOUBLE_EQ(q.er_pct, -100.0);
  EXPECT_DOUBLE_EQ(q.dr_pct, -100.0);
  EXPECT_EQ(q.eer_pct, 0.0);
}

// The band is widened by ±1 s: trace 0 m/s until 2 s, 10 m/s from 2.1 s on (5 s, 51 samples).
// At t = 1.0 s the window [0, 2] holds only 0: band [−0.89408, 0.89408]; 1.0 m/s is outside by
// 0.10592 m/s. At t = 1.2 s the window [0.2, 2.2] reaches 10 m/s: band [−0.89408, 10.89408];
// 5 m/s is inside, though 5 m/s off the trace. Every other sample is on the trace.
// Outside: one sample, 0.1 s, one excursion, worst 0.10592 m/s (2 mph = 0.89408 m/s).
TEST(DriveQuality, TimeOutsideTheBandCountsTheSecondOfWidening) {
  const core::Trace trace({{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {2.1, 10.0, 0.0}, {5.0, 10.0, 0.0}});
  std::vector<double> driven;
  for (int i = 0; i <= 50; ++i) driven.push_back(trace.speed_at(0.1 * i));
  driven[10] = 1.0;
  driven[12] = 5.0;
  const DriveQuality q = drive_quality(trace, driven, {100.0, 0.0, 1.0, 1000.0});
  EXPECT_NEAR(q.time_outside_band_s, 0.1, 1e-12);
  EXPECT_EQ(q.band_excursions, 1);
  EXPECT_NEAR(q.worst_excursion_mps, 1.0 - 0.89408, 1e-12);
  // Two separate misses are two excursions.
  driven[40] = 10.0 - 1.0;
  driven[41] = 10.0 - 1.0;
  const DriveQuality q2 = drive_quality(trace, driven, {100.0, 0.0, 1.0, 1000.0});
  EXPECT_NEAR(q2.time_outside_band_s, 0.3, 1e-12);
  EXPECT_EQ(q2.band_excursions, 2);
}

// The J2951 filter: a straight line is kept; a step is spread over ±4 samples; speeds at or
// below 0.03 m/s become 0.
TEST(DriveQuality, FilterKeepsLinesAndTruncatesCreep) {
  const std::vector<double> line = {1, 2, 3, 4, 5, 6, 7, 8};
  const auto y = j2951_filter(line);
  for (std::size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(y[i], line[i], 1e-12);
  const auto z = j2951_filter({0.02, 0.02, 0.02, 0.02, 0.02});
  for (double x : z) EXPECT_EQ(x, 0.0);
}

}  // namespace
}  // namespace iwdsim::analysis
