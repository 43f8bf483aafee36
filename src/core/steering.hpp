// Multi-axle Ackermann steering with gear ratio (docs/model.md §1.2).
// All steered axles turn about one pole on a line perpendicular to the vehicle at x_p.
#pragma once

#include <vector>

namespace iwdsim::core {

/// Geometry the steering law needs, positions measured ahead of the rear axle [m].
struct SteeringGeometry {
  double ratio = 10.0;                ///< steering-wheel angle / mean angle of first steered axle
  double pole_x_m = 0.0;              ///< x_p [m]
  int first_steered = 0;              ///< index of the first (front-most) steered axle
  std::vector<double> axle_x_m;       ///< axle positions [m]
  std::vector<double> track_m;        ///< axle tracks [m]
  std::vector<bool> steered;          ///< which axles steer
  std::vector<double> max_steer_rad;  ///< limit of each axle's mean angle [rad]
};

/// Road-wheel angles of one axle [rad], positive turning left (ISO 8855).
struct AxleSteer {
  double mean_rad = 0.0;
  double left_rad = 0.0;
  double right_rad = 0.0;
};

/// Turn radius of the pole line for a steering-wheel angle, R = (x_1 − x_p)/tan δ_1 [m]
/// (signed: positive = turning left); +inf when driving straight.
double steering_radius_m(const SteeringGeometry& g, double steer_wheel_rad);

/// Angles of every axle (unsteered axles get 0). Axles behind the pole steer the other way.
/// Straight ahead gives exactly 0 without dividing by zero; each axle's mean angle is clipped to
/// its limit, and the left/right angles follow from the clipped mean.
std::vector<AxleSteer> steer_angles(const SteeringGeometry& g, double steer_wheel_rad);

/// Derivatives of those angles with respect to the steering-wheel angle, dδ/dδ_sw [-], exact
/// (the chain rule through κ of the same law, docs/model.md §1.3): unsteered axles and axles
/// held at their limit (|unclipped mean| > max) get 0; axles behind the pole get negative rates.
std::vector<AxleSteer> steer_angle_rates(const SteeringGeometry& g, double steer_wheel_rad);

}  // namespace iwdsim::core
