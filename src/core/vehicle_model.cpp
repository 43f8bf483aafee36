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
#include "core/thermal.hpp"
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

// The stages of VehicleModel::derivatives, in the order it calls them. Each reads the state y
// and what the stages before it left, and writes its own part of ydot.

/// Per-wheel quantities of one evaluation, handed from stage to stage. Only the first n_wheels
/// entries are used, and each is written before it is read: no zeroing, except for the loads,
/// which solve_normal_loads reads back when the load plane has no solution, and the motor heats.
struct WheelWork {
  std::array<double, kMaxWheels> x_m, y_m;            ///< contact point from the centre of mass [m]
  std::array<double, kMaxWheels> gx, gy;              ///< tyre force per unit load, body axes [-]
  std::array<double, kMaxWheels> fx_per_n, fy_per_n;  ///< the same in wheel axes [-]
  std::array<double, kMaxWheels> mu, f;               ///< road under the wheel [-]
  std::array<double, kMaxWheels> v_slip_mps;          ///< slip speed of the patch [m/s]
  std::array<double, kMaxWheels> slip_x, slip;        ///< longitudinal and combined slip [-]
  std::array<double, kMaxWheels> u_mps, w_mps;        ///< contact-point velocity, wheel axes [m/s]
  std::array<double, kMaxWheels> normal_n{};          ///< normal load N_i [N]
  std::array<double, kMaxWheels> q_motor_w{}, q_copper_w{};  ///< heat per motor index [W]
  std::array<double, kMaxWheels> q_inverter_w{};             ///< inverter heat per motor index [W]
};

/// What the wheels put on the body and the powers of the drive, summed over the wheels.
struct WheelSums {
  double fx_n = 0, fy_n = 0, mz_nm = 0;  ///< force (body axes) and yaw moment on the body
  double motor_w = 0;                    ///< Σ T_m ω_m (signed) [W]
  double traction_w = 0;                 ///< Σ max(T_m ω_m, 0) [W]
  double regen_w = 0;                    ///< Σ max(−T_m ω_m, 0) [W]
  double loss_w = 0;                     ///< Σ P_loss [W]
  double gear_w = 0;                     ///< Σ (T_m ω_m − T_w ω) [W]
  double roll_w = 0;                     ///< Σ M_f ω [W]
  double slip_w = 0;                     ///< −Σ F·V_s [W]
  double turn_w = 0;                     ///< Σ M_c r [W]
  double brake_w = 0;                    ///< Σ M_b ω [W]
};

/// The battery's limit on the motor torques (docs/model.md §8).
struct BatteryLimit {
  double torque_scale = 1.0;                  ///< k ∈ [0, 1] on every motor torque
  std::array<double, kMaxWheels> t_cmd_nm{};  ///< per wheel: the motor torque before k [N·m]
  /// Set when even k = 0 draws beyond the discharge limit: the drives then hold the limit by
  /// generating just enough to pay the excess of their own losses (docs/model.md §8).
  bool hold = false;
  std::array<double, kMaxWheels> t_hold_nm{};  ///< per wheel: the holding motor torque [N·m]
};

struct BodyAcceleration {
  double p_w_n = 0;                 ///< aerodynamic drag P_w [N]
  double ax_mps2 = 0, ay_mps2 = 0;  ///< acceleration of the centre of mass, body axes
};

/// The battery's flows (docs/model.md §8): terminal power (> 0 discharging) and its loss [W].
struct BatteryFlows {
  double terminal_w = 0.0, loss_w = 0.0;
};

// Control after the slip limiter (docs/model.md §2.2): when the motor pushes the wheel towards
// more slip (drive with positive, braking with negative longitudinal slip) and the
// longitudinal slip passes the threshold, h_i is cut smoothly — traction control and anti-lock.
double limited_control(const SlipLimiterDef& sl, double h, double slip_x) {
  if (sl.enabled && h != 0.0 && (h > 0) == (slip_x > 0)) {
    const double excess = std::fabs(slip_x) - sl.slip_threshold;
    return h * (1.0 - smoothstep(excess / sl.slip_band));
  }
  return h;
}

