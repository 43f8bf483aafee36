// Vehicle YAML files: practical units at the edge (kW, rpm, degrees), SI inside
// (docs/interface.md, docs/model.md §9). Keys, units and ranges: the tables of
// core/vehicle_params.
#include "io/vehicle_file.hpp"

namespace iwdsim::io {

core::VehicleDef read_vehicle(MapReader& m) {
  core::VehicleDef v;  // every absent key keeps the struct's default
  v.name = m.string("name", v.name);
  read_fields(m, core::vehicle_params(), v);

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
      read_fields(a, core::axle_params(), ax);
      a.finish();
      v.axles.push_back(ax);
    }
  }

  {
    MapReader t = m.map("tyre", true);
    const std::string curve =
        t.string("slip_curve", "exponential", {"exponential", "magic_formula"});
    v.tyre.slip_curve = curve == "magic_formula" ? core::TyreDef::SlipCurve::kMagicFormula
                                                 : core::TyreDef::SlipCurve::kExponential;
    read_fields(t, core::tyre_params(), v.tyre);
    t.finish();
  }
  {
    MapReader mo = m.map("motor", true);
    read_fields(mo, core::motor_params(), v.motor);
    MapReader l = mo.map("loss");
    read_fields(l, core::motor_loss_params(), v.motor.loss);
    if (l.has("map")) {
      // Lists: shapes here, each item's range from the table.
      MapReader mp = l.map("map");
      const auto& table = core::motor_loss_params();
      const auto& speed = core::param(table, "map.speed_rpm");
      v.motor.loss.map_torque_nm =
          mp.numbers("torque_nm", core::param(table, "map.torque_nm").range, 2, 1000);
      for (double rpm : mp.numbers("speed_rpm", speed.range, 2, 1000))
        v.motor.loss.map_speed_radps.push_back(speed.scale.to_si(rpm));
      const auto rows = mp.table("loss_w", v.motor.loss.map_speed_radps.size(),
                                 v.motor.loss.map_torque_nm.size(), true);
      if (!rows.empty() && rows.size() != v.motor.loss.map_torque_nm.size())
        mp.problem("loss_w", std::to_string(rows.size()) + " rows",
                   "one row per torque_nm entry, one column per speed_rpm entry");
      const Range& loss = core::param(table, "map.loss_w").range;
      for (const auto& r : rows)
        for (double x : r) {
          if (!loss.contains(x)) mp.problem("loss_w", core::format_number(x), loss.describe());
          v.motor.loss.map_loss_w.push_back(x);
        }
      mp.finish();
    }
    if (l.has("efficiency_map")) {
      MapReader em = l.map("efficiency_map");
      const auto& table = core::motor_loss_params();
      v.motor.loss.efficiency_power_fraction = em.numbers(
          "power_fraction", core::param(table, "efficiency_map.power_fraction").range, 2, 1000);
      v.motor.loss.efficiency =
          em.numbers("efficiency", core::param(table, "efficiency_map.efficiency").range, 2, 1000);
      em.finish();
    }
    l.finish();
    mo.finish();
  }
  {
    MapReader g = m.map("gear", true);
    read_fields(g, core::gear_params(), v.gear);
    g.finish();
  }
  {
    MapReader s = m.map("slip_limiter");
    read_fields(s, core::slip_limiter_params(), v.slip_limiter);
    s.finish();
  }
  {
    MapReader s = m.map("steering", true);
    v.steering.pole_given = s.has("pole_x_from_rear_m");
    read_fields(s, core::steering_params(), v.steering);
    s.finish();
  }
  {
    MapReader a = m.map("aero");
    read_fields(a, core::aero_params(), v.aero);
    a.finish();
  }
  {
    MapReader c = m.map("cooling");
    read_fields(c, core::cooling_params(), v.cooling);
    c.finish();
  }
  {
    MapReader f = m.map("steering_feel");
    read_fields(f, core::steering_feel_params(), v.steering_feel);
    f.finish();
  }
  {
    MapReader c = m.map("cab");
    read_fields(c, core::cab_params(), v.cab);
    c.finish();
  }
  if (m.has("battery")) {
    MapReader b = m.map("battery");
    v.battery.present = true;
    const std::string model =
        b.string("loss_model", "round_trip", {"round_trip", "internal_resistance"});
    v.battery.loss_model = model == "internal_resistance"
                               ? core::BatteryDef::LossModel::kInternalResistance
                               : core::BatteryDef::LossModel::kRoundTrip;
    read_fields(b, core::battery_params(), v.battery);
    if (v.battery.loss_model == core::BatteryDef::LossModel::kInternalResistance) {
      MapReader o = b.map("ocv", true);
      const auto& table = core::battery_params();
      v.battery.ocv_soc = o.numbers("soc", core::param(table, "ocv.soc").range, 2, 1000);
      v.battery.ocv_v = o.numbers("voltage_v", core::param(table, "ocv.voltage_v").range, 2, 1000);
      o.finish();
    }
    b.finish();
  }
  m.finish();
  // The checks across fields (the fields themselves passed above), with the line of their key.
  if (m.diagnostics().empty())
    for (const auto& p : core::check(v))
      m.diagnostics().add(
          {m.file(), m.key_path(p.key_path), m.line_of_path(p.key_path), p.found, p.allowed});
  return v;
}

}  // namespace iwdsim::io
