// Road files written by `iwdsim road fit` (docs/routes.md "Fitting road statistics"): every key
// that io::read_road reads, with units in comments, numbers in shortest round-trip form.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "road/road_fit.hpp"

namespace iwdsim::io {

/// A measured road a fit was made from.
struct FitSource {
  std::string file;    ///< as the user named it
  std::string sha256;  ///< of its bytes
  double length_m = 0.0;
};

/// The road file of `fit.road`: a header saying how it was made, `source:` naming every input
/// file with its SHA-256 and `surface_from` (where μ and f come from), and the fit's residuals
/// as comments. io::read_road reads it back to the same RoadDef.
std::string fitted_road_text(const road::RoadFit& fit, const road::FitOptions& options,
                             const std::vector<FitSource>& sources,
                             const std::string& surface_from);

/// Writes `text` to `file` atomically (temporary name beside it, renamed).
void write_road_file(const std::filesystem::path& file, const std::string& text);

}  // namespace iwdsim::io
