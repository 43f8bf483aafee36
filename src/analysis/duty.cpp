// Streaming operating-mode analysis: exact moving-window integrals of piecewise-constant frame
// samples from prefix sums in a window-bounded ring, region shares, histogram (docs/report.md §1;
// docs/model.md §2, §4).
#include "analysis/duty.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "analysis/prefix_ring.hpp"
#include "core/motor.hpp"
#include "core/units.hpp"

namespace iwdsim::analysis {
namespace {

using detail::PrefixRing;

/// Per-window state: where its start falls in the ring, and the maxima found so far.
struct WindowState {
  double w_s = 0.0;
  std::uint64_t start_row = 0;  ///< row m with t_m <= t_end − W < t_{m+1}
  bool ever_full = false;
  std::vector<double> max_mean;  ///< per quantity
  std::vector<double> t_at_max;
};

struct Bucket {
  double t_s = 0.0, s_m = 0.0, avg = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  int frames = 0;
};

Histogram empty_histogram(const Config& c) {
  Histogram h;
  h.speed_max_radps = c.motor.max_speed_radps;
  h.torque_max_nm = c.motor.max_torque_nm;
  h.speed_bins = c.hist_speed_bins;
  h.torque_bins = c.hist_torque_bins;
  h.seconds.assign(static_cast<std::size_t>(c.hist_speed_bins * c.hist_torque_bins), 0.0);
  return h;
}

std::string axle_of(const std::string& wheel) {
  if (wheel.size() >= 2 && (wheel.back() == 'L' || wheel.back() == 'R'))
    return wheel.substr(0, wheel.size() - 1);
  return wheel;
}

}  // namespace

Config make_config(const core::VehicleDef& vehicle, double ambient_c, double target_outlet_c) {
  Config c;
  c.motor = vehicle.motor;
  c.gear = vehicle.gear;
  for (std::size_t a = 0; a < vehicle.axles.size(); ++a) {
    if (!vehicle.axles[a].driven) continue;
    c.wheel_names.push_back(std::to_string(a + 1) + "L");
    c.wheel_names.push_back(std::to_string(a + 1) + "R");
  }
  c.coolant_mdot_c_wpk = core::lpm_to_m3ps(vehicle.cooling.flow_lpm) *
                         vehicle.cooling.coolant_density_kgpm3 * vehicle.cooling.coolant_cp_jpkgk;
  c.ambient_c = ambient_c;
  c.target_outlet_c = target_outlet_c;
  c.winding_limit_c = vehicle.cooling.winding_limit_c;
  c.derating = vehicle.cooling.enabled && vehicle.cooling.winding_model && vehicle.cooling.derating;
  return c;
}

std::vector<std::pair<double, double>> envelope_curve(const core::MotorDef& motor, int n) {
  std::vector<std::pair<double, double>> out;
  const double corner = motor.max_power_w / motor.max_torque_nm;
  const double ramp_start = motor.max_speed_radps * (1.0 - motor.cutoff_ramp_fraction);
  std::vector<double> w;
  for (int i = 0; i < n; ++i) w.push_back(motor.max_speed_radps * i / (n - 1));
  w.push_back(corner);
  w.push_back(ramp_start);
  std::sort(w.begin(), w.end());
  for (double x : w) out.emplace_back(x, core::motor_torque_limit_nm(motor, x));
  return out;
}

struct DutyAnalyzer::Impl {
  Config cfg;
  std::size_t n_motors = 0;
  std::vector<std::string> axle_names;
  std::vector<std::size_t> axle_of_motor;
  std::size_t n_units = 0;  // motors then axles
  // Quantities in the ring: for each unit, T² and P_loss; then total loss. Column 0 is time.
  std::size_t n_q = 0;
  PrefixRing ring{1};
  std::vector<double> prefix;  // current prefix row (time + n_q integrals)
  std::vector<double> scratch_val;
  std::vector<double> axle_t, axle_p, axle_w, axle_l, axle_e;  // per-frame axle sums
  std::vector<WindowState> windows;  // windows_s, then (if new) the sustained window
  std::size_t sustained_idx = 0;
  bool started = false;
  bool sampled = false;  // a frame or the initial state was seen: the maxima are of a sample
  double t0 = 0.0, t_last = 0.0, distance = 0.0, max_speed = 0.0;
  double running_avg = 0.0;  // v̄ = s/t after the last frame [m/s]
  std::size_t frames = 0;
  std::vector<UnitResults> units;
  Histogram hist_all;
  double elec_net = 0.0;
  double derated_any = 0.0;
  CoolingResults cool;
  double run_q_over = 0.0, run_dt_over = 0.0;
  // Running average buckets
  std::vector<Bucket> buckets;
  Bucket open;
  int frames_per_bucket = 1;
  std::optional<DutyVerdict> verdict;  // a motor with ratings only (docs/motors.md)

