// A synthetic run directory for the report tests: point-mass 8x8 with the eq. (2) envelope,
// the losses of docs/model.md §2.3 and the coolant loop of §4, fed frame by frame to the
// DutyAnalyzer.
#include "synthetic_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "analysis/duty.hpp"
#include "core/motor.hpp"
#include "core/units.hpp"
#include "io/analysis_output.hpp"
#include "io/summary.hpp"

namespace iwdsim::testing {
namespace {

struct Harmonic {
  double w, phi;
};

/// A smooth random function of s: sum of harmonics (like docs/model.md §6.1, without its
/// statistics).
struct RandomFn {
  std::vector<Harmonic> h;
  double mean, amp;
  RandomFn(std::mt19937_64& rng, double mean_, double amp_, double wavelength_m)
      : mean(mean_), amp(amp_) {
    std::uniform_real_distribution<double> u(0.5, 1.5), ph(0.0, 2.0 * core::kPi);
    for (int i = 0; i < 8; ++i) h.push_back({2.0 * core::kPi / (wavelength_m * u(rng)), ph(rng)});
  }
  double operator()(double s) const {
    double x = 0;
    for (const auto& k : h) x += std::cos(k.w * s + k.phi);
    return mean + amp * x / std::sqrt(4.0);
  }
};

}  // namespace

void write_synthetic_run(const std::filesystem::path& dir, const SyntheticRunOptions& o) {
  std::filesystem::create_directories(dir);
  std::mt19937_64 rng(o.seed);
  const RandomFn kfn(rng, 0.0, 0.012, 300.0), mufn(rng, 0.58, 0.12, 400.0),
      ffn(rng, 0.05, 0.02, 500.0);
  const auto curvature = [&](double s) { return std::clamp(kfn(s), -1.0 / 30.0, 1.0 / 30.0); };
  const auto mu = [&](double s) { return std::clamp(mufn(s), 0.31, 0.85); };
  const auto fres = [&](double s) { return std::clamp(ffn(s), 0.015, 0.14); };

  // route.csv, 1 m spacing, plan view by integrating the heading
  {
    std::string txt = "s_m,curvature_per_m,grade,mu,f,x_m,y_m,z_m,heading_rad\n";
    double x = 0, y = 0, psi = 0;
    for (double s = 0; s <= o.length_m + 0.5; s += 1.0) {
      txt += fmt::format("{:.1f},{:.6g},0,{:.4f},{:.4f},{:.3f},{:.3f},0,{:.6f}\n", s, curvature(s),
                         mu(s), fres(s), x, y, psi);
      x += std::cos(psi);
      y += std::sin(psi);
      psi += curvature(s);
    }
    io::write_file_atomic(dir / "route.csv", txt);
  }

  // Vehicle (docs/model.md §9) and analyser
  core::VehicleDef v;
  v.axles.resize(4);
  v.cooling.initial_c = -1000.0;
  const double ambient = 40.0;
  analysis::Config cfg = analysis::make_config(v, ambient, 65.0);
  analysis::DutyAnalyzer an(cfg);
  const std::size_t n = cfg.wheel_names.size();
  const double r_w = v.tyre.rolling_radius_m, ig = v.gear.ratio, eta = v.gear.efficiency;
  const double m = v.mass_kg, g = core::kGravity_mps2;
  const auto& L = v.motor.loss;
  const double rc = v.cooling.coolant_density_kgpm3 * v.cooling.coolant_cp_jpkgk * 1e-3;  // J/(K·l)
  const double C = cfg.coolant_mdot_c_wpk, Ci = C / static_cast<double>(n);
  const double eps_cmin = 1500.0;  // W/K: a radiator a little short of the need at full load

  std::ofstream ts;
  const std::filesystem::path ts_tmp = dir / "timeseries.csv.tmp";
  if (o.output_rate_hz > 0) {
    ts.open(ts_tmp);
    ts << "t_s,s_m,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,speed_kmh,h,steer_wheel_rad";
    for (const auto& w : cfg.wheel_names)
      ts << fmt::format(
          ",omega_{0}_radps,motor_torque_{0}_nm,motor_speed_{0}_rpm,fz_{0}_n,fx_{0}_n,fy_{0}_n,"
          "slip_{0},motor_loss_{0}_w",
          w);
    ts << ",t1_c";
    for (const auto& w : cfg.wheel_names) ts << ",t2_" << w << "_c";
    ts << ",t3_c,t4_c,q_rad_w\n";
  }
  const long out_every =
      o.output_rate_hz > 0 ? std::max(1L, std::lround(1.0 / (o.output_rate_hz * o.frame_s))) : 0;

  double t = 0, s = 0, speed = 0, x = 0, y = 0, psi = 0, hctl = 0;
  double T1 = ambient, T3 = ambient, T4 = ambient;
  std::vector<double> T2(n, ambient);
  analysis::FrameSample f;
  f.motors.resize(n);
  f.t2_c.resize(n);
  std::vector<double> load_share(n);
  long frame = 0;
  std::string row;
  while (s < o.length_m) {
    const double dt = o.frame_s;
    // speed choice of an average driver: v_lim over a preview, PI-free first-order tracking
    double vlim = core::kmh_to_mps(60.0);
    for (double p = 0; p <= 60.0; p += 10.0) {
      const double k = std::fabs(curvature(s + p));
      const double vk = k > 1e-6 ? std::sqrt(0.55 * mu(s + p) * g / k) : 1e9;
      vlim = std::min(vlim, std::sqrt(vk * vk + 2.0 * 1.5 * p));
    }
    const double a_cmd = std::clamp(0.8 * (vlim - speed), -1.5, 1.2);
    const double resist = m * g * fres(s) + 0.5 * 1.2 * 6.0 * speed * speed;
    const double f_need = m * a_cmd + (speed > 0.1 ? resist : 0.0);
    const double w_m = ig * speed / r_w;
    const double lim = core::motor_torque_limit_nm(v.motor, w_m);
    // load transfer: rear axles take more in traction, front in braking; outer side in curves
    const double ax_frac = std::clamp(f_need / (m * g), -0.5, 0.5);
    const double lat = std::clamp(speed * speed * curvature(s) / g, -0.4, 0.4);
    double sum_share = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double axle = static_cast<double>(i / 2);  // 0 front … 3 rear
      const double side = (i % 2 == 0) ? 1.0 : -1.0;   // L, R
      load_share[i] = 1.0 + 0.25 * ax_frac * (axle - 1.5) - 0.5 * lat * side;
      sum_share += load_share[i];
    }
    double f_real = 0;
    double total_loss = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double fi = f_need * load_share[i] / sum_share;
      const double tq_wheel = fi * r_w;
      double tq = tq_wheel >= 0 ? tq_wheel / (ig * eta) : tq_wheel * eta / ig;
      tq = std::clamp(tq, -lim, lim);
      f_real += (tq >= 0 ? tq * ig * eta : tq * ig / eta) / r_w;
      const double wabs = std::fabs(w_m);
      const double loss = (std::fabs(tq) < 1e-9 && wabs < 1e-9)
                              ? 0.0
                              : L.k_c * tq * tq + L.k_i * std::pow(wabs, 1.5) +
                                    L.k_w * wabs * wabs * wabs + L.p0_w +
                                    L.k_p * std::fabs(tq * w_m);
      f.motors[i] = {tq, w_m, loss, tq * w_m + loss};
      total_loss += loss;
    }
    hctl = lim > 0 ? std::clamp(f_need * r_w / (8.0 * ig * eta * lim), -1.0, 1.0) : 0.0;
    const double acc = (f_real - (speed > 0.1 ? resist : 0.0)) / m;
    speed = std::max(0.0, speed + acc * dt);
    const double ds = speed * dt;
    s += ds;
    x += ds * std::cos(psi);
    y += ds * std::sin(psi);
    psi += ds * curvature(s);
    t += dt;
    // coolant loop, docs/model.md §4, explicit Euler in sub-steps of ≤ 0.05 s
    const int sub = std::max(1, static_cast<int>(std::ceil(dt / 0.05)));
    const double h = dt / sub;
    double nrad = 0;
    for (int k = 0; k < sub; ++k) {
      double mix = 0;
      for (std::size_t i = 0; i < n; ++i) {
        T2[i] += h * (Ci * (T1 - T2[i]) + f.motors[i].loss_w) / (rc * v.cooling.volume_motor_l);
        mix += Ci * T2[i];
      }
      nrad = eps_cmin * (T3 - ambient);
      const double d1 = C * (T4 - T1) / (rc * v.cooling.volume_pipe_41_l);
      const double d3 = (mix - C * T3) / (rc * v.cooling.volume_pipe_23_l);
      const double d4 = (C * (T3 - T4) - nrad) / (rc * v.cooling.volume_radiator_l);
      T1 += h * d1;
      T3 += h * d3;
      T4 += h * d4;
    }
    f.t_s = t;
    f.dt_s = dt;
    f.speed_mps = speed;
    f.distance_m = s;
    f.t1_c = T1;
    f.t3_c = T3;
    f.t4_c = T4;
    f.t2_c = T2;
    f.q_rad_w = nrad;
    an.add(f);
    (void)total_loss;
    if (out_every > 0 && frame % out_every == 0) {
      row = fmt::format("{:.3f},{:.3f},{:.3f},{:.3f},{:.5f},{:.4f},0,{:.5f},{:.4f},{:.4f},{:.4f}",
                        t, s, x, y, psi, speed, speed * curvature(s), core::mps_to_kmh(speed), hctl,
                        10.0 * std::atan(4.0 * curvature(s)));
      for (std::size_t i = 0; i < n; ++i) {
        const auto& ms = f.motors[i];
        const double fz = m * g / 8.0 * load_share[i] * 8.0 / sum_share;
        row += fmt::format(",{:.4f},{:.2f},{:.2f},{:.1f},{:.1f},{:.1f},{:.4f},{:.1f}",
                           ms.speed_radps / ig, ms.torque_nm, core::radps_to_rpm(ms.speed_radps),
                           fz, ms.torque_nm * ig / r_w, fz * 0.1 * lat, 0.02 * hctl, ms.loss_w);
      }
      row += fmt::format(",{:.3f}", T1);
      for (double T : T2) row += fmt::format(",{:.3f}", T);
      row += fmt::format(",{:.3f},{:.3f},{:.1f}\n", T3, T4, nrad);
      ts << row;
    }
    ++frame;
  }
  if (ts.is_open()) {
    ts.close();
    std::filesystem::rename(ts_tmp, dir / "timeseries.csv");
  } else {
    std::filesystem::remove(dir / "timeseries.csv");
  }

  const analysis::Results res = an.finish();
  sim::RunResult run;
  run.distance_m = s;
  run.duration_s = t;
  run.max_speed_mps = res.max_speed_mps;
  run.solver.steps = frame;
  run.solver.frames = frame;
  double traction = 0, regen = 0, loss = 0;
  for (const auto& u : res.motors) {
    traction += u.traction_j;
    regen += u.regen_j;
    loss += u.loss_j;
  }
  run.motors = {traction - regen, res.elec_net_j, regen, loss};
  run.heat = sim::HeatBalance{loss, 0.0, res.cooling.heat_rejected_j, 0.0};
  run.duty = res;
  run.duty_config = cfg;
  nlohmann::json summary = io::summary_json(run);
  summary["synthetic"] = "tests/report/synthetic_run.cpp: not a simulation of the vehicle model";
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  io::write_requirements_csv(dir / "requirements.csv", res, cfg);
}

}  // namespace iwdsim::testing
