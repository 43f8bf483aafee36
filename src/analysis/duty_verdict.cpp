// The duty verdict (docs/motors.md, "The duty verdict"): per frame, each motor's torque relative
// to the peak, S1 and short-time curves at the speed it ran; exact moving windows of the
// piecewise-constant samples from prefix sums, as the duty analysis's (docs/report.md §1).
#include "analysis/duty_verdict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "analysis/duty.hpp"

namespace iwdsim::analysis {
namespace {

/// |T| / T_rated, 0 for no torque, kUnratedRatio where the curve rates none [-].
double ratio_of(double torque_abs_nm, double rated_nm) {
  if (torque_abs_nm == 0.0) return 0.0;
  if (!(rated_nm > 0.0)) return kUnratedRatio;
  return std::min(torque_abs_nm / rated_nm, kUnratedRatio);
}

/// max over ω of T(ω) ω of a piecewise-linear curve [W]: at a point, or inside a segment of
/// falling torque where d(Tω)/dω = 0.
double max_power_w(const core::TorqueCurve& c) {
  double best = 0.0;
  const auto& w = c.speed_radps;
  const auto& t = c.torque_nm;
  for (std::size_t i = 0; i < w.size(); ++i) best = std::max(best, w[i] * t[i]);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double s = (t[i + 1] - t[i]) / (w[i + 1] - w[i]);
    if (!(s < 0.0)) continue;
    const double ws = (s * w[i] - t[i]) / (2.0 * s);
    if (ws > w[i] && ws < w[i + 1]) best = std::max(best, ws * (t[i] + s * (ws - w[i])));
  }
  return best;
}

std::string short_key(const core::ShortTimeCurve& c) {
  char n[32];
  std::snprintf(n, sizeof n, "%g", c.duration_s);
  return std::string(c.kind == core::ShortTimeKind::kS2 ? "s2_" : "peak_") + n + "s";
}

/// meets / margin of a ratio criterion (limit 1).
void judge_ratio(VerdictCriterion& c) {
  c.limit = 1.0;
  c.meets = c.value <= 1.0;
  c.margin_pct = 100.0 * (1.0 - c.value);
}

}  // namespace

bool has_ratings(const core::MotorRatings& r) {
  return !r.peak_motoring.empty() || !r.peak_generating.empty() || !r.continuous.empty() ||
         !r.short_time.empty();
}

DutyVerdict::DutyVerdict(const core::MotorRatings& ratings, std::vector<std::string> names,
                         double winding_limit_c, double ambient_c)
    : r_(ratings),
      names_(std::move(names)),
      winding_limit_c_(winding_limit_c),
      ambient_c_(ambient_c),
      winding_max_c_(-std::numeric_limits<double>::infinity()) {
  p_rated_motoring_w_ = max_power_w(r_.peak_motoring);
  p_rated_generating_w_ =
      max_power_w(r_.peak_generating.empty() ? r_.peak_motoring : r_.peak_generating);
  peak_.kind = CriterionKind::kPeakTorque;
  peak_.key = "peak_torque";
  power_.kind = CriterionKind::kPeakPower;
  power_.key = "peak_power";
  s1_sum_.assign(names_.size(), 0.0);
  const std::size_t cols = r_.short_time.size() * names_.size();
  ring_ = detail::PrefixRing(1 + cols);
  prefix_.assign(1 + cols, 0.0);
  x2_.assign(cols, 0.0);
  windows_.assign(r_.short_time.size(), Window{});
}

