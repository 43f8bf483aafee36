// The typed result of a run (docs/interface.md "summary.json"): what io turns into
// summary.json and requirements.csv.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/drive_quality.hpp"
#include "analysis/duty.hpp"
#include "core/simulator.hpp"

namespace iwdsim::sim {

/// Energy balance of the run (docs/model.md §2, summary.json `energy.balance`): the motors'
/// mechanical energy against the change of kinetic energy plus every dissipation and the
/// grade work, relative to the throughput (half the sum of the absolute values of all terms).
/// All from the ODE's energy integrals [J].
struct EnergyBalance {
  double motor_mech_j = 0, kinetic_change_j = 0, gear_j = 0, rolling_j = 0, aero_j = 0, slip_j = 0,
         turning_j = 0, grade_j = 0, brake_j = 0;
  double residual_j = 0, relative_error = 0;
};

/// The motors' electrical side from the ODE's energy integrals [J].
struct MotorEnergy {
  double mech_j = 0;   ///< ∫ Σ T ω dt
  double elec_j = 0;   ///< ∫ Σ (T ω + P_loss) dt
  double regen_j = 0;  ///< ∫ Σ max(−T ω, 0) dt
  double loss_j = 0;   ///< ∫ Σ P_loss dt
};

/// Heat balance of the cooling loop (docs/model.md §4): motor heat = heat stored in coolant
/// and motor nodes + heat rejected by the radiator [J].
struct HeatBalance {
  double loss_j = 0, stored_j = 0, rejected_j = 0;
  double relative_error = 0;
};

/// The battery over the run (docs/model.md §8), from its ODE states [J]. The balance: the
/// energy drawn from storage, capacity · (SOC_0 − SOC_1), against the motors' net electrical
/// energy, the auxiliary load and the battery's loss, relative to half their absolute sum.
struct BatteryResult {
  double capacity_j = 0, soc_initial = 0, soc_final = 0, soc_lowest = 0;
  double drawn_j = 0;       ///< capacity · (SOC_0 − SOC_1): stored energy used (< 0: gained)
  double discharged_j = 0;  ///< ∫ max(P_t, 0) dt at the terminal
  double charged_j = 0;     ///< ∫ max(−P_t, 0) dt at the terminal
  double loss_j = 0, auxiliary_j = 0;
  double motor_elec_j = 0;  ///< ∫ Σ (T ω + P_loss) dt
  double residual_j = 0, relative_error = 0;
};

/// Outcome of the convergence stop rule.
struct ConvergenceOutcome {
  bool converged = false;
  double distance_m = 0;  ///< where it settled, or the distance driven when it did not
  double window_m = 0, tolerance_kmh = 0;
};

struct RunResult {
  std::string scenario_file, route_description, vehicle_name, driver;
  std::uint64_t seed = 0;
  std::string stop_reason;
  std::optional<ConvergenceOutcome> convergence;
  double distance_m =
      0.0;  ///< signed arc length along the route at the end [m] (< 0 behind the start)
  double duration_s = 0.0;  ///< simulated time [s]
  double max_speed_mps = 0.0;
  MotorEnergy motors;
  EnergyBalance energy;
  std::optional<HeatBalance> heat;       ///< without a cooling loop: none
  std::optional<BatteryResult> battery;  ///< without a battery: none
  core::SolverStats solver;              ///< wall_s: the whole run loop
  analysis::Results duty;                ///< motors, axles, windows, histograms, running average
  analysis::Config duty_config;
  /// The run's own checks that failed (sim/run_checks.hpp), one sentence each; summary.json
  /// `warnings`, and `warning: ...` lines on stderr.
  std::vector<std::string> warnings;
  /// A trace run's drive quality against its trace (docs/model.md §7.2); none for other runs.
  std::optional<analysis::DriveQuality> drive_quality;
  analysis::RoadLoad road_load;  ///< the road-load terms drive_quality was computed with
  double average_speed_mps() const { return duration_s > 0 ? distance_m / duration_s : 0.0; }
  /// Stored energy drawn from the battery per distance [kWh/km]; 0 without a battery.
  double battery_kwh_per_km() const {
    return battery && distance_m > 0 ? battery->drawn_j * (1.0 / 3.6e6) / (distance_m / 1e3) : 0.0;
  }
  /// Net electrical energy of the motors per distance [kWh/km].
  double kwh_per_km() const {
    return distance_m > 0 ? motors.elec_j * (1.0 / 3.6e6) / (distance_m / 1e3) : 0.0;
  }
};

/// Energy balance between two states of `model` (docs/model.md §2).
EnergyBalance energy_balance(const core::VehicleModel& model, const std::vector<double>& y0,
                             const std::vector<double>& y1);

}  // namespace iwdsim::sim
