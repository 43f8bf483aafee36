// Time integration and frame stepping with SUNDIALS ARKODE ERKStep, Fehlberg 6-4-5 (docs/model.md
// §5).
#include "core/simulator.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace iwdsim::core {

namespace {

struct OdeData {
  OdeFunction* f;
};

int ode_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* d = static_cast<OdeData*>(user);
  d->f->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int sim_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<Simulator*>(user)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

// Vector kernels for the short dense state vectors of a vehicle (tens of entries). ARKODE's ERK
// method spends most of its own time in these four operations; these plain loops, which the
// compiler vectorises, replace the serial N_Vector's generic ones through the N_Vector ops table
// (the extension point SUNDIALS provides for user vector kernels).
sunindextype len(N_Vector v) {
  return NV_LENGTH_S(v);
}

int fast_linear_combination(int nv, realtype* c, N_Vector* x, N_Vector z) {
  const sunindextype n = len(z);
  double* __restrict zd = NV_DATA_S(z);
  const double* x0 = NV_DATA_S(x[0]);
  if (x[0] == z) {
    if (c[0] != 1.0)
      for (sunindextype i = 0; i < n; ++i) zd[i] *= c[0];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i];
  }
  for (int j = 1; j < nv; ++j) {
    const double* xj = NV_DATA_S(x[j]);
    const double cj = c[j];
    for (sunindextype i = 0; i < n; ++i) zd[i] += cj * xj[i];
  }
  return 0;
}

void fast_linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(z);
  const double* xd = NV_DATA_S(x);
  const double* yd = NV_DATA_S(y);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void fast_scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = len(z);
  const double* xd = NV_DATA_S(x);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

