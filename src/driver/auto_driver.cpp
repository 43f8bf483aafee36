// Automatic driver (docs/model.md §7).
#include "driver/auto_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/loads.hpp"
#include "core/motor.hpp"
#include "core/simulator.hpp"
#include "core/units.hpp"
#include "driver/regen_blend.hpp"

namespace iwdsim::driver {

namespace {
constexpr double kCrawl_mps = 1.0;  // where even a crawl is too much, the driver crawls [m/s]
constexpr double kMinDecel = 0.1;   // some braking is always possible [m/s²]
// Deceleration the grade gives, g sin α with tan α = grade [m/s²] (negative downhill).
double grade_decel_mps2(double grade) {
  return core::kGravity_mps2 * grade / std::sqrt(1.0 + grade * grade);
}
}  // namespace

AutoDriverParams auto_driver_preset(const std::string& q) {
  AutoDriverParams p;
  p.qualification = q;
  if (q == "novice") {
    p.reaction_s = 0.6;
    p.preview_s = 0.6;
    p.k_mu = 0.4;
    p.ay_max_mps2 = 1.5;
    p.a_dec_mps2 = 1.0;
    p.turn_observer_s = 0.25;
  } else if (q == "average") {
    p.reaction_s = 0.4;
    p.preview_s = 1.0;
    p.k_mu = 0.55;
    p.ay_max_mps2 = 2.5;
    p.a_dec_mps2 = 1.5;
    p.turn_observer_s = 0.15;
  } else if (q == "expert") {
    p.reaction_s = 0.25;
    p.preview_s = 1.5;
    p.k_mu = 0.7;
    p.ay_max_mps2 = 3.5;
    p.a_dec_mps2 = 2.5;
    p.turn_observer_s = 0.1;
  } else {
    throw std::invalid_argument("unknown driver qualification '" + q + "'");
  }
  return p;
}

AutoDriver::AutoDriver(AutoDriverParams p, const core::Route& route,
                       std::shared_ptr<const HandlingMap> handling)
    : p_(std::move(p)), route_(route), geometry_(route), handling_(std::move(handling)) {
  core::require_valid("driver", validate(p_));
  if (!handling_) throw std::invalid_argument("AutoDriver: needs the vehicle's handling map");
}

double AutoDriver::local_limit(double k_abs, double dk_ds_abs, double mu) const {
  // v_lim(s) = min(v_max, v_μ, √(a_y,max/|k|)) (docs/model.md §7). v_μ is the speed at which
  // following the road makes the wheel that works hardest use k_μ (1 − lateral_reserve) of the
  // friction laterally: its share in the steady turn (handling map) plus its share of the yaw
  // acceleration v² |dk/ds| that a changing curvature asks for. The simple form
  // v_μ = √(k_μ μ g/|k|) is that speed when every wheel does the same share in a steady turn; on
  // a multi-axle vehicle the unsteered axles scrub, and in S-bends the outer axles also turn the
  // body.
  const double v_max = core::kmh_to_mps(p_.v_max_kmh);
  double v = v_max;
  if (k_abs > 1e-9) v = std::min(v, std::sqrt(p_.ay_max_mps2 / k_abs));
  const auto use = [&](double vv) {
    return handling_->wheel_use(k_abs, vv, mu) + yaw_use_s2_ * vv * vv * dk_ds_abs / mu;
  };
  // Steady turns are planned at k_μ (1 − reserve): the rest is left for corrections and for the
  // vehicle turning in when it slows.
  const double u_plan = p_.k_mu * (1.0 - p_.lateral_reserve);
  if (use(v) <= u_plan) return v;
  if (v <= kCrawl_mps || use(kCrawl_mps) > u_plan) return std::min(kCrawl_mps, v);
  double lo = kCrawl_mps, hi = v;  // use(lo) <= u_plan < use(hi); use grows with speed
  for (int it = 0; it < 30 && hi - lo > 1e-3; ++it) {
    const double mid = 0.5 * (lo + hi);
    (use(mid) <= u_plan ? lo : hi) = mid;
  }
  return lo;
}

void AutoDriver::learn_vehicle(const core::VehicleModel& m) {
  // Lateral use a yaw acceleration adds to the wheel farthest from the centre of mass: the
  // extra side forces that turn the body are taken proportional to load and lever,
  // ΔF_i = c N_i x_i, so J ψ̈ = c Σ N_i x_i² and the largest extra use is
  // c x_max/μ = (J x_max / Σ N_i x_i²) ψ̈/μ. Static loads from the load plane (docs/model.md
  // §1.1).
  const auto& wheels = m.wheels();
  const std::size_t n = wheels.size();
  std::vector<double> x(n), y(n), zero(n, 0.0), load(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = wheels[i].x_m;
    y[i] = wheels[i].y_m;
  }
  const double weight = m.def().mass_kg * core::kGravity_mps2;
  core::solve_normal_loads(n, x.data(), y.data(), zero.data(), zero.data(), weight,
                           m.def().cg_height_m, load.data());
  double sum = 0.0, x_lo = 0.0, x_hi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += load[i] * x[i] * x[i];
    x_lo = std::min(x_lo, x[i]);
    x_hi = std::max(x_hi, x[i]);
  }
  const double x_max = std::max(-x_lo, x_hi);
  yaw_use_s2_ = sum > 0 ? m.def().yaw_inertia_kgm2 * x_max / sum : 0.0;
  // Where the wheels are along the road, from the centre of mass, on the 1 m grid.
  footprint_behind_ = static_cast<long>(std::ceil(-x_lo));
  footprint_ahead_ = static_cast<long>(std::ceil(x_hi));
  // What the pedals can do: full friction-brake force and the equivalent mass of body and wheels.
  const double r_w = m.def().tyre.rolling_radius_m;
  f_brake_n_ = 0.0;
  for (const core::WheelInfo& w : wheels) f_brake_n_ += w.brake_max_nm / r_w;
  m_eff_kg_ = m.def().mass_kg + m.layout().n_wheels * m.wheel_inertia_kgm2() / (r_w * r_w);
  vehicle_known_ = true;
}

