// Keyboard driving: steering build-up and return, pedal ramps (docs/input.md, Keyboard).
#include "input/keyboard.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace iwdsim::input {

namespace {

double ramp(double x, bool up, double rise_per_s, double fall_per_s, double dt_s) {
  return up ? std::min(1.0, x + rise_per_s * dt_s) : std::max(0.0, x - fall_per_s * dt_s);
}

double clip(double x, double lo, double hi) {
  return std::isnan(x) ? 0.0 : std::clamp(x, lo, hi);
}

}  // namespace

KeyboardModel::KeyboardModel(KeyboardParams p) : p_(p) {
  for (double r : {p_.steer_rate_per_s, p_.steer_return_rate_per_s, p_.throttle_rise_per_s,
                   p_.throttle_fall_per_s, p_.brake_rise_per_s, p_.brake_fall_per_s})
    if (!(std::isfinite(r) && r > 0.0))
      throw std::invalid_argument("keyboard rates must be positive and finite [1/s]");
}

void KeyboardModel::step(const KeyState& keys, double dt_s) {
  if (!(dt_s > 0.0)) return;
  const int dir = (keys.right ? 1 : 0) - (keys.left ? 1 : 0);
  if (dir == 0 || steer_ * dir < 0.0) {
    // Towards the centre at the return rate; a held opposite key takes over once it is reached.
    const double t_centre = std::abs(steer_) / p_.steer_return_rate_per_s;
    if (dt_s <= t_centre) {
      steer_ -= std::copysign(p_.steer_return_rate_per_s * dt_s, steer_);
    } else {
      steer_ = dir * std::min(1.0, p_.steer_rate_per_s * (dt_s - t_centre));
    }
  } else {
    steer_ = std::clamp(steer_ + dir * p_.steer_rate_per_s * dt_s, -1.0, 1.0);
  }
  if (steer_ == 0.0) steer_ = 0.0;  // no −0
  throttle_ = ramp(throttle_, keys.throttle, p_.throttle_rise_per_s, p_.throttle_fall_per_s, dt_s);
  brake_ = ramp(brake_, keys.brake, p_.brake_rise_per_s, p_.brake_fall_per_s, dt_s);
}

void KeyboardModel::seed(double steer, double throttle, double brake) {
  steer_ = clip(steer, -1.0, 1.0);
  throttle_ = clip(throttle, 0.0, 1.0);
  brake_ = clip(brake, 0.0, 1.0);
}

Controls KeyboardModel::controls() const {
  Controls c;
  c.steer = steer_;
  c.throttle = throttle_;
  c.brake = brake_;
  return c;
}

}  // namespace iwdsim::input
