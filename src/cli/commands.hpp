// Sub-commands of the iwdsim executable (docs/interface.md). Each lives in its own cmd_*.cpp file.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/simulator.hpp"

namespace iwdsim::cli {

/// Exit statuses of every command (docs/interface.md).
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,    ///< I/O or internal failure
  kExitBadInput = 2,   ///< wrong, missing or out-of-range input
  kExitNumerical = 3,  ///< integration failed (step-size collapse, NaN)
  // 128 + signal (130 SIGINT, 143 SIGTERM): interrupted, earlier results untouched
};

/// `iwdsim route`: typical route from road statistics to CSV / OpenDRIVE (cmd_route.cpp).
void register_route(CLI::App& app, int& status);
/// `iwdsim road fit FILE... -o ROAD.yaml`: road statistics from measured roads (cmd_road.cpp).
void register_road(CLI::App& app, int& status);

void register_run(CLI::App& app, int& status);
/// `iwdsim campaign PLAN.yaml -o DIR` and `iwdsim campaign merge` (cmd_campaign.cpp).
void register_campaign(CLI::App& app, int& status);
/// `iwdsim size PLAN.yaml -o DIR`: the smallest design that meets targets (cmd_size.cpp).
void register_size(CLI::App& app, int& status);
/// `iwdsim check FILE.yaml | --list [vehicle|road|driver]` (cmd_check.cpp).
void register_check(CLI::App& app, int& status);
/// `iwdsim report DIR`: rebuilds DIR/report.html from summary.json, timeseries.csv, route.csv.
void register_report(CLI::App& app, int& status);

/// `--set key.path=value` options as overrides; a malformed one is an InputError naming it.
std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets);

/// The text of `--seed` as a seed: a whole number in the range of a scenario file's `seed:`
/// ([0, 2147483647]); anything else (-1, 1e3, 99999999999999999999) is an InputError naming the
/// option and its text. nullopt when the option was not given.
std::optional<std::uint64_t> parse_seed(const std::optional<std::string>& text);

#ifdef IWDSIM_WINDOW
/// `iwdsim drive SCENARIO.yaml`: the real-time simulator (window/cmd_drive.cpp).
void register_drive(CLI::App& app, int& status);
/// `iwdsim devices [--watch [S]] [--virtual wheel|gamepad]`: the joysticks SDL sees and their live
/// values (window/cmd_devices.cpp; built with IWDSIM_WINDOW).
void register_devices(CLI::App& app, int& status);
#endif

/// What `iwdsim --version` prints: the version, the build id and commit, and the SUNDIALS and
/// (with IWDSIM_WINDOW) SDL versions, linked and built with (version.cpp); lines without the
/// last newline. Needs no display.
std::string version_text();

/// The lines of a numerical failure (exit status 3) on stderr: the simulated time, the state and
/// the last inputs, or — for a failure in a test before the run (the automatic driver's
/// handling-map tests) — which test, told as that test's and not the run's.
void print_numerical_failure(const core::NumericalError& e);

/// Runs `body`, turning InputError into the error lines of docs/interface.md on stderr and exit
/// status 2, core::NumericalError and io::NonFiniteRouteValue into exit status 3,
/// io::Interrupted into 128 + the signal.
int guarded(const std::function<int()>& body);

}  // namespace iwdsim::cli