realtype fast_wrms_norm(N_Vector x, N_Vector w) {
  const sunindextype n = len(x);
  const double* xd = NV_DATA_S(x);
  const double* wd = NV_DATA_S(w);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

void install_fast_kernels(N_Vector v) {
  N_VEnableFusedOps_Serial(v, SUNTRUE);
  v->ops->nvlinearcombination = fast_linear_combination;
  v->ops->nvlinearsum = fast_linear_sum;
  v->ops->nvscale = fast_scale;
  v->ops->nvwrmsnorm = fast_wrms_norm;
}

std::string flag_text(int flag) {
  char* name = ERKStepGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  std::string s = name ? name : "unknown";
  std::free(name);
  return s;
}

// IMEX (docs/performance.md §7): ARKStep with an additive Runge–Kutta pair, the implicit part's
// Newton systems solved with a band matrix of bandwidth 0 (the implicit part's Jacobian is
// diagonal), the Jacobian from the user.
struct ImexData {
  ImexOdeFunction* f;
};

int imex_fe(realtype t, N_Vector y, N_Vector ydot, void* user) {
  static_cast<ImexData*>(user)->f->explicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int imex_fi(realtype t, N_Vector y, N_Vector ydot, void* user) {
  static_cast<ImexData*>(user)->f->implicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int imex_jac(realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* user, N_Vector, N_Vector,
             N_Vector) {
  static_cast<ImexData*>(user)->f->implicit_diagonal(t, N_VGetArrayPointer(y), SM_DATA_B(jac));
  return 0;
}

int sim_fe(realtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<Simulator*>(user)->rhs_explicit(t, N_VGetArrayPointer(y),
                                                     N_VGetArrayPointer(ydot));
}

int sim_fi(realtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<Simulator*>(user)->rhs_implicit(t, N_VGetArrayPointer(y),
                                                     N_VGetArrayPointer(ydot));
}

int sim_jac(realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* user, N_Vector, N_Vector,
            N_Vector) {
  // Bandwidth 0: the band matrix's data are its diagonal, one entry per column.
  static_cast<Simulator*>(user)->implicit_diagonal(t, N_VGetArrayPointer(y), SM_DATA_B(jac));
  return 0;
}

void imex_tables(SolverSettings::Method m, ARKODE_DIRKTableID& dirk, ARKODE_ERKTableID& erk) {
  switch (m) {
    case SolverSettings::Method::kImexArk324:
      dirk = ARKODE_ARK324L2SA_DIRK_4_2_3;
      erk = ARKODE_ARK324L2SA_ERK_4_2_3;
      return;
    case SolverSettings::Method::kImexArk437:
      dirk = ARKODE_ARK437L2SA_DIRK_7_3_4;
      erk = ARKODE_ARK437L2SA_ERK_7_3_4;
      return;
    case SolverSettings::Method::kImexArk548:
      dirk = ARKODE_ARK548L2SA_DIRK_8_4_5;
      erk = ARKODE_ARK548L2SA_ERK_8_4_5;
      return;
    case SolverSettings::Method::kRkf45:
      break;
  }
  throw std::invalid_argument("not an IMEX method");
}

// ARKStep for `method` on y0 with a band (bandwidth 0) Newton matrix and solver.
void* create_imex(SolverSettings::Method method, ARKRhsFn fe, ARKRhsFn fi, ARKLsJacFn jac,
                  double t0, N_Vector y0, SUNContext ctx, SUNMatrix& a, SUNLinearSolver& ls) {
  ARKODE_DIRKTableID dirk{};
  ARKODE_ERKTableID erk{};
  imex_tables(method, dirk, erk);
  void* mem = ARKStepCreate(fe, fi, t0, y0, ctx);
  ARKStepSetTableNum(mem, dirk, erk);
  a = SUNBandMatrix(N_VGetLength(y0), 0, 0, ctx);
  if (SM_LDIM_B(a) != 1) throw std::logic_error("a band matrix of bandwidth 0 is not its diagonal");
  ls = SUNLinSol_Band(y0, a, ctx);
  ARKStepSetLinearSolver(mem, ls, a);
  ARKStepSetJacFn(mem, jac);
  // A new Newton matrix I − γJ at every step (a diagonal: cheap), and no scaling of the Newton
  // correction for a γ that changed since the last one. With ARKODE's defaults (a matrix kept
  // over up to 20 steps, its correction scaled by 2/(1 + γ/γ_old)) the correction of a row whose
  // Jacobian is 0 is off by that factor − 1, and the convergence test, whose rate estimate
  // carries over from the last solve, accepts it after one iteration: on the closed-form test
  // (tests/core/test_integrator.cpp) the error of ARK5(4)8L[2]SA at rtol 1e-6 was 3.2e-3
  // instead of 2.6e-8 once the step had changed by 6 %.
  ARKStepSetLSetupFrequency(mem, 1);
  ARKStepSetLinearSolutionScaling(mem, SUNFALSE);
  return mem;
}

void add_imex_stats(void* mem, SolverStats& st, long sign) {
  long nst = 0, netf = 0, nfe = 0, nfi = 0, nni = 0, ncfn = 0, nje = 0;
  ARKStepGetNumSteps(mem, &nst);
  ARKStepGetNumErrTestFails(mem, &netf);
  ARKStepGetNumRhsEvals(mem, &nfe, &nfi);
  ARKStepGetNumNonlinSolvIters(mem, &nni);
  ARKStepGetNumNonlinSolvConvFails(mem, &ncfn);
  ARKStepGetNumJacEvals(mem, &nje);
  st.steps += sign * nst;
  st.rejected_steps += sign * netf;
  st.rhs_evals += sign * nfe;
  st.rhs_evals_implicit += sign * nfi;
  st.newton_iters += sign * nni;
  st.linear_solves += sign * nni;  // a direct solver: one solve per Newton iteration
  st.jac_evals += sign * nje;
  st.newton_fails += sign * ncfn;
}

}  // namespace

SolverStats integrate_ode_imex(ImexOdeFunction& f, SolverSettings::Method method, double t0,
                               double t1, std::vector<double>& y, double rtol, double atol,
                               double fixed_step_s) {
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  N_Vector v = N_VNew_Serial(static_cast<sunindextype>(y.size()), ctx);
  install_fast_kernels(v);
  for (std::size_t i = 0; i < y.size(); ++i) NV_Ith_S(v, i) = y[i];
  ImexData data{&f};
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = create_imex(method, imex_fe, imex_fi, imex_jac, t0, v, ctx, a, ls);
  ARKStepSetUserData(mem, &data);
  ARKStepSStolerances(mem, rtol, atol);
  ARKStepSetMaxNumSteps(mem, 10000000);
  if (fixed_step_s > 0) ARKStepSetFixedStep(mem, fixed_step_s);
  ARKStepSetStopTime(mem, t1);
  double t = t0;
  const int flag = ARKStepEvolve(mem, t1, v, &t, ARK_NORMAL);
  SolverStats st;
  add_imex_stats(mem, st, 1);
  st.sim_s = t - t0;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = NV_Ith_S(v, i);
  ARKStepFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  N_VDestroy(v);
  SUNContext_Free(&ctx);
  if (flag < 0) throw std::runtime_error("integrate_ode_imex failed: " + flag_text(flag));
  return st;
}

SolverStats integrate_ode(OdeFunction& f, double t0, double t1, std::vector<double>& y, double rtol,
                          double atol, double fixed_step_s) {
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  N_Vector v = N_VNew_Serial(static_cast<sunindextype>(y.size()), ctx);
  install_fast_kernels(v);
  for (std::size_t i = 0; i < y.size(); ++i) NV_Ith_S(v, i) = y[i];
  OdeData data{&f};
  void* mem = ERKStepCreate(ode_rhs, t0, v, ctx);
  ERKStepSetUserData(mem, &data);
  ERKStepSetTableNum(mem, ARKODE_FEHLBERG_6_4_5);
  ERKStepSStolerances(mem, rtol, atol);
  ERKStepSetMaxNumSteps(mem, 10000000);
  if (fixed_step_s > 0) ERKStepSetFixedStep(mem, fixed_step_s);
  ERKStepSetStopTime(mem, t1);
  double t = t0;
  const int flag = ERKStepEvolve(mem, t1, v, &t, ARK_NORMAL);
  SolverStats st;
  long nst = 0, netf = 0, nfe = 0;
  ERKStepGetNumSteps(mem, &nst);
  ERKStepGetNumErrTestFails(mem, &netf);
  ERKStepGetNumRhsEvals(mem, &nfe);
  st.steps = nst;
  st.rejected_steps = netf;
  st.rhs_evals = nfe;
  st.sim_s = t - t0;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = NV_Ith_S(v, i);
  ERKStepFree(&mem);
  N_VDestroy(v);
  SUNContext_Free(&ctx);
  if (flag < 0) throw std::runtime_error("integrate_ode failed: " + flag_text(flag));
  return st;
}

struct Simulator::Arkode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  void* mem = nullptr;
  bool imex = false;  // ARKStep (with a and ls), else ERKStep
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  ~Arkode() {
    if (mem && imex) ARKStepFree(&mem);
    if (mem && !imex) ERKStepFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (y) N_VDestroy(y);
    if (abstol) N_VDestroy(abstol);
    if (ctx) SUNContext_Free(&ctx);
  }
};

Simulator::Simulator(const VehicleModel& model, const Route& route, SolverSettings settings,
                     std::vector<double> initial_state)
    : model_(model),
      route_(route),
      settings_(settings),
      y_(std::move(initial_state)),
      road_(route) {
  // Absolute tolerances by state group: velocities atol; positions and distance 100·atol (they
  // grow to kilometres and are controlled by rtol); temperatures 100·atol [K]; energies
  // 1e6·atol [J] (megajoule-sized integrals); the battery's state of charge atol.
  const StateLayout& l = model_.layout();
  abstol_.assign(l.size, settings_.atol);
  abstol_[kX] = abstol_[kY] = abstol_[kDistance] = 100.0 * settings_.atol;
  if (l.thermal >= 0)
    for (int i = l.thermal; i < l.energy; ++i) abstol_[i] = 100.0 * settings_.atol;
  for (int i = l.energy; i < l.energy + kEnergyStates; ++i) abstol_[i] = 1e6 * settings_.atol;
  // Battery: the state of charge (order 1) at atol, its energy integrals as the others.
  if (l.battery >= 0)
    for (int i = l.battery + 1; i < l.battery + kBatteryStates; ++i)
      abstol_[i] = 1e6 * settings_.atol;
  set_input(DriverInput{});
  update_battery_sag();  // the first frame's: under zero inputs (core::Observation::outputs)
  prepared_ = false;
}

Simulator::~Simulator() = default;

SimulatorState Simulator::snapshot() const {
  return {t_, y_, last_step_s_, fi_, prepared_, battery_sag_v_, road_, stats_};
}

void Simulator::restore(const SimulatorState& s) {
  if (s.y.size() != y_.size())
    throw std::invalid_argument("Simulator::restore: a snapshot of another vehicle");
  t_ = s.t_s;
  y_ = s.y;
  last_step_s_ = s.last_step_s;
  road_ = s.road;
  fi_ = s.held;
  fi_.road = &road_;
  prepared_ = s.prepared;
  battery_sag_v_ = s.battery_sag_v;
  stats_ = s.stats;
}

void Simulator::set_input(const DriverInput& input) {
  model_.prepare_frame(input, road_, y_.data(), settings_.frame_s, fi_);
  fi_.battery_sag_v = battery_sag_v_;
  prepared_ = true;
}

void Simulator::update_battery_sag() {
  if (!model_.uses_battery_voltage()) return;
  Outputs out;
  std::vector<double> d(y_.size(), 0.0);
  model_.derivatives(fi_, y_.data(), d.data(), &out);
  battery_sag_v_ = model_.battery_sag_v(y_.data(), out.battery_power_w);
}

void Simulator::evaluate(Outputs& out, std::vector<double>* ydot) const {
  std::vector<double>& d = ydot ? *ydot : scratch_;
  d.assign(y_.size(), 0.0);
  model_.derivatives(fi_, y_.data(), d.data(), &out);
}

int Simulator::rhs(double t, const double* y, double* ydot) {
  if (!frame_start_ydot_) {
    frame_start_y_ = y;
    frame_start_ydot_ = ydot;
  } else if (ydot == frame_start_ydot_ && y != frame_start_y_ &&
             std::fabs(t - frame_end_s_) <= 16.0 * DBL_EPSILON * std::fabs(frame_end_s_)) {
    // ARKODE evaluates f at the end of every accepted step for the first stage of the next one
    // (into the buffer of the frame's first evaluation, from its stage vector). After the
    // frame's last step the next frame's reset discards that value, so it is not computed. NaN,
    // not stale numbers: were it ever used, the state would turn non-finite and the frame fail.
    std::fill(ydot, ydot + y_.size(), std::numeric_limits<double>::quiet_NaN());
    ++skipped_rhs_;
    return 0;
  }
  model_.derivatives(fi_, y, ydot, nullptr);
  for (std::size_t i = 0; i < y_.size(); ++i)
    if (!std::isfinite(ydot[i])) return 1;  // recoverable: ARKODE retries with a smaller step
  return 0;
}

int Simulator::rhs_explicit(double, const double* y, double* ydot) {
  // The frame's first evaluation, at the frame start, also gives the loads that the implicit
  // part holds over the frame.
  if (!held_normal_ready_) {
    model_.derivatives(fi_, y, ydot, &imex_out_);
    for (int i = 0; i < model_.layout().n_wheels; ++i) held_normal_[i] = imex_out_.wheel[i].fz_n;
    held_normal_ready_ = true;
  } else {
    model_.derivatives(fi_, y, ydot, nullptr);
  }
  for (std::size_t i = 0; i < y_.size(); ++i)
    if (!std::isfinite(ydot[i])) return 1;
  const StateLayout& l = model_.layout();
  imex_fi_.resize(static_cast<std::size_t>(l.n_wheels));
  model_.wheel_stiff_terms(fi_, y, held_normal_.data(), imex_fi_.data(), nullptr);
  for (int i = 0; i < l.n_wheels; ++i) ydot[l.wheels + i] -= imex_fi_[i];
  return 0;
}

int Simulator::rhs_implicit(double, const double* y, double* ydot) {
  if (!held_normal_ready_) {  // ARKODE asked for fi before fe at the frame start
    scratch_.assign(y_.size(), 0.0);
    model_.derivatives(fi_, y, scratch_.data(), &imex_out_);
    for (int i = 0; i < model_.layout().n_wheels; ++i) held_normal_[i] = imex_out_.wheel[i].fz_n;
    held_normal_ready_ = true;
    ++stats_.rhs_evals;
  }
  const StateLayout& l = model_.layout();
  std::fill(ydot, ydot + y_.size(), 0.0);
  model_.wheel_stiff_terms(fi_, y, held_normal_.data(), ydot + l.wheels, nullptr);
  for (int i = 0; i < l.n_wheels; ++i)
    if (!std::isfinite(ydot[l.wheels + i])) return 1;
  return 0;
}

void Simulator::implicit_diagonal(double, const double* y, double* diag) {
  const StateLayout& l = model_.layout();
  std::fill(diag, diag + y_.size(), 0.0);
  imex_fi_.resize(static_cast<std::size_t>(l.n_wheels));
  model_.wheel_stiff_terms(fi_, y, held_normal_.data(), imex_fi_.data(), diag + l.wheels);
}

double Simulator::initial_step_s() const {
  return last_step_s_ > 0 ? std::min(last_step_s_, settings_.frame_s) : 0.0;
}

StepProbe Simulator::probe_first_step() const {
  StepProbe p;
  p.h_s = initial_step_s();
  if (p.h_s <= 0) p.h_s = settings_.frame_s;
  ARKodeButcherTable b = ARKodeButcherTable_LoadERK(ARKODE_FEHLBERG_6_4_5);
  const std::size_t n = y_.size();
  const auto stages = static_cast<std::size_t>(b->stages);
  std::vector<std::vector<double>> k(stages, std::vector<double>(n));
  std::vector<double> ys(n);
  for (std::size_t i = 0; i < stages; ++i) {
    for (std::size_t m = 0; m < n; ++m) {
      double acc = 0.0;
      for (std::size_t j = 0; j < i; ++j) acc += b->A[i][j] * k[j][m];
      ys[m] = y_[m] + p.h_s * acc;
    }
    model_.derivatives(fi_, ys.data(), k[i].data(), nullptr);
  }
  p.weighted_error.resize(n);
  double sum = 0.0;
  for (std::size_t m = 0; m < n; ++m) {
    double e = 0.0;
    for (std::size_t j = 0; j < stages; ++j) e += (b->b[j] - b->d[j]) * k[j][m];
    p.weighted_error[m] = std::fabs(p.h_s * e) / (settings_.rtol * std::fabs(y_[m]) + abstol_[m]);
    sum += p.weighted_error[m] * p.weighted_error[m];
  }
  p.error_norm = std::sqrt(sum / static_cast<double>(n));
  ARKodeButcherTable_Free(b);
  return p;
}

void Simulator::ensure_integrator() {
  if (ark_) return;
  ark_ = std::make_unique<Arkode>();
  SUNContext_Create(nullptr, &ark_->ctx);
  const auto n = static_cast<sunindextype>(y_.size());
  ark_->y = N_VNew_Serial(n, ark_->ctx);
  ark_->abstol = N_VNew_Serial(n, ark_->ctx);
  install_fast_kernels(ark_->y);
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(ark_->y, i) = y_[i];
    NV_Ith_S(ark_->abstol, i) = abstol_[i];
  }
  if (imex()) {
    ark_->imex = true;
    ark_->mem = create_imex(settings_.method, sim_fe, sim_fi, sim_jac, t_, ark_->y, ark_->ctx,
                            ark_->a, ark_->ls);
    ARKStepSetUserData(ark_->mem, this);
    ARKStepSVtolerances(ark_->mem, settings_.rtol, ark_->abstol);
    ARKStepSetMaxNumSteps(ark_->mem, settings_.max_steps_per_frame);
    ARKStepSetInterpolantType(ark_->mem, ARK_INTERP_LAGRANGE);
    ARKStepSetInterpolantDegree(ark_->mem, 1);
    return;
  }
  ark_->mem = ERKStepCreate(sim_rhs, t_, ark_->y, ark_->ctx);
  ERKStepSetUserData(ark_->mem, this);
  ERKStepSetTableNum(ark_->mem, ARKODE_FEHLBERG_6_4_5);
  ERKStepSVtolerances(ark_->mem, settings_.rtol, ark_->abstol);
  ERKStepSetMaxNumSteps(ark_->mem, settings_.max_steps_per_frame);
  // Every frame ends on its stop time, so nothing is ever interpolated; the default Hermite
  // interpolant of degree 5 would still cost one extra right-hand side per frame (at 2/3 of the
  // last step) to build itself. The Lagrange interpolant keeps past solutions only.
  ERKStepSetInterpolantType(ark_->mem, ARK_INTERP_LAGRANGE);
  ERKStepSetInterpolantDegree(ark_->mem, 1);
}

