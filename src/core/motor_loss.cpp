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
  if (!d.grid_loss_w.empty()) {
    // Rows: speed >= 0; a negative speed turns the torque's sign with it (same quadrant).
    const double ts = omega_radps < 0.0 ? -torque_nm : torque_nm;
    std::size_t i = 0, j = 0;
    double ws = 0.0, wt = 0.0;
    bracket(d.grid_speed_radps, w, i, ws);
    bracket(d.grid_torque_nm, ts, j, wt);
    const std::size_t nt = d.grid_torque_nm.size();
    auto lerp2 = [&](const std::vector<double>& g) {
      const double* r0 = &g[i * nt + j];
      const double* r1 = r0 + nt;
      return (1 - ws) * ((1 - wt) * r0[0] + wt * r0[1]) + ws * ((1 - wt) * r1[0] + wt * r1[1]);
    };
    out.total_w = lerp2(d.grid_loss_w);
    if (!d.grid_copper_w.empty()) out.copper_w = lerp2(d.grid_copper_w);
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
  return out;
}

void efficiency_grid_to_losses(const std::vector<double>& speed_radps,
                               std::vector<double>& torque_nm, std::vector<double>& cells,
                               std::vector<double>& copper) {
  const std::size_t ns = speed_radps.size(), nt = torque_nm.size();
  std::vector<double> loss(ns * nt, 0.0);
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < nt; ++j) {
      const double p = std::fabs(torque_nm[j] * speed_radps[i]), eta = cells[i * nt + j];
      loss[i * nt + j] = torque_nm[j] > 0.0 ? p * (1.0 / eta - 1.0) : p * (1.0 - eta);
    }
  // Output column k reads input column src[k]; the copper cells always their own column.
  std::vector<std::size_t> src, own;
  std::vector<double> axis;
  for (std::size_t j = 0; j < nt; ++j) {
    if (torque_nm[j] != 0.0 || nt < 2) {
      src.push_back(j), own.push_back(j), axis.push_back(torque_nm[j]);
      continue;
    }
    if (j > 0) src.push_back(j - 1), own.push_back(j), axis.push_back(0.0);
    if (j + 1 < nt) src.push_back(j + 1), own.push_back(j), axis.push_back(0.0);
  }
  const std::size_t nk = axis.size();
  std::vector<double> out(ns * nk), cu(copper.empty() ? 0 : ns * nk);
  for (std::size_t i = 0; i < ns; ++i) {
    // A 0 rpm row (the first, speeds increasing) reads the next: the lowest nonzero speed.
    const std::size_t r = speed_radps[i] == 0.0 && i + 1 < ns ? i + 1 : i;
    for (std::size_t k = 0; k < nk; ++k) {
      out[i * nk + k] = loss[r * nt + src[k]];
      if (!cu.empty()) cu[i * nk + k] = copper[i * nt + own[k]];
    }
  }
  torque_nm = axis;
  cells = std::move(out);
  copper = std::move(cu);
}

}  // namespace iwdsim::core
