// The vehicle ODE (docs/model.md): body eq. (1) (§1), load plane (§1.1), steering (§1.2), wheels
// and drive eq. (2) (§2), friction-ellipse tyres (§3), cooling loop eq. (3) (§4), energy
// bookkeeping (§5).
#include "core/vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/battery.hpp"
#include "core/loads.hpp"
#include "core/motor.hpp"
#include "core/motor_loss.hpp"
#include "core/tyre.hpp"
#include "core/units.hpp"

namespace iwdsim::core {

namespace {

// 0 below 0, 1 above 1, C¹ in between.
double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

VehicleModel::VehicleModel(const VehicleDef& def, Environment env) : def_(def), env_(env) {
  const auto problems = validate(def_);
  if (!problems.empty()) {
    std::string msg = "invalid vehicle:";
    for (const auto& p : problems) msg += " " + p + ";";
    throw std::invalid_argument(msg);
  }
  const int n_axles = static_cast<int>(def_.axles.size());
  int motors = 0;
  for (int a = 0; a < n_axles; ++a) {
    const AxleDef& ax = def_.axles[a];
    for (int side = 0; side < 2; ++side) {
      WheelInfo w;
      w.axle = a;
      w.left = side == 0;
      w.name = std::to_string(a + 1) + (w.left ? "L" : "R");
      w.x_m = ax.x_from_rear_m - def_.cg_x_from_rear_m;
      w.y_m = (w.left ? 0.5 : -0.5) * ax.track_m;
      w.brake_max_nm = ax.brake_max_torque_nm;
      if (ax.driven) {
        w.motor = motors++;
        wheel_of_motor_.push_back(static_cast<int>(wheels_.size()));
      }
      wheels_.push_back(w);
    }
  }
  // Steering geometry (docs/model.md §1.2): pole at the mid-point of the non-steered axles by
  // default.
  steering_.ratio = def_.steering.ratio;
  int n_fixed = 0;
  steering_.first_steered = -1;
  for (int a = 0; a < n_axles; ++a) {
    const AxleDef& ax = def_.axles[a];
    steering_.axle_x_m.push_back(ax.x_from_rear_m);
    steering_.track_m.push_back(ax.track_m);
    steering_.steered.push_back(ax.steered);
    steering_.max_steer_rad.push_back(ax.max_steer_rad);
    if (ax.steered && steering_.first_steered < 0) steering_.first_steered = a;
    if (!ax.steered) ++n_fixed;
  }
  if (def_.steering.pole_given) {
    steering_.pole_x_m = def_.steering.pole_x_from_rear_m;
  } else {
    // Mid-point of the non-steered axles: the middle of the first and last of them.
    double lo = 1e300, hi = -1e300;
    for (int a = 0; a < n_axles; ++a)
      if (!def_.axles[a].steered) {
        lo = std::min(lo, def_.axles[a].x_from_rear_m);
        hi = std::max(hi, def_.axles[a].x_from_rear_m);
      }
    steering_.pole_x_m = n_fixed ? 0.5 * (lo + hi) : 0.0;
  }
  if (steering_.axle_x_m[steering_.first_steered] == steering_.pole_x_m)
    throw std::invalid_argument(
        "invalid vehicle: the first steered axle stands on the steering pole");

  j_wheel_ =
      def_.wheel_inertia_kgm2 + def_.gear.ratio * def_.gear.ratio * def_.motor.rotor_inertia_kgm2;
  t_ambient_k_ = c_to_k(env_.ambient_c);

  layout_.n_wheels = static_cast<int>(wheels_.size());
  layout_.n_motors = motors;
  layout_.wheels = kBodyStates;
  int next = layout_.wheels + layout_.n_wheels;
  if (def_.cooling.enabled && motors > 0) {
    layout_.thermal = next;
    next += motors + 3;
    cooling_ = make_cooling_loop(def_.cooling, motors);
    if (def_.cooling.winding_model) {
      layout_.winding = next;
      next += 2 * motors;
    }
  }
  layout_.energy = next;
  next += kEnergyStates;
  if (def_.battery.present) {
    layout_.battery = next;
    next += kBatteryStates;
  }
  layout_.size = next;
}

std::vector<double> VehicleModel::initial_state(double speed_mps) const {
  std::vector<double> y(layout_.size, 0.0);
  y[kVx] = speed_mps;
  for (int i = 0; i < layout_.n_wheels; ++i)
    y[layout_.wheels + i] = speed_mps / def_.tyre.rolling_radius_m;
  const double t0 = def_.cooling.initial_c < -273.0 ? t_ambient_k_ : c_to_k(def_.cooling.initial_c);
  if (layout_.thermal >= 0)
    for (int i = 0; i < layout_.n_motors + 3; ++i) y[layout_.thermal + i] = t0;
  if (layout_.winding >= 0)
    for (int i = 0; i < 2 * layout_.n_motors; ++i) y[layout_.winding + i] = t0;
  if (layout_.battery >= 0) y[layout_.battery + kSoc] = def_.battery.soc_initial;
  return y;
}

void VehicleModel::prepare_frame(const DriverInput& in, RoadGrid& road, const double* y,
                                 double frame_s, FrameInputs& fi) const {
  fi.driver = in;
  fi.driver.h = std::clamp(in.h, -1.0, 1.0);
  fi.driver.brake = std::clamp(in.brake, 0.0, 1.0);
  fi.road = &road;
  const auto axles = steer_angles(steering_, in.steer_wheel_rad);
  for (int i = 0; i < layout_.n_wheels; ++i) {
    const WheelInfo& w = wheels_[i];
    const double d = w.left ? axles[w.axle].left_rad : axles[w.axle].right_rad;
    fi.steer_rad[i] = d;
    fi.cos_steer[i] = std::cos(d);
    fi.sin_steer[i] = std::sin(d);
  }
  // Radiator capacity at the frame-start speed: the air flow is held over the frame like the
  // inputs (the coolant's time constants are seconds, the frame 10 ms).
  if (layout_.thermal >= 0)
    fi.radiator_eps_cmin_wpk = radiator_eps_cmin_wpk(def_.cooling, def_.aero.air_density_kgpm3,
                                                     y[kVx], cooling_.mdot_c_wpk);
  fi.distance_sign = y[kVx] < 0.0 ? -1.0 : 1.0;
  if (layout_.battery >= 0) {
    const BatteryLimits l = battery_frame_limits(def_.battery, y[layout_.battery + kSoc], frame_s);
    fi.battery_charge_limit_w = l.charge_w;
    fi.battery_discharge_limit_w = l.discharge_w;
  }
  // The road under every wheel for as far as the vehicle can go in this frame.
  const double v = std::hypot(y[kVx], y[kVy]);
  double x_lo = 0.0, x_hi = 0.0;
  for (const WheelInfo& w : wheels_) {
    x_lo = std::min(x_lo, w.x_m);
    x_hi = std::max(x_hi, w.x_m);
  }
  // Rolling back (vx < 0, s decreasing) the reach is behind the rear wheels; forwards the
  // span is what it always was.
  const double back = y[kVx] < 0.0 ? 2.0 * v * frame_s : 0.0;
  road.cover(y[kDistance] + x_lo - 1.0 - back, y[kDistance] + x_hi + 2.0 * v * frame_s + 1.0);
}

void VehicleModel::derivatives(const FrameInputs& fi, const double* y, double* ydot,
                               Outputs* out) const {
  const VehicleDef& d = def_;
  const TyreDef& tyre = d.tyre;
  const int n = layout_.n_wheels;
  const double vx = y[kVx], vy = y[kVy], r = y[kYawRate], yaw = y[kYaw], s_cg = y[kDistance];
  const double rd = tyre.rolling_radius_m;
  const double m = d.mass_kg;

  const RoadPoint road_cg = fi.road->at(s_cg);
  const double cos_a = 1.0 / std::sqrt(1.0 + road_cg.grade * road_cg.grade);
  const double sin_a = road_cg.grade * cos_a;

  // 1. Tyre forces per unit load from the slip kinematics (docs/model.md §3.1–§3.2).
  // Only the first n entries are used, and each is written before it is read: no zeroing, except
  // for the loads, which solve_normal_loads reads back when the load plane has no solution.
  std::array<double, kMaxWheels> x, yw, gx, gy, fxw, fyw, mu, f, vs, slip_x, slip, u_w, w_w;
  std::array<double, kMaxWheels> normal{};
  for (int i = 0; i < n; ++i) {
    const WheelInfo& w = wheels_[i];
    x[i] = w.x_m;
    yw[i] = w.y_m;
    const RoadPoint rp = fi.road->at(s_cg + w.x_m);
    mu[i] = rp.mu;
    f[i] = rp.f;
    const double vcx = vx - r * w.y_m, vcy = vy + r * w.x_m;  // contact point, body axes
    const double c = fi.cos_steer[i], s = fi.sin_steer[i];
    const double u = c * vcx + s * vcy, wv = -s * vcx + c * vcy;  // wheel axes
    u_w[i] = u;
    w_w[i] = wv;
    const double omega = y[layout_.wheels + i];
    const TyreForcePerLoad t = tyre_force_per_load(tyre, rp.mu, u, wv, omega * rd);
    fxw[i] = t.fx_per_n;
    fyw[i] = t.fy_per_n;
    gx[i] = c * t.fx_per_n - s * t.fy_per_n;
    gy[i] = s * t.fx_per_n + c * t.fy_per_n;
    vs[i] = t.v_slip_mps;
    slip_x[i] = t.slip_x;
    slip[i] = t.slip;
  }
  // 2. Normal loads by the load plane, exact (docs/model.md §1.1).
  const int lifted = solve_normal_loads(n, x.data(), yw.data(), gx.data(), gy.data(),
                                        m * kGravity_mps2 * cos_a, d.cg_height_m, normal.data());

  // 3. Wheels, motors, forces and moments.
  double sum_fx = 0, sum_fy = 0, sum_mz = 0;
  double p_motor = 0, p_traction = 0, p_regen = 0, p_loss = 0, p_gear = 0, p_roll = 0, p_slip = 0,
         p_turn = 0, p_brake = 0;
  std::array<double, kMaxWheels> q_motor{}, q_copper{};
  const double h = fi.driver.h;
  // Control after the slip limiter (docs/model.md §2.2): when the motor pushes the wheel towards
  // more slip (drive with positive, braking with negative longitudinal slip) and the
  // longitudinal slip passes the threshold, h_i is cut smoothly — traction control and anti-lock.
  auto limited_control = [&](int i) {
    if (d.slip_limiter.enabled && h != 0.0 && (h > 0) == (slip_x[i] > 0)) {
      const double excess = std::fabs(slip_x[i]) - d.slip_limiter.slip_threshold;
      return h * (1.0 - smoothstep(excess / d.slip_limiter.slip_band));
    }
    return h;
  };
  // Battery (docs/model.md §8): every motor torque scaled by one factor k ∈ [0, 1] so that the
  // terminal power, motors and auxiliary, stays within the discharge and charge limits.
  double torque_scale = 1.0, p_terminal = 0.0;
  std::array<double, kMaxWheels> t_cmd{};  // with a battery: the torques before the factor
  if (layout_.battery >= 0) {
    const BatteryDef& b = d.battery;
    std::array<double, kMaxWheels> w_motor{};
    for (int i = 0; i < n; ++i)
      if (wheels_[i].motor >= 0) {
        const double omega = y[layout_.wheels + i];
        t_cmd[i] = motor_torque_nm(d.motor, d.gear.ratio, limited_control(i), omega);
        w_motor[i] = d.gear.ratio * omega;
      }
    auto terminal_w = [&](double k) {
      double p = b.auxiliary_power_w;
      for (int i = 0; i < n; ++i)
        if (wheels_[i].motor >= 0)
          p += motor_electrical_power_w(k * t_cmd[i], w_motor[i],
                                        motor_loss(d.motor, k * t_cmd[i], w_motor[i]).total_w);
      return p;
    };
    const double p_full = terminal_w(1.0);
    const double hi = fi.battery_discharge_limit_w, lo = -fi.battery_charge_limit_w;
    if (p_full > hi || p_full < lo) {
      // Bisection on k (the terminal power is monotonic in k on either side): 50 halvings, the
      // last k inside the limit.
      const double target = p_full > hi ? hi : lo;
      const bool over = p_full > hi;
      double k_in = 0.0, k_out = 1.0;
      if (over ? terminal_w(0.0) > hi : terminal_w(0.0) < lo) k_out = 0.0;
      for (int it = 0; it < 50 && k_out > 0.0; ++it) {
        const double k = 0.5 * (k_in + k_out);
        const double p = terminal_w(k);
        ((over ? p > target : p < target) ? k_out : k_in) = k;
      }
      torque_scale = k_in;
    }
  }
  for (int i = 0; i < n; ++i) {
    const WheelInfo& w = wheels_[i];
    const double omega = y[layout_.wheels + i];
    const double nz = normal[i];
    const double fx_w = nz * fxw[i], fy_w = nz * fyw[i];
    const double fx_b = nz * gx[i], fy_b = nz * gy[i];
    double h_i = 0.0, t_motor = 0.0, t_wheel = 0.0;
    MotorLoss loss;
    if (w.motor >= 0) {
      h_i = limited_control(i);
      if (layout_.battery >= 0) {
        t_motor = torque_scale != 1.0 ? t_cmd[i] * torque_scale : t_cmd[i];
      } else {
        t_motor = motor_torque_nm(d.motor, d.gear.ratio, h_i, omega);
      }
      t_wheel = wheel_torque_nm(d.gear, t_motor, omega);
      const double w_m = d.gear.ratio * omega;
      loss = motor_loss(d.motor, t_motor, w_m);
      const double pm = t_motor * w_m;
      p_motor += pm;
      p_traction += std::max(pm, 0.0);
      p_regen += std::max(-pm, 0.0);
      p_loss += loss.total_w;
      p_gear += pm - t_wheel * omega;
      q_motor[w.motor] = loss.total_w;
      q_copper[w.motor] = loss.copper_w;
    }
    const double m_roll = f[i] * nz * rd * smooth_sign(omega, tyre.rolling_omega_eps_radps);
    const double m_brake =
        fi.driver.brake > 0.0
            ? fi.driver.brake * w.brake_max_nm * smooth_sign(omega, d.motor.regen_omega_eps_radps)
            : 0.0;
    ydot[layout_.wheels + i] = (t_wheel - fx_w * rd - m_roll - m_brake) / j_wheel_;
    const double m_turn = turning_moment_nm(tyre, mu[i], nz, vs[i], r);
    sum_fx += fx_b;
    sum_fy += fy_b;
    sum_mz += w.x_m * fy_b - w.y_m * fx_b - m_turn;
    p_roll += m_roll * omega;
    p_brake += m_brake * omega;
    p_turn += m_turn * r;
    // F·V_s with V_s = (u − ωr, w): dissipated power is its negative.
    p_slip -= fx_w * (u_w[i] - omega * rd) + fy_w * w_w[i];
    if (out) {
      WheelOutputs& o = out->wheel[i];
      o.fz_n = nz;
      o.fx_n = fx_w;
      o.fy_n = fy_w;
      o.slip = slip[i];
      o.slip_x = slip_x[i];
      o.h = h_i;
      o.motor_torque_nm = t_motor;
      o.wheel_torque_nm = t_wheel;
      o.brake_torque_nm = m_brake;
      o.motor_speed_radps = d.gear.ratio * omega;
      o.motor_loss_w = loss.total_w;
      o.motor_copper_loss_w = loss.copper_w;
      o.mu = mu[i];
      o.f = f[i];
      o.steer_rad = fi.steer_rad[i];
      o.turning_moment_nm = m_turn;
    }
  }

  // 4. Body, paper eq. (1).
  const double p_w = 0.5 * d.aero.air_density_kgpm3 * d.aero.cda_m2 * vx * std::fabs(vx);
  const double ax = (sum_fx - p_w) / m - kGravity_mps2 * sin_a;  // a_x = dvx/dt − r vy
  const double ay = sum_fy / m;
  ydot[kVx] = ax + r * vy;
  ydot[kVy] = ay - r * vx;
  ydot[kYawRate] = sum_mz / d.yaw_inertia_kgm2;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  ydot[kX] = vx * cy - vy * sy;
  ydot[kY] = vx * sy + vy * cy;
  ydot[kYaw] = r;
  // Signed arc length (docs/model.md §1): backwards motion takes the vehicle back along the
  // route. The sign is the frame start's (held like the inputs), so a trial stage with vx < 0
  // inside a step changes nothing, and runs whose vx >= 0 at every frame start keep their bytes.
  ydot[kDistance] = fi.distance_sign * std::sqrt(vx * vx + vy * vy);

  // 5. Cooling loop, eq. (3).
  double q_rad = 0.0;
  if (layout_.thermal >= 0) {
    const int nm = layout_.n_motors;
    const double* th = y + layout_.thermal;
    double* dth = ydot + layout_.thermal;
    const double t3 = th[nm + 1];
    q_rad = fi.radiator_eps_cmin_wpk * (t3 - t_ambient_k_);
    std::array<double, kMaxWheels> q_coolant{};
    if (layout_.winding >= 0) {
      const CoolingDef& cd = d.cooling;
      for (int k = 0; k < nm; ++k) {
        const double tw = y[layout_.winding + 2 * k], ts = y[layout_.winding + 2 * k + 1];
        const double q_ws = (tw - ts) / cd.r_winding_stator_kpw;
        const double q_sc = (ts - th[1 + k]) / cd.r_stator_coolant_kpw;
        ydot[layout_.winding + 2 * k] = (q_copper[k] - q_ws) / cd.winding_capacity_jpk;
        ydot[layout_.winding + 2 * k + 1] =
            (q_motor[k] - q_copper[k] + q_ws - q_sc) / cd.stator_capacity_jpk;
        q_coolant[k] = q_sc;
      }
    } else {
      q_coolant = q_motor;
    }
    cooling_derivatives(cooling_, th[0], th + 1, t3, th[nm + 2], q_coolant.data(), q_rad, dth,
                        dth + 1, dth + nm + 1, dth + nm + 2);
  }

  // 6. Energy integrals.
  double* e = ydot + layout_.energy;
  e[kEMotorMech] = p_motor;
  e[kEMotorTraction] = p_traction;
  e[kEMotorRegen] = p_regen;
  e[kEMotorLoss] = p_loss;
  e[kEMotorElec] = p_motor + p_loss;
  e[kEGearLoss] = p_gear;
  e[kERolling] = p_roll;
  e[kEAero] = p_w * vx;
  e[kESlip] = p_slip;
  e[kETurning] = p_turn;
  e[kEGrade] = m * kGravity_mps2 * sin_a * vx;
  e[kEBrake] = p_brake;
  e[kEHeatRejected] = q_rad;

  // 7. Battery (docs/model.md §8).
  double p_battery_loss = 0.0;
  if (layout_.battery >= 0) {
    const BatteryDef& b = d.battery;
    p_terminal = p_motor + p_loss + b.auxiliary_power_w;
    const double soc = y[layout_.battery + kSoc];
    const BatteryPower bp = battery_power(b, p_terminal, soc);
    p_battery_loss = bp.loss_w;
    double* bd = ydot + layout_.battery;
    bd[kSoc] = battery_soc_rate_per_s(b, bp.internal_w);
    bd[kEBatteryLoss] = bp.loss_w;
    bd[kEAuxiliary] = b.auxiliary_power_w;
    bd[kEDischarged] = std::max(p_terminal, 0.0);
    bd[kECharged] = std::max(-p_terminal, 0.0);
  }

  if (out) {
    out->q_rad_w = q_rad;
    out->ax_mps2 = ax;
    out->ay_mps2 = ay;
    out->grade = road_cg.grade;
    out->lifted_wheels = lifted;
    out->battery_power_w = p_terminal;
    out->battery_loss_w = p_battery_loss;
    out->battery_torque_scale = torque_scale;
  }
}

void VehicleModel::wheel_stiff_terms(const FrameInputs& fi, const double* y, const double* normal,
                                     double* wdot, double* diag) const {
  // The same formulae as derivatives() §1 and §3 for the tyre's longitudinal force and the
  // rolling resistance, at the given loads.
  const TyreDef& tyre = def_.tyre;
  const double vx = y[kVx], vy = y[kVy], r = y[kYawRate], s_cg = y[kDistance];
  const double rd = tyre.rolling_radius_m;
  const double inv_j = 1.0 / j_wheel_;
  for (int i = 0; i < layout_.n_wheels; ++i) {
    const WheelInfo& w = wheels_[i];
    const RoadPoint rp = fi.road->at(s_cg + w.x_m);
    const double vcx = vx - r * w.y_m, vcy = vy + r * w.x_m;
    const double c = fi.cos_steer[i], s = fi.sin_steer[i];
    const double u = c * vcx + s * vcy, wv = -s * vcx + c * vcy;
    const double nz = normal[i];
    auto term = [&](double omega) {
      const TyreForcePerLoad t = tyre_force_per_load(tyre, rp.mu, u, wv, omega * rd);
      const double m_roll = rp.f * nz * rd * smooth_sign(omega, tyre.rolling_omega_eps_radps);
      return (-nz * t.fx_per_n * rd - m_roll) * inv_j;
    };
    const double omega = y[layout_.wheels + i];
    wdot[i] = term(omega);
    if (diag) {
      const double dw = 1.5e-8 * std::max(1.0, std::fabs(omega));
      diag[i] = (term(omega + dw) - wdot[i]) / dw;
    }
  }
}

double VehicleModel::kinetic_energy_j(const double* y) const {
  double e = 0.5 * def_.mass_kg * (y[kVx] * y[kVx] + y[kVy] * y[kVy]) +
             0.5 * def_.yaw_inertia_kgm2 * y[kYawRate] * y[kYawRate];
  for (int i = 0; i < layout_.n_wheels; ++i) {
    const double w = y[layout_.wheels + i];
    e += 0.5 * j_wheel_ * w * w;
  }
  return e;
}

double VehicleModel::thermal_energy_j(const double* y) const {
  if (layout_.thermal < 0) return 0.0;
  const int nm = layout_.n_motors;
  const double* th = y + layout_.thermal;
  double e = cooling_.cap_pipe41_jpk * th[0] + cooling_.cap_pipe23_jpk * th[nm + 1] +
             cooling_.cap_radiator_jpk * th[nm + 2];
  for (int k = 0; k < nm; ++k) e += cooling_.cap_motor_jpk * th[1 + k];
  if (layout_.winding >= 0)
    for (int k = 0; k < nm; ++k)
      e += def_.cooling.winding_capacity_jpk * y[layout_.winding + 2 * k] +
           def_.cooling.stator_capacity_jpk * y[layout_.winding + 2 * k + 1];
  return e;
}

}  // namespace iwdsim::core
