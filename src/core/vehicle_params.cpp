// Vehicle definitions: the paper's 8x8 (Table 1, docs/model.md §9), the parameter table of every
// definition struct, and the validation a vehicle passes before a model is built.
#include "core/vehicle_params.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace iwdsim::core {

VehicleDef paper_8x8() {
  VehicleDef v;
  v.name = "paper-8x8";
  const double x[4] = {4.625, 3.083, 1.542, 0.0};
  for (int i = 0; i < 4; ++i) {
    AxleDef a;
    a.x_from_rear_m = x[i];
    a.steered = i < 2;
    v.axles.push_back(a);
  }
  return v;
}

// Fields: key (file unit in the name), unit, member, allowed range in file units, doc; then
// whether a file must give the key, and the scale from file units to SI. Defaults: the struct's.

const ParamTable<VehicleDef>& vehicle_params() {
  using D = VehicleDef;
  // clang-format off
  static const ParamTable<D> t = {
      // Physical ranges, wide enough for any real car, bus and 4x4 to 10x10 truck, narrow enough
      // to refuse a slip of unit (g for kg, mm for m) and absurd numbers: 100 kg to 1000 t (below a
      // quadricycle with its driver, above the heaviest wheeled vehicles, mining haul trucks of
      // about 600 t gross); yaw inertia about m L² / 12 over those masses and lengths; the centre
      // of mass's height from a racing car's (0.25 m) to a haul truck's (about 4 m), with room.
      {.key = "mass_kg", .unit = "kg", .member = &D::mass_kg, .range = Range::closed(100.0, 1e6),
       .doc = "m, total mass", .required = true},
      {.key = "yaw_inertia_kgm2", .unit = "kg·m²", .member = &D::yaw_inertia_kgm2,
       .range = Range::closed(10.0, 1e8), .doc = "J_z, moment of inertia about the vertical axis",
       .required = true},
      {.key = "cg_x_from_rear_m", .unit = "m", .member = &D::cg_x_from_rear_m,
       // Its range is the axles' (check_centre_of_mass), narrower than any fixed one.
       .range = Range::any(),
       .doc = "centre of mass ahead of the rear axle, strictly between the last and the first axle",
       .required = true},
      {.key = "cg_height_m", .unit = "m", .member = &D::cg_height_m,
       .range = Range::closed(0.1, 10.0),
       .doc = "h, centre of mass above the road", .required = true},
      {.key = "wheel_inertia_kgm2", .unit = "kg·m²", .member = &D::wheel_inertia_kgm2,
       .range = Range::closed(0.1, 1e4), .doc = "J_wheel, wheel and hub, about the wheel axis"},
  };
  // clang-format on
  return t;
}

const ParamTable<AxleDef>& axle_params() {
  using D = AxleDef;
  // clang-format off
  static const ParamTable<D> t = {
      // Positions within 30 m (a rigid vehicle is at most about 15 m long), tracks from 0.5 m (a
      // quadricycle's) to 5 m (a haul truck's, twice a road truck's).
      {.key = "x_from_rear_m", .unit = "m", .member = &D::x_from_rear_m,
       .range = Range::closed(0.0, 30.0), .doc = "axle position ahead of the rearmost axle",
       .required = true},
      {.key = "track_m", .unit = "m", .member = &D::track_m,
       .range = Range::closed(0.5, 5.0),
       .doc = "distance between the left and right contact points", .required = true},
      {.key = "steered", .unit = "-", .member = &D::steered,
       .doc = "turned by the steering law (docs/model.md §1.2)"},
      {.key = "max_steer_deg", .unit = "deg", .member = &D::max_steer_rad,
       .range = Range::closed(1.0, 70.0), .doc = "limit of the mean road-wheel angle",
       .scale = kFromDeg},
      {.key = "driven", .unit = "-", .member = &D::driven, .doc = "one motor per wheel"},
      {.key = "brake_max_torque_nm", .unit = "N·m", .member = &D::brake_max_torque_nm,
       .range = Range::closed(0.0, 1e6), .doc = "friction brake torque per wheel at brake = 1"},
  };
  // clang-format on
  return t;
}

