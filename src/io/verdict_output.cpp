// summary.json `verdict` (docs/interface.md; docs/motors.md "The duty verdict"). SI inside;
// rpm only in the output names.
#include "io/verdict_output.hpp"

#include <algorithm>
#include <cmath>

#include "core/motor_loss.hpp"
#include "core/units.hpp"
#include "io/number_format.hpp"

namespace iwdsim::io {
namespace {

using nlohmann::json;

json curve_json(const core::TorqueCurve& c) {
  json w = json::array(), t = json::array();
  for (std::size_t i = 0; i < c.speed_radps.size(); ++i) {
    w.push_back(significant(core::radps_to_rpm(c.speed_radps[i])));
    t.push_back(significant(c.torque_nm[i]));
  }
  return {{"speed_rpm", std::move(w)}, {"torque_nm", std::move(t)}};
}

const char* kind_name(core::ShortTimeKind k) {
  return k == core::ShortTimeKind::kS2 ? "s2" : "peak_seconds";
}

json criterion_json(const analysis::VerdictCriterion& c) {
  json j;
  j["judged"] = c.judged;
  if (!c.judged) {
    j["meets"] = nullptr;
    j["value"] = nullptr;
    j["margin_pct"] = nullptr;
    j["why"] = "no winding model (cooling.winding_model off): no winding temperature";
    return j;
  }
  j["meets"] = c.meets;
  j["value"] = json_significant(c.value);
  j["limit"] = json_significant(c.limit);
  j["margin_pct"] = json_significant(c.margin_pct, 4);
  j["motor"] = c.motor;
  j["t_s"] = json_significant(c.t_s, 7);
  using K = analysis::CriterionKind;
  if (c.kind == K::kPeakTorque || c.kind == K::kPeakPower) {
    j["speed_rpm"] = json_significant(core::radps_to_rpm(c.speed_radps));
    j["torque_nm"] = json_significant(c.torque_nm);
    j["power_kw"] = json_significant(c.torque_nm * c.speed_radps / 1e3);
  }
  if (c.kind == K::kShortTime) {
    j["kind"] = kind_name(c.short_kind);
    j["duration_s"] = c.duration_s;
    j["full"] = c.full;
  }
  return j;
}

/// The largest peak torque of the ratings, else the motor's M_max [N·m]; the largest rated
/// speed, else ω_max [rad/s].
std::pair<double, double> rated_range(const core::MotorDef& m) {
  double t = 0.0, w = 0.0;
  for (const core::TorqueCurve* c : {&m.ratings.peak_motoring, &m.ratings.peak_generating}) {
    for (double x : c->torque_nm) t = std::max(t, x);
    if (!c->empty()) w = std::max(w, c->speed_radps.back());
  }
  return {t > 0.0 ? t : m.max_torque_nm, w > 0.0 ? w : m.max_speed_radps};
}

}  // namespace

json efficiency_map_json(const core::MotorDef& m, int n_speed, int n_torque) {
  if (m.loss.map_loss_w.empty() && m.loss.grid_loss_w.empty()) return nullptr;  // no loss map
  const auto [t_max, w_max] = rated_range(m);
  json speeds = json::array(), torques = json::array(), rows = json::array();
  for (int j = 0; j < n_torque; ++j)
    torques.push_back(significant(-t_max + 2.0 * t_max * j / (n_torque - 1)));
  for (int i = 0; i < n_speed; ++i) {
    const double w = w_max * i / (n_speed - 1);
    speeds.push_back(significant(core::radps_to_rpm(w)));
    json row = json::array();
    for (int j = 0; j < n_torque; ++j) {
      const double t = -t_max + 2.0 * t_max * j / (n_torque - 1);
      const core::TorqueCurve& c = t < 0.0 && !m.ratings.peak_generating.empty()
                                       ? m.ratings.peak_generating
                                       : m.ratings.peak_motoring;
      const double p = std::fabs(t * w);
      const bool inside = c.empty() || std::fabs(t) <= core::curve_torque_nm(c, w) * (1 + 1e-9);
      if (!(p > 0.0) || !inside) {
        row.push_back(nullptr);
        continue;
      }
      const double loss = core::motor_loss(m, t, w).total_w;
      const double eta = t > 0.0 ? p / (p + loss) : (p - loss) / p;
      row.push_back(eta > 0.0 ? json(significant(eta, 4)) : json(nullptr));
    }
    rows.push_back(std::move(row));
  }
  return {{"speed_rpm", std::move(speeds)},
          {"torque_nm", std::move(torques)},
          {"efficiency", std::move(rows)},
          {"layout", "efficiency[i_speed][j_torque]; torque is T·sign(ω), positive = motoring"}};
}

json verdict_json(const analysis::Results& r, const analysis::Config& c) {
  const analysis::VerdictResults& v = r.verdict;
  json criteria = json::object(), order = json::array();
  for (const auto& k : v.criteria) {
    criteria[k.key] = criterion_json(k);
    order.push_back(k.key);
  }
  const core::MotorRatings& mr = c.motor.ratings;
  json ratings;
  ratings["data_voltage_v"] = mr.data_voltage_v;
  ratings["peak_motoring"] = curve_json(mr.peak_motoring);
  ratings["peak_generating"] =
      curve_json(mr.peak_generating.empty() ? mr.peak_motoring : mr.peak_generating);
  ratings["continuous"] = curve_json(mr.continuous);
  json st = json::array();
  for (const auto& s : mr.short_time) {
    json e = curve_json(s.curve);
    e["kind"] = kind_name(s.kind);
    e["duration_s"] = s.duration_s;
    st.push_back(std::move(e));
  }
  ratings["short_time"] = std::move(st);
  return {{"meets", v.meets},
          {"criteria", std::move(criteria)},
          {"order", std::move(order)},
          {"ratings", std::move(ratings)},
          {"winding_limit_c", c.winding_limit_c},
          {"efficiency_map", efficiency_map_json(c.motor)},
          {"note",
           "ratios of the demand to the datasheet curves at the speed it ran (peak: |T|/T_peak; "
           "S1 and short-time: RMS of T/T_curve); margin_pct > 0 meets by, < 0 fails by "
           "(docs/motors.md, \"The duty verdict\")"}};
}

}  // namespace iwdsim::io
