// Steady-state handling of a vehicle, as an experienced driver knows it (docs/model.md §7: the
// automatic driver's k_μ is read per wheel; its steering goes through the steering law of §1.2).
//
// Measured once from the vehicle model by quasi-steady ramp-steer tests at constant speed on a
// flat road of friction μ_ref (the ISO 4138 "constant speed, varying steer" method): for each
// test speed the steering wheel is turned slowly from straight ahead until the vehicle turns no
// tighter, and each sample records the steering-wheel angle, the path curvature r/v and the
// largest lateral friction use |F_y|/(μ F_z) of any wheel.
//
// Other friction levels follow by similarity: tyre forces are μ F_z φ(σ) (docs/model.md §3.2), so
// at the same path curvature and the same a_y/(μ g) the slip state is the same; a speed v on
// friction μ is looked up at the equivalent test speed v_eq = v √(μ_ref/μ).
#pragma once

#include <vector>

#include "core/vehicle_model.hpp"

namespace iwdsim::driver {

struct HandlingMapSettings {
  double mu_ref = 0.2;  ///< friction of the test road [-], (0, 1]
  /// Test speeds [m/s], increasing; lookups outside are held at the ends.
  std::vector<double> speeds_mps = {1.5, 3.0, 5.0, 8.0, 12.0, 17.0, 23.0};
  double ramp_time_s = 3.0;       ///< the steering angle grows as e^{t/T} [s], > 0 ...
  double ramp_speed_mps = 10.0;   ///< ... with T scaled by v/ramp_speed_mps above it [m/s], > 0
  double frame_s = 0.05;          ///< steering held over frames of this length [s], > 0
  double start_steer_rad = 0.02;  ///< first steering-wheel angle of the ramp [rad], > 0
  /// Samples pair the curvature with the angle this long before, at ramp_speed_mps, in
  /// proportion to speed (the path answers the steering later the faster the vehicle goes) [s]
  double response_lag_s = 0.25;
  double sample_s = 0.1;  ///< time between samples [s], >= frame_s
  /// Step-steer test at each speed: steering-wheel step, small enough to stay in the linear
  /// range at the fastest test speed [rad], > 0 ...
  double step_steer_rad = 0.03;
  double step_frame_s = 0.01;  ///< ... held over frames of this length [s], > 0 ...
  double step_time_s = 3.0;    ///< ... for this long, the last sixth taken as settled [s], > 0
};

class HandlingMap {
 public:
  /// Runs the ramp-steer tests on `model`'s vehicle (cooling off, which does not change the
  /// mechanics). Deterministic; about 0.1 s of wall time for the paper's 8x8.
  static HandlingMap measure(const core::VehicleModel& model, const HandlingMapSettings& s = {});

  /// Steering-wheel angle that holds path curvature `k_per_m` (signed, left positive) at speed
  /// `v_mps` on friction `mu` [rad]; beyond what the vehicle can do, the angle of its tightest
  /// turn.
  double steer_for(double k_per_m, double v_mps, double mu) const;
  /// Steady path curvature for steering-wheel angle `steer_rad` (signed) [1/m].
  double curvature_for(double steer_rad, double v_mps, double mu) const;
  /// Largest lateral friction use of any wheel when following |k| at v on μ [-]; 1 beyond what
  /// the vehicle can do.
  double wheel_use(double k_abs_per_m, double v_mps, double mu) const;
  /// Largest |k| that keeps wheel_use <= `use_max` at v on μ [1/m] (0 where even straight
  /// ahead uses more).
  double curvature_limit(double v_mps, double mu, double use_max) const;
  /// Time the path curvature takes to reach 63 % (`settled` false) or 95 % (true) of its new
  /// value after a step of the steering wheel, at v on μ [s] (step-steer test, ISO 7401).
  double turn_response_s(double v_mps, double mu, bool settled) const;
  /// Highest speed at which following |k| on μ keeps wheel_use <= `use_max` [m/s].
  double speed_limit(double k_abs_per_m, double mu, double use_max) const;

 private:
  struct Run {
    double v_mps = 0.0;                 ///< test speed
    std::vector<double> steer_rad;      ///< increasing
    std::vector<double> k_per_m;        ///< pole-point curvature r/v, increasing (cut where the
                                        ///< vehicle turns no tighter)
    std::vector<double> k_force_per_m;  ///< a_y/v², non-decreasing (running maximum)
    std::vector<double> wheel_use;      ///< non-decreasing (running maximum)
    double t63_s = 0.0, t95_s = 0.0;    ///< step-steer response times
  };
  // Step-steer test at v_test on `road`: fills run.t63_s and run.t95_s.
  static void step_response(const core::VehicleModel& m, const core::Route& road, double v_test,
                            const HandlingMapSettings& s, Run& run);
  // Bracketing runs and weight for an equivalent speed.
  void bracket(double v_eq, std::size_t& j, double& w) const;
  // of_run(run) blended between the runs that bracket v on μ.
  template <class F>
  double blend(double v_mps, double mu, F of_run) const;
  // Tightest curvature of a run by both of its measures [1/m].
  static double tightest(const Run& r);
  // Wheel use of one run at |k| (1 beyond its tightest turn).
  static double use_of_run(const Run& r, double k_abs_per_m);
  std::vector<Run> runs_;
  double mu_ref_ = 0.2;
};

}  // namespace iwdsim::driver
