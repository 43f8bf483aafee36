// Vehicle YAML files: practical units at the edge (kW, rpm, degrees), SI inside
// (docs/interface.md, docs/model.md §9). The parts, their sections, keys, units and ranges: the
// declarations of core/vehicle_params (for_each_vehicle_part and the parameter tables); here only
// what a table does not hold: the model choices (text), the lists and their shapes.
#include "io/vehicle_file.hpp"

#include <optional>
#include <type_traits>

#include "io/motor_file.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

// The choices a part's table does not hold, read before its fields (a field may exist only
// under a choice, Param::when).
template <class Def>
void read_choices(MapReader&, Def&) {}

void read_choices(MapReader& t, core::TyreDef& tyre) {
  const std::string curve = t.string("slip_curve", "exponential", {"exponential", "magic_formula"});
  tyre.slip_curve = curve == "magic_formula" ? core::TyreDef::SlipCurve::kMagicFormula
                                             : core::TyreDef::SlipCurve::kExponential;
}

void read_choices(MapReader& s, core::SteeringDef& steering) {
  steering.pole_given = s.has("pole_x_from_rear_m");
}

void read_choices(MapReader& b, core::BatteryDef& battery) {
  battery.present = true;
  const std::string model =
      b.string("loss_model", "round_trip", {"round_trip", "internal_resistance"});
  battery.loss_model = model == "internal_resistance"
                           ? core::BatteryDef::LossModel::kInternalResistance
                           : core::BatteryDef::LossModel::kRoundTrip;
}

void read_choices(MapReader& i, core::InverterDef& inverter) {
  inverter.present = true;
  const std::string order =
      i.string("coolant_order", "before_motor", {"before_motor", "after_motor"});
  inverter.coolant_order = order == "after_motor" ? core::InverterDef::Order::kAfterMotor
                                                  : core::InverterDef::Order::kBeforeMotor;
}

// The lists of a part, read after its fields: shapes here, each item's range from the table.
template <class Def>
void read_lists(MapReader&, Def&) {}

void read_lists(MapReader& l, core::MotorLossDef& loss) {
  const auto& table = core::motor_loss_params();
  if (l.has("map")) {
    MapReader mp = l.map("map");
    const auto& speed = core::param(table, "map.speed_rpm");
    loss.map_torque_nm =
        mp.numbers("torque_nm", core::param(table, "map.torque_nm").range, 2, 1000);
    for (double rpm : mp.numbers("speed_rpm", speed.range, 2, 1000))
      loss.map_speed_radps.push_back(speed.scale.to_si(rpm));
    const auto rows =
        mp.table("loss_w", loss.map_speed_radps.size(), loss.map_torque_nm.size(), true);
    if (!rows.empty() && rows.size() != loss.map_torque_nm.size())
      mp.problem("loss_w", std::to_string(rows.size()) + " rows",
                 "one row per torque_nm entry, one column per speed_rpm entry");
    const Range& range = core::param(table, "map.loss_w").range;
    for (const auto& r : rows)
      for (double x : r) {
        if (!range.contains(x)) mp.problem("loss_w", core::format_number(x), range.describe());
        loss.map_loss_w.push_back(x);
      }
    mp.finish();
  }
  if (l.has("efficiency_map")) {
    MapReader em = l.map("efficiency_map");
    loss.efficiency_power_fraction = em.numbers(
        "power_fraction", core::param(table, "efficiency_map.power_fraction").range, 2, 1000);
    loss.efficiency =
        em.numbers("efficiency", core::param(table, "efficiency_map.efficiency").range, 2, 1000);
    em.finish();
  }
}

void read_lists(MapReader& b, core::BatteryDef& battery) {
  if (battery.loss_model != core::BatteryDef::LossModel::kInternalResistance) return;
  MapReader o = b.map("ocv", true);
  const auto& table = core::battery_params();
  battery.ocv_soc = o.numbers("soc", core::param(table, "ocv.soc").range, 2, 1000);
  battery.ocv_v = o.numbers("voltage_v", core::param(table, "ocv.voltage_v").range, 2, 1000);
  o.finish();
}

