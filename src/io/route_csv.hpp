// Route files (docs/model.md §6.3): CSV with header s_m,curvature_per_m,grade,mu,f (extra
// columns allowed), linearly interpolated in s.
#pragma once

#include <filesystem>
#include <memory>

#include "core/route.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Largest bank angle a route file may give [rad] (0.5 rad, 28.6°: beyond any road's
/// superelevation; docs/model.md §6.3).
inline constexpr double kMaxRouteBank_rad = 0.5;

/// Reads a route CSV; bad rows (non-numbers, μ <= 0, f < 0, s not increasing) and missing
/// columns become diagnostics. Returns null when there were problems.
std::unique_ptr<core::TableRoute> read_route_csv(const std::filesystem::path& file,
                                                 Diagnostics& diag);

}  // namespace iwdsim::io