  explicit Impl(const Config& c) : cfg(c) {
    if (cfg.wheel_names.empty()) throw std::invalid_argument("DutyAnalyzer: no wheel names");
    if (cfg.hist_speed_bins < 1 || cfg.hist_torque_bins < 1)
      throw std::invalid_argument("DutyAnalyzer: histogram needs at least one bin per axis");
    n_motors = cfg.wheel_names.size();
    for (const auto& w : cfg.wheel_names) {
      const std::string a = axle_of(w);
      auto it = std::find(axle_names.begin(), axle_names.end(), a);
      if (it == axle_names.end()) {
        axle_names.push_back(a);
        axle_of_motor.push_back(axle_names.size() - 1);
      } else {
        axle_of_motor.push_back(static_cast<std::size_t>(it - axle_names.begin()));
      }
    }
    n_units = n_motors + axle_names.size();
    n_q = 2 * n_units + 1;
    ring = PrefixRing(1 + n_q);
    prefix.assign(1 + n_q, 0.0);
    scratch_val.assign(n_q, 0.0);
    std::vector<double> ws = cfg.windows_s;
    for (double w : ws)
      if (!(w > 0.0)) throw std::invalid_argument("DutyAnalyzer: window lengths must be > 0");
    auto it = std::find(ws.begin(), ws.end(), cfg.sustained_window_s);
    sustained_idx = static_cast<std::size_t>(it - ws.begin());
    if (it == ws.end()) ws.push_back(cfg.sustained_window_s);
    for (double w : ws) {
      WindowState s;
      s.w_s = w;
      s.max_mean.assign(n_q, 0.0);
      s.t_at_max.assign(n_q, 0.0);
      windows.push_back(std::move(s));
    }
    for (std::size_t u = 0; u < n_units; ++u) {
      UnitResults r;
      r.is_axle = u >= n_motors;
      r.name = r.is_axle ? "axle" + axle_names[u - n_motors] : cfg.wheel_names[u];
      r.min_torque_nm = 0.0;
      if (!r.is_axle) r.histogram = empty_histogram(cfg);
      units.push_back(std::move(r));
    }
    hist_all = empty_histogram(cfg);
    cool.max_t2_c.assign(n_motors, -std::numeric_limits<double>::infinity());
    cool.max_t1_c = cool.max_t3_c = cool.max_t4_c = -std::numeric_limits<double>::infinity();
    const int cap = std::max(16, cfg.running_average_points);
    buckets.reserve(static_cast<std::size_t>(cap));
    if (has_ratings(cfg.motor.ratings))
      verdict.emplace(cfg.motor.ratings, cfg.wheel_names, cfg.winding_limit_c, cfg.ambient_c);
  }

  void add_to_histogram(Histogram& h, double w_abs, double t_signed, double dt,
                        bool& outside) const {
    const double fs = w_abs / h.speed_max_radps;
    const double ft = (t_signed + h.torque_max_nm) / (2.0 * h.torque_max_nm);
    outside = fs > 1.0 + 1e-9 || ft < -1e-9 || ft > 1.0 + 1e-9;
    const int i = std::clamp(static_cast<int>(std::floor(fs * h.speed_bins)), 0, h.speed_bins - 1);
    const int j =
        std::clamp(static_cast<int>(std::floor(ft * h.torque_bins)), 0, h.torque_bins - 1);
    h.seconds[static_cast<std::size_t>(i * h.torque_bins + j)] += dt;
    if (outside) h.out_of_frame_s += dt;
  }

