// Stop rules of a run (docs/interface.md "stop"): objects the session asks after each frame,
// each saying why it stops.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/vehicle_model.hpp"
#include "sim/frame.hpp"
#include "sim/scenario.hpp"
#include "sim/statistics.hpp"

namespace iwdsim::sim {

/// What a stop rule sees: the state after the last frame (or the initial state) and the
/// statistics so far.
struct StopContext {
  double t_s = 0.0;
  core::StateView state;
  const RunStatistics* statistics = nullptr;
};

class StopRule {
 public:
  virtual ~StopRule() = default;
  /// The reason to stop now, or nothing. Called once before the first frame and after each.
  virtual std::optional<std::string> check(const StopContext& c) = 0;
  /// Share of the way to this rule's end [0, 1] (for progress reports; 0 when unknown).
  virtual double fraction(const StopContext& c) const = 0;
  virtual std::unique_ptr<StopRule> clone() const = 0;
  /// What a rule watches and the run's result reports, from the rules that watch it: where the
  /// running average settled [m] (< 0 while it has not; ConvergenceStop) and the lowest state of
  /// charge seen at a frame end [-] (BatteryEmptyStop). nullopt from every other rule.
  virtual std::optional<double> settled_at_m() const { return std::nullopt; }
  virtual std::optional<double> lowest_soc() const { return std::nullopt; }
};

/// Stops once the distance travelled reaches `limit_m`, giving `reason`.
class DistanceStop final : public StopRule {
 public:
  DistanceStop(double limit_m, std::string reason)
      : limit_m_(limit_m), reason_(std::move(reason)) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext& c) const override;
  std::unique_ptr<StopRule> clone() const override { return std::make_unique<DistanceStop>(*this); }

 private:
  double limit_m_;
  std::string reason_;
};

/// Stops once the simulated time reaches `limit_s`, giving `reason`.
class TimeStop final : public StopRule {
 public:
  explicit TimeStop(double limit_s, std::string reason = kTimeReached)
      : limit_s_(limit_s), reason_(std::move(reason)) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext& c) const override;
  std::unique_ptr<StopRule> clone() const override { return std::make_unique<TimeStop>(*this); }

  static constexpr const char* kTimeReached = "time reached";
  /// The end of a trace run's trace (docs/model.md §7.1).
  static constexpr const char* kEndOfTrace = "end of trace";
  /// The bound of a run without stop.time_s (default_time_limit_s).
  static constexpr const char* kDefaultLimit = "default time limit reached";

 private:
  double limit_s_;
  std::string reason_;
};

/// Stops with "no progress" when the furthest point reached along the route has moved less than
/// `min_gain_m` in the last `window_s` of simulated time (a vehicle that cannot move, a driver
/// that does not drive): the mark (t, furthest s) moves on each time the furthest point has
/// gained `min_gain_m` since it, and the rule fires `window_s` after the last move.
class NoProgressStop final : public StopRule {
 public:
  static constexpr double kWindow_s = 120.0;
  static constexpr double kMinGain_m = 1.0;
  static constexpr const char* kReason = "no progress";
  explicit NoProgressStop(double window_s = kWindow_s, double min_gain_m = kMinGain_m)
      : window_s_(window_s), min_gain_m_(min_gain_m) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext&) const override { return 0.0; }
  std::unique_ptr<StopRule> clone() const override {
    return std::make_unique<NoProgressStop>(*this);
  }

 private:
  double window_s_, min_gain_m_;
  bool started_ = false;
  double mark_t_s_ = 0.0, mark_s_m_ = 0.0, furthest_m_ = 0.0;
};

