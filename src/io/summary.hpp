// summary.json (docs/interface.md "summary.json"): a run's typed result as JSON.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/run_result.hpp"

namespace iwdsim::io {

/// The whole summary of a run: the run's own keys (distance, time, speeds, the ODE's energy
/// and heat integrals, the stop reason, the solver) and the duty analysis (add_analysis).
nlohmann::json summary_json(const sim::RunResult& r);

}  // namespace iwdsim::io
