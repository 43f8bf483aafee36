// Track smoothing (docs/routes.md §8.2): uniform resampling, Savitzky–Golay filters, curvature
// and grade of the smoothed curve, resampling on the road grid.
#include "road/track_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace iwdsim::road {

namespace {

// Route files' limits (docs/model.md §6.3): |k| <= 1 1/m, |grade| < 1; the smoothed values are
// clipped to them (a hairpin of GPS noise can exceed either).
constexpr double kMaxCurvature_per_m = 1.0;
constexpr double kMaxGrade = 0.99;

// Solves the small dense system a·w = b (a row-major m×m) by Gaussian elimination with partial
// pivoting; a is a Gram matrix of a full-rank design, so no pivot vanishes.
std::vector<double> solve(std::vector<double> a, std::vector<double> b) {
  const std::size_t m = b.size();
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < m; ++r)
      if (std::abs(a[r * m + c]) > std::abs(a[piv * m + c])) piv = r;
    for (std::size_t k = 0; k < m; ++k) std::swap(a[c * m + k], a[piv * m + k]);
    std::swap(b[c], b[piv]);
    for (std::size_t r = c + 1; r < m; ++r) {
      const double q = a[r * m + c] / a[c * m + c];
      for (std::size_t k = c; k < m; ++k) a[r * m + k] -= q * a[c * m + k];
      b[r] -= q * b[c];
    }
  }
  std::vector<double> w(m);
  for (std::size_t c = m; c-- > 0;) {
    double v = b[c];
    for (std::size_t k = c + 1; k < m; ++k) v -= a[c * m + k] * w[k];
    w[c] = v / a[c * m + c];
  }
  return w;
}

// Linear interpolation of the columns `cols` of samples at `s` (strictly or weakly increasing)
// onto `at`; the search index moves forward only (both increase).
template <class Get, class Put>
void resample(const std::vector<double>& s, const std::vector<double>& at, Get get, Put put) {
  std::size_t i = 0;
  for (std::size_t j = 0; j < at.size(); ++j) {
    while (i + 2 < s.size() && s[i + 1] < at[j]) ++i;
    const double span = s[i + 1] - s[i];
    const double w = span > 0.0 ? std::clamp((at[j] - s[i]) / span, 0.0, 1.0) : 0.0;
    put(j, i, w, get);
  }
}

struct Uniform {  // the track resampled uniformly over its plan-view chord length
  std::vector<double> x, y, z, mu, f;
  double h_m = 0.0;
};

Uniform resample_uniform(const std::vector<TrackPoint>& pts, const std::vector<double>& u,
                         double step_m) {
  Uniform r;
  const double length = u.back();
  const auto m = static_cast<std::size_t>(std::max(2.0, std::ceil(length / step_m)));
  r.h_m = length / static_cast<double>(m);
  std::vector<double> at(m + 1);
  for (std::size_t k = 0; k <= m; ++k) at[k] = static_cast<double>(k) * r.h_m;
  at[m] = length;
  for (auto* v : {&r.x, &r.y, &r.z, &r.mu, &r.f}) v->resize(m + 1);
  resample(u, at, pts, [&](std::size_t j, std::size_t i, double w, const auto& p) {
    const TrackPoint &a = p[i], &b = p[i + 1];
    r.x[j] = a.x_m + w * (b.x_m - a.x_m);
    r.y[j] = a.y_m + w * (b.y_m - a.y_m);
    r.z[j] = a.z_m + w * (b.z_m - a.z_m);
    // A point's surface holds until the next point (the next one's from it on).
    const TrackPoint& held = w < 1.0 ? a : b;
    r.mu[j] = held.mu;
    r.f[j] = held.f;
  });
  return r;
}

// Half-window in samples for a window of `window_m`, at least enough for `degree`, at most the
// track's.
std::size_t half_window(double window_m, double h_m, int degree, std::size_t samples) {
  const auto want = static_cast<std::size_t>(std::max(0.0, std::round(window_m / (2.0 * h_m))));
  const std::size_t least = static_cast<std::size_t>(degree + 1) / 2;
  return std::min(std::max(want, least), (samples - 1) / 2);
}

}  // namespace