// The drive's loss for motor `k` at torque t [N·m] and rotor speed w_m [rad/s] (docs/model.md
// §2.3, §4.3): the motor's loss model, its copper share at the winding temperature (winding
// model), and the separate inverter model's loss at DC bus voltage v_dc [V], which replaces the
// formula's own inverter terms (a·P_0 + k_p |T ω|). Without winding model and inverter model:
// motor_loss itself.
struct DriveLoss {
  MotorLoss motor;          ///< the motor's part (total_w without the inverter)
  double inverter_w = 0.0;  ///< the inverter model's loss [W]
  double total_w = 0.0;     ///< motor + inverter [W]
};

DriveLoss drive_loss(const VehicleModel& m, const double* y, int k, double t, double w_m,
                     double v_dc) {
  const VehicleDef& d = m.def();
  DriveLoss out;
  out.motor = motor_loss(d.motor, t, w_m);
  const int winding = m.layout().winding;
  if (winding >= 0) {
    const double f = copper_resistance_factor(d.motor.loss, k_to_c(y[winding + 2 * k]));
    out.motor.total_w += out.motor.copper_w * (f - 1.0);
    out.motor.copper_w *= f;
  }
  if (m.inverter_model()) {
    out.motor.total_w = std::max(0.0, out.motor.total_w - out.motor.inverter_w);
    out.inverter_w = inverter_loss_w(d.inverter, t, v_dc);
  }
  out.total_w = out.motor.total_w + out.inverter_w;
  return out;
}

// Thermal derating of motor k's torque limit (docs/model.md §4.3), 1 without the winding model
// or with derating off.
double motor_derate(const VehicleModel& m, const double* y, int k) {
  const CoolingDef& c = m.def().cooling;
  const int winding = m.layout().winding;
  if (winding < 0 || !c.derating) return 1.0;
  return derate_factor(c, k_to_c(y[winding + 2 * k]));
}

// Tyre forces per unit load from the slip kinematics (docs/model.md §3.1–§3.2), and the road
// under every wheel.
void tyre_forces(const VehicleModel& m, const FrameInputs& fi, const double* y, WheelWork& w) {
  const TyreDef& tyre = m.def().tyre;
  const StateLayout& layout = m.layout();
  const double vx = y[kVx], vy = y[kVy], r = y[kYawRate], s_cg = y[kDistance];
  const double rd = tyre.rolling_radius_m;
  for (int i = 0; i < layout.n_wheels; ++i) {
    const WheelInfo& wh = m.wheels()[i];
    w.x_m[i] = wh.x_m;
    w.y_m[i] = wh.y_m;
    const RoadPoint rp = fi.road->at(s_cg + wh.x_m);
    w.mu[i] = rp.mu;
    w.f[i] = rp.f;
    const double vcx = vx - r * wh.y_m, vcy = vy + r * wh.x_m;  // contact point, body axes
    const double c = fi.cos_steer[i], s = fi.sin_steer[i];
    const double u = c * vcx + s * vcy, wv = -s * vcx + c * vcy;  // wheel axes
    w.u_mps[i] = u;
    w.w_mps[i] = wv;
    const double omega = y[layout.wheels + i];
    const TyreForcePerLoad t = tyre_force_per_load(tyre, rp.mu, u, wv, omega * rd);
    w.fx_per_n[i] = t.fx_per_n;
    w.fy_per_n[i] = t.fy_per_n;
    w.gx[i] = c * t.fx_per_n - s * t.fy_per_n;
    w.gy[i] = s * t.fx_per_n + c * t.fy_per_n;
    w.v_slip_mps[i] = t.v_slip_mps;
    w.slip_x[i] = t.slip_x;
    w.slip[i] = t.slip;
  }
}

// Normal loads by the load plane, exact (docs/model.md §1.1), into w.normal_n; returns the
// number of wheels lifted off the road.
int normal_loads(const VehicleModel& m, double cos_a, WheelWork& w) {
  const VehicleDef& d = m.def();
  return solve_normal_loads(m.layout().n_wheels, w.x_m.data(), w.y_m.data(), w.gx.data(),
                            w.gy.data(), d.mass_kg * kGravity_mps2 * cos_a, d.cg_height_m,
                            w.normal_n.data());
}

