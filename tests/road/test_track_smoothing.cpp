// Track smoothing (docs/routes.md §8.2) against known truth: polynomials the Savitzky–Golay
// filter must reproduce exactly, a noisy circle whose radius must come back, a noisy sine
// profile whose elevation gain must come back, duplicates that must change nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "road/track_smoothing.hpp"

namespace iwdsim::road {
namespace {

constexpr double kPi = std::numbers::pi;

// A polynomial of the filter's degree is fitted exactly by every window, the end windows too:
// value, first and second derivative against the closed form.
TEST(SavitzkyGolay, ReproducesACubicAndItsDerivatives) {
  const double h = 0.5;
  std::vector<double> y(201);
  auto p = [](double t) { return 3.0 - 0.2 * t + 0.05 * t * t - 0.001 * t * t * t; };
  auto p1 = [](double t) { return -0.2 + 0.1 * t - 0.003 * t * t; };
  auto p2 = [](double t) { return 0.1 - 0.006 * t; };
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = p(h * static_cast<double>(i));
  double e0 = 0, e1 = 0, e2 = 0;
  const auto s0 = savitzky_golay(y, 20, 3, 0, h), s1 = savitzky_golay(y, 20, 3, 1, h),
             s2 = savitzky_golay(y, 20, 3, 2, h);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double t = h * static_cast<double>(i);
    e0 = std::max(e0, std::abs(s0[i] - p(t)));
    e1 = std::max(e1, std::abs(s1[i] - p1(t)));
    e2 = std::max(e2, std::abs(s2[i] - p2(t)));
  }
  std::printf("max error: value %.3g, slope %.3g, second derivative %.3g\n", e0, e1, e2);
  EXPECT_LT(e0, 1e-9);
  EXPECT_LT(e1, 1e-10);
  EXPECT_LT(e2, 1e-11);
}

// The weights of the smoothed value sum to 1 and those of a derivative to 0 (constants pass).
TEST(SavitzkyGolay, WeightsOfAConstant) {
  for (std::size_t at : {0u, 3u, 10u}) {
    double w0 = 0, w1 = 0;
    for (double w : savitzky_golay_weights(21, 4, 0, at)) w0 += w;
    for (double w : savitzky_golay_weights(21, 4, 1, at)) w1 += w;
    EXPECT_NEAR(w0, 1.0, 1e-12);
    EXPECT_NEAR(w1, 0.0, 1e-12);
  }
  EXPECT_THROW(savitzky_golay_weights(3, 3, 0, 0), std::invalid_argument);
}

// A circle of radius 100 m, a point every 5 m, N(0, 3 m) horizontal noise, seeds 1–10: the
// radius fitted to the smoothed curvature within 2 %. Noise of 3 m on points 5 m apart needs a
// long window: 150 m of degree 4 (a degree-4 fit's bias on a circle is O((W/2R)⁴), below 0.1 %
// here; the default 40 m window leaves loops of noise in the curve). The radius is 1/slope of
// the least-squares line through the heading ψ(s) = ∫k ds away from the ends (half a window);
// 1/mean(k) over the same span, which rests on the two end headings alone, is printed beside it.
TEST(TrackSmoothing, NoisyCircleRadius) {
  const double radius = 100.0, spacing = 5.0;
  const int n = static_cast<int>(std::round(2 * kPi * radius / spacing));
  SmoothingParams p;
  p.window_m = 150.0;
  p.degree = 4;
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 3.0);
    std::vector<TrackPoint> pts;
    for (int i = 0; i <= n; ++i) {
      const double a = 2 * kPi * i / n;  // counter-clockwise: turning left, k > 0
      pts.push_back({radius * std::cos(a) + noise(rng), radius * std::sin(a) + noise(rng), 0.0});
    }
    const SmoothedTrack t = smooth_track(pts, p);
    double psi = 0.0, sx = 0, sy = 0, sxx = 0, sxy = 0, sum_k = 0;
    int count = 0;
    for (std::size_t i = 0; i < t.s_m.size(); ++i) {
      if (i > 0)
        psi += 0.5 * (t.road[i].curvature_per_m + t.road[i - 1].curvature_per_m) *
               (t.s_m[i] - t.s_m[i - 1]);
      if (t.s_m[i] < 0.5 * p.window_m || t.s_m[i] > t.length_m - 0.5 * p.window_m) continue;
      const double s = t.s_m[i];
      sx += s, sy += psi, sxx += s * s, sxy += s * psi, sum_k += t.road[i].curvature_per_m;
      ++count;
    }
    const double r = (count * sxx - sx * sx) / (count * sxy - sx * sy);
    const double err = r / radius - 1.0;
    worst = std::max(worst, std::abs(err));
    std::printf("seed %2d: fitted radius %.2f m (%+.2f %%), 1/mean(k) %.2f m, length %.1f m\n",
                static_cast<int>(seed), r, 100 * err, count / sum_k, t.length_m);
  }
  std::printf("worst radius error %.2f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.02);
}