void AutoDriver::update_profile(double s) {
  // The road ahead on a 1 m grid of centre-line arc length (route look-ups once per metre), and
  // the speed profile over it, computed backwards from the horizon (the distance needed to
  // brake from v_max): v(s_i) = min(v_lim(s_i), √(v(s_i+1)² + 2 a_i Δs)), with the deceleration
  // a_i the smaller of a_dec and what the friction budget k_μ μ g leaves beside the lateral
  // share of the wheel that works hardest in the curve (use × μ g, handling map), plus what the
  // grade gives (g sin α; negative downhill): a per-wheel friction "diamond" inside the circle,
  // because this vehicle turns in when it brakes in a turn (its yaw rate rises by 35-70 % at
  // constant steering), so the plan brakes mostly before the bend. Rolling resistance is not
  // counted on: it varies, and it shifts the load forward as braking does. The profile changes
  // only when the grid does.
  // The horizon is the distance to stop from v_max at the deceleration the plan may be left
  // with on slippery ground (k_μ μ g with μ = 0.2, the lowest of the preset roads) on the flat.
  // In a curve, or downhill, the plan may brake less than that (the lateral share and the grade
  // come off the budget), so a long descent or a slippery bend just beyond the horizon can be
  // seen late; on the preset roads this has not happened (docs/validation.md: no excess over the
  // plan at speed).
  const double v_max = core::kmh_to_mps(p_.v_max_kmh);
  constexpr double kMuFloor = 0.2;
  const double a_horizon = std::min(p_.a_dec_mps2, p_.k_mu * kMuFloor * core::kGravity_mps2);
  const long horizon = static_cast<long>(std::ceil(v_max * v_max / (2 * a_horizon) +
                                                   v_max * (p_.reaction_s + p_.anticipation_s))) +
                       2;
  const long s0 = static_cast<long>(std::floor(std::max(s, 0.0)));
  bool changed = false;
  while (grid_s0_ < s0 && grid_.size() > 1) {
    k_behind_ = grid_.front().k_per_m;
    grid_.pop_front();
    ++grid_s0_;
    changed = true;
  }
  if (grid_.empty()) {
    grid_s0_ = s0;
    k_behind_ = route_.at(static_cast<double>(s0) - 1.0).curvature_per_m;
  }
  const double end = route_.length_m();
  const long n_ahead = footprint_ahead_;
  while (static_cast<long>(grid_.size()) < horizon + 3 + n_ahead) {
    const double sg = static_cast<double>(grid_s0_ + static_cast<long>(grid_.size()));
    // Past the end of a finite route the road is its end values, and the driver keeps its speed
    // (the run stops there).
    const core::RoadPoint rp = route_.at(std::min(sg, end));
    grid_.push_back(
        {rp.curvature_per_m, rp.mu, sg <= end ? 0.0 : v_max, 0.0, grade_decel_mps2(rp.grade)});
    changed = true;
  }
  // Local limits where the neighbours are known: |dk/ds| by central differences over ±1 m (the
  // road's shortest features are longer), and the friction the limit and the braking budget
  // use the lowest under the vehicle's wheels when its centre of mass is at the point, from
  // footprint_behind_ m behind to footprint_ahead_ m ahead: the rear wheels are still on the
  // slippery patch the front wheels have left.
  const auto mu_of = [&](long j) {
    return j >= 0 ? grid_[static_cast<std::size_t>(j)].mu
                  : route_.at(static_cast<double>(grid_s0_ + j)).mu;  // behind the grid
  };
  const std::size_t n = grid_.size() - 1 - static_cast<std::size_t>(n_ahead);  // ready points
  for (std::size_t i = 0; i < n; ++i) {
    GridPoint& g = grid_[i];
    if (g.g_mu_mps2 > 0.0) continue;
    double mu = g.mu;
    const long ii = static_cast<long>(i);
    for (long j = ii - footprint_behind_; j <= ii + n_ahead; ++j) mu = std::min(mu, mu_of(j));
    g.g_mu_mps2 = p_.k_mu * mu * core::kGravity_mps2;
    if (g.v_lim_mps > 0.0) continue;  // past the route's end
    const double k_prev = i == 0 ? k_behind_ : grid_[i - 1].k_per_m;
    const double dk = std::fabs(grid_[i + 1].k_per_m - k_prev) / 2.0;
    g.v_lim_mps = local_limit(std::fabs(g.k_per_m), dk, mu);
  }
  if (!changed) return;
  profile_.resize(n);
  profile_[n - 1] = grid_[n - 1].v_lim_mps;
  for (std::size_t i = n - 1; i-- > 0;) {
    const GridPoint& g = grid_[i];
    const double vn = profile_[i + 1];
    // The hardest-working wheel's lateral share, as a deceleration: use × μ g.
    const double mu = g.g_mu_mps2 / (p_.k_mu * core::kGravity_mps2);
    const double a_lat =
        handling_->wheel_use(std::fabs(g.k_per_m), vn, mu) * mu * core::kGravity_mps2;
    // Negative where even the budget's braking cannot hold the speed downhill: the speed then
    // grows along the descent and the plan enters it slower (but not below a crawl).
    const double a = std::min(p_.a_dec_mps2, g.g_mu_mps2 - a_lat + g.grade_mps2);
    profile_[i] =
        std::min(g.v_lim_mps, std::sqrt(std::max(vn * vn + 2.0 * a, kCrawl_mps * kCrawl_mps)));
  }
}

