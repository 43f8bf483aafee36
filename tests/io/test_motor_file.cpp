// Motor datasheets (docs/motors.md): the paper's motor tabulated matches the formula on the
// paper's run and at stall, an efficiency map's stall and zero-torque losses come from its own
// nearest data, the peak curve scales with the bus voltage, and a vehicle naming a datasheet
// may not give the keys the datasheet replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "core/motor.hpp"
#include "core/motor_loss.hpp"
#include "core/route.hpp"
#include "core/simulator.hpp"
#include "core/thermal.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"
#include "io/batch.hpp"
#include "io/motor_file.hpp"
#include "io/result_dir.hpp"
#include "io/scenario.hpp"
#include "io/vehicle_file.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = IWDSIM_SOURCE_DIR;

MotorDatasheet read_ok(const fs::path& file) {
  Diagnostics diag;
  MotorDatasheet d = read_motor_datasheet(file, diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  return d;
}

// A small efficiency map, inline: 0 rpm and 0 N·m hold the placeholder 0.7 (as ADVISOR's do).
const char* kSmallMap = R"(format: iwdsim-motor-1
name: small test motor
source: tests/io/test_motor_file.cpp
data_voltage_v: 300
max_speed_rpm: 3000
peak_torque:
  speed_rpm: [0, 1000, 3000]
  motoring_nm: [200, 200, 60]
  generating_nm: [150, 150, 50]
map:
  values: efficiency
  includes_inverter: true
  speed_rpm: [0, 500, 1500, 3000]
  torque_nm: [-150, -50, 0, 50, 100, 200]
  rows:
    - [0.7, 0.7, 0.7, 0.7, 0.7, 0.7]
    - [0.80, 0.78, 0.7, 0.75, 0.82, 0.79]
    - [0.90, 0.88, 0.7, 0.86, 0.91, 0.90]
    - [0.92, 0.91, 0.7, 0.89, 0.93, 0.92]
)";

fs::path small_map_file(const std::string& name, const std::string& text = kSmallMap) {
  const fs::path d = test::scratch(name);
  test::write_text(d / "m.yaml", text);
  return d / "m.yaml";
}

// The paper's scenario with its motor tabulated (motors/paper-62kw.yaml) against the formula:
// average speed within 0.1 %, peak coolant temperature within 0.2 K (docs/motors.md).
TEST(MotorFile, PaperDatasheetMatchesTheFormula) {
  auto run = [](const std::string& scenario, const std::string& name) {
    const fs::path d = test::scratch(name);
    run_batch(load_scenario(kSource / "scenarios" / scenario, {{"output.rate_hz", "0"}}, 1),
              d / "out");
    return nlohmann::json::parse(test::read_text(d / "out" / "summary.json"));
  };
  const auto f = run("paper-8x8-soil.yaml", "motor-paper-formula");
  const auto t = run("paper-datasheet.yaml", "motor-paper-table");
  const double v_f = f["average_speed_kmh"].get<double>(),
               v_t = t["average_speed_kmh"].get<double>();
  const double c_f = f["coolant"]["max_motor_outlet_c"].get<double>();
  const double c_t = t["coolant"]["max_motor_outlet_c"].get<double>();
  const double dv = 100.0 * (v_t / v_f - 1.0), dc = c_t - c_f;
  std::printf(
      "paper run, formula vs tabulated motor: average speed %.6f vs %.6f km/h (%+.5f %%), peak "
      "coolant %.5f vs %.5f °C (%+.5f K)\n",
      v_f, v_t, dv, c_f, c_t, dc);
  EXPECT_LT(std::fabs(dv), 0.1);  // the bound docs/motors.md states
  EXPECT_LT(std::fabs(dc), 0.2);
  EXPECT_LT(std::fabs(dv), 0.01);  // ~10x tighter than the bound (measured in the test's output)
  EXPECT_LT(std::fabs(dc), 0.02);
}

