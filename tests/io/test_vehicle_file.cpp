// Vehicle files read through the parameter tables: the file and the model's constructor refuse
// a value with the same words, the shipped vehicles read as before, every listed key is read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/vehicle_model.hpp"
#include "io/vehicle_file.hpp"

namespace iwdsim::io {
namespace {

std::string source_text(const std::string& rel) {
  std::ifstream in(std::filesystem::path(IWDSIM_SOURCE_DIR) / rel, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

core::VehicleDef read_text(const std::string& text, Diagnostics& diag,
                           const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  YamlFile y = load_yaml_string(text, "v.yaml", diag);
  apply_overrides(y.root, "", overrides, diag);
  MapReader m(y.root, y.name, "", diag);
  return read_vehicle(m);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

TEST(VehicleFile, ZeroMassGivesTheModelsWordsWithFileAndLine) {
  core::VehicleDef in_code = core::paper_8x8();
  in_code.mass_kg = 0.0;
  const auto model_words = core::validate(in_code);
  ASSERT_EQ(model_words.size(), 1u);

  Diagnostics diag;
  read_text(replace(source_text("vehicles/paper-8x8.yaml"), "mass_kg: 25000", "mass_kg: 0"), diag);
  ASSERT_EQ(diag.items().size(), 1u) << diag.to_string();
  EXPECT_EQ(diag.items()[0].to_string(), "error: v.yaml:4: " + model_words[0]);
}

TEST(VehicleFile, ScaledKeyGivesTheModelsWordsToo) {
  core::VehicleDef in_code = core::paper_8x8();
  in_code.axles[0].max_steer_rad = core::deg_to_rad(75.0);
  const auto model_words = core::validate(in_code);
  ASSERT_EQ(model_words.size(), 1u);
  Diagnostics diag;
  read_text(source_text("vehicles/paper-8x8.yaml"), diag, {{"axles.0.max_steer_deg", "75"}});
  ASSERT_EQ(diag.items().size(), 1u) << diag.to_string();
  // The override is the culprit: the line names it, then the model's words after the key.
  const std::string line = diag.items()[0].to_string();
  const std::string words = model_words[0].substr(model_words[0].find("found "));
  EXPECT_EQ(line, "error: --set axles.0.max_steer_deg=75: " + words) << line;
}

TEST(VehicleFile, PaperFileIsThePaperVehicleInCode) {
  Diagnostics diag;
  const core::VehicleDef f = read_text(source_text("vehicles/paper-8x8.yaml"), diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  const core::VehicleDef c = core::paper_8x8();
  // Every number of every table, bit for bit.
  auto same = [](const auto& table, const auto& a, const auto& b, const std::string& where) {
    for (const auto& p : table)
      std::visit([&](auto m) { EXPECT_EQ(a.*m, b.*m) << where << "." << p.key; }, p.member);
  };
  same(core::vehicle_params(), f, c, "");
  ASSERT_EQ(f.axles.size(), c.axles.size());
  for (std::size_t i = 0; i < f.axles.size(); ++i)
    same(core::axle_params(), f.axles[i], c.axles[i], "axles[" + std::to_string(i) + "]");
  same(core::tyre_params(), f.tyre, c.tyre, "tyre");
  same(core::motor_params(), f.motor, c.motor, "motor");
  same(core::motor_loss_params(), f.motor.loss, c.motor.loss, "motor.loss");
  same(core::gear_params(), f.gear, c.gear, "gear");
  same(core::slip_limiter_params(), f.slip_limiter, c.slip_limiter, "slip_limiter");
  same(core::steering_params(), f.steering, c.steering, "steering");
  same(core::aero_params(), f.aero, c.aero, "aero");
  same(core::cooling_params(), f.cooling, c.cooling, "cooling");
  EXPECT_EQ(f.name, c.name);
  EXPECT_EQ(f.steering.pole_given, c.steering.pole_given);
  EXPECT_EQ(f.tyre.slip_curve, c.tyre.slip_curve);
}

TEST(VehicleFile, ShippedVehiclesReadTheirPracticalUnits) {
  Diagnostics diag;
  const core::VehicleDef t = read_text(source_text("vehicles/truck-4x4.yaml"), diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(t.motor.max_power_w, 1e3 * 60.0);
  EXPECT_EQ(t.motor.max_speed_radps, core::rpm_to_radps(5000.0));
  EXPECT_EQ(t.axles[0].max_steer_rad, core::deg_to_rad(40.0));
  EXPECT_EQ(t.axles[1].max_steer_rad, core::deg_to_rad(35.0));  // the default
  EXPECT_EQ(t.tyre.width_m, core::TyreDef{}.width_m);
  EXPECT_EQ(t.cooling.initial_c, -1000.0);  // ambient
  EXPECT_FALSE(t.steering.pole_given);
}

TEST(VehicleFile, EveryListedKeyIsReadAndItsDefaultAccepted) {
  const std::string paper = source_text("vehicles/paper-8x8.yaml");
  for (const auto& row : core::vehicle_param_list()) {
    std::string value = row.default_value;
    if (row.default_value == "required") continue;  // in the paper's file already
    if (row.key_path == "cooling.initial_c") value = "20";
    if (row.key_path == "steering.pole_x_from_rear_m") value = "0.77";
    if (row.key_path == "steering_feel.saturation_slip") value = "0.24";
    if (row.key_path == "cab.eye_x_from_rear_m") value = "5.4";
    if (row.key_path.rfind("motor.loss.map.", 0) == 0) continue;             // lists: below
    if (row.key_path.rfind("motor.loss.efficiency_map.", 0) == 0) continue;  // lists: below
    if (row.key_path.rfind("battery.ocv.", 0) == 0) continue;                // lists: below
    std::string path = row.key_path;
    if (path.rfind("axles[].", 0) == 0) path = "axles.0." + path.substr(8);
    std::vector<std::pair<std::string, std::string>> set = {{path, value}};
    if (path.rfind("battery.", 0) == 0) {  // a battery's own keys exist in a battery section
      for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
               {"battery.capacity_kwh", "60"},
               {"battery.max_discharge_power_kw", "100"},
               {"battery.max_charge_power_kw", "50"}})
        if (k != path) set.emplace_back(k, v);
      if (path == "battery.internal_resistance_ohm") {
        set.emplace_back("battery.loss_model", "internal_resistance");
        set.emplace_back("battery.ocv.soc", "[0, 1]");
        set.emplace_back("battery.ocv.voltage_v", "[300, 400]");
      }
    }
    Diagnostics diag;
    read_text(paper, diag, set);
    EXPECT_TRUE(diag.empty()) << row.key_path << " = " << value << ":\n" << diag.to_string();
  }
  Diagnostics diag;
  read_text(paper, diag,
            {{"motor.loss.map.torque_nm", "[0, 1000]"},
             {"motor.loss.map.speed_rpm", "[0, 4000]"},
             {"motor.loss.map.loss_w", "[[300, 900], [2000, 4000]]"}});
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  Diagnostics eff;
  read_text(paper, eff,
            {{"motor.loss.efficiency_map.power_fraction", "[0, 0.5, 1]"},
             {"motor.loss.efficiency_map.efficiency", "[0.8, 0.95, 0.93]"}});
  EXPECT_TRUE(eff.empty()) << eff.to_string();
  Diagnostics ocv;
  read_text(paper, ocv,
            {{"battery.capacity_kwh", "60"},
             {"battery.max_discharge_power_kw", "100"},
             {"battery.max_charge_power_kw", "50"},
             {"battery.loss_model", "internal_resistance"},
             {"battery.internal_resistance_ohm", "0.1"},
             {"battery.ocv.soc", "[0, 0.5, 1]"},
             {"battery.ocv.voltage_v", "[320, 360, 400]"}});
  EXPECT_TRUE(ocv.empty()) << ocv.to_string();
}

TEST(VehicleFile, EveryRequiredListedKeyIsMissedInAnEmptyFile) {
  Diagnostics diag;
  read_text("name: nothing\n", diag);
  for (const auto& row : core::vehicle_param_list()) {
    // A battery's required keys are required only in a battery section (none here).
    if (row.default_value != "required" || row.key_path.rfind("axles[]", 0) == 0 ||
        row.key_path.rfind("battery.", 0) == 0)
      continue;
    bool missed = false;
    for (const auto& d : diag.items())
      missed = missed || (d.key_path == row.key_path && d.found == "no value (missing key)");
    EXPECT_TRUE(missed) << row.key_path << " not reported missing:\n" << diag.to_string();
  }
}

TEST(VehicleFile, CrossFieldProblemNamesItsKeyAndLine) {
  Diagnostics diag;
  read_text(source_text("vehicles/paper-8x8.yaml"), diag, {{"motor.max_speed_rpm", "500"}});
  ASSERT_EQ(diag.items().size(), 1u) << diag.to_string();
  const Diagnostic& d = diag.items()[0];
  // The key was given by the override, so the line names the option (docs/interface.md).
  EXPECT_EQ(d.file, "--set motor.max_speed_rpm=500");
  EXPECT_EQ(d.key_path, "");
  EXPECT_EQ(d.found, "500 (not above the corner speed max_power_kw / max_torque_nm = 596.831 rpm)");
  EXPECT_EQ(d.allowed, "a number > 596.831");
}

}  // namespace
}  // namespace iwdsim::io
