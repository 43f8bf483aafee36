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
#include "io/yaml_reader.hpp"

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
  /// The plan's folder, absolute: what a design's motor datasheet path is relative to
  /// (kPlanRelativeKeys); empty for a plan not read from a file (paths then as --set takes them).
  std::filesystem::path folder;
  std::vector<std::uint64_t> seeds;  ///< routes, in the plan's order (no repeats)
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

/// The design keys whose values are file paths relative to the plan's folder (docs/campaigns.md
/// §1), not to the vehicle file as `--set` takes them: a motor datasheet.
inline constexpr const char* kPlanRelativeKeys[] = {"vehicle.motor.datasheet"};

/// The overrides that make job `j`'s scenario from the base scenario: the plan's `set:`, the
/// road, the design point's keys (a relative path of kPlanRelativeKeys resolved against
/// plan.folder), and `output.rate_hz: 0` (no per-job time series).
io::Overrides job_overrides(const Plan& plan, const Job& j);

/// Loads and validates a plan. Every design point's scenario is loaded once (its keys checked
/// as `--set` checks them); a problem is told at the plan's line of the key that caused it.
/// Throws io::InputError with every problem found, before any job runs.
Plan load_plan(const std::filesystem::path& file);

/// Where a plan file writes a key that it sets in its jobs' scenarios: a problem of those
/// scenarios with that key is told at this line of the plan.
struct KeySource {
  std::string key;       ///< dotted scenario key path, as --set names it
  std::string key_path;  ///< the plan's own key path, e.g. set.stop.distance_m
  int line = 0;          ///< its line in the plan
};

/// A scenario key that the campaign sets in every job itself (docs/campaigns.md §2): why, and
/// what to write instead; `why` empty when the plan may set the key.
struct OwnedKey {
  std::string why, instead;
};
/// Whether `key` (or the mapping it is in) is set by the campaign in every job: route.seed
/// (seeds:), with `roads_given` route.road (roads:), and in a design (`in_design`)
/// output.rate_hz. A design key or `set:` key the campaign overrides is refused at its line.
OwnedKey campaign_sets_key(const std::string& key, bool roads_given, bool in_design);

/// Whether `k` is a dotted scenario key path (letters, digits, '_' and single '.' between).
bool is_key_path(const std::string& k);

/// The parts of a plan file that campaign and sizing plans share (docs/sizing.md "Plan files"):
/// reads `scenario`, `seeds`, `roads` and `set` from the plan's top-level mapping `m` (of
/// `doc`) into p.file, p.scenario_path, p.seeds, p.roads and p.set, problems into m's
/// diagnostics. Returns where each key of `set:` is.
std::vector<KeySource> read_plan_routes(io::MapReader& m, const io::YamlFile& doc, Plan& p);

/// Adds the problems of `e` (a job scenario's) to `out`, those of a key the plan sets told at
/// the plan's line of that key (`sources`; a road at the plan's `roads:`), each problem once.
void relocate_problems(const io::InputError& e, const io::MapReader& m,
                       const std::vector<KeySource>& sources, io::Diagnostics& out);

/// The scenarios a plan's check loads: (design point, road) pairs, and, for a grid, which of
/// them vary each group of related keys (indices into `cases`).
struct CheckCases {
  std::vector<std::pair<std::size_t, std::size_t>> cases;
  std::vector<std::vector<std::size_t>> groups;
};

/// Loads the scenario of every (design point, road) of `cases.cases` (when empty: every design
/// point with the first road, every road with the first point), with the first seed, once, so
/// that a key the scenario does not have, or a value out of its range, is told at the plan's line
/// (relocate_problems) before any job runs; SIGINT and SIGTERM end it at once (io::Interrupted).
/// Sets p.handling_maps (with `cases.groups`: the product over the groups of the distinct
/// vehicles each group's cases make, the groups' keys being independent) and p.hash (SHA-256 of
/// `file`'s bytes and of the resolved base scenario). `m` is the plan's top-level mapping;
/// `point_sources[k]`, when given, are looked up before `sources` for design point k (a sizing
/// plan tells a grid point's problem at its bound). Throws io::InputError with every problem.
void check_plan(Plan& p, const std::filesystem::path& file, const io::MapReader& m,
                const std::vector<KeySource>& sources,
                const std::vector<std::vector<KeySource>>& point_sources = {},
                CheckCases cases = {});

/// The cases that check a grid (docs/campaigns.md §1): for each group of related keys (keys of
/// one mapping, a section's own keys with its mappings', the solver with the stop and output
/// rules; route keys with the roads), every combination of its values, the other keys at their
/// first value. `keys` in grid order with `counts` values each; `roads` of the plan (0: none
/// given). A grid of k independent keys of n values each costs about k·n loads, not n^k.
CheckCases grid_check_cases(const std::vector<std::string>& keys,
                            const std::vector<std::size_t>& counts, std::size_t roads);

/// Latin-hypercube sample (McKay, Beckman and Conover 1979): `n` points over the variables,
/// each variable's range cut into n equal strata, one point per stratum, at a uniform position
/// inside it; the strata of the variables paired by independent permutations. Deterministic
/// for a given seed (its own generator).
std::vector<std::vector<double>> latin_hypercube(const std::vector<LhsVariable>& vars,
                                                 std::size_t n, std::uint64_t seed);

}  // namespace iwdsim::campaign
