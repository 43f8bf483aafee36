// Vehicle definition structs (docs/model.md §1–§4, §9), stored in SI. Their file keys, units,
// allowed ranges and docs are declared once, in the parameter tables below (vehicle_params.cpp;
// `iwdsim check --list vehicle`). Defaults are the paper's 8x8 (Table 1) and the decisions of
// docs/model.md §9. Frames: ISO 8855.
#pragma once

#include <string>
#include <vector>

#include "core/motor_ratings.hpp"
#include "core/param_table.hpp"
#include "core/units.hpp"

namespace iwdsim::core {

/// One axle. Positions are measured forward from the rearmost axle, as in the paper's Table 1.
struct AxleDef {
  double x_from_rear_m = 0.0;  ///< axle position ahead of the rear axle [m]
  double track_m = 2.5;        ///< distance between the left and right contact points [m]
  bool steered = false;        ///< turned by the steering law of docs/model.md §1.2
  double max_steer_rad = deg_to_rad(35.0);  ///< limit of the mean road-wheel angle [rad]
  bool driven = true;                       ///< one motor per wheel on this axle
  double brake_max_torque_nm = 20000.0;     ///< friction brake torque per wheel at brake = 1 [N·m]
  bool operator==(const AxleDef&) const = default;
};

/// Tyre and contact patch (docs/model.md §3).
struct TyreDef {
  enum class SlipCurve { kExponential, kMagicFormula };
  double rolling_radius_m = 0.63;  ///< r_d [m]
  double width_m = 0.5;            ///< tyre width [m] (informative)
  double patch_length_m = 0.35;    ///< contact patch length L [m]
  SlipCurve slip_curve = SlipCurve::kExponential;
  double sigma0 = 0.08;     ///< exponential curve φ = 1 − exp(−σ/σ0) [-]
  double mf_b = 10.0;       ///< magic formula φ = sin(C atan(Bσ)) stiffness B [-]
  double mf_c = 1.6;        ///< magic formula shape C [-]
  double v_min_mps = 1.0;   ///< slip regularisation at standstill [m/s]
  double ellipse_ax = 1.0;  ///< relative longitudinal semi-axis of the friction ellipse
  double ellipse_ay = 1.0;  ///< relative lateral semi-axis
  bool turning_moment =
      true;  ///< include the patch turning-resistance moment M_c (docs/model.md §3.4)
  double turning_m0_factor = 0.3;        ///< M0 = factor · μ_max · N · L [-]
  double turning_c = 0.3;                ///< c in M_c [-]
  double rolling_omega_eps_radps = 0.1;  ///< sign smoothing of M_f near ω = 0 [rad/s]
  bool operator==(const TyreDef&) const = default;
};

/// Motor loss model (docs/model.md §2.3). Either the five-term formula or a loss map.
struct MotorLossDef {
  double k_c = 0.012;   ///< copper loss coefficient [W/(N·m)²]
  double k_i = 0.15;    ///< iron loss coefficient [W/(rad/s)^1.5]
  double k_w = 4.0e-6;  ///< windage coefficient [W/(rad/s)³]
  double p0_w = 300.0;  ///< fixed loss while the drive is active [W]
  double k_p = 0.02;    ///< inverter loss proportional to mechanical power [-]
  /// Optional loss map: losses [W] at (|torque|, |speed|) grid points; bilinear interpolation,
  /// clamped at the edges. Used instead of the formula when non-empty.
  std::vector<double> map_torque_nm;    ///< increasing
  std::vector<double> map_speed_radps;  ///< increasing
  std::vector<double> map_loss_w;       ///< row-major [torque][speed]
  /// Optional efficiency curve in FASTSim's form (docs/model.md §2.4): efficiency against the
  /// output-power fraction |T ω| / max_power of the motor; linear interpolation, clamped at the
  /// ends. Used instead of the formula when non-empty (not together with a loss map).
  std::vector<double> efficiency_power_fraction;  ///< increasing, from 0, in [0, 1]
  std::vector<double> efficiency;                 ///< η at each fraction, (0, 1]
  /// Optional loss grid of a datasheet (docs/motors.md, "The map"): losses [W] over rotor speed
  /// (>= 0, rows) × signed shaft torque (columns; motoring where T·ω > 0), row-major
  /// [speed][torque]; bilinear, clamped at the edges; a negative speed is read as (−T, −ω). An
  /// efficiency map is turned into these losses once, at load, with its stall rule applied (the
  /// zero-torque column may then stand twice, once for each sign). Exclusive with the map above
  /// and the efficiency curve; set only by the datasheet reader, never a vehicle-file key.
  std::vector<double> grid_speed_radps;  ///< increasing, first >= 0
  std::vector<double> grid_torque_nm;    ///< non-decreasing; a value at most twice (0 only)
  std::vector<double> grid_loss_w;       ///< [speed][torque], >= 0
  /// Copper share of the grid's losses at copper_reference_c [W], same shape; empty: k_c T².
  std::vector<double> grid_copper_w;
  bool grid_includes_inverter = false;  ///< the grid holds motor + inverter losses (combined map)
  /// Temperature at which the copper share (k_c T², or grid_copper_w) holds [°C].
  double copper_reference_c = 20.0;
  /// The datasheet's phase resistance [Ω] and torque constant [N·m/A] (RMS phase current), 0 when
  /// not given; with both, k_c = 3 R / k_t² (P_cu = 3 R (T/k_t)²).
  double phase_resistance_ohm = 0.0;
  double torque_constant_nmpa = 0.0;
  bool operator==(const MotorLossDef&) const = default;
};

/// Traction motor with torque envelope (paper eq. (2), docs/model.md §2.1).
struct MotorDef {
  double max_torque_nm = 1000.0;                  ///< M_max [N·m]
  double max_power_w = 62500.0;                   ///< N_max [W]
  double max_speed_radps = rpm_to_radps(4000.0);  ///< ω_max [rad/s]
  double cutoff_ramp_fraction = 0.02;  ///< torque ramps to 0 over this last fraction of ω_max
  double rotor_inertia_kgm2 = 0.08;    ///< J_rotor [kg·m²]
  double regen_omega_eps_radps =
      1.0;  ///< smoothing of regenerative torque sign near standstill (wheel speed) [rad/s]
  MotorLossDef loss;
  MotorRatings ratings;  ///< from a datasheet (docs/motors.md); empty curves otherwise
  bool operator==(const MotorDef&) const = default;
};

/// Reduction gear between motor and wheel (docs/model.md §2).
struct GearDef {
  double ratio = 10.0;       ///< i_g = ω_motor/ω_wheel [-]
  double efficiency = 0.97;  ///< η_g, applied in the direction of power flow
  bool operator==(const GearDef&) const = default;
};

/// Per-wheel slip limiter: traction control in drive, anti-lock in braking (docs/model.md §2.2).
struct SlipLimiterDef {
  bool enabled = true;
  double slip_threshold = 0.15;  ///< longitudinal slip where the cut begins [-]
  double slip_band = 0.10;       ///< slip over which h_i falls smoothly to 0 [-]
  bool operator==(const SlipLimiterDef&) const = default;
};

/// Steering law (docs/model.md §1.2).
struct SteeringDef {
  double ratio = 10.0;              ///< steering-wheel angle / mean angle of the first steered axle
  bool pole_given = false;          ///< use pole_x_from_rear_m instead of the default pole
  double pole_x_from_rear_m = 0.0;  ///< pole position ahead of the rear axle [m]
  bool operator==(const SteeringDef&) const = default;
};

/// Aerodynamic drag (docs/model.md §1).
struct AeroDef {
  double cda_m2 = 6.0;             ///< C_d·A [m²]
  double air_density_kgpm3 = 1.2;  ///< ρ_air [kg/m³]
  bool operator==(const AeroDef&) const = default;
};

/// Cooling loop, paper eq. (3) and docs/model.md §4. Defaults: the paper's loop.
struct CoolingDef {
  bool enabled = true;
  double flow_lpm = 40.0;                 ///< V̇ [l/min]
  double volume_motor_l = 1.0;            ///< V_DM per motor [l]
  double volume_pipe_41_l = 0.5;          ///< V_41 [l]
  double volume_pipe_23_l = 0.5;          ///< V_23 [l]
  double volume_radiator_l = 3.0;         ///< V_rad [l]
  double coolant_density_kgpm3 = 1045.0;  ///< ρ [kg/m³] (50/50 glycol–water)
  double coolant_cp_jpkgk = 3450.0;       ///< c [J/(kg·K)]
  double ua_ref_wpk = 2500.0;             ///< radiator UA at the reference air flow [W/K]
  double air_flow_ref_kgps = 2.5;         ///< reference air mass flow [kg/s]
  double fan_air_flow_kgps = 2.5;         ///< fan air mass flow [kg/s]
  double face_area_m2 = 0.6;              ///< radiator face area [m²]
  double ram_factor = 0.3;                ///< fraction of vehicle speed reaching the core [-]
  double air_cp_jpkgk = 1006.0;           ///< c_air [J/(kg·K)]
  double initial_c = -1000.0;  ///< initial coolant temperature [°C]; below −273 means "ambient"
  /// Optional two-node winding model (docs/model.md §4.2).
  bool winding_model = false;
  double winding_capacity_jpk = 4600.0;  ///< C_w [J/K]
  double stator_capacity_jpk = 38500.0;  ///< C_s [J/K]
  double r_winding_stator_kpw = 0.02;    ///< R_ws [K/W]
  double r_stator_coolant_kpw = 0.003;   ///< R_sc [K/W]
  double winding_limit_c = 155.0;        ///< insulation class limit [°C] (F: 155)
  bool operator==(const CoolingDef&) const = default;
};

/// Steering feel (docs/model.md §1.3). Defaults: engineering estimates for a heavy truck with
/// power steering (no measured source; reasons in §1.3). Output only: nothing here changes the
/// vehicle's motion.
struct SteeringFeelDef {
  double mechanical_trail_m = 0.05;  ///< t_m, caster trail at the ground [m], [0, 0.3]
  double pneumatic_trail_m = 0.04;   ///< t_p0, pneumatic trail at zero slip [m], [0, 0.3]
  /// σ_sat, combined slip at which the pneumatic trail is gone [-], 0 or (0, 2]; 0 (default):
  /// from the vehicle's slip curve, σ_sat = 3/φ'(0) (a brush tyre of the same cornering
  /// stiffness slides completely there): 3·sigma0 for the exponential curve, 3/(B·C) for the
  /// magic formula.
  double saturation_slip = 0.0;
  double assist = 0.8;  ///< share of the steering load carried by the power assist [-], [0, 1)
  bool operator==(const SteeringFeelDef&) const = default;
};

/// Where the driver's eyes are in the cab (the window's driver's-eye camera), body axes.
struct CabDef {
  /// Ahead of the rear axle [m]; below 0 (default): 0.8 m ahead of the front axle.
  double eye_x_from_rear_m = -1.0;
  double eye_y_m = 0.55;      ///< left of the centre line [m]
  double eye_height_m = 2.6;  ///< above the ground [m]
  bool operator==(const CabDef&) const = default;
};

/// Traction battery and the auxiliary load it supplies (docs/model.md §8). Optional: a vehicle
/// without one (`present` false) has no battery states and no battery outputs.
struct BatteryDef {
  enum class LossModel { kRoundTrip, kInternalResistance };
  bool present = false;                  ///< the vehicle file has a `battery` section
  double capacity_j = 3.6e6 * 60.0;      ///< usable energy between SOC 0 and 1 [J] (file: kWh)
  double soc_initial = 0.9;              ///< state of charge at the start [-]
  double soc_min = 0.05;                 ///< the run stops when the state of charge reaches it [-]
  double soc_max = 0.98;                 ///< no charging at or above it [-]
  double max_discharge_power_w = 160e3;  ///< limit of the terminal power drawn [W]
  double max_charge_power_w = 160e3;     ///< limit of the terminal power fed back [W]
  LossModel loss_model = LossModel::kRoundTrip;
  double round_trip_efficiency = 0.97;   ///< η_rt, applied as √η_rt each way [-]
  double internal_resistance_ohm = 0.1;  ///< R_int [Ω]
  std::vector<double> ocv_soc;     ///< open-circuit voltage table: states of charge, increasing
  std::vector<double> ocv_v;       ///< open-circuit voltage at each [V]
  double auxiliary_power_w = 0.0;  ///< constant auxiliary load on the battery [W]
  bool operator==(const BatteryDef&) const = default;
};

/// A whole vehicle. Any number of axles from 2 to 6 (docs/model.md §1).
struct VehicleDef {
  std::string name = "vehicle";
  double mass_kg = 25000.0;           ///< m [kg]
  double yaw_inertia_kgm2 = 57580.0;  ///< J_z [kg·m²]
  double cg_x_from_rear_m = 2.312;    ///< centre of mass ahead of the rear axle [m]
  double cg_height_m = 1.4;           ///< h [m]
  double wheel_inertia_kgm2 = 50.0;   ///< J_wheel, wheel + hub [kg·m²]
  std::vector<AxleDef> axles;         ///< front to rear, 2..6 axles
  TyreDef tyre;
  MotorDef motor;
  GearDef gear;
  SlipLimiterDef slip_limiter;
  SteeringDef steering;
  AeroDef aero;
  CoolingDef cooling;
  SteeringFeelDef steering_feel;  ///< steering torque for force feedback (an output only)
  CabDef cab;
  BatteryDef battery;  ///< optional (battery.present)
  bool operator==(const VehicleDef&) const = default;
};

/// The paper's 8x8 (Table 1, docs/model.md §9): vehicles/paper-8x8.yaml in code.
VehicleDef paper_8x8();

/// Parameter tables, one per definition struct; key paths below the vehicle: `axles[i].`,
/// `tyre.`, `motor.`, `motor.loss.`, `gear.`, `slip_limiter.`, `steering.`, `aero.`, `cooling.`.
const ParamTable<VehicleDef>& vehicle_params();
const ParamTable<AxleDef>& axle_params();
const ParamTable<TyreDef>& tyre_params();
const ParamTable<MotorDef>& motor_params();
const ParamTable<MotorLossDef>& motor_loss_params();
const ParamTable<GearDef>& gear_params();
const ParamTable<SlipLimiterDef>& slip_limiter_params();
const ParamTable<SteeringDef>& steering_params();
const ParamTable<AeroDef>& aero_params();
const ParamTable<SteeringFeelDef>& steering_feel_params();
/// Range problems of a steering feel on its own (empty when valid).
std::vector<std::string> validate(const SteeringFeelDef& def);
const ParamTable<CabDef>& cab_params();
const ParamTable<CoolingDef>& cooling_params();
const ParamTable<BatteryDef>& battery_params();

/// How a part's section stands in a vehicle file.
enum class PartSection {
  kOptional,   ///< an absent section leaves the struct's defaults
  kRequired,   ///< a file must have it
  kWhenGiven,  ///< the part exists only when the file has the section (the battery's `present`)
};

/// One part of a vehicle: a definition struct and its parameter table, where a file has it.
struct VehiclePart {
  /// Key path of its section below the vehicle mapping ("" for the vehicle's own keys,
  /// "motor.loss" inside "motor"); for a list, the list's key ("axles", items "axles[i]").
  const char* path;
  PartSection section = PartSection::kOptional;
  bool list = false;  ///< a list of parts (the axles, front to rear)
};

/// Calls f(part, table, def) for every part of the vehicle `v` (const or not), in the order a
/// vehicle file is read and checked (the order of its diagnostics): `def` is the part's
/// definition struct, for a list the std::vector of them. The parts are declared here only; the
/// vehicle file reader (io/vehicle_file.cpp), check() and vehicle_param_list() walk them.
template <class V, class F>
void for_each_vehicle_part(V& v, F&& f) {
  using S = PartSection;
  f(VehiclePart{""}, vehicle_params(), v);
  f(VehiclePart{"axles", S::kRequired, true}, axle_params(), v.axles);
  f(VehiclePart{"tyre", S::kRequired}, tyre_params(), v.tyre);
  f(VehiclePart{"motor", S::kRequired}, motor_params(), v.motor);
  f(VehiclePart{"motor.loss"}, motor_loss_params(), v.motor.loss);
  f(VehiclePart{"gear", S::kRequired}, gear_params(), v.gear);
  f(VehiclePart{"slip_limiter"}, slip_limiter_params(), v.slip_limiter);
  f(VehiclePart{"steering", S::kRequired}, steering_params(), v.steering);
  f(VehiclePart{"aero"}, aero_params(), v.aero);
  f(VehiclePart{"cooling"}, cooling_params(), v.cooling);
  f(VehiclePart{"steering_feel"}, steering_feel_params(), v.steering_feel);
  f(VehiclePart{"cab"}, cab_params(), v.cab);
  f(VehiclePart{"battery", S::kWhenGiven}, battery_params(), v.battery);
}

/// Every field against its table, then the cross-field checks (axles, steering pole, motor
/// envelope, loss map shape); empty when the vehicle may be built. Key paths as in a file.
std::vector<ParamProblem> check(const VehicleDef& def);
/// check() as "KEY: found ...; allowed ..." lines; VehicleModel refuses a vehicle with any.
std::vector<std::string> validate(const VehicleDef& def);
/// Every table row with its key path below a vehicle mapping (`iwdsim check --list vehicle`).
std::vector<ParamInfo> vehicle_param_list();

}  // namespace iwdsim::core
