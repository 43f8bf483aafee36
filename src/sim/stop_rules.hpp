// Stop rules of a run (docs/interface.md "stop"): objects the session asks after each frame,
// each saying why it stops.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

/// Stops once the simulated time reaches `limit_s`.
class TimeStop final : public StopRule {
 public:
  explicit TimeStop(double limit_s) : limit_s_(limit_s) {}
  std::optional<std::string> check(const StopContext& c) override;
  double fraction(const StopContext& c) const override;
  std::unique_ptr<StopRule> clone() const override { return std::make_unique<TimeStop>(*this); }

 private:
  double limit_s_;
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
  double settled_at_m() const { return settled_at_m_; }

 private:
  ConvergenceSpec spec_;
  std::deque<std::pair<double, double>> samples_;  // (distance [m], v̄ [km/h])
  double next_sample_m_ = 0.0;
  double settled_at_m_ = -1.0;
};

/// The rules of a scenario, in the order they are asked: convergence, distance, time. Throws
/// std::runtime_error when the run would have no end.
std::vector<std::unique_ptr<StopRule>> make_stop_rules(const Scenario& s);

}  // namespace iwdsim::sim
