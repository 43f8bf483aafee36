// Cooling loop of lumped well-stirred coolant nodes, paper eq. (3) (docs/model.md §4), with the
// radiator by ε-NTU, cross-flow, both fluids unmixed (docs/model.md §4.1).
#pragma once

#include "core/vehicle_params.hpp"

namespace iwdsim::core {

/// ε of a cross-flow exchanger with both fluids unmixed:
/// ε = 1 − exp((NTU^0.22 / Z)(exp(−Z NTU^0.78) − 1)), Z = C_min/C_max ∈ (0, 1].
double effectiveness_crossflow_unmixed(double ntu, double z);

/// Radiator heat-transfer capacity ε·C_min [W/K] at vehicle speed v [m/s] and coolant
/// capacity rate C_c = ṁ c [W/K]: ṁ_air = ṁ_fan + ρ_air A_face k_ram |v|,
/// UA = UA_ref (ṁ_air/ṁ_air,ref)^0.6.
double radiator_eps_cmin_wpk(const CoolingDef& d, double air_density_kgpm3, double speed_mps,
                             double coolant_capacity_rate_wpk);

/// Derived constants of the loop (immutable).
struct CoolingLoop {
  int motors = 0;
  double mdot_c_wpk = 0.0;        ///< C_c = ṁ c of the whole flow [W/K]
  double cap_pipe41_jpk = 0.0;    ///< c ρ V_41 [J/K]
  double cap_motor_jpk = 0.0;     ///< c ρ V_DM [J/K], per motor
  double cap_pipe23_jpk = 0.0;    ///< c ρ V_23 [J/K]
  double cap_radiator_jpk = 0.0;  ///< c ρ V_rad [J/K]
  /// With the inverter model (docs/model.md §4.3): c ρ V_inv of each inverter's coolant node
  /// [J/K], and whether it comes before the motor's node 2i in the motor's flow.
  double cap_inverter_coolant_jpk = 0.0;
  bool inverter_first = true;
};

CoolingLoop make_cooling_loop(const CoolingDef& d, int motors);

/// Right-hand side of eq. (3): the node temperatures [K] T1 (pipe to the motors), T2[i] (each
/// motor's outlet), T3 (pipe to the radiator), T4 (radiator), the heat into each motor's coolant
/// q_motor[i] [W] and the radiator heat N_rad = εC_min (T3 − T_amb) [W]. Writes each dT/dt
/// [K/s].
void cooling_derivatives(const CoolingLoop& loop, double pipe_to_motors_k,
                         const double* motor_outlet_k, double pipe_to_radiator_k, double radiator_k,
                         const double* q_motor_w, double q_rad_w, double* d_pipe_to_motors_kps,
                         double* d_motor_outlet_kps, double* d_pipe_to_radiator_kps,
                         double* d_radiator_kps);

/// Eq. (3) with a coolant node per inverter in series with each motor's node 2i
/// (docs/model.md §4.3): the motor's flow ṁ_i goes T1 → inverter node → 2i → T3 when
/// loop.inverter_first, else T1 → 2i → inverter node → T3. inverter_coolant_k[i] [K] and the heat
/// its cold plate passes it, q_inverter_w[i] [W]; the rest as cooling_derivatives.
void cooling_derivatives_inverters(const CoolingLoop& loop, double pipe_to_motors_k,
                                   const double* motor_outlet_k, const double* inverter_coolant_k,
                                   double pipe_to_radiator_k, double radiator_k,
                                   const double* q_motor_w, const double* q_inverter_w,
                                   double q_rad_w, double* d_pipe_to_motors_kps,
                                   double* d_motor_outlet_kps, double* d_inverter_coolant_kps,
                                   double* d_pipe_to_radiator_kps, double* d_radiator_kps);

}  // namespace iwdsim::core
