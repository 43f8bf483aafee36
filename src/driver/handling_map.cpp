// Steady-state handling map by ramp-steer tests (see handling_map.hpp).
#include "driver/handling_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <stdexcept>

#include "core/simulator.hpp"

namespace iwdsim::driver {

namespace {

// y(x) on increasing xs, linear, held at the ends.
double interp(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + w * (ys[i] - ys[i - 1]);
}

}  // namespace

// Step-steer test at v_test: the times the path curvature r/v (yaw rate over the speed of the
// centre of mass) takes to reach 63 % and 95 % of its settled value (linear between frames).
void HandlingMap::step_response(const core::VehicleModel& m, const core::Route& road, double v_test,
                                const HandlingMapSettings& s, Run& run) {
  core::SolverSettings solver;
  solver.frame_s = s.step_frame_s;
  core::Simulator sim(m, road, solver, m.initial_state(v_test));
  const int n = std::max(6, static_cast<int>(std::lround(s.step_time_s / s.step_frame_s)));
  std::vector<double> t(static_cast<std::size_t>(n) + 1, 0.0), k(t.size(), 0.0);
  for (int f = 1; f <= n; ++f) {
    const double v = sim.view().speed_mps();
    const double h = std::clamp(0.05 + 2.0 * (v_test - v), -1.0, 1.0);
    sim.step_frame({h, s.step_steer_rad, 0.0});
    t[static_cast<std::size_t>(f)] = f * s.step_frame_s;
    k[static_cast<std::size_t>(f)] = sim.view().yaw_rate_radps() / std::max(v, 0.1);
  }
  double k_end = 0.0;
  const int tail = n / 6;
  for (int f = n - tail + 1; f <= n; ++f) k_end += k[static_cast<std::size_t>(f)] / tail;
  const auto reach = [&](double share) {
    if (!(k_end > 0.0)) return t.back();  // no turn at all: the slowest answer
    for (std::size_t f = 1; f < t.size(); ++f)
      if (k[f] >= share * k_end)
        return t[f - 1] + (share * k_end - k[f - 1]) / (k[f] - k[f - 1]) * (t[f] - t[f - 1]);
    return t.back();
  };
  run.t63_s = reach(0.632);
  run.t95_s = reach(0.95);
}

HandlingMap HandlingMap::measure(const core::VehicleModel& model, const HandlingMapSettings& s) {
  if (s.speeds_mps.empty() || !std::is_sorted(s.speeds_mps.begin(), s.speeds_mps.end()) ||
      !(s.speeds_mps.front() > 0.0) || !(s.mu_ref > 0.0) || !(s.frame_s > 0.0) ||
      !(s.step_steer_rad > 0.0) || !(s.step_frame_s > 0.0) || !(s.step_time_s > 0.0))
    throw std::invalid_argument(
        "HandlingMap: speeds_mps must be increasing and > 0; mu_ref, frame_s and the step "
        "test's steer, frame and time > 0");
  core::VehicleDef def = model.def();
  def.cooling.enabled = false;  // heat does not act on the mechanics
  def.cooling.winding_model = false;
  const core::VehicleModel m(def, model.environment());
  core::RoadPoint flat;
  flat.mu = s.mu_ref;
  flat.f = 0.015;  // a firm road's rolling resistance; the motors hold the speed against it
  const core::ConstantRoute road(flat, 1e9);
  const core::SteeringGeometry& sg = m.steering();
  const double steer_max = sg.ratio * sg.max_steer_rad[sg.first_steered];
  const double frame = s.frame_s;
  const int frames_per_sample = std::max(1, static_cast<int>(std::lround(s.sample_s / frame)));
  const double sample_s = frames_per_sample * frame;  // time between samples as taken [s]
  constexpr double kSettle_s = 5.0;                   // straight ahead first, then the ramp
  const int settle_frames = static_cast<int>(std::lround(kSettle_s / frame));
  const double pole_ahead = sg.pole_x_m - def.cg_x_from_rear_m;  // pole relative to the CG

  HandlingMap map;
  map.mu_ref_ = s.mu_ref;
  core::Outputs out;
  for (const double v_test : s.speeds_mps) {
    core::SolverSettings solver;
    solver.frame_s = frame;
    core::Simulator sim(m, road, solver, m.initial_state(v_test));
    // The lateral response slows with speed: slower ramps keep the test quasi-steady.
    const double ramp_s = s.ramp_time_s * std::max(1.0, v_test / s.ramp_speed_mps);
    // The path answers the steering later the faster the vehicle goes.
    const int lag_frames =
        static_cast<int>(std::lround(s.response_lag_s * v_test / s.ramp_speed_mps / frame));
    Run run;
    run.v_mps = v_test;
    run.steer_rad.push_back(0.0);
    run.k_per_m.push_back(0.0);
    run.k_force_per_m.push_back(0.0);
    run.wheel_use.push_back(0.0);
    std::deque<double> applied;  // steering of the last lag_frames frames
    int no_gain = 0, at_max = 0, ay_n = 0;
    double ay_sum = 0.0;
    // A failure of a test is the test's, not the run's: it says which test and at what speed.
    const auto in_test = [v_test](core::NumericalError e, const char* test) {
      char speed[64];
      std::snprintf(speed, sizeof speed, "%s at %g m/s", test, v_test);
      e.test = std::string("the automatic driver's handling-map test: ") + speed;
      return e;
    };
    try {
      for (int f = 0;; ++f) {
        const double t_ramp = std::max(0.0, (f - settle_frames) * frame);
        const double sw = f < settle_frames
                              ? 0.0
                              : std::min(s.start_steer_rad * std::exp(t_ramp / ramp_s), steer_max);
        const double v = sim.view().speed_mps();
        const double h = std::clamp(0.05 + 2.0 * (v_test - v), -1.0, 1.0);
        sim.step_frame({h, sw, 0.0});
        applied.push_back(sw);
        if (static_cast<int>(applied.size()) > lag_frames + 1) applied.pop_front();
        if (f < settle_frames) continue;
        sim.evaluate(out);
        ay_sum += out.ay_mps2;
        ++ay_n;
        if (f % frames_per_sample != 0) continue;
        // Path curvature of the steering pole point (the body point the driver steers) for the
        // steering: the yaw rate over its speed. For the wheel use: the curvature the tyres' side
        // forces carry, a_y/v² (averaged over the sample), since the yaw leads the side slip while
        // it builds up. Both are the same in a steady turn, which the slow ramp stays close to.
        const core::StateView y = sim.view();
        const double k =
            y.yaw_rate_radps() /
            std::max(std::hypot(y.vx_mps(), y.vy_mps() + y.yaw_rate_radps() * pole_ahead), 0.1);
        const double v_now = y.speed_mps();
        const double k_force = ay_sum / ay_n / std::max(v_now * v_now, 0.01);
        ay_sum = 0.0;
        ay_n = 0;
        double use = 0.0;
        for (int i = 0; i < m.layout().n_wheels; ++i) {
          const core::WheelOutputs& w = out.wheel[i];
          if (w.fz_n > 0 && w.mu > 0) use = std::max(use, std::fabs(w.fy_n) / (w.mu * w.fz_n));
        }
        const double sw_lagged = applied.front();
        if (k > run.k_per_m.back() * 1.0005 && sw_lagged > run.steer_rad.back()) {
          no_gain = 0;
          run.steer_rad.push_back(sw_lagged);
          run.k_per_m.push_back(k);
          run.k_force_per_m.push_back(std::max(k_force, run.k_force_per_m.back()));
          run.wheel_use.push_back(std::max(use, run.wheel_use.back()));
        } else {
          ++no_gain;
        }
        if (sw >= steer_max) ++at_max;
        // Stop once the vehicle turns no tighter for a second (past the first tenth of the
        // steering range, where the response is still building), or its wheels slide.
        if (sw < 0.1 * steer_max) no_gain = 0;
        if (no_gain * sample_s > 1.0 || at_max * sample_s > 1.5 || use > 0.995) break;
      }
    } catch (const core::NumericalError& e) {
      throw in_test(e, "ramp steer (quasi-steady turn)");
    }
    try {
      step_response(m, road, v_test, s, run);
    } catch (const core::NumericalError& e) {
      throw in_test(e, "step steer (ISO 7401)");
    }
    map.runs_.push_back(std::move(run));
  }
  return map;
}

void HandlingMap::bracket(double v_eq, std::size_t& j, double& w) const {
  const std::size_t n = runs_.size();
  if (n == 1 || v_eq <= runs_.front().v_mps) {
    j = 0;
    w = 0.0;
    return;
  }
  if (v_eq >= runs_.back().v_mps) {
    j = n - 2;
    w = 1.0;
    return;
  }
  j = 0;
  while (runs_[j + 1].v_mps < v_eq) ++j;
  // Linear in v² (lateral acceleration at a given curvature), along which the map varies most
  // evenly.
  const double a = runs_[j].v_mps * runs_[j].v_mps, b = runs_[j + 1].v_mps * runs_[j + 1].v_mps;
  w = (v_eq * v_eq - a) / (b - a);
}

template <class F>
double HandlingMap::blend(double v, double mu, F of_run) const {
  std::size_t j;
  double w;
  bracket(v * std::sqrt(mu_ref_ / mu), j, w);
  const double a = of_run(runs_[j]);
  const double b = runs_.size() > 1 ? of_run(runs_[j + 1]) : a;
  return (1.0 - w) * a + w * b;
}

double HandlingMap::tightest(const Run& r) {
  return std::min(r.k_force_per_m.back(), r.k_per_m.back());
}

double HandlingMap::use_of_run(const Run& r, double ka) {
  // The ramp is close to steady, not steady, and the two ways of pairing a sample's wheel use
  // with a curvature err in opposite directions: at speed the side forces lag the yaw, so the
  // yaw's curvature r/v runs ahead of the use; at low speed the side slip of a tight turn builds
  // up with the steering, and the side force that builds it inflates a_y/v² while the wheels'
  // use is mostly the scrub the turn's geometry sets. The larger of the two is kept (both are
  // the same in a steady turn). Beyond the tightest turn of the test: 1.
  if (ka > tightest(r)) return 1.0;
  return std::max(interp(r.k_force_per_m, r.wheel_use, ka), interp(r.k_per_m, r.wheel_use, ka));
}

double HandlingMap::steer_for(double k, double v, double mu) const {
  const double ka = std::fabs(k);
  return std::copysign(
      blend(v, mu, [&](const Run& r) { return interp(r.k_per_m, r.steer_rad, ka); }), k);
}

double HandlingMap::curvature_for(double sw, double v, double mu) const {
  const double sa = std::fabs(sw);
  return std::copysign(
      blend(v, mu, [&](const Run& r) { return interp(r.steer_rad, r.k_per_m, sa); }), sw);
}

double HandlingMap::wheel_use(double ka, double v, double mu) const {
  const double v_eq = v * std::sqrt(mu_ref_ / mu);
  const Run& last = runs_.back();
  if (v_eq > last.v_mps) {
    // Faster than the fastest test: the scrub of the slowest test stays, the rest grows with
    // a_y ∝ v² at a given curvature (as in speed_limit).
    const double u_last = use_of_run(last, ka);
    const double u_scrub = std::min(use_of_run(runs_.front(), ka), 0.99 * u_last);
    const double q = v_eq / last.v_mps;
    return std::min(u_scrub + (u_last - u_scrub) * q * q, 1.0);
  }
  return blend(v, mu, [&](const Run& r) { return use_of_run(r, ka); });
}

double HandlingMap::curvature_limit(double v, double mu, double use_max) const {
  double hi = 0.0;  // beyond every test's tightest turn the use is 1
  for (const Run& r : runs_) hi = std::max(hi, tightest(r));
  if (wheel_use(hi, v, mu) <= use_max) return hi;
  double lo = 0.0;  // wheel_use(lo) <= use_max < wheel_use(hi); the use grows with |k|
  if (wheel_use(lo, v, mu) > use_max) return 0.0;
  for (int it = 0; it < 40 && hi - lo > 1e-6; ++it) {
    const double mid = 0.5 * (lo + hi);
    (wheel_use(mid, v, mu) <= use_max ? lo : hi) = mid;
  }
  return lo;
}

double HandlingMap::turn_response_s(double v, double mu, bool settled) const {
  // Same slip state at the equivalent speed; the same path then takes √(μ_ref/μ) of the time.
  return std::sqrt(mu_ref_ / mu) *
         blend(v, mu, [&](const Run& r) { return settled ? r.t95_s : r.t63_s; });
}

double HandlingMap::speed_limit(double ka, double mu, double use_max) const {
  const double to_v = std::sqrt(mu / mu_ref_);  // v = v_eq √(μ/μ_ref)
  const auto use_of = [&](const Run& r) { return use_of_run(r, ka); };
  double u_prev = use_of(runs_.front());
  if (u_prev > use_max) return runs_.front().v_mps * to_v;  // a crawl: even the slowest test
  for (std::size_t j = 1; j < runs_.size(); ++j) {
    const double u = use_of(runs_[j]);
    if (u > use_max) {
      const double w = (use_max - u_prev) / (u - u_prev);
      const double a = runs_[j - 1].v_mps * runs_[j - 1].v_mps, b = runs_[j].v_mps * runs_[j].v_mps;
      return std::sqrt(a + w * (b - a)) * to_v;
    }
    u_prev = u;
  }
  // Faster than the fastest test: the scrub of the slowest test stays, the rest grows with
  // a_y ∝ v² at a given curvature.
  const double v_last = runs_.back().v_mps;
  const double u_scrub = std::min(use_of(runs_.front()), 0.99 * u_prev);
  return (u_prev > 1e-9 ? v_last * std::sqrt((use_max - u_scrub) / (u_prev - u_scrub)) : 1e3) *
         to_v;
}

}  // namespace iwdsim::driver