  void unit_peaks(UnitResults& r, double torque, double power, double speed_abs, double loss,
                  double p_el, double dt) {
    r.peak_torque_nm = std::max(r.peak_torque_nm, std::fabs(torque));
    r.max_torque_nm = std::max(r.max_torque_nm, torque);
    r.min_torque_nm = std::min(r.min_torque_nm, torque);
    r.peak_power_w = std::max(r.peak_power_w, power);
    r.peak_regen_power_w = std::max(r.peak_regen_power_w, -power);
    r.max_speed_radps = std::max(r.max_speed_radps, speed_abs);
    r.peak_loss_w = std::max(r.peak_loss_w, loss);
    r.traction_j += std::max(power, 0.0) * dt;
    r.regen_j += std::max(-power, 0.0) * dt;
    r.loss_j += loss * dt;
    r.elec_drawn_j += std::max(p_el, 0.0) * dt;
    r.elec_returned_j += std::max(-p_el, 0.0) * dt;
  }

  void add_initial(const FrameSample& f) {
    if (f.motors.size() != n_motors)
      throw std::invalid_argument("DutyAnalyzer: initial sample has " +
                                  std::to_string(f.motors.size()) + " motors, config has " +
                                  std::to_string(n_motors));
    sampled = true;
    max_speed = std::max(max_speed, std::fabs(f.speed_mps));
    for (std::size_t m = 0; m < n_motors && m < f.t2_c.size(); ++m)
      cool.max_t2_c[m] = std::max(cool.max_t2_c[m], f.t2_c[m]);
    cool.max_t1_c = std::max(cool.max_t1_c, f.t1_c);
    cool.max_t3_c = std::max(cool.max_t3_c, f.t3_c);
    cool.max_t4_c = std::max(cool.max_t4_c, f.t4_c);
  }

  // One frame (docs/report.md §1), in stages: the clock, the motors and axles, the cooling loop,
  // the moving windows and the running average.
  void add(const FrameSample& f) {
    const double dt = advance_clock(f);
    add_units(f, dt);
    add_cooling(f, dt);
    add_windows(f, dt);
    add_running_average(f);
    if (verdict) verdict->add(f, dt);
  }

  // Checks the frame against the last and advances the timeline; returns the frame's weight,
  // the time since the last frame [s].
  double advance_clock(const FrameSample& f) {
    if (f.motors.size() != n_motors)
      throw std::invalid_argument("DutyAnalyzer: frame has " + std::to_string(f.motors.size()) +
                                  " motors, config has " + std::to_string(n_motors));
    if (!(f.dt_s > 0.0)) throw std::invalid_argument("DutyAnalyzer: dt_s must be > 0");
    sampled = true;
    if (!started) {
      started = true;
      t0 = f.t_s - f.dt_s;
      t_last = t0;
      prefix[0] = t0;
      ring.push(prefix);
    }
    if (f.t_s < t_last + 0.5 * f.dt_s)
      throw std::invalid_argument("DutyAnalyzer: time must advance by dt_s each frame");
    // Trust t_s for the timeline and dt_s as the weight: they agree within half a frame.
    const double dt = f.t_s - t_last;
    t_last = f.t_s;
    ++frames;
    distance = f.distance_m;
    max_speed = std::max(max_speed, std::fabs(f.speed_mps));
    return dt;
  }