// Holding the discharge limit when even zero torque passes it (docs/model.md §8, "Power
// limits"): the drives' losses at zero torque (iron, windage, fixed, inverter) grow with the wheel
// speeds. Their excess x = P_aux + Σ L_i(0, ω_i) − P_limit is shared over the motors in
// proportion to L_i(0, ω_i), and each motor generates the torque whose electrical power
// T ω + L(T, ω) is its share L_i(0, ω_i) − x_i (bisection, 50 halvings, bracketed by its peak
// generating torque): the terminal power stays at the limit and the wheels pay the rest. A
// continuous extension of the factor k: at x = 0 it is k = 0.
void battery_hold(const VehicleModel& m, const double* y, double limit_w, double v_ratio,
                  double v_dc, BatteryLimit& limit) {
  const VehicleDef& d = m.def();
  const int n = m.layout().n_wheels;
  const std::vector<WheelInfo>& wheel = m.wheels();
  std::array<double, kMaxWheels> idle_w{};
  double p0 = d.battery.auxiliary_power_w, idle_sum = 0.0;
  for (int i = 0; i < n; ++i)
    if (wheel[i].motor >= 0) {
      idle_w[i] =
          drive_loss(m, y, wheel[i].motor, 0.0, d.gear.ratio * y[m.layout().wheels + i], v_dc)
              .total_w;
      idle_sum += idle_w[i];
    }
  p0 += idle_sum;
  if (!(p0 > limit_w) || !(idle_sum > 0.0)) return;
  const double share = std::min((p0 - limit_w) / idle_sum, 1.0);
  limit.hold = true;
  for (int i = 0; i < n; ++i) {
    if (wheel[i].motor < 0) continue;
    const double w_m = d.gear.ratio * y[m.layout().wheels + i];
    const double target_w = idle_w[i] * (1.0 - share);
    const double sign = w_m >= 0.0 ? -1.0 : 1.0;  // generating: torque against the rotation
    // Bracketed by the peak torque, not the envelope at ω: a machine spinning past its maximum
    // speed (envelope 0) still drags by its iron and windage losses.
    const double t_max = motor_torque_limit_nm(d.motor, 0.0, true, v_ratio);
    auto electrical_w = [&](double tau) {
      const double t = sign * tau;
      return t * w_m + drive_loss(m, y, wheel[i].motor, t, w_m, v_dc).total_w;
    };
    // above: electrical_w >= target_w; below: electrical_w < target_w (or the envelope's end).
    // The result is `below`, so that the terminal power stays within the limit.
    double above = 0.0, below = t_max;
    if (electrical_w(below) < target_w)
      for (int it = 0; it < 50; ++it) {
        const double tau = 0.5 * (above + below);
        (electrical_w(tau) >= target_w ? above : below) = tau;
      }
    limit.t_hold_nm[i] = sign * below;
  }
}