// The noise-free circle, a point every 5 m, defaults: curvature 1/R inside (the bias of a
// degree-3 fit, −0.07 (W/2R)², and the 5 m chords), and near it at the ends (one-sided fits).
TEST(TrackSmoothing, CleanCircleCurvature) {
  const double radius = 100.0;
  std::vector<TrackPoint> pts;
  for (int i = 0; i <= 126; ++i) {
    const double a = -2 * kPi * i / 126;  // clockwise: turning right, k < 0
    pts.push_back({radius * std::cos(a), radius * std::sin(a), 0.0});
  }
  const SmoothingParams p;
  const SmoothedTrack t = smooth_track(pts, p);
  double inside = 0.0, ends = 0.0;
  for (std::size_t i = 0; i < t.s_m.size(); ++i) {
    const double e = std::abs(t.road[i].curvature_per_m * radius + 1.0);
    const bool in = t.s_m[i] > 0.5 * p.window_m && t.s_m[i] < t.length_m - 0.5 * p.window_m;
    (in ? inside : ends) = std::max(in ? inside : ends, e);
  }
  std::printf(
      "max relative curvature error %.3g inside, %.3g at the ends; length %.3f m "
      "(circle %.3f m)\n",
      inside, ends, t.length_m, 2 * kPi * radius);
  EXPECT_LT(inside, 0.01);
  EXPECT_LT(ends, 0.05);
  EXPECT_NEAR(t.length_m, 2 * kPi * radius, 0.01 * 2 * kPi * radius);
}

// z = 20 sin(2πs / 2 km) over 10 km with 5 m of vertical noise, a point every 5 m: the gain of
// the smoothed profile within 5 % of the true 5 × 40 m = 200 m (peak to peak 40 m a period).
// Noise of 5 m needs an elevation window of half the wavelength (1000 m, degree 3: the noise-free
// profile then loses 1 % of its gain to the filter).
TEST(TrackSmoothing, ElevationGainOfANoisySine) {
  const double wavelength = 2000.0, amplitude = 20.0, length = 10000.0, spacing = 5.0;
  const double true_gain = 2 * amplitude * length / wavelength;
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 5.0);
    std::vector<TrackPoint> pts;
    for (double s = 0.0; s <= length + 1e-9; s += spacing)
      pts.push_back({s, 0.0, amplitude * std::sin(2 * kPi * s / wavelength) + noise(rng)});
    SmoothingParams p;
    p.elevation_window_m = 1000.0;
    const SmoothedTrack t = smooth_track(pts, p);
    double gmax = 0.0;  // grade against the true slope 2πA/λ cos(2πs/λ)
    for (std::size_t i = 0; i < t.s_m.size(); ++i) {
      const double truth =
          2 * kPi * amplitude / wavelength * std::cos(2 * kPi * t.s_m[i] / wavelength);
      gmax = std::max(gmax, std::abs(t.road[i].grade - truth));
    }
    const double err = t.gain_m / true_gain - 1.0;
    worst = std::max(worst, std::abs(err));
    std::printf("seed %d: gain %.1f m of %.0f m (%+.2f %%), max grade error %.4f\n",
                static_cast<int>(seed), t.gain_m, true_gain, 100 * err, gmax);
  }
  EXPECT_LT(worst, 0.05);
}

// Repeated points (a stop at a light) are dropped and change nothing.
TEST(TrackSmoothing, DuplicatePointsChangeNothing) {
  std::vector<TrackPoint> pts, dup;
  for (int i = 0; i <= 100; ++i) {
    const TrackPoint p{5.0 * i, 0.001 * i * i, 0.1 * i};
    pts.push_back(p);
    dup.push_back(p);
    if (i % 10 == 3) dup.insert(dup.end(), 4, p);
  }
  const SmoothedTrack a = smooth_track(pts, SmoothingParams{}), b = smooth_track(dup, {});
  EXPECT_EQ(b.dropped_duplicates, 40u);
  ASSERT_EQ(a.s_m, b.s_m);
  for (std::size_t i = 0; i < a.road.size(); ++i) {
    EXPECT_EQ(a.road[i].curvature_per_m, b.road[i].curvature_per_m);
    EXPECT_EQ(a.road[i].grade, b.road[i].grade);
  }
}

// The table lies on the road grid (k · 0.5 m) and ends at the smoothed length.
TEST(TrackSmoothing, TableOnTheRoadGrid) {
  std::vector<TrackPoint> pts = {{0, 0, 0}, {10.3, 0, 1.03}, {20.7, 0, 2.07}};
  const SmoothedTrack t = smooth_track(pts, SmoothingParams{});
  for (std::size_t i = 0; i + 1 < t.s_m.size(); ++i)
    EXPECT_EQ(t.s_m[i], 0.5 * static_cast<double>(i));
  EXPECT_DOUBLE_EQ(t.s_m.back(), t.length_m);
  EXPECT_NEAR(t.length_m, 20.7, 1e-9);
  const auto route = to_table_route(t, 0.6, 0.02);
  EXPECT_NEAR(route->at(5.0).grade, 0.1, 1e-9);
  EXPECT_EQ(route->at(5.0).mu, 0.6);
  EXPECT_THROW(smooth_track({{0, 0, 0}, {0.2, 0, 0}}, SmoothingParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace iwdsim::road
