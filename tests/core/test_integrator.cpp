// RKF45 (ARKODE, Fehlberg 6-4-5) on an ODE with a known solution: fourth/fifth-order
// convergence, and the adaptive error control meets the tolerance; the same for the IMEX pairs of
// the benchmarks (docs/performance.md §7) on a split stiff problem with a known solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <initializer_list>
#include <vector>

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

namespace {

// The damped oscillator driving a stiff first-order lag, y2' = λ y2 + c y0, split as the
// Simulator splits (docs/performance.md §7): fi = λ y2 (diagonal Jacobian), fe = the rest.
// Closed form: y0 = Re(K e^{μt}), μ = −ζ + iω_d, K = 1 − iζ/ω_d; y2 = Re(P e^{μt}) + (y2(0) −
// Re P) e^{λt}, P = cK/(μ − λ).
struct StiffLag final : core::ImexOdeFunction {
  static constexpr double kLambda = -50.0, kC = 5.0;
  void explicit_rhs(double, const double* y, double* yd) override {
    yd[0] = y[1];
    yd[1] = -y[0] - 0.1 * y[1];
    yd[2] = kC * y[0];
  }
  void implicit_rhs(double, const double* y, double* yd) override {
    yd[0] = yd[1] = 0.0;
    yd[2] = kLambda * y[2];
  }
  void implicit_diagonal(double, const double*, double* d) override {
    d[0] = d[1] = 0.0;
    d[2] = kLambda;
  }
  static std::array<double, 3> exact(double t) {
    const double z = 0.05, wd = std::sqrt(1 - z * z);
    const std::complex<double> mu(-z, wd), k(1.0, -z / wd);
    const std::complex<double> e = std::exp(mu * t), p = kC * k / (mu - kLambda);
    return {(k * e).real(), (mu * k * e).real(),
            (p * e).real() + (0.0 - p.real()) * std::exp(kLambda * t)};
  }
};

double imex_order(core::SolverSettings::Method m, std::initializer_list<double> steps) {
  double prev_err = 0, order = 0;
  for (double h : steps) {
    StiffLag f;
    std::vector<double> y{1.0, 0.0, 0.0};
    core::integrate_ode_imex(f, m, 0.0, 10.0, y, 1e-3, 1e-3, h);
    const auto ex = StiffLag::exact(10.0);
    double err = 0;
    for (int i = 0; i < 3; ++i) err = std::max(err, std::fabs(y[i] - ex[i]));
    if (prev_err > 0) order = std::log2(prev_err / err);
    std::printf("%10.4f   %.3e    %.2f\n", h, err, order);
    prev_err = err;
  }
  return order;
}

}  // namespace

TEST(Integrator, Rkf45IsTheDefaultMethod) {
  EXPECT_EQ(core::SolverSettings{}.method, core::SolverSettings::Method::kRkf45);
}

// The IMEX pairs of ARKODE 6.4.1 that docs/performance.md §7 measures, checked for their order
// on the split closed form (the explicit table of ARK4(3)6L[2]SA is wrong in this SUNDIALS,
// docs/performance.md §3, so none is trusted unchecked). h|λ| from 2 down to 0.25.
TEST(Integrator, ImexArk324ConvergesAtThirdOrderWithFixedSteps) {
  const double order =
      imex_order(core::SolverSettings::Method::kImexArk324, {0.04, 0.02, 0.01, 0.005});
  EXPECT_GT(order, 2.7);
  EXPECT_LT(order, 3.5);
}

TEST(Integrator, ImexArk437ConvergesAtFourthOrderWithFixedSteps) {
  const double order =
      imex_order(core::SolverSettings::Method::kImexArk437, {0.04, 0.02, 0.01, 0.005});
  EXPECT_GT(order, 3.7);
  EXPECT_LT(order, 4.5);
}

TEST(Integrator, ImexArk548ConvergesAtFifthOrderWithFixedSteps) {
  const double order =
      imex_order(core::SolverSettings::Method::kImexArk548, {0.08, 0.04, 0.02, 0.01});
  EXPECT_GT(order, 4.5);
  EXPECT_LT(order, 5.5);
}

TEST(Integrator, ImexAdaptiveErrorTracksTolerance) {
  for (auto m :
       {core::SolverSettings::Method::kImexArk324, core::SolverSettings::Method::kImexArk437,
        core::SolverSettings::Method::kImexArk548}) {
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
      StiffLag f;
      std::vector<double> y{1.0, 0.0, 0.0};
      const auto st = core::integrate_ode_imex(f, m, 0.0, 10.0, y, rtol, rtol * 1e-2);
      const auto ex = StiffLag::exact(10.0);
      double err = 0;
      for (int i = 0; i < 3; ++i) err = std::max(err, std::fabs(y[i] - ex[i]));
      std::printf("method %d rtol %.0e: error %.3e after %ld steps, %ld Newton iterations\n",
                  static_cast<int>(m), rtol, err, st.steps, st.newton_iters);
      EXPECT_LT(err, 100 * rtol);
    }
  }
}
