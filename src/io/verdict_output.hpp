// The duty verdict in summary.json (`verdict`; docs/interface.md, docs/motors.md "The duty
// verdict"): each criterion, the ratings it was held against and the motor's efficiency map
// for the report's contours.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/duty.hpp"

namespace iwdsim::io {

/// summary.json `verdict` of an active verdict (r.verdict.active).
nlohmann::json verdict_json(const analysis::Results& r, const analysis::Config& c);

/// The motor's efficiency over T·sign ω × |ω| from its loss map (core::motor_loss), for
/// contours: {speed_rpm, torque_nm, efficiency[i_speed][j_torque]} with null where there is no
/// mechanical power or beyond the peak curve; null without a loss map.
nlohmann::json efficiency_map_json(const core::MotorDef& m, int n_speed = 41, int n_torque = 41);

}  // namespace iwdsim::io
