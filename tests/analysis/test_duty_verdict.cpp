// The duty verdict (docs/motors.md, "The duty verdict") against figures the test computes by
// straightforward formulas of its own: a hand-written duty of two motors with known torques,
// speeds and frame lengths, and ratings whose curves the test writes as closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "analysis/duty.hpp"

namespace ia = iwdsim::analysis;
namespace core = iwdsim::core;

namespace {

// The ratings, as closed forms of ω [rad/s] (the curves below hold the same points).
double peak_motoring(double w) {
  return w <= 100.0 ? 300.0 : 300.0 - 1.5 * (w - 100.0);
}
double peak_generating(double w) {
  return 200.0 - 0.5 * w;
}
double s1(double w) {
  return 100.0 - 0.25 * w;
}
double peak_2s(double w) {
  return 200.0 - 0.5 * w;
}
double s2_3s(double) {
  return 150.0;
}
double s2_10s(double) {
  return 120.0;
}

core::MotorRatings ratings() {
  core::MotorRatings r;
  r.peak_motoring = {{0.0, 100.0, 200.0}, {300.0, 300.0, 150.0}};
  r.peak_generating = {{0.0, 200.0}, {200.0, 100.0}};
  r.continuous = {{0.0, 200.0}, {100.0, 50.0}};
  r.short_time = {{core::ShortTimeKind::kPeakSeconds, 2.0, {{0.0, 200.0}, {200.0, 100.0}}},
                  {core::ShortTimeKind::kS2, 3.0, {{0.0, 200.0}, {150.0, 150.0}}},
                  {core::ShortTimeKind::kS2, 10.0, {{0.0, 200.0}, {120.0, 120.0}}}};
  r.data_voltage_v = 400.0;
  return r;
}

// Eight frames, held over (t − dt, t]: motor 1L varies, 1R runs at a steady speed.
const std::vector<double> kDt = {0.5, 1.0, 0.5, 1.5, 0.5, 1.0, 1.0, 0.5};
const std::vector<double> kT1 = {80, 120, -60, 90, 200, 40, -150, 0};
const std::vector<double> kW1 = {50, 100, 150, 80, 20, 120, 160, 190};
const std::vector<double> kT2 = {50, 60, 70, 30, 40, 50, 60, 70};
const std::vector<double> kW2(8, 100.0);
const std::vector<double> kWinding = {60, 75, 90, 110, 128, 141, 139, 135};  // 1L [°C]
const std::vector<double> kDerate = {1, 1, 1, 1, 1, 0.8, 0.6, 1};            // 1L [-]

ia::Config config(bool thermal) {
  ia::Config c;
  c.wheel_names = {"1L", "1R"};
  c.motor.ratings = ratings();
  c.ambient_c = 40.0;
  c.winding_limit_c = thermal ? 150.0 : 155.0;
  return c;
}

ia::Results run(const ia::Config& c, bool thermal) {
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c = {40.0, 40.0};
  double t = 0.0;
  for (std::size_t i = 0; i < kDt.size(); ++i) {
    t += kDt[i];
    f.t_s = t;
    f.dt_s = kDt[i];
    f.motors.assign(2, {});
    f.motors[0].torque_nm = kT1[i];
    f.motors[0].speed_radps = kW1[i];
    f.motors[1].torque_nm = kT2[i];
    f.motors[1].speed_radps = kW2[i];
    if (thermal) {
      f.motors[0].winding_c = kWinding[i];
      f.motors[1].winding_c = 70.0;
      f.motors[0].derate_factor = kDerate[i];
    }
    a.add(f);
  }
  return a.finish();
}

const ia::VerdictCriterion& find(const ia::Results& r, const std::string& key) {
  for (const auto& c : r.verdict.criteria)
    if (c.key == key) return c;
  throw std::runtime_error("no criterion " + key);
}

/// (1/d) ∫_a^{a+d} x(t)² dt of a piecewise-constant x over the frames, by direct overlap.
double window_mean(const std::vector<double>& x, double a, double d) {
  double t0 = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < kDt.size(); ++i) {
    const double t1 = t0 + kDt[i];
    const double overlap = std::max(0.0, std::min(t1, a + d) - std::max(t0, a));
    sum += x[i] * x[i] * overlap;
    t0 = t1;
  }
  return sum / d;
}

/// Largest window RMS of x over windows of length d inside the run: the mean is piecewise
/// linear in the start a, so its maximum is at a start or an end on a frame boundary.
double max_window_rms(const std::vector<double>& x, double d) {
  std::vector<double> bounds = {0.0};
  for (double dt : kDt) bounds.push_back(bounds.back() + dt);
  const double end = bounds.back();
  double best = 0.0;
  for (double b : bounds)
    for (double a : {b, b - d})
      if (a >= -1e-12 && a + d <= end + 1e-12) best = std::max(best, window_mean(x, a, d));
  return std::sqrt(best);
}

