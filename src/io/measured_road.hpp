// Measured roads for `iwdsim road fit` (docs/routes.md "Fitting road statistics"): one loader
// that dispatches on the file's extension and gives tabulated routes.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "core/route.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Loads the measured roads of a file, by its extension:
/// - `.csv`: an iwdsim route CSV (io::read_route_csv, docs/model.md §6.3), one road;
/// - `.gpx`: a GPS track (docs/routes.md §8), projected and smoothed with the default smoothing
///   of `route: { gps: ... }`, one road;
/// - `.xodr`: an OpenDRIVE file (docs/routes.md §7), every road that is not a junction's
///   connecting road, each on its reference line (lane 0), one road each.
/// Another extension, or a file that fails to read, is recorded in `diag` (file, what was
/// found, what is allowed) and gives none.
std::vector<std::shared_ptr<const core::TableRoute>> load_measured_roads(
    const std::filesystem::path& file, Diagnostics& diag);

}  // namespace iwdsim::io