AutoDriver::GridPoint AutoDriver::grid_at(double s) const {
  const double u = s - static_cast<double>(grid_s0_);
  const std::size_t n = profile_.size();  // points with their limits known
  if (u < 0.0 || u > static_cast<double>(n - 1)) {
    const core::RoadPoint rp = route_.at(s);  // outside the grid (rare): ask the route
    return {rp.curvature_per_m, rp.mu, local_limit(std::fabs(rp.curvature_per_m), 0.0, rp.mu),
            p_.k_mu * rp.mu * core::kGravity_mps2, grade_decel_mps2(rp.grade)};
  }
  const auto i = std::min(static_cast<std::size_t>(u), n - 2);
  const double w = u - static_cast<double>(i);
  const GridPoint& a = grid_[i];
  const GridPoint& b = grid_[i + 1];
  return {a.k_per_m + w * (b.k_per_m - a.k_per_m), a.mu + w * (b.mu - a.mu),
          a.v_lim_mps + w * (b.v_lim_mps - a.v_lim_mps),
          a.g_mu_mps2 + w * (b.g_mu_mps2 - a.g_mu_mps2),
          a.grade_mps2 + w * (b.grade_mps2 - a.grade_mps2)};
}

double AutoDriver::profile_at(double s) const {
  const std::size_t n = profile_.size();
  const double u = std::clamp(s - static_cast<double>(grid_s0_), 0.0, static_cast<double>(n - 1));
  const auto i = std::min(static_cast<std::size_t>(u), n - 2);
  const double w = u - static_cast<double>(i);
  return profile_[i] + w * (profile_[i + 1] - profile_[i]);
}

