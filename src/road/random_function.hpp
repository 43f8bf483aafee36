// Random functions of arc length by the non-canonical representation: sums of harmonics with
// stratified random frequencies, and memoryless transforms to bounded marginals (docs/model.md
// §6.1, docs/routes.md §1–§2).
#pragma once

#include <cstdint>
#include <vector>

#include "road/road_def.hpp"

namespace iwdsim::road {

/// Cumulative distribution of the one-sided spectral density of ρ(τ) (docs/routes.md §1), on
/// ω >= 0 [rad/m], before the cut-off: exponential: (2/π) atan(ω/α); exponential-cosine:
/// (1/π)[atan((ω−β)/α) + atan((ω+β)/α)].
double spectral_cdf(const CorrelationDef& c, double omega_radpm);
/// Inverse of spectral_cdf in closed form: the ω >= 0 [rad/m] with spectral_cdf(ω) = p, p in [0,
/// 1).
double inverse_spectral_cdf(const CorrelationDef& c, double p);
/// Cut-off frequency ω_c = 2π / cutoff_wavelength_m [rad/m].
double cutoff_radpm(const CorrelationDef& c);

/// Seed of an independent random stream, mixed from the route seed and a stream id (splitmix64).
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream);

/// cos(2π t) for any finite t [turns], absolute error < 1e-10; plain arithmetic so that a loop
/// over harmonics vectorises and the result is bit-identical on every IEEE-754 machine.
inline double cos_turns(double t) {
  constexpr double kRound = 6755399441055744.0;  // 1.5·2^52: adding it rounds to an integer
  const double u = t - ((t + kRound) - kRound);  // u in [−0.5, 0.5]
  const double h = 3.14159265358979323846 * u;   // half angle in [−π/2, π/2]
  const double h2 = h * h;
  // sin h by its Taylor series to h^15 (truncation < 6e-12 on [−π/2, π/2]).
  const double sin_h =
      h * (1.0 + h2 * (-1.0 / 6 +
                       h2 * (1.0 / 120 + h2 * (-1.0 / 5040 +
                                               h2 * (1.0 / 362880 +
                                                     h2 * (-1.0 / 39916800 +
                                                           h2 * (1.0 / 6227020800 +
                                                                 h2 * (-1.0 / 1307674368000))))))));
  return 1.0 - 2.0 * sin_h * sin_h;  // cos 2h
}

/// Unit stationary process G(s) = sqrt(2/N) Σ_j cos(Ω_j s + Φ_j): zero mean, unit variance and
/// correlation ∫_0^{ω_c} cos(ωτ) dF(ω) / F(ω_c) over the ensemble of seeds. Frequencies are drawn
/// stratified, Ω_j = F⁻¹(F(ω_c)(j + U_j)/N), phases Φ_j ~ U(0, 2π). Immutable after construction.
class HarmonicProcess {
 public:
  HarmonicProcess() = default;  ///< the zero process
  /// `harmonics` = N >= 1; `stream` distinguishes the functions of one route.
  HarmonicProcess(const CorrelationDef& c, int harmonics, std::uint64_t seed, std::uint64_t stream);
  /// G(s) at arc length s [m].
  double operator()(double s_m) const;
  /// Ω_j [rad/m], each in [0, ω_c].
  std::vector<double> frequencies_radpm() const;
  std::size_t size() const { return nu_.size(); }

 private:
  std::vector<double> nu_;     // Ω_j / 2π [1/m]
  std::vector<double> phase_;  // Φ_j / 2π [turns]
  double amplitude_ = 0.0;     // sqrt(2/N)
};

/// Standard normal distribution function Φ(g).
double normal_cdf(double g);

/// Memoryless transform of a unit Gaussian value to a bounded marginal on [min, max]:
/// uniform X = min + (max − min) Φ(g); Beta through a table of F⁻¹_Beta(Φ(g)) (linear
/// interpolation on g ∈ [−8, 8] in steps of 1/128; values never leave [min, max]).
class MarginalTransform {
 public:
  MarginalTransform() = default;
  explicit MarginalTransform(const BoundedDef& def);
  double operator()(double g) const;
  /// Mean and variance of the marginal (closed forms of the uniform / Beta laws).
  double mean() const;
  double variance() const;

 private:
  BoundedDef def_{};
  std::vector<double> table_;  // beta only: x at g = −8 + i/128
};

/// Memoryless transform of a unit Gaussian value through an empirical quantile function:
/// Y = Q(Φ(g)), Q piecewise linear through the table q_i at probabilities p_i = i/(M−1)
/// (docs/routes.md §2). A run of equal values (straights: k = 0) is a flat part of Q, so Y takes
/// that value with the probability the run spans: the spike a Gaussian cannot give.
class QuantileTransform {
 public:
  QuantileTransform() = default;
  /// `quantiles`: M >= 2 non-decreasing values (road::check_across checks them).
  explicit QuantileTransform(std::vector<double> quantiles);
  double operator()(double g) const;
  /// Mean and variance of Y in closed form: Q is linear on each cell [p_i, p_i+1] of width
  /// h = 1/(M−1), so ∫Q dp = h(a + b)/2 and ∫Q² dp = h(a² + ab + b²)/3 there.
  double mean() const;
  double variance() const;
  const std::vector<double>& quantiles() const { return q_; }

 private:
  std::vector<double> q_;
};

/// Normalised Hermite coefficients d_n = E[T(Z) He_n(Z)] / sqrt(n!), n = 0…terms, of a
/// memoryless transform T of a standard normal Z (Simpson's rule on g ∈ [−9, 9], 4000 cells).
/// Mehler's formula: for unit Gaussians of correlation ρ, cov(T1(G1), T2(G2)) = Σ_{n>=1} d1_n d2_n
/// ρ^n (docs/routes.md §2).
template <class T>
std::vector<double> hermite_coefficients(const T& transform, int terms);

/// Correlation ρ_G of two unit Gaussian processes for which the transformed values T1(G1),
/// T2(G2) have Pearson correlation `target` (Hermite expansion of the transforms; for two
/// uniform marginals this equals 2 sin(π·target/6)). `target` must be reachable, else clipped.
double gaussian_correlation_for(const MarginalTransform& t1, const MarginalTransform& t2,
                                double target);

}  // namespace iwdsim::road
