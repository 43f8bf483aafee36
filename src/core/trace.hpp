// A speed trace (drive cycle, docs/model.md §7.1): speed and grade against time, linearly
// interpolated, with the distance the trace itself covers; and the straight road whose grade
// follows the trace's grade against that distance.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/route.hpp"

namespace iwdsim::core {

/// One sample of a trace.
struct TracePoint {
  double t_s = 0.0;        ///< time from the trace's start [s]
  double speed_mps = 0.0;  ///< speed [m/s], >= 0
  double grade = 0.0;      ///< tan α [-], positive uphill
};

/// Highest speed of a trace sample [m/s]: 150 m/s (540 km/h), beyond any road vehicle's.
inline constexpr double kTraceMaxSpeed_mps = 150.0;
/// Latest time of a trace sample [s]: one day, the longest batch run (sim::kMaxRunTime_s).
inline constexpr double kTraceMaxTime_s = 86400.0;

/// A sample value beyond its physical range (docs/interface.md "Trace files"): which value, what
/// was found and what is allowed, in the words of an error line.
struct TraceRangeProblem {
  enum class Value { kTime, kSpeed };
  Value value = Value::kTime;
  std::string found, allowed;
};

/// The range checks of one sample beyond the reader's own (first time 0, times increasing,
/// speed >= 0, |grade| < 1): a time after kTraceMaxTime_s, a speed above kTraceMaxSpeed_mps.
std::vector<TraceRangeProblem> trace_range_problems(const TracePoint& p);

/// Speed against time, piecewise linear between samples, held beyond the ends. The distance is
/// the exact integral of the interpolated speed (trapezoids), so that grade(s) and the speed
/// meet where the trace says.
class Trace {
 public:
  /// At least two points, t_s strictly increasing from 0 to at most kTraceMaxTime_s, speeds in
  /// [0, kTraceMaxSpeed_mps], grades in (−1, 1) (std::invalid_argument otherwise; the reader
  /// io::read_trace_csv says which row).
  explicit Trace(std::vector<TracePoint> points);

  double end_s() const { return pts_.back().t_s; }  ///< time of the last sample [s]
  double length_m() const { return dist_.back(); }  ///< distance of the whole trace [m]
  const std::vector<TracePoint>& points() const { return pts_; }
  const std::vector<double>& distance_m() const { return dist_; }  ///< at each sample [m]

  double speed_at(double t_s) const;  ///< interpolated speed [m/s]
  /// Slope of the segment that holds t (the one starting at t on a sample) [m/s²]; 0 beyond
  /// the ends.
  double accel_at(double t_s) const;
  double distance_at(double t_s) const;  ///< distance covered by the trace by t [m]
  /// Lowest and highest interpolated speed over [t0, t1] (clipped to the trace) [m/s].
  std::pair<double, double> speed_range(double t0_s, double t1_s) const;
  /// Whether any sample has a grade other than 0.
  bool has_grade() const;

 private:
  std::size_t segment(double t_s) const;  ///< index i with t_i <= t < t_{i+1} (clamped)
  std::vector<TracePoint> pts_;
  std::vector<double> dist_;
};

/// Half width of the EPA speed-tolerance band: 2 mph [m/s].
inline constexpr double kBandSpeed_mps = 2.0 * 0.44704;
/// Half width of the band in time: 1 s [s].
inline constexpr double kBandTime_s = 1.0;

/// The EPA speed-tolerance band around a trace at time t (docs/model.md §7.2): [lowest trace
/// speed over [t − 1 s, t + 1 s] − 2 mph, highest + 2 mph] (the window clipped to the trace)
/// [m/s].
std::pair<double, double> speed_band_mps(const Trace& trace, double t_s);

/// The straight road a trace run gets when its scenario names no route: curvature 0, μ and f
/// of `base`, the grade of the trace at the vehicle's distance (the trace's own distance);
/// endless, so that the run ends with the trace's time, not a road's end.
class TraceGradeRoute final : public Route {
 public:
  TraceGradeRoute(const Trace& trace, RoadPoint base);
  RoadPoint at(double s_m) const override;
  double length_m() const override;

 private:
  std::vector<double> s_, grade_;  // the trace's distinct distances and their grades
  RoadPoint base_;
};

}  // namespace iwdsim::core