double AutoDriver::profile_min(double s_from, double s_to) const {
  double v = std::min(profile_at(s_from), profile_at(s_to));
  const long n = static_cast<long>(profile_.size());
  const long i0 = std::max(static_cast<long>(std::ceil(s_from)) - grid_s0_, 0L);
  const long i1 = std::min(static_cast<long>(std::floor(s_to)) - grid_s0_, n - 1);
  for (long i = i0; i <= i1; ++i) v = std::min(v, profile_[static_cast<std::size_t>(i)]);
  return v;
}

core::DriverInput AutoDriver::command(const core::Observation& obs) {
  const core::VehicleModel& m = *obs.model;
  if (!vehicle_known_) learn_vehicle(m);
  const core::StateView& y = obs.state;
  const double frame = obs.frame_s;
  const double v = y.speed_mps();
  // Where the vehicle is on the route.
  const auto pr = geometry_.project(y.x_m(), y.y_m(), started_ ? s_route_ : y.distance_m());
  s_route_ = pr.s_m;
  lateral_m_ = pr.lateral_m;
  // What lies well behind is not looked at again (constant memory on endless routes).
  constexpr double kBehind_m = 200.0;
  geometry_.forget_before(s_route_ - kBehind_m);
  // The road where the vehicle is, as the driver sees it (centre-line arc length).
  update_profile(s_route_);
  const GridPoint here = grid_at(s_route_);
  local_limit_mps_ = here.v_lim_mps;
  planned_mps_ = std::min(profile_at(s_route_), local_limit_mps_);

  core::DriverInput cmd = pedal_command(obs, v, here);
  cmd.steer_wheel_rad = steer_command(obs, v, here);
  started_ = true;

  // Reaction delay: what the driver decided τ ago reaches the controls now.
  const std::size_t n_delay = static_cast<std::size_t>(std::lround(p_.reaction_s / frame));
  delay_.push_back({cmd, handling_->curvature_for(cmd.steer_wheel_rad, v, here.mu)});
  if (delay_.size() <= n_delay) return last_;
  const Pending next = delay_.front();
  delay_.pop_front();
  // Hands and feet move at a finite rate.
  core::DriverInput out = next.in;
  const double dp = p_.pedal_rate_per_s * frame, ds = p_.steer_rate_radps * frame;
  out.motor_command =
      std::clamp(out.motor_command, last_.motor_command - dp, last_.motor_command + dp);
  out.brake = std::clamp(out.brake, last_.brake - dp, last_.brake + dp);
  out.steer_wheel_rad =
      std::clamp(out.steer_wheel_rad, last_.steer_wheel_rad - ds, last_.steer_wheel_rad + ds);
  k_last_per_m_ = out.steer_wheel_rad == next.in.steer_wheel_rad
                      ? next.k_ss_per_m
                      : handling_->curvature_for(out.steer_wheel_rad, v, here.mu);
  // The feet are the driver's (delayed, rate-limited, predicted from); what the battery cannot
  // take of the regeneration they ask goes to the friction brakes in this frame, without the
  // driver's delay (docs/model.md §8).
  last_ = out;
  return blend_regeneration(obs, out);
}

