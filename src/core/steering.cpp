// Multi-axle Ackermann steering with gear ratio (docs/model.md §1.2).
#include "core/steering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iwdsim::core {

double steering_radius_m(const SteeringGeometry& g, double steer_wheel_rad) {
  const double d1 = steer_wheel_rad / g.ratio;
  const double t1 = std::tan(d1);
  if (t1 == 0.0) return std::numeric_limits<double>::infinity();
  return (g.axle_x_m[g.first_steered] - g.pole_x_m) / t1;
}

std::vector<AxleSteer> steer_angles(const SteeringGeometry& g, double steer_wheel_rad) {
  const std::size_t n = g.axle_x_m.size();
  std::vector<AxleSteer> out(n);
  const double d1 = steer_wheel_rad / g.ratio;
  // Work with curvature κ = 1/R = tan δ_1/(x_1 − x_p), which is finite (0) straight ahead.
  const double lever1 = g.axle_x_m[g.first_steered] - g.pole_x_m;
  const double kappa = std::tan(d1) / lever1;
  for (std::size_t j = 0; j < n; ++j) {
    if (!g.steered[j]) continue;
    const double lever = g.axle_x_m[j] - g.pole_x_m;  // negative behind the pole
    double mean = std::atan(lever * kappa);
    mean = std::clamp(mean, -g.max_steer_rad[j], g.max_steer_rad[j]);
    // From the clipped mean angle the axle's own radius; tan δ_L = lever/(R − B/2) written with
    // curvature k_j = tan(mean)/lever so that straight ahead stays finite.
    const double tm = std::tan(mean);
    const double half_b = 0.5 * g.track_m[j];
    // tan δ_L = lever/(R − B/2) = lever·k/(1 − k·B/2) with k = 1/R = tm/lever.
    double left = mean, right = mean;
    if (lever != 0.0) {
      const double k = tm / lever;
      left = std::atan2(lever * k, 1.0 - k * half_b);
      right = std::atan2(lever * k, 1.0 + k * half_b);
    }
    out[j] = {mean, left, right};
  }
  return out;
}

std::vector<AxleSteer> steer_angle_rates(const SteeringGeometry& g, double steer_wheel_rad) {
  const std::size_t n = g.axle_x_m.size();
  std::vector<AxleSteer> out(n);
  const double t1 = std::tan(steer_wheel_rad / g.ratio);
  const double lever1 = g.axle_x_m[g.first_steered] - g.pole_x_m;
  const double kappa = t1 / lever1;
  const double dkappa = (1.0 + t1 * t1) / (g.ratio * lever1);  // dκ/dδ_sw
  for (std::size_t j = 0; j < n; ++j) {
    if (!g.steered[j]) continue;
    const double lever = g.axle_x_m[j] - g.pole_x_m;
    const double a = lever * kappa;
    // Held at the limit: the clipped mean, and with it both wheels, no longer follow δ_sw.
    if (std::fabs(std::atan(a)) > g.max_steer_rad[j]) continue;
    // Unclipped, the axle's own curvature is κ: δ = atan(a), δ_L,R = atan2(a, 1 ∓ κ B/2), and
    // d atan2(lever κ, 1 − κ b)/dκ = lever/((1 − κ b)² + (lever κ)²).
    const double half_b = 0.5 * g.track_m[j];
    const double cl = 1.0 - kappa * half_b, cr = 1.0 + kappa * half_b;
    out[j] = {lever / (1.0 + a * a) * dkappa, lever / (cl * cl + a * a) * dkappa,
              lever / (cr * cr + a * a) * dkappa};
  }
  return out;
}

}  // namespace iwdsim::core