std::vector<double> ratios(const std::vector<double>& t, const std::vector<double>& w,
                           const std::function<double(double)>& curve) {
  std::vector<double> x;
  for (std::size_t i = 0; i < t.size(); ++i) x.push_back(std::fabs(t[i]) / curve(w[i]));
  return x;
}

}  // namespace

TEST(DutyVerdict, PeakAndPowerAgainstTheQuadrantsCurvesByHand) {
  const ia::Results r = run(config(true), true);
  ASSERT_TRUE(r.verdict.active);
  // Worst |T|/T_peak: frame 7 of 1L generates (−150 N·m at 160 rad/s), the generating curve
  // gives 200 − 0.5·160 = 120 N·m there: 1.25, at t = 6 s.
  double worst = 0.0;
  for (std::size_t i = 0; i < kDt.size(); ++i)
    for (auto [t, w] : {std::pair{kT1[i], kW1[i]}, std::pair{kT2[i], kW2[i]}})
      worst = std::max(worst, std::fabs(t) / (t * w < 0 ? peak_generating(w) : peak_motoring(w)));
  EXPECT_DOUBLE_EQ(worst, 1.25);
  const auto& p = find(r, "peak_torque");
  EXPECT_NEAR(p.value, worst, 1e-12);
  EXPECT_FALSE(p.meets);
  EXPECT_NEAR(p.margin_pct, -25.0, 1e-9);
  EXPECT_EQ(p.motor, "1L");
  EXPECT_NEAR(p.t_s, 6.0, 1e-12);
  EXPECT_NEAR(p.torque_nm, -150.0, 1e-12);
  // Rated power by dense sampling of the closed forms: 33.75 kW motoring (at 150 rad/s),
  // 20 kW generating (at 200 rad/s); worst demand 150·160 = 24 kW generating: 1.2.
  double pm = 0.0, pg = 0.0;
  for (double w = 0.0; w <= 200.0; w += 1e-3) {
    pm = std::max(pm, w * peak_motoring(w));
    pg = std::max(pg, w * peak_generating(w));
  }
  double worst_p = 0.0;
  for (std::size_t i = 0; i < kDt.size(); ++i)
    for (auto [t, w] : {std::pair{kT1[i], kW1[i]}, std::pair{kT2[i], kW2[i]}})
      worst_p = std::max(worst_p, std::fabs(t * w) / (t * w < 0 ? pg : pm));
  const auto& pw = find(r, "peak_power");
  EXPECT_NEAR(pw.value, worst_p, 1e-6);
  EXPECT_NEAR(pw.value, 1.2, 1e-6);
  EXPECT_FALSE(pw.meets);
}

TEST(DutyVerdict, RmsAndShortTimeWindowsAgainstDirectIntegration) {
  const ia::Results r = run(config(true), true);
  const double run_s = 6.5;
  // S1: sqrt(Σ (T/T_S1(ω))² dt / run time), the larger of the two motors.
  double best = 0.0;
  for (const auto& x : {ratios(kT1, kW1, s1), ratios(kT2, kW2, s1)}) {
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += x[i] * x[i] * kDt[i];
    best = std::max(best, std::sqrt(sum / run_s));
  }
  const auto& c = find(r, "s1_rms");
  EXPECT_NEAR(c.value, best, 1e-12);
  EXPECT_EQ(c.meets, best <= 1.0);
  EXPECT_NEAR(c.margin_pct, 100.0 * (1.0 - best), 1e-9);
  std::printf("S1 RMS ratio %.6f (test: %.6f)\n", c.value, best);
  // Short-time: the largest window RMS of T/T_curve over the curve's duration, exact.
  const std::vector<std::pair<std::string, std::function<double(double)>>> curves = {
      {"peak_2s", peak_2s}, {"s2_3s", s2_3s}};
  const std::vector<double> durations = {2.0, 3.0};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const double d = durations[k];
    const double want = std::max(max_window_rms(ratios(kT1, kW1, curves[k].second), d),
                                 max_window_rms(ratios(kT2, kW2, curves[k].second), d));
    const auto& w = find(r, curves[k].first);
    EXPECT_TRUE(w.full);
    EXPECT_NEAR(w.value, want, 1e-12) << curves[k].first;
    EXPECT_EQ(w.meets, want <= 1.0);
    std::printf("%s window RMS ratio %.6f (test: %.6f) ending at %.3f s\n", curves[k].first.c_str(),
                w.value, want, w.t_s);
  }
  // A window longer than the run: the whole-run RMS, marked not full.
  double whole = 0.0;
  for (const auto& x : {ratios(kT1, kW1, s2_10s), ratios(kT2, kW2, s2_10s)}) {
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += x[i] * x[i] * kDt[i];
    whole = std::max(whole, std::sqrt(sum / run_s));
  }
  const auto& l = find(r, "s2_10s");
  EXPECT_FALSE(l.full);
  EXPECT_NEAR(l.value, whole, 1e-12);
}

