// Vehicle YAML files (docs/interface.md): keys with units in their names, read into
// core::VehicleDef through its parameter tables.
#pragma once

#include "core/vehicle_params.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::io {

/// Reads a vehicle mapping; every problem is recorded in m's diagnostics.
core::VehicleDef read_vehicle(MapReader& m);

}  // namespace iwdsim::io
