// Names of the output contract (docs/interface.md): the columns of timeseries.csv and the keys
// of summary.json. The writers in io, the report and its JavaScript take their names from here.
#pragma once

#include <string>
#include <vector>

#include "core/vehicle_model.hpp"
#include "driver/trace_driver.hpp"

namespace iwdsim::sim::schema {

// timeseries.csv: one row per recorded frame start, then the final state.
inline constexpr const char* kTime = "t_s";
inline constexpr const char* kDistance = "s_m";
inline constexpr const char* kSpeedKmh = "speed_kmh";
/// A trace run's driver columns (driver::TraceDriver): the trace, the driver's target and the EPA
/// band at each row [km/h].
inline constexpr const char* kTraceSpeedKmh = driver::TraceDriver::kTraceSpeedColumn;
inline constexpr const char* kTargetSpeedKmh = driver::TraceDriver::kTargetSpeedColumn;
inline constexpr const char* kBandLowKmh = driver::TraceDriver::kBandLowColumn;
inline constexpr const char* kBandHighKmh = driver::TraceDriver::kBandHighColumn;
/// Body and input columns, in file order.
inline const std::vector<std::string>& base_columns() {
  static const std::vector<std::string> c = {"t_s",
                                             "s_m",
                                             "x_m",
                                             "y_m",
                                             "yaw_rad",
                                             "vx_mps",
                                             "vy_mps",
                                             "yaw_rate_radps",
                                             "speed_kmh",
                                             "h",
                                             "steer_wheel_rad",
                                             "brake"};
  return c;
}

/// Per-wheel quantities; the column name is prefix + wheel name + suffix ("motor_torque_1L_nm").
enum class WheelColumn {
  kOmega,
  kMotorTorque,
  kMotorSpeed,
  kLoad,
  kForceX,
  kForceY,
  kSlip,
  kMotorLoss,
  kCoolantOutlet,    ///< T2 of the wheel's motor (cooling loop)
  kWinding,          ///< winding model
  kStator,           ///< winding model
  kInverterPlate,    ///< inverter model: the cold plate (docs/model.md §4.3)
  kInverterCoolant,  ///< inverter model: the inverter's coolant node
};
/// `{prefix, suffix}` of a wheel column ("motor_torque_", "_nm").
std::pair<std::string, std::string> wheel_column_parts(WheelColumn c);
std::string wheel_column(WheelColumn c, const std::string& wheel);
/// The per-wheel columns recorded for every wheel, in file order.
inline constexpr WheelColumn kEveryWheel[] = {WheelColumn::kOmega,      WheelColumn::kMotorTorque,
                                              WheelColumn::kMotorSpeed, WheelColumn::kLoad,
                                              WheelColumn::kForceX,     WheelColumn::kForceY,
                                              WheelColumn::kSlip,       WheelColumn::kMotorLoss};
inline constexpr const char* kT1 = "t1_c";
inline constexpr const char* kT3 = "t3_c";
inline constexpr const char* kT4 = "t4_c";
inline constexpr const char* kRadiatorHeat = "q_rad_w";
inline constexpr const char* kBatterySoc = "battery_soc";         ///< state of charge [-]
inline constexpr const char* kBatteryPower = "battery_power_kw";  ///< terminal, > 0 discharging
inline constexpr const char* kBatteryLoss = "battery_loss_kw";    ///< heat in the battery
inline constexpr const char* kBatteryTorqueScale = "battery_torque_scale";  ///< limit factor [-]

/// Every column of a run of `model` whose driver records `driver_channels`, in file order.
std::vector<std::string> timeseries_columns(const core::VehicleModel& model,
                                            const std::vector<std::string>& driver_channels);

// summary.json top-level keys.
namespace summary {
inline constexpr const char* kScenario = "scenario";
inline constexpr const char* kRoute = "route";
inline constexpr const char* kSeed = "seed";
inline constexpr const char* kDriver = "driver";  ///< e.g. "auto average", "human (wheel: NAME)"
inline constexpr const char* kStopReason = "stop_reason";
inline constexpr const char* kConvergence = "convergence";
inline constexpr const char* kDistance = "distance_m";
inline constexpr const char* kDuration = "duration_s";
inline constexpr const char* kAverageSpeed = "average_speed_kmh";
inline constexpr const char* kMaxSpeed = "max_speed_kmh";
inline constexpr const char* kEnergy = "energy";
inline constexpr const char* kCoolant = "coolant";
inline constexpr const char* kSolver = "solver";
inline constexpr const char* kMotors = "motors";
inline constexpr const char* kVehicle = "vehicle";
inline constexpr const char* kAnalysis = "analysis";
inline constexpr const char* kRunningAverage = "running_average";
inline constexpr const char* kRequirements = "requirements";
/// The run's own checks that failed, one sentence each (sim/run_checks.hpp); [] when none.
inline constexpr const char* kWarnings = "warnings";
/// A trace run's drive quality (docs/model.md §7.2): SAE J2951 ratings and the EPA band.
inline constexpr const char* kDriveQuality = "drive_quality";
/// The battery (docs/model.md §8); only for a vehicle with one.
inline constexpr const char* kBattery = "battery";
/// The duty verdict against the motor's ratings (docs/motors.md); only for a motor with ratings.
inline constexpr const char* kVerdict = "verdict";
/// Thermal derating (docs/model.md §4.3); only for a vehicle whose winding model derates.
inline constexpr const char* kDerating = "derating";
}  // namespace summary

}  // namespace iwdsim::sim::schema