TEST(DutyVerdict, WindingAndDeratingCountedFromTheSamples) {
  const ia::Results r = run(config(true), true);
  const auto& w = find(r, "winding_temperature");
  ASSERT_TRUE(w.judged);
  EXPECT_DOUBLE_EQ(w.value, 141.0);
  EXPECT_TRUE(w.meets);
  EXPECT_NEAR(w.margin_pct, 100.0 * (150.0 - 141.0) / (150.0 - 40.0), 1e-9);
  EXPECT_EQ(w.motor, "1L");
  EXPECT_NEAR(w.t_s, 5.0, 1e-12);
  const auto& d = find(r, "derating");
  ASSERT_TRUE(d.judged);
  EXPECT_NEAR(d.value, 2.0, 1e-12);  // frames 6 and 7, 1 s each
  EXPECT_FALSE(d.meets);
  EXPECT_NEAR(d.margin_pct, -100.0 * 2.0 / 6.5, 1e-9);
  EXPECT_FALSE(r.verdict.meets);  // the peak fails
}

TEST(DutyVerdict, NoWindingModelLeavesTheThermalCriteriaUnjudged) {
  const ia::Results r = run(config(false), false);
  EXPECT_FALSE(find(r, "winding_temperature").judged);
  EXPECT_FALSE(find(r, "derating").judged);
}

TEST(DutyVerdict, NoRatingsNoVerdict) {
  ia::Config c = config(false);
  c.motor.ratings = {};
  EXPECT_FALSE(run(c, false).verdict.active);
}

TEST(DutyVerdict, TorqueWhereTheCurveRatesNoneCountsAsTheUnratedRatio) {
  ia::Config c = config(false);
  c.motor.ratings.continuous = {{0.0, 100.0}, {100.0, 100.0}};  // nothing rated above 100 rad/s
  const ia::Results r = run(c, false);
  const auto& s = find(r, "s1_rms");
  EXPECT_FALSE(s.meets);
  EXPECT_GT(s.value, 10.0);
  EXPECT_TRUE(std::isfinite(s.value));
}

TEST(DutyVerdict, LongRunOfSteadyFramesKeepsAnExactWindow) {
  // 20 000 frames of 10 ms: the ring drops old rows; a 1 s pulse of 2·T_curve inside a 30 s
  // window gives sqrt((1·4 + 29·0.25)/30) against a base of T_curve/2.
  ia::Config c;
  c.wheel_names = {"1L", "1R"};
  c.motor.ratings.short_time = {
      {core::ShortTimeKind::kPeakSeconds, 30.0, {{0.0, 500.0}, {100.0, 100.0}}}};
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c = {40.0, 40.0};
  for (int i = 1; i <= 20000; ++i) {
    f.t_s = i * 0.01;
    f.dt_s = 0.01;
    f.motors.assign(2, {});
    const bool pulse = i > 10000 && i <= 10100;
    f.motors[0].torque_nm = pulse ? 200.0 : 50.0;
    f.motors[1].torque_nm = 50.0;
    f.motors[0].speed_radps = f.motors[1].speed_radps = 50.0;
    a.add(f);
  }
  const auto& v = a.finish().verdict.criteria;
  const auto it =
      std::find_if(v.begin(), v.end(), [](const auto& x) { return x.key == "peak_30s"; });
  ASSERT_NE(it, v.end());
  EXPECT_NEAR(it->value, std::sqrt((1.0 * 4.0 + 29.0 * 0.25) / 30.0), 1e-9);
}

TEST(DutyVerdict, WorstWindowMayStartOnAFrameBoundaryAndEndInsideAFrame) {
  // x = T/T_curve = 2 over (0, 1], then 0 over (1, 2] and (2, 4]; a 1.5 s window is worst at
  // [0, 1.5]: sqrt(2²·1/1.5). Windows ending only at frame ends would find [0.5, 2]:
  // sqrt(4·0.5/1.5).
  ia::Config c;
  c.wheel_names = {"1L", "1R"};
  c.motor.ratings.short_time = {{core::ShortTimeKind::kS2, 1.5, {{0.0, 500.0}, {100.0, 100.0}}}};
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c = {40.0, 40.0};
  const std::vector<double> t = {1.0, 2.0, 4.0}, dt = {1.0, 1.0, 2.0}, torque = {200.0, 0.0, 0.0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.t_s = t[i];
    f.dt_s = dt[i];
    f.motors.assign(2, {});
    f.motors[0].torque_nm = torque[i];
    f.motors[0].speed_radps = f.motors[1].speed_radps = 10.0;
    a.add(f);
  }
  const auto v = a.finish().verdict.criteria;
  ASSERT_EQ(v.front().key, "s2_1.5s");  // named by its duration
  EXPECT_NEAR(v.front().value, std::sqrt(4.0 / 1.5), 1e-12);
  EXPECT_NEAR(v.front().t_s, 1.5, 1e-12);
}
