// Tyre–road contact by the friction ellipse: force opposite the slip velocity (docs/model.md
// §3.1–§3.2), and the contact patch's turning-resistance moment (§3.4). Wheel axes: x along the
// wheel heading, y to its left.
#pragma once

#include <cmath>

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// Tyre force per unit normal load and slip of one contact patch.
struct TyreForcePerLoad {
  double fx_per_n = 0.0;    ///< longitudinal force / N in wheel axes [-]
  double fy_per_n = 0.0;    ///< lateral force / N in wheel axes [-]
  double slip = 0.0;        ///< σ = |V_s| / V_ref [-]
  double slip_x = 0.0;      ///< longitudinal slip (ω r_d − u)/V_ref, > 0 in drive [-]
  double v_slip_mps = 0.0;  ///< |V_s| [m/s]
};

/// Normalised slip curve φ(σ) divided by σ, finite as σ → 0 (docs/model.md §3.2).
inline double slip_curve_over_slip(const TyreDef& t, double sigma) {
  if (t.slip_curve == TyreDef::SlipCurve::kExponential) {
    const double x = sigma / t.sigma0;
    if (x < 1e-6) return (1.0 - 0.5 * x) / t.sigma0;
    return -std::expm1(-x) / sigma;
  }
  // sin(C atan(Bσ))/σ → C·B as σ → 0.
  if (sigma < 1e-9) return t.mf_c * t.mf_b;
  return std::sin(t.mf_c * std::atan(t.mf_b * sigma)) / sigma;
}

/// Normalised slip curve φ(σ) ∈ [0, 1].
inline double slip_curve(const TyreDef& t, double sigma) {
  return slip_curve_over_slip(t, sigma) * sigma;
}

/// Force per load for contact-point velocity (u, w) in wheel axes [m/s] and wheel peripheral
/// speed ω·r_d [m/s] on a road with maximum friction μ_max: F = −μ_max φ(σ)/σ (a_x V_sx, a_y
/// V_sy)/V_ref, V_s = (u − ω r_d, w), V_ref = max(|u|, |ω r_d|, v_min). Continuous through V_s = 0.
inline TyreForcePerLoad tyre_force_per_load(const TyreDef& t, double mu_max, double u_mps,
                                            double w_mps, double omega_r_mps) {
  TyreForcePerLoad out;
  const double vsx = u_mps - omega_r_mps;
  const double vsy = w_mps;
  // Plain comparisons rather than std::fmax, which is a library call here; equal for the
  // non-negative, non-NaN operands.
  const double au = std::fabs(u_mps), aw = std::fabs(omega_r_mps);
  const double v_big = au > aw ? au : aw;
  const double v_ref = v_big > t.v_min_mps ? v_big : t.v_min_mps;
  const double vs = std::sqrt(vsx * vsx + vsy * vsy);
  out.v_slip_mps = vs;
  out.slip = vs / v_ref;
  out.slip_x = -vsx / v_ref;
  const double k = -mu_max * slip_curve_over_slip(t, out.slip) / v_ref;
  out.fx_per_n = k * t.ellipse_ax * vsx;
  out.fy_per_n = k * t.ellipse_ay * vsy;
  return out;
}

/// Turning-resistance moment of the patch [N·m] (docs/model.md §3.4), opposing the patch rotation
/// rate r_p [rad/s]: M_c = M0 · c L r_p / sqrt(|V_s|² + (c L r_p)² + ε²), M0 = m0_factor μ_max N L.
/// ε = 1 mm/s keeps it smooth where V_s and r_p vanish together.
inline double turning_moment_nm(const TyreDef& t, double mu_max, double normal_n, double v_slip_mps,
                                double r_patch_radps) {
  if (!t.turning_moment) return 0.0;
  constexpr double kEps = 1e-3;
  const double m0 = t.turning_m0_factor * mu_max * normal_n * t.patch_length_m;
  const double cl_r = t.turning_c * t.patch_length_m * r_patch_radps;
  return m0 * cl_r / std::sqrt(v_slip_mps * v_slip_mps + cl_r * cl_r + kEps * kEps);
}

}  // namespace iwdsim::core