// Battery limit (docs/model.md §8): every motor torque scaled by one factor k ∈ [0, 1] so that
// the terminal power, motors and auxiliary, stays within the discharge and charge limits
// (battery_torque_factor, the rule the drivers' brake blending uses too).
void battery_torque_limit(const VehicleModel& m, const FrameInputs& fi, const double* y,
                          const WheelWork& w, double v_ratio, double v_dc, BatteryLimit& limit) {
  const VehicleDef& d = m.def();
  const int n = m.layout().n_wheels;
  const std::vector<WheelInfo>& wheel = m.wheels();
  std::array<double, kMaxWheels>& t_cmd = limit.t_cmd_nm;
  std::array<double, kMaxWheels> t_motor{}, w_motor{};  // per motor, in wheel order
  std::array<int, kMaxWheels> motor_of{};               // the motor index of each
  int n_motors = 0;
  for (int i = 0; i < n; ++i)
    if (wheel[i].motor >= 0) {
      const double omega = y[m.layout().wheels + i];
      t_cmd[i] = motor_torque_nm(
          d.motor, d.gear.ratio,
          limited_control(d.slip_limiter, fi.driver.motor_command_of(i), w.slip_x[i]), omega,
          v_ratio);
      const double derate = motor_derate(m, y, wheel[i].motor);
      if (derate != 1.0) t_cmd[i] *= derate;
      motor_of[n_motors] = wheel[i].motor;
      t_motor[n_motors] = t_cmd[i];
      w_motor[n_motors++] = d.gear.ratio * omega;
    }
  const BatteryLimits limits{fi.battery_discharge_limit_w, fi.battery_charge_limit_w};
  limit.torque_scale = battery_torque_factor(
      d, limits, n_motors, t_motor.data(), w_motor.data(), [&](int j, double t, double w_m) {
        return drive_loss(m, y, motor_of[j], t, w_m, v_dc).total_w;
      });
  if (limit.torque_scale == 0.0) battery_hold(m, y, limits.discharge_w, v_ratio, v_dc, limit);
}

// Wheels and drive (docs/model.md §2, paper eq. (2)): motor torque through the slip limiter
// (§2.2), the battery's factor and the gear, motor losses (§2.3), rolling resistance (§3.3),
// friction brakes, and the patch's turning moment (§3.4); ω̇ of every wheel, the forces and
// moment on the body, and the powers of the drive.
void wheels_and_drive(const VehicleModel& m, const FrameInputs& fi, const double* y, WheelWork& w,
                      const BatteryLimit& limit, double v_ratio, double v_dc, WheelSums& sums,
                      double* ydot, Outputs* out) {
  const VehicleDef& d = m.def();
  const TyreDef& tyre = d.tyre;
  const StateLayout& layout = m.layout();
  const double r = y[kYawRate], rd = tyre.rolling_radius_m;
  for (int i = 0; i < layout.n_wheels; ++i) {
    const WheelInfo& wh = m.wheels()[i];
    const double omega = y[layout.wheels + i];
    const double nz = w.normal_n[i];
    const double fx_w = nz * w.fx_per_n[i], fy_w = nz * w.fy_per_n[i];
    const double fx_b = nz * w.gx[i], fy_b = nz * w.gy[i];
    double h_i = 0.0, t_motor = 0.0, t_wheel = 0.0, derate = 1.0;
    DriveLoss loss;
    if (wh.motor >= 0) {
      h_i = limited_control(d.slip_limiter, fi.driver.motor_command_of(i), w.slip_x[i]);
      derate = motor_derate(m, y, wh.motor);  // §4.3
      if (limit.hold) {
        t_motor = limit.t_hold_nm[i];
      } else if (layout.battery >= 0) {
        t_motor =
            limit.torque_scale != 1.0 ? limit.t_cmd_nm[i] * limit.torque_scale : limit.t_cmd_nm[i];
      } else {
        t_motor = motor_torque_nm(d.motor, d.gear.ratio, h_i, omega, v_ratio);
        if (derate != 1.0) t_motor *= derate;
      }
      t_wheel = wheel_torque_nm(d.gear, t_motor, omega);
      const double w_m = d.gear.ratio * omega;
      loss = drive_loss(m, y, wh.motor, t_motor, w_m, v_dc);
      const double pm = t_motor * w_m;
      sums.motor_w += pm;
      sums.traction_w += std::max(pm, 0.0);
      sums.regen_w += std::max(-pm, 0.0);
      sums.loss_w += loss.total_w;
      sums.gear_w += pm - t_wheel * omega;
      w.q_motor_w[wh.motor] = loss.motor.total_w;
      w.q_copper_w[wh.motor] = loss.motor.copper_w;
      w.q_inverter_w[wh.motor] = loss.inverter_w;
    }
    const double m_roll = w.f[i] * nz * rd * smooth_sign(omega, tyre.rolling_omega_eps_radps);
    const double m_brake =
        fi.driver.brake > 0.0
            ? fi.driver.brake * wh.brake_max_nm * smooth_sign(omega, d.motor.regen_omega_eps_radps)
            : 0.0;
    ydot[layout.wheels + i] = (t_wheel - fx_w * rd - m_roll - m_brake) / m.wheel_inertia_kgm2();
    const double m_turn = turning_moment_nm(tyre, w.mu[i], nz, w.v_slip_mps[i], r);
    sums.fx_n += fx_b;
    sums.fy_n += fy_b;
    sums.mz_nm += wh.x_m * fy_b - wh.y_m * fx_b - m_turn;
    sums.roll_w += m_roll * omega;
    sums.brake_w += m_brake * omega;
    sums.turn_w += m_turn * r;
    // F·V_s with V_s = (u − ωr, w): dissipated power is its negative.
    sums.slip_w -= fx_w * (w.u_mps[i] - omega * rd) + fy_w * w.w_mps[i];
    if (out) {
      WheelOutputs& o = out->wheel[i];
      o.fz_n = nz;
      o.fx_n = fx_w;
      o.fy_n = fy_w;
      o.slip = w.slip[i];
      o.slip_x = w.slip_x[i];
      o.h = h_i;
      o.motor_torque_nm = t_motor;
      o.wheel_torque_nm = t_wheel;
      o.brake_torque_nm = m_brake;
      o.motor_speed_radps = d.gear.ratio * omega;
      o.motor_loss_w = loss.total_w;
      o.motor_copper_loss_w = loss.motor.copper_w;
      o.inverter_loss_w = loss.inverter_w;
      o.derate_factor = derate;
      o.mu = w.mu[i];
      o.f = w.f[i];
      o.steer_rad = fi.steer_rad[i];
      o.turning_moment_nm = m_turn;
    }
  }
}

