// Normal wheel loads by the load plane (docs/model.md §1.1).
#include "core/loads.hpp"

#include <cmath>

namespace iwdsim::core {

namespace {

// Solves A c = b (3x3) by Cramer's rule; returns false when singular.
bool solve3(const double a[3][3], const double b[3], double c[3]) {
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  double scale = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double v = std::fabs(a[i][j]);
      if (v > scale) scale = v;  // not std::fmax, a library call here
    }
  if (!(std::fabs(det) > 1e-12 * scale * scale * scale)) return false;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? b[i] : a[i][j];
    c[k] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
           det;
  }
  return true;
}

}  // namespace

int solve_normal_loads(std::size_t n, const double* x, const double* y, const double* gx,
                       const double* gy, double weight_n, double h, double* normal) {
  constexpr std::size_t kMaxWheels = 64;
  bool active[kMaxWheels];
  for (std::size_t i = 0; i < n; ++i) active[i] = true;
  int lifted = 0;
  for (std::size_t pass = 0; pass <= n; ++pass) {
    double a[3][3] = {};
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) continue;
      const double row[3] = {1.0, x[i] + h * gx[i], y[i] + h * gy[i]};
      const double col[3] = {1.0, x[i], y[i]};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a[r][c] += row[r] * col[c];
    }
    const double b[3] = {weight_n, 0.0, 0.0};
    double c[3];
    if (!solve3(a, b, c)) {
      // Rollover: keep the last loads, scaled so that they still carry the weight.
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        sum += normal[i] = active[i] ? std::fmax(normal[i], 0.0) : 0.0;
      for (std::size_t i = 0; i < n; ++i)
        normal[i] = sum > 0 ? normal[i] * weight_n / sum : weight_n / double(n);
      return lifted;
    }
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) {
        normal[i] = 0.0;
        continue;
      }
      normal[i] = c[0] + c[1] * x[i] + c[2] * y[i];
      if (normal[i] < 0.0) {
        active[i] = false;
        normal[i] = 0.0;
        ++lifted;
        changed = true;
      }
    }
    if (!changed) return lifted;
  }
  return lifted;
}

}  // namespace iwdsim::core
