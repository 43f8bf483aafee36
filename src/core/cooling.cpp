// Cooling loop, paper eq. (3), radiator by ε-NTU (docs/model.md §4).
#include "core/cooling.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace iwdsim::core {

double effectiveness_crossflow_unmixed(double ntu, double z) {
  if (ntu <= 0.0) return 0.0;
  if (z <= 1e-12) return 1.0 - std::exp(-ntu);  // limit Z → 0
  return 1.0 - std::exp(std::pow(ntu, 0.22) / z * (std::exp(-z * std::pow(ntu, 0.78)) - 1.0));
}

double radiator_eps_cmin_wpk(const CoolingDef& d, double air_density_kgpm3, double speed_mps,
                             double c_coolant) {
  const double mdot_air = d.fan_air_flow_kgps +
                          air_density_kgpm3 * d.face_area_m2 * d.ram_factor * std::fabs(speed_mps);
  if (mdot_air <= 0.0) return 0.0;
  const double c_air = mdot_air * d.air_cp_jpkgk;
  const double c_min = std::min(c_air, c_coolant), c_max = std::max(c_air, c_coolant);
  const double ua = d.ua_ref_wpk * std::pow(mdot_air / d.air_flow_ref_kgps, 0.6);
  return effectiveness_crossflow_unmixed(ua / c_min, c_min / c_max) * c_min;
}

CoolingLoop make_cooling_loop(const CoolingDef& d, int motors) {
  CoolingLoop l;
  l.motors = motors;
  const double rho_c = d.coolant_density_kgpm3 * d.coolant_cp_jpkgk;  // J/(m³·K)
  l.mdot_c_wpk = lpm_to_m3ps(d.flow_lpm) * rho_c;
  l.cap_pipe41_jpk = rho_c * d.volume_pipe_41_l * 1e-3;
  l.cap_motor_jpk = rho_c * d.volume_motor_l * 1e-3;
  l.cap_pipe23_jpk = rho_c * d.volume_pipe_23_l * 1e-3;
  l.cap_radiator_jpk = rho_c * d.volume_radiator_l * 1e-3;
  return l;
}

// In the symbols of eq. (3): t1 = T1 (pipe to the motors), t2[i] = T2i (motor outlets), t3 = T3
// (pipe to the radiator), t4 = T4 (radiator).
void cooling_derivatives(const CoolingLoop& l, double t1, const double* t2, double t3, double t4,
                         const double* q, double q_rad, double* dt1, double* dt2, double* dt3,
                         double* dt4) {
  const double ci = l.mdot_c_wpk / l.motors;  // ṁ_i c
  double mix = 0.0;
  for (int i = 0; i < l.motors; ++i) {
    dt2[i] = (ci * (t1 - t2[i]) + q[i]) / l.cap_motor_jpk;
    mix += ci * t2[i];
  }
  *dt1 = l.mdot_c_wpk * (t4 - t1) / l.cap_pipe41_jpk;
  *dt3 = (mix - l.mdot_c_wpk * t3) / l.cap_pipe23_jpk;
  *dt4 = (l.mdot_c_wpk * (t3 - t4) - q_rad) / l.cap_radiator_jpk;
}

void cooling_derivatives_inverters(const CoolingLoop& l, double t1, const double* t2,
                                   const double* tic, double t3, double t4, const double* q,
                                   const double* q_ic, double q_rad, double* dt1, double* dt2,
                                   double* dtic, double* dt3, double* dt4) {
  const double ci = l.mdot_c_wpk / l.motors;  // ṁ_i c
  double mix = 0.0;
  for (int i = 0; i < l.motors; ++i) {
    const double in_motor = l.inverter_first ? tic[i] : t1;
    const double in_inverter = l.inverter_first ? t1 : t2[i];
    dt2[i] = (ci * (in_motor - t2[i]) + q[i]) / l.cap_motor_jpk;
    dtic[i] = (ci * (in_inverter - tic[i]) + q_ic[i]) / l.cap_inverter_coolant_jpk;
    mix += ci * (l.inverter_first ? t2[i] : tic[i]);
  }
  *dt1 = l.mdot_c_wpk * (t4 - t1) / l.cap_pipe41_jpk;
  *dt3 = (mix - l.mdot_c_wpk * t3) / l.cap_pipe23_jpk;
  *dt4 = (l.mdot_c_wpk * (t3 - t4) - q_rad) / l.cap_radiator_jpk;
}

}  // namespace iwdsim::core