const ParamTable<TyreDef>& tyre_params() {
  using D = TyreDef;
  // clang-format off
  static const ParamTable<D> t = {
      // From a 10-inch wheel (0.2 m) to a haul truck's 4 m tyre; slip curves of passenger-car to
      // off-road tyres with room: σ0 = μ / (C_x / F_z) is about 0.02 to 0.1, B of the magic formula
      // about 5 to 20. The smoothing terms are small speeds, at most 10 m/s or rad/s.
      {.key = "rolling_radius_m", .unit = "m", .member = &D::rolling_radius_m,
       .range = Range::closed(0.1, 2.0), .doc = "r_d, rolling radius", .required = true},
      {.key = "width_m", .unit = "m", .member = &D::width_m,
       .range = Range::closed(0.05, 2.0),
       .doc = "tyre width (informative)"},
      {.key = "patch_length_m", .unit = "m", .member = &D::patch_length_m,
       .range = Range::closed(0.01, 1.0), .doc = "L, contact patch length"},
      {.key = "sigma0", .unit = "-", .member = &D::sigma0, .range = Range::closed(1e-3, 1.0),
       .doc = "exponential slip curve φ = 1 − exp(−σ/σ0)"},
      {.key = "mf_b", .unit = "-", .member = &D::mf_b, .range = Range::closed(0.1, 100.0),
       .doc = "magic formula φ = sin(C atan(Bσ)): stiffness B"},
      {.key = "mf_c", .unit = "-", .member = &D::mf_c, .range = {0.5, 2.0, false, true},
       .doc = "magic formula: shape C"},
      {.key = "v_min_mps", .unit = "m/s", .member = &D::v_min_mps,
       .range = Range::closed(0.01, 10.0),
       .doc = "slip regularisation at standstill"},
      {.key = "ellipse_ax", .unit = "-", .member = &D::ellipse_ax,
       .range = Range::closed(0.1, 1.5),
       .doc = "relative longitudinal semi-axis of the friction ellipse"},
      {.key = "ellipse_ay", .unit = "-", .member = &D::ellipse_ay,
       .range = Range::closed(0.1, 1.5),
       .doc = "relative lateral semi-axis of the friction ellipse"},
      {.key = "turning_moment", .unit = "-", .member = &D::turning_moment,
       .doc = "include the patch turning-resistance moment M_c (docs/model.md §3.4)"},
      {.key = "turning_m0_factor", .unit = "-", .member = &D::turning_m0_factor,
       .range = Range::closed(0.0, 10.0), .doc = "M0 = factor · μ_max · N · L"},
      {.key = "turning_c", .unit = "-", .member = &D::turning_c,
       .range = Range::closed(0.01, 10.0),
       .doc = "c in M_c"},
      {.key = "rolling_omega_eps_radps", .unit = "rad/s", .member = &D::rolling_omega_eps_radps,
       .range = Range::closed(1e-3, 10.0), .doc = "sign smoothing of the rolling resistance near ω = 0"},
  };
  // clang-format on
  return t;
}

const ParamTable<MotorDef>& motor_params() {
  using D = MotorDef;
  // clang-format off
  static const ParamTable<D> t = {
      // Per motor: 1 N·m to 100 kN·m and 1 W to 10 MW (a haul truck's wheel motor gives about
      // 1.5 MW); top speeds 10 to 100 000 rpm (high-speed machines turn at about 20 000 rpm).
      {.key = "max_torque_nm", .unit = "N·m", .member = &D::max_torque_nm,
       .range = Range::closed(1.0, 1e5), .doc = "M_max, torque below the corner speed", .required = true},
      {.key = "max_power_kw", .unit = "kW", .member = &D::max_power_w,
       .range = Range::closed(1e-3, 1e4),
       .doc = "N_max, power above the corner speed", .required = true, .scale = kFromKilo},
      {.key = "max_speed_rpm", .unit = "rpm", .member = &D::max_speed_radps,
       .range = Range::closed(10.0, 1e5), .doc = "ω_max, above the corner speed max_power / max_torque",
       .required = true, .scale = kFromRpm},
      {.key = "cutoff_ramp_fraction", .unit = "-", .member = &D::cutoff_ramp_fraction,
       .range = Range::closed(1e-3, 0.5),
       .doc = "torque ramps to 0 over this last fraction of ω_max"},
      {.key = "rotor_inertia_kgm2", .unit = "kg·m²", .member = &D::rotor_inertia_kgm2,
       .range = Range::closed(0.0, 100.0), .doc = "J_rotor"},
      {.key = "regen_omega_eps_radps", .unit = "rad/s", .member = &D::regen_omega_eps_radps,
       .range = Range::closed(1e-3, 10.0),
       .doc = "smoothing of the regenerative torque's sign near standstill (wheel speed)"},
  };
  // clang-format on
  return t;
}

