// The duty verdict: the duty a run put on its motors held against the motor's datasheet ratings
// (peak curves, S1 continuous curve, short-time curves, winding limit), criterion by criterion,
// each meets / fails by a margin in per cent (docs/motors.md, "The duty verdict").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/prefix_ring.hpp"
#include "core/motor_ratings.hpp"

namespace iwdsim::analysis {

struct FrameSample;

/// True when `r` holds any curve (a datasheet motor): only then is there a verdict.
bool has_ratings(const core::MotorRatings& r);

/// A ratio of torque to rating where the curve rates no torque (above its last speed, or a
/// zero point) while torque is demanded: counted as this many times the rating [-].
inline constexpr double kUnratedRatio = 100.0;

/// Which criterion a VerdictCriterion is.
enum class CriterionKind {
  kPeakTorque,  ///< max over frames and motors of |T| / T_peak(ω)
  kPeakPower,   ///< max |T ω| / max_ω (T_peak(ω) ω), motoring and generating
  kContinuous,  ///< RMS over the run of T / T_S1(ω)
  kShortTime,   ///< max over moving windows of the curve's duration of RMS T / T_curve(ω)
  kWinding,     ///< peak winding temperature against the limit
  kDerating,    ///< time with any motor derated (derate_factor < 1)
};

/// One criterion's verdict and where its worst case happened.
struct VerdictCriterion {
  CriterionKind kind = CriterionKind::kPeakTorque;
  std::string key;     ///< summary.json name: peak_torque, s1_rms, peak_30s, s2_1800s, …
  bool judged = true;  ///< false: not judged (no winding model); `meets` and margin unused
  bool meets = false;
  double value = 0.0;  ///< ratio [-]; peak winding [°C]; time derated [s]
  double limit = 0.0;  ///< 1 for ratios; the winding limit [°C]; 0 s for derating
  /// How far the value is inside (> 0) or past (< 0) the limit [%]: ratios 100 (1 − value);
  /// winding 100 (limit − value) / (limit − ambient); derating −100 · time derated / run time.
  double margin_pct = 0.0;
  std::string motor;         ///< the motor of the worst case ("" when none)
  double t_s = 0.0;          ///< when: the frame end, or the worst window's end [s]
  double speed_radps = 0.0;  ///< operating point of the worst frame (peak criteria) [rad/s]
  double torque_nm = 0.0;    ///< its torque [N·m]
  double duration_s = 0.0;   ///< short-time: the curve's duration [s]
  bool full = true;          ///< short-time: false when the run was shorter than the window
  core::ShortTimeKind short_kind = core::ShortTimeKind::kPeakSeconds;  ///< short-time only
};

/// The verdict of a run; `active` only for a motor with ratings.
struct VerdictResults {
  bool active = false;
  bool meets = false;                      ///< every judged criterion meets
  std::vector<VerdictCriterion> criteria;  ///< peak, power, S1, short-time…, winding, derating
};

/// Streaming verdict, fed once per frame. Memory is bounded by the longest short-time curve's
/// duration; a frame allocates nothing (the ring takes one chunk per 1024 frames). Copyable.
class DutyVerdict {
 public:
  /// `names`: the motors, in frame order. `winding_limit_c`, `ambient_c` [°C].
  DutyVerdict(const core::MotorRatings& ratings, std::vector<std::string> names,
              double winding_limit_c, double ambient_c);
  /// Adds one frame of weight `dt_s` [s] ending at `f.t_s`.
  void add(const FrameSample& f, double dt_s);
  VerdictResults finish() const;

 private:
  struct Window {
    std::uint64_t start_row = 0;   ///< row m with t_m <= t_end − d < t_{m+1}
    std::uint64_t next_start = 0;  ///< first boundary row whose window has not ended yet
    bool ever_full = false;
    double max_mean = 0.0;  ///< largest window mean of x² over motors
    double t_at_max = 0.0;
    std::size_t motor_at_max = 0;
  };
  void add_peaks(const FrameSample& f);
  void add_windows(double t_s);

  core::MotorRatings r_;
  std::vector<std::string> names_;
  double winding_limit_c_, ambient_c_;
  double p_rated_motoring_w_ = 0.0, p_rated_generating_w_ = 0.0;
  bool started_ = false;
  double t0_ = 0.0, t_last_ = 0.0;
  VerdictCriterion peak_, power_;
  std::vector<double> s1_sum_;  ///< per motor ∫ (T/T_S1)² dt [s]
  detail::PrefixRing ring_{1};
  std::vector<double> prefix_;  ///< time, then per curve per motor ∫ (T/T_c)² dt
  std::vector<double> x2_;      ///< this frame's (T/T_c)², per curve per motor
  std::vector<Window> windows_;
  double winding_max_c_;
  std::size_t winding_motor_ = 0;
  double winding_t_s_ = 0.0;
  double derated_s_ = 0.0;
  double derated_first_t_s_ = 0.0;
};

}  // namespace iwdsim::analysis
