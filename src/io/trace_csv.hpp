// Speed-trace files (docs/model.md §7.1, docs/interface.md "Trace files"): CSV with a time
// column (cycSecs or t_s) [s], a speed column (cycMps or speed_mps) [m/s] and optionally a grade
// column (cycGrade or grade) [-]; other columns are ignored.
#pragma once

#include <filesystem>
#include <memory>

#include "core/trace.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Reads a trace CSV. Refused, each with file, line, column, what was found and what is
/// allowed: a missing time or speed column, a non-numeric or missing value, a first time other
/// than 0, a time not after the previous one (decreasing or repeated), a negative speed, a grade
/// outside (−1, 1), fewer than two rows. Returns null when there were problems.
std::shared_ptr<const core::Trace> read_trace_csv(const std::filesystem::path& file,
                                                  Diagnostics& diag);

}  // namespace iwdsim::io
