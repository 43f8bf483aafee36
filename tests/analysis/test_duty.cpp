// Tests of the streaming duty analysis (docs/report.md §1) against brute force and closed forms.
// Moving windows vs direct integration, constant duty, histogram and energy sums, regions, radiator
// need.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/duty.hpp"
#include "core/motor.hpp"
#include "core/units.hpp"

namespace ia = iwdsim::analysis;

namespace {

ia::Config two_motor_config(std::vector<double> windows) {
  ia::Config c;
  c.wheel_names = {"1L", "1R"};
  c.windows_s = std::move(windows);
  c.sustained_window_s = c.windows_s.back();
  c.coolant_mdot_c_wpk = iwdsim::core::lpm_to_m3ps(40.0) * 1045.0 * 3450.0;
  return c;
}

/// Piecewise-constant duty: value i holds over (t_i − dt_i, t_i].
struct Duty {
  std::vector<double> t, dt;
  std::vector<std::vector<ia::MotorSample>> m;
};

Duty random_duty(int n, bool random_dt, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), udt(0.005, 0.015);
  Duty d;
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dt = random_dt ? udt(rng) : 0.01;
    t += dt;
    d.t.push_back(t);
    d.dt.push_back(dt);
    std::vector<ia::MotorSample> ms(2);
    for (auto& s : ms) {
      s.torque_nm = 1000.0 * u(rng);
      s.speed_radps = 200.0 * (1.0 + u(rng));
      s.loss_w = 2000.0 * (1.0 + u(rng));
      s.elec_power_w = s.torque_nm * s.speed_radps + s.loss_w;
    }
    d.m.push_back(ms);
  }
  return d;
}

ia::Results analyse(const ia::Config& c, const Duty& d) {
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c = {40.0, 40.0};
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    f.t_s = d.t[i];
    f.dt_s = d.dt[i];
    f.motors = d.m[i];
    a.add(f);
  }
  return a.finish();
}

/// Brute force: max over window ends t_k (with a full window) of (1/W)∫ x dt, by overlap lengths.
double brute_max_mean(const Duty& d, double W, const std::function<double(std::size_t)>& x) {
  double best = -1e300;
  const double t0 = d.t[0] - d.dt[0];
  for (std::size_t k = 0; k < d.t.size(); ++k) {
    const double a = d.t[k] - W;
    if (a < t0 - 1e-9 * W) continue;
    double integral = 0.0;
    for (std::size_t i = k + 1; i-- > 0;) {
      const double lo = d.t[i] - d.dt[i], hi = d.t[i];
      if (hi <= a) break;
      integral += x(i) * (hi - std::max(lo, a));
    }
    best = std::max(best, integral / W);
  }
  return best;
}

}  // namespace

class MovingWindow : public ::testing::TestWithParam<bool> {};

