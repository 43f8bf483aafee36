// Batch runs (SPEC §5, §8): drive a scenario frame by frame through core::Simulator, record
// timeseries.csv at output.rate_hz and write summary.json, all atomically.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/simulator.hpp"
#include "io/scenario.hpp"

namespace iwdsim::io {

/// Progress report during a run (called about twice a second once a run has lasted 1 s).
struct Progress {
  double t_s = 0, distance_m = 0, fraction = 0;  ///< fraction of the stop condition reached
};

struct BatchOptions {
  std::function<void(const Progress&)> progress;
};

/// Result of a run: the summary as written, and the solver statistics.
struct BatchResult {
  nlohmann::json summary;
  core::SolverStats stats;
  std::filesystem::path out_dir;
};

/// Energy balance of a state (SPEC §8 `energy.balance_error`): motor mechanical energy against
/// the change of kinetic energy plus every dissipation and the grade work, relative to the
/// energy throughput (half the sum of the absolute values of all terms).
struct EnergyBalance {
  double motor_mech_j = 0, kinetic_change_j = 0, gear_j = 0, rolling_j = 0, aero_j = 0, slip_j = 0,
         turning_j = 0, grade_j = 0, brake_j = 0;
  double residual_j = 0, relative_error = 0;
};
EnergyBalance energy_balance(const core::VehicleModel& m, const std::vector<double>& y0,
                             const std::vector<double>& y1);

/// Runs the scenario, writing into out_dir (created if needed). Throws core::NumericalError
/// (nothing is left half-written) or std::runtime_error on I/O failure.
BatchResult run_batch(const Scenario& s, const std::filesystem::path& out_dir,
                      const BatchOptions& opt = {});

}  // namespace iwdsim::io