const ParamTable<MotorLossDef>& motor_loss_params() {
  using D = MotorLossDef;
  // clang-format off
  static const ParamTable<D> t = {
      // Bounds a real machine cannot reach: k_c 1000 W/(N·m)² loses 1 kW at 1 N·m; k_i 1000 and
      // k_w 1 lose 31 MW and 1 GW at 1000 rad/s; an inverter loss k_p of 1 halves the power.
      {.key = "k_c", .unit = "W/(N·m)²", .member = &D::k_c, .range = Range::closed(0.0, 1e3),
       .doc = "copper loss coefficient"},
      {.key = "k_i", .unit = "W/(rad/s)^1.5", .member = &D::k_i, .range = Range::closed(0.0, 1e3),
       .doc = "iron loss coefficient"},
      {.key = "k_w", .unit = "W/(rad/s)³", .member = &D::k_w, .range = Range::closed(0.0, 1.0),
       .doc = "windage coefficient"},
      {.key = "p0_w", .unit = "W", .member = &D::p0_w, .range = Range::closed(0.0, 1e6),
       .doc = "fixed loss while the drive is active"},
      {.key = "k_p", .unit = "-", .member = &D::k_p, .range = Range::closed(0.0, 1.0),
       .doc = "inverter loss per unit of mechanical power"},
      {.key = "map.torque_nm", .unit = "N·m", .member = &D::map_torque_nm,
       .range = Range::closed(0.0, 1e5), .doc = "loss map: torques, strictly increasing",
       .absent = "none (the formula)"},
      {.key = "map.speed_rpm", .unit = "rpm", .member = &D::map_speed_radps,
       .range = Range::closed(0.0, 1e5), .doc = "loss map: speeds, strictly increasing",
       .scale = kFromRpm, .absent = "none (the formula)"},
      {.key = "map.loss_w", .unit = "W", .member = &D::map_loss_w,
       .range = Range::closed(0.0, 1e7),
       .doc = "loss map: rows [loss at each speed], one per torque",
       .absent = "none (the formula)"},
      {.key = "efficiency_map.power_fraction", .unit = "-", .member = &D::efficiency_power_fraction,
       .range = Range::closed(0.0, 1.0),
       .doc = "efficiency curve: output power / max_power_kw, strictly increasing",
       .absent = "none (the formula)"},
      {.key = "efficiency_map.efficiency", .unit = "-", .member = &D::efficiency,
       .range = Range::closed(0.05, 1.0), .doc = "efficiency curve: η at each power fraction",
       .absent = "none (the formula)"},
      {.key = "copper_reference_c", .unit = "°C", .member = &D::copper_reference_c,
       .range = Range::closed(-50.0, 250.0),
       .doc = "T_ref, winding temperature the copper loss k_c T² (or the map's copper share) holds "
              "at (docs/model.md §4.3)"},
      {.key = "copper_temperature_coefficient", .unit = "-",
       .member = &D::copper_temperature_coefficient,
       .doc = "copper loss × (234.5 + T_w)/(234.5 + T_ref) with the winding model (docs/model.md "
              "§4.3)"},
      {.key = "map_includes_inverter", .unit = "-", .member = &D::map_includes_inverter,
       .doc = "the loss map is of motor and inverter together: no separate inverter model"},
  };
  // clang-format on
  return t;
}

const ParamTable<GearDef>& gear_params() {
  using D = GearDef;
  // clang-format off
  static const ParamTable<D> t = {
      // At most 100 (hub reductions are 1 to about 40): at 1e300 the rotor's inertia through the
      // gear, i_g² J_rotor, was infinite and the run's kinetic energy null, with exit status 0.
      {.key = "ratio", .unit = "-", .member = &D::ratio, .range = Range::closed(0.1, 100.0),
       .doc = "i_g = ω_motor / ω_wheel", .required = true},
      {.key = "efficiency", .unit = "-", .member = &D::efficiency,
       .range = Range::closed(0.5, 1.0), .doc = "η_g, applied in the direction of power flow"},
  };
  // clang-format on
  return t;
}

const ParamTable<SlipLimiterDef>& slip_limiter_params() {
  using D = SlipLimiterDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "enabled", .unit = "-", .member = &D::enabled,
       .doc = "traction control and anti-lock per wheel (docs/model.md §2.2)"},
      {.key = "slip_threshold", .unit = "-", .member = &D::slip_threshold,
       .range = {0.01, 1.0, false, true}, .doc = "longitudinal slip where the cut begins"},
      {.key = "slip_band", .unit = "-", .member = &D::slip_band,
       .range = Range::closed(0.01, 1.0), .doc = "slip over which h_i falls smoothly to 0"},
  };
  // clang-format on
  return t;
}

const ParamTable<SteeringDef>& steering_params() {
  using D = SteeringDef;
  // clang-format off
  static const ParamTable<D> t = {
      // A car's ratio is about 15, a truck's 20 to 25; the pole lies among the axles (within 30 m
      // of the rearmost), or behind or ahead of them by as much.
      {.key = "ratio", .unit = "-", .member = &D::ratio, .range = Range::closed(1.0, 100.0),
       .doc = "steering-wheel angle / mean angle of the first steered axle", .required = true},
      {.key = "pole_x_from_rear_m", .unit = "m", .member = &D::pole_x_from_rear_m,
       .range = Range::closed(-30.0, 30.0), .doc = "steering pole ahead of the rearmost axle",
       .absent = "mid-point of the non-steered axles"},
  };
  // clang-format on
  return t;
}

const ParamTable<AeroDef>& aero_params() {
  using D = AeroDef;
  // clang-format off
  static const ParamTable<D> t = {
      // Drag areas up to 50 m² (a truck's is about 6 to 10 m²); air from 5 000 m altitude in the
      // heat (about 0.7 kg/m³) to −50 °C at sea level (1.6 kg/m³), with room.
      {.key = "cda_m2", .unit = "m²", .member = &D::cda_m2, .range = Range::closed(0.0, 50.0),
       .doc = "C_d·A, drag area"},
      {.key = "air_density_kgpm3", .unit = "kg/m³", .member = &D::air_density_kgpm3,
       .range = Range::closed(0.3, 2.0), .doc = "ρ_air"},
  };
  // clang-format on
  return t;
}

const ParamTable<SteeringFeelDef>& steering_feel_params() {
  using D = SteeringFeelDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "mechanical_trail_m", .unit = "m", .member = &D::mechanical_trail_m,
       .range = Range::closed(0, 0.3), .doc = "t_m, caster trail at the ground"},
      {.key = "pneumatic_trail_m", .unit = "m", .member = &D::pneumatic_trail_m,
       .range = Range::closed(0, 0.3), .doc = "t_p0, pneumatic trail at zero slip"},
      {.key = "saturation_slip", .unit = "-", .member = &D::saturation_slip,
       .range = Range::closed(0.01, 2.0), .doc = "σ_sat, slip where the pneumatic trail is gone",
       .absent = "3/φ'(0) of the slip curve"},
      {.key = "assist", .unit = "-", .member = &D::assist, .range = {0.0, 1.0, false, true},
       .doc = "share of the steering load the power assist carries"},
  };
  // clang-format on
  return t;
}