double AutoDriver::steer_command(const core::Observation& obs, double v, const GridPoint& here) {
  // Two-level steering (anticipatory and compensatory, Donges 1978) from where the steering
  // pole point (the body point without side slip in the Ackermann geometry, docs/model.md §1.2)
  // will be when this decision has reached the wheels (τ) and the vehicle has answered it: the
  // answer time is the step-steer settling time t95 of the handling map, at least yaw_lag_s.
  // The driver knows what he has already set in motion: the path is predicted from the
  // decisions on their way, their path curvature taken from the handling map, with the
  // curvature relaxing to it over the answer time from what the vehicle does now.
  const core::StateView& y = obs.state;
  const core::VehicleModel& m = *obs.model;
  const core::SteeringGeometry& sg = m.steering();
  const double frame = obs.frame_s;
  const double mu = here.mu;
  const double yaw = y.yaw_rad(), r0 = y.yaw_rate_radps();
  const double pole_ahead = sg.pole_x_m - m.def().cg_x_from_rear_m;  // pole relative to the CG
  double px = y.x_m() + pole_ahead * std::cos(yaw);
  double py = y.y_m() + pole_ahead * std::sin(yaw);
  // Direction of the pole point's velocity (heading plus its side slip) [rad].
  double course = yaw;
  if (v > 0.5) course += std::atan2(y.vy_mps() + r0 * pole_ahead, y.vx_mps());
  double k = v > 0.5 ? r0 / v : k_last_per_m_;
  const double v_map = std::max(v, 0.5);
  const double yaw_lag = std::max(p_.yaw_lag_s, handling_->turn_response_s(v_map, mu, true));
  const double decay = std::exp(-frame / yaw_lag);
  // What the vehicle turns beyond the handling map (braking or driving in the turn, grade,
  // wind): the measured curvature against the driver's internal model of the applied steering
  // (the map's steady curvature, reached at the vehicle's own step-steer time constant t63),
  // smoothed over turn_observer_s. It is expected to persist and is steered against.
  const double decay_model =
      std::exp(-frame / std::max(handling_->turn_response_s(v_map, mu, false), frame));
  k_model_per_m_ = k_last_per_m_ + (k_model_per_m_ - k_last_per_m_) * decay_model;
  if (v > 0.5)
    k_excess_per_m_ +=
        (k - k_model_per_m_ - k_excess_per_m_) * (1.0 - std::exp(-frame / p_.turn_observer_s));
  const auto advance = [&](double k_ss) {
    k_ss += k_excess_per_m_;
    const double k_next = k_ss + (k - k_ss) * decay;
    course += 0.25 * (k + k_next) * v * frame;
    px += v * std::cos(course) * frame;
    py += v * std::sin(course) * frame;
    course += 0.25 * (k + k_next) * v * frame;
    k = k_next;
  };
  double k_held = k_last_per_m_;
  for (const Pending& d : delay_) {
    advance(d.k_ss_per_m);
    k_held = d.k_ss_per_m;
  }
  const long n_answer = std::lround(yaw_lag / frame);
  for (long i = 0; i < n_answer; ++i) advance(k_held);
  const double t_ahead = p_.reaction_s + yaw_lag;

  // Errors there against the centre line, and the road's curvature there (anticipation).
  const auto at = geometry_.project(px, py, s_route_ + pole_ahead + v * t_ahead, 20.0);
  const double psi_e = std::remainder(course - geometry_.at(at.s_m).heading_rad, 2.0 * M_PI);
  const double k_road = grid_at(at.s_m).k_per_m;
  // Compensation towards the centre line one preview distance further on (the linearised
  // pure-pursuit law: it meets the line there).
  const double look = std::max(p_.preview_min_m, p_.preview_s * v);
  double kappa = k_road - 2.0 * (at.lateral_m + look * psi_e) / (look * look);
  // k_μ is the hard limit: the corrections ask no more curvature than keeps the hardest-working
  // wheel at k_μ at this speed on the lowest friction under the wheels (unless the road itself
  // asks for more), and change it no faster than the yaw acceleration that the rest of the
  // budget allows (as in the plan's S-bend term, ψ̈ = v dk/dt).
  const double mu_fp = here.g_mu_mps2 / (p_.k_mu * core::kGravity_mps2);
  const double k_cap =
      std::max(handling_->curvature_limit(v_map, mu_fp, p_.k_mu), std::fabs(k_road));
  kappa = std::clamp(kappa, -k_cap, k_cap);
  constexpr double kRateFloor = 0.05;  // share of k_μ always left for steering [-]
  const double room = std::max(p_.k_mu - handling_->wheel_use(std::fabs(kappa), v_map, mu_fp),
                               kRateFloor * p_.k_mu);
  const double dk = room * mu_fp / (yaw_use_s2_ * std::max(v, 1.0)) * frame;
  kappa = std::clamp(kappa, kappa_prev_per_m_ - dk, kappa_prev_per_m_ + dk);
  kappa_prev_per_m_ = kappa;
  // Through the vehicle's steady steering (handling map), within the steering's reach.
  const double steer_max = sg.ratio * sg.max_steer_rad[sg.first_steered];
  return std::clamp(handling_->steer_for(kappa - k_excess_per_m_, std::max(v, 0.5), mu), -steer_max,
                    steer_max);
}

