// Automatic driver (docs/model.md §7): preview steering on the route centre line mapped through the
// vehicle's steering; speed choice from curvature, friction and lateral-acceleration limits
// ahead, smoothed backwards by the braking deceleration; speed control with a reaction delay;
// friction brakes only where the regenerative envelope is not enough.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "core/driver.hpp"
#include "core/param_table.hpp"
#include "core/route.hpp"
#include "driver/handling_map.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::driver {

/// Driver parameters. Presets by qualification (docs/model.md §7); every field can be overridden.
/// Keys, ranges and docs: auto_driver_params() (`iwdsim check --list driver`).
struct AutoDriverParams {
  std::string qualification = "average";
  double reaction_s = 0.4;     ///< τ: delay between perception and the controls [s]
  double preview_s = 1.0;      ///< preview time of the steering target [s]
  double preview_min_m = 6.0;  ///< shortest preview distance, about a vehicle length [m]
  double k_mu = 0.55;          ///< largest share of the friction any wheel may use laterally [-]
  /// Share of k_μ the speed plan keeps free for steering corrections and for the vehicle
  /// turning in when it slows [-]: steady turns are planned at k_μ (1 − reserve).
  double lateral_reserve = 0.25;
  double ay_max_mps2 = 2.5;       ///< lateral acceleration the driver accepts [m/s²]
  double a_dec_mps2 = 1.5;        ///< braking deceleration used to slow for what is ahead [m/s²]
  double v_max_kmh = 90.0;        ///< highest speed the driver chooses [km/h]
  double anticipation_s = 0.5;    ///< how far beyond τ the driver already slows for the plan [s]
  double speed_gain_per_s = 1.0;  ///< acceleration asked per m/s of speed error [1/s]
  double resistance_s = 0.25;     ///< time the driver takes to feel a change of resistance [s]
  double speed_margin = 0.06;     ///< share below the planned speed the driver holds [-]
  double speed_margin_min_mps = 0.25;  ///< ... and at least this much [m/s]
  double brake_gain = 1.0;  ///< friction brake per unit of force demand beyond regeneration [-]
  double pedal_rate_per_s = 2.0;  ///< fastest change of h and of brake a foot makes [1/s]
  double steer_rate_radps = 6.0;  ///< fastest steering-wheel speed [rad/s]
  /// How fast the driver notices that the vehicle turns more or less than he expects [s].
  /// Quicker for a quicker driver (presets τ/2.4 to τ/2.7); slower, it lags the turn-in under
  /// braking. Its internal model follows the vehicle's measured step-steer response, so a quick
  /// observer does not chase the driver's own delayed corrections.
  double turn_observer_s = 0.15;
  /// Shortest time the driver allows the vehicle to answer the steering [s]; it uses the
  /// vehicle's step-steer settling time (handling map, t95) where that is longer. (Below the
  /// default the map's t95 is used at mid speeds too, where it is up to 70 % off the vehicle's:
  /// HandlingMap.TurnResponseTimesMatchAStepSteer.)
  double yaw_lag_s = 0.3;
};

/// Presets novice / average / expert (docs/model.md §7). Throws std::invalid_argument for
/// another name.
AutoDriverParams auto_driver_preset(const std::string& qualification);

/// The parameter table of the numbers (keys of a scenario's `driver:` mapping); defaults: the
/// average preset, which is AutoDriverParams{}.
const core::ParamTable<AutoDriverParams>& auto_driver_params();
/// Every field against the table; empty when the driver may be built. Key paths `driver.…`.
std::vector<core::ParamProblem> check(const AutoDriverParams& p);
/// check() as "KEY: found ...; allowed ..." lines; AutoDriver refuses parameters with any.
std::vector<std::string> validate(const AutoDriverParams& p);
/// Every table row with its key path `driver.…` and the novice / average / expert defaults
/// (`iwdsim check --list driver`).
std::vector<core::ParamInfo> auto_driver_param_list();

