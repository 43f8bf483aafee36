// Random functions of arc length: harmonic sums with stratified frequencies, marginal transforms
// (docs/model.md §6.1).
#include "road/random_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace iwdsim::road {

namespace {

constexpr double kPi = std::numbers::pi;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Uniform on [0, 1) from 53 random bits: the same on every platform (std distributions are not).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double alpha_of(const CorrelationDef& c) {
  return 1.0 / c.correlation_length_m;
}
double beta_of(const CorrelationDef& c) {
  return c.model == CorrelationModel::exponential_cosine ? 2.0 * kPi / c.wavelength_m : 0.0;
}

constexpr double kTableG0 = -8.0;
constexpr double kTableStep = 1.0 / 128.0;
constexpr int kTableSize = 2049;  // g in [−8, 8]

}  // namespace

double spectral_cdf(const CorrelationDef& c, double w) {
  const double a = alpha_of(c), b = beta_of(c);
  if (c.model == CorrelationModel::exponential) return 2.0 / kPi * std::atan(w / a);
  return (std::atan((w - b) / a) + std::atan((w + b) / a)) / kPi;
}

double inverse_spectral_cdf(const CorrelationDef& c, double p) {
  const double a = alpha_of(c);
  if (c.model == CorrelationModel::exponential) return a * std::tan(0.5 * kPi * p);
  // tan(πF) = 2αω / (α² + β² − ω²), so with θ = πF:  sinθ·ω² + 2α cosθ·ω − sinθ(α² + β²) = 0.
  // Positive root, written without cancellation on either side of θ = π/2.
  const double b = beta_of(c), th = kPi * p, sn = std::sin(th), cs = std::cos(th);
  const double q = a * a + b * b;
  const double root = std::sqrt(a * a * cs * cs + sn * sn * q);
  if (cs >= 0.0) return sn * q / (a * cs + root);
  return (root - a * cs) / sn;
}

double cutoff_radpm(const CorrelationDef& c) {
  return 2.0 * kPi / c.cutoff_wavelength_m;
}

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ (0xD1B54A32D192ED03ULL * (stream + 1)));
}

HarmonicProcess::HarmonicProcess(const CorrelationDef& c, int harmonics, std::uint64_t seed,
                                 std::uint64_t stream) {
  if (harmonics < 1) throw std::invalid_argument("HarmonicProcess: harmonics must be >= 1");
  std::mt19937_64 rng(stream_seed(seed, stream));
  const double wc = cutoff_radpm(c);
  const double p_max = spectral_cdf(c, wc);
  const std::size_t n = static_cast<std::size_t>(harmonics);
  nu_.resize(n);
  phase_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double u = uniform01(rng);
    const double p = p_max * (static_cast<double>(j) + u) / static_cast<double>(n);
    nu_[j] = std::min(inverse_spectral_cdf(c, p), wc) / (2.0 * kPi);
    phase_[j] = uniform01(rng);
  }
  amplitude_ = std::sqrt(2.0 / static_cast<double>(n));
}

// On x86-64 an AVX2 clone is chosen at load time where the CPU has it (4 doubles per operation
// instead of 2). FMA stays off, so every clone gives bit-identical results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IWDSIM_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define IWDSIM_VECTOR_CLONES
#endif

IWDSIM_VECTOR_CLONES double HarmonicProcess::operator()(double s) const {
  const std::size_t n = nu_.size();
  const double* nu = nu_.data();
  const double* ph = phase_.data();
  // Eight independent partial sums in a fixed order: the compiler may vectorise them (a single
  // sum may not be reordered under strict IEEE rules), and the result stays bit-reproducible.
  double acc[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  std::size_t j = 0;
  for (; j + 8 <= n; j += 8)
    for (std::size_t l = 0; l < 8; ++l) acc[l] += cos_turns(nu[j + l] * s + ph[j + l]);
  for (; j < n; ++j) acc[0] += cos_turns(nu[j] * s + ph[j]);
  return amplitude_ *
         (((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7])));
}

std::vector<double> HarmonicProcess::frequencies_radpm() const {
  std::vector<double> w(nu_.size());
  for (std::size_t j = 0; j < w.size(); ++j) w[j] = 2.0 * kPi * nu_[j];
  return w;
}

double normal_cdf(double g) {
  return 0.5 * std::erfc(-g / std::numbers::sqrt2);
}

MarginalTransform::MarginalTransform(const BoundedDef& def) : def_(def) {
  if (def_.marginal != Marginal::beta) return;
  // Beta CDF on a fine x grid by Simpson's rule on each cell, normalised by its end value.
  const int m = 8192;
  const double a = def_.beta_a, b = def_.beta_b;
  auto density = [a, b](double x) { return std::pow(x, a - 1.0) * std::pow(1.0 - x, b - 1.0); };
  std::vector<double> cdf(m + 1, 0.0);
  const double h = 1.0 / m;
  for (int i = 0; i < m; ++i) {
    const double x0 = i * h;
    cdf[i + 1] = cdf[i] + h / 6.0 * (density(x0) + 4.0 * density(x0 + 0.5 * h) + density(x0 + h));
  }
  for (double& v : cdf) v /= cdf[m];
  table_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    const double p = normal_cdf(kTableG0 + i * kTableStep);
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), p);
    const long k = std::clamp<long>(it - cdf.begin(), 1, m);
    const double w = (p - cdf[k - 1]) / std::max(cdf[k] - cdf[k - 1], 1e-300);
    const double x = (static_cast<double>(k - 1) + std::clamp(w, 0.0, 1.0)) * h;
    table_[i] = def_.min + (def_.max - def_.min) * x;
  }
}

