// Vehicle YAML files (docs/interface.md): keys with units in their names, read into
// core::VehicleDef through its parameter tables.
#pragma once

#include <filesystem>
#include <vector>

#include "core/vehicle_params.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::io {

/// Reads a vehicle mapping; every problem is recorded in m's diagnostics. `dir`: the folder a
/// motor datasheet's path (`motor: { datasheet: PATH }`, docs/motors.md) is relative to, the
/// vehicle file's. `files`, when given, gets the motor datasheet's files read (MotorDatasheet::
/// files), for the run id.
core::VehicleDef read_vehicle(MapReader& m, const std::filesystem::path& dir = {},
                              std::vector<std::filesystem::path>* files = nullptr);

}  // namespace iwdsim::io