// The pedals (docs/model.md §7), in stages: the speed to aim at, what the controls can do, the
// resistance felt, the speed when the decision reaches the feet, the acceleration to ask for
// within the friction, and the pedals that give it.
core::DriverInput AutoDriver::pedal_command(const core::Observation& obs, double v,
                                            const GridPoint& here) {
  const SpeedTarget target = speed_target(v);
  const ControlForces forces = control_forces(obs, v);
  // The speed loop works on the signed forward speed: rolling back on a grade is not speed.
  const double v_long = obs.state.vx_mps();
  update_resistance(obs, forces, v_long);
  const double v_pred = predicted_speed(forces, v_long, obs.frame_s);
  // Proportional control of the predicted speed error gives the acceleration asked for. The
  // integral action of the PI controller (docs/model.md §7) is the resistance estimate: it
  // integrates the acceleration error at resistance_s, so a steady resistance leaves no speed
  // error, and it cannot wind up because it follows what the vehicle does, not the error.
  const double e = target.v_mps - v_pred;
  const double a_dem = acceleration_demand(v, here, target.a_ff_mps2 + p_.speed_gain_per_s * e);
  // Force asked of the wheels; what regeneration cannot give goes to the friction brakes.
  return pedals_for(forces.m_eff_kg * (a_dem - a_res_mps2_), forces);
}

// Speed: the driver aims at the lowest speed it has planned for the stretch it covers before its
// controls act (τ) and over an anticipation time beyond, so that the delayed, rate-limited feet
// reach the plan from below instead of overshooting it where it falls before a curve, and holds
// speed_margin below it so that tracking errors stay under it. Feedforward: the acceleration
// along the target, v dv_target/ds (braking only: speeding up is left to the feedback, capped by
// the friction).
AutoDriver::SpeedTarget AutoDriver::speed_target(double v) const {
  const double s_cg = s_route_;
  const double reach = v * (p_.reaction_s + p_.anticipation_s);
  const auto below = [&](double v_plan) {
    return std::max(v_plan - std::max(p_.speed_margin * v_plan, p_.speed_margin_min_mps), 0.0);
  };
  SpeedTarget t;
  t.v_mps = below(profile_min(s_cg, s_cg + reach));
  const double v_target_next = below(profile_min(s_cg + 1.0, s_cg + 1.0 + reach));
  t.a_ff_mps2 = std::min(std::max(v, 1.0) * (v_target_next - t.v_mps), 0.0);
  return t;
}

// What the controls do to the speed: the motors' envelope force driving and regenerating, from
// the motor and gear models themselves (η driving, 1/η regenerating, the regeneration fading
// near standstill; docs/model.md §2, §2.1), and the friction brakes' force at full demand
// (f_brake_n_), on the equivalent mass of body and wheels (m_eff_kg_).
AutoDriver::ControlForces AutoDriver::control_forces(const core::Observation& obs, double v) const {
  const core::VehicleModel& m = *obs.model;
  const core::VehicleDef& vd = m.def();
  const double r_w = vd.tyre.rolling_radius_m;
  const double omega_w = std::max(v, 0.1) / r_w;
  const auto wheel_force = [&](double h) {  // all motors at h, through the gear, at the wheels
    const double t_motor = planned_motor_torque_nm(obs, h, omega_w);  // at the bus voltage
    return m.layout().n_motors * core::wheel_torque_nm(vd.gear, t_motor, omega_w) / r_w;
  };
  ControlForces f;
  f.envelope_n = wheel_force(1.0);
  f.regen_n = -wheel_force(-1.0);
  f.brake_n = f_brake_n_;
  f.m_eff_kg = m_eff_kg_;
  return f;
}

double AutoDriver::ControlForces::accel_mps2(double h, double brake) const {
  return ((h >= 0.0 ? envelope_n : regen_n) * h - brake_n * brake) / m_eff_kg;
}