  // Peaks and RMS, regions of the envelope, the operating-point histogram and energy of every
  // motor and axle (docs/report.md §1, "Peaks and RMS" to "Energy"), and the frame's integrands
  // of the moving windows (scratch_val).
  void add_units(const FrameSample& f, double dt) {
    const double corner = cfg.motor.max_power_w / cfg.motor.max_torque_nm;
    const double idle_nm = cfg.idle_torque_fraction * cfg.motor.max_torque_nm;
    std::fill(scratch_val.begin(), scratch_val.end(), 0.0);
    for (auto* v : {&axle_t, &axle_p, &axle_w, &axle_l, &axle_e}) v->assign(axle_names.size(), 0.0);
    double total_loss = 0.0;
    bool derated = false;
    for (std::size_t m = 0; m < n_motors; ++m) {
      const MotorSample& s = f.motors[m];
      const double power = s.torque_nm * s.speed_radps;
      const double w_abs = std::fabs(s.speed_radps);
      UnitResults& r = units[m];
      unit_peaks(r, s.torque_nm, power, w_abs, s.loss_w, s.elec_power_w, dt);
      elec_net += s.elec_power_w * dt;
      const double t_abs = std::fabs(s.torque_nm);
      if (t_abs < idle_nm) {
        r.share_idle += dt;
      } else {
        (w_abs < corner ? r.share_constant_torque : r.share_constant_power) += dt;
        if (power < 0.0) r.share_regen += dt;
        const double limit = core::motor_torque_limit_nm(cfg.motor, w_abs);
        if (t_abs >= cfg.at_limit_fraction * limit) r.share_at_limit += dt;
      }
      const double t_signed = s.speed_radps < 0.0 ? -s.torque_nm : s.torque_nm;
      bool outside = false;
      add_to_histogram(r.histogram, w_abs, t_signed, dt, outside);
      add_to_histogram(hist_all, w_abs, t_signed, dt / static_cast<double>(n_motors), outside);
      scratch_val[2 * m] = s.torque_nm * s.torque_nm;
      scratch_val[2 * m + 1] = s.loss_w;
      const std::size_t a = axle_of_motor[m];
      axle_t[a] += s.torque_nm;
      axle_p[a] += power;
      axle_w[a] = std::max(axle_w[a], w_abs);
      axle_l[a] += s.loss_w;
      axle_e[a] += s.elec_power_w;
      total_loss += s.loss_w;
      if (s.derate_factor < 1.0) {  // docs/model.md §4.3
        const double cut = (1.0 - s.derate_factor) * core::motor_torque_limit_nm(cfg.motor, w_abs);
        r.derated_s += dt;
        r.max_torque_cut_nm = std::max(r.max_torque_cut_nm, cut);
        r.torque_cut_nms += cut * dt;
        derated = true;
      }
      if (m < f.t2_c.size()) cool.max_t2_c[m] = std::max(cool.max_t2_c[m], f.t2_c[m]);
    }
    for (std::size_t a = 0; a < axle_names.size(); ++a) {
      const std::size_t u = n_motors + a;
      unit_peaks(units[u], axle_t[a], axle_p[a], axle_w[a], axle_l[a], axle_e[a], dt);
      scratch_val[2 * u] = axle_t[a] * axle_t[a];
      scratch_val[2 * u + 1] = axle_l[a];
    }
    scratch_val[2 * n_units] = total_loss;
    if (derated) derated_any += dt;
  }

  // Cooling and the radiator requirement (docs/report.md §1): maxima, heat rejected, and the
  // heat and temperature excess of the run's own radiator.
  void add_cooling(const FrameSample& f, double dt) {
    cool.max_t1_c = std::max(cool.max_t1_c, f.t1_c);
    cool.max_t3_c = std::max(cool.max_t3_c, f.t3_c);
    cool.max_t4_c = std::max(cool.max_t4_c, f.t4_c);
    cool.heat_rejected_j += f.q_rad_w * dt;
    if (f.t3_c - cfg.ambient_c > 1.0) {
      run_q_over += f.q_rad_w * dt;
      run_dt_over += (f.t3_c - cfg.ambient_c) * dt;
    }
  }

  // Prefix sums and moving windows (docs/report.md §1, "Moving windows"): the largest mean of
  // every integrand over every window length ending at this frame.
  void add_windows(const FrameSample& f, double dt) {
    prefix[0] = f.t_s;
    for (std::size_t q = 0; q < n_q; ++q) prefix[1 + q] += scratch_val[q] * dt;
    ring.push(prefix);
    const std::uint64_t k = ring.end() - 1;
    const double* pk = ring.row(k);
    std::uint64_t oldest_needed = k;
    for (WindowState& w : windows) {
      const double a = f.t_s - w.w_s;
      if (a >= t0 - 1e-9 * w.w_s) {
        while (w.start_row + 1 < k && ring.row(w.start_row + 1)[0] <= a) ++w.start_row;
        const double* pm = ring.row(w.start_row);
        const double* pn = ring.row(w.start_row + 1);
        const double frac = std::max(0.0, a - pm[0]) / (pn[0] - pm[0]);
        if (!w.ever_full) {
          w.ever_full = true;
          std::fill(w.max_mean.begin(), w.max_mean.end(), -std::numeric_limits<double>::infinity());
        }
        for (std::size_t q = 0; q < n_q; ++q) {
          const double integral = pk[1 + q] - pm[1 + q] - frac * (pn[1 + q] - pm[1 + q]);
          const double mean = integral / w.w_s;
          if (mean > w.max_mean[q]) {
            w.max_mean[q] = mean;
            w.t_at_max[q] = f.t_s;
          }
        }
      }
      oldest_needed = std::min(oldest_needed, w.start_row);
    }
    while (ring.first() < oldest_needed) ring.pop_front();
  }

