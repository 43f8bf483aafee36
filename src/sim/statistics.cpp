// Running statistics of a run (docs/report.md §1).
#include "sim/statistics.hpp"

#include <algorithm>

#include "core/units.hpp"

namespace iwdsim::sim {

#include <cmath>

namespace {

// The analysis's view of the temperatures and the speed of state `y`.
void fill_state(const iwdsim::core::StateView& y, iwdsim::analysis::FrameSample& s) {
  s.speed_mps = y.speed_mps();
  s.distance_m = y.distance_m();
  if (!y.has_cooling()) return;
  s.t1_c = iwdsim::core::k_to_c(y.pipe_to_motors_k());
  for (int k = 0; k < y.n_motors(); ++k)
    s.t2_c[static_cast<std::size_t>(k)] = iwdsim::core::k_to_c(y.motor_outlet_k(k));
  s.t3_c = iwdsim::core::k_to_c(y.pipe_to_radiator_k());
  s.t4_c = iwdsim::core::k_to_c(y.radiator_k());
}

}  // namespace

RunStatistics::RunStatistics(const core::VehicleModel& model, const analysis::Config& config,
                             const core::StateView& initial, RoadEdges edges)
    : duty_(config), edges_(edges) {
  const int n_motors = model.layout().n_motors;
  sample_.motors.resize(static_cast<std::size_t>(n_motors));
  sample_.t2_c.resize(static_cast<std::size_t>(n_motors));
  for (const auto& w : model.wheels()) motor_of_wheel_.push_back(w.motor);
  tally_.lifted_s.assign(model.wheels().size(), 0.0);
  // The initial state is a sample of the maxima: a run of no frame, or one whose coolant only
  // cools, reports what it started from.
  fill_state(initial, sample_);
  duty_.add_initial(sample_);
}

void RunStatistics::log_speed(double period_s, const core::StateView& initial) {
  log_period_s_ = period_s;
  last_t_s_ = 0.0;
  last_vx_mps_ = initial.vx_mps();
  speed_log_.assign(1, last_vx_mps_);
}

void RunStatistics::add(const FrameEnd& f) {
  const core::StateView& y = f.state;
  if (log_period_s_ > 0.0) {
    const double vx = y.vx_mps();
    for (;;) {  // every sample time up to this frame end (a hair early: rounding of the times)
      const double t = static_cast<double>(speed_log_.size()) * log_period_s_;
      if (t > f.t_s + 1e-9) break;
      const double w =
          f.t_s > last_t_s_ ? std::clamp((t - last_t_s_) / (f.t_s - last_t_s_), 0.0, 1.0) : 1.0;
      speed_log_.push_back(last_vx_mps_ + w * (vx - last_vx_mps_));
    }
    last_t_s_ = f.t_s;
    last_vx_mps_ = vx;
  }
  sample_.t_s = f.t_s;
  sample_.dt_s = f.frame_s;
  // The run's checks (sim/run_checks.hpp): loads and the offset at the frame end, held over it.
  tally_.time_s += f.frame_s;
  for (std::size_t i = 0; i < tally_.lifted_s.size(); ++i)
    if (!(f.outputs->wheel[i].fz_n > 0.0)) tally_.lifted_s[i] += f.frame_s;
  const double off = std::fabs(f.lateral_offset_m);
  tally_.max_offset_m = std::max(tally_.max_offset_m, off);
  if (edges_.beyond(f.route_s_m, f.lateral_offset_m)) tally_.off_road_s += f.frame_s;
  tally_.route_s_m = f.route_s_m;
  tally_.at_distance_m = y.distance_m();
  fill_state(y, sample_);
  for (std::size_t i = 0; i < motor_of_wheel_.size(); ++i) {
    const int k = motor_of_wheel_[i];
    if (k < 0) continue;
    const auto& w = f.outputs->wheel[i];
    sample_.motors[static_cast<std::size_t>(k)] = {
        w.motor_torque_nm, w.motor_speed_radps, w.motor_loss_w,
        w.motor_torque_nm * w.motor_speed_radps + w.motor_loss_w};
    if (y.has_windings())  // the winding node of docs/model.md §4.2, for the duty verdict
      sample_.motors[static_cast<std::size_t>(k)].winding_c = iwdsim::core::k_to_c(y.winding_k(k));
    sample_.motors[static_cast<std::size_t>(k)].derate_factor = w.derate_factor;
  }
  if (y.has_cooling()) sample_.q_rad_w = f.outputs->q_rad_w;
  duty_.add(sample_);
  ++frames_;
}

}  // namespace iwdsim::sim
