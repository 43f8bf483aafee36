// The whole vehicle as one ODE (docs/model.md): body (paper eq. (1), §1), wheels and drive
// (eq. (2), §2), tyres (§3), cooling loop (eq. (3), §4) and energy bookkeeping (§5). Parameters
// are immutable here; state is a flat array described by StateLayout; inputs are held per frame
// (FrameInputs).
// Frames: ISO 8855 body axes (x forward, y left, z up), positions relative to the centre of mass.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/cooling.hpp"
#include "core/road_grid.hpp"
#include "core/route.hpp"
#include "core/steering.hpp"
#include "core/vehicle_params.hpp"

namespace iwdsim::core {

inline constexpr int kMaxWheels = 12;  ///< 6 axles × 2

/// Driver commands, normalised; the same type for every driver (auto, open loop, replay, human).
struct DriverInput {
  double motor_command =
      0.0;  ///< motor control h ∈ [−1, 1] (paper eq. (2)); < 0 brakes regeneratively
  double steer_wheel_rad = 0.0;  ///< steering-wheel angle δ_sw [rad], positive turns left
  double brake = 0.0;            ///< friction brake demand ∈ [0, 1]
  /// Per-wheel motor commands h_i ∈ [−1, 1] in wheel order (1L, 1R, 2L, …; VehicleModel::
  /// wheels()), used in place of motor_command for every wheel's motor when n_wheel_commands > 0
  /// (docs/model.md §2.2, "Per-wheel commands"); then n_wheel_commands is the vehicle's number of
  /// wheels (an undriven wheel's entry is not used). 0: every motor takes motor_command.
  int n_wheel_commands = 0;
  std::array<double, kMaxWheels> wheel_command{};

