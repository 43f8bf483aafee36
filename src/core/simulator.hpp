// Time integration and frame stepping (docs/model.md §5): one ODE of every state, advanced by the
// Runge–Kutta–Fehlberg 4(5) method of SUNDIALS ARKODE (Fehlberg 6-4-5 table) with adaptive step
// size inside frames during which the driver inputs are held. Batch runs and the real-time
// simulator both step through Simulator::step_frame, so the same inputs give the same trajectory.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/route.hpp"
#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"

namespace iwdsim::core {

/// Integrator settings (scenario key `solver`).
struct SolverSettings {
  /// The integration method. kRkf45 (the default, the only one scenario files reach) is ARKODE
  /// ERKStep with the Fehlberg 6-4-5 table. The others are ARKODE ARKStep additive Runge–Kutta
  /// (IMEX) pairs with the stiff wheel-spin terms of each ω̇ implicit (docs/performance.md §7),
  /// for the benchmarks only.
  enum class Method {
    kRkf45,
    kImexArk324,  ///< ARK3(2)4L[2]SA, order 3
    kImexArk437,  ///< ARK4(3)7L[2]SA, order 4
    kImexArk548,  ///< ARK5(4)8L[2]SA, order 5
  };
  Method method = Method::kRkf45;
  double rtol = 1.0e-6;   ///< relative tolerance, > 0 (scenario files: (0, 1e-3])
  double atol = 1.0e-8;   ///< absolute tolerance of velocities [m/s, rad/s]; others scaled, > 0
  double frame_s = 0.01;  ///< frame length: inputs held constant over it [s], > 0
  long max_steps_per_frame = 20000;  ///< more steps than this in one frame is a failure
};

/// Integrator statistics (summary.json `solver`).
struct SolverStats {
  long steps = 0;
  long rejected_steps = 0;  ///< error-test failures
  long rhs_evals = 0;       ///< right-hand sides (IMEX: of the explicit part fe)
  // IMEX only (zero for RKF45):
  long rhs_evals_implicit = 0;  ///< evaluations of the implicit part fi
  long newton_iters = 0;        ///< nonlinear (Newton) iterations
  long linear_solves = 0;       ///< linear solves of the Newton iterations
  long jac_evals = 0;           ///< Jacobian evaluations
  long newton_fails = 0;        ///< steps retried because Newton did not converge
  double wall_s = 0.0;          ///< wall time spent inside step_frame [s]
  double sim_s = 0.0;           ///< simulated time [s]
  long frames = 0;
  double realtime_factor() const { return wall_s > 0 ? sim_s / wall_s : 0.0; }
};

/// The integration failed: step-size collapse, too much work in a frame, or a non-finite state.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& what, double time_s, std::vector<double> y,
                 const StateLayout& state_layout, DriverInput in)
      : std::runtime_error(what),
        t_s(time_s),
        state(std::move(y)),
        layout(state_layout),
        input(in) {}
  double t_s;
  std::vector<double> state;
  StateLayout layout;
  DriverInput input;
  /// Where it failed when not in the run itself, e.g. "the automatic driver's handling-map
  /// test: ramp steer at 1.5 m/s" (the test's time, state and inputs are then the test's, not
  /// the run's); empty for the run.
  std::string test;
  /// Named access to the failed state.
  StateView view() const { return StateView(state.data(), layout); }
};

/// The integrator on a general ODE (used by the convergence test and by Simulator):
/// dy/dt = f(t, y) integrated from t0 to t1 by ARKODE ERK with the Fehlberg 6-4-5 table.
/// With `fixed_step_s` > 0 the step is fixed (no error control) — for order-of-accuracy tests.
struct OdeFunction {
  virtual ~OdeFunction() = default;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
};
SolverStats integrate_ode(OdeFunction& f, double t0, double t1, std::vector<double>& y, double rtol,
                          double atol, double fixed_step_s = 0.0);

/// A split ODE dy/dt = fe(t, y) + fi(t, y) whose implicit part fi has a diagonal Jacobian.
struct ImexOdeFunction {
  virtual ~ImexOdeFunction() = default;
  virtual void explicit_rhs(double t, const double* y, double* ydot) = 0;
  virtual void implicit_rhs(double t, const double* y, double* ydot) = 0;
  /// ∂fi_k/∂y_k for every k.
  virtual void implicit_diagonal(double t, const double* y, double* diag) = 0;
};
/// The IMEX integrator of `method` (not kRkf45) on a split ODE, as the Simulator uses it
/// (ARKStep, Newton with a diagonal Jacobian); for order-of-accuracy tests with `fixed_step_s`.
SolverStats integrate_ode_imex(ImexOdeFunction& f, SolverSettings::Method method, double t0,
                               double t1, std::vector<double>& y, double rtol, double atol,
                               double fixed_step_s = 0.0);

/// Everything of a Simulator that decides what comes next (plain data, copyable): time, ODE
/// state, the last step size, the frame's held inputs and the road grid under the wheels.
struct SimulatorState {
  double t_s = 0.0;
  std::vector<double> y;
  double last_step_s = 0.0;
  FrameInputs held;
  bool prepared = false;
  double battery_sag_v = 0.0;  ///< the sag the next frame holds (FrameInputs::battery_sag_v) [V]
  RoadGrid road;
  SolverStats stats;
};