namespace {

// Whether the input held (as prepare_frame clamped it) is `input`: then the frame needs no new
// preparation.
bool holds(const DriverInput& held, const DriverInput& input) {
  if (held.motor_command != std::clamp(input.motor_command, -1.0, 1.0) ||
      held.steer_wheel_rad != input.steer_wheel_rad ||
      held.brake != std::clamp(input.brake, 0.0, 1.0) ||
      held.n_wheel_commands != input.n_wheel_commands)
    return false;
  for (int i = 0; i < input.n_wheel_commands; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (held.wheel_command[k] != std::clamp(input.wheel_command[k], -1.0, 1.0)) return false;
  }
  return true;
}

}  // namespace

// One frame by either method: the input held over it (docs/model.md §5), the integrator
// restarted at the frame start, evolved to the frame's end by RKF45 or by ARKStep, and the
// frame finished.
void Simulator::step_frame(const DriverInput& input) {
  const auto wall0 = std::chrono::steady_clock::now();
  const DriverInput& held = fi_.driver;
  if (!prepared_ || !holds(held, input)) set_input(input);
  prepared_ = false;
  ensure_integrator();
  // Inputs change at frame boundaries, so the right-hand side is discontinuous there: restart
  // the method from the current state (drops the cached stage derivative) but keep the last
  // step size, so that no step-size estimation is paid for every frame.
  for (std::size_t i = 0; i < y_.size(); ++i) NV_Ith_S(ark_->y, i) = y_[i];
  const double t_end = t_ + settings_.frame_s;
  const FrameEnd end = imex() ? evolve_imex(t_end) : evolve_rkf45(t_end);
  // The step cut short by the stop time is not a good guess for the next frame.
  last_step_s_ = std::max(end.last_step_s, end.current_step_s);
  finish_frame(end.flag, end.t_reached_s, t_end, input, wall0);
}

