// The duty verdict in report.html (docs/motors.md, "The duty verdict"): a run whose motor has
// ratings shows the verdict table and embeds the drawing of the curves; one without has neither
// (its report keeps its bytes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "analysis/duty.hpp"
#include "io/analysis_output.hpp"
#include "report/report.hpp"

namespace iwdsim {
namespace {

namespace fs = std::filesystem;

std::string report_of(bool rated, const std::string& name) {
  analysis::Config c;
  c.wheel_names = {"1L", "1R"};
  if (rated) {
    c.motor.ratings.peak_motoring = {{0.0, 400.0}, {1000.0, 100.0}};
    c.motor.ratings.continuous = {{0.0, 400.0}, {500.0, 50.0}};
    c.motor.ratings.short_time = {{core::ShortTimeKind::kS2, 60.0, {{0.0, 400.0}, {700.0, 80.0}}}};
  }
  analysis::DutyAnalyzer a(c);
  analysis::FrameSample f;
  f.t2_c = {40.0, 40.0};
  for (int i = 1; i <= 3; ++i) {
    f.t_s = i * 0.5;
    f.dt_s = 0.5;
    f.motors.assign(2, {});
    f.motors[0].torque_nm = 300.0 * i;  // 900 N·m at the end: past the peak curve
    f.motors[0].speed_radps = f.motors[1].speed_radps = 100.0;
    a.add(f);
  }
  nlohmann::json s;
  s["duration_s"] = 1.5;
  io::add_analysis(s, a.finish(), c);
  const fs::path d = test::scratch(name);
  std::ofstream(d / "summary.json") << s.dump(1);
  return report::build_report(d);
}

TEST(VerdictReport, TableAndCurvesOnlyForARatedMotor) {
  const std::string rated = report_of(true, "verdict-report-rated");
  EXPECT_NE(rated.find("id=\"table-verdict\""), std::string::npos);
  EXPECT_NE(rated.find("Duty verdict against the motor's ratings: fails"), std::string::npos);
  EXPECT_NE(rated.find("worst 60 s window: RMS of T / T<sub>S2</sub>(ω)"), std::string::npos);
  EXPECT_NE(rated.find("'efficiency contours'"), std::string::npos);  // report_verdict.js
  EXPECT_NE(rated.find("no efficiency contours: the motor has no loss map"), std::string::npos);
  const std::string plain = report_of(false, "verdict-report-plain");
  EXPECT_EQ(plain.find("table-verdict"), std::string::npos);
  EXPECT_EQ(plain.find("'efficiency contours'"), std::string::npos);
  EXPECT_EQ(plain.find("\"verdict\""), std::string::npos);
}

}  // namespace
}  // namespace iwdsim
