// Scenario YAML files (docs/interface.md): vehicle, route, driver, environment, solver, stop,
// output.
// Vehicles and roads may be inline or file paths, resolved relative to the scenario file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/driver.hpp"
#include "core/route.hpp"
#include "core/simulator.hpp"
#include "core/vehicle_params.hpp"
#include "driver/auto_driver.hpp"
#include "sim/scenario.hpp"

namespace iwdsim::io {

/// The largest seed of a generated route (`route.seed`, `--seed`).
inline constexpr long kMaxSeed = 2147483647;

using Overrides = std::vector<std::pair<std::string, std::string>>;

// The scenario types live in the session layer (plain data); io reads them from YAML.
using sim::ConvergenceSpec;
using sim::DriverSpec;
using sim::OutputSpec;
using sim::Scenario;
using sim::StopSpec;

/// Loads and validates a scenario; throws InputError with every problem found.
/// `seed` (from --seed) replaces the route's seed.
Scenario load_scenario(const std::filesystem::path& file, const Overrides& overrides,
                       std::optional<std::uint64_t> seed = std::nullopt);

/// A scenario from YAML text (a script's scenario; the Python module's Scenario.from_dict), told
/// in diagnostics as the file `name`, its relative paths resolved against `dir`; otherwise as
/// load_scenario.
Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::filesystem::path& dir, const Overrides& overrides,
                            std::optional<std::uint64_t> seed = std::nullopt);

/// Validates any iwdsim YAML file (scenario, vehicle or road, told apart by their keys);
/// returns a one-line description of what it is. Throws InputError.
std::string check_file(const std::filesystem::path& file);

}  // namespace iwdsim::io
