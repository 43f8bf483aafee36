// Correlation functions fitted to values at given lags: the cut-off correlation of a harmonic
// process in tabulated form, least squares by Nelder–Mead, and the Gaussian correlation behind an
// empirical marginal by Mehler's formula (docs/routes.md §2 and "Fitting road statistics").
#pragma once

#include <vector>

#include "road/random_function.hpp"
#include "road/road_def.hpp"

namespace iwdsim::road {

/// The correlation of a unit harmonic process with cut-off ω_c at fixed lags, for any α, β:
///   ρ_c(τ) = ∫_0^{ω_c} cos(ωτ) p(ω) dω / F(ω_c) ≈ Σ_i cos(ω̄_i τ) [F(ω_i+1) − F(ω_i)] / F(ω_c)
/// on 1000 equal cells of [0, ω_c] (ω̄_i their midpoints). The weights are the exact masses of
/// the cells, so ρ_c(0) = 1; the cosines depend on ω_c and the lags only and are tabulated once.
/// The error is that of the midpoint phase, |τ| ω_c / 2000 rad at most in each
/// cell, an error of the cell's average below (|τ| ω_c / 1000)² / 24.
class CutoffCorrelation {
 public:
  CutoffCorrelation(double cutoff_wavelength_m, std::vector<double> lags_m);
  /// ρ_c(τ_l) for every lag, with the model and lengths of `c` (its cut-off is this table's).
  std::vector<double> operator()(const CorrelationDef& c) const;
  const std::vector<double>& lags_m() const { return lags_; }

 private:
  std::vector<double> lags_, edges_, cos_;  // cos_[l * cells + i] = cos(ω̄_i τ_l)
};

/// A least-squares fit of a correlation model.
struct CorrelationFit {
  CorrelationDef correlation;
  double rms_residual = 0.0;  ///< sqrt(mean of squared residuals over the lags) [-]
};

/// Mehler's link between the correlation ρ_X of a unit Gaussian process and that of Y = T(X):
///   ρ_Y = Σ_{n>=1} d_n² ρ_X^n / Σ_{n>=1} d_n²,
/// d_n the normalised Hermite coefficients of T (hermite_coefficients). Truncated at 60 terms
/// and normalised by the truncated sum, so that ρ_Y(1) = 1.
class MehlerLink {
 public:
  MehlerLink() = default;  ///< the identity (a Gaussian marginal)
  explicit MehlerLink(const QuantileTransform& t);
  double operator()(double rho_x) const;
  bool identity() const { return w_.empty(); }

 private:
  std::vector<double> w_;  // d_n² / Σ d_n², n = 1…
};

/// Fits `model` with cut-off `cutoff_wavelength_m` so that link(ρ_c(τ_l)) ≈ target_l in least
/// squares (Nelder–Mead on ln 1/α and ln 2π/β from several starts; lengths kept in the file's
/// ranges, 1…1e7 m and 2…1e7 m). With `start`, the search starts from its lengths alone; without,
/// from where `target` first falls below 1/e and first crosses zero (two or three starts).
CorrelationFit fit_correlation(const std::vector<double>& lags_m, const std::vector<double>& target,
                               CorrelationModel model, double cutoff_wavelength_m,
                               const MehlerLink& link = {}, const CorrelationDef* start = nullptr);

/// The correlation of the unit Gaussian process G behind Y = T(G) for which Y has the
/// correlation `target` (its model, lengths and cut-off): the same model fitted by
/// fit_correlation with the Mehler link of T on 64 lags up to 4 correlation lengths (or 8
/// wavelengths, when shorter). A T of zero variance (a constant table) keeps `target`.
CorrelationDef gaussian_correlation_for_marginal(const QuantileTransform& t,
                                                 const CorrelationDef& target);

}  // namespace iwdsim::road