namespace {

// The least-squares polynomial fit of one window: the design matrix of τ = (j − c)/c ∈ [−1, 1]
// (c the centre; scaled so that the Gram matrix stays well conditioned) and its Gram matrix, the
// same for every sample of the window; the weights of one sample need one small solve.
class WindowFit {
 public:
  WindowFit(std::size_t n, int degree) : n_(n), m_(static_cast<std::size_t>(degree + 1)) {
    c_ = 0.5 * static_cast<double>(n - 1);
    design_.resize(n * m_);
    gram_.assign(m_ * m_, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      const double t = (static_cast<double>(j) - c_) / c_;
      double p = 1.0;
      for (std::size_t k = 0; k < m_; ++k, p *= t) design_[j * m_ + k] = p;
    }
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t a = 0; a < m_; ++a)
        for (std::size_t b = 0; b < m_; ++b)
          gram_[a * m_ + b] += design_[j * m_ + a] * design_[j * m_ + b];
  }
  // Weights of the deriv-th derivative at sample `at`, per unit sample spacing.
  std::vector<double> weights(int deriv, std::size_t at) const {
    std::vector<double> e(m_, 0.0);  // e_k = d^deriv/dτ^deriv τ^k at the sample
    const double t0 = (static_cast<double>(at) - c_) / c_;
    for (std::size_t k = static_cast<std::size_t>(deriv); k < m_; ++k) {
      double v = 1.0;
      for (std::size_t q = 0; q < static_cast<std::size_t>(deriv); ++q)
        v *= static_cast<double>(k - q);
      e[k] = v * std::pow(t0, static_cast<double>(k) - deriv);
    }
    const std::vector<double> w = solve(gram_, e);
    const double per_sample = std::pow(1.0 / c_, deriv);  // dτ/dj = 1/c
    std::vector<double> out(n_);
    for (std::size_t j = 0; j < n_; ++j) {
      double v = 0.0;
      for (std::size_t k = 0; k < m_; ++k) v += design_[j * m_ + k] * w[k];
      out[j] = v * per_sample;
    }
    return out;
  }

 private:
  std::size_t n_, m_;
  double c_ = 0.0;
  std::vector<double> design_, gram_;
};

}  // namespace

std::vector<double> savitzky_golay_weights(std::size_t n, int degree, int deriv, std::size_t at) {
  if (!(degree >= deriv && deriv >= 0 && n > static_cast<std::size_t>(degree) && at < n))
    throw std::invalid_argument("savitzky_golay_weights: need n > degree >= deriv >= 0, at < n");
  return WindowFit(n, degree).weights(deriv, at);
}

std::vector<double> savitzky_golay(const std::vector<double>& y, std::size_t half, int degree,
                                   int deriv, double h_m) {
  const std::size_t n = 2 * half + 1, len = y.size();
  if (len < n || !(degree >= deriv && deriv >= 0 && n > static_cast<std::size_t>(degree)))
    throw std::invalid_argument("savitzky_golay: need samples >= window > degree >= deriv >= 0");
  const WindowFit fit(n, degree);
  const double scale = std::pow(1.0 / h_m, deriv);
  std::vector<double> out(len);
  const std::vector<double> mid = fit.weights(deriv, half);
  for (std::size_t i = half; i + half < len; ++i) {
    double v = 0.0;
    const double* row = y.data() + (i - half);
    for (std::size_t j = 0; j < n; ++j) v += mid[j] * row[j];
    out[i] = v * scale;
  }
  for (std::size_t i = 0; i < half; ++i) {  // the ends: the end windows' polynomials
    const std::vector<double> wl = fit.weights(deriv, i), wr = fit.weights(deriv, n - 1 - i);
    double l = 0.0, r = 0.0;
    for (std::size_t j = 0; j < n; ++j) l += wl[j] * y[j], r += wr[j] * y[len - n + j];
    out[i] = l * scale;
    out[len - 1 - i] = r * scale;
  }
  return out;
}