  /// The command of wheel i's motor before its slip limiter.
  double motor_command_of(int i) const {
    return n_wheel_commands > 0 ? wheel_command[static_cast<std::size_t>(i)] : motor_command;
  }
};

/// Conditions around the vehicle.
struct Environment {
  double ambient_c = 40.0;  ///< ambient air temperature [°C]
  bool operator==(const Environment&) const = default;
};

/// Indices of the body states (docs/model.md §1).
enum BodyState : int { kVx = 0, kVy, kYawRate, kX, kY, kYaw, kDistance, kBodyStates };

/// Energy integrals carried as ODE states [J] (for the balance in summary.json).
enum EnergyState : int {
  kEMotorMech = 0,  ///< ∫ Σ T_m ω_m dt (signed)
  kEMotorTraction,  ///< ∫ Σ max(T_m ω_m, 0) dt
  kEMotorRegen,     ///< ∫ Σ max(−T_m ω_m, 0) dt
  kEMotorLoss,      ///< ∫ Σ P_loss dt
  kEMotorElec,      ///< ∫ Σ (T_m ω_m + P_loss) dt
  kEGearLoss,       ///< ∫ Σ (T_m ω_m − T_w ω) dt
  kERolling,        ///< ∫ Σ M_f ω dt
  kEAero,           ///< ∫ P_w v_x dt
  kESlip,           ///< ∫ −Σ F·V_s dt (dissipated in the contact patches)
  kETurning,        ///< ∫ Σ M_c r dt
  kEGrade,          ///< ∫ m g sin α v_x dt (potential energy gained)
  kEBrake,          ///< ∫ Σ M_b ω dt (friction brakes)
  kEHeatRejected,   ///< ∫ N_rad dt (radiator)
  kEnergyStates
};

/// Battery states (docs/model.md §8), after the energy integrals; only with a battery.
enum BatteryState : int {
  kSoc = 0,       ///< state of charge [-]
  kEBatteryLoss,  ///< ∫ (P_i − P_t) dt [J], heat in the battery
  kEAuxiliary,    ///< ∫ P_aux dt [J]
  kEDischarged,   ///< ∫ max(P_t, 0) dt [J], terminal energy drawn
  kECharged,      ///< ∫ max(−P_t, 0) dt [J], terminal energy fed back
  kBatteryStates
};

/// Where each group of states lives in the flat state vector.
struct StateLayout {
  int wheels = kBodyStates;  ///< first wheel speed ω_i [rad/s]
  int n_wheels = 0;
  int n_motors = 0;
  int thermal = -1;  ///< T1, T2[0..n_motors), T3, T4 [K]; −1 without cooling
  int winding = -1;  ///< T_winding[i], T_stator[i] pairs [K]; −1 without winding model
  /// T_plate[0..n_motors), then T_inverter_coolant[0..n_motors) [K] (docs/model.md §4.3); −1
  /// without an inverter model or without cooling
  int inverter = -1;
  int energy = 0;    ///< first EnergyState
  int battery = -1;  ///< first BatteryState; −1 without a battery
  int size = 0;
};

/// One wheel, derived from the axle list.
struct WheelInfo {
  std::string name;  ///< "1L", "1R", … (axle number from the front, side)
  int axle = 0;      ///< axle index (0 = front)
  bool left = true;
  double x_m = 0.0;  ///< contact point ahead of the centre of mass [m]
  double y_m = 0.0;  ///< contact point left of the centre of mass [m]
  int motor = -1;    ///< motor index, −1 if not driven
  double brake_max_nm = 0.0;
};

/// Everything held constant over a frame (zero-order hold, docs/model.md §5).
struct FrameInputs {
  DriverInput driver;
  std::array<double, kMaxWheels> steer_rad{};
  std::array<double, kMaxWheels> cos_steer{};
  std::array<double, kMaxWheels> sin_steer{};
  const RoadGrid* road = nullptr;      ///< road under the wheels, covering the frame's reach
  double radiator_eps_cmin_wpk = 0.0;  ///< ε·C_min of the radiator at the frame-start speed [W/K]
  /// Direction along the route, held over the frame: −1 when vx < 0 at the frame start, else +1
  /// (ṡ = distance_sign · |v|, docs/model.md §1).
  double distance_sign = 1.0;
  /// Terminal power the battery may take back over the frame [W]: its charge limit, 0 once the
  /// state of charge at the frame start is at soc_max, less where the room left to a state of
  /// charge of 1 is less (core::battery_frame_limits, docs/model.md §8).
  double battery_charge_limit_w = 0.0;
  /// Terminal power the battery may give over the frame [W]: its discharge limit, less where the
  /// charge left above soc_min is less (core::battery_frame_limits).
  double battery_discharge_limit_w = 0.0;
  /// The battery's voltage sag I·R held over the frame [V] (docs/model.md §4.3, "Bus voltage"):
  /// the current at the frame start under the inputs of the frame that ended
  /// (VehicleModel::battery_sag_v); set by the Simulator after prepare_frame, 0 when the model
  /// does not use the battery's voltage (VehicleModel::uses_battery_voltage).
  double battery_sag_v = 0.0;
};

/// Per-wheel quantities of one evaluation, for recording (not needed to step).
struct WheelOutputs {
  double fz_n = 0, fx_n = 0, fy_n = 0;  ///< load and tyre forces in wheel axes [N]
  double slip = 0, slip_x = 0;          ///< combined and longitudinal slip [-]
  double h = 0;                         ///< control after the slip limiter
  /// motor_loss_w: the drive's loss, motor and inverter (what the electrical side pays) [W]
  double motor_torque_nm = 0, motor_speed_radps = 0, motor_loss_w = 0, motor_copper_loss_w = 0;
  double inverter_loss_w = 0;  ///< the separate inverter model's share of motor_loss_w [W]
  double derate_factor = 1;    ///< thermal derating of the torque limit (docs/model.md §4.3) [-]
  double wheel_torque_nm = 0;  ///< motor torque at the wheel through the gear [N·m]
  double brake_torque_nm = 0;  ///< friction brake torque against the rotation [N·m]
  double mu = 0, f = 0;        ///< road under the wheel
  double steer_rad = 0;
  /// Turning-resistance moment M_c of the patch (docs/model.md §3.4) [N·m], with the sign of the
  /// yaw rate: the road puts −M_c about the vertical on the wheel (and through it on the body).
  double turning_moment_nm = 0;
};

/// Whole-vehicle quantities of one evaluation.
struct Outputs {
  std::array<WheelOutputs, kMaxWheels> wheel{};
  double q_rad_w = 0;               ///< radiator heat N_rad [W]
  double ax_mps2 = 0, ay_mps2 = 0;  ///< acceleration of the centre of mass, body axes [m/s²]
  double grade = 0;
  int lifted_wheels = 0;
  /// Battery (docs/model.md §8), 0 without one: terminal power (motors + auxiliary, > 0
  /// discharging), its loss, and the factor on every motor torque that keeps the terminal power
  /// within the battery's limits (1 when no limit binds).
  double battery_power_w = 0, battery_loss_w = 0, battery_torque_scale = 1;
};

/// Immutable vehicle model built once from a definition; all methods are const.
class VehicleModel {
 public:
  /// Throws std::invalid_argument listing the problems of validate(def).
  VehicleModel(const VehicleDef& def, Environment env);

