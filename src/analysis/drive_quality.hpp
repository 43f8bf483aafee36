// Drive-quality metrics of a trace run (docs/model.md §7.2): the SAE J2951 ratings of the driven
// speed against the trace on a 10 Hz basis, and the time outside the EPA speed-tolerance band.
#pragma once

#include <vector>

#include "core/trace.hpp"

namespace iwdsim::analysis {

/// Sample period of the J2951 basis [s].
inline constexpr double kDriveQualityPeriod_s = 0.1;

/// Road-load coefficients of the metrics: F = A + B v + C v² + m_e a [N].
struct RoadLoad {
  double a_n = 0.0;          ///< A [N]: f m g with the test mass
  double b_nspm = 0.0;       ///< B [N/(m/s)]
  double c_ns2pm2 = 0.0;     ///< C [N/(m/s)²]: ½ ρ C_dA
  double mass_eff_kg = 0.0;  ///< m_e [kg]: test mass and the wheels' rotating inertia
};

/// One side (driven or target) of the J2951 terms.
struct DriveTerms {
  double cycle_energy_j = 0.0;    ///< CE = Σ max(F, 0) d [J]
  double distance_m = 0.0;        ///< D = Σ V Δt [m]
  double abs_speed_change = 0.0;  ///< ASC = Σ |a| Δt [m/s]
  double inertial_work_j = 0.0;   ///< IW = Σ max(m_e a, 0) d [J]
};

struct DriveQuality {
  DriveTerms driven, target;
  double er_pct = 0.0;     ///< energy rating (CE_d − CE_t)/CE_t [%]
  double dr_pct = 0.0;     ///< distance rating (D_d − D_t)/D_t [%]
  double eer_pct = 0.0;    ///< energy economy rating (1 − (1 + DR)/(1 + ER)) [%]
  double ascr_pct = 0.0;   ///< absolute speed change rating (ASC_d − ASC_t)/ASC_t [%]
  double iwr_pct = 0.0;    ///< inertial work rating (IW_d − IW_t)/IW_t [%]
  double rmsse_mps = 0.0;  ///< root mean squared speed error [m/s]
  /// Time the driven speed spent outside the EPA band (±2 mph, ±1 s) [s], the number of
  /// excursions (maximal runs of samples outside) and the largest distance outside [m/s].
  double time_outside_band_s = 0.0;
  long band_excursions = 0;
  double worst_excursion_mps = 0.0;
  long samples = 0;  ///< 10 Hz samples the metrics are computed over
};

/// The filtered speeds of the J2951 basis: two passes of a centred 5-point moving average (the
/// window shortened symmetrically at the ends, so a straight line stays straight), then speeds
/// at or below 0.03 m/s set to 0.
std::vector<double> j2951_filter(const std::vector<double>& speed_mps);

/// One side's terms from filtered 10 Hz speeds (central differences for a, one-sided at the
/// ends; d_i = V_i Δt for i >= 1).
DriveTerms j2951_terms(const std::vector<double>& filtered_mps, const RoadLoad& load);

/// The metrics of `driven_mps` (speeds at t_i = i·0.1 s, i = 0…n−1) against `trace` sampled at
/// the same times. A rating whose target term is 0 is 0.
DriveQuality drive_quality(const core::Trace& trace, const std::vector<double>& driven_mps,
                           const RoadLoad& load);

}  // namespace iwdsim::analysis