// Body, paper eq. (1) (docs/model.md §1): the wheels' forces, drag and grade on the centre of
// mass, and the pose.
BodyAcceleration body_motion(const VehicleModel& m, const WheelSums& sums, double sin_a,
                             double bank_ay_mps2, const double* y, double* ydot) {
  const VehicleDef& d = m.def();
  const double vx = y[kVx], vy = y[kVy], r = y[kYawRate], yaw = y[kYaw];
  BodyAcceleration b;
  b.p_w_n = 0.5 * d.aero.air_density_kgpm3 * d.aero.cda_m2 * vx * std::fabs(vx);
  b.ax_mps2 = (sums.fx_n - b.p_w_n) / d.mass_kg - kGravity_mps2 * sin_a;  // a_x = dvx/dt − r vy
  b.ay_mps2 = sums.fy_n / d.mass_kg;
  if (bank_ay_mps2 != 0.0) b.ay_mps2 -= bank_ay_mps2;  // g cos α sin φ, a banked road (§1)
  ydot[kVx] = b.ax_mps2 + r * vy;
  ydot[kVy] = b.ay_mps2 - r * vx;
  ydot[kYawRate] = sums.mz_nm / d.yaw_inertia_kgm2;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  ydot[kX] = vx * cy - vy * sy;
  ydot[kY] = vx * sy + vy * cy;
  ydot[kYaw] = r;
  return b;
}

// Signed arc length (docs/model.md §1): backwards motion takes the vehicle back along the
// route. The sign is the frame start's (held like the inputs), so a trial stage with vx < 0
// inside a step changes nothing, and runs whose vx >= 0 at every frame start keep their bytes.
void arc_length(const FrameInputs& fi, const double* y, double* ydot) {
  const double vx = y[kVx], vy = y[kVy];
  ydot[kDistance] = fi.distance_sign * std::sqrt(vx * vx + vy * vy);
}