void DutyVerdict::add(const FrameSample& f, double dt_s) {
  if (!started_) {
    started_ = true;
    t0_ = f.t_s - dt_s;
    prefix_[0] = t0_;
    ring_.push(prefix_);
  }
  t_last_ = f.t_s;
  add_peaks(f);
  bool derated = false;
  for (std::size_t m = 0; m < names_.size(); ++m) {
    const MotorSample& s = f.motors[m];
    const double t_abs = std::fabs(s.torque_nm);
    if (!r_.continuous.empty()) {
      const double x = ratio_of(t_abs, core::curve_torque_nm(r_.continuous, s.speed_radps));
      s1_sum_[m] += x * x * dt_s;
    }
    for (std::size_t c = 0; c < r_.short_time.size(); ++c) {
      const double x =
          ratio_of(t_abs, core::curve_torque_nm(r_.short_time[c].curve, s.speed_radps));
      x2_[c * names_.size() + m] = x * x;
    }
    if (std::isfinite(s.winding_c) && s.winding_c > winding_max_c_) {
      winding_max_c_ = s.winding_c;
      winding_motor_ = m;
      winding_t_s_ = f.t_s;
    }
    derated = derated || s.derate_factor < 1.0;
  }
  if (derated) {
    if (derated_s_ == 0.0) derated_first_t_s_ = f.t_s;
    derated_s_ += dt_s;
  }
  if (!windows_.empty()) {
    prefix_[0] = f.t_s;
    for (std::size_t q = 0; q < x2_.size(); ++q) prefix_[1 + q] += x2_[q] * dt_s;
    add_windows(f.t_s);
  }
}

// Peak torque against the peak curve of the quadrant (generating: T ω < 0) at the speed it ran,
// and peak power against the curve's largest power.
void DutyVerdict::add_peaks(const FrameSample& f) {
  if (r_.peak_motoring.empty()) return;
  for (std::size_t m = 0; m < names_.size(); ++m) {
    const MotorSample& s = f.motors[m];
    const double p = s.torque_nm * s.speed_radps;
    const bool generating = p < 0.0;
    const core::TorqueCurve& c =
        generating && !r_.peak_generating.empty() ? r_.peak_generating : r_.peak_motoring;
    const double x = ratio_of(std::fabs(s.torque_nm), core::curve_torque_nm(c, s.speed_radps));
    const double rated_p = generating ? p_rated_generating_w_ : p_rated_motoring_w_;
    const double xp = ratio_of(std::fabs(p), rated_p);
    for (auto [crit, v] : {std::pair{&peak_, x}, std::pair{&power_, xp}}) {
      if (v <= crit->value && !crit->motor.empty()) continue;
      crit->value = v;
      crit->motor = names_[m];
      crit->t_s = f.t_s;
      crit->speed_radps = s.speed_radps;
      crit->torque_nm = s.torque_nm;
    }
  }
}

// The largest mean of (T/T_c)² over each curve's duration d, exactly: the mean over [a, a + d]
// of a piecewise-constant sample is piecewise linear in a, its breaks where a or a + d meets a
// frame boundary; so every window ending at this frame's end and every window starting at a
// frame boundary and ending inside this frame is a candidate.
void DutyVerdict::add_windows(double t_s) {
  ring_.push(prefix_);
  const std::uint64_t k = ring_.end() - 1;
  const double* pk = ring_.row(k);
  const double* pk1 = ring_.row(k - 1);
  std::uint64_t oldest_needed = k;
  const std::size_t n = names_.size();
  for (std::size_t c = 0; c < windows_.size(); ++c) {
    Window& w = windows_[c];
    const double d = r_.short_time[c].duration_s;
    const auto consider = [&](std::size_t m, double integral, double t_end) {
      const double mean = integral / d;
      if (!w.ever_full || mean > w.max_mean) {
        w.ever_full = true;
        w.max_mean = mean;
        w.t_at_max = t_end;
        w.motor_at_max = m;
      }
    };
    const double slack = 1e-9 * d;
    const double a = t_s - d;
    if (a >= t0_ - slack) {  // the window ending at t_s
      while (w.start_row + 1 < k && ring_.row(w.start_row + 1)[0] <= a) ++w.start_row;
      const double* pm = ring_.row(w.start_row);
      const double* pn = ring_.row(w.start_row + 1);
      const double frac = std::max(0.0, a - pm[0]) / (pn[0] - pm[0]);
      for (std::size_t m = 0; m < n; ++m) {
        const std::size_t q = 1 + c * n + m;
        consider(m, pk[q] - pm[q] - frac * (pn[q] - pm[q]), t_s);
      }
    }
    // Windows starting at a frame boundary t_j and ending inside this frame.
    while (w.next_start < k && ring_.row(w.next_start)[0] + d <= t_s + slack) {
      const double* pj = ring_.row(w.next_start);
      const double e = std::min(pj[0] + d, t_s);
      const double frac = (e - pk1[0]) / (pk[0] - pk1[0]);
      if (frac > 0.0)
        for (std::size_t m = 0; m < n; ++m) {
          const std::size_t q = 1 + c * n + m;
          consider(m, pk1[q] + frac * (pk[q] - pk1[q]) - pj[q], e);
        }
      ++w.next_start;
    }
    oldest_needed = std::min({oldest_needed, w.start_row, w.next_start});
  }
  while (ring_.first() < oldest_needed) ring_.pop_front();
}