// At 1000 N·m and 0 rpm the formula gives k_c T² = 12.0 kW of copper loss plus P_0 = 0.3 kW; the
// tabulated map is a loss map, whose 0 rpm row is data.
TEST(MotorFile, PaperMapGivesItsStallLoss) {
  const MotorDatasheet d = read_ok(kSource / "motors" / "paper-62kw.yaml");
  const core::MotorLoss l = core::motor_loss(d.motor, 1000.0, 0.0);
  EXPECT_NEAR(l.total_w, 0.012 * 1000 * 1000 + 300.0, 1e-6);
  EXPECT_NEAR(l.copper_w, 12000.0, 1e-6);
  EXPECT_NEAR(core::motor_loss(d.motor, -1000.0, 0.0).total_w, 12300.0, 1e-6);
  // The envelope: eq. (2)'s figures, the rotor inertia, a combined map.
  EXPECT_NEAR(d.motor.max_torque_nm, 1000.0, 1e-9);
  // The largest T·ω of the tabulated curve: between its points (25 rpm apart) the chord of
  // 62.5 kW/ω lies a little above the hyperbola (62.53 kW next to the corner).
  EXPECT_NEAR(d.motor.max_power_w, 62500.0, 1e-3 * 62500.0);
  EXPECT_NEAR(d.motor.max_speed_radps, core::rpm_to_radps(4000.0), 1e-12);
  EXPECT_EQ(d.motor.rotor_inertia_kgm2, 0.08);
  EXPECT_TRUE(d.motor.loss.map_includes_inverter);
  EXPECT_EQ(d.motor.loss.copper_reference_c, 20.0);
  // Between the grid's points the formula is met closely (100 rpm × 25 N·m cells): the chord of
  // k_c T² is off by at most k_c (ΔT/2)² = 1.9 W, those of the speed terms by less than 1 W.
  for (double t : {-730.0, -260.0, 15.0, 333.0, 980.0})
    for (double rpm : {37.0, 455.0, 1234.0, 3333.0}) {
      const double w = core::rpm_to_radps(rpm);
      core::MotorDef f;  // the formula (the struct's defaults are the paper's)
      EXPECT_NEAR(core::motor_loss(d.motor, t, w).total_w, core::motor_loss(f, t, w).total_w, 3.0)
          << t << " N·m, " << rpm << " rpm";
    }
}

// An efficiency map's 0 rpm row and 0 N·m column are placeholders: the stall loss is the lowest
// nonzero-speed row's loss at the same torque, and the zero-torque loss is the lowest
// nonzero-torque column's of the same sign, computed here from the map's own numbers.
TEST(MotorFile, EfficiencyMapStallLossIsTheLowestNonzeroSpeedRows) {
  const MotorDatasheet d = read_ok(small_map_file("motor-small-map"));
  const double w1 = core::rpm_to_radps(500.0);
  auto motoring = [](double t, double w, double eta) { return std::fabs(t * w) * (1 / eta - 1); };
  auto generating = [](double t, double w, double eta) { return std::fabs(t * w) * (1 - eta); };
  // Row 500 rpm, from the table above.
  const double l_m50 = generating(-50, w1, 0.78), l_p50 = motoring(50, w1, 0.75);
  const double l_p100 = motoring(100, w1, 0.82), l_p200 = motoring(200, w1, 0.79);
  const double l_m150 = generating(-150, w1, 0.80);
  EXPECT_NEAR(core::motor_loss(d.motor, 100, 0).total_w, l_p100, 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, 200, 0).total_w, l_p200, 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, -150, 0).total_w, l_m150, 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, 150, 0).total_w, 0.5 * (l_p100 + l_p200), 1e-9);
  EXPECT_GT(core::motor_loss(d.motor, 150, 0).total_w, 1000.0);  // never zero at stall
  // Zero torque, at 500 rpm and at stall: the lowest nonzero-torque column of each sign.
  EXPECT_NEAR(core::motor_loss(d.motor, 0.0, w1).total_w, l_p50, 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, -1e-9, w1).total_w, l_m50, 1e-6);
  EXPECT_NEAR(core::motor_loss(d.motor, 0.0, 0.0).total_w, l_p50, 1e-9);
  // A data cell: motoring and generating each by its own rule; a negative speed turns the
  // quadrant with it.
  const double w2 = core::rpm_to_radps(1500.0);
  EXPECT_NEAR(core::motor_loss(d.motor, 100, w2).total_w, motoring(100, w2, 0.91), 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, -150, w2).total_w, generating(-150, w2, 0.90), 1e-9);
  EXPECT_NEAR(core::motor_loss(d.motor, 150, -w2).total_w, generating(-150, w2, 0.90), 1e-9);
  // Outside the map: clamped (above the top speed, the 3000 rpm row).
  const double w3 = core::rpm_to_radps(3000.0);
  EXPECT_NEAR(core::motor_loss(d.motor, 100, 1.2 * w3).total_w, motoring(100, w3, 0.93), 1e-9);
  // No copper: section: the copper share is the stall row's loss at the same torque.
  EXPECT_NEAR(core::motor_loss(d.motor, 100, w2).copper_w,
              std::min(l_p100, motoring(100, w2, 0.91)), 1e-9);
}

