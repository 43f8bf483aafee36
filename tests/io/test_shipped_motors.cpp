// The shipped motor datasheets (motors/*.yaml) load without a problem, and hold the numbers of
// the ADVISOR files they were converted from: each expected value is computed here from the
// source data file (motors/sources/NAME-advisor.json, the file's evaluated numbers) with the
// conversion rules stated in motors/NAME.source.md — never copied from the converter's output.
// Two of them state no DC voltage: a datasheet without data_voltage_v loads, and its curves are
// not scaled by the bus voltage (docs/motors.md, "Voltage").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "core/motor_ratings.hpp"
#include "io/batch.hpp"
#include "io/motor_file.hpp"
#include "io/scenario.hpp"
#include "io/verdict_output.hpp"

namespace iwdsim::io {
namespace {

using Matrix = std::vector<std::vector<double>>;

const std::filesystem::path kMotors = std::filesystem::path(IWDSIM_SOURCE_DIR) / "motors";

// The shipped files are written with 6 significant digits: relative tolerance of a value.
constexpr double kRel = 1e-5;

nlohmann::json source_data(const std::string& key) {
  std::ifstream in(kMotors / "sources" / (key + "-advisor.json"));
  EXPECT_TRUE(in) << key;
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// The value of assignment `assignment` (1 = the first) of variable `name` in a data file.
const nlohmann::json& variable(const nlohmann::json& data, const std::string& name,
                               int assignment = 1) {
  static const nlohmann::json kNull;
  for (const auto& v : data.at("variables"))
    if (v.at("name") == name && v.at("assignment") == assignment) return v.at("value");
  ADD_FAILURE() << name << " assignment " << assignment << " not in the data file";
  return kNull;
}

std::vector<double> vec(const nlohmann::json& data, const std::string& name, int assignment = 1) {
  return variable(data, name, assignment).get<std::vector<double>>();
}

std::vector<double> magnitudes(std::vector<double> v) {
  for (double& x : v) x = std::fabs(x);
  return v;
}

MotorDatasheet load(const std::string& yaml) {
  Diagnostics diag;
  MotorDatasheet d = read_motor_datasheet(kMotors / yaml, diag);
  for (const auto& p : diag.items()) ADD_FAILURE() << p.to_string();
  return d;
}

void expect_near_rel(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, kRel * std::max(std::fabs(want), 1e-3)) << what;
}

// A curve holds torque `torque_nm[i]` at speed `speed_radps[i]`, point by point.
void expect_curve(const core::TorqueCurve& c, const std::vector<double>& speed_radps,
                  const std::vector<double>& torque_nm, const std::string& what) {
  ASSERT_EQ(c.speed_radps.size(), speed_radps.size()) << what;
  ASSERT_EQ(c.torque_nm.size(), torque_nm.size()) << what;
  for (std::size_t i = 0; i < speed_radps.size(); ++i) {
    expect_near_rel(c.speed_radps[i], speed_radps[i], what + " speed " + std::to_string(i));
    expect_near_rel(c.torque_nm[i], torque_nm[i], what + " torque " + std::to_string(i));
  }
}

// The rules of motors/NAME.source.md, "How the map was converted": loss = (1/η − 1)·T·ω where
// T > 0, ω > 0; where T < 0, either the loss of +|T| ("symmetric") or (η − 1)·T·ω from the
// cell's own efficiency ("signed"); the 0 N·m column is the lowest positive torque's, the 0 rpm
// row the lowest positive speed's.
enum class Rule { kSymmetric, kSigned };

Matrix expected_losses(const std::vector<double>& speed_radps, const std::vector<double>& torque_nm,
                       const Matrix& eff, Rule rule) {
  const std::size_t nt = torque_nm.size();
  const auto zero = static_cast<std::size_t>(std::find(torque_nm.begin(), torque_nm.end(), 0.0) -
                                             torque_nm.begin());
  EXPECT_LT(zero + 1, nt);
  Matrix loss(speed_radps.size(), std::vector<double>(nt, 0.0));
  for (std::size_t i = 1; i < speed_radps.size(); ++i) {
    const double w = speed_radps[i];
    for (std::size_t j = 0; j < nt; ++j) {
      const double t = torque_nm[j];
      if (t > 0.0) loss[i][j] = (1.0 / eff[i][j] - 1.0) * t * w;
      if (t < 0.0 && rule == Rule::kSigned) loss[i][j] = (eff[i][j] - 1.0) * t * w;
    }
    if (rule == Rule::kSymmetric)
      for (std::size_t j = 0; j < zero; ++j) loss[i][j] = loss[i][2 * zero - j];  // −T ↔ +T
    loss[i][zero] = loss[i][zero + 1];
  }
  loss[0] = loss[1];
  return loss;
}

void expect_grid(const MotorDatasheet& d, const std::vector<double>& speed_radps,
                 const std::vector<double>& torque_nm, const Matrix& loss) {
  const auto& l = d.motor.loss;
  ASSERT_EQ(l.grid_speed_radps.size(), speed_radps.size());
  ASSERT_EQ(l.grid_torque_nm.size(), torque_nm.size());
  ASSERT_EQ(l.grid_loss_w.size(), speed_radps.size() * torque_nm.size());
  for (std::size_t i = 0; i < speed_radps.size(); ++i)
    expect_near_rel(l.grid_speed_radps[i], speed_radps[i], "grid speed " + std::to_string(i));
  for (std::size_t j = 0; j < torque_nm.size(); ++j)
    expect_near_rel(l.grid_torque_nm[j], torque_nm[j], "grid torque " + std::to_string(j));
  for (std::size_t i = 0; i < speed_radps.size(); ++i)
    for (std::size_t j = 0; j < torque_nm.size(); ++j)
      expect_near_rel(l.grid_loss_w[i * torque_nm.size() + j], loss[i][j],
                      "loss at row " + std::to_string(i) + ", column " + std::to_string(j));
}

TEST(ShippedMotors, EveryDatasheetInMotorsLoadsWithoutAProblem) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(kMotors))
    if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
  EXPECT_GE(names.size(), 4U);
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    const MotorDatasheet d = load(n + ".yaml");
    EXPECT_FALSE(d.motor.ratings.peak_motoring.empty());
    EXPECT_FALSE(d.motor.ratings.peak_generating.empty());
    EXPECT_FALSE(d.motor.loss.grid_loss_w.empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(kMotors / (n + ".source.md")));
    // The report's efficiency contours come from the datasheet's loss map: every efficiency
    // drawn lies in (0, 1), at least one point per speed row off standstill.
    const nlohmann::json map = efficiency_map_json(d.motor);
    ASSERT_TRUE(map.is_object()) << "no efficiency contours for a datasheet with a map";
    int points = 0;
    for (const auto& row : map.at("efficiency"))
      for (const auto& eta : row)
        if (!eta.is_null()) {
          EXPECT_GT(eta.get<double>(), 0.0);
          EXPECT_LT(eta.get<double>(), 1.0);
          ++points;
        }
    EXPECT_GT(points, 40 * 10);
  }
}

