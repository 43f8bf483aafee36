// The live figures of a run (docs/architecture.md, "The drive loop and the live figures"): what
// a front end that shows a run as it goes (the window's dashboard, a telemetry stream) reads of
// a session's present state, in one plain struct. They are computed only when a consumer asks
// (live_figures()), never by the session itself, so batch runs, which never ask, pay nothing.
// Every figure comes from the session (its state, outputs, inputs and RunStatistics); the
// consumer draws or sends them and computes none of the physics.
#pragma once

#include <string>
#include <vector>

namespace iwdsim::sim {

class Session;

/// A session's figures at its present frame end (or start, before the first frame).
struct LiveFigures {
  double time_s = 0.0;  ///< simulated time [s]

  // Motion (docs/model.md §1).
  double x_m = 0.0, y_m = 0.0;  ///< centre of mass in the route frame [m]
  double yaw_rad = 0.0;         ///< heading θ in the route frame [rad], counter-clockwise
  double speed_mps = 0.0;       ///< speed over ground |v| [m/s]
  double distance_m = 0.0;      ///< arc length s driven along the route [m]
  /// Running average speed v̄ = s / t so far [m/s] (RunStatistics).
  double average_speed_mps = 0.0;
  /// The vehicle's top speed: the motors' top rotor speed through the gear, on the tyres'
  /// rolling radius [m/s] (a property of the vehicle, the same all run).
  double top_speed_mps = 0.0;
  /// Electrical energy of the motors per distance so far [kWh/km]; 0 until 1 m is driven.
  double energy_per_km_kwh = 0.0;

  // What the driver did over the last frame (core::DriverInput).
  double motor_command = 0.0;    ///< h, before the slip limiter [-1, 1]: + drives, − regenerates
  double brake = 0.0;            ///< friction brake pedal [0, 1]
  double steer_wheel_rad = 0.0;  ///< steering-wheel angle [rad], positive turns left
  /// M_sw: the torque the tyres put on the steering wheel (docs/model.md §1.3) [N·m], positive
  /// turns the wheel left; what force feedback sends (steering_torque_nm()).
  double steering_torque_nm = 0.0;

  /// One driven wheel's motor (in the vehicle's wheel order).
  struct Motor {
    std::string wheel;             ///< the wheel's name ("1L", …)
    double torque_nm = 0.0;        ///< motor torque at the rotor [N·m], + driving
    double torque_limit_nm = 0.0;  ///< the envelope at the present rotor speed (eq. (2)) [N·m]
    double power_kw = 0.0;         ///< mechanical power torque × rotor speed [kW], + driving
    double speed_rpm = 0.0;        ///< rotor speed [rpm]
    double motor_command = 0.0;    ///< h after the slip limiter [-1, 1]
    double mu = 0.0;               ///< friction coefficient of the road under the wheel [-]
    /// Share of the friction the tyre uses, |(Fx, Fy)| / (μ Fz) [-] (1: at the limit); 0 while
    /// the wheel is lifted (Fz ≤ 0).
    double friction_use = 0.0;
  };
  std::vector<Motor> motors;

  // The cooling loop (docs/model.md §4); the temperatures only when `cooling`.
  bool cooling = false;
  double motor_inlet_c = 0.0;          ///< T1, pipe radiator → motors [°C]
  std::vector<double> motor_outlet_c;  ///< T2 of each motor [°C]
  double radiator_inlet_c = 0.0;       ///< T3, pipe motors → radiator [°C]
  double radiator_c = 0.0;             ///< T4, radiator [°C]
  double ambient_c = 0.0;              ///< the scenario's ambient temperature [°C]
  double outlet_limit_c = 0.0;         ///< the outlet temperature the duty analysis holds to [°C]
};

/// The live figures of `session` now.
LiveFigures live_figures(const Session& session);

/// The steering torque of LiveFigures alone [N·m], for a consumer that needs it every frame
/// (force feedback) and the rest only at its own rate.
double steering_torque_nm(const Session& session);

}  // namespace iwdsim::sim