VerdictResults DutyVerdict::finish() const {
  VerdictResults v;
  v.active = true;
  const double run_s = t_last_ - t0_;
  if (!r_.peak_motoring.empty()) {
    for (VerdictCriterion c : {peak_, power_}) {
      judge_ratio(c);
      v.criteria.push_back(c);
    }
  }
  if (!r_.continuous.empty()) {
    VerdictCriterion c;
    c.kind = CriterionKind::kContinuous;
    c.key = "s1_rms";
    c.t_s = t_last_;
    for (std::size_t m = 0; m < names_.size(); ++m) {
      const double rms = run_s > 0.0 ? std::sqrt(s1_sum_[m] / run_s) : 0.0;
      if (m == 0 || rms > c.value) {
        c.value = rms;
        c.motor = names_[m];
      }
    }
    judge_ratio(c);
    v.criteria.push_back(c);
  }
  const double* pk = started_ ? ring_.row(ring_.end() - 1) : nullptr;
  for (std::size_t i = 0; i < r_.short_time.size(); ++i) {
    const Window& w = windows_[i];
    VerdictCriterion c;
    c.kind = CriterionKind::kShortTime;
    c.key = short_key(r_.short_time[i]);
    c.short_kind = r_.short_time[i].kind;
    c.duration_s = r_.short_time[i].duration_s;
    c.full = w.ever_full;
    if (w.ever_full) {
      c.value = std::sqrt(std::max(0.0, w.max_mean));
      c.t_s = w.t_at_max;
      c.motor = names_[w.motor_at_max];
    } else {  // the run was shorter than the window: the whole-run RMS
      c.t_s = t_last_;
      for (std::size_t m = 0; m < names_.size(); ++m) {
        const double sum = pk ? pk[1 + i * names_.size() + m] : 0.0;  // from 0 at the start
        const double rms = run_s > 0.0 ? std::sqrt(std::max(0.0, sum / run_s)) : 0.0;
        if (m == 0 || rms > c.value) {
          c.value = rms;
          c.motor = names_[m];
        }
      }
    }
    judge_ratio(c);
    v.criteria.push_back(c);
  }
  const bool thermal = std::isfinite(winding_max_c_) || derated_s_ > 0.0;
  VerdictCriterion wc;
  wc.kind = CriterionKind::kWinding;
  wc.key = "winding_temperature";
  wc.limit = winding_limit_c_;
  wc.judged = std::isfinite(winding_max_c_);
  if (wc.judged) {
    wc.value = winding_max_c_;
    wc.meets = winding_max_c_ <= winding_limit_c_;
    const double room = winding_limit_c_ - ambient_c_;
    wc.margin_pct = room > 0.0 ? 100.0 * (winding_limit_c_ - winding_max_c_) / room : 0.0;
    wc.motor = names_[winding_motor_];
    wc.t_s = winding_t_s_;
  }
  v.criteria.push_back(wc);
  VerdictCriterion dc;
  dc.kind = CriterionKind::kDerating;
  dc.key = "derating";
  dc.judged = thermal;
  if (thermal) {
    dc.value = derated_s_;
    dc.meets = derated_s_ == 0.0;
    dc.margin_pct = run_s > 0.0 && derated_s_ > 0.0 ? -100.0 * derated_s_ / run_s : 0.0;
    dc.t_s = derated_first_t_s_;
  }
  v.criteria.push_back(dc);
  v.meets = std::all_of(v.criteria.begin(), v.criteria.end(),
                        [](const VerdictCriterion& c) { return !c.judged || c.meets; });
  return v;
}

}  // namespace iwdsim::analysis
