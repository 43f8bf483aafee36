// Campaign plans (docs/campaigns.md "Plan files"): a base scenario, the routes (seeds, road
// presets) and the design points (a grid or a Latin-hypercube sample over scenario keys by
// their dotted paths). Each (design point, road, seed) is one job.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/scenario.hpp"

namespace iwdsim::campaign {

/// One design point: the scenario keys it sets, in the plan's order, as `--set` would.
struct DesignPoint {
  io::Overrides values;  ///< (dotted key path, value as YAML scalar text)
};

/// One free variable of a Latin-hypercube sample: a number between its bounds.
struct LhsVariable {
  std::string key;
  double min = 0.0, max = 0.0;
};

/// A validated plan, ready to enumerate its jobs.
struct Plan {
  std::string file;                     ///< as the user named it
  std::filesystem::path scenario_path;  ///< base scenario, resolved against the plan's folder
  std::vector<std::uint64_t> seeds;     ///< routes, in the plan's order (no repeats)
  /// Road presets given as `route.road`, in order; empty: the base scenario's route.
  std::vector<std::string> roads;
  /// Names of the design keys (the columns of campaign.csv), in order.
  std::vector<std::string> design_keys;
  std::vector<DesignPoint> points;  ///< at least one (the base scenario when no design is given)
  /// Extra overrides applied to every job before its design point's (the plan's `set:`).
  io::Overrides set;
  /// SHA-256 of the plan's bytes and of the base scenario as resolved: what the campaign's
  /// folder is tied to.
  std::string hash;
  /// Handling maps the campaign measures: one per distinct vehicle (and environment) that the
  /// automatic driver drives, whichever jobs run where (each process measures each once).
  std::size_t handling_maps = 0;

  std::size_t jobs() const;
  std::size_t routes_per_point() const;
};

/// One job of a plan: its number in job order, and what it runs.
struct Job {
  std::size_t index = 0;  ///< 0-based, design point major, then road, then seed
  std::size_t point = 0;  ///< design point
  std::size_t road = 0;   ///< into Plan::roads (0 when roads is empty)
  std::uint64_t seed = 0;
};

/// The job with number `index` (< plan.jobs()).
Job job_at(const Plan& plan, std::size_t index);

/// The overrides that make job `j`'s scenario from the base scenario: the plan's `set:`, the
/// road, the design point's keys, and `output.rate_hz: 0` (no per-job time series).
io::Overrides job_overrides(const Plan& plan, const Job& j);

/// Loads and validates a plan. Every design point's scenario is loaded once (its keys checked
/// as `--set` checks them); a problem is told at the plan's line of the key that caused it.
/// Throws io::InputError with every problem found, before any job runs.
Plan load_plan(const std::filesystem::path& file);

/// Latin-hypercube sample (McKay, Beckman and Conover 1979): `n` points over the variables,
/// each variable's range cut into n equal strata, one point per stratum, at a uniform position
/// inside it; the strata of the variables paired by independent permutations. Deterministic
/// for a given seed (its own generator).
std::vector<std::vector<double>> latin_hypercube(const std::vector<LhsVariable>& vars,
                                                 std::size_t n, std::uint64_t seed);

}  // namespace iwdsim::campaign
