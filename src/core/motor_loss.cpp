// Motor losses (docs/model.md §2.3).
#include "core/motor_loss.hpp"

#include <algorithm>
#include <cmath>

namespace iwdsim::core {

namespace {

// Index i with v[i] <= x < v[i+1] and weight in [0, 1], clamped at the ends.
void bracket(const std::vector<double>& v, double x, std::size_t& i, double& w) {
  if (x <= v.front()) {
    i = 0;
    w = 0.0;
    return;
  }
  if (x >= v.back()) {
    i = v.size() - 2;
    w = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()) - 1;
  w = (x - v[i]) / (v[i + 1] - v[i]);
}

}  // namespace

MotorLoss motor_loss(const MotorDef& m, double torque_nm, double omega_radps) {
  const MotorLossDef& d = m.loss;
  const double t = std::fabs(torque_nm);
  const double w = std::fabs(omega_radps);
  MotorLoss out;
  out.copper_w = d.k_c * t * t;
  if (!d.map_loss_w.empty()) {
    std::size_t i = 0, j = 0;
    double wt = 0.0, ws = 0.0;
    bracket(d.map_torque_nm, t, i, wt);
    bracket(d.map_speed_radps, w, j, ws);
    const std::size_t ns = d.map_speed_radps.size();
    const double l00 = d.map_loss_w[i * ns + j], l01 = d.map_loss_w[i * ns + j + 1];
    const double l10 = d.map_loss_w[(i + 1) * ns + j], l11 = d.map_loss_w[(i + 1) * ns + j + 1];
    out.total_w = (1 - wt) * ((1 - ws) * l00 + ws * l01) + wt * ((1 - ws) * l10 + ws * l11);
    out.copper_w = std::min(out.copper_w, out.total_w);
    return out;
  }
  if (!d.efficiency.empty()) {
    const double p_mech = torque_nm * omega_radps;
    const double p_abs = std::fabs(p_mech);
    std::size_t i = 0;
    double wp = 0.0;
    bracket(d.efficiency_power_fraction, p_abs / m.max_power_w, i, wp);
    const double eta = (1 - wp) * d.efficiency[i] + wp * d.efficiency[i + 1];
    out.total_w = p_mech >= 0.0 ? p_abs * (1.0 / eta - 1.0) : p_abs * (1.0 - eta);
    out.copper_w = std::min(out.copper_w, out.total_w);
    return out;
  }
  const double activity = std::min(1.0, w / 1.0 + t / 1.0);
  out.total_w = out.copper_w + d.k_i * w * std::sqrt(w) + d.k_w * w * w * w + activity * d.p0_w +
                d.k_p * t * w;
  out.inverter_w = activity * d.p0_w + d.k_p * t * w;
  return out;
}

}  // namespace iwdsim::core