/// Stops when the battery's state of charge has fallen to `soc_min` (docs/model.md §8): the
/// battery is empty; or, before a frame, when the terminal power the battery must give even at
/// a torque factor of 0 (the auxiliary load and the motors' losses at zero torque) is beyond what
/// the next frame allows (core::battery_frame_limits): the charge left above soc_min (empty), or
/// the discharge limit (overloaded). After each frame it also checks the terminal energy the
/// frame drew against that frame's limit: the torque factor holds the limit at every evaluation
/// while the power at zero torque stays below it, but those losses grow with the wheel speeds
/// within a frame (a long frame downhill), and a frame whose average went beyond its limit stops
/// the run as overloaded (before its state of charge, which may then be below soc_min, is told
/// as empty). Charging needs no such check: the power at zero torque is never negative. Keeps the
/// lowest state of charge seen at a frame end.
class BatteryEmptyStop final : public StopRule {
 public:
  BatteryEmptyStop(std::shared_ptr<const core::VehicleDef> vehicle, double frame_s)
      : vehicle_(std::move(vehicle)),
        model_(std::make_shared<const core::VehicleModel>(*vehicle_, core::Environment{})),
        frame_s_(frame_s) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext&) const override { return 0.0; }
  std::unique_ptr<StopRule> clone() const override {
    return std::make_unique<BatteryEmptyStop>(*this);
  }
  std::optional<double> lowest_soc() const override { return lowest_; }
  static constexpr const char* kReason = "battery empty";
  static constexpr const char* kOverloaded = "battery overloaded";
  /// A state of charge this close above soc_min is at it (the frame that the charge left limits
  /// ends there up to rounding) [-].
  static constexpr double kSocTolerance = 1e-9;
  /// A frame's terminal energy may pass its limit × its length by this share and this much
  /// (the integrator's error on the limit's own power, far below any overload) [-], [J].
  static constexpr double kEnergyTolerance = 1e-6;
  static constexpr double kEnergyTolerance_j = 1e-3;

 private:
  /// The overload of the frame that ended at `c`, nothing when it kept its limit.
  std::optional<std::string> frame_overload(const StopContext& c) const;

  std::shared_ptr<const core::VehicleDef> vehicle_;
  /// The vehicle's model, for the drive's losses at zero torque (core::battery_idle_demand_w).
  std::shared_ptr<const core::VehicleModel> model_;
  double frame_s_;
  double lowest_ = 1e300;
  double frame_limit_w_ = -1.0;  ///< discharge limit of the frame after the last check [W]
  double frame_start_s_ = 0.0;   ///< its start [s]
  double discharged_j_ = 0.0;    ///< terminal energy drawn until its start [J]
};

/// Stops with "rolled back" when the vehicle has gone backwards along the route (signed s,
/// docs/model.md §1) more than `behind_m` below the furthest point it reached, or below
/// `-behind_start_m` (behind the start): a vehicle that cannot climb the grade says so instead
/// of counting the way back as distance.
class RollBackStop final : public StopRule {
 public:
  static constexpr double kBehind_m = 5.0;
  static constexpr double kBehindStart_m = 1.0;
  static constexpr const char* kReason = "rolled back";
  explicit RollBackStop(double behind_m = kBehind_m, double behind_start_m = kBehindStart_m)
      : behind_m_(behind_m), behind_start_m_(behind_start_m) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext&) const override { return 0.0; }
  std::unique_ptr<StopRule> clone() const override { return std::make_unique<RollBackStop>(*this); }

 private:
  double behind_m_, behind_start_m_;
  double furthest_m_ = -1e300;
};

/// Stops when the running average speed v̄ = s/t has settled: sampled every metre, its range
/// (max − min) over the last window_m is below tolerance_kmh, once past min_distance_m. Not
/// the report's "settled distance" (within ± settle_tolerance of the final value, known only
/// at the end: analysis::RunningAverage), which is another definition.
class ConvergenceStop final : public StopRule {
 public:
  explicit ConvergenceStop(ConvergenceSpec spec) : spec_(spec) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext&) const override { return 0.0; }
  std::unique_ptr<StopRule> clone() const override {
    return std::make_unique<ConvergenceStop>(*this);
  }
  /// Distance where the average settled [m]; < 0 while it has not.
  std::optional<double> settled_at_m() const override { return settled_at_m_; }

 private:
  ConvergenceSpec spec_;
  std::deque<std::pair<double, double>> samples_;  // (distance [m], v̄ [km/h])
  double next_sample_m_ = 0.0;
  double settled_at_m_ = -1.0;
};

/// Longest simulated time of a batch run [s]: one day. stop.time_s and a trace's end are at most
/// this (docs/interface.md "Scenario files"), and the default time limit stops at it.
inline constexpr double kMaxRunTime_s = 86400.0;

/// Simulated-time bound of a run without stop.time_s [s]: max(600 s, 10 s per metre of the
/// distance where the run stops: stop.distance_m, the route's end or convergence.max_distance_m,
/// whichever is nearest), at most kMaxRunTime_s.
double default_time_limit_s(const Scenario& s);

/// The rules of a scenario, in the order they are asked: convergence, distance, rolled back, no
/// progress, time (a trace run's: the trace's end, or stop.time_s when sooner, without the
/// no-progress rule: a trace may stand still for minutes). Every run that is not open-ended (a
/// person at the controls, iwdsim drive) is bounded: it gets the rolled-back rule, and without
/// stop.time_s the no-progress rule and the default time limit (docs/interface.md "stop"). Throws
/// std::runtime_error when the run would have no end.
std::vector<std::unique_ptr<StopRule>> make_stop_rules(const Scenario& s);

}  // namespace iwdsim::sim