std::vector<std::string> validate(const SteeringFeelDef& def) {
  std::vector<std::string> out;
  for (const auto& p : check_fields(steering_feel_params(), def, "steering_feel"))
    out.push_back(p.to_string());
  return out;
}

const ParamTable<CabDef>& cab_params() {
  using D = CabDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "eye_x_from_rear_m", .unit = "m", .member = &D::eye_x_from_rear_m,
       .range = Range::closed(0.0, 40.0), .doc = "driver's eyes ahead of the rear axle",
       .absent = "0.8 m ahead of the front axle"},
      {.key = "eye_y_m", .unit = "m", .member = &D::eye_y_m, .range = Range::closed(-5, 5),
       .doc = "driver's eyes left of the centre line"},
      {.key = "eye_height_m", .unit = "m", .member = &D::eye_height_m,
       .range = Range::closed(0.3, 10.0), .doc = "driver's eyes above the ground"},
  };
  // clang-format on
  return t;
}

const ParamTable<CoolingDef>& cooling_params() {
  using D = CoolingDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "enabled", .unit = "-", .member = &D::enabled,
       .doc = "simulate the cooling loop (paper eq. (3), docs/model.md §4)"},
      // Coolant loops from a car's to a haul truck's with room; coolants from oils (about 800
      // kg/m³, 2000 J/(kg·K)) to water–glycol (about 1100 kg/m³) and water (4186 J/(kg·K)); the
      // ram air at most the vehicle's speed; air's c_p is 1005 J/(kg·K), more when humid.
      {.key = "flow_lpm", .unit = "l/min", .member = &D::flow_lpm, .range = Range::closed(0.1, 1e4),
       .doc = "V̇, coolant flow"},
      {.key = "volume_motor_l", .unit = "l", .member = &D::volume_motor_l,
       .range = Range::closed(1e-3, 1e3), .doc = "V_DM, coolant volume per motor"},
      {.key = "volume_pipe_41_l", .unit = "l", .member = &D::volume_pipe_41_l,
       .range = Range::closed(1e-3, 1e3), .doc = "V_41, pipe from the radiator to the motors"},
      {.key = "volume_pipe_23_l", .unit = "l", .member = &D::volume_pipe_23_l,
       .range = Range::closed(1e-3, 1e3), .doc = "V_23, pipe from the motors to the radiator"},
      {.key = "volume_radiator_l", .unit = "l", .member = &D::volume_radiator_l,
       .range = Range::closed(1e-3, 1e3), .doc = "V_rad"},
      {.key = "coolant_density_kgpm3", .unit = "kg/m³", .member = &D::coolant_density_kgpm3,
       .range = Range::closed(500.0, 2000.0), .doc = "ρ, coolant density (50/50 glycol–water)"},
      {.key = "coolant_cp_jpkgk", .unit = "J/(kg·K)", .member = &D::coolant_cp_jpkgk,
       .range = Range::closed(500.0, 5000.0), .doc = "c, coolant heat capacity"},
      {.key = "ua_ref_wpk", .unit = "W/K", .member = &D::ua_ref_wpk, .range = Range::closed(1.0, 1e6),
       .doc = "radiator UA at the reference air flow"},
      {.key = "air_flow_ref_kgps", .unit = "kg/s", .member = &D::air_flow_ref_kgps,
       .range = Range::closed(1e-3, 1e3), .doc = "reference air mass flow of ua_ref_wpk"},
      {.key = "fan_air_flow_kgps", .unit = "kg/s", .member = &D::fan_air_flow_kgps,
       .range = Range::closed(0.0, 1e3), .doc = "fan air mass flow"},
      {.key = "face_area_m2", .unit = "m²", .member = &D::face_area_m2,
       .range = Range::closed(1e-3, 50.0),
       .doc = "radiator face area"},
      {.key = "ram_factor", .unit = "-", .member = &D::ram_factor, .range = Range::closed(0.0, 1.0),
       .doc = "fraction of the vehicle speed reaching the core"},
      {.key = "air_cp_jpkgk", .unit = "J/(kg·K)", .member = &D::air_cp_jpkgk,
       .range = Range::closed(900.0, 1200.0), .doc = "c_air"},
      {.key = "initial_c", .unit = "°C", .member = &D::initial_c,
       .range = Range::closed(-60.0, 150.0), .doc = "initial coolant temperature",
       .absent = "ambient"},
      {.key = "winding_model", .unit = "-", .member = &D::winding_model,
       .doc = "two-node winding model (docs/model.md §4.2)"},
      {.key = "winding_capacity_jpk", .unit = "J/K", .member = &D::winding_capacity_jpk,
       .range = Range::closed(1.0, 1e7), .doc = "C_w, winding heat capacity"},
      {.key = "stator_capacity_jpk", .unit = "J/K", .member = &D::stator_capacity_jpk,
       .range = Range::closed(1.0, 1e7), .doc = "C_s, stator heat capacity"},
      {.key = "r_winding_stator_kpw", .unit = "K/W", .member = &D::r_winding_stator_kpw,
       .range = Range::closed(1e-6, 10.0), .doc = "R_ws, winding to stator"},
      {.key = "r_stator_coolant_kpw", .unit = "K/W", .member = &D::r_stator_coolant_kpw,
       .range = Range::closed(1e-6, 10.0), .doc = "R_sc, stator to coolant"},
      {.key = "winding_limit_c", .unit = "°C", .member = &D::winding_limit_c,
       .range = Range::closed(50.0, 300.0), .doc = "insulation class limit (F: 155)"},
      {.key = "derating", .unit = "-", .member = &D::derating,
       .doc = "torque limit falls with the winding temperature, with the winding model "
              "(docs/model.md §4.3)"},
      {.key = "derate_start_c", .unit = "°C", .member = &D::derate_start_c,
       .range = Range::closed(20.0, 300.0),
       .doc = "winding temperature where derating begins, below winding_limit_c"},
  };
  // clang-format on
  return t;
}

