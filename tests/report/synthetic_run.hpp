// A synthetic run directory (summary.json, timeseries.csv, route.csv, requirements.csv) for the
// report tests that need a long run quickly (the 100 km report): a point-mass 8x8 on a winding
// soil road.
#pragma once

#include <filesystem>

namespace iwdsim::testing {

struct SyntheticRunOptions {
  double length_m = 2000.0;    ///< route length [m]
  double frame_s = 0.01;       ///< analysis frame [s]
  double output_rate_hz = 50;  ///< timeseries.csv rows per second; 0: no timeseries.csv
  unsigned seed = 1;
};

/// Writes the run directory `dir` (created). The motors follow a quasi-static longitudinal
/// model with the eq. (2) envelope and the losses of docs/model.md §2.3; the coolant follows the
/// loop of §4 (explicit Euler).
/// Every analysed frame goes through analysis::DutyAnalyzer, as in the batch runner.
void write_synthetic_run(const std::filesystem::path& dir, const SyntheticRunOptions& options);

}  // namespace iwdsim::testing