  const VehicleDef& def() const { return def_; }
  const Environment& environment() const { return env_; }
  const StateLayout& layout() const { return layout_; }
  const std::vector<WheelInfo>& wheels() const { return wheels_; }
  const SteeringGeometry& steering() const { return steering_; }
  const CoolingLoop& cooling() const { return cooling_; }
  double wheel_inertia_kgm2() const { return j_wheel_; }  ///< J_w = J_wheel + i_g² J_rotor
  /// The separate inverter model is on (core::inverter_model_on, docs/model.md §4.3).
  bool inverter_model() const { return inverter_model_; }

  /// State at rest at the start of the route moving straight at `speed_mps` with free-rolling
  /// wheels, coolant (and windings) at the initial temperature.
  std::vector<double> initial_state(double speed_mps) const;

  /// Fills the frame's held inputs: wheel angles from the steering law, radiator capacity, and
  /// extends `road` to cover where the wheels can be within `frame_s`.
  void prepare_frame(const DriverInput& in, RoadGrid& road, const double* y, double frame_s,
                     FrameInputs& fi) const;

  /// Right-hand side dy/dt. `out` may be null (the integrator's hot path).
  void derivatives(const FrameInputs& fi, const double* y, double* ydot, Outputs* out) const;

  /// The stiff part of every wheel's ω̇ (docs/performance.md §7), the implicit part of the IMEX
  /// methods: (−F_x(ω_i) r_d − M_f(ω_i)) / J_w at the normal loads `normal` (held by the caller),
  /// everything else as derivatives() computes it. Into wdot[i] for wheel i; with `diag` also
  /// ∂wdot_i/∂ω_i (one-sided difference).
  void wheel_stiff_terms(const FrameInputs& fi, const double* y, const double* normal, double* wdot,
                         double* diag) const;

  /// The drive's loss of motor `motor` at motor torque `torque_nm` and rotor speed
  /// `omega_motor_radps` in state `y` [W] (docs/model.md §2.3, §4.3): the motor's loss model, its
  /// copper share at the winding temperature of `y` (winding model), and the separate inverter
  /// model's loss. The loss derivatives() charges the battery with; the drivers' brake blending
  /// and the battery's idle demand use it too, so that they plan with the model's own.
  /// `battery_sag_v`: the frame's held sag (FrameInputs::battery_sag_v), for the inverter's V_dc.
  double drive_loss_w(const double* y, int motor, double torque_nm, double omega_motor_radps,
                      double battery_sag_v = 0.0) const;

  /// Whether the model reads the battery's terminal voltage: an internal-resistance battery, and
  /// the inverter model on or a datasheet motor whose curves state their voltage.
  bool uses_battery_voltage() const { return uses_battery_voltage_; }
  /// The sag I·R of an internal-resistance battery giving terminal power `terminal_w` (> 0
  /// discharging) at the state of charge of `y` [V], I = P_i / V_oc (core::battery_power); 0 when
  /// the model does not use the battery's voltage.
  double battery_sag_v(const double* y, double terminal_w) const;
  /// The DC bus voltage of state `y` with the held sag [V]: V_oc(SOC) − sag with an
  /// internal-resistance battery; 0 without one (no voltage known).
  double bus_voltage_v(const double* y, double battery_sag_v) const;
  /// V_bus/V_data of a datasheet motor's curves (docs/motors.md, "Voltage"): bus_voltage_v over
  /// data_voltage_v; 1 without a battery voltage or a datasheet voltage.
  double bus_voltage_ratio(const double* y, double battery_sag_v) const;
  /// The inverter's V_dc [V]: bus_voltage_v with an internal-resistance battery, else the key
  /// inverter.dc_voltage_v.
  double inverter_dc_voltage_v(const double* y, double battery_sag_v) const;
  /// Thermal derating factor of motor `motor`'s torque limit in state `y` (docs/model.md §4.3),
  /// in [0, 1]; 1 without the winding model or with derating off.
  double motor_derate(const double* y, int motor) const;

  /// Kinetic energy of body (translation and yaw) and wheels [J].
  double kinetic_energy_j(const double* y) const;
  /// Heat stored in coolant and motor nodes relative to 0 K [J].
  double thermal_energy_j(const double* y) const;

 private:
  VehicleDef def_;
  Environment env_;
  StateLayout layout_;
  std::vector<WheelInfo> wheels_;
  SteeringGeometry steering_;
  CoolingLoop cooling_;
  std::vector<int> wheel_of_motor_;
  double j_wheel_ = 0.0;
  double t_ambient_k_ = 0.0;
  bool inverter_model_ = false;
  bool uses_battery_voltage_ = false;
};

}  // namespace iwdsim::core
