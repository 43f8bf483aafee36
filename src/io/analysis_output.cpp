// Writes the duty analysis into summary.json and requirements.csv, atomically (docs/report.md §2,
// docs/interface.md).
// SI inside; practical units (kW, kWh, rpm, km/h) only in the output names.
#include "io/analysis_output.hpp"
#include "io/csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/units.hpp"
#include "io/verdict_output.hpp"
#include "sim/schema.hpp"

namespace iwdsim::io {

namespace {

using nlohmann::json;
constexpr double kJ_per_kWh = 3.6e6;

double sig(double x, int digits = 6) {
  return significant(x, digits);
}

json maybe(double x) {
  return x < 0.0 ? json(nullptr) : json(sig(x));
}

json histogram_cells(const analysis::Histogram& h) {
  json a = json::array();
  for (double s : h.seconds) a.push_back(std::round(s * 1000.0) / 1000.0);
  return a;
}

}  // namespace

json unit_to_json(const analysis::UnitResults& u) {
  json j;
  j["peak_torque_nm"] = sig(u.peak_torque_nm);
  j["max_torque_nm"] = sig(u.max_torque_nm);
  j["min_torque_nm"] = sig(u.min_torque_nm);
  j["rms_torque_nm"] = sig(u.rms_torque_nm);
  j["peak_power_kw"] = sig(u.peak_power_w / 1e3);
  j["peak_regen_power_kw"] = sig(u.peak_regen_power_w / 1e3);
  j["max_speed_rpm"] = sig(core::radps_to_rpm(u.max_speed_radps));
  j["peak_loss_kw"] = sig(u.peak_loss_w / 1e3);
  j["mean_loss_kw"] = sig(u.mean_loss_w / 1e3);
  j["sustained_loss_kw"] = sig(u.sustained_loss_w / 1e3);
  if (!u.is_axle) {
    j["time_shares"] = {{"idle", sig(u.share_idle)},
                        {"constant_torque", sig(u.share_constant_torque)},
                        {"constant_power", sig(u.share_constant_power)},
                        {"regen", sig(u.share_regen)},
                        {"at_limit", sig(u.share_at_limit)}};
  }
  j["energy_kwh"] = {{"traction", sig(u.traction_j / kJ_per_kWh)},
                     {"regen", sig(u.regen_j / kJ_per_kWh)},
                     {"loss", sig(u.loss_j / kJ_per_kWh)},
                     {"elec_drawn", sig(u.elec_drawn_j / kJ_per_kWh)},
                     {"elec_returned", sig(u.elec_returned_j / kJ_per_kWh)}};
  json w = json::array();
  for (const auto& f : u.windows) {
    w.push_back({{"window_s", f.window_s},
                 {"full", f.full},
                 {"max_rms_torque_nm", sig(f.max_rms_torque_nm)},
                 {"max_mean_loss_kw", sig(f.max_mean_loss_w / 1e3)},
                 {"t_end_rms_s", sig(f.t_end_rms_s)},
                 {"t_end_loss_s", sig(f.t_end_loss_s)}});
  }
  j["windows"] = std::move(w);
  return j;
}

json to_json(const analysis::Results& r, const analysis::Config& c) {
  json j;
  j["frames"] = r.frames;
  j["windows_s"] = c.windows_s;
  j["definitions"] = {
      {"idle_torque_fraction", c.idle_torque_fraction},
      {"at_limit_fraction", c.at_limit_fraction},
      {"corner_speed_rpm", sig(core::radps_to_rpm(c.motor.max_power_w / c.motor.max_torque_nm))},
      {"sustained_window_s", c.sustained_window_s},
      {"settle_tolerance", c.settle_tolerance}};
  json motors = json::object(), axles = json::object();
  for (const auto& u : r.motors) motors[u.name] = unit_to_json(u);
  for (const auto& u : r.axles) axles[u.name] = unit_to_json(u);
  j["motors"] = std::move(motors);
  j["axles"] = std::move(axles);
  json hist;
  hist["speed_max_rpm"] = sig(core::radps_to_rpm(r.histogram_all.speed_max_radps));
  hist["torque_max_nm"] = r.histogram_all.torque_max_nm;
  hist["speed_bins"] = r.histogram_all.speed_bins;
  hist["torque_bins"] = r.histogram_all.torque_bins;
  hist["layout"] =
      "seconds[i_speed * torque_bins + j_torque]; torque is T·sign(ω), positive = motoring";
  hist["all"] = histogram_cells(r.histogram_all);
  hist["all_out_of_frame_s"] = sig(r.histogram_all.out_of_frame_s);
  json per = json::object();
  for (const auto& u : r.motors) per[u.name] = histogram_cells(u.histogram);
  hist["per_motor"] = std::move(per);
  j["histogram"] = std::move(hist);
  return j;
}

namespace {

json running_average_json(const analysis::RunningAverage& ra) {
  json j;
  j["final_kmh"] = sig(core::mps_to_kmh(ra.final_mps));
  j["tolerance"] = ra.tolerance;
  j["settled_distance_m"] = maybe(ra.settled_distance_m);
  j["settled"] = ra.settled;
  json t = json::array(), s = json::array(), a = json::array(), lo = json::array(),
       hi = json::array();
  for (std::size_t i = 0; i < ra.t_s.size(); ++i) {
    t.push_back(sig(ra.t_s[i], 7));
    s.push_back(sig(ra.s_m[i], 7));
    a.push_back(sig(core::mps_to_kmh(ra.avg_mps[i]), 5));
    lo.push_back(sig(core::mps_to_kmh(ra.min_mps[i]), 5));
    hi.push_back(sig(core::mps_to_kmh(ra.max_mps[i]), 5));
  }
  j["t_s"] = std::move(t);
  j["s_m"] = std::move(s);
  j["avg_kmh"] = std::move(a);
  j["min_kmh"] = std::move(lo);
  j["max_kmh"] = std::move(hi);
  return j;
}

json vehicle_json(const analysis::Config& c) {
  json env_w = json::array(), env_t = json::array();
  for (const auto& [w, t] : analysis::envelope_curve(c.motor)) {
    env_w.push_back(sig(core::radps_to_rpm(w)));
    env_t.push_back(sig(t));
  }
  return {
      {"wheels", c.wheel_names},
      {"motor",
       {{"max_torque_nm", c.motor.max_torque_nm},
        {"max_power_kw", c.motor.max_power_w / 1e3},
        {"max_speed_rpm", sig(core::radps_to_rpm(c.motor.max_speed_radps))},
        {"corner_speed_rpm", sig(core::radps_to_rpm(c.motor.max_power_w / c.motor.max_torque_nm))},
        {"cutoff_ramp_fraction", c.motor.cutoff_ramp_fraction}}},
      {"gear", {{"ratio", c.gear.ratio}, {"efficiency", c.gear.efficiency}}},
      {"envelope", {{"speed_rpm", env_w}, {"torque_nm", env_t}}}};
}

}  // namespace

void add_analysis(json& summary, const analysis::Results& r, const analysis::Config& c) {
  double tr = 0, rg = 0, loss = 0, in = 0, out = 0;
  for (const auto& u : r.motors) {
    tr += u.traction_j;
    rg += u.regen_j;
    loss += u.loss_j;
    in += u.elec_drawn_j;
    out += u.elec_returned_j;
  }
  // Frame-sampled energies of the duty analysis (consistent with its windows and shares); the
  // ODE's exact integrals are the runner's keys of the same object.
  json& e = summary["energy"];
  if (!e.is_object()) e = json::object();
  e["traction_kwh"] = sig(tr / kJ_per_kWh);
  e["regen_mech_kwh"] = sig(rg / kJ_per_kWh);
  e["elec_drawn_kwh"] = sig(in / kJ_per_kWh);
  e["elec_returned_kwh"] = sig(out / kJ_per_kWh);
  e["motor_loss_kwh"] = sig(loss / kJ_per_kWh);
  const double spent = tr + loss;
  e["shares"] = {{"traction_of_spent", spent > 0 ? sig(tr / spent) : 0.0},
                 {"loss_of_spent", spent > 0 ? sig(loss / spent) : 0.0},
                 {"regen_of_traction", tr > 0 ? sig(rg / tr) : 0.0}};

  const auto& k = r.cooling;
  json& co = summary["coolant"];
  if (!co.is_object()) co = json::object();
  co["max_node_c"] = {{"t1", sig(k.max_t1_c)}, {"t3", sig(k.max_t3_c)}, {"t4", sig(k.max_t4_c)}};
  json t2 = json::object();
  for (std::size_t m = 0; m < r.motors.size() && m < k.max_t2_c.size(); ++m)
    t2[r.motors[m].name] = sig(k.max_t2_c[m]);
  co["max_node_c"]["t2"] = std::move(t2);
  co["heat_rejected_kwh"] = sig(k.heat_rejected_j / kJ_per_kWh);
  co["mean_heat_rejected_kw"] = sig(k.mean_heat_rejected_w / 1e3);
  co["sustained_heat_kw"] = sig(k.sustained_heat_w / 1e3);
  co["sustained_window_s"] = c.sustained_window_s;
  co["sustained_window_full"] = k.sustained_window_full;
  co["sustained_motor_heat_kw"] = sig(k.sustained_motor_heat_w / 1e3);
  co["required_eps_cmin_wpk"] = maybe(k.required_eps_cmin_wpk);
  co["run_eps_cmin_wpk"] = sig(k.run_eps_cmin_wpk);
  co["target_outlet_c"] = c.target_outlet_c;
  co["ambient_c"] = c.ambient_c;
  co["coolant_mdot_c_wpk"] = sig(c.coolant_mdot_c_wpk);

  json motors = json::object();
  for (const auto& u : r.motors) motors[u.name] = unit_to_json(u);
  summary["motors"] = std::move(motors);
  summary["vehicle"] = vehicle_json(c);
  summary["analysis"] = to_json(r, c);
  summary["analysis"].erase("motors");  // already under summary.motors
  summary["running_average"] = running_average_json(r.running_average);

  // Requirements: the envelope of all motors, what a supplier is asked for.
  json req;
  double pt = 0, pp = 0, pr = 0, ms = 0, rms = 0, sus = 0;
  for (const auto& u : r.motors) {
    pt = std::max(pt, u.peak_torque_nm);
    pp = std::max(pp, u.peak_power_w);
    pr = std::max(pr, u.peak_regen_power_w);
    ms = std::max(ms, u.max_speed_radps);
    rms = std::max(rms, u.rms_torque_nm);
    sus = std::max(sus, u.sustained_loss_w);
  }
  req["peak_torque_nm"] = sig(pt);
  req["peak_power_kw"] = sig(pp / 1e3);
  req["peak_regen_power_kw"] = sig(pr / 1e3);
  req["max_speed_rpm"] = sig(core::radps_to_rpm(ms));
  req["rms_torque_nm"] = sig(rms);
  req["sustained_loss_kw"] = sig(sus / 1e3);
  json win = json::array();
  for (std::size_t w = 0; w < c.windows_s.size(); ++w) {
    double t = 0, l = 0;
    bool full = true;
    for (const auto& u : r.motors) {
      t = std::max(t, u.windows[w].max_rms_torque_nm);
      l = std::max(l, u.windows[w].max_mean_loss_w);
      full = full && u.windows[w].full;
    }
    win.push_back({{"window_s", c.windows_s[w]},
                   {"full", full},
                   {"max_rms_torque_nm", sig(t)},
                   {"max_mean_loss_kw", sig(l / 1e3)}});
  }
  req["windows"] = std::move(win);
  req["radiator_eps_cmin_wpk"] = maybe(k.required_eps_cmin_wpk);
  req["note"] = "max over motors; windows are S2-style short-term ratings (docs/report.md)";
  summary["requirements"] = std::move(req);
  if (r.verdict.active)
    summary[sim::schema::summary::kVerdict] = verdict_json(r, c);  // a motor with ratings only
}

std::string requirements_csv(const analysis::Results& r, const analysis::Config& c) {
  std::string s = "unit,kind,window_label,window_s,window_full,rms_torque_nm,mean_loss_w,t_end_s\n";
  const auto label = [](double w) {
    if (w >= 60.0 && std::fmod(w, 60.0) == 0.0) return fmt::format("{}min", w / 60.0);
    return fmt::format("{}s", w);
  };
  const auto g6 = [](double x) {  // six significant digits; empty when not finite
    std::string t;
    append_csv_number(t, x, 6);
    return t;
  };
  const auto rows = [&](const analysis::UnitResults& u) {
    const char* kind = u.is_axle ? "axle" : "motor";
    s += fmt::format("{},{},peak,0,1,{},{},\n", u.name, kind, g6(u.peak_torque_nm),
                     g6(u.peak_loss_w));
    for (std::size_t w = 0; w < u.windows.size() && w < c.windows_s.size(); ++w) {
      const auto& f = u.windows[w];
      s += fmt::format("{},{},{},{:g},{},{},{},{}\n", u.name, kind, label(f.window_s), f.window_s,
                       f.full ? 1 : 0, g6(f.max_rms_torque_nm), g6(f.max_mean_loss_w),
                       g6(f.t_end_rms_s));
    }
    s += fmt::format("{},{},run,{},1,{},{},{}\n", u.name, kind, g6(r.duration_s),
                     g6(u.rms_torque_nm), g6(u.mean_loss_w), g6(r.duration_s));
  };
  for (const auto& u : r.motors) rows(u);
  for (const auto& u : r.axles) rows(u);
  return s;
}

void write_requirements_csv(const std::filesystem::path& path, const analysis::Results& r,
                            const analysis::Config& c) {
  write_file_atomic(path, requirements_csv(r, c));
}

}  // namespace iwdsim::io
