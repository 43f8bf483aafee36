// Parameter tables (core/param_table.hpp): the validation at model construction reads the same
// table as the file readers, so a vehicle built in code is refused with the file's words.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"
#include "core/units.hpp"
#include "core/vehicle_model.hpp"
#include "core/vehicle_params.hpp"

using namespace iwdsim;

namespace {

// The message of the invalid_argument that building a model from `v` throws ("" if none).
std::string refusal(const core::VehicleDef& v) {
  try {
    const core::VehicleModel m(v, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(ParamTable, VehicleInCodeWithZeroMassIsRefusedNamingKeyAndRange) {
  core::VehicleDef v = core::paper_8x8();
  v.mass_kg = 0.0;
  const std::string msg = refusal(v);
  EXPECT_TRUE(contains(msg, "mass_kg: found 0; allowed a number in [100, 1e+06]")) << msg;
  ASSERT_EQ(core::validate(v).size(), 1u);
  EXPECT_EQ(core::validate(v)[0], "mass_kg: found 0; allowed a number in [100, 1e+06]");
}

TEST(ParamTable, ScaledFieldsAreCheckedAndShownInFileUnits) {
  core::VehicleDef v = core::paper_8x8();
  v.motor.max_power_w = -1000.0;
  v.axles[1].max_steer_rad = core::deg_to_rad(80.0);
  const auto p = core::validate(v);
  ASSERT_GE(p.size(), 2u);
  EXPECT_EQ(p[0], "axles[1].max_steer_deg: found 80; allowed a number in [1, 70]");
  EXPECT_EQ(p[1], "motor.max_power_kw: found -1; allowed a number in [0.001, 10000]");
}

TEST(ParamTable, AClosedBoundInFileUnitsStaysInsideAfterTheScaleToSi) {
  // 70° read from a file is 70·π/180 rad; the check at construction must not refuse it.
  core::VehicleDef v = core::paper_8x8();
  v.axles[0].max_steer_rad = core::kFromDeg.to_si(70.0);
  v.motor.max_speed_radps = core::kFromRpm.to_si(4000.0);
  EXPECT_TRUE(core::validate(v).empty());
  EXPECT_EQ(core::kFromRpm.to_si(4000.0), core::rpm_to_radps(4000.0));
  EXPECT_EQ(core::kFromDeg.to_si(35.0), core::deg_to_rad(35.0));
  EXPECT_EQ(core::kFromKilo.to_si(62.5), 62500.0);
}

TEST(ParamTable, CrossFieldProblemsNameTheirKeyPath) {
  core::VehicleDef v = core::paper_8x8();
  v.motor.max_speed_radps = core::rpm_to_radps(500.0);  // below the 597 rpm corner speed
  v.axles[2].x_from_rear_m = 3.5;                       // ahead of axle 1
  const auto p = core::validate(v);
  ASSERT_EQ(p.size(), 2u) << p[0];
  EXPECT_EQ(p[0].rfind("axles[2].x_from_rear_m: found 3.5 (not below axles[1]", 0), 0u) << p[0];
  EXPECT_EQ(p[1].rfind("motor.max_speed_rpm: found 500 (not above the corner speed", 0), 0u)
      << p[1];
  core::VehicleDef w = core::paper_8x8();
  for (auto& a : w.axles) a.steered = true;
  const auto q = core::validate(w);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].rfind("steering.pole_x_from_rear_m: ", 0), 0u) << q[0];
}

template <class Def>
void expect_defaults_inside(const core::ParamTable<Def>& table, const char* name) {
  const Def d{};
  for (const auto& problem : core::check_fields(table, d, name))
    ADD_FAILURE() << "default outside its range: " << problem.to_string();
  for (const auto& p : table) {
    const auto* m = std::get_if<double Def::*>(&p.member);
    if (!m || (p.when && !p.when(d))) continue;
    const double file_value = p.scale.to_file(d.**m);
    // A marker default (absent) is outside on purpose; every other one is inside.
    EXPECT_EQ(p.range.contains(file_value), p.absent == nullptr) << name << "." << p.key;
  }
}

TEST(ParamTable, EveryVehicleDefaultIsInsideItsRange) {
  expect_defaults_inside(core::vehicle_params(), "vehicle");
  expect_defaults_inside(core::axle_params(), "axles[]");
  expect_defaults_inside(core::tyre_params(), "tyre");
  expect_defaults_inside(core::motor_params(), "motor");
  expect_defaults_inside(core::motor_loss_params(), "motor.loss");
  expect_defaults_inside(core::gear_params(), "gear");
  expect_defaults_inside(core::slip_limiter_params(), "slip_limiter");
  expect_defaults_inside(core::aero_params(), "aero");
  expect_defaults_inside(core::cooling_params(), "cooling");
  // steering.pole_x_from_rear_m: any number, its default marks "not given" through pole_given.
  EXPECT_TRUE(core::validate(core::paper_8x8()).empty());
}

// Every number a vehicle file gives has a physical range (vehicle_params.cpp): both ends
// bounded, so that 1e300 is refused, and no open end at 0, which would let 1e-300 through. The
// centre of mass's range is the axles' (check_centre_of_mass).
template <class Def>
void expect_bounded(const core::ParamTable<Def>& table, const std::string& part) {
  for (const auto& p : table) {
    const std::string key = core::join_key(part, p.key);
    if (std::holds_alternative<bool Def::*>(p.member) || key == "cg_x_from_rear_m") continue;
    EXPECT_GT(p.range.min, -1e299) << key << ": " << p.range.describe();
    EXPECT_LT(p.range.max, 1e299) << key << ": " << p.range.describe();
    EXPECT_FALSE(p.range.min == 0.0 && p.range.min_open) << key << ": " << p.range.describe();
  }
}

TEST(ParamTable, EveryVehicleNumberHasABoundedRange) {
  core::VehicleDef v = core::paper_8x8();
  core::for_each_vehicle_part(v, [](const core::VehiclePart& part, const auto& table, const auto&) {
    expect_bounded(table, part.path);
  });
}

TEST(ParamTable, RangesSpeakAsTheErrorLinesDo) {
  EXPECT_EQ(core::Range::positive().describe(), "a number > 0");
  EXPECT_EQ(core::Range::non_negative().describe(), "a number >= 0");
  EXPECT_EQ(core::Range::open_closed(0, 70).describe(), "a number in (0, 70]");
  EXPECT_EQ(core::Range::open(-1, 1).describe(), "a number in (-1, 1)");
  EXPECT_EQ(core::Range::any().describe(), "a finite number");
  EXPECT_EQ(core::Range::closed(4, 1024).describe_whole(), "a whole number in [4, 1024]");
  EXPECT_FALSE(core::Range::any().contains(std::nan("")));
}

TEST(ParamTable, ListingHasEveryNumberWithUnitDefaultAndRange) {
  const auto rows = core::vehicle_param_list();
  auto row = [&](const std::string& key) {
    for (const auto& r : rows)
      if (r.key_path == key) return r;
    ADD_FAILURE() << key << " not listed";
    return core::ParamInfo{};
  };
  const auto mass = row("mass_kg");
  EXPECT_EQ(mass.unit, "kg");
  EXPECT_EQ(mass.default_value, "required");
  EXPECT_EQ(mass.allowed, "a number in [100, 1e+06]");
  const auto steer = row("axles[].max_steer_deg");
  EXPECT_EQ(steer.unit, "deg");
  EXPECT_EQ(steer.default_value, "35");
  EXPECT_EQ(steer.allowed, "a number in [1, 70]");
  EXPECT_EQ(row("motor.max_speed_rpm").unit, "rpm");
  EXPECT_EQ(row("cooling.initial_c").default_value, "ambient");
  EXPECT_EQ(row("slip_limiter.enabled").default_value, "true");
}