TEST(ShippedMotors, EveryAdvisorSourceDataFileHasItsDatasheet) {
  std::set<std::string> keys;
  for (const auto& e : std::filesystem::directory_iterator(kMotors / "sources")) {
    const std::string f = e.path().filename().string();
    const std::string tail = "-advisor.json";
    if (f.size() > tail.size() && f.ends_with(tail))
      keys.insert(f.substr(0, f.size() - tail.size()));
  }
  EXPECT_EQ(keys, (std::set<std::string>{"honda-pm49", "uqm-powerphase-100", "westinghouse-ac75"}));
  for (const auto& k : keys) {
    SCOPED_TRACE(k);
    const MotorDatasheet d = load(k + ".yaml");
    EXPECT_FALSE(d.motor.ratings.continuous.empty());
    EXPECT_TRUE(d.motor.loss.map_includes_inverter);  // every ADVISOR mc_ map is combined
    EXPECT_TRUE(d.mass_includes_inverter);
    EXPECT_EQ(source_data(k).at("found_at").at("repository"), "sateesh12/impact-of-uc-on-li-ion");
  }
}

TEST(ShippedMotors, WestinghouseAc75HoldsTheFilesCurvesAndLosses) {
  const nlohmann::json m = source_data("westinghouse-ac75");
  const MotorDatasheet d = load("westinghouse-ac75.yaml");
  const auto& r = d.motor.ratings;
  const auto spd = vec(m, "mc_map_spd");             // rad/s
  const auto trq = vec(m, "mc_map_trq");             // N·m
  const auto s1 = magnitudes(vec(m, "mc_max_trq"));  // continuous (source.md)
  const auto gen = magnitudes(vec(m, "mc_max_gen_trq"));
  const double factor = variable(m, "mc_overtrq_factor").get<double>();
  ASSERT_EQ(spd.size(), 11U);
  ASSERT_EQ(s1.size(), 11U);
  EXPECT_DOUBLE_EQ(factor, 1.8);
  EXPECT_DOUBLE_EQ(r.data_voltage_v, m.at("stated_dc_voltage").at("volts").get<double>());
  EXPECT_DOUBLE_EQ(r.data_voltage_v, 320.0);  // "appropriate for a 320 V system"
  EXPECT_NEAR(d.mass_kg, variable(m, "mc_mass").get<double>(), 1e-9);
  EXPECT_EQ(variable(m, "mc_inertia").get<double>(), 0.0);
  EXPECT_FALSE(d.has_rotor_inertia);  // mc_inertia = 0: unknown
  // The peak is 1.8 × S1, cut at the map's top torque (no loss data above it).
  std::vector<double> peak_mot, peak_gen;
  for (std::size_t i = 0; i < s1.size(); ++i) {
    peak_mot.push_back(std::min(factor * s1[i], trq.back()));
    peak_gen.push_back(std::min(factor * gen[i], -trq.front()));
  }
  expect_curve(r.continuous, spd, s1, "continuous");
  expect_curve(r.peak_motoring, spd, peak_mot, "peak motoring");
  expect_curve(r.peak_generating, spd, peak_gen, "peak generating");
  const Matrix eff = variable(m, "mc_eff_map").get<Matrix>();
  ASSERT_EQ(eff.size(), 11U);
  expect_grid(d, spd, trq, expected_losses(spd, trq, eff, Rule::kSymmetric));
  // Hand value: 1000 rpm, +20 ft·lbf (27.11 N·m), η = 0.77 → 848.1 W; stall is not loss-free.
  EXPECT_NEAR(d.motor.loss.grid_loss_w.at(1 * 21 + 11), 848.1, 0.1);
  EXPECT_NEAR(d.motor.loss.grid_loss_w.at(0 * 21 + 10), 848.1, 0.1);
}