// The peak curve, with the bus voltage: at 0.9·V_data the corner speed is 10 % lower and above
// it the torque is the data's at ω/0.9 (docs/motors.md, "Voltage").
TEST(MotorFile, PeakCurveScalesWithTheBusVoltage) {
  const MotorDatasheet d = read_ok(kSource / "motors" / "paper-62kw.yaml");
  const core::MotorDef& m = d.motor;
  const double corner = 62.5;  // N_max / M_max [rad/s]
  EXPECT_NEAR(core::motor_torque_limit_nm(m, 0.99 * corner), 1000.0, 1e-9);
  EXPECT_NEAR(core::motor_torque_limit_nm(m, 2000 / 30.0 * core::kPi),
              62500.0 / (2000 / 30.0 * core::kPi), 0.1);  // a point of the curve: 25 rpm steps
  EXPECT_NEAR(core::motor_torque_limit_nm(m, 0.899 * corner, false, 0.9), 1000.0, 1e-9);
  EXPECT_LT(core::motor_torque_limit_nm(m, 0.95 * corner, false, 0.9), 1000.0 - 40.0);
  for (double w : {100.0, 200.0, 350.0})
    EXPECT_NEAR(core::motor_torque_limit_nm(m, w, false, 0.9),
                core::motor_torque_limit_nm(m, w / 0.9, false, 1.0), 1e-9)
        << w;
  // Never above the data's top speed, and the §2.1 ramp before it.
  const double top = m.max_speed_radps;
  EXPECT_EQ(core::motor_torque_limit_nm(m, top, false, 1.2), 0.0);
  EXPECT_NEAR(core::motor_torque_limit_nm(m, 0.99 * top), 0.5 * 62500.0 / (0.99 * top),
              0.5);  // half-way down the 2 % ramp
  // Regeneration reads the generating curve: the small map's.
  const MotorDatasheet s = read_ok(small_map_file("motor-small-curve"));
  EXPECT_NEAR(core::motor_torque_nm(s.motor, 1.0, -1.0, 50.0), -150.0 * 50 / std::sqrt(2501.0),
              1e-9);
  EXPECT_NEAR(core::motor_torque_nm(s.motor, 1.0, 1.0, 50.0), 200.0, 1e-9);
}

// A vehicle naming a datasheet: the datasheet's values replace the motor's; the keys it
// replaces may not be given beside it.
TEST(MotorFile, VehicleNamingADatasheetTakesItsValuesAndRefusesReplacedKeys) {
  const std::string head = test::read_text(kSource / "vehicles" / "paper-8x8-datasheet.yaml");
  {
    Diagnostics diag;
    YamlFile y = load_yaml_string(head, "v.yaml", diag, kSource / "vehicles");
    MapReader m(y.root, y.name, "", diag);
    const core::VehicleDef v = read_vehicle(m, y.dir);
    EXPECT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_FALSE(v.motor.ratings.peak_motoring.empty());
    EXPECT_EQ(v.motor.rotor_inertia_kgm2, 0.08);
    EXPECT_FALSE(v.cooling.winding_model);  // the paper's datasheet has no thermal:
  }
  std::string mixed = head;
  const std::string at = "  datasheet: ../motors/paper-62kw.yaml\n";
  mixed.replace(mixed.find(at), at.size(), at + "  max_torque_nm: 900\n  loss: { k_c: 0.01 }\n");
  Diagnostics diag;
  YamlFile y = load_yaml_string(mixed, "v.yaml", diag, kSource / "vehicles");
  MapReader m(y.root, y.name, "", diag);
  read_vehicle(m, y.dir);
  ASSERT_EQ(diag.items().size(), 2u) << diag.to_string();
  EXPECT_EQ(diag.items()[0].key_path, "motor.max_torque_nm");
  EXPECT_EQ(diag.items()[1].key_path, "motor.loss");
}