// Cooling loop, paper eq. (3) (docs/model.md §4), with the winding model of §4.2 when the
// vehicle has one; returns the radiator's heat N_rad [W].
double cooling_loop(const VehicleModel& m, const FrameInputs& fi, double t_ambient_k,
                    const WheelWork& w, const double* y, double* ydot) {
  const StateLayout& layout = m.layout();
  const int nm = layout.n_motors;
  const double* th = y + layout.thermal;
  double* dth = ydot + layout.thermal;
  const double pipe_to_radiator_k = th[nm + 1];  // T3, the radiator's inlet
  const double q_rad = fi.radiator_eps_cmin_wpk * (pipe_to_radiator_k - t_ambient_k);
  std::array<double, kMaxWheels> q_coolant{};
  if (layout.winding >= 0) {
    const CoolingDef& cd = m.def().cooling;
    for (int k = 0; k < nm; ++k) {
      const double tw = y[layout.winding + 2 * k], ts = y[layout.winding + 2 * k + 1];
      const double q_ws = (tw - ts) / cd.r_winding_stator_kpw;
      const double q_sc = (ts - th[1 + k]) / cd.r_stator_coolant_kpw;
      ydot[layout.winding + 2 * k] = (w.q_copper_w[k] - q_ws) / cd.winding_capacity_jpk;
      ydot[layout.winding + 2 * k + 1] =
          (w.q_motor_w[k] - w.q_copper_w[k] + q_ws - q_sc) / cd.stator_capacity_jpk;
      q_coolant[k] = q_sc;
    }
  } else {
    q_coolant = w.q_motor_w;
  }
  if (layout.inverter >= 0) {
    // The cold plates (docs/model.md §4.3): C_inv dT_p/dt = P_inv − (T_p − T_ic)/R_ic.
    const InverterDef& inv = m.def().inverter;
    const double* tp = y + layout.inverter;
    const double* tic = tp + nm;
    std::array<double, kMaxWheels> q_ic{};
    for (int k = 0; k < nm; ++k) {
      q_ic[k] = (tp[k] - tic[k]) / inv.r_coolant_kpw;
      ydot[layout.inverter + k] = (w.q_inverter_w[k] - q_ic[k]) / inv.capacity_jpk;
    }
    cooling_derivatives_inverters(m.cooling(), th[0], th + 1, tic, pipe_to_radiator_k, th[nm + 2],
                                  q_coolant.data(), q_ic.data(), q_rad, dth, dth + 1,
                                  ydot + layout.inverter + nm, dth + nm + 1, dth + nm + 2);
    return q_rad;
  }
  cooling_derivatives(m.cooling(), th[0], th + 1, pipe_to_radiator_k, th[nm + 2], q_coolant.data(),
                      q_rad, dth, dth + 1, dth + nm + 1, dth + nm + 2);
  return q_rad;
}

// Energy integrals (docs/model.md §5; the balance of summary.json).
void energy_integrals(const VehicleModel& m, const WheelSums& sums, const BodyAcceleration& b,
                      double sin_a, double bank_ay_mps2, double q_rad, const double* y,
                      double* ydot) {
  const double vx = y[kVx];
  double* e = ydot + m.layout().energy;
  e[kEMotorMech] = sums.motor_w;
  e[kEMotorTraction] = sums.traction_w;
  e[kEMotorRegen] = sums.regen_w;
  e[kEMotorLoss] = sums.loss_w;
  e[kEMotorElec] = sums.motor_w + sums.loss_w;
  e[kEGearLoss] = sums.gear_w;
  e[kERolling] = sums.roll_w;
  e[kEAero] = b.p_w_n * vx;
  e[kESlip] = sums.slip_w;
  e[kETurning] = sums.turn_w;
  e[kEGrade] = m.def().mass_kg * kGravity_mps2 * sin_a * vx;
  if (bank_ay_mps2 != 0.0) e[kEGrade] += m.def().mass_kg * bank_ay_mps2 * y[kVy];
  e[kEBrake] = sums.brake_w;
  e[kEHeatRejected] = q_rad;
}

