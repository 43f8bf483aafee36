// Traction battery (docs/model.md §8).
#include "core/battery.hpp"

#include <algorithm>
#include <cmath>

namespace iwdsim::core {

double battery_ocv_v(const BatteryDef& b, double soc) {
  const std::vector<double>& s = b.ocv_soc;
  const std::vector<double>& v = b.ocv_v;
  if (soc <= s.front()) return v.front();
  if (soc >= s.back()) return v.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), soc) - s.begin()) - 1;
  const double w = (soc - s[i]) / (s[i + 1] - s[i]);
  return (1.0 - w) * v[i] + w * v[i + 1];
}

BatteryPower battery_power(const BatteryDef& b, double terminal_w, double soc) {
  BatteryPower p;
  if (b.loss_model == BatteryDef::LossModel::kRoundTrip) {
    const double e = std::sqrt(b.round_trip_efficiency);
    p.internal_w = terminal_w > 0.0 ? terminal_w / e : terminal_w * e;
  } else {
    const double v = battery_ocv_v(b, soc), r = b.internal_resistance_ohm;
    // Beyond V²/(4R) the terminal cannot deliver (validation keeps the discharge limit below
    // it); the matched-load current is then the most there is.
    const double disc = std::max(v * v - 4.0 * r * terminal_w, 0.0);
    // (V − √disc)/(2R) written without cancellation: 2 P_t / (V + √disc).
    const double current_a = 2.0 * terminal_w / (v + std::sqrt(disc));
    p.internal_w = v * current_a;
  }
  p.loss_w = p.internal_w - terminal_w;
  return p;
}

}  // namespace iwdsim::core