SmoothedTrack smooth_track(const std::vector<TrackPoint>& points, const SmoothingParams& p) {
  SmoothedTrack t;
  std::vector<TrackPoint> pts;
  std::vector<double> u;  // plan-view chord length at each kept point [m]
  for (const TrackPoint& q : points) {
    const double d = pts.empty() ? 0.0 : std::hypot(q.x_m - pts.back().x_m, q.y_m - pts.back().y_m);
    if (!pts.empty() && d < kDuplicateDistance_m) {
      ++t.dropped_duplicates;
      continue;
    }
    u.push_back(pts.empty() ? 0.0 : u.back() + d);
    pts.push_back(q);
  }
  if (pts.size() < 2 || !(u.back() >= 2.0 * p.step_m))
    throw std::invalid_argument("smooth_track: a track shorter than two steps");
  t.raw_length_m = u.back();
  const Uniform r = resample_uniform(pts, u, p.step_m);
  const std::size_t len = r.x.size();
  const int degree = std::min<int>(p.degree, static_cast<int>(len) - 1);
  const std::size_t hp = half_window(p.window_m, r.h_m, degree, len);
  const std::size_t hz = half_window(p.elevation_window_m, r.h_m, degree, len);
  t.window_samples = 2 * hp + 1;
  t.elevation_window_samples = 2 * hz + 1;
  const auto x1 = savitzky_golay(r.x, hp, degree, 1, r.h_m);
  const auto x2 = savitzky_golay(r.x, hp, degree, 2, r.h_m);
  const auto y1 = savitzky_golay(r.y, hp, degree, 1, r.h_m);
  const auto y2 = savitzky_golay(r.y, hp, degree, 2, r.h_m);
  const auto z0 = savitzky_golay(r.z, hz, degree, 0, r.h_m);
  const auto z1 = savitzky_golay(r.z, hz, degree, 1, r.h_m);
  std::vector<double> s(len, 0.0), k(len), g(len);
  for (std::size_t i = 0; i < len; ++i) {
    const double v = std::hypot(x1[i], y1[i]);  // d(plan arc length)/du
    const double kk = v > 0.0 ? (x1[i] * y2[i] - y1[i] * x2[i]) / (v * v * v) : 0.0;
    k[i] = std::clamp(kk, -kMaxCurvature_per_m, kMaxCurvature_per_m);
    g[i] = v > 0.0 ? std::clamp(z1[i] / v, -kMaxGrade, kMaxGrade) : 0.0;
    if (i > 0) {
      s[i] = s[i - 1] + 0.5 * r.h_m * (v + std::hypot(x1[i - 1], y1[i - 1]));
      t.gain_m += std::max(0.0, z0[i] - z0[i - 1]);
    }
  }
  t.length_m = s.back();
  // The table on the road grid: k·step_m from 0, and the end.
  for (double at = 0.0; at < t.length_m; at = static_cast<double>(t.s_m.size()) * p.step_m)
    t.s_m.push_back(at);
  t.s_m.push_back(t.length_m);
  t.road.resize(t.s_m.size());
  resample(s, t.s_m, 0, [&](std::size_t j, std::size_t i, double w, int) {
    core::RoadPoint& q = t.road[j];
    q.curvature_per_m = k[i] + w * (k[i + 1] - k[i]);
    q.grade = g[i] + w * (g[i + 1] - g[i]);
    q.mu = w < 0.5 ? r.mu[i] : r.mu[i + 1];
    q.f = w < 0.5 ? r.f[i] : r.f[i + 1];
  });
  return t;
}

std::unique_ptr<core::TableRoute> to_table_route(const SmoothedTrack& t, double mu, double f) {
  std::vector<core::RoadPoint> pts = t.road;
  for (core::RoadPoint& q : pts) {
    if (std::isnan(q.mu)) q.mu = mu;
    if (std::isnan(q.f)) q.f = f;
  }
  return std::make_unique<core::TableRoute>(t.s_m, std::move(pts));
}

}  // namespace iwdsim::road
