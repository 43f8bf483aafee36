// Streaming operating-mode analysis of the traction motors and their cooling loop: peaks, RMS,
// S2-style moving-window ratings, envelope regions, histogram, energy, radiator need
// (docs/report.md; docs/model.md §2, §4; docs/interface.md).
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "analysis/duty_verdict.hpp"
#include "core/vehicle_params.hpp"

namespace iwdsim::analysis {

/// One motor's state over a frame (values at the end of the frame, held over the frame).
struct MotorSample {
  double torque_nm = 0.0;     ///< shaft torque T [N·m], positive driving forward
  double speed_radps = 0.0;   ///< rotor speed ω_m [rad/s] (= i_g · wheel speed)
  double loss_w = 0.0;        ///< P_loss, heat passed to the coolant [W], >= 0
  double elec_power_w = 0.0;  ///< P_el = T ω + P_loss [W], negative when the motor generates
  double winding_c = std::numeric_limits<double>::quiet_NaN();  ///< winding [°C]; NaN: no model
  double derate_factor = 1.0;  ///< thermal derating of the torque limit, in [0, 1]; 1: none
};

/// What the batch runner hands the analyser once per simulation frame, at full rate
/// (independent of output.rate_hz). The sample stands for the interval (t_s − dt_s, t_s].
struct FrameSample {
  double t_s = 0.0;                 ///< simulated time at the end of the frame [s]
  double dt_s = 0.0;                ///< frame length [s], > 0 (the sample's time weight)
  double speed_mps = 0.0;           ///< vehicle speed over ground [m/s]
  double distance_m = 0.0;          ///< distance travelled since the start, at t_s [m]
  std::vector<MotorSample> motors;  ///< one per wheel, in Config::wheel_names order
  double t1_c = 0.0;                ///< coolant node 1 (pipe radiator → motors) [°C]
  std::vector<double> t2_c;         ///< coolant node 2i (motor outlet), one per motor [°C]
  double t3_c = 0.0;                ///< coolant node 3 (pipe motors → radiator) [°C]
  double t4_c = 0.0;                ///< coolant node 4 (radiator) [°C]
  double q_rad_w = 0.0;             ///< heat rejected by the radiator N_rad [W]
};

/// Analyser parameters. Build it with make_config() from the vehicle definition.
struct Config {
  core::MotorDef motor;  ///< envelope of eq. (2) (core::motor_torque_limit_nm)
  core::GearDef gear;    ///< reduction, for wheel-side figures in the summary
  std::vector<std::string>
      wheel_names;  ///< "1L", "1R", … ; the axle is the name less its side letter
  std::vector<double> windows_s{10.0, 30.0, 60.0, 600.0, 1800.0};  ///< moving windows [s], > 0
  double sustained_window_s = 1800.0;  ///< window of the sustained heat Q_sust [s]
  double at_limit_fraction = 0.98;     ///< "at the envelope limit": |T| >= this · limit(ω) [-]
  double idle_torque_fraction = 0.01;  ///< |T| below this · M_max counts as idle [-]
  double coolant_mdot_c_wpk = 0.0;  ///< ṁ·c of the whole loop [W/K], > 0 for the radiator need
  double ambient_c = 40.0;          ///< ambient air [°C]
  double target_outlet_c = 65.0;    ///< required maximum motor outlet temperature [°C]
  bool derating = false;            ///< the vehicle derates its torque with the winding temperature
  double settle_tolerance = 0.02;   ///< running average "settled" within ± this of the final [-]
  int hist_speed_bins = 40;         ///< histogram bins over |ω_m| ∈ [0, ω_max]
  int hist_torque_bins = 40;        ///< histogram bins over T ∈ [−M_max, M_max]
  int running_average_points = 2048;  ///< bounded history of the running average (>= 16)
  double winding_limit_c = 155.0;     ///< the duty verdict's winding limit [°C]
};

/// Config from a vehicle definition: motor, gear, cooling ṁ·c, names of the driven wheels
/// ("<axle number><L|R>", axles counted from the front).
Config make_config(const core::VehicleDef& vehicle, double ambient_c,
                   double target_outlet_c = 65.0);

/// Maximum over the run of one moving-window figure.
struct WindowFigure {
  double window_s = 0.0;  ///< window length [s]
  bool full = false;      ///< false: the run was shorter; the value is the whole-run figure
  double max_rms_torque_nm = 0.0;  ///< max over window positions of sqrt(mean T²) [N·m]
  double max_mean_loss_w = 0.0;    ///< max over window positions of mean P_loss [W]
  double t_end_rms_s = 0.0;        ///< window end where the RMS maximum occurred [s]
  double t_end_loss_s = 0.0;       ///< window end where the loss maximum occurred [s]
};

/// Time-weighted operating-point histogram over (|ω_m|, T·sign ω_m). Cell (i, j): speed bin i,
/// torque bin j; `seconds` is row-major [i * torque_bins + j]. Points outside the frame are
/// clamped into the edge cells (so the cells sum to the run time) and also counted in
/// out_of_frame_s.
struct Histogram {
  double speed_max_radps = 0.0;
  double torque_max_nm = 0.0;
  int speed_bins = 0;
  int torque_bins = 0;
  std::vector<double> seconds;
  double out_of_frame_s = 0.0;
};

/// Results for one unit: a motor, or an axle (sum of its motors' torque, power and loss).
struct UnitResults {
  std::string name;  ///< "1L" or "axle1"
  bool is_axle = false;
  double peak_torque_nm = 0.0;        ///< max |T| [N·m]
  double max_torque_nm = 0.0;         ///< max T (drive) [N·m]
  double min_torque_nm = 0.0;         ///< min T (braking) [N·m]
  double peak_power_w = 0.0;          ///< max T·ω (drive) [W]
  double peak_regen_power_w = 0.0;    ///< max −T·ω (regeneration) [W], >= 0
  double max_speed_radps = 0.0;       ///< max |ω_m| (axle: max of its motors) [rad/s]
  double peak_loss_w = 0.0;           ///< max P_loss [W]
  double rms_torque_nm = 0.0;         ///< sqrt(∫T² dt / T_run) [N·m]
  double mean_loss_w = 0.0;           ///< ∫P_loss dt / T_run [W]
  std::vector<WindowFigure> windows;  ///< one per Config::windows_s
  double sustained_loss_w = 0.0;      ///< max moving mean of P_loss over sustained_window_s [W]
  // Time shares of the run [-] (motors only; zero for axles). Partition: idle + ct + cp = 1.
  double share_idle = 0.0;             ///< |T| < idle_torque_fraction · M_max
  double share_constant_torque = 0.0;  ///< not idle, |ω_m| < corner speed N_max/M_max
  double share_constant_power = 0.0;   ///< not idle, |ω_m| >= corner speed
  double share_regen = 0.0;            ///< not idle, T·ω < 0 (overlaps ct/cp)
  double share_at_limit = 0.0;  ///< not idle, |T| >= at_limit_fraction · limit(|ω_m|) (overlaps)
  // Energy [J]
  double traction_j = 0.0;       ///< ∫ max(T ω, 0) dt
  double regen_j = 0.0;          ///< ∫ max(−T ω, 0) dt
  double loss_j = 0.0;           ///< ∫ P_loss dt
  double elec_drawn_j = 0.0;     ///< ∫ max(P_el, 0) dt
  double elec_returned_j = 0.0;  ///< ∫ max(−P_el, 0) dt
  // Thermal derating (docs/model.md §4.3; motors only): the cut of the torque limit is
  // (1 − f)·T_max(|ω_m|), f the sample's derate_factor.
  double derated_s = 0.0;          ///< time with f < 1 [s]
  double max_torque_cut_nm = 0.0;  ///< largest cut of the torque limit [N·m]
  double torque_cut_nms = 0.0;     ///< ∫ cut dt [N·m·s]
  Histogram histogram;             ///< motors only
};

/// Running average speed v̄(t) = s(t)/t (paper Figure 7), kept as a bounded history of buckets.
struct RunningAverage {
  std::vector<double> t_s;               ///< end time of each bucket [s]
  std::vector<double> s_m;               ///< distance at the bucket end [m]
  std::vector<double> avg_mps;           ///< v̄ at the bucket end [m/s]
  std::vector<double> min_mps, max_mps;  ///< extremes of v̄ inside the bucket [m/s]
  double final_mps = 0.0;                ///< v̄ at the end of the run [m/s]
  double tolerance = 0.0;                ///< relative band used for settling [-]
  /// Distance after which v̄ stayed within ± tolerance · final [m]; < 0 when it never did.
  double settled_distance_m = -1.0;
  bool settled = false;  ///< settled within the first 75 % of the distance
};

/// Cooling figures and the radiator requirement (derivation in docs/report.md).
struct CoolingResults {
  double max_t1_c = 0.0, max_t3_c = 0.0, max_t4_c = 0.0;
  std::vector<double> max_t2_c;       ///< per motor [°C]
  double max_motor_outlet_c = 0.0;    ///< max over motors of max T2i [°C]
  double heat_rejected_j = 0.0;       ///< ∫ N_rad dt [J]
  double mean_heat_rejected_w = 0.0;  ///< [W]
  double sustained_heat_w =
      0.0;  ///< Q_sust: max moving mean of Σ P_loss over sustained_window_s [W]
  bool sustained_window_full = false;   ///< false: run shorter than the window, Q_sust = run mean
  double sustained_motor_heat_w = 0.0;  ///< max over motors of their sustained loss [W]
  /// ε·C_min the radiator needs so that the hottest motor outlet stays at target_outlet_c with
  /// Q_sust [W/K]; < 0 when no radiator can (target below ambient plus the motor's own rise).
  double required_eps_cmin_wpk = 0.0;
  double run_eps_cmin_wpk = 0.0;  ///< ∫N_rad dt / ∫(T3 − T_amb) dt over T3 − T_amb > 1 K [W/K]
};

/// Everything the analysis produces.
struct Results {
  double duration_s = 0.0;
  double distance_m = 0.0;
  double max_speed_mps = 0.0;
  std::size_t frames = 0;
  std::vector<UnitResults> motors;
  std::vector<UnitResults> axles;
  Histogram histogram_all;  ///< sum over motors divided by their number (sums to the run time)
  RunningAverage running_average;
  CoolingResults cooling;
  double elec_net_j = 0.0;     ///< Σ motors ∫ P_el dt [J]
  double derated_any_s = 0.0;  ///< time during which at least one motor was derated [s]
  VerdictResults verdict;      ///< against the motor's ratings; inactive without ratings
};

/// Streaming analyser: memory is bounded by the longest window (one prefix-sum ring per
/// quantity), independent of run length. Not thread-safe; one per run. Copies are independent
/// (a session snapshot holds one).
class DutyAnalyzer {
 public:
  explicit DutyAnalyzer(const Config& config);
  ~DutyAnalyzer();
  DutyAnalyzer(const DutyAnalyzer& other);
  DutyAnalyzer& operator=(const DutyAnalyzer& other);

  /// Adds one frame. Throws std::invalid_argument on a wrong motor count, dt <= 0 or time going
  /// back.
  void add(const FrameSample& sample);
  /// The state the run starts from: a sample of the maxima (temperatures, speed) only, at no
  /// time weight. A run of no frame, or whose coolant only cools, reports what it started from.
  /// Without it and without frames the temperature maxima are NaN: no figure of an empty set.
  void add_initial(const FrameSample& sample);
  /// Results over all frames so far (callable any time; does not change the analyser).
  Results finish() const;
  const Config& config() const;
  /// Running average speed v̄ = s/t after the last frame (0 before the first) [m/s].
  double running_average_mps() const;
  /// Highest speed so far [m/s].
  double max_speed_mps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Envelope of eq. (2) sampled for plotting: pairs (|ω_m| [rad/s], limit [N·m]), n points.
std::vector<std::pair<double, double>> envelope_curve(const core::MotorDef& motor, int n = 200);

}  // namespace iwdsim::analysis
