// The page of a road fit's check (docs/routes.md "Fitting road statistics"): the measured road's
// statistics against the 2.5–97.5 % band of routes generated from the fitted file, as a table
// and as SVG figures, in the run report's style, self-contained and offline.
#pragma once

#include <string>

#include "road/road_fit.hpp"

namespace iwdsim::report {

/// The page as HTML text: `title` in its header, `road_file` named as the fitted file.
std::string road_fit_page(const road::FitCheck& check, const road::RoadFit& fit,
                          const std::string& title, const std::string& road_file);

}  // namespace iwdsim::report