// Battery (docs/model.md §8): state of charge and the battery's energy integrals from the
// terminal power of the motors and the auxiliary load.
BatteryFlows battery_state(const VehicleModel& m, const WheelSums& sums, const double* y,
                           double* ydot) {
  const BatteryDef& b = m.def().battery;
  const StateLayout& layout = m.layout();
  BatteryFlows flows;
  flows.terminal_w = sums.motor_w + sums.loss_w + b.auxiliary_power_w;
  const double soc = y[layout.battery + kSoc];
  const BatteryPower bp = battery_power(b, flows.terminal_w, soc);
  flows.loss_w = bp.loss_w;
  double* bd = ydot + layout.battery;
  bd[kSoc] = battery_soc_rate_per_s(b, bp.internal_w);
  bd[kEBatteryLoss] = bp.loss_w;
  bd[kEAuxiliary] = b.auxiliary_power_w;
  bd[kEDischarged] = std::max(flows.terminal_w, 0.0);
  bd[kECharged] = std::max(-flows.terminal_w, 0.0);
  return flows;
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
  inverter_model_ = inverter_model_on(def_);
  uses_battery_voltage_ = def_.battery.present &&
                          def_.battery.loss_model == BatteryDef::LossModel::kInternalResistance &&
                          (inverter_model_ || (has_datasheet_envelope(def_.motor) &&
                                               def_.motor.ratings.data_voltage_v != 0.0));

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
    if (inverter_model_) {
      layout_.inverter = next;
      next += 2 * motors;
      cooling_.cap_inverter_coolant_jpk = def_.cooling.coolant_density_kgpm3 *
                                          def_.cooling.coolant_cp_jpkgk *
                                          def_.inverter.coolant_volume_l * 1e-3;
      cooling_.inverter_first = def_.inverter.coolant_order == InverterDef::Order::kBeforeMotor;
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
  if (layout_.inverter >= 0)
    for (int i = 0; i < 2 * layout_.n_motors; ++i) y[layout_.inverter + i] = t0;
  if (layout_.battery >= 0) y[layout_.battery + kSoc] = def_.battery.soc_initial;
  return y;
}

void VehicleModel::prepare_frame(const DriverInput& in, RoadGrid& road, const double* y,
                                 double frame_s, FrameInputs& fi) const {
  if (in.n_wheel_commands != 0 && in.n_wheel_commands != layout_.n_wheels)
    throw std::invalid_argument("per-wheel motor commands: found " +
                                std::to_string(in.n_wheel_commands) + "; allowed 0 or " +
                                std::to_string(layout_.n_wheels) + " (one per wheel)");
  fi.driver = in;
  fi.driver.motor_command = std::clamp(in.motor_command, -1.0, 1.0);
  fi.driver.brake = std::clamp(in.brake, 0.0, 1.0);
  if (in.n_wheel_commands != 0) {
    for (int i = 0; i < layout_.n_wheels; ++i)
      fi.driver.wheel_command[static_cast<std::size_t>(i)] =
          std::clamp(in.wheel_command[static_cast<std::size_t>(i)], -1.0, 1.0);
  }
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

// The right-hand side as named stages, each written once and in this order (the order of the
// floating-point operations is the order of the bytes of every run).
void VehicleModel::derivatives(const FrameInputs& fi, const double* y, double* ydot,
                               Outputs* out) const {
  const RoadPoint road_cg = fi.road->at(y[kDistance]);
  const double cos_a = 1.0 / std::sqrt(1.0 + road_cg.grade * road_cg.grade);
  const double sin_a = road_cg.grade * cos_a;
  // A banked road (§1): the weight's share normal to the road is m g cos α cos φ, and its
  // lateral share m g cos α sin φ pulls towards the lower (right, for φ > 0) side.
  const double bank = road_cg.bank_rad;
  const double cos_a_normal = bank != 0.0 ? cos_a * std::cos(bank) : cos_a;
  const double bank_ay_mps2 = bank != 0.0 ? kGravity_mps2 * cos_a * std::sin(bank) : 0.0;

  WheelWork w;
  tyre_forces(*this, fi, y, w);                                    // docs/model.md §3.1–§3.2
  const int lifted = normal_loads(*this, cos_a_normal, w);         // §1.1
  const double v_ratio = bus_voltage_ratio(y, fi.battery_sag_v);   // docs/motors.md "Voltage"
  const double v_dc = inverter_dc_voltage_v(y, fi.battery_sag_v);  // §4.3
  BatteryLimit limit;
  if (layout_.battery >= 0) battery_torque_limit(*this, fi, y, w, v_ratio, v_dc, limit);  // §8
  WheelSums sums;
  wheels_and_drive(*this, fi, y, w, limit, v_ratio, v_dc, sums, ydot, out);  // §2, §3.3–§3.4
  const BodyAcceleration body_acc = body_motion(*this, sums, sin_a, bank_ay_mps2, y, ydot);  // §1
  arc_length(fi, y, ydot);                                                                   // §1
  const double q_rad =
      layout_.thermal >= 0 ? cooling_loop(*this, fi, t_ambient_k_, w, y, ydot) : 0.0;  // §4
  energy_integrals(*this, sums, body_acc, sin_a, bank_ay_mps2, q_rad, y, ydot);        // §5
  BatteryFlows battery_flows;
  if (layout_.battery >= 0) battery_flows = battery_state(*this, sums, y, ydot);  // §8

  if (out) {
    out->q_rad_w = q_rad;
    out->ax_mps2 = body_acc.ax_mps2;
    out->ay_mps2 = body_acc.ay_mps2;
    out->grade = road_cg.grade;
    out->lifted_wheels = lifted;
    out->battery_power_w = battery_flows.terminal_w;
    out->battery_loss_w = battery_flows.loss_w;
    out->battery_torque_scale = limit.torque_scale;
  }
}

void VehicleModel::wheel_stiff_terms(const FrameInputs& fi, const double* y, const double* normal,
                                     double* wdot, double* diag) const {
  // The same formulae as derivatives()' stages tyre_forces and wheels_and_drive for the tyre's
  // longitudinal force and the rolling resistance, at the given loads.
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

double VehicleModel::drive_loss_w(const double* y, int motor, double torque_nm,
                                  double omega_motor_radps, double battery_sag_v) const {
  return drive_loss(*this, y, motor, torque_nm, omega_motor_radps,
                    inverter_dc_voltage_v(y, battery_sag_v))
      .total_w;
}

double VehicleModel::battery_sag_v(const double* y, double terminal_w) const {
  if (!uses_battery_voltage_) return 0.0;
  const double soc = y[layout_.battery + kSoc];
  const BatteryPower p = battery_power(def_.battery, terminal_w, soc);
  return def_.battery.internal_resistance_ohm * p.internal_w / battery_ocv_v(def_.battery, soc);
}

double VehicleModel::bus_voltage_v(const double* y, double battery_sag_v) const {
  if (layout_.battery < 0 || def_.battery.loss_model != BatteryDef::LossModel::kInternalResistance)
    return 0.0;
  return battery_ocv_v(def_.battery, y[layout_.battery + kSoc]) - battery_sag_v;
}

// The bus voltage over the data voltage of a datasheet motor's curves (docs/motors.md,
// "Voltage"): with an internal-resistance battery, its terminal voltage (open-circuit voltage at
// the state of charge less the frame's held sag) over data_voltage_v; 1 otherwise (no battery, a
// round-trip battery, which has no voltage, a datasheet that states no voltage, or a motor
// described by parameters).
double VehicleModel::bus_voltage_ratio(const double* y, double battery_sag_v) const {
  if (!has_datasheet_envelope(def_.motor) || def_.motor.ratings.data_voltage_v == 0.0) return 1.0;
  const double v = bus_voltage_v(y, battery_sag_v);
  return v == 0.0 ? 1.0 : v / def_.motor.ratings.data_voltage_v;
}

double VehicleModel::inverter_dc_voltage_v(const double* y, double battery_sag_v) const {
  const double v = bus_voltage_v(y, battery_sag_v);
  return v == 0.0 ? def_.inverter.dc_voltage_v : v;
}

double VehicleModel::motor_derate(const double* y, int motor) const {
  return iwdsim::core::motor_derate(*this, y, motor);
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
  if (layout_.inverter >= 0)
    for (int k = 0; k < nm; ++k)
      e += def_.inverter.capacity_jpk * y[layout_.inverter + k] +
           cooling_.cap_inverter_coolant_jpk * y[layout_.inverter + nm + k];
  return e;
}

}  // namespace iwdsim::core
