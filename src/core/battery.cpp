// Traction battery (docs/model.md §8).
#include "core/battery.hpp"

#include <algorithm>
#include <cmath>

#include "core/motor_loss.hpp"
#include "core/state_view.hpp"
#include "core/vehicle_model.hpp"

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

double battery_ocv_min_v(const BatteryDef& b, double soc_lo, double soc_hi) {
  double v = std::min(battery_ocv_v(b, soc_lo), battery_ocv_v(b, soc_hi));
  for (std::size_t i = 0; i < b.ocv_soc.size(); ++i)
    if (b.ocv_soc[i] > soc_lo && b.ocv_soc[i] < soc_hi) v = std::min(v, b.ocv_v[i]);
  return v;
}

BatteryPower battery_power(const BatteryDef& b, double terminal_w, double soc) {
  BatteryPower p;
  if (b.loss_model == BatteryDef::LossModel::kRoundTrip) {
    const double e = std::sqrt(b.round_trip_efficiency);
    p.internal_w = terminal_w > 0.0 ? terminal_w / e : terminal_w * e;
  } else {
    const double v = battery_ocv_v(b, soc), r = b.internal_resistance_ohm;
    // Beyond V²/(4R) the terminal cannot deliver: validation keeps the discharge limit below it,
    // and a demand the limits cannot hold stops the run before its frame (sim/stop_rules.hpp
    // BatteryEmptyStop). The matched-load current is the most there is.
    const double disc = std::max(v * v - 4.0 * r * terminal_w, 0.0);
    // (V − √disc)/(2R) written without cancellation: 2 P_t / (V + √disc).
    const double current_a = 2.0 * terminal_w / (v + std::sqrt(disc));
    p.internal_w = v * current_a;
  }
  p.loss_w = p.internal_w - terminal_w;
  return p;
}

namespace {

// The largest terminal power whose storage power is at most `internal_w` (> 0, discharging) at
// open-circuit voltages of at least `v_lo` [W]: round trip √η P_i; internal resistance
// P_t = P_i − P_i² R / V² (P_i = V I, P_t = V I − I² R), at most the matched load V²/(4R), and
// lowest at the lowest voltage (P_i grows as V falls at a given P_t).
double terminal_for_internal_w(const BatteryDef& b, double internal_w, double v_lo) {
  if (b.loss_model == BatteryDef::LossModel::kRoundTrip)
    return internal_w * std::sqrt(b.round_trip_efficiency);
  const double r = b.internal_resistance_ohm;
  if (internal_w >= v_lo * v_lo / (2.0 * r)) return v_lo * v_lo / (4.0 * r);
  return internal_w - internal_w * internal_w * r / (v_lo * v_lo);
}

}  // namespace

BatteryLimits battery_frame_limits(const BatteryDef& b, double soc, double frame_s) {
  BatteryLimits l;
  const double above_min_j = b.capacity_j * std::max(soc - b.soc_min, 0.0);
  const double v_lo = b.loss_model == BatteryDef::LossModel::kInternalResistance
                          ? battery_ocv_min_v(b, b.soc_min, std::max(soc, b.soc_min))
                          : 0.0;
  l.discharge_w =
      std::min(b.max_discharge_power_w, terminal_for_internal_w(b, above_min_j / frame_s, v_lo));
  const double room_j = b.capacity_j * std::max(1.0 - soc, 0.0);
  l.charge_w = soc < b.soc_max ? std::min(b.max_charge_power_w, room_j / frame_s) : 0.0;
  return l;
}

double battery_torque_factor(const VehicleDef& v, const BatteryLimits& limits, int n_motors,
                             const double* torque_nm, const double* omega_motor_radps) {
  return battery_torque_factor(
      v, limits, n_motors, torque_nm, omega_motor_radps,
      [&v](int, double t, double w) { return motor_loss(v.motor, t, w).total_w; });
}

double battery_idle_demand_w(const VehicleModel& m, const StateView& y) {
  const VehicleDef& v = m.def();
  double p = v.battery.auxiliary_power_w;
  const std::vector<WheelInfo>& wheels = m.wheels();
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    if (wheels[i].motor < 0) continue;
    const double w_motor = v.gear.ratio * y.wheel_omega_radps(static_cast<int>(i));
    p += motor_electrical_power_w(0.0, w_motor,
                                  m.drive_loss_w(y.data(), wheels[i].motor, 0.0, w_motor));
  }
  return p;
}

}  // namespace iwdsim::core