// A list of parts (the axles), each item a mapping read through the table.
template <class Def>
void read_list(MapReader& parent, const core::VehiclePart& part, const core::ParamTable<Def>& table,
               std::vector<Def>& items) {
  const char* allowed = "a list of 2 to 6 axles, front to rear";
  const YAML::Node list = parent.node(part.path);
  if (!list.IsDefined() || list.IsNull()) {
    parent.problem(part.path, "no value (missing key)", allowed);
  } else if (!list.IsSequence() || list.size() < 2 || list.size() > 6) {
    parent.problem(part.path, describe_node(list), allowed);
  } else {
    for (std::size_t i = 0; i < list.size(); ++i) {
      MapReader a(list[i], parent.file(),
                  parent.key_path(part.path) + "[" + std::to_string(i) + "]", parent.diagnostics());
      Def item;
      read_fields(a, table, item);
      a.finish();
      items.push_back(item);
    }
  }
}

template <class T>
struct IsList : std::false_type {};
template <class T>
struct IsList<std::vector<T>> : std::true_type {};

// Whether `path` is `open` or below it ("motor.loss" is below "motor").
bool within(const std::string& open, const std::string& path) {
  return path.size() > open.size() && path.compare(0, open.size(), open) == 0 &&
         path[open.size()] == '.';
}

// The motor keys a datasheet replaces (docs/motors.md, "In a vehicle"): a vehicle naming one may
// not give them too (rotor_inertia_kgm2 only when the datasheet has none).
bool replaced_by_datasheet(const std::string& key, const MotorDatasheet& ds) {
  return key == "max_torque_nm" || key == "max_power_kw" || key == "max_speed_rpm" ||
         (key == "rotor_inertia_kgm2" && ds.has_rotor_inertia);
}

// The cooling keys a datasheet's `thermal:` replaces.
bool replaced_by_thermal(const std::string& key) {
  return key == "winding_capacity_jpk" || key == "stator_capacity_jpk" ||
         key == "r_winding_stator_kpw" || key == "r_stator_coolant_kpw" || key == "winding_limit_c";
}

// `motor: { datasheet: PATH, ... }`: the datasheet (path relative to the vehicle file) sets the
// motor; of the vehicle's motor keys only those it does not replace are read. Returns the
// datasheet's thermal network, if any; its files go to `files` (when given).
std::optional<core::CoolingDef> read_datasheet_motor(MapReader& motor, const fs::path& dir,
                                                     core::MotorDef& def,
                                                     std::vector<fs::path>* files) {
  const std::string f = motor.string("datasheet");
  if (f.empty()) {
    if (motor.has("datasheet"))
      motor.problem("datasheet", "'' (an empty path)", "a path to a motor datasheet file");
    return std::nullopt;
  }
  const fs::path path = fs::path(f).is_absolute() ? fs::path(f) : dir / f;
  const std::size_t before = motor.diagnostics().items().size();
  MotorDatasheet ds = read_motor_datasheet(path, motor.diagnostics());
  const bool read = motor.diagnostics().items().size() == before;
  if (files) files->insert(files->end(), ds.files.begin(), ds.files.end());
  core::ParamTable<core::MotorDef> rest;
  for (auto p : core::motor_params()) {
    if (replaced_by_datasheet(p.key, ds)) {
      if (motor.has(p.key))
        motor.problem(p.key, "a key the datasheet " + f + " replaces",
                      "the datasheet's value (or a motor without datasheet)");
      motor.accept(p.key);
      continue;
    }
    p.required = false;
    rest.push_back(p);
  }
  if (motor.has("loss"))
    motor.problem("loss", "motor.loss beside a datasheet",
                  "the datasheet's map alone (or a motor without datasheet)");
  motor.accept("loss");
  read_fields(motor, rest, def);
  if (!read) return std::nullopt;
  const core::MotorDef vehicle_keys = def;
  def = ds.motor;
  def.cutoff_ramp_fraction = vehicle_keys.cutoff_ramp_fraction;
  def.regen_omega_eps_radps = vehicle_keys.regen_omega_eps_radps;
  if (!ds.has_rotor_inertia) def.rotor_inertia_kgm2 = vehicle_keys.rotor_inertia_kgm2;
  return ds.thermal;
}

