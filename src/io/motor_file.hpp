// Motor datasheet files, motors/NAME.yaml with an optional CSV map beside it (docs/motors.md):
// the peak, continuous and short-time torque curves, the loss or efficiency map over speed ×
// signed torque, the copper share and the thermal network, read into core::MotorDef.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/vehicle_params.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// What a datasheet file holds, in SI.
struct MotorDatasheet {
  std::string name;    ///< shown in reports
  std::string source;  ///< where the numbers come from
  /// The motor's fields the datasheet sets: max torque, power and speed (from the peak curve),
  /// rotor inertia (when given), losses (the loss grid, copper share), ratings. The others keep
  /// MotorDef's defaults.
  core::MotorDef motor;
  bool has_rotor_inertia = false;  ///< the file gives rotor_inertia_kgm2
  double mass_kg = 0.0;            ///< 0 when not given [kg]
  bool mass_includes_inverter = false;
  /// The thermal network's winding fields (winding_model on), when the file has `thermal:`.
  std::optional<core::CoolingDef> thermal;
  /// The files read: the datasheet, then its map CSV and copper CSV when it names them (their
  /// bytes go into the run id, io::run_id).
  std::vector<std::filesystem::path> files;
};

/// Reads a datasheet; every problem (file:line, key path, found, allowed) goes to `diag`. What
/// could not be read keeps its default: use the result only when no problem was added.
MotorDatasheet read_motor_datasheet(const std::filesystem::path& file, Diagnostics& diag);

}  // namespace iwdsim::io