namespace {
bool battery_round_trip(const BatteryDef& b) {
  return b.present && b.loss_model == BatteryDef::LossModel::kRoundTrip;
}
bool battery_resistance(const BatteryDef& b) {
  return b.present && b.loss_model == BatteryDef::LossModel::kInternalResistance;
}
bool battery_present(const BatteryDef& b) {
  return b.present;
}
}  // namespace

const ParamTable<BatteryDef>& battery_params() {
  using D = BatteryDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "capacity_kwh", .unit = "kWh", .member = &D::capacity_j,
       .range = Range::closed(1e-3, 1e5), .doc = "usable energy from state of charge 0 to 1",
       .required = true, .scale = kFromKwh, .when = battery_present},
      {.key = "soc_initial", .unit = "-", .member = &D::soc_initial, .range = Range::closed(0, 1),
       .doc = "state of charge at the start, in (soc_min, soc_max]", .when = battery_present},
      {.key = "soc_min", .unit = "-", .member = &D::soc_min, .range = Range::closed(0, 1),
       .doc = "the run stops when the state of charge falls to it", .when = battery_present},
      {.key = "soc_max", .unit = "-", .member = &D::soc_max, .range = Range::closed(0, 1),
       .doc = "no charging (regeneration) at or above it", .when = battery_present},
      {.key = "max_discharge_power_kw", .unit = "kW", .member = &D::max_discharge_power_w,
       .range = Range::closed(1e-3, 1e5),
       .doc = "limit of the terminal power drawn (motors + auxiliary)",
       .required = true, .scale = kFromKilo, .when = battery_present},
      {.key = "max_charge_power_kw", .unit = "kW", .member = &D::max_charge_power_w,
       .range = Range::closed(0, 1e5), .doc = "limit of the terminal power fed back (regeneration)",
       .required = true, .scale = kFromKilo, .when = battery_present},
      {.key = "round_trip_efficiency", .unit = "-", .member = &D::round_trip_efficiency,
       .range = Range::closed(0.5, 1.0), .doc = "η_rt, applied as √η_rt each way",
       .when = battery_round_trip},
      {.key = "internal_resistance_ohm", .unit = "Ω", .member = &D::internal_resistance_ohm,
       .range = Range::closed(1e-5, 10.0), .doc = "R_int", .required = true,
       .when = battery_resistance},
      {.key = "ocv.soc", .unit = "-", .member = &D::ocv_soc, .range = Range::closed(0, 1),
       .doc = "open-circuit voltage table: states of charge, strictly increasing",
       .required = true, .when = battery_resistance},
      {.key = "ocv.voltage_v", .unit = "V", .member = &D::ocv_v,
       .range = Range::closed(1.0, 2000.0),
       .doc = "open-circuit voltage at each state of charge", .required = true,
       .when = battery_resistance},
      {.key = "auxiliary_power_kw", .unit = "kW", .member = &D::auxiliary_power_w,
       .range = Range::closed(0, 1e5),
       .doc = "constant auxiliary load on the battery, below max_discharge_power_kw",
       .scale = kFromKilo, .when = battery_present},
  };
  // clang-format on
  return t;
}

namespace {
bool inverter_present(const InverterDef& d) {
  return d.present;
}
}  // namespace

