// Road type: the statistics from which typical routes are generated (docs/model.md §6.1, §6.2).
// Plain definition structs; every field carries its unit in its name. File keys, ranges and docs
// are declared once, in the parameter tables below (road_def.cpp; `iwdsim check --list road`),
// which the reader (io/road_file) and the route's constructor (validate) both use.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/param_table.hpp"

namespace iwdsim::road {

/// Shape of a correlation function ρ(τ) of a stationary process (docs/model.md §6.1).
enum class CorrelationModel {
  exponential,         ///< ρ(τ) = e^{−α|τ|}
  exponential_cosine,  ///< ρ(τ) = e^{−α|τ|} cos βτ
};

/// Correlation function and spectral cut-off of one random function of arc length s.
struct CorrelationDef {
  CorrelationModel model = CorrelationModel::exponential;
  /// 1/α [m]: the lag over which the envelope e^{−α|τ|} falls to 1/e.
  double correlation_length_m = 50.0;
  /// 2π/β [m]: wavelength of the cosine factor (exponential_cosine only).
  double wavelength_m = std::numeric_limits<double>::infinity();
  /// Shortest wavelength kept, 2π/ω_c [m]; harmonics of higher frequency are not drawn.
  double cutoff_wavelength_m = 10.0;
};

/// Marginal distribution of a bounded quantity (μ, f), reached by a memoryless transform of a
/// unit Gaussian process: X = min + (max − min) F⁻¹(Φ(G)).
enum class Marginal {
  uniform,  ///< uniform on [min, max] (F = identity)
  beta,     ///< Beta(a, b) scaled to [min, max]
};

/// A bounded random function (maximum friction μ or rolling resistance f).
struct BoundedDef {
  double min = 0.0;  ///< lower bound [-], < max
  double max = 1.0;  ///< upper bound [-]
  Marginal marginal = Marginal::uniform;
  double beta_a = 2.0;  ///< Beta shape a [-] (beta marginal only)
  double beta_b = 2.0;  ///< Beta shape b [-] (beta marginal only)
  CorrelationDef correlation{CorrelationModel::exponential, 50.0,
                             std::numeric_limits<double>::infinity(), 10.0};
};

/// Marginal distribution of curvature or grade (docs/routes.md §2): a clipped zero-mean Gaussian
/// (the default), or an empirical one, Y = Q(Φ(G)) with Q the piecewise-linear quantile function
/// of a table measured on real roads (`iwdsim road fit`), whose spike at zero (straights, level
/// stretches) a Gaussian cannot give.
enum class LineMarginal {
  gaussian,   ///< σ·G clipped to its limit
  empirical,  ///< Q(Φ(G)), Q from a quantile table at probabilities i/(M−1), i = 0…M−1
};

/// Most values of a quantile table; at least 2 (its min and max).
inline constexpr std::size_t kMaxQuantiles = 10001;

/// Plan-view curvature k(s): zero-mean Gaussian harmonic process, limited to |k| <= 1/R_min, or
/// an empirical marginal (`quantiles_per_m`) with the same correlation function.
struct CurvatureDef {
  /// Standard deviation σ_k of the Gaussian process before the radius limit [1/m] (gaussian).
  double sigma_k_per_m = 0.02;
  /// Minimum radius R_min [m]: k is clipped to [−1/R_min, 1/R_min].
  double min_radius_m = 30.0;
  CorrelationDef correlation{CorrelationModel::exponential_cosine, 80.0, 300.0, 25.0};
  LineMarginal marginal = LineMarginal::gaussian;
  /// Quantiles of k [1/m] at probabilities i/(M−1), non-decreasing, each |k| <= 1/R_min
  /// (empirical only).
  std::vector<double> quantiles_per_m{};
};

/// Longitudinal grade(s) = tan α: zero-mean Gaussian harmonic process, clipped to ±max_abs_grade,
/// or an empirical marginal (`quantiles`).
struct GradeDef {
  double sigma_grade = 0.0;    ///< standard deviation before clipping [-] (tan α); 0 = flat road
  double max_abs_grade = 0.0;  ///< |grade| limit [-]; ignored when sigma_grade = 0
  CorrelationDef correlation{CorrelationModel::exponential, 150.0,
                             std::numeric_limits<double>::infinity(), 30.0};
  LineMarginal marginal = LineMarginal::gaussian;
  /// Quantiles of tan α [-] at probabilities i/(M−1), non-decreasing, each in (−1, 1) (empirical
  /// only).
  std::vector<double> quantiles{};
  /// Whether the road has a grade process at all (σ > 0, or an empirical table).
  bool live() const { return marginal == LineMarginal::empirical || sigma_grade > 0.0; }
};

/// Width of a driving lane where nothing else is given [m]: the road files' default, and the lane
/// of a constant road or a route file, which have no road definition.
inline constexpr double kDefaultLaneWidthM = 3.5;

/// All statistics of one road type (one road description file, docs/model.md §6.2).
struct RoadDef {
  std::string name = "unnamed";     ///< preset name, e.g. "soil-compacted"
  std::string surface = "asphalt";  ///< surface label, exported as OpenDRIVE lane material
  int harmonics = 64;  ///< N, harmonics per random function (docs/model.md §6.1: 16…64)
  /// Width of each of the road's two driving lanes, one each way [m]: the drive's road ribbon
  /// and the OpenDRIVE export. The statistics of the route do not depend on it.
  double lane_width_m = kDefaultLaneWidthM;
  CurvatureDef curvature;
  GradeDef grade;
  BoundedDef mu{0.31, 0.85};  ///< maximum tyre–road friction μ_max [-]
  BoundedDef f{0.015, 0.14};  ///< rolling-resistance coefficient f [-]
  /// Pearson correlation of μ and f at the same s [-]; 0 = independent.
  double mu_f_correlation = 0.0;
};

/// Parameter tables. Key paths in a road file: the road's own keys; `curvature.`; `grade.`;
/// `friction.` (mu_min, mu_max, ...) and `resistance.` (f_min, f_max, ...), both BoundedDef;
/// `….correlation.` below each of the four.
const core::ParamTable<RoadDef>& road_params();
const core::ParamTable<CurvatureDef>& curvature_params();
const core::ParamTable<GradeDef>& grade_params();
const core::ParamTable<BoundedDef>& friction_params();
const core::ParamTable<BoundedDef>& resistance_params();
const core::ParamTable<CorrelationDef>& correlation_params();

/// Every field against its table, then the checks across fields (min below max, a grade limit
/// for a graded road); empty when a route may be drawn. Key paths as in a road file.
std::vector<core::ParamProblem> check(const RoadDef& road);
/// The checks across fields alone. A field that failed to read is NaN and passes them, so the
/// reader reports these next to the problems of the fields themselves.
std::vector<core::ParamProblem> check_across(const RoadDef& road);
/// check() as "KEY: found ...; allowed ..." lines; StatisticalRoute refuses a road with any.
std::vector<std::string> validate(const RoadDef& road);
/// Every table row with its key path in a road file (`iwdsim check --list road`).
std::vector<core::ParamInfo> road_param_list();

}  // namespace iwdsim::road
