// timeseries.csv with the inverter model (docs/interface.md, "timeseries.csv"): the cold plate
// and the inverter's coolant node of every motor after the winding columns; a vehicle without an
// inverter section keeps its columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/scenario.hpp"

namespace iwdsim {
namespace {

namespace fs = std::filesystem;

std::string header_of(const fs::path& file) {
  const std::string text = test::read_text(file);
  return text.substr(0, text.find('\n'));
}

TEST(TimeseriesInverter, ColdPlateAndCoolantNodeColumnsWithAnInverterOnly) {
  const fs::path d = test::scratch("timeseries-inverter");
  const fs::path scenario = fs::path(IWDSIM_SOURCE_DIR) / "scenarios" / "demo-8x8-open-loop.yaml";
  io::Scenario plain = io::load_scenario(scenario, {{"stop.time_s", "2"}});
  io::run_batch(plain, d / "plain");
  io::Scenario s = io::load_scenario(scenario, {{"stop.time_s", "2"}});
  s.vehicle.inverter.present = true;
  s.vehicle.cooling.winding_model = true;
  io::run_batch(s, d / "inverter");

  const std::string h0 = header_of(d / "plain" / "timeseries.csv");
  const std::string h1 = header_of(d / "inverter" / "timeseries.csv");
  EXPECT_EQ(h0.find("t_inverter"), std::string::npos);
  // The inverter's columns follow the last winding column, two per motor in wheel order.
  const std::string after = "t_stator_4R_c,";
  ASSERT_NE(h1.find(after), std::string::npos) << h1;
  const std::string next = "t_inverter_1L_c,t_inverter_coolant_1L_c,t_inverter_1R_c,";
  EXPECT_EQ(h1.substr(h1.find(after) + after.size(), next.size()), next);
  io::Diagnostics diag;
  const io::CsvTable ts = io::read_csv(d / "inverter" / "timeseries.csv", diag);
  diag.throw_if_any();
  const int plate = ts.column("t_inverter_1L_c"), coolant = ts.column("t_inverter_coolant_1L_c");
  ASSERT_GE(plate, 0);
  ASSERT_GE(coolant, 0);
  ASSERT_GT(ts.rows.size(), 10u);
  // At t = 0 every node is at the ambient 40 °C (environment.ambient_c; cooling.initial_c unset).
  EXPECT_EQ(ts.rows.front()[static_cast<std::size_t>(plate)], 40.0);
  EXPECT_EQ(ts.rows.front()[static_cast<std::size_t>(coolant)], 40.0);
  // Full throttle: the plate heats above its coolant node, which heats above the ambient.
  const auto& last = ts.rows.back();
  EXPECT_GT(last[static_cast<std::size_t>(plate)], last[static_cast<std::size_t>(coolant)]);
  EXPECT_GT(last[static_cast<std::size_t>(coolant)], 40.0);
}

}  // namespace
}  // namespace iwdsim
