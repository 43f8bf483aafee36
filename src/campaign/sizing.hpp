// Sizing (docs/sizing.md): the smallest value of a free variable — a scenario key, or the scale
// of the base vehicle's motor — at which every target on the ensemble statistics of the campaign
// figures is met, every candidate evaluated on the same routes (common random numbers). A
// second variable, when given, is swept over its values and the first minimised at each.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "sim/handling_maps.hpp"

namespace iwdsim::campaign {

/// The free-variable name that scales the base vehicle's motor (docs/sizing.md "Plan files").
inline constexpr const char* kMotorScale = "motor_scale";
/// The key of a catalogue of motor datasheets (docs/sizing.md "Catalogue sizing").
inline constexpr const char* kDatasheetKey = "vehicle.motor.datasheet";

/// How a catalogue's datasheets are ordered for the search: the lightest, or the one of lowest
/// rated (S1) power, first.
enum class CatalogueOrder { mass, rated_power };

/// One motor datasheet of a catalogue, with the figures it is ordered by.
struct CatalogueEntry {
  std::string path;      ///< as the plan writes it (relative to the plan's folder, or absolute)
  std::string name;      ///< the datasheet's `name`
  double mass_kg = 0.0;  ///< NaN when the datasheet gives no mass_kg [kg]
  bool mass_includes_inverter = false;
  /// max over ω of T_S1(ω)·ω of the datasheet's continuous (S1) curve [kW]; NaN without one.
  double rated_power_kw = 0.0;
  std::size_t plan_index = 0;  ///< its place in the plan's catalogue list (0-based)
};

/// Which statistic of a figure over the routes a target bounds.
enum class Statistic { mean, p5, p50, p95, max, min };
/// How a target's statistic is declared to move as the minimised variable grows.
enum class Monotone { increasing, decreasing, none };

/// One target: a statistic of a campaign figure at most (or at least) a limit.
struct Target {
  std::string figure;      ///< figure_defs() column
  std::size_t column = 0;  ///< its index in figure_defs()
  Statistic statistic = Statistic::mean;
  bool at_most = true;  ///< at_most: the statistic must be <= limit; else >= limit
  double limit = 0.0;
  bool ci95 = false;  ///< bound ci95: the mean's 95 % confidence bound on the safe side
  Monotone monotone = Monotone::none;
  /// E.g. "max_motor_outlet_c p95 <= 65", "average_speed_kmh mean (ci95 low) >= 30".
  std::string describe() const;
};

/// A free variable: the minimised one has bounds and a tolerance (or a catalogue), the swept one
/// values.
struct FreeVariable {
  std::string key;  ///< dotted scenario key path, or kMotorScale
  double min = 0.0, max = 0.0, tolerance = 0.0;
  std::vector<std::string> values;  ///< swept variable only: its values as YAML scalar text
  /// The minimised variable of a catalogue sizing (key kDatasheetKey): the datasheets in the
  /// order they are searched (by `order`, equal ones in the plan's order); a candidate's x is
  /// its index here. Empty for a continuous variable.
  std::vector<CatalogueEntry> catalogue;
  CatalogueOrder order = CatalogueOrder::mass;
  bool is_catalogue() const { return !catalogue.empty(); }
};

/// A validated sizing plan.
struct SizingPlan {
  /// The routes and what every job shares: scenario, seeds, roads, set, hash (no points).
  Plan routes;
  FreeVariable minimised;
  std::optional<FreeVariable> swept;
  std::vector<Target> targets;
  /// The base vehicle's motor (after the plan's set:), which motor_scale multiplies.
  double base_max_torque_nm = 0.0, base_max_power_kw = 0.0;
};

/// Loads and validates a sizing plan (sizing_plan.cpp): every key, figure and statistic, the
/// bounds, the most jobs it can run (kMaxSizingJobs), and the scenario of every grid point of
/// every swept value (and one point between grid points), loaded as a job would load it, a
/// problem told at the plan's line. A free variable may not be a key that every job sets itself
/// (output.rate_hz, route.seed). Throws io::InputError with every problem found, before any job
/// runs.
SizingPlan load_sizing_plan(const std::filesystem::path& file);

/// The scenario overrides of the candidate with the minimised variable at `x` (and the swept
/// one at `swept_value` when the plan has one): keys in the plan's order, values as text. With
/// a catalogue, x is the index of the datasheet in FreeVariable::catalogue, its path as the
/// plan writes it (job_overrides resolves it against the plan's folder).
DesignPoint candidate(const SizingPlan& plan, double x, const std::string* swept_value);

/// One evaluated candidate.
struct Evaluation {
  double x = 0.0;  ///< the minimised variable (a catalogue's: the datasheet's index)
  /// "grid", "bisection" or "refined" (docs/sizing.md "Algorithm"); "catalogue" for a datasheet
  std::string stage;
  std::size_t failed = 0;                    ///< jobs that ended in a numerical failure (left out)
  std::vector<double> values;                ///< each target's statistic (NaN: none)
  std::vector<char> met;                     ///< each target met (1) or not (0)
  bool all_met = false;                      ///< every target met
  std::vector<std::vector<double>> figures;  ///< [figure][route], routes in job order
};

/// A target's best statistic over the evaluated candidates (the one closest to its limit).
struct TargetBest {
  bool met_somewhere = false;
  double value = 0.0;  ///< NaN when no candidate gave a value
  double x = 0.0;      ///< where
};

/// The outcome at one value of the swept variable (the only one without a swept variable).
struct SizingCase {
  std::optional<std::string> swept_value;
  bool met = false;     ///< some candidate within the bounds meets every target
  double answer = 0.0;  ///< the smallest such candidate found (met only)
  /// The largest failing candidate below the answer; nullopt when the answer is the minimum.
  std::optional<double> below;
  std::vector<std::size_t> binding;     ///< targets that fail at `below`
  std::size_t answer_index = 0;         ///< into evaluations
  std::vector<Evaluation> evaluations;  ///< in the order they were evaluated
  std::vector<TargetBest> best;         ///< per target
  std::vector<std::string> warnings;
};

struct Sizing {
  std::vector<SizingCase> cases;  ///< one per swept value, in the plan's order
  bool met = false;               ///< every case met
  /// With a swept variable: the met case with the smallest answer (the first of equal ones).
  std::optional<std::size_t> smallest;
  std::size_t jobs = 0;  ///< sessions run
};

/// At most this many candidates are evaluated per case; the search then ends with a warning.
inline constexpr std::size_t kMaxEvaluations = 100;
/// The most jobs a sizing may run, counted at its most (every case at kMaxEvaluations
/// candidates, each on every route): a campaign's cap (src/campaign/plan.cpp, kMaxJobs). A plan
/// above it is refused when it is read.
inline constexpr std::size_t kMaxSizingJobs = 1000000;

/// Runs the search of docs/sizing.md "Algorithm" (a catalogue: "Catalogue sizing", each datasheet
/// in order until one meets every target; sizing_search.cpp) for every case, each batch of
/// candidates through run_jobs on `threads` threads sharing `maps`. `progress` (optional) gets a
/// line after each batch. Deterministic: the same plan gives the same result, whatever `threads`.
Sizing run_sizing(const SizingPlan& plan, int threads, sim::HandlingMaps& maps,
                  const std::function<void(const std::string&)>& progress = {});

/// sizing.json and sizing.csv of `s` (docs/sizing.md "Outputs"; sizing_output.cpp), as text.
std::string sizing_json(const SizingPlan& plan, const Sizing& s);
std::string sizing_csv(const SizingPlan& plan, const Sizing& s);
/// The short summary that `iwdsim size` prints.
std::string sizing_summary(const SizingPlan& plan, const Sizing& s);

/// Refuses (io::InputError) an output folder that exists, is not empty and was not written by
/// `iwdsim size` (io::ResultDir refuses what no iwdsim command wrote; this, what another wrote).
void check_sizing_dir(const std::filesystem::path& dir);

}  // namespace iwdsim::campaign
