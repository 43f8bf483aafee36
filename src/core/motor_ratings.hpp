// What a motor's datasheet promises, as curves over rotor speed (docs/motors.md): the peak
// torque curves motoring and generating, the continuous (S1) curve and the short-time curves.
// The torque envelope of a datasheet motor and the duty verdict read them.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace iwdsim::core {

/// A torque magnitude over rotor speed: points (ω_k, T_k), ω ascending from 0, T >= 0. Linear
/// between points; above the last speed the torque is 0 (the motor is not rated there).
struct TorqueCurve {
  std::vector<double> speed_radps;  ///< ω_k [rad/s], strictly increasing, first = 0
  std::vector<double> torque_nm;    ///< T_k [N·m], >= 0, one per speed
  bool empty() const { return speed_radps.empty(); }
  bool operator==(const TorqueCurve&) const = default;
};

/// Torque of `c` at rotor speed |ω| [N·m]: linear between points, 0 above the last speed.
inline double curve_torque_nm(const TorqueCurve& c, double omega_radps) {
  const double w = std::fabs(omega_radps);
  const auto& s = c.speed_radps;
  if (s.empty() || w > s.back()) return 0.0;
  if (s.size() == 1) return c.torque_nm.front();
  const auto it = std::upper_bound(s.begin(), s.end(), w);
  if (it == s.end()) return c.torque_nm.back();
  const auto i = static_cast<std::size_t>(it - s.begin()) - 1;
  const double f = (w - s[i]) / (s[i + 1] - s[i]);
  return c.torque_nm[i] + f * (c.torque_nm[i + 1] - c.torque_nm[i]);
}

/// Which definition a short-time curve uses (docs/motors.md, "Duty types").
enum class ShortTimeKind {
  kPeakSeconds,  ///< a manufacturer's peak rating: the torque may be held this many seconds
  kS2,           ///< IEC 60034-1 S2 short-time duty: constant load this long from cold, then rest
};

/// One short-time rating: the torque that may be held for `duration_s` at each speed.
struct ShortTimeCurve {
  ShortTimeKind kind = ShortTimeKind::kPeakSeconds;
  double duration_s = 0.0;  ///< how long the curve's torque may be held [s], > 0
  TorqueCurve curve;
  bool operator==(const ShortTimeCurve&) const = default;
};

/// The ratings of a datasheet motor; empty curves when the motor is described by parameters.
struct MotorRatings {
  TorqueCurve peak_motoring;               ///< peak torque driving, at `data_voltage_v`
  TorqueCurve peak_generating;             ///< peak torque magnitude generating
  TorqueCurve continuous;                  ///< S1 continuous torque
  std::vector<ShortTimeCurve> short_time;  ///< optional, in the datasheet's order
  double data_voltage_v = 0.0;             ///< DC bus voltage the curves hold at [V]; 0: unknown
  bool operator==(const MotorRatings&) const = default;
};

}  // namespace iwdsim::core