const ParamTable<InverterDef>& inverter_params() {
  using D = InverterDef;
  // clang-format off
  static const ParamTable<D> t = {
      {.key = "torque_constant_nmpa", .unit = "N·m/A", .member = &D::torque_constant_nmpa,
       .range = Range::closed(0.01, 100.0), .doc = "k_t: phase current I = |T| / k_t",
       .when = inverter_present},
      {.key = "dc_voltage_v", .unit = "V", .member = &D::dc_voltage_v,
       .range = Range::closed(12.0, 2000.0), .doc = "V_dc, DC bus voltage",
       .when = inverter_present},
      {.key = "conduction_v", .unit = "W/A", .member = &D::conduction_v,
       .range = Range::closed(0.0, 10.0), .doc = "a in the conduction loss a·I + b·I²",
       .when = inverter_present},
      {.key = "conduction_ohm", .unit = "Ω", .member = &D::conduction_ohm,
       .range = Range::closed(0.0, 1.0), .doc = "b in the conduction loss a·I + b·I²",
       .when = inverter_present},
      {.key = "switching_factor", .unit = "-", .member = &D::switching_factor,
       .range = Range::closed(0.0, 0.1), .doc = "k_sw in the switching loss k_sw·V_dc·I",
       .when = inverter_present},
      {.key = "capacity_jpk", .unit = "J/K", .member = &D::capacity_jpk,
       .range = Range::closed(10.0, 1e6), .doc = "C_inv, heat capacity of module and cold plate",
       .when = inverter_present},
      {.key = "r_coolant_kpw", .unit = "K/W", .member = &D::r_coolant_kpw,
       .range = Range::closed(1e-5, 10.0), .doc = "R_ic, cold plate to its coolant",
       .when = inverter_present},
      {.key = "coolant_volume_l", .unit = "l", .member = &D::coolant_volume_l,
       .range = Range::closed(0.001, 100.0), .doc = "V_inv, coolant in the cold plate",
       .when = inverter_present},
  };
  // clang-format on
  return t;
}