// The resistance the driver feels: the measured acceleration less what the controls gave,
// smoothed over resistance_s (rolling resistance, grade, drag). What the controls gave is the
// torque the wheels get from the motors (after the slip limiter) less the friction brakes'
// torque as the model applies it (fading on a locked wheel): neither a slip-limited nor a locked
// wheel is mistaken for resistance, which would have the driver press on and lock the
// friction-braked wheels.
void AutoDriver::update_resistance(const core::Observation& obs, const ControlForces& forces,
                                   double v_long) {
  if (started_) {
    const double r_w = obs.model->def().tyre.rolling_radius_m;
    const double frame = obs.frame_s;
    double f_drive = 0.0, f_braked = 0.0;
    for (int i = 0; i < obs.model->layout().n_wheels; ++i) {
      const core::WheelOutputs& w = obs.outputs->wheel[static_cast<std::size_t>(i)];
      f_drive += w.wheel_torque_nm / r_w;
      f_braked += w.brake_torque_nm / r_w;
    }
    const double delivered = (f_drive - f_braked) / forces.m_eff_kg;
    const double accel = (v_long - v_prev_) / frame;
    a_res_mps2_ += (accel - delivered - a_res_mps2_) * (1.0 - std::exp(-frame / p_.resistance_s));
  }
  v_prev_ = v_long;
}

// Speed when this decision reaches the feet, from the decisions on their way (Smith predictor):
// the delay then stays out of the speed loop.
double AutoDriver::predicted_speed(const ControlForces& forces, double v_long,
                                   double frame_s) const {
  double v_pred = v_long;
  const double dp = p_.pedal_rate_per_s * frame_s;
  double h = last_.motor_command, br = last_.brake;
  for (const Pending& d : delay_) {
    h = std::clamp(d.in.motor_command, h - dp, h + dp);
    br = std::clamp(d.in.brake, br - dp, br + dp);
    v_pred += (forces.accel_mps2(h, br) + a_res_mps2_) * frame_s;
  }
  return v_pred;
}

// The acceleration asked for, `a_wanted`, within the friction. The driver uses at most k_μ of
// the friction for driving and braking: what a curve takes laterally is not available along the
// path (friction circle; the plan keeps inside its per-wheel diamond, which lies within it).
// Braking harder would lock the friction-braked wheels on a slippery road and the vehicle would
// slide on straight ahead (there is no anti-lock on the friction brakes).
double AutoDriver::acceleration_demand(double v, const GridPoint& here, double a_wanted) const {
  const double g_mu = here.g_mu_mps2;
  const double a_lat = v * v * std::fabs(here.k_per_m);
  const double a_cap = std::sqrt(std::max(g_mu * g_mu - a_lat * a_lat, 0.0));
  // Only on a descent steeper than that budget can hold does the driver brake harder: as hard
  // as it takes to slow at kMinDecel against the grade, up to the friction the road gives
  // (μ g beside the lateral share). Continuous in the grade: where the budget holds, a_cap.
  const double g_full = g_mu / p_.k_mu;
  const double a_full = std::sqrt(std::max(g_full * g_full - a_lat * a_lat, 0.0));
  const double a_brake = std::clamp(kMinDecel - here.grade_mps2, a_cap, std::max(a_cap, a_full));
  // The caps bound what the wheels do: braking of a_brake beyond what the resistance (grade,
  // rolling, drag) already gives.
  return std::clamp(a_wanted, std::min(a_res_mps2_ - a_brake, -kMinDecel), a_cap);
}

// The pedals for the force `f_need` [N] at the wheels: the motors first, driving or
// regenerating, then the friction brakes for what regeneration cannot give.
core::DriverInput AutoDriver::pedals_for(double f_need, const ControlForces& forces) const {
  const double f_env = forces.envelope_n, f_regen = forces.regen_n, f_brake = forces.brake_n;
  core::DriverInput cmd;
  if (f_need >= 0.0) {
    cmd.motor_command = f_env > 0 ? std::min(f_need / f_env, 1.0) : 0.0;
  } else if (f_need >= -f_regen) {
    cmd.motor_command = std::max(f_need / f_regen, -1.0);
  } else {
    cmd.motor_command = -1.0;
    cmd.brake =
        f_brake > 0 ? std::clamp(p_.brake_gain * (-f_need - f_regen) / f_brake, 0.0, 1.0) : 0.0;
  }
  return cmd;
}

}  // namespace iwdsim::driver
