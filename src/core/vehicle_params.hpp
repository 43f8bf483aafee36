// Vehicle definition structs: every parameter with unit, default and valid range (SPEC §1–§4, §9).
// Defaults are the paper's 8x8 (Table 1) and the decisions of SPEC §9. Frames: ISO 8855.
#pragma once

#include <string>
#include <vector>

#include "core/units.hpp"

namespace iwdsim::core {

/// One axle. Positions are measured forward from the rearmost axle, as in the paper's Table 1.
struct AxleDef {
  double x_from_rear_m = 0.0;  ///< axle position ahead of the rear axle [m], >= 0
  double track_m = 2.5;        ///< distance between the left and right contact points [m], > 0
  bool steered = false;        ///< turned by the steering law of SPEC §1.2
  double max_steer_rad = 0.6;  ///< limit of the mean road-wheel angle [rad], (0, 1.2]
  bool driven = true;          ///< one motor per wheel on this axle
  double brake_max_torque_nm =
      20000.0;  ///< friction brake torque per wheel at brake = 1 [N·m], >= 0
  bool operator==(const AxleDef&) const = default;
};

/// Tyre and contact patch (SPEC §3).
struct TyreDef {
  enum class SlipCurve { kExponential, kMagicFormula };
  double rolling_radius_m = 0.63;  ///< r_d [m], > 0
  double width_m = 0.5;            ///< tyre width [m], > 0 (informative)
  double patch_length_m = 0.35;    ///< contact patch length L [m], > 0
  SlipCurve slip_curve = SlipCurve::kExponential;
  double sigma0 = 0.08;     ///< exponential curve φ = 1 − exp(−σ/σ0) [-], > 0
  double mf_b = 10.0;       ///< magic formula φ = sin(C atan(Bσ)) stiffness B [-], > 0
  double mf_c = 1.6;        ///< magic formula shape C [-], (0, 2)
  double v_min_mps = 1.0;   ///< slip regularisation at standstill [m/s], > 0
  double ellipse_ax = 1.0;  ///< relative longitudinal semi-axis of the friction ellipse, (0, 1.5]
  double ellipse_ay = 1.0;  ///< relative lateral semi-axis, (0, 1.5]
  bool turning_moment = true;      ///< include the patch turning-resistance moment M_c (SPEC §3.4)
  double turning_m0_factor = 0.3;  ///< M0 = factor · μ_max · N · L [-], >= 0
  double turning_c = 0.3;          ///< c in M_c [-], > 0
  double rolling_omega_eps_radps = 0.1;  ///< sign smoothing of M_f near ω = 0 [rad/s], > 0
  bool operator==(const TyreDef&) const = default;
};

/// Motor loss model (SPEC §2.3). Either the five-term formula or a loss map.
struct MotorLossDef {
  double k_c = 0.012;   ///< copper loss coefficient [W/(N·m)²], >= 0
  double k_i = 0.15;    ///< iron loss coefficient [W/(rad/s)^1.5], >= 0
  double k_w = 4.0e-6;  ///< windage coefficient [W/(rad/s)³], >= 0
  double p0_w = 300.0;  ///< fixed loss while the drive is active [W], >= 0
  double k_p = 0.02;    ///< inverter loss proportional to mechanical power [-], >= 0
  /// Optional loss map: losses [W] at (|torque|, |speed|) grid points; bilinear interpolation,
  /// clamped at the edges. Used instead of the formula when non-empty.
  std::vector<double> map_torque_nm;    ///< increasing, >= 0
  std::vector<double> map_speed_radps;  ///< increasing, >= 0
  std::vector<double> map_loss_w;       ///< row-major [torque][speed], >= 0
  bool operator==(const MotorLossDef&) const = default;
};

/// Traction motor with torque envelope (paper eq. (2), SPEC §2.1).
struct MotorDef {
  double max_torque_nm = 1000.0;                  ///< M_max [N·m], > 0
  double max_power_w = 62500.0;                   ///< N_max [W], > 0
  double max_speed_radps = rpm_to_radps(4000.0);  ///< ω_max [rad/s], > corner speed
  double cutoff_ramp_fraction =
      0.02;  ///< torque ramps to 0 over this last fraction of ω_max, (0, 0.5]
  double rotor_inertia_kgm2 = 0.08;  ///< J_rotor [kg·m²], >= 0
  double regen_omega_eps_radps =
      1.0;  ///< smoothing of regenerative torque sign near standstill (wheel speed) [rad/s], > 0
  MotorLossDef loss;
  bool operator==(const MotorDef&) const = default;
};

/// Reduction gear between motor and wheel (SPEC §2).
struct GearDef {
  double ratio = 10.0;       ///< i_g = ω_motor/ω_wheel [-], > 0
  double efficiency = 0.97;  ///< η_g, applied in the direction of power flow, (0, 1]
  bool operator==(const GearDef&) const = default;
};

/// Per-wheel slip limiter: traction control in drive, anti-lock in braking (SPEC §2.2).
struct SlipLimiterDef {
  bool enabled = true;
  double slip_threshold = 0.15;  ///< longitudinal slip where the cut begins [-], (0, 1)
  double slip_band = 0.10;       ///< slip over which h_i falls smoothly to 0 [-], > 0
  bool operator==(const SlipLimiterDef&) const = default;
};

/// Steering law (SPEC §1.2).
struct SteeringDef {
  double ratio = 10.0;      ///< steering-wheel angle / mean angle of the first steered axle, > 0
  bool pole_given = false;  ///< use pole_x_from_rear_m instead of the default pole
  double pole_x_from_rear_m = 0.0;  ///< pole position ahead of the rear axle [m]
  bool operator==(const SteeringDef&) const = default;
};

/// Aerodynamic drag (SPEC §1).
struct AeroDef {
  double cda_m2 = 6.0;             ///< C_d·A [m²], >= 0
  double air_density_kgpm3 = 1.2;  ///< ρ_air [kg/m³], > 0
  bool operator==(const AeroDef&) const = default;
};

/// Cooling loop, paper eq. (3) and SPEC §4. Defaults: the paper's loop.
struct CoolingDef {
  bool enabled = true;
  double flow_lpm = 40.0;                 ///< V̇ [l/min], > 0
  double volume_motor_l = 1.0;            ///< V_DM per motor [l], > 0
  double volume_pipe_41_l = 0.5;          ///< V_41 [l], > 0
  double volume_pipe_23_l = 0.5;          ///< V_23 [l], > 0
  double volume_radiator_l = 3.0;         ///< V_rad [l], > 0
  double coolant_density_kgpm3 = 1045.0;  ///< ρ [kg/m³], > 0 (50/50 glycol–water)
  double coolant_cp_jpkgk = 3450.0;       ///< c [J/(kg·K)], > 0
  double ua_ref_wpk = 2500.0;             ///< radiator UA at the reference air flow [W/K], > 0
  double air_flow_ref_kgps = 2.5;         ///< reference air mass flow [kg/s], > 0
  double fan_air_flow_kgps = 2.5;         ///< fan air mass flow [kg/s], >= 0
  double face_area_m2 = 0.6;              ///< radiator face area [m²], > 0
  double ram_factor = 0.3;                ///< fraction of vehicle speed reaching the core [-], >= 0
  double air_cp_jpkgk = 1006.0;           ///< c_air [J/(kg·K)], > 0
  double initial_c = -1000.0;  ///< initial coolant temperature [°C]; below −273 means "ambient"
  /// Optional two-node winding model (SPEC §4.2).
  bool winding_model = false;
  double winding_capacity_jpk = 4600.0;  ///< C_w [J/K], > 0
  double stator_capacity_jpk = 38500.0;  ///< C_s [J/K], > 0
  double r_winding_stator_kpw = 0.02;    ///< R_ws [K/W], > 0
  double r_stator_coolant_kpw = 0.003;   ///< R_sc [K/W], > 0
  double winding_limit_c = 155.0;        ///< insulation class limit [°C] (F: 155)
  bool operator==(const CoolingDef&) const = default;
};

/// A whole vehicle. Any number of axles from 2 to 6 (SPEC §1, issue: generality).
struct VehicleDef {
  std::string name = "vehicle";
  double mass_kg = 25000.0;           ///< m [kg], > 0
  double yaw_inertia_kgm2 = 57580.0;  ///< J_z [kg·m²], > 0
  double cg_x_from_rear_m = 2.312;    ///< centre of mass ahead of the rear axle [m]
  double cg_height_m = 1.4;           ///< h [m], >= 0
  double wheel_inertia_kgm2 = 50.0;   ///< J_wheel, wheel + hub [kg·m²], > 0
  std::vector<AxleDef> axles;         ///< front to rear, 2..6 axles
  TyreDef tyre;
  MotorDef motor;
  GearDef gear;
  SlipLimiterDef slip_limiter;
  SteeringDef steering;
  AeroDef aero;
  CoolingDef cooling;
  bool operator==(const VehicleDef&) const = default;
};

/// The paper's 8x8 (Table 1, SPEC §9).
VehicleDef paper_8x8();

/// Cross-field checks that a definition struct must pass before a model is built;
/// returns human-readable problems (empty when valid). Field ranges are checked where read.
std::vector<std::string> validate(const VehicleDef& def);

}  // namespace iwdsim::core
