// Vehicle YAML files: practical units at the edge (kW, rpm, degrees), SI inside (SPEC §8, §9).
#include "io/vehicle_file.hpp"

#include "core/units.hpp"

namespace iwdsim::io {

using core::deg_to_rad;
using core::rpm_to_radps;

core::VehicleDef read_vehicle(MapReader& m) {
  core::VehicleDef v;
  const core::VehicleDef d;  // defaults
  v.name = m.string("name", d.name);
  v.mass_kg = m.number("mass_kg", Range::positive());
  v.yaw_inertia_kgm2 = m.number("yaw_inertia_kgm2", Range::positive());
  v.cg_x_from_rear_m = m.number("cg_x_from_rear_m", Range::any());
  v.cg_height_m = m.number("cg_height_m", Range::non_negative());
  v.wheel_inertia_kgm2 = m.number("wheel_inertia_kgm2", Range::positive(), d.wheel_inertia_kgm2);

  const YAML::Node axles = m.node("axles");
  if (!axles.IsDefined() || axles.IsNull()) {
    m.problem("axles", "no value (missing key)", "a list of 2 to 6 axles, front to rear");
  } else if (!axles.IsSequence() || axles.size() < 2 || axles.size() > 6) {
    m.problem("axles", describe_node(axles), "a list of 2 to 6 axles, front to rear");
  } else {
    for (std::size_t i = 0; i < axles.size(); ++i) {
      MapReader a(axles[i], m.file(), m.key_path("axles") + "[" + std::to_string(i) + "]",
                  m.diagnostics());
      core::AxleDef ax;
      ax.x_from_rear_m = a.number("x_from_rear_m", Range::non_negative());
      ax.track_m = a.number("track_m", Range::positive());
      ax.steered = a.boolean("steered", false);
      ax.max_steer_rad = deg_to_rad(a.number("max_steer_deg", Range::open_closed(0, 70), 35.0));
      ax.driven = a.boolean("driven", true);
      ax.brake_max_torque_nm =
          a.number("brake_max_torque_nm", Range::non_negative(), ax.brake_max_torque_nm);
      a.finish();
      v.axles.push_back(ax);
    }
  }

  {
    MapReader t = m.map("tyre", true);
    const core::TyreDef& td = d.tyre;
    v.tyre.rolling_radius_m = t.number("rolling_radius_m", Range::positive());
    v.tyre.width_m = t.number("width_m", Range::positive(), td.width_m);
    v.tyre.patch_length_m = t.number("patch_length_m", Range::positive(), td.patch_length_m);
    const std::string curve =
        t.string("slip_curve", "exponential", {"exponential", "magic_formula"});
    v.tyre.slip_curve = curve == "magic_formula" ? core::TyreDef::SlipCurve::kMagicFormula
                                                 : core::TyreDef::SlipCurve::kExponential;
    v.tyre.sigma0 = t.number("sigma0", Range::open_closed(0, 1), td.sigma0);
    v.tyre.mf_b = t.number("mf_b", Range::positive(), td.mf_b);
    v.tyre.mf_c = t.number("mf_c", {0.0, 2.0, true, true}, td.mf_c);
    v.tyre.v_min_mps = t.number("v_min_mps", Range::positive(), td.v_min_mps);
    v.tyre.ellipse_ax = t.number("ellipse_ax", Range::open_closed(0, 1.5), td.ellipse_ax);
    v.tyre.ellipse_ay = t.number("ellipse_ay", Range::open_closed(0, 1.5), td.ellipse_ay);
    v.tyre.turning_moment = t.boolean("turning_moment", td.turning_moment);
    v.tyre.turning_m0_factor =
        t.number("turning_m0_factor", Range::non_negative(), td.turning_m0_factor);
    v.tyre.turning_c = t.number("turning_c", Range::positive(), td.turning_c);
    v.tyre.rolling_omega_eps_radps =
        t.number("rolling_omega_eps_radps", Range::positive(), td.rolling_omega_eps_radps);
    t.finish();
  }
  {
    MapReader mo = m.map("motor", true);
    const core::MotorDef& md = d.motor;
    v.motor.max_torque_nm = mo.number("max_torque_nm", Range::positive());
    v.motor.max_power_w = 1e3 * mo.number("max_power_kw", Range::positive());
    v.motor.max_speed_radps = rpm_to_radps(mo.number("max_speed_rpm", Range::positive()));
    v.motor.cutoff_ramp_fraction =
        mo.number("cutoff_ramp_fraction", Range::open_closed(0, 0.5), md.cutoff_ramp_fraction);
    v.motor.rotor_inertia_kgm2 =
        mo.number("rotor_inertia_kgm2", Range::non_negative(), md.rotor_inertia_kgm2);
    v.motor.regen_omega_eps_radps =
        mo.number("regen_omega_eps_radps", Range::positive(), md.regen_omega_eps_radps);
    MapReader l = mo.map("loss");
    const core::MotorLossDef& ld = md.loss;
    v.motor.loss.k_c = l.number("k_c", Range::non_negative(), ld.k_c);
    v.motor.loss.k_i = l.number("k_i", Range::non_negative(), ld.k_i);
    v.motor.loss.k_w = l.number("k_w", Range::non_negative(), ld.k_w);
    v.motor.loss.p0_w = l.number("p0_w", Range::non_negative(), ld.p0_w);
    v.motor.loss.k_p = l.number("k_p", Range::non_negative(), ld.k_p);
    if (l.has("map")) {
      MapReader mp = l.map("map");
      v.motor.loss.map_torque_nm = mp.numbers("torque_nm", Range::non_negative(), 2, 1000);
      for (double rpm : mp.numbers("speed_rpm", Range::non_negative(), 2, 1000))
        v.motor.loss.map_speed_radps.push_back(rpm_to_radps(rpm));
      const auto rows = mp.table("loss_w", v.motor.loss.map_speed_radps.size(),
                                 v.motor.loss.map_torque_nm.size(), true);
      if (!rows.empty() && rows.size() != v.motor.loss.map_torque_nm.size())
        mp.problem("loss_w", std::to_string(rows.size()) + " rows",
                   "one row per torque_nm entry, one column per speed_rpm entry");
      for (const auto& r : rows)
        for (double x : r) {
          if (x < 0) mp.problem("loss_w", std::to_string(x), "losses >= 0 W");
          v.motor.loss.map_loss_w.push_back(x);
        }
      auto increasing = [&](const std::vector<double>& xs, const char* key) {
        for (std::size_t i = 1; i < xs.size(); ++i)
          if (!(xs[i] > xs[i - 1])) {
            mp.problem(key, "values not strictly increasing", "strictly increasing values");
            return;
          }
      };
      increasing(v.motor.loss.map_torque_nm, "torque_nm");
      increasing(v.motor.loss.map_speed_radps, "speed_rpm");
      mp.finish();
    }
    l.finish();
    mo.finish();
  }
  {
    MapReader g = m.map("gear", true);
    v.gear.ratio = g.number("ratio", Range::positive());
    v.gear.efficiency = g.number("efficiency", Range::open_closed(0, 1), d.gear.efficiency);
    g.finish();
  }
  {
    MapReader s = m.map("slip_limiter");
    v.slip_limiter.enabled = s.boolean("enabled", d.slip_limiter.enabled);
    v.slip_limiter.slip_threshold =
        s.number("slip_threshold", {0.0, 1.0, true, true}, d.slip_limiter.slip_threshold);
    v.slip_limiter.slip_band =
        s.number("slip_band", Range::open_closed(0, 1), d.slip_limiter.slip_band);
    s.finish();
  }
  {
    MapReader s = m.map("steering", true);
    v.steering.ratio = s.number("ratio", Range::positive());
    if (s.has("pole_x_from_rear_m")) {
      v.steering.pole_given = true;
      v.steering.pole_x_from_rear_m = s.number("pole_x_from_rear_m", Range::any());
    }
    s.finish();
  }
  {
    MapReader a = m.map("aero");
    v.aero.cda_m2 = a.number("cda_m2", Range::non_negative(), d.aero.cda_m2);
    v.aero.air_density_kgpm3 =
        a.number("air_density_kgpm3", Range::positive(), d.aero.air_density_kgpm3);
    a.finish();
  }
  {
    MapReader c = m.map("cooling");
    const core::CoolingDef& cd = d.cooling;
    core::CoolingDef& o = v.cooling;
    o.enabled = c.boolean("enabled", cd.enabled);
    o.flow_lpm = c.number("flow_lpm", Range::positive(), cd.flow_lpm);
    o.volume_motor_l = c.number("volume_motor_l", Range::positive(), cd.volume_motor_l);
    o.volume_pipe_41_l = c.number("volume_pipe_41_l", Range::positive(), cd.volume_pipe_41_l);
    o.volume_pipe_23_l = c.number("volume_pipe_23_l", Range::positive(), cd.volume_pipe_23_l);
    o.volume_radiator_l = c.number("volume_radiator_l", Range::positive(), cd.volume_radiator_l);
    o.coolant_density_kgpm3 =
        c.number("coolant_density_kgpm3", Range::positive(), cd.coolant_density_kgpm3);
    o.coolant_cp_jpkgk = c.number("coolant_cp_jpkgk", Range::positive(), cd.coolant_cp_jpkgk);
    o.ua_ref_wpk = c.number("ua_ref_wpk", Range::positive(), cd.ua_ref_wpk);
    o.air_flow_ref_kgps = c.number("air_flow_ref_kgps", Range::positive(), cd.air_flow_ref_kgps);
    o.fan_air_flow_kgps =
        c.number("fan_air_flow_kgps", Range::non_negative(), cd.fan_air_flow_kgps);
    o.face_area_m2 = c.number("face_area_m2", Range::positive(), cd.face_area_m2);
    o.ram_factor = c.number("ram_factor", Range::non_negative(), cd.ram_factor);
    o.air_cp_jpkgk = c.number("air_cp_jpkgk", Range::positive(), cd.air_cp_jpkgk);
    if (c.has("initial_c")) o.initial_c = c.number("initial_c", Range::closed(-60, 150));
    o.winding_model = c.boolean("winding_model", cd.winding_model);
    o.winding_capacity_jpk =
        c.number("winding_capacity_jpk", Range::positive(), cd.winding_capacity_jpk);
    o.stator_capacity_jpk =
        c.number("stator_capacity_jpk", Range::positive(), cd.stator_capacity_jpk);
    o.r_winding_stator_kpw =
        c.number("r_winding_stator_kpw", Range::positive(), cd.r_winding_stator_kpw);
    o.r_stator_coolant_kpw =
        c.number("r_stator_coolant_kpw", Range::positive(), cd.r_stator_coolant_kpw);
    o.winding_limit_c = c.number("winding_limit_c", Range::closed(50, 300), cd.winding_limit_c);
    c.finish();
  }
  m.finish();
  if (m.diagnostics().empty())
    for (const auto& p : core::validate(v))
      m.diagnostics().add({m.file(), m.path(), m.line(), p, "a consistent vehicle"});
  return v;
}

}  // namespace iwdsim::io