Simulator::FrameEnd Simulator::evolve_rkf45(double t_end) {
  ERKStepReset(ark_->mem, t_, ark_->y);
  if (const double h0 = initial_step_s(); h0 > 0) ERKStepSetInitStep(ark_->mem, h0);
  ERKStepSetStopTime(ark_->mem, t_end);
  frame_end_s_ = t_end;
  frame_start_y_ = frame_start_ydot_ = nullptr;
  const long skipped0 = skipped_rhs_;
  long nst0 = 0, netf0 = 0, nfe0 = 0;
  ERKStepGetNumSteps(ark_->mem, &nst0);
  ERKStepGetNumErrTestFails(ark_->mem, &netf0);
  ERKStepGetNumRhsEvals(ark_->mem, &nfe0);
  FrameEnd end;
  end.t_reached_s = t_;
  end.flag = ERKStepEvolve(ark_->mem, t_end, ark_->y, &end.t_reached_s, ARK_NORMAL);
  long nst = 0, netf = 0, nfe = 0;
  ERKStepGetNumSteps(ark_->mem, &nst);
  ERKStepGetNumErrTestFails(ark_->mem, &netf);
  ERKStepGetNumRhsEvals(ark_->mem, &nfe);
  stats_.steps += nst - nst0;
  stats_.rejected_steps += netf - netf0;
  stats_.rhs_evals += nfe - nfe0 - (skipped_rhs_ - skipped0);
  ERKStepGetLastStep(ark_->mem, &end.last_step_s);
  ERKStepGetCurrentStep(ark_->mem, &end.current_step_s);
  return end;
}

