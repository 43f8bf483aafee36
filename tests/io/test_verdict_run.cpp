// The duty verdict of a shipped scenario (docs/motors.md, "The duty verdict"): the paper's 8x8
// open-loop manoeuvre with ratings set in code — the eq. (2) envelope as the peak curve, an S1
// and a 10 s curve of the test's choosing, the winding model on — checked against figures the
// test recomputes from the timeseries.csv the run wrote (a row every frame).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "analysis/duty.hpp"
#include "core/motor_loss.hpp"
#include "core/units.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/scenario.hpp"

namespace iwdsim {
namespace {

namespace fs = std::filesystem;

/// Linear interpolation of (x_k, y_k) at |x|, 0 above the last x: the test's own.
double interp(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  x = std::fabs(x);
  if (x > xs.back()) return 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    if (x <= xs[i + 1]) return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i]);
  return ys.back();
}

TEST(VerdictRun, PaperEightByEightOpenLoopAgainstItsTimeseries) {
  const fs::path d = test::scratch("verdict-run");
  io::Scenario s =
      io::load_scenario(fs::path(IWDSIM_SOURCE_DIR) / "scenarios" / "demo-8x8-open-loop.yaml",
                        {{"output.rate_hz", "100"}});  // a row every 10 ms frame
  core::MotorDef& m = s.vehicle.motor;
  // Peak: the eq. (2) envelope, sampled (distinct speeds).
  core::TorqueCurve peak;
  for (const auto& [w, t] : analysis::envelope_curve(m, 120))
    if (peak.speed_radps.empty() || w > peak.speed_radps.back()) {
      peak.speed_radps.push_back(w);
      peak.torque_nm.push_back(t);
    }
  // A datasheet's peak curve runs from 0 to the top speed, where eq. (2)'s ramp ends at 0.
  while (!peak.speed_radps.empty() && peak.speed_radps.back() >= m.max_speed_radps) {
    peak.speed_radps.pop_back();
    peak.torque_nm.pop_back();
  }
  peak.speed_radps.push_back(m.max_speed_radps);
  peak.torque_nm.push_back(0.0);
  m.ratings.peak_motoring = peak;
  m.ratings.peak_generating = peak;
  const std::vector<double> s1_w = {0.0, 200.0, m.max_speed_radps};
  const std::vector<double> s1_t = {450.0, 300.0, 100.0};
  m.ratings.continuous = {s1_w, s1_t};
  const std::vector<double> st_w = {0.0, m.max_speed_radps};
  const std::vector<double> st_t = {800.0, 200.0};
  m.ratings.short_time = {{core::ShortTimeKind::kPeakSeconds, 10.0, {st_w, st_t}}};
  m.ratings.data_voltage_v = 600.0;
  s.vehicle.cooling.winding_model = true;
  // The paper's loss formula tabulated as a loss map (for the report's efficiency contours).
  const core::MotorDef formula = m;
  for (int i = 0; i <= 10; ++i) m.loss.map_torque_nm.push_back(100.0 * i);
  for (int i = 0; i <= 10; ++i) m.loss.map_speed_radps.push_back(m.max_speed_radps * i / 10.0);
  for (double t : m.loss.map_torque_nm)
    for (double w : m.loss.map_speed_radps)
      m.loss.map_loss_w.push_back(core::motor_loss(formula, t, w).total_w);
  io::run_batch(s, d / "out");

  const auto j = nlohmann::json::parse(test::read_text(d / "out" / "summary.json"));
  ASSERT_TRUE(j.contains("verdict"));
  const auto& v = j["verdict"]["criteria"];

  io::Diagnostics diag;
  const io::CsvTable ts = io::read_csv(d / "out" / "timeseries.csv", diag);
  diag.throw_if_any();
  const std::vector<std::string> wheels = j["vehicle"]["wheels"];
  const int it = ts.column("t_s");
  ASSERT_GE(it, 0);
  // Row i holds the state at t_i, the end of the frame (t_i − 10 ms, t_i]: the verdict's sample.
  double s1_worst = 0.0, peak_worst = 0.0, winding_max = -1e9, st_worst = 0.0;
  const double dt = 0.01;
  for (const auto& w : wheels) {
    const int ct = ts.column("motor_torque_" + w + "_nm");
    const int cw = ts.column("motor_speed_" + w + "_rpm");
    const int cth = ts.column("t_winding_" + w + "_c");
    ASSERT_GE(ct, 0);
    ASSERT_GE(cw, 0);
    ASSERT_GE(cth, 0);
    double sum = 0.0, t_run = 0.0;
    std::vector<double> x2;  // (T/T_10s)² per frame
    for (std::size_t r = 1; r < ts.rows.size(); ++r) {
      const double torque = ts.rows[r][static_cast<std::size_t>(ct)];
      const double omega = ts.rows[r][static_cast<std::size_t>(cw)] * M_PI / 30.0;
      const double x = std::fabs(torque) / interp(s1_w, s1_t, omega);
      sum += x * x * dt;
      t_run += dt;
      peak_worst =
          std::max(peak_worst, std::fabs(torque) / interp(peak.speed_radps, peak.torque_nm, omega));
      const double xs = std::fabs(torque) / interp(st_w, st_t, omega);
      x2.push_back(xs * xs);
      winding_max = std::max(winding_max, ts.rows[r][static_cast<std::size_t>(cth)]);
    }
    s1_worst = std::max(s1_worst, std::sqrt(sum / t_run));
    // 10 s windows of 1000 frames, ending at every frame end.
    double acc = 0.0;
    for (std::size_t k = 0; k < x2.size(); ++k) {
      acc += x2[k];
      if (k >= 1000) acc -= x2[k - 1000];
      if (k >= 999) st_worst = std::max(st_worst, std::sqrt(acc / 1000.0));
    }
  }
  const double s1 = v["s1_rms"]["value"].get<double>();
  const double st = v["peak_10s"]["value"].get<double>();
  const double pk = v["peak_torque"]["value"].get<double>();
  const double wc = v["winding_temperature"]["value"].get<double>();
  std::printf(
      "S1 RMS ratio %.6f (from timeseries.csv %.6f); 10 s window %.6f (%.6f); peak %.6f "
      "(%.6f); winding %.3f °C (%.3f)\n",
      s1, s1_worst, st, st_worst, pk, peak_worst, wc, winding_max);
  // timeseries.csv holds 4 significant digits of torque and speed, and its row at t_k is written
  // at the start of the next frame, its torque with that frame's input (docs/architecture.md,
  // "Data flow of a run", step 3), where the verdict's sample holds the input of the frame that
  // ended: they differ where the pedal moves (the ramps of h), by about 1e-3 here.
  EXPECT_NEAR(s1, s1_worst, 2e-3 * s1_worst);
  EXPECT_NEAR(st, st_worst, 2e-3 * st_worst);
  EXPECT_NEAR(pk, peak_worst, 2e-3 * peak_worst);
  EXPECT_NEAR(wc, winding_max, 0.01);
  EXPECT_EQ(v["s1_rms"]["meets"].get<bool>(), s1 <= 1.0);
  EXPECT_NEAR(v["s1_rms"]["margin_pct"].get<double>(), 100.0 * (1.0 - s1), 0.01);
  EXPECT_TRUE(v["derating"]["judged"].get<bool>());
  // Efficiency from the loss map at 2000 rpm and 500 N·m motoring: P / (P + loss) by the
  // formula's terms (docs/model.md §2.3), the map bilinear between its points.
  const auto& em = j["verdict"]["efficiency_map"];
  ASSERT_FALSE(em.is_null());
  double eta_max = 0.0;
  for (const auto& row : em["efficiency"])
    for (const auto& e : row)
      if (!e.is_null()) {
        EXPECT_GT(e.get<double>(), 0.0);
        EXPECT_LE(e.get<double>(), 1.0);
        eta_max = std::max(eta_max, e.get<double>());
      }
  EXPECT_GT(eta_max, 0.9);
}

}  // namespace
}  // namespace iwdsim
