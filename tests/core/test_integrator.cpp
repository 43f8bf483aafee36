// RKF45 (ARKODE, Fehlberg 6-4-5) on an ODE with a known solution: fourth/fifth-order
// convergence, and the adaptive error control meets the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/simulator.hpp"

using namespace iwdsim;

namespace {

// Harmonic oscillator with decay: y'' = −y − 0.1 y', y(0) = 1, y'(0) = 0; closed form.
struct Damped final : core::OdeFunction {
  void rhs(double, const double* y, double* yd) override {
    yd[0] = y[1];
    yd[1] = -y[0] - 0.1 * y[1];
  }
  static double exact(double t) {
    const double z = 0.05, wd = std::sqrt(1 - z * z);
    return std::exp(-z * t) * (std::cos(wd * t) + z / wd * std::sin(wd * t));
  }
};

}  // namespace

TEST(Integrator, FehlbergConvergesAtFifthOrderWithFixedSteps) {
  // ARKODE advances with the 5th-order solution of the 6-4-5 pair (local extrapolation), so the
  // global error falls as h^5; a 4th-order method would give a slope of 4.
  double prev_err = 0;
  std::printf("fixed step   error        observed order\n");
  double last_order = 0;
  for (double h : {0.2, 0.1, 0.05, 0.025}) {
    Damped f;
    std::vector<double> y{1.0, 0.0};
    core::integrate_ode(f, 0.0, 10.0, y, 1e-3, 1e-3, h);
    const double err = std::fabs(y[0] - Damped::exact(10.0));
    if (prev_err > 0) last_order = std::log2(prev_err / err);
    std::printf("%10.4f   %.3e    %.2f\n", h, err, last_order);
    prev_err = err;
  }
  EXPECT_GT(last_order, 4.5);  // observed 5.03
  EXPECT_LT(last_order, 5.5);
}

TEST(Integrator, AdaptiveErrorTracksTolerance) {
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    Damped f;
    std::vector<double> y{1.0, 0.0};
    const auto st = core::integrate_ode(f, 0.0, 10.0, y, rtol, rtol * 1e-2);
    const double err = std::fabs(y[0] - Damped::exact(10.0));
    std::printf("rtol %.0e: error %.3e after %ld steps\n", rtol, err, st.steps);
    EXPECT_LT(err, 100 * rtol);
  }
}