  // Running average speed v̄ = s / t (docs/report.md §1, paper Figure 7), kept as at most
  // running_average_points buckets by merging pairs.
  void add_running_average(const FrameSample& f) {
    const double elapsed = f.t_s - t0;
    const double avg = elapsed > 0.0 ? f.distance_m / elapsed : 0.0;
    running_avg = avg;
    open.t_s = f.t_s;
    open.s_m = f.distance_m;
    open.avg = avg;
    open.lo = std::min(open.lo, avg);
    open.hi = std::max(open.hi, avg);
    if (++open.frames >= frames_per_bucket) {
      buckets.push_back(open);
      open = Bucket{};
      if (static_cast<int>(buckets.size()) >= std::max(16, cfg.running_average_points)) {
        std::vector<Bucket> merged;
        for (std::size_t i = 0; i + 1 < buckets.size(); i += 2) {
          Bucket b = buckets[i + 1];
          b.lo = std::min(buckets[i].lo, buckets[i + 1].lo);
          b.hi = std::max(buckets[i].hi, buckets[i + 1].hi);
          b.frames = buckets[i].frames + buckets[i + 1].frames;
          merged.push_back(b);
        }
        buckets.swap(merged);
        frames_per_bucket *= 2;
      }
    }
  }

  Results finish() const {
    Results res;
    res.duration_s = t_last - t0;
    res.distance_m = distance;
    res.max_speed_mps = max_speed;
    res.frames = frames;
    res.elec_net_j = elec_net;
    res.derated_any_s = derated_any;
    const double T = res.duration_s;
    const double* pk = started ? ring.row(ring.end() - 1) : nullptr;
    std::vector<UnitResults> out = units;
    for (std::size_t u = 0; u < n_units; ++u) {
      UnitResults& r = out[u];
      const double sum_t2 = pk ? pk[1 + 2 * u] : 0.0;
      const double sum_loss = pk ? pk[2 + 2 * u] : 0.0;
      r.rms_torque_nm = T > 0.0 ? std::sqrt(sum_t2 / T) : 0.0;
      r.mean_loss_w = T > 0.0 ? sum_loss / T : 0.0;
      for (std::size_t wi = 0; wi < windows.size(); ++wi) {
        const WindowState& w = windows[wi];
        WindowFigure fig;
        fig.window_s = w.w_s;
        fig.full = w.ever_full;
        if (w.ever_full) {
          fig.max_rms_torque_nm = std::sqrt(std::max(0.0, w.max_mean[2 * u]));
          fig.max_mean_loss_w = w.max_mean[2 * u + 1];
          fig.t_end_rms_s = w.t_at_max[2 * u];
          fig.t_end_loss_s = w.t_at_max[2 * u + 1];
        } else {
          fig.max_rms_torque_nm = r.rms_torque_nm;
          fig.max_mean_loss_w = r.mean_loss_w;
          fig.t_end_rms_s = fig.t_end_loss_s = t_last;
        }
        if (wi == sustained_idx) r.sustained_loss_w = fig.max_mean_loss_w;
        if (wi < cfg.windows_s.size()) r.windows.push_back(fig);
      }
      if (T > 0.0) {
        r.share_idle /= T;
        r.share_constant_torque /= T;
        r.share_constant_power /= T;
        r.share_regen /= T;
        r.share_at_limit /= T;
      }
    }
    res.motors.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n_motors));
    res.axles.assign(out.begin() + static_cast<std::ptrdiff_t>(n_motors), out.end());
    res.histogram_all = hist_all;