TEST(ShippedMotors, UqmPowerPhase100KeepsItsOwnPeakAndContinuousCurves) {
  const nlohmann::json m = source_data("uqm-powerphase-100");
  const MotorDatasheet d = load("uqm-powerphase-100.yaml");
  const auto& r = d.motor.ratings;
  const auto spd = vec(m, "mc_map_spd");
  const auto peak = magnitudes(vec(m, "mc_max_trq", 1));  // the maximum curve as first given
  const auto cont = magnitudes(vec(m, "mc_max_cont_trq"));
  ASSERT_EQ(spd.size(), 45U);
  ASSERT_EQ(peak.size(), 45U);
  // The file's rescaled curve (assignment 2) is not the one used.
  EXPECT_LT(vec(m, "mc_max_trq", 2).front(), 0.6 * peak.front());
  expect_curve(r.peak_motoring, spd, peak, "peak motoring");
  expect_curve(r.peak_generating, spd, peak, "peak generating");  // the file's estimate
  expect_curve(r.continuous, spd, cont, "continuous");
  EXPECT_TRUE(m.at("stated_dc_voltage").is_null());
  EXPECT_EQ(r.data_voltage_v, 0.0);  // not stated: unknown (docs/motors.md)
  EXPECT_NEAR(d.mass_kg, 86.0 + 15.9, 1e-9);
  EXPECT_FALSE(d.has_rotor_inertia);
  // Torques >= 0 and their efficiency columns, mirrored to negative torque as the file does.
  const auto t_pos = vec(m, "mc_map_trq");
  const Matrix eff_pos = variable(m, "mc_eff_map").get<Matrix>();
  ASSERT_EQ(t_pos.size(), 13U);
  ASSERT_EQ(t_pos.front(), 0.0);
  std::vector<double> trq;
  for (std::size_t j = t_pos.size() - 1; j >= 1; --j) trq.push_back(-t_pos[j]);
  trq.insert(trq.end(), t_pos.begin(), t_pos.end());
  Matrix eff;
  for (const auto& row : eff_pos) {
    std::vector<double> full(row.rbegin(), row.rend() - 1);
    full.insert(full.end(), row.begin(), row.end());
    eff.push_back(full);
  }
  expect_grid(d, spd, trq, expected_losses(spd, trq, eff, Rule::kSymmetric));
  // Hand value: 100 rpm, 50 N·m, η = 79 % → 139.18 W.
  EXPECT_NEAR(d.motor.loss.grid_loss_w.at(1 * 25 + 13), 139.18, 0.01);
}