class AutoDriver final : public core::Driver {
 public:
  /// `route` must outlive the driver; `handling` is the map of the vehicle it will drive
  /// (HandlingMap::measure, shared by every driver of that vehicle: sim::HandlingMaps).
  AutoDriver(AutoDriverParams p, const core::Route& route,
             std::shared_ptr<const HandlingMap> handling);
  AutoDriver(AutoDriverParams, core::Route&&, std::shared_ptr<const HandlingMap>) = delete;
  core::DriverInput command(const core::Observation& obs) override;
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<AutoDriver>(*this);
  }
  std::string describe() const override { return "auto " + p_.qualification; }
  std::vector<std::string> channel_names() const override {
    return {"driver_planned_speed_kmh", "driver_local_limit_kmh", "driver_lateral_offset_m",
            "driver_route_s_m"};
  }
  void channels(double* out) const override {
    out[0] = planned_mps_ * 3.6;
    out[1] = local_limit_mps_ * 3.6;
    out[2] = lateral_m_;
    out[3] = s_route_;
  }

  /// The controls are handed to this driver while they do `current` (from a person): its hands
  /// and feet start from there, within their rate limits, instead of from its own last input.
  void take_controls(const core::DriverInput& current) {
    last_ = current;
    k_last_per_m_ = k_model_per_m_;
  }

  /// Speed limit the driver plans for at the centre-of-mass position now [m/s]: the local limit
  /// v_lim(s) smoothed backwards by a_dec.
  double planned_speed_mps() const { return planned_mps_; }
  /// Local limit v_lim(s) at the vehicle's position [m/s] (without the backward smoothing).
  double local_limit_mps() const { return local_limit_mps_; }
  /// Signed lateral distance of the centre of mass from the centre line [m], left positive.
  double lateral_offset_m() const { return lateral_m_; }
  /// Arc length of the vehicle's projection on the centre line [m].
  double route_s_m() const { return s_route_; }

 private:
  double local_limit(double k_abs_per_m, double dk_ds_abs_per_m2, double mu) const;
  void learn_vehicle(const core::VehicleModel& m);
  /// Recomputes the backward speed profile over the horizon ahead of `s_m`.
  void update_profile(double s_m);
  /// Profile interpolated at `s_m` [m/s].
  double profile_at(double s_m) const;
  /// Lowest profile speed over [s_from, s_to] [m/s].
  double profile_min(double s_from_m, double s_to_m) const;
  struct GridPoint;
  double steer_command(const core::Observation& obs, double v_mps, const GridPoint& here);
  core::DriverInput pedal_command(const core::Observation& obs, double v_mps,
                                  const GridPoint& here);
  // The stages of pedal_command (docs/model.md §7).
  struct SpeedTarget {
    double v_mps = 0.0;      // the speed aimed at
    double a_ff_mps2 = 0.0;  // feedforward along it (braking only)
  };
  struct ControlForces {
    double envelope_n = 0.0, regen_n = 0.0;  // motors at h = 1 and h = −1 (as a positive force)
    double brake_n = 0.0;                    // friction brakes at full demand
    double m_eff_kg = 0.0;                   // equivalent mass of body and wheels
    double accel_mps2(double h, double brake) const;  // what the controls give
  };
  SpeedTarget speed_target(double v_mps) const;
  ControlForces control_forces(const core::Observation& obs, double v_mps) const;
  void update_resistance(const core::Observation& obs, const ControlForces& forces,
                         double v_long_mps);
  double predicted_speed(const ControlForces& forces, double v_long_mps, double frame_s) const;
  double acceleration_demand(double v_mps, const GridPoint& here, double a_wanted_mps2) const;
  core::DriverInput pedals_for(double f_need_n, const ControlForces& forces) const;

  AutoDriverParams p_;
  const core::Route& route_;
  road::RouteGeometry geometry_;
  std::shared_ptr<const HandlingMap> handling_;
  // Road ahead on a 1 m grid of centre-line arc length from grid_s0_ on.
  struct GridPoint {
    double k_per_m;     // k(s)
    double mu;          // μ(s)
    double v_lim_mps;   // local limit v_lim(s); 0 until the neighbours ahead are known
    double g_mu_mps2;   // k_μ μ g with the lowest μ under the wheels: the friction budget the
                        // driver uses; 0 until the neighbours are known
    double grade_mps2;  // deceleration the grade gives, g sin α
  };
  /// Grid values interpolated at `s_m` (the route itself outside the grid).
  GridPoint grid_at(double s_m) const;
  double k_behind_ = 0.0;  // k of the grid point before grid_s0_
  std::deque<GridPoint> grid_;
  std::vector<double> profile_;  // scratch: backward speed profile over the grid
  long grid_s0_ = 0;
  // Decisions on their way to the controls (reaction delay), with the steady path curvature
  // each steering angle gives (for the prediction).
  struct Pending {
    core::DriverInput in;
    double k_ss_per_m;
  };
  std::deque<Pending> delay_;
  core::DriverInput last_{};       // what the controls do now
  double k_last_per_m_ = 0.0;      // steady path curvature of last_.steer_wheel_rad
  double k_model_per_m_ = 0.0;     // internal model: curvature the applied steering gives by now
  double k_excess_per_m_ = 0.0;    // observed curvature beyond the internal model
  double kappa_prev_per_m_ = 0.0;  // path curvature of the last steering decision [1/m]
  double a_res_mps2_ = 0.0;  // felt resistance: measured acceleration less the controls' share
  double v_prev_ = 0.0;
  double yaw_use_s2_ = 0.0;  // lateral use per yaw acceleration and friction, × μ [s²]
  double f_brake_n_ = 0.0;   // friction brake force at full demand [N]
  double m_eff_kg_ = 0.0;    // equivalent mass of body and wheels [kg]
  long footprint_behind_ = 0, footprint_ahead_ = 0;  // wheels behind / ahead of the CG [grid m]
  bool vehicle_known_ = false;
  double s_route_ = 0.0, lateral_m_ = 0.0, planned_mps_ = 0.0, local_limit_mps_ = 0.0;
  bool started_ = false;
};

}  // namespace iwdsim::driver
