// Trace-following driver (docs/model.md §7.1): the driver of a chassis-dynamometer test, who
// follows a speed trace against time with a short preview, feed-forward of the trace's
// acceleration and of the vehicle's resistance, and PI feedback on the speed error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/driver.hpp"
#include "core/param_table.hpp"
#include "core/trace.hpp"

namespace iwdsim::driver {

/// Parameters of the trace driver; keys of a scenario's `driver:` mapping of type trace.
/// Keys, ranges and docs: trace_driver_params() (`iwdsim check --list driver`).
struct TraceDriverParams {
  /// How far ahead on the trace the driver aims [s]: the speed and acceleration of the trace at
  /// t + preview_s are the target (a dynamometer driver's reaction; no look-ahead beyond).
  double preview_s = 0.3;
  double speed_gain_per_s = 2.0;      ///< acceleration asked per m/s of speed error [1/s]
  double integral_gain_per_s2 = 0.5;  ///< integral action per m/s of error and second [1/s²]
  double integral_limit_mps2 = 1.0;   ///< largest acceleration the integral may add [m/s²]
  double brake_gain = 1.0;  ///< friction brake per unit of force demand beyond regeneration [-]
  double pedal_rate_per_s = 5.0;  ///< fastest change of h and of brake [1/s]
  double hold_brake = 0.3;        ///< friction brake held while the trace stands still [-]
};

/// The parameter table (defaults: TraceDriverParams{}).
const core::ParamTable<TraceDriverParams>& trace_driver_params();
/// Every field against the table, as "KEY: found ...; allowed ..." lines (key paths driver.…).
std::vector<std::string> validate(const TraceDriverParams& p);
/// Every row with its key path `driver.…` (`iwdsim check --list driver`).
std::vector<core::ParamInfo> trace_driver_param_list();

class TraceDriver final : public core::Driver {
 public:
  /// Its timeseries.csv columns (sim/schema.hpp names them for the report) [km/h].
  static constexpr const char* kTraceSpeedColumn = "trace_speed_kmh";
  static constexpr const char* kTargetSpeedColumn = "driver_target_speed_kmh";
  static constexpr const char* kBandLowColumn = "trace_band_low_kmh";
  static constexpr const char* kBandHighColumn = "trace_band_high_kmh";

  /// Throws std::invalid_argument for parameters out of their ranges or no trace.
  TraceDriver(TraceDriverParams p, std::shared_ptr<const core::Trace> trace);
  core::DriverInput command(const core::Observation& obs) override;
  std::string describe() const override { return "trace"; }
  std::vector<std::string> channel_names() const override;
  void channels(double* out) const override;
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<TraceDriver>(*this);
  }
  const core::Trace& trace() const { return *trace_; }

 private:
  TraceDriverParams p_;
  std::shared_ptr<const core::Trace> trace_;
  core::DriverInput last_;
  double integral_mps2_ = 0.0;
  // channels after the last command
  double trace_mps_ = 0.0, target_mps_ = 0.0, band_lo_mps_ = 0.0, band_hi_mps_ = 0.0;
};

}  // namespace iwdsim::driver