// `thermal:` sets the vehicle's winding model through the cooling table's entries.
TEST(MotorFile, ThermalSectionTurnsTheWindingModelOn) {
  const std::string text = std::string(kSmallMap) +
                           "thermal:\n  winding_capacity_jpk: 4600\n  stator_capacity_jpk: 38500\n"
                           "  r_winding_stator_kpw: 0.02\n  r_stator_coolant_kpw: 0.003\n";
  const fs::path f = small_map_file("motor-thermal", text);
  std::string v = test::read_text(kSource / "vehicles" / "paper-8x8-datasheet.yaml");
  const std::string at = "../motors/paper-62kw.yaml";
  v.replace(v.find(at), at.size(), f.string());
  Diagnostics diag;
  YamlFile y = load_yaml_string(v, "v.yaml", diag, kSource / "vehicles");
  MapReader m(y.root, y.name, "", diag);
  const core::VehicleDef def = read_vehicle(m, y.dir);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_TRUE(def.cooling.winding_model);
  EXPECT_EQ(def.cooling.r_stator_coolant_kpw, 0.003);
  EXPECT_EQ(def.motor.max_torque_nm, 200.0);
}

// The paper-8x8 datasheet vehicle with the datasheet `text` in place of motors/paper-62kw.yaml and
// `extra` appended to the vehicle file; the problems go to `diag`.
core::VehicleDef datasheet_vehicle(const std::string& name, const std::string& text,
                                   const std::string& extra, Diagnostics& diag) {
  const fs::path f = small_map_file(name, text);
  std::string v = test::read_text(kSource / "vehicles" / "paper-8x8-datasheet.yaml");
  const std::string at = "../motors/paper-62kw.yaml";
  v.replace(v.find(at), at.size(), f.string());
  YamlFile y = load_yaml_string(v + extra, "v.yaml", diag, kSource / "vehicles");
  MapReader m(y.root, y.name, "", diag);
  return read_vehicle(m, y.dir);
}

// copper.torque_constant_nmpa of a datasheet is the inverter's k_t unless the vehicle's inverter
// section sets its own, which wins (docs/motors.md, "In a vehicle").
TEST(MotorFile, DatasheetTorqueConstantIsTheInvertersUnlessTheVehicleSetsIt) {
  const std::string text = std::string(kSmallMap) +
                           "copper:\n  reference_c: 20\n  phase_resistance_ohm: 0.012\n"
                           "  torque_constant_nmpa: 0.9\n";
  {
    Diagnostics diag;
    const core::VehicleDef v =
        datasheet_vehicle("motor-kt", text, "inverter: { dc_voltage_v: 600 }\n", diag);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_EQ(v.inverter.torque_constant_nmpa, 0.9);
    // 90 N·m: I = 100 A; (1.2 W/A + 0.003 Ω · 100 A + 0.003 · 600 V) · 100 A = 330 W.
    EXPECT_NEAR(core::inverter_loss_w(v.inverter, 90.0), 330.0, 1e-9);
  }
  {
    Diagnostics diag;
    const core::VehicleDef v = datasheet_vehicle("motor-kt-vehicle", text,
                                                 "inverter: { torque_constant_nmpa: 1.8 }\n", diag);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_EQ(v.inverter.torque_constant_nmpa, 1.8);
    // 90 N·m: I = 50 A; (1.2 + 0.15 + 1.8) · 50 = 157.5 W.
    EXPECT_NEAR(core::inverter_loss_w(v.inverter, 90.0), 157.5, 1e-9);
  }
  {  // A datasheet without a torque constant leaves the inverter's default.
    Diagnostics diag;
    const core::VehicleDef v =
        datasheet_vehicle("motor-kt-none", kSmallMap, "inverter: { dc_voltage_v: 600 }\n", diag);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_EQ(v.inverter.torque_constant_nmpa, core::InverterDef{}.torque_constant_nmpa);
  }
}