TEST_P(MovingWindow, EqualsBruteForceOnRandomDuty) {
  const bool random_dt = GetParam();
  const std::vector<double> windows{0.05, 0.5, 3.33, 10.0, 30.0};
  const auto c = two_motor_config(windows);
  const Duty d = random_duty(5000, random_dt, random_dt ? 7u : 3u);
  const ia::Results r = analyse(c, d);
  double worst = 0.0;
  for (std::size_t wi = 0; wi < windows.size(); ++wi) {
    for (std::size_t m = 0; m < 2; ++m) {
      const double rms = std::sqrt(brute_max_mean(d, windows[wi], [&](std::size_t i) {
        return d.m[i][m].torque_nm * d.m[i][m].torque_nm;
      }));
      const double loss =
          brute_max_mean(d, windows[wi], [&](std::size_t i) { return d.m[i][m].loss_w; });
      const auto& fig = r.motors[m].windows[wi];
      EXPECT_TRUE(fig.full);
      worst = std::max({worst, std::fabs(fig.max_rms_torque_nm - rms) / rms,
                        std::fabs(fig.max_mean_loss_w - loss) / loss});
    }
    // axle 1 = sum of both motors
    const double rms_axle = std::sqrt(brute_max_mean(d, windows[wi], [&](std::size_t i) {
      const double t = d.m[i][0].torque_nm + d.m[i][1].torque_nm;
      return t * t;
    }));
    worst =
        std::max(worst, std::fabs(r.axles[0].windows[wi].max_rms_torque_nm - rms_axle) / rms_axle);
  }
  std::printf("moving window vs brute force (random dt %d): worst relative residual %.3e\n",
              random_dt, worst);
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(UniformAndRandomFrames, MovingWindow, ::testing::Bool());

TEST(DutyAnalyzer, ConstantDutyGivesSameValueForEveryWindow) {
  auto c = two_motor_config({10.0, 30.0, 60.0, 600.0, 1800.0});
  Duty d;
  for (int i = 1; i <= 12000; ++i) {  // 120 s: the 600 s and 1800 s windows never fill
    d.t.push_back(0.01 * i);
    d.dt.push_back(0.01);
    d.m.push_back({{400.0, 100.0, 1500.0, 41500.0}, {-300.0, 100.0, 900.0, -29100.0}});
  }
  const ia::Results r = analyse(c, d);
  double worst = 0.0;
  for (const auto& w : r.motors[0].windows) {
    worst = std::max(
        {worst, std::fabs(w.max_rms_torque_nm - 400.0), std::fabs(w.max_mean_loss_w - 1500.0)});
  }
  for (const auto& w : r.motors[1].windows)
    worst = std::max(
        {worst, std::fabs(w.max_rms_torque_nm - 300.0), std::fabs(w.max_mean_loss_w - 900.0)});
  std::printf("constant duty: worst deviation over windows %.3e\n", worst);
  EXPECT_LT(worst, 1e-8);
  EXPECT_TRUE(r.motors[0].windows[2].full);
  EXPECT_FALSE(r.motors[0].windows[3].full);
  EXPECT_NEAR(r.motors[0].rms_torque_nm, 400.0, 1e-8);
  EXPECT_NEAR(r.axles[0].rms_torque_nm, 100.0, 1e-8);
  EXPECT_NEAR(r.cooling.sustained_heat_w, 2400.0, 1e-8);
  EXPECT_FALSE(r.cooling.sustained_window_full);
}

TEST(DutyAnalyzer, HistogramTimeSumsToRunTimeAndEnergySharesAddUp) {
  auto c = two_motor_config({1.0, 10.0});
  Duty d = random_duty(4000, true, 11u);
  d.m[100][0].speed_radps = 1000.0;  // beyond ω_max: clamped into the edge, counted as outside
  d.m[100][0].torque_nm = 5000.0;
  d.m[100][0].elec_power_w = 5000.0 * 1000.0 + d.m[100][0].loss_w;
  const ia::Results r = analyse(c, d);
  const double run = d.t.back();
  double sum_all = 0.0;
  for (double s : r.histogram_all.seconds) sum_all += s;
  for (const auto& m : r.motors) {
    double sum = 0.0;
    for (double s : m.histogram.seconds) sum += s;
    std::printf("histogram %s: sum %.12f s, run %.12f s\n", m.name.c_str(), sum, run);
    EXPECT_NEAR(sum, run, 1e-9 * run);
    EXPECT_NEAR(m.share_idle + m.share_constant_torque + m.share_constant_power, 1.0, 1e-12);
  }
  EXPECT_NEAR(sum_all, run, 1e-9 * run);
  EXPECT_NEAR(r.motors[0].histogram.out_of_frame_s, d.dt[100], 1e-12);
  EXPECT_NEAR(r.duration_s, run, 1e-12);

  // Energy: independent sums of the samples; net electrical = traction − regen + loss.
  double traction = 0, regen = 0, loss = 0, elec = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i)
    for (const auto& s : d.m[i]) {
      const double p = s.torque_nm * s.speed_radps;
      (p > 0 ? traction : regen) += std::fabs(p) * d.dt[i];
      loss += s.loss_w * d.dt[i];
      elec += s.elec_power_w * d.dt[i];
    }
  double a_tr = 0, a_rg = 0, a_loss = 0, a_in = 0, a_out = 0;
  for (const auto& m : r.motors) {
    a_tr += m.traction_j;
    a_rg += m.regen_j;
    a_loss += m.loss_j;
    a_in += m.elec_drawn_j;
    a_out += m.elec_returned_j;
  }
  const double bal = (a_tr - a_rg + a_loss - r.elec_net_j) / elec;
  std::printf("energy: traction %.6e regen %.6e loss %.6e J, balance residual %.3e\n", a_tr, a_rg,
              a_loss, bal);
  EXPECT_NEAR(a_tr, traction, 1e-9 * traction);
  EXPECT_NEAR(a_rg, regen, 1e-9 * regen);
  EXPECT_NEAR(a_loss, loss, 1e-9 * loss);
  EXPECT_NEAR(r.elec_net_j, elec, 1e-9 * std::fabs(elec));
  EXPECT_NEAR(a_in - a_out, elec, 1e-9 * std::fabs(elec));
  EXPECT_LT(std::fabs(bal), 1e-9);
}

