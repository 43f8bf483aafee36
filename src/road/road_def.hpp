// Road type: the statistics from which typical routes are generated (SPEC §6.1, §6.2).
// Plain definition structs, validated by the reader (io/road_file); every field carries its unit.
#pragma once

#include <limits>
#include <string>

namespace iwdsim::road {

/// Shape of a correlation function ρ(τ) of a stationary process (SPEC §6.1).
enum class CorrelationModel {
  exponential,         ///< ρ(τ) = e^{−α|τ|}
  exponential_cosine,  ///< ρ(τ) = e^{−α|τ|} cos βτ
};

/// Correlation function and spectral cut-off of one random function of arc length s.
struct CorrelationDef {
  CorrelationModel model = CorrelationModel::exponential;
  /// 1/α [m]: the lag over which the envelope e^{−α|τ|} falls to 1/e. > 0.
  double correlation_length_m = 50.0;
  /// 2π/β [m]: wavelength of the cosine factor (exponential_cosine only). > 0.
  double wavelength_m = std::numeric_limits<double>::infinity();
  /// Shortest wavelength kept, 2π/ω_c [m]; harmonics of higher frequency are not drawn. > 0.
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
  double beta_a = 2.0;  ///< Beta shape a [-] (beta marginal only), >= 1
  double beta_b = 2.0;  ///< Beta shape b [-] (beta marginal only), >= 1
  CorrelationDef correlation{CorrelationModel::exponential, 50.0,
                             std::numeric_limits<double>::infinity(), 10.0};
};

/// Plan-view curvature k(s): zero-mean Gaussian harmonic process, limited to |k| <= 1/R_min.
struct CurvatureDef {
  /// Standard deviation σ_k of the Gaussian process before the radius limit [1/m], >= 0.
  double sigma_k_per_m = 0.02;
  /// Minimum radius R_min [m]: k is clipped to [−1/R_min, 1/R_min]. > 0.
  double min_radius_m = 30.0;
  CorrelationDef correlation{CorrelationModel::exponential_cosine, 80.0, 300.0, 25.0};
};

/// Longitudinal grade(s) = tan α: zero-mean Gaussian harmonic process, clipped to ±max_abs_grade.
struct GradeDef {
  double sigma_grade = 0.0;    ///< standard deviation before clipping [-] (tan α); 0 = flat road
  double max_abs_grade = 0.0;  ///< |grade| limit [-]; ignored when sigma_grade = 0
  CorrelationDef correlation{CorrelationModel::exponential, 150.0,
                             std::numeric_limits<double>::infinity(), 30.0};
};

/// All statistics of one road type (one road description file, SPEC §6.2).
struct RoadDef {
  std::string name = "unnamed";     ///< preset name, e.g. "soil-compacted"
  std::string surface = "asphalt";  ///< surface label, exported as OpenDRIVE lane material
  int harmonics = 64;               ///< N, harmonics per random function (SPEC §6.1: 16…64)
  CurvatureDef curvature;
  GradeDef grade;
  BoundedDef mu{0.31, 0.85};  ///< maximum tyre–road friction μ_max [-]
  BoundedDef f{0.015, 0.14};  ///< rolling-resistance coefficient f [-]
  /// Pearson correlation of μ and f at the same s [-], in (−1, 1); 0 = independent.
  double mu_f_correlation = 0.0;
};

}  // namespace iwdsim::road
