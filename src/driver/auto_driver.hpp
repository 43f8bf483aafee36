// Automatic driver (SPEC §7): preview (pure-pursuit) steering on the route centre line mapped
// through the multi-axle steering law; speed choice from curvature, friction and lateral
// acceleration limits ahead, smoothed backwards by the braking deceleration; PI control of h with
// a reaction delay; friction brakes only where the regenerative envelope is not enough.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "core/driver.hpp"
#include "core/route.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::driver {

/// Driver parameters. Presets by qualification (SPEC §7); every field can be overridden.
struct AutoDriverParams {
  std::string qualification = "average";
  double reaction_s = 0.4;     ///< τ: delay between perception and the controls [s], >= 0
  double preview_s = 1.0;      ///< preview time of the steering target [s], > 0
  double preview_min_m = 4.0;  ///< shortest preview distance [m], > 0
  double k_mu = 0.55;          ///< share of the road friction used in curves [-], (0, 1]
  double ay_max_mps2 = 2.5;    ///< lateral acceleration the driver accepts [m/s²], > 0
  double a_dec_mps2 = 1.5;     ///< braking deceleration used to slow for what is ahead [m/s²], > 0
  double v_max_kmh = 90.0;     ///< highest speed the driver chooses [km/h], > 0
  double kp_per_mps = 0.5;     ///< proportional gain of h on speed error [1/(m/s)], >= 0
  double ki_per_m = 0.1;       ///< integral gain [1/m], >= 0
  double brake_gain = 1.0;     ///< friction brake per unit of demand beyond full regeneration [-]
  double pedal_rate_per_s = 2.0;  ///< fastest change of h and of brake a foot makes [1/s], > 0
  double steer_rate_radps = 6.0;  ///< fastest steering-wheel speed [rad/s], > 0
};

/// Presets novice / average / expert (SPEC §7). Throws std::invalid_argument for another name.
AutoDriverParams auto_driver_preset(const std::string& qualification);

class AutoDriver final : public core::Driver {
 public:
  /// `route` must outlive the driver.
  AutoDriver(AutoDriverParams p, const core::Route& route);
  core::DriverInput command(const core::Simulator& sim) override;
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

  /// Speed limit the driver plans for at the centre-of-mass position now [m/s]: the local limit
  /// v_lim(s) smoothed backwards by a_dec (what the speed controller aims at, before delay).
  double planned_speed_mps() const { return planned_mps_; }
  /// Local limit v_lim(s) at the vehicle's position [m/s] (without the backward smoothing).
  double local_limit_mps() const { return local_limit_mps_; }
  /// Signed lateral distance of the centre of mass from the centre line [m], left positive.
  double lateral_offset_m() const { return lateral_m_; }
  /// Arc length of the vehicle's projection on the centre line [m].
  double route_s_m() const { return s_route_; }

 private:
  double local_limit(const core::RoadPoint& road) const;
  double planned_speed(double s_m);

  AutoDriverParams p_;
  const core::Route& route_;
  road::RouteGeometry geometry_;
  // Road ahead on a 1 m grid from grid_s0_ on (cache of route look-ups).
  struct GridPoint {
    double v_lim_mps;  // local limit v_lim(s)
    double g_mu_mps2;  // k_μ μ(s) g: the friction budget the driver uses
    double k_abs;      // |k(s)|
  };
  std::deque<GridPoint> grid_;
  std::vector<double> profile_;  // scratch: backward speed profile over the grid
  long grid_s0_ = 0;
  std::deque<core::DriverInput> delay_;
  core::DriverInput last_{};
  double integral_ = 0.0;
  double s_route_ = 0.0, lateral_m_ = 0.0, planned_mps_ = 0.0, local_limit_mps_ = 0.0;
  bool started_ = false;
  bool started_speed_ = false;
  double v_prev_ = 0.0;
};

}  // namespace iwdsim::driver