TEST(DutyAnalyzer, RegionSharesOfAConstructedDuty) {
  auto c = two_motor_config({1.0});
  const double corner = c.motor.max_power_w / c.motor.max_torque_nm;  // 62.5 rad/s
  const auto limit = [&](double w) { return iwdsim::core::motor_torque_limit_nm(c.motor, w); };
  Duty d;
  // 4 equal phases of 1000 frames: CT at limit; CP at limit; CP regen at half limit; idle.
  for (int i = 1; i <= 4000; ++i) {
    const int phase = (i - 1) / 1000;
    ia::MotorSample s;
    if (phase == 0) s = {limit(30.0), 30.0, 100.0, 0.0};
    if (phase == 1) s = {limit(200.0), 200.0, 100.0, 0.0};
    if (phase == 2) s = {-0.5 * limit(200.0), 200.0, 100.0, 0.0};
    if (phase == 3) s = {0.001, 300.0, 100.0, 0.0};
    d.t.push_back(0.01 * i);
    d.dt.push_back(0.01);
    d.m.push_back({s, s});
  }
  const ia::Results r = analyse(c, d);
  const auto& m = r.motors[0];
  std::printf("shares: idle %.4f ct %.4f cp %.4f regen %.4f limit %.4f (corner %.2f rad/s)\n",
              m.share_idle, m.share_constant_torque, m.share_constant_power, m.share_regen,
              m.share_at_limit, corner);
  EXPECT_NEAR(m.share_idle, 0.25, 1e-9);
  EXPECT_NEAR(m.share_constant_torque, 0.25, 1e-9);
  EXPECT_NEAR(m.share_constant_power, 0.5, 1e-9);
  EXPECT_NEAR(m.share_regen, 0.25, 1e-9);
  EXPECT_NEAR(m.share_at_limit, 0.5, 1e-9);
  EXPECT_NEAR(m.peak_torque_nm, 1000.0, 1e-9);
  EXPECT_NEAR(m.peak_power_w, 62500.0, 1e-6);
  EXPECT_NEAR(m.peak_regen_power_w, 31250.0, 1e-6);
}