/// The error test of one trial step, replayed outside the integrator (docs/model.md §5.1): the
/// Fehlberg 6-4-5 step of size `h_s` from the current state under the current frame's
/// inputs, its embedded error estimate e and ARKODE's test ‖e ⊘ (rtol |y| + atol)‖_rms ≤ 1.
struct StepProbe {
  double h_s = 0.0;         ///< the step tried [s]
  double error_norm = 0.0;  ///< weighted RMS norm of the error estimate; > 1 fails the test
  std::vector<double> weighted_error;  ///< |e_i| / (rtol |y_i| + atol_i) per state [-]
};

/// Owns the integrator for one vehicle on one route.
class Simulator {
 public:
  /// `model` and `route` must outlive the simulator (temporaries are refused at compile time).
  Simulator(const VehicleModel& model, const Route& route, SolverSettings settings,
            std::vector<double> initial_state);
  Simulator(VehicleModel&&, const Route&, SolverSettings, std::vector<double>) = delete;
  Simulator(const VehicleModel&, Route&&, SolverSettings, std::vector<double>) = delete;
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advances one frame with `input` held; throws NumericalError on failure.
  void step_frame(const DriverInput& input);

  double time_s() const { return t_; }
  const std::vector<double>& state() const { return y_; }
  /// Named access to the current state.
  StateView view() const { return StateView(y_.data(), model_.layout()); }
  const VehicleModel& model() const { return model_; }
  const Route& route() const { return route_; }
  const SolverSettings& settings() const { return settings_; }
  const FrameInputs& frame_inputs() const { return fi_; }
  /// Prepares the held inputs for `input` at the current state without stepping (used before
  /// the first frame and to evaluate outputs for recording).
  void set_input(const DriverInput& input);
  /// Quantities at the current state under the current frame's inputs.
  void evaluate(Outputs& out, std::vector<double>* ydot = nullptr) const;
  SolverStats stats() const { return stats_; }
  /// The first step the next step_frame will try (frame_s or the step carried over from the last
  /// frame, whichever is shorter), replayed with its error test; changes nothing.
  StepProbe probe_first_step() const;

  /// Everything that decides what comes next; restore() puts it back, after which the
  /// simulator continues bit for bit as it did from the snapshot.
  SimulatorState snapshot() const;
  void restore(const SimulatorState& s);

  /// Called by ARKODE; public for the C callback.
  int rhs(double t, const double* y, double* ydot);
  /// IMEX (docs/performance.md §7): the explicit part fe = f − fi, the implicit part fi (the
  /// wheel-spin terms of every ω̇ at the loads held over the frame) and ∂fi_i/∂ω_i. Called by
  /// ARKODE; public for the C callbacks.
  int rhs_explicit(double t, const double* y, double* ydot);
  int rhs_implicit(double t, const double* y, double* ydot);
  void implicit_diagonal(double t, const double* y, double* diag);

 private:
  void ensure_integrator();
  /// What a method's evolution of one frame left: ARKODE's flag, the time reached, the last
  /// step taken and the step it would take next [s].
  struct FrameEnd {
    int flag = 0;
    double t_reached_s = 0.0, last_step_s = 0.0, current_step_s = 0.0;
  };
  /// One frame to `t_end` from the state already in the integrator, by RKF45 (ERKStep) or by
  /// the IMEX method (ARKStep); both count their steps and evaluations into stats_.
  FrameEnd evolve_rkf45(double t_end);
  FrameEnd evolve_imex(double t_end);
  /// The end of a frame, whichever method stepped it: refuses a failed or non-finite result
  /// (NumericalError), else takes the integrator's state at `t_end` and counts the frame.
  void finish_frame(int flag, double t_reached, double t_end, const DriverInput& input,
                    std::chrono::steady_clock::time_point wall0);
  double initial_step_s() const;

  const VehicleModel& model_;
  const Route& route_;
  SolverSettings settings_;
  std::vector<double> y_;
  std::vector<double> abstol_;
  double t_ = 0.0;
  mutable std::vector<double> scratch_;  // dy/dt of evaluate() when the caller wants none
  RoadGrid road_;
  FrameInputs fi_;
  bool prepared_ = false;  // fi_ holds the inputs of the next frame already
  // The battery's sag I·R the next frame holds [V] (FrameInputs::battery_sag_v): from the terminal
  // power at the frame start under the inputs of the frame that ended (under zero inputs before
  // the first), the value core::frame_battery_sag_v gives the drivers from their Observation.
  double battery_sag_v_ = 0.0;
  void update_battery_sag();
  SolverStats stats_;
  double last_step_s_ = 0.0;
  // The frame's first evaluation (ARKODE's f(t_n, y_n) after the reset) and the frame's end, to
  // recognise the evaluation at the end of the frame's last step that the next reset discards.
  double frame_end_s_ = 0.0;
  const double* frame_start_y_ = nullptr;
  const double* frame_start_ydot_ = nullptr;
  long skipped_rhs_ = 0;
  // IMEX: the normal loads the implicit part holds over the frame, from its first evaluation.
  bool imex() const { return settings_.method != SolverSettings::Method::kRkf45; }
  std::array<double, kMaxWheels> held_normal_{};
  bool held_normal_ready_ = false;
  Outputs imex_out_;
  std::vector<double> imex_fi_;
  struct Arkode;
  std::unique_ptr<Arkode> ark_;
};

}  // namespace iwdsim::core
