// Running statistics of a run (docs/report.md §1).
#include "sim/statistics.hpp"

#include "core/units.hpp"

namespace iwdsim::sim {

RunStatistics::RunStatistics(const core::VehicleModel& model, const analysis::Config& config)
    : duty_(config) {
  const int n_motors = model.layout().n_motors;
  sample_.motors.resize(static_cast<std::size_t>(n_motors));
  sample_.t2_c.resize(static_cast<std::size_t>(n_motors));
  for (const auto& w : model.wheels()) motor_of_wheel_.push_back(w.motor);
}

void RunStatistics::add(const FrameEnd& f) {
  const core::StateView& y = f.state;
  sample_.t_s = f.t_s;
  sample_.dt_s = f.frame_s;
  sample_.speed_mps = y.speed_mps();
  sample_.distance_m = y.distance_m();
  for (std::size_t i = 0; i < motor_of_wheel_.size(); ++i) {
    const int k = motor_of_wheel_[i];
    if (k < 0) continue;
    const auto& w = f.outputs->wheel[i];
    sample_.motors[static_cast<std::size_t>(k)] = {
        w.motor_torque_nm, w.motor_speed_radps, w.motor_loss_w,
        w.motor_torque_nm * w.motor_speed_radps + w.motor_loss_w};
  }
  if (y.has_cooling()) {
    sample_.t1_c = core::k_to_c(y.t1_k());
    for (int k = 0; k < y.n_motors(); ++k)
      sample_.t2_c[static_cast<std::size_t>(k)] = core::k_to_c(y.t2_k(k));
    sample_.t3_c = core::k_to_c(y.t3_k());
    sample_.t4_c = core::k_to_c(y.t4_k());
    sample_.q_rad_w = f.outputs->q_rad_w;
  }
  duty_.add(sample_);
  ++frames_;
}

}  // namespace iwdsim::sim