// thermal.derate_start_c of a datasheet sets where derating begins unless the vehicle's cooling
// sets derate_start_c itself, which wins (docs/motors.md, "In a vehicle").
TEST(MotorFile, DatasheetDerateStartUnlessTheVehicleSetsIt) {
  const std::string text = std::string(kSmallMap) +
                           "thermal:\n  winding_capacity_jpk: 4600\n  stator_capacity_jpk: 38500\n"
                           "  r_winding_stator_kpw: 0.02\n  r_stator_coolant_kpw: 0.003\n"
                           "  derate_start_c: 120\n";
  {
    Diagnostics diag;
    const core::VehicleDef v = datasheet_vehicle("motor-derate", text, "", diag);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_EQ(v.cooling.derate_start_c, 120.0);
    // Linear from 120 °C to the 155 °C limit: at 137.5 °C half.
    EXPECT_NEAR(core::derate_factor(v.cooling, 137.5), 0.5, 1e-12);
  }
  {  // The vehicle's key wins: from 130 °C, at 142.5 °C half.
    const fs::path f = small_map_file("motor-derate-own", text);
    std::string v = test::read_text(kSource / "vehicles" / "paper-8x8-datasheet.yaml");
    const std::string at = "../motors/paper-62kw.yaml";
    v.replace(v.find(at), at.size(), f.string());
    const std::string cool =
        "cooling:                       # paper eq. (3) and docs/model.md §4 defaults\n";
    ASSERT_NE(v.find(cool), std::string::npos);
    v.replace(v.find(cool), cool.size(), "cooling:\n  derate_start_c: 130\n");
    Diagnostics diag;
    YamlFile y = load_yaml_string(v, "v.yaml", diag, kSource / "vehicles");
    MapReader m(y.root, y.name, "", diag);
    const core::VehicleDef def = read_vehicle(m, y.dir);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    EXPECT_EQ(def.cooling.derate_start_c, 130.0);
    EXPECT_NEAR(core::derate_factor(def.cooling, 142.5), 0.5, 1e-12);
  }
}

// The run id hashes the datasheet's bytes and its map CSV's: two runs that differ only in one
// byte of the map get different ids; the same inputs give the same id.
TEST(MotorFile, RunIdHashesTheDatasheetAndItsMap) {
  const fs::path d = test::scratch("motor-run-id");
  for (const char* f : {"westinghouse-ac75.yaml", "westinghouse-ac75-map.csv"})
    fs::copy_file(kSource / "motors" / f, d / f, fs::copy_options::overwrite_existing);
  std::string v = test::read_text(kSource / "vehicles" / "bolt-2017-ac75.yaml");
  const std::string at = "../motors/westinghouse-ac75.yaml";
  v.replace(v.find(at), at.size(), "westinghouse-ac75.yaml");
  test::write_text(d / "v.yaml", v);
  test::write_text(d / "s.yaml",
                   "vehicle: v.yaml\n"
                   "route: { constant: { length_m: 100, mu: 0.7, f: 0.0073, grade: 0 } }\n"
                   "driver: { type: open_loop, h: [[0, 0.5]] }\nstop: { time_s: 1 }\n");
  const std::string id0 = run_id("run", load_scenario(d / "s.yaml", {}));
  EXPECT_EQ(run_id("run", load_scenario(d / "s.yaml", {})), id0);
  // One byte of the map: 8008.39 -> 8008.38 in the first row, still a valid map.
  std::string map = test::read_text(d / "westinghouse-ac75-map.csv");
  const std::string cell = "\n0,8008.39,";
  ASSERT_NE(map.find(cell), std::string::npos);
  map.replace(map.find(cell), cell.size(), "\n0,8008.38,");
  test::write_text(d / "westinghouse-ac75-map.csv", map);
  const std::string id1 = run_id("run", load_scenario(d / "s.yaml", {}));
  EXPECT_NE(id1, id0);
  // One byte of the datasheet (its name), the map as it now is.
  std::string ds = test::read_text(d / "westinghouse-ac75.yaml");
  ds.replace(ds.find("name: "), 6, "name:  ");
  test::write_text(d / "westinghouse-ac75.yaml", ds);
  const std::string id2 = run_id("run", load_scenario(d / "s.yaml", {}));
  EXPECT_NE(id2, id1);
  EXPECT_NE(id2, id0);
  // A vehicle without datasheet keeps the id it always had: the resolved YAML alone.
  const sim::Scenario paper = load_scenario(kSource / "scenarios" / "paper-8x8-soil.yaml", {});
  EXPECT_EQ(paper.resolved.find("--- # motor file"), std::string::npos);
}