TEST(DutyAnalyzer, RequiredRadiatorHoldsHottestOutletAtTargetInSteadyState) {
  // Unequal constant losses; integrate the loop of docs/model.md §4 with ε·C_min = the
  // requirement and check that the hottest motor outlet settles at the target.
  auto c = two_motor_config({10.0});
  c.wheel_names = {"1L", "1R", "2L", "2R"};
  c.ambient_c = 40.0;
  c.target_outlet_c = 65.0;
  const std::vector<double> q{3000.0, 2500.0, 1500.0, 1000.0};
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.t2_c.assign(4, 40.0);
  for (int i = 1; i <= 2000; ++i) {
    f.t_s = 0.01 * i;
    f.dt_s = 0.01;
    f.motors.clear();
    for (double qi : q) f.motors.push_back({100.0, 100.0, qi, 10000.0 + qi});
    a.add(f);
  }
  const ia::Results r = a.finish();
  const double E = r.cooling.required_eps_cmin_wpk;
  ASSERT_GT(E, 0.0);
  const double C = c.coolant_mdot_c_wpk, Ci = C / 4.0, rc = 1045.0 * 3450.0 * 1e-3;
  double T1 = 40, T3 = 40, T4 = 40;
  std::vector<double> T2(4, 40.0);
  const double h = 0.002;
  for (int i = 0; i < 2000000; ++i) {  // 4000 s of loop time, explicit Euler
    double sum = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      T2[k] += h * (Ci * (T1 - T2[k]) + q[k]) / (rc * 1.0);
      sum += Ci * T2[k];
    }
    const double nrad = E * (T3 - 40.0);
    const double dT1 = C * (T4 - T1) / (rc * 0.5), dT3 = (sum - C * T3) / (rc * 0.5),
                 dT4 = (C * (T3 - T4) - nrad) / (rc * 3.0);
    T1 += h * dT1;
    T3 += h * dT3;
    T4 += h * dT4;
  }
  std::printf("required eps*Cmin %.2f W/K: hottest outlet %.6f C (target 65)\n", E, T2[0]);
  EXPECT_NEAR(T2[0], 65.0, 1e-3);
  EXPECT_NEAR(r.cooling.sustained_heat_w, 8000.0, 1e-6);
  EXPECT_NEAR(r.cooling.sustained_motor_heat_w, 3000.0, 1e-6);
}

TEST(DutyAnalyzer, RunningAverageSettlesWhereTheClosedFormSays) {
  // Accelerate uniformly to v over t_a, then hold: v̄(t) = v (1 − t_a / (2 t)) for t > t_a.
  auto c = two_motor_config({1.0});
  c.running_average_points = 256;  // forces several bucket merges
  const double v = 10.0, ta = 10.0, T = 2000.0, dt = 0.01;
  ia::DutyAnalyzer a(c);
  ia::FrameSample f;
  f.motors.resize(2);
  f.t2_c.assign(2, 40.0);
  const int n = static_cast<int>(std::lround(T / dt));
  for (int i = 1; i <= n; ++i) {
    const double t = dt * i;
    f.t_s = t;
    f.dt_s = dt;
    f.speed_mps = t < ta ? v * t / ta : v;
    f.distance_m = t < ta ? 0.5 * v * t * t / ta : v * (t - 0.5 * ta);
    a.add(f);
  }
  const ia::Results r = a.finish();
  const double vf = v * (1 - ta / (2 * T));
  // Closed form: v̄ enters the lower band edge vf(1 − tol) at t* = ta / (2 (1 − (1 − tol) vf / v)).
  const double tstar = ta / (2.0 * (1.0 - (1.0 - 0.02) * vf / v));
  const double s_star = v * (tstar - 0.5 * ta);
  const double bucket_m = v * T / 256.0 * 2.0;  // one bucket of distance, with margin
  std::printf("settled at %.1f m, closed form %.1f m, bucket %.1f m\n",
              r.running_average.settled_distance_m, s_star, bucket_m);
  EXPECT_NEAR(r.running_average.final_mps, vf, 1e-9);
  EXPECT_GE(r.running_average.settled_distance_m, s_star - 1e-6);
  EXPECT_LE(r.running_average.settled_distance_m, s_star + bucket_m);
  EXPECT_TRUE(r.running_average.settled);
  EXPECT_LE(r.running_average.t_s.size(), 256u);
}

TEST(DutyAnalyzer, RejectsWrongMotorCountAndStandingTime) {
  ia::DutyAnalyzer a(two_motor_config({1.0}));
  ia::FrameSample f;
  f.t_s = 0.01;
  f.dt_s = 0.01;
  f.motors.resize(3);
  EXPECT_THROW(a.add(f), std::invalid_argument);
  f.motors.resize(2);
  a.add(f);
  EXPECT_THROW(a.add(f), std::invalid_argument);
}