double MarginalTransform::operator()(double g) const {
  if (table_.empty()) return def_.min + (def_.max - def_.min) * normal_cdf(g);
  const double q = (g - kTableG0) / kTableStep;
  if (!(q > 0.0)) return table_.front();
  if (q >= kTableSize - 1) return table_.back();
  const auto i = static_cast<std::size_t>(q);
  const double w = q - static_cast<double>(i);
  return table_[i] + w * (table_[i + 1] - table_[i]);
}

double MarginalTransform::mean() const {
  const double u =
      def_.marginal == Marginal::beta ? def_.beta_a / (def_.beta_a + def_.beta_b) : 0.5;
  return def_.min + (def_.max - def_.min) * u;
}

double MarginalTransform::variance() const {
  const double w = def_.max - def_.min;
  if (def_.marginal != Marginal::beta) return w * w / 12.0;
  const double a = def_.beta_a, b = def_.beta_b;
  return w * w * a * b / ((a + b) * (a + b) * (a + b + 1.0));
}

template <class T>
std::vector<double> hermite_coefficients(const T& transform, int terms) {
  constexpr int kCells = 4000;
  constexpr double kG = 9.0;
  const auto nt = static_cast<std::size_t>(terms);
  std::vector<double> d(nt + 1, 0.0), he(nt + 1);
  const double h = 2.0 * kG / kCells;
  for (int i = 0; i <= kCells; ++i) {
    const double g = -kG + i * h;
    const double simpson = (i == 0 || i == kCells) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double w = simpson * h / 3.0 * std::exp(-0.5 * g * g) / std::sqrt(2.0 * kPi);
    he[0] = 1.0;
    he[1] = g;
    for (std::size_t n = 1; n < nt; ++n)
      he[n + 1] = (g * he[n] - std::sqrt(static_cast<double>(n)) * he[n - 1]) /
                  std::sqrt(static_cast<double>(n + 1));
    const double v = transform(g);
    d[0] += w * v;
    for (std::size_t n = 1; n <= nt; ++n) d[n] += w * v * he[n];
  }
  return d;
}

template std::vector<double> hermite_coefficients(const MarginalTransform&, int);
template std::vector<double> hermite_coefficients(const QuantileTransform&, int);

double gaussian_correlation_for(const MarginalTransform& t1, const MarginalTransform& t2,
                                double target) {
  if (target == 0.0) return 0.0;
  // Normalised Hermite coefficients d_n = E[T(Z) He_n(Z)] / sqrt(n!); then
  // cov(T1(G1), T2(G2)) = Σ_{n>=1} d1_n d2_n ρ^n (Mehler's formula).
  constexpr int kTerms = 40;
  const std::vector<double> d1 = hermite_coefficients(t1, kTerms);
  const std::vector<double> d2 = hermite_coefficients(t2, kTerms);
  double var1 = 0.0, var2 = 0.0;
  for (int n = 1; n <= kTerms; ++n) {
    var1 += d1[n] * d1[n];
    var2 += d2[n] * d2[n];
  }
  auto corr = [&](double rho) {
    double c = 0.0, p = 1.0;
    for (int n = 1; n <= kTerms; ++n) {
      p *= rho;
      c += d1[n] * d2[n] * p;
    }
    return c / std::sqrt(var1 * var2);
  };
  double lo = -1.0, hi = 1.0;  // corr(ρ) increases with ρ for monotone transforms
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (corr(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

QuantileTransform::QuantileTransform(std::vector<double> quantiles) : q_(std::move(quantiles)) {
  if (q_.size() < 2) throw std::invalid_argument("QuantileTransform: at least 2 quantiles");
}

double QuantileTransform::operator()(double g) const {
  const double x = normal_cdf(g) * static_cast<double>(q_.size() - 1);
  if (!(x > 0.0)) return q_.front();
  if (x >= static_cast<double>(q_.size() - 1)) return q_.back();
  const auto i = static_cast<std::size_t>(x);
  const double w = x - static_cast<double>(i);
  return q_[i] + w * (q_[i + 1] - q_[i]);
}

double QuantileTransform::mean() const {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < q_.size(); ++i) sum += 0.5 * (q_[i] + q_[i + 1]);
  return sum / static_cast<double>(q_.size() - 1);
}

double QuantileTransform::variance() const {
  double sum2 = 0.0;
  for (std::size_t i = 0; i + 1 < q_.size(); ++i) {
    const double a = q_[i], b = q_[i + 1];
    sum2 += (a * a + a * b + b * b) / 3.0;
  }
  const double m = mean();
  return std::max(0.0, sum2 / static_cast<double>(q_.size() - 1) - m * m);
}

}  // namespace iwdsim::road