// The paper's 8x8 with its datasheet motor (motors/paper-62kw.yaml, data at 650 V) and an
// internal-resistance battery of 325 V, half the data voltage, at 10 m/s.
core::VehicleDef half_voltage_datasheet_vehicle() {
  core::VehicleDef v = core::paper_8x8();
  v.motor = read_ok(kSource / "motors" / "paper-62kw.yaml").motor;
  v.battery.present = true;
  v.battery.loss_model = core::BatteryDef::LossModel::kInternalResistance;
  v.battery.internal_resistance_ohm = 0.01;
  v.battery.ocv_soc = {0.0, 1.0};
  v.battery.ocv_v = {325.0, 325.0};
  v.battery.max_discharge_power_w = 1.5e6;
  v.battery.capacity_j = 3.6e8;
  v.battery.soc_initial = 0.5;
  v.battery.auxiliary_power_w = 20000.0;
  return v;
}

// Above base speed the envelope scales with the terminal voltage, V_oc − I·R with the current of
// the frame start (docs/motors.md, "Voltage"): T = T_data(ω/r), r = (V_oc − I R)/V_data; on the
// paper's curve above its corner T_data(ω) = 62 500/ω, so T = 62 500 r/ω.
TEST(MotorFile, EnvelopeScalesWithTheTerminalVoltageWithItsSag) {
  const core::VehicleDef v = half_voltage_datasheet_vehicle();
  const core::VehicleModel m(v, {});
  ASSERT_TRUE(m.uses_battery_voltage());
  const core::ConstantRoute road({}, 1e6);
  core::Simulator sim(m, road, {}, m.initial_state(10.0));
  core::Outputs out;
  sim.evaluate(out);  // zero inputs: the terminal power the first frame's sag comes from
  const double p0 = out.battery_power_w;
  const double i0 = (325.0 - std::sqrt(325.0 * 325.0 - 4.0 * 0.01 * p0)) / (2.0 * 0.01);
  const double r = (325.0 - 0.01 * i0) / 650.0;
  sim.set_input({1.0, 0.0, 0.0});
  sim.evaluate(out);
  const double w = 10.0 * 10.0 / 0.63;
  const double hand = 62500.0 * r / w;
  std::printf("P0 %.3f W, I %.6f A, V_bus/V_data %.9f: T %.6f N·m (hand %.6f; at V_oc %.6f)\n", p0,
              i0, r, out.wheel[0].motor_torque_nm, hand, 62500.0 * 0.5 / w);
  EXPECT_GT(i0, 50.0);  // the 20 kW auxiliary load alone: a sag of more than 0.5 V
  EXPECT_NEAR(out.wheel[0].motor_torque_nm, hand, 1e-4 * hand);  // 25 rpm steps of the data
  EXPECT_LT(out.wheel[0].motor_torque_nm, 62500.0 * 0.5 / w * (1.0 - 1e-3));
}

}  // namespace
}  // namespace iwdsim::io
