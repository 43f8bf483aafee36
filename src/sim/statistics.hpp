// Running statistics of a run, fed once per frame (docs/report.md §1): the one source of every
// figure in summary.json, the report and the window's dashboard.
#pragma once

#include "analysis/duty.hpp"
#include "core/vehicle_model.hpp"
#include "sim/frame.hpp"
#include "sim/run_checks.hpp"

namespace iwdsim::sim {

/// The duty analysis of the motors and the cooling loop (analysis::DutyAnalyzer), fed from
/// each completed frame, with live figures for a dashboard. Copyable (snapshots).
class RunStatistics {
 public:
  /// `initial`: the state the run starts from, the analysis's first sample of the temperatures
  /// and the speed (a run of no frame reports it). `edges`: where the road ends on either side
  /// of the route's line (the run's checks, RunTally).
  RunStatistics(const core::VehicleModel& model, const analysis::Config& config,
                const core::StateView& initial, RoadEdges edges);

  /// Adds one completed frame.
  void add(const FrameEnd& frame);

  /// Live figures after the last frame.
  double running_average_mps() const { return duty_.running_average_mps(); }  ///< v̄ = s/t
  double max_speed_mps() const { return duty_.max_speed_mps(); }
  long frames() const { return frames_; }

  /// The duty analysis over all frames so far.
  analysis::Results results() const { return duty_.finish(); }
  const analysis::Config& config() const { return duty_.config(); }
  /// What the run's checks counted (wheels lifted, time off the road).
  const RunTally& tally() const { return tally_; }

  /// From now on, keep the forward speed every `period_s` of simulated time (t = 0, period,
  /// 2 period, …; linear between frame ends), starting with `initial` at t = 0: the driven speed
  /// of a trace run's drive-quality metrics (docs/model.md §7.2).
  void log_speed(double period_s, const core::StateView& initial);
  /// The speeds kept [m/s] (empty unless log_speed was called).
  const std::vector<double>& speed_log_mps() const { return speed_log_; }

 private:
  analysis::DutyAnalyzer duty_;
  analysis::FrameSample sample_;
  std::vector<int> motor_of_wheel_;
  RunTally tally_;
  RoadEdges edges_;
  long frames_ = 0;
  std::vector<double> speed_log_;
  double log_period_s_ = 0.0, last_t_s_ = 0.0, last_vx_mps_ = 0.0;
};

}  // namespace iwdsim::sim
