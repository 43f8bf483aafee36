// The shipped motor datasheets (motors/*.yaml). Two of them state no DC voltage: a datasheet
// without data_voltage_v loads, and its curves are not scaled by the bus voltage
// (docs/motors.md, "Voltage").
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/motor_file.hpp"
#include "io/scenario.hpp"

namespace iwdsim::io {
namespace {

const std::filesystem::path kMotors = std::filesystem::path(IWDSIM_SOURCE_DIR) / "motors";

// data_voltage_v absent: the source states no voltage; read as 0 (unknown). An explicit 0 is
// refused, so absence is the only way to say so.
TEST(ShippedMotors, DatasheetWithoutDataVoltageLoadsAsUnknownAndZeroIsRefused) {
  const std::filesystem::path dir = test::scratch("shipped-motors-no-voltage");
  const std::string text = test::read_text(kMotors / "westinghouse-ac75.yaml");
  const std::string line = "data_voltage_v: 320\n";
  ASSERT_NE(text.find(line), std::string::npos);
  std::filesystem::copy_file(kMotors / "westinghouse-ac75-map.csv",
                             dir / "westinghouse-ac75-map.csv");
  std::string without = text;
  without.erase(without.find(line), line.size());
  test::write_text(dir / "none.yaml", without);
  Diagnostics diag;
  const MotorDatasheet d = read_motor_datasheet(dir / "none.yaml", diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(d.motor.ratings.data_voltage_v, 0.0);
  std::string zero = text;
  zero.replace(zero.find(line), line.size(), "data_voltage_v: 0\n");
  test::write_text(dir / "zero.yaml", zero);
  Diagnostics bad;
  read_motor_datasheet(dir / "zero.yaml", bad);
  ASSERT_EQ(bad.items().size(), 1U) << bad.to_string();
  EXPECT_EQ(bad.items()[0].key_path, "data_voltage_v");
}

// The Bolt with AC75 datasheet motors and an internal-resistance battery whose open-circuit
// voltage is 320 V at every state of charge, with no power limit that binds, flooring it for
// 12 s (a 60 m/s target, above its top speed). With data_voltage_v 320 the bus over data voltage
// is exactly 1, so a datasheet without data_voltage_v (unknown: no scaling) must give the same
// run to the bit; with 640 V (ratio 0.5) the field-weakening part of the curve moves to half the
// speed, and the car is slower (measured: 258 m instead of 287 m).
TEST(ShippedMotors, UnknownDataVoltageLeavesThePeakCurveUnscaled) {
  const std::filesystem::path dir = test::scratch("shipped-motors-voltage-run");
  std::filesystem::copy_file(kMotors / "westinghouse-ac75-map.csv",
                             dir / "westinghouse-ac75-map.csv");
  const std::string motor = test::read_text(kMotors / "westinghouse-ac75.yaml");
  const std::string line = "data_voltage_v: 320\n";
  ASSERT_NE(motor.find(line), std::string::npos);
  std::string trace = "cycSecs,cycMps,cycGrade,cycRoadType\n0,0,0,0\n";
  for (int t = 1; t <= 12; ++t) trace += std::to_string(t) + ",60,0,0\n";
  test::write_text(dir / "floor.csv", trace);
  std::string vehicle = test::read_text(std::filesystem::path(IWDSIM_SOURCE_DIR) / "vehicles" /
                                        "bolt-2017-ac75.yaml");
  const std::string rt = "  loss_model: round_trip\n";
  const auto at = vehicle.find(rt);
  ASSERT_NE(at, std::string::npos);
  vehicle.replace(at, vehicle.find('\n', vehicle.find("round_trip_efficiency", at)) + 1 - at,
                  "  loss_model: internal_resistance\n  internal_resistance_ohm: 0.05\n"
                  "  ocv: { soc: [0, 1], voltage_v: [320, 320] }\n");
  // A battery that does not limit the motors (the Bolt's 160 kW would, above 2800 rpm; two AC75
  // give at most 227 kW, 0.05 Ω at 320 V at most 512 kW).
  const std::string limit = "max_discharge_power_kw: 160";
  ASSERT_NE(vehicle.find(limit), std::string::npos);
  vehicle.replace(vehicle.find(limit), limit.size(), "max_discharge_power_kw: 400");
  auto run = [&](const std::string& name, const std::string& voltage_line) {
    std::string m = motor;
    m.replace(m.find(line), line.size(), voltage_line);
    test::write_text(dir / (name + ".yaml"), m);
    std::string v = vehicle;
    const std::string ds = "../motors/westinghouse-ac75.yaml";
    v.replace(v.find(ds), ds.size(), (dir / (name + ".yaml")).string());
    test::write_text(dir / (name + "-vehicle.yaml"), v);
    test::write_text(dir / (name + "-scenario.yaml"),
                     "vehicle: " + name +
                         "-vehicle.yaml\n"
                         "route: { constant: { length_m: 2000, mu: 0.7, f: 0.0073, grade: 0 } }\n"
                         "driver: { type: trace, file: floor.csv }\n"
                         "solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }\n"
                         "output: { rate_hz: 0 }\n");
    run_batch(load_scenario(dir / (name + "-scenario.yaml"), {}, 1), dir / name);
    return nlohmann::json::parse(test::read_text(dir / name / "summary.json"));
  };
  const auto at_data = run("v320", line);
  const auto unknown = run("unknown", "");
  const auto half = run("v640", "data_voltage_v: 640\n");
  for (const char* k : {"distance_m", "average_speed_kmh"}) {
    ASSERT_TRUE(at_data.contains(k)) << k;
    EXPECT_EQ(unknown[k], at_data[k]) << k;
  }
  EXPECT_EQ(unknown["battery"], at_data["battery"]);
  EXPECT_LT(half["distance_m"].get<double>(), 0.95 * at_data["distance_m"].get<double>());
}

}  // namespace
}  // namespace iwdsim::io