    // Cooling and the radiator requirement (steady state of docs/model.md §4, docs/report.md)
    CoolingResults c = cool;
    if (!sampled) {  // no sample at all: no maximum (not the ambient, not −∞ or 0 K)
      c.max_t1_c = c.max_t3_c = c.max_t4_c = std::nan("");
      std::fill(c.max_t2_c.begin(), c.max_t2_c.end(), std::nan(""));
    }
    c.max_motor_outlet_c =
        sampled ? *std::max_element(c.max_t2_c.begin(), c.max_t2_c.end()) : std::nan("");
    c.mean_heat_rejected_w = T > 0.0 ? c.heat_rejected_j / T : 0.0;
    const WindowState& sw = windows[sustained_idx];
    c.sustained_window_full = sw.ever_full;
    const double total_loss_integral = pk ? pk[1 + 2 * n_units] : 0.0;
    c.sustained_heat_w =
        sw.ever_full ? sw.max_mean[2 * n_units] : (T > 0.0 ? total_loss_integral / T : 0.0);
    for (std::size_t m = 0; m < n_motors; ++m)
      c.sustained_motor_heat_w = std::max(c.sustained_motor_heat_w, out[m].sustained_loss_w);
    c.required_eps_cmin_wpk = required_eps_cmin(c.sustained_heat_w, c.sustained_motor_heat_w);
    c.run_eps_cmin_wpk = run_dt_over > 0.0 ? run_q_over / run_dt_over : 0.0;
    res.cooling = c;

    // Running average
    RunningAverage ra;
    std::vector<Bucket> bs = buckets;
    if (open.frames > 0) bs.push_back(open);
    for (const Bucket& b : bs) {
      ra.t_s.push_back(b.t_s);
      ra.s_m.push_back(b.s_m);
      ra.avg_mps.push_back(b.avg);
      ra.min_mps.push_back(b.lo);
      ra.max_mps.push_back(b.hi);
    }
    ra.final_mps = T > 0.0 ? distance / T : 0.0;
    ra.tolerance = cfg.settle_tolerance;
    const double lo = ra.final_mps * (1.0 - cfg.settle_tolerance);
    const double hi = ra.final_mps * (1.0 + cfg.settle_tolerance);
    std::ptrdiff_t last_out = -1;
    for (std::size_t i = 0; i < bs.size(); ++i)
      if (bs[i].lo < lo || bs[i].hi > hi) last_out = static_cast<std::ptrdiff_t>(i);
    if (bs.empty() || last_out == static_cast<std::ptrdiff_t>(bs.size()) - 1) {
      ra.settled_distance_m = -1.0;
    } else {
      ra.settled_distance_m = last_out < 0 ? 0.0 : bs[static_cast<std::size_t>(last_out)].s_m;
    }
    ra.settled = ra.settled_distance_m >= 0.0 && ra.settled_distance_m <= 0.75 * distance;
    res.running_average = std::move(ra);
    if (verdict) res.verdict = verdict->finish();
    return res;
  }

  /// ε·C_min so that the hottest motor outlet sits at the target with total heat Q and the
  /// hottest motor's heat q_i (steady state of docs/model.md §4):
  /// T2i = T_amb + Q/E − Q/C + q_i/(C/n).
  double required_eps_cmin(double q_total, double q_motor) const {
    const double C = cfg.coolant_mdot_c_wpk;
    if (q_total <= 0.0) return 0.0;
    if (!(C > 0.0)) return -1.0;
    const double n = static_cast<double>(n_motors);
    const double room = cfg.target_outlet_c - cfg.ambient_c + q_total / C - n * q_motor / C;
    return room > 0.0 ? q_total / room : -1.0;
  }
};

DutyAnalyzer::DutyAnalyzer(const Config& config) : impl_(std::make_unique<Impl>(config)) {}
DutyAnalyzer::~DutyAnalyzer() = default;
DutyAnalyzer::DutyAnalyzer(const DutyAnalyzer& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
DutyAnalyzer& DutyAnalyzer::operator=(const DutyAnalyzer& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
double DutyAnalyzer::running_average_mps() const {
  return impl_->running_avg;
}
double DutyAnalyzer::max_speed_mps() const {
  return impl_->max_speed;
}
void DutyAnalyzer::add(const FrameSample& sample) {
  impl_->add(sample);
}
void DutyAnalyzer::add_initial(const FrameSample& sample) {
  impl_->add_initial(sample);
}
Results DutyAnalyzer::finish() const {
  return impl_->finish();
}
const Config& DutyAnalyzer::config() const {
  return impl_->cfg;
}

}  // namespace iwdsim::analysis