// A copy (what a session snapshot holds) shares the stored rows with the original; each must
// go on as if it had been fed its own sequence from the start, whatever the other one adds.
TEST(DutyAnalyzer, CopiesTakenMidRunAreIndependent) {
  const ia::Config c = two_motor_config({2.0, 10.0, 25.0});
  const Duty a = random_duty(3000, true, 7), b = random_duty(3000, true, 8);
  const std::size_t split = 1500;  // inside a block of stored rows, not at its start
  Duty first_a = a, then_b = a;
  then_b.m.resize(split);
  then_b.t.resize(split);
  then_b.dt.resize(split);
  for (std::size_t i = split; i < b.t.size(); ++i) {  // b's values, continuing a's clock
    then_b.t.push_back(then_b.t.back() + b.dt[i]);
    then_b.dt.push_back(b.dt[i]);
    then_b.m.push_back(b.m[i]);
  }
  ia::DutyAnalyzer live(c);
  ia::FrameSample f;
  f.t2_c = {40.0, 40.0};
  auto feed = [&f](ia::DutyAnalyzer& an, const Duty& d, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      f.t_s = d.t[i];
      f.dt_s = d.dt[i];
      f.motors = d.m[i];
      an.add(f);
    }
  };
  feed(live, first_a, 0, split);
  ia::DutyAnalyzer copy = live;
  for (std::size_t i = split; i < first_a.t.size(); ++i) {  // interleaved, as a drive goes
    feed(live, first_a, i, i + 1);
    feed(copy, then_b, i, i + 1);
  }
  const ia::Results ra = analyse(c, first_a), rb = analyse(c, then_b);
  const ia::Results la = live.finish(), cb = copy.finish();
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t w = 0; w < 3; ++w) {
      EXPECT_EQ(la.motors[m].windows[w].max_rms_torque_nm,
                ra.motors[m].windows[w].max_rms_torque_nm);
      EXPECT_EQ(cb.motors[m].windows[w].max_rms_torque_nm,
                rb.motors[m].windows[w].max_rms_torque_nm);
      EXPECT_EQ(cb.motors[m].windows[w].max_mean_loss_w, rb.motors[m].windows[w].max_mean_loss_w);
    }
    EXPECT_EQ(la.motors[m].rms_torque_nm, ra.motors[m].rms_torque_nm);
    EXPECT_EQ(cb.motors[m].rms_torque_nm, rb.motors[m].rms_torque_nm);
  }
  EXPECT_NE(la.motors[0].rms_torque_nm, cb.motors[0].rms_torque_nm);  // they did diverge
}

namespace {

ia::FrameSample temperatures(double t1, double t2a, double t2b, double t3, double t4) {
  ia::FrameSample f;
  f.motors.resize(2);
  f.t1_c = t1;
  f.t2_c = {t2a, t2b};
  f.t3_c = t3;
  f.t4_c = t4;
  return f;
}

}  // namespace

// A run shorter than its first frame reported the ambient (or, before, figures of nothing such as
// −273.15 °C) as its hottest coolant: the initial state is a sample of the maxima, and with no
// sample at all there is no temperature.
TEST(DutyAnalyzer, TheInitialStateIsASampleOfTheMaxima) {
  ia::Config c = two_motor_config({10.0});
  c.ambient_c = 40.0;
  {
    ia::DutyAnalyzer a(c);
    a.add_initial(temperatures(21.0, 22.0, 23.5, 24.0, 25.0));  // a loop started at 20-25 °C
    const ia::Results r = a.finish();
    EXPECT_EQ(r.cooling.max_motor_outlet_c, 23.5);
    EXPECT_EQ(r.cooling.max_t1_c, 21.0);
    EXPECT_EQ(r.cooling.max_t4_c, 25.0);
    EXPECT_EQ(r.frames, 0u);
  }
  {
    // A loop that only cools keeps its start as the maximum.
    ia::DutyAnalyzer a(c);
    a.add_initial(temperatures(60.0, 61.0, 62.0, 63.0, 64.0));
    ia::FrameSample f = temperatures(50.0, 51.0, 52.0, 53.0, 54.0);
    f.t_s = f.dt_s = 0.01;
    a.add(f);
    EXPECT_EQ(a.finish().cooling.max_motor_outlet_c, 62.0);
  }
  {
    ia::DutyAnalyzer a(c);
    const ia::Results r = a.finish();
    EXPECT_TRUE(std::isnan(r.cooling.max_motor_outlet_c)) << r.cooling.max_motor_outlet_c;
    EXPECT_TRUE(std::isnan(r.cooling.max_t3_c));
  }
}
