// Longitudinal dynamics against closed forms: full-throttle start through the envelope (2) with
// the effective mass, and coast-down with rolling resistance and aerodynamic drag (docs/model.md
// §1, §2).
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "sim_fixture.hpp"

using namespace iwdsim;

namespace {

// Effective mass: body plus wheel and rotor inertia seen at the contact point.
double effective_mass(const core::VehicleDef& v, const core::VehicleModel& m) {
  return v.mass_kg + static_cast<double>(m.wheels().size()) * m.wheel_inertia_kgm2() /
                         (v.tyre.rolling_radius_m * v.tyre.rolling_radius_m);
}

}  // namespace

TEST(Longitudinal, FullThrottleStartFollowsEnvelopeIntegral) {
  core::VehicleDef v = core::paper_8x8();
  v.aero.cda_m2 = 0.0;
  v.slip_limiter.enabled = false;
  v.tyre.sigma0 = 0.01;  // low-slip limit: the closed form assumes rolling without slip
  v.tyre.turning_moment = false;
  v.cooling.enabled = false;
  const double f = 0.01;
  test::Run run(v, {0.0, 0.0, 1.0, f}, 0.0);
  const double me = effective_mass(v, *run.model);
  const int n = 8;
  const double rd = v.tyre.rolling_radius_m, ig = v.gear.ratio, eta = v.gear.efficiency;
  const double B = f * v.mass_kg * core::kGravity_mps2;         // rolling resistance [N]
  const double F0 = n * ig * eta * v.motor.max_torque_nm / rd;  // constant-torque force [N]
  const double A = n * eta * v.motor.max_power_w;               // wheel power [W]
  const double vc = v.motor.max_power_w / v.motor.max_torque_nm * rd / ig;  // corner speed
  const double tc = me * vc / (F0 - B);
  // Speed where the torque starts to ramp down to 0 at ω_max.
  const double v_ramp = (1.0 - v.motor.cutoff_ramp_fraction) * v.motor.max_speed_radps * rd / ig;
  auto v_closed = [&](double t) {
    if (t <= tc) return (F0 - B) / me * t;
    // t(v) = tc + me[(vc − v)/B + (A/B²) ln((A − B vc)/(A − B v))], solved by bisection.
    double lo = vc, hi = A / B * 0.999999;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double tm =
          tc + me * ((vc - mid) / B + A / (B * B) * std::log((A - B * vc) / (A - B * mid)));
      (tm < t ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  double worst = 0.0;
  run.run(
      40.0,
      [](double) {
        return core::DriverInput{1.0, 0.0, 0.0};
      },
      [&](double t, const core::Simulator& sim) {
        if (t < 1.0) return;                      // the first second builds up slip from standstill
        if (v_closed(t) > 0.97 * v_ramp) return;  // the ω_max ramp is not in the closed form
        const double vx = sim.state()[core::kVx];
        worst = std::max(worst, std::fabs(vx - v_closed(t)) / v_closed(t));
      });
  std::printf(
      "full-throttle start: worst relative speed error over 1..40 s = %.3e (v(40) = %.2f m/s)\n",
      worst, run.y()[core::kVx]);
  EXPECT_LT(worst, 0.015);                       // residual 1.8e-3 (remaining slip)
  EXPECT_GT(run.y()[core::kVx], 0.97 * v_ramp);  // the comparison covered the whole envelope
  // Above ω_max the motors give nothing: the speed settles just below the ramp's end.
  EXPECT_LT(run.y()[core::kVx], v.motor.max_speed_radps * rd / ig);
}

TEST(Longitudinal, CoastDownMatchesClosedForm) {
  core::VehicleDef v = core::paper_8x8();
  v.tyre.turning_moment = false;
  v.cooling.enabled = false;
  const double f = 0.02;
  const double v0 = 25.0;
  test::Run run(v, {0.0, 0.0, 0.8, f}, v0);
  const double me = effective_mass(v, *run.model);
  const double B = f * v.mass_kg * core::kGravity_mps2;
  const double K = 0.5 * v.aero.air_density_kgpm3 * v.aero.cda_m2;
  // me dv/dt = −(B + K v²)  →  v(t) = √(B/K) tan(atan(v0 √(K/B)) − t √(BK)/me)
  auto v_closed = [&](double t) {
    return std::sqrt(B / K) *
           std::tan(std::atan(v0 * std::sqrt(K / B)) - t * std::sqrt(B * K) / me);
  };
  double worst = 0.0;
  run.run(
      60.0, [](double) { return core::DriverInput{}; },
      [&](double t, const core::Simulator& sim) {
        worst = std::max(worst, std::fabs(sim.state()[core::kVx] - v_closed(t)) / v_closed(t));
      });
  std::printf("coast-down: worst relative speed error over 60 s = %.3e (v(60) = %.2f m/s)\n", worst,
              run.y()[core::kVx]);
  EXPECT_LT(worst, 1e-3);  // residual 8.4e-5
}