TEST(ShippedMotors, HondaPm49HasItsGeneratingCurveInertiaAndSignedLosses) {
  const nlohmann::json m = source_data("honda-pm49");
  const MotorDatasheet d = load("honda-pm49.yaml");
  const auto& r = d.motor.ratings;
  const auto spd = vec(m, "mc_map_spd");
  const auto trq = vec(m, "mc_map_trq");
  const auto s1 = magnitudes(vec(m, "mc_max_trq"));
  const auto gen = magnitudes(vec(m, "mc_max_gen_trq"));
  const double factor = variable(m, "mc_overtrq_factor").get<double>();
  ASSERT_EQ(spd.size(), 18U);
  EXPECT_DOUBLE_EQ(factor, 1.0);  // 49/49
  expect_curve(r.continuous, spd, s1, "continuous");
  expect_curve(r.peak_motoring, spd, s1, "peak motoring");
  expect_curve(r.peak_generating, spd, gen, "peak generating");
  EXPECT_LT(gen.front(), s1.front());  // "regenerative torque is less than drive torque"
  EXPECT_TRUE(m.at("stated_dc_voltage").is_null());
  EXPECT_EQ(r.data_voltage_v, 0.0);
  EXPECT_TRUE(d.has_rotor_inertia);
  EXPECT_NEAR(d.motor.rotor_inertia_kgm2, variable(m, "mc_inertia").get<double>(), 1e-12);
  EXPECT_NEAR(d.mass_kg, 45.0 + 15.0, 1e-9);
  const Matrix eff = variable(m, "mc_eff_map").get<Matrix>();
  ASSERT_EQ(eff.size(), 18U);
  expect_grid(d, spd, trq, expected_losses(spd, trq, eff, Rule::kSigned));
  // Hand values at 500 rpm: +19.6 N·m, η = 87.76 % → 143.1 W; −19.6 N·m, η = 63.07 % → 379.0 W.
  EXPECT_NEAR(d.motor.loss.grid_loss_w.at(1 * 20 + 10), 143.1, 0.1);
  EXPECT_NEAR(d.motor.loss.grid_loss_w.at(1 * 20 + 8), 379.0, 0.1);
}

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
// is 1 at no load and below 1 as the 0.05 Ω sags under the current, so a datasheet without
// data_voltage_v (unknown: no scaling) runs a little further; with 640 V (ratio 0.5) the
// field-weakening part of the curve moves to half the speed, and the car is far slower.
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
  // At the data voltage the terminal voltage still sags under load (V_oc − I·R, docs/motors.md
  // "Voltage"), so the known-voltage motor is a little slower than the unscaled one (280.5 m
  // against 286.6 m measured); at twice the voltage far slower.
  for (const char* k : {"distance_m", "average_speed_kmh"}) {
    ASSERT_TRUE(at_data.contains(k)) << k;
    EXPECT_GT(unknown[k].get<double>(), at_data[k].get<double>()) << k;
    EXPECT_LT(unknown[k].get<double>(), 1.05 * at_data[k].get<double>()) << k;
  }
  EXPECT_LT(half["distance_m"].get<double>(), 0.95 * at_data["distance_m"].get<double>());
}

}  // namespace
}  // namespace iwdsim::io