namespace {

template <class T>
struct IsList : std::false_type {};
template <class T>
struct IsList<std::vector<T>> : std::true_type {};

std::string count(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

namespace {

// The stages of check(), in its order (the order of a file's diagnostics). Each appends the
// problems it finds to `p`.

// Every field of every part against its table.
void check_parts(const VehicleDef& v, std::vector<ParamProblem>& p) {
  for_each_vehicle_part(v, [&p](const VehiclePart& part, const auto& table, const auto& def) {
    auto add = [&p](std::vector<ParamProblem> qs) {
      for (auto& q : qs) p.push_back(std::move(q));
    };
    if constexpr (IsList<std::decay_t<decltype(def)>>::value) {
      for (std::size_t i = 0; i < def.size(); ++i)
        add(check_fields(table, def[i], std::string(part.path) + "[" + std::to_string(i) + "]"));
    } else {
      add(check_fields(table, def, part.path));
    }
  });
}

struct AxleKinds {
  bool any_steered = false, any_unsteered = false, any_driven = false;
};

// The axle list (docs/model.md §1): 2 to 6 axles, front to rear.
AxleKinds check_axles(const VehicleDef& v, std::vector<ParamProblem>& p) {
  if (v.axles.size() < 2 || v.axles.size() > 6)
    p.push_back({"axles", count(v.axles.size(), "axle"), "a list of 2 to 6 axles, front to rear"});
  AxleKinds k;
  for (std::size_t i = 0; i < v.axles.size(); ++i) {
    k.any_steered = k.any_steered || v.axles[i].steered;
    k.any_unsteered = k.any_unsteered || !v.axles[i].steered;
    k.any_driven = k.any_driven || v.axles[i].driven;
    if (i > 0 && !(v.axles[i].x_from_rear_m < v.axles[i - 1].x_from_rear_m))
      p.push_back({"axles[" + std::to_string(i) + "].x_from_rear_m",
                   format_number(v.axles[i].x_from_rear_m) + " (not below axles[" +
                       std::to_string(i - 1) +
                       "].x_from_rear_m = " + format_number(v.axles[i - 1].x_from_rear_m) + ")",
                   "axles listed front to rear, x_from_rear_m strictly decreasing"});
  }
  return k;
}

// Standing, every wheel must carry load (docs/model.md §1.1): the centre of mass lies strictly
// between the last and the first axle. Outside, the load plane lifts the axles on the far side
// and the vehicle runs on the others (a centre of mass 100 m ahead ran with the rear wheels
// unloaded throughout).
void check_centre_of_mass(const VehicleDef& v, std::vector<ParamProblem>& p) {
  if (v.axles.size() < 2) return;
  const std::size_t last = v.axles.size() - 1;
  const double front = v.axles.front().x_from_rear_m, rear = v.axles[last].x_from_rear_m;
  const double cg = v.cg_x_from_rear_m;
  if (std::isfinite(cg) && front > rear && !(cg > rear && cg < front)) {
    const std::string rear_key = "axles[" + std::to_string(last) + "].x_from_rear_m";
    p.push_back(
        {"cg_x_from_rear_m",
         format_number(cg) +
             (cg >= front ? " (not behind the first axle, " : " (not ahead of the last axle, ") +
             (cg >= front ? "axles[0].x_from_rear_m = " + format_number(front)
                          : rear_key + " = " + format_number(rear)) +
             ")",
         "a number in (" + format_number(rear) + ", " + format_number(front) +
             "): strictly between the last axle (" + rear_key +
             ") and the first (axles[0].x_from_rear_m), so that every wheel carries "
             "load standing"});
  }
}

// Steering (docs/model.md §1.2): a steered axle, a pole, a driven axle; and the first steered
// axle may not stand on the steering pole (its steer angles would be undefined). The pole is
// given, or the mid-point of the non-steered axles, as VehicleModel places it.
void check_steering(const VehicleDef& v, const AxleKinds& k, std::vector<ParamProblem>& p) {
  if (!k.any_steered) p.push_back({"axles", "no steered axle", "at least one axle steered: true"});
  if (!k.any_unsteered && !v.steering.pole_given)
    p.push_back({"steering.pole_x_from_rear_m", "no value while every axle is steered",
                 "the steering pole's position when every axle is steered"});
  if (!k.any_driven) p.push_back({"axles", "no driven axle", "at least one axle driven: true"});
  if (!(k.any_steered && (k.any_unsteered || v.steering.pole_given))) return;
  std::size_t first = 0;
  while (!v.axles[first].steered) ++first;
  double pole = v.steering.pole_x_from_rear_m;
  if (!v.steering.pole_given) {
    double lo = 1e300, hi = -1e300;
    for (const AxleDef& a : v.axles)
      if (!a.steered) lo = std::min(lo, a.x_from_rear_m), hi = std::max(hi, a.x_from_rear_m);
    pole = 0.5 * (lo + hi);
  }
  if (v.axles[first].x_from_rear_m == pole) {
    const std::string axle = "axles[" + std::to_string(first) + "]";
    p.push_back(
        {v.steering.pole_given ? std::string("steering.pole_x_from_rear_m") : axle + ".steered",
         "the first steered axle, " + axle +
             ", on the steering pole at x_from_rear_m = " + format_number(pole),
         v.steering.pole_given
             ? "a pole away from the first steered axle"
             : "a steered axle away from the mid-point of the non-steered axles (or a "
               "steering.pole_x_from_rear_m elsewhere)"});
  }
}

// The motor's envelope (docs/model.md §2.1): the top speed above the corner speed; a datasheet
// motor's (docs/motors.md): both peak curves, from 0 to its top speed, and the data voltage.
void check_motor_envelope(const MotorDef& m, std::vector<ParamProblem>& p) {
  const MotorRatings& r = m.ratings;
  if (!r.peak_motoring.empty() || !r.peak_generating.empty()) {
    for (const TorqueCurve* c : {&r.peak_motoring, &r.peak_generating})
      if (c->speed_radps.size() < 2 || c->speed_radps.size() != c->torque_nm.size() ||
          c->speed_radps.front() != 0.0 || c->speed_radps.back() != m.max_speed_radps)
        p.push_back(
            {"motor.datasheet.peak_torque",
             count(c->speed_radps.size(), "speed") + " for " + count(c->torque_nm.size(), "torque"),
             ">= 2 points of both peak curves, from 0 to the top speed"});
    if (!(r.data_voltage_v == 0.0 || r.data_voltage_v > 0.0))  // 0: unknown (not scaled)
      p.push_back({"motor.datasheet.data_voltage_v", format_number(r.data_voltage_v),
                   "a number > 0, or 0 (unknown)"});
    return;
  }
  if (!(m.max_speed_radps > m.max_power_w / m.max_torque_nm)) {
    const std::string corner = format_number(radps_to_rpm(m.max_power_w / m.max_torque_nm));
    p.push_back({"motor.max_speed_rpm",
                 format_number(radps_to_rpm(m.max_speed_radps)) +
                     " (not above the corner speed max_power_kw / max_torque_nm = " + corner +
                     " rpm)",
                 "a number > " + corner});
  }
}

void check_increasing(const std::vector<double>& xs, const char* key,
                      std::vector<ParamProblem>& p) {
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (!(xs[i] > xs[i - 1])) {
      p.push_back({key, "values not strictly increasing", "strictly increasing values"});
      return;
    }
}

// The shapes of the loss map and of the efficiency curve (docs/model.md §2.3–§2.4), one of them.
void check_loss_maps(const MotorLossDef& lm, std::vector<ParamProblem>& p) {
  if (!lm.map_loss_w.empty() || !lm.map_speed_radps.empty() || !lm.map_torque_nm.empty()) {
    if (lm.map_torque_nm.size() < 2 || lm.map_speed_radps.size() < 2 ||
        lm.map_loss_w.size() != lm.map_torque_nm.size() * lm.map_speed_radps.size())
      p.push_back({"motor.loss.map",
                   count(lm.map_loss_w.size(), "loss") + " for " +
                       count(lm.map_torque_nm.size(), "torque") + " and " +
                       count(lm.map_speed_radps.size(), "speed"),
                   ">= 2 torques, >= 2 speeds and one loss per (torque, speed)"});
    check_increasing(lm.map_torque_nm, "motor.loss.map.torque_nm", p);
    check_increasing(lm.map_speed_radps, "motor.loss.map.speed_rpm", p);
  }
  if (!lm.efficiency.empty() || !lm.efficiency_power_fraction.empty()) {
    if (lm.efficiency.size() < 2 || lm.efficiency.size() != lm.efficiency_power_fraction.size())
      p.push_back({"motor.loss.efficiency_map",
                   count(lm.efficiency.size(), "efficiency value") + " for " +
                       count(lm.efficiency_power_fraction.size(), "power fraction"),
                   ">= 2 power fractions and one efficiency per power fraction"});
    check_increasing(lm.efficiency_power_fraction, "motor.loss.efficiency_map.power_fraction", p);
    if (!lm.map_loss_w.empty())
      p.push_back({"motor.loss.efficiency_map", "both a loss map and an efficiency map",
                   "one of motor.loss.map and motor.loss.efficiency_map"});
  }
  if (!lm.grid_loss_w.empty() || !lm.grid_speed_radps.empty() || !lm.grid_torque_nm.empty()) {
    const std::size_t cells = lm.grid_speed_radps.size() * lm.grid_torque_nm.size();
    if (lm.grid_speed_radps.size() < 2 || lm.grid_torque_nm.size() < 2 ||
        lm.grid_loss_w.size() != cells ||
        (!lm.grid_copper_w.empty() && lm.grid_copper_w.size() != cells))
      p.push_back({"motor.datasheet.map",
                   count(lm.grid_loss_w.size(), "loss") + " for " +
                       count(lm.grid_speed_radps.size(), "speed") + " and " +
                       count(lm.grid_torque_nm.size(), "torque"),
                   ">= 2 speeds, >= 2 torques and one loss per (speed, torque)"});
    check_increasing(lm.grid_speed_radps, "motor.datasheet.map.speed_rpm", p);
    if (!lm.map_loss_w.empty() || !lm.efficiency.empty())
      p.push_back({"motor.loss", "a datasheet map and a loss map or efficiency curve",
                   "the datasheet's map alone"});
  }
}

// The battery (docs/model.md §8): the state-of-charge window, and for the internal-resistance
// model the voltage table and a discharge limit the terminal can give.
void check_battery(const BatteryDef& b, std::vector<ParamProblem>& p) {
  if (!b.present) return;
  if (!(b.soc_min < b.soc_max))
    p.push_back(
        {"battery.soc_max",
         format_number(b.soc_max) + " (not above soc_min = " + format_number(b.soc_min) + ")",
         "a number in (soc_min, 1]"});
  else if (!(b.soc_initial > b.soc_min && b.soc_initial <= b.soc_max))
    p.push_back({"battery.soc_initial", format_number(b.soc_initial),
                 "a number in (" + format_number(b.soc_min) + ", " + format_number(b.soc_max) +
                     "]: above soc_min, at most soc_max"});
  // The auxiliary load is drawn through the discharge limit, which the motor torques' factor
  // cannot lower (docs/model.md §8).
  if (!(b.auxiliary_power_w < b.max_discharge_power_w))
    p.push_back({"battery.auxiliary_power_kw",
                 format_number(b.auxiliary_power_w / 1e3) +
                     " (not below battery.max_discharge_power_kw = " +
                     format_number(b.max_discharge_power_w / 1e3) + ")",
                 "a number < " + format_number(b.max_discharge_power_w / 1e3) +
                     ": the auxiliary load is drawn through the discharge limit"});
  if (b.loss_model != BatteryDef::LossModel::kInternalResistance) return;
  if (b.ocv_soc.size() < 2 || b.ocv_soc.size() != b.ocv_v.size()) {
    p.push_back({"battery.ocv",
                 count(b.ocv_v.size(), "voltage") + " for " + count(b.ocv_soc.size(), "state") +
                     " of charge",
                 ">= 2 states of charge and one voltage per state of charge"});
    return;
  }
  check_increasing(b.ocv_soc, "battery.ocv.soc", p);
  // The terminal can give at most V²/(4 R) (matched load); the discharge limit must stay below
  // it at the lowest voltage of the table.
  const double v_min = *std::min_element(b.ocv_v.begin(), b.ocv_v.end());
  const double p_max = v_min * v_min / (4.0 * b.internal_resistance_ohm);
  if (!(b.max_discharge_power_w < p_max))
    p.push_back({"battery.max_discharge_power_kw",
                 format_number(b.max_discharge_power_w / 1e3) +
                     " (not below V_min² / (4 R_int) = " + format_number(p_max / 1e3) +
                     " kW, the most the terminal can give)",
                 "a number < " + format_number(p_max / 1e3)});
}

// Thermal derating (docs/model.md §4.3): it begins below the limit it falls to zero at.
void check_derating(const CoolingDef& c, std::vector<ParamProblem>& p) {
  if (!(c.enabled && c.winding_model && c.derating)) return;
  if (!(c.derate_start_c < c.winding_limit_c))
    p.push_back({"cooling.derate_start_c",
                 format_number(c.derate_start_c) + " (not below cooling.winding_limit_c = " +
                     format_number(c.winding_limit_c) + ")",
                 "a number < " + format_number(c.winding_limit_c) +
                     ": derating begins below the limit where the torque reaches 0"});
}

}  // namespace

std::vector<ParamProblem> check(const VehicleDef& v) {
  std::vector<ParamProblem> p;
  check_parts(v, p);
  const AxleKinds axles = check_axles(v, p);
  check_centre_of_mass(v, p);
  check_steering(v, axles, p);
  check_motor_envelope(v.motor, p);
  check_loss_maps(v.motor.loss, p);
  check_battery(v.battery, p);
  check_derating(v.cooling, p);
  return p;
}

std::vector<std::string> validate(const VehicleDef& v) {
  return to_strings(check(v));
}

std::vector<ParamInfo> vehicle_param_list() {
  VehicleDef d;
  d.axles = {AxleDef{}};
  std::vector<ParamInfo> out;
  for_each_vehicle_part(d, [&out](const VehiclePart& part, const auto& table, const auto& def) {
    if constexpr (IsList<std::decay_t<decltype(def)>>::value)
      list_fields(table, def.front(), std::string(part.path) + "[]", out);
    else
      list_fields(table, def, part.path, out);
  });
  return out;
}

}  // namespace iwdsim::core