// The same frame as evolve_rkf45's, by ARKStep (docs/performance.md §7).
Simulator::FrameEnd Simulator::evolve_imex(double t_end) {
  ARKStepReset(ark_->mem, t_, ark_->y);
  if (const double h0 = initial_step_s(); h0 > 0) ARKStepSetInitStep(ark_->mem, h0);
  ARKStepSetStopTime(ark_->mem, t_end);
  held_normal_ready_ = false;
  add_imex_stats(ark_->mem, stats_, -1);
  FrameEnd end;
  end.t_reached_s = t_;
  end.flag = ARKStepEvolve(ark_->mem, t_end, ark_->y, &end.t_reached_s, ARK_NORMAL);
  add_imex_stats(ark_->mem, stats_, 1);
  ARKStepGetLastStep(ark_->mem, &end.last_step_s);
  ARKStepGetCurrentStep(ark_->mem, &end.current_step_s);
  return end;
}

void Simulator::finish_frame(int flag, double t_reached, double t_end, const DriverInput& input,
                             std::chrono::steady_clock::time_point wall0) {
  bool finite = true;
  for (std::size_t i = 0; i < y_.size(); ++i)
    finite = finite && std::isfinite(NV_Ith_S(ark_->y, i));
  if (flag < 0 || !finite) {
    std::vector<double> bad(y_.size());
    for (std::size_t i = 0; i < y_.size(); ++i) bad[i] = NV_Ith_S(ark_->y, i);
    throw NumericalError("integration failed (" + flag_text(flag) + ")", t_reached, bad,
                         model_.layout(), input);
  }
  for (std::size_t i = 0; i < y_.size(); ++i) y_[i] = NV_Ith_S(ark_->y, i);
  t_ = t_end;
  update_battery_sag();  // the next frame's: at its start, under this frame's inputs
  stats_.sim_s = t_;
  ++stats_.frames;
  stats_.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

}  // namespace iwdsim::core
