// Measured roads for `iwdsim road fit` (docs/routes.md "Fitting road statistics"): one loader
// that dispatches on the file's extension and gives a tabulated route.
#pragma once

#include <filesystem>
#include <memory>

#include "core/route.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Loads a measured road: `.csv` is an iwdsim route CSV (io::read_route_csv, docs/model.md
/// §6.3). Another extension, or a file that fails to read, is recorded in `diag` (file, what was
/// found, what is allowed) and gives null.
std::shared_ptr<const core::TableRoute> load_measured_road(const std::filesystem::path& file,
                                                           Diagnostics& diag);

}  // namespace iwdsim::io
