// Physical constants and unit conversions used at the edges (docs/model.md conventions: SI
// inside).
#pragma once

namespace iwdsim::core {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity_mps2 = 9.80665;  ///< standard gravity [m/s²]
inline constexpr double kZeroCelsius_K = 273.15;

inline constexpr double rpm_to_radps(double rpm) {
  return rpm * kPi / 30.0;
}
inline constexpr double radps_to_rpm(double w) {
  return w * 30.0 / kPi;
}
inline constexpr double kmh_to_mps(double v) {
  return v / 3.6;
}
inline constexpr double mps_to_kmh(double v) {
  return v * 3.6;
}
inline constexpr double c_to_k(double c) {
  return c + kZeroCelsius_K;
}
inline constexpr double k_to_c(double k) {
  return k - kZeroCelsius_K;
}
inline constexpr double lpm_to_m3ps(double l_per_min) {
  return l_per_min / 60000.0;
}
inline constexpr double deg_to_rad(double d) {
  return d * kPi / 180.0;
}

}  // namespace iwdsim::core