// The datasheet's thermal network into the vehicle's cooling (winding model on unless the
// vehicle sets winding_model itself); a vehicle that gives the keys it replaces is refused. The
// derating start is the datasheet's (or its default) unless the vehicle's cooling sets
// derate_start_c itself, which then wins (docs/motors.md, "In a vehicle").
void apply_thermal(MapReader& m, const core::CoolingDef& thermal, core::CoolingDef& cooling) {
  const YAML::Node c = m.yaml()["cooling"];
  for (const auto& p : core::cooling_params())
    if (replaced_by_thermal(p.key) && c.IsMap() && c[p.key].IsDefined())
      m.diagnostics().add({m.file(), m.key_path(std::string("cooling.") + p.key),
                           m.line_of_path(std::string("cooling.") + p.key),
                           "a key the motor datasheet's thermal: replaces",
                           "the datasheet's value (or a motor datasheet without thermal:)"});
  if (!(c.IsMap() && c["winding_model"].IsDefined())) cooling.winding_model = true;
  cooling.winding_capacity_jpk = thermal.winding_capacity_jpk;
  cooling.stator_capacity_jpk = thermal.stator_capacity_jpk;
  cooling.r_winding_stator_kpw = thermal.r_winding_stator_kpw;
  cooling.r_stator_coolant_kpw = thermal.r_stator_coolant_kpw;
  cooling.winding_limit_c = thermal.winding_limit_c;
  if (!(c.IsMap() && c["derate_start_c"].IsDefined()))
    cooling.derate_start_c = thermal.derate_start_c;
}

// The datasheet's torque constant (copper.torque_constant_nmpa, when given) as the inverter's
// k_t, unless the vehicle's inverter section sets torque_constant_nmpa itself, which then wins
// (docs/motors.md, "In a vehicle").
void apply_datasheet_torque_constant(MapReader& m, core::VehicleDef& v) {
  const YAML::Node inv = m.yaml()["inverter"];
  if (v.inverter.present && v.motor.loss.torque_constant_nmpa > 0.0 &&
      !(inv.IsMap() && inv["torque_constant_nmpa"].IsDefined()))
    v.inverter.torque_constant_nmpa = v.motor.loss.torque_constant_nmpa;
}

}  // namespace

core::VehicleDef read_vehicle(MapReader& m, const fs::path& dir, std::vector<fs::path>* files) {
  core::VehicleDef v;  // every absent key keeps the struct's default
  v.name = m.string("name", v.name);
  // The sections open along the path of the part being read: a part's section is read from its
  // parent's, and each is finished (its unknown keys reported) when the walk leaves it.
  std::vector<std::pair<std::string, MapReader>> open;
  bool datasheet = false;  // the motor names a datasheet (docs/motors.md)
  std::optional<core::CoolingDef> thermal;
  auto leave_until = [&open](const std::string& path) {
    while (!open.empty() && !within(open.back().first, path)) {
      open.back().second.finish();
      open.pop_back();
    }
  };
  core::for_each_vehicle_part(v, [&](const core::VehiclePart& part, const auto& table, auto& def) {
    using Def = std::decay_t<decltype(def)>;
    const std::string path = part.path;
    leave_until(path);
    MapReader& parent = open.empty() ? m : open.back().second;
    const std::string key = path.substr(path.rfind('.') + 1);  // npos + 1 = 0
    if constexpr (std::is_same_v<Def, core::VehicleDef>) {
      read_fields(m, table, def);  // the vehicle's own keys
    } else if constexpr (IsList<Def>::value) {
      read_list(parent, part, table, def);
    } else {
      if (part.section == core::PartSection::kWhenGiven && !parent.has(key)) return;
      if constexpr (std::is_same_v<Def, core::MotorLossDef>)
        if (datasheet) return;  // refused beside the datasheet (read_datasheet_motor)
      MapReader r = parent.map(key, part.section == core::PartSection::kRequired);
      open.emplace_back(path, std::move(r));
      MapReader& section = open.back().second;
      if constexpr (std::is_same_v<Def, core::MotorDef>) {
        if (section.has("datasheet")) {
          datasheet = true;
          thermal = read_datasheet_motor(section, dir, def, files);
          return;
        }
        section.accept("datasheet");
      }
      read_choices(section, def);
      read_fields(section, table, def);
      read_lists(section, def);
    }
  });
  leave_until("");
  m.finish();
  if (thermal) apply_thermal(m, *thermal, v.cooling);
  if (datasheet) apply_datasheet_torque_constant(m, v);
  // The checks across fields (the fields themselves passed above), with the line of their key.
  if (m.diagnostics().empty())
    for (const auto& p : core::check(v))
      m.diagnostics().add(
          {m.file(), m.key_path(p.key_path), m.line_of_path(p.key_path), p.found, p.allowed});
  return v;
}

}  // namespace iwdsim::io
