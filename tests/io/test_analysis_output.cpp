// Tests of summary.json merging and requirements.csv (names of docs/interface.md and
// docs/report.md §2).
// The runner's base keys must survive; every motor and axle gets peak, window and run rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/analysis_output.hpp"

namespace ia = iwdsim::analysis;

namespace {
ia::Results small_run(ia::Config& c) {
  c.wheel_names = {"1L", "1R", "2L", "2R"};
  c.windows_s = {1.0, 10.0};
  c.sustained_window_s = 10.0;
  c.coolant_mdot_c_wpk = 2400.0;
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c.assign(4, 50.0);
  for (int i = 1; i <= 500; ++i) {
    f.t_s = 0.01 * i;
    f.dt_s = 0.01;
    f.distance_m = 0.1 * i;
    f.speed_mps = 10.0;
    f.motors.assign(4, {200.0, 150.0, 1000.0, 31000.0});
    a.add(f);
  }
  return a.finish();
}
}  // namespace

TEST(AnalysisOutput, MergeKeepsBaseKeysAndAddsAnalysis) {
  ia::Config c;
  const ia::Results r = small_run(c);
  nlohmann::json s = {{"distance_m", 123.0}, {"energy", {{"loss_kwh", 9.0}}}};
  iwdsim::io::merge_into_summary(s, r, c);
  EXPECT_EQ(s["distance_m"], 123.0);  // runner's value wins
  EXPECT_EQ(s["energy"]["loss_kwh"], 9.0);
  EXPECT_NEAR(s["duration_s"].get<double>(), 5.0, 1e-9);  // filled when missing
  ASSERT_TRUE(s["motors"].contains("2R"));
  EXPECT_NEAR(s["motors"]["2R"]["rms_torque_nm"].get<double>(), 200.0, 1e-6);
  EXPECT_NEAR(s["motors"]["2R"]["time_shares"]["constant_power"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(s["analysis"]["axles"].contains("axle2"));
  EXPECT_NEAR(s["analysis"]["axles"]["axle2"]["peak_torque_nm"].get<double>(), 400.0, 1e-6);
  EXPECT_EQ(s["vehicle"]["motor"]["max_torque_nm"], 1000.0);
  EXPECT_EQ(s["analysis"]["histogram"]["all"].size(), 1600u);
  EXPECT_NEAR(s["coolant"]["sustained_heat_kw"].get<double>(), 4.0, 1e-9);
  EXPECT_TRUE(s["running_average"]["t_s"].is_array());
}

TEST(AnalysisOutput, RequirementsCsvHasOneRowPerUnitAndWindow) {
  ia::Config c;
  const ia::Results r = small_run(c);
  const auto dir = std::filesystem::path(IWDSIM_BINARY_DIR) / "test-out" / "analysis_output";
  std::filesystem::create_directories(dir);
  iwdsim::io::write_requirements_csv(dir / "requirements.csv", r, c);
  EXPECT_FALSE(std::filesystem::exists(dir / "requirements.csv.tmp"));
  std::ifstream in(dir / "requirements.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "unit,kind,window_label,window_s,window_full,rms_torque_nm,mean_loss_w,t_end_s");
  int rows = 0, full10 = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.rfind("1L,motor,10s,10,1,200,1000", 0) == 0) ++full10;
  }
  EXPECT_EQ(rows, (4 + 2) * (2 + 2));  // 4 motors + 2 axles; peak, 2 windows, run
  EXPECT_EQ(full10, 0);                // 5 s run: the 10 s window never filled
  EXPECT_NE(iwdsim::io::requirements_csv(r, c).find("1L,motor,10s,10,0,200,1000"),
            std::string::npos);
}
