// The run's own checks of its result (docs/interface.md, "Warnings"): figures that say a result
// is not to be trusted as it stands — the energy or heat balance not closing, a wheel carrying no
// load, the vehicle beside the road. They are warnings: the run succeeds (exit status 0), each is
// printed as `warning: ...` on stderr and kept in summary.json `warnings`. Session::finish runs
// them, so `iwdsim run` and `iwdsim drive` check alike.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "road/opendrive_geometry.hpp"
#include "sim/run_result.hpp"

namespace iwdsim::sim {

/// Largest |energy.balance_error| and |coolant.heat_balance_error| without a warning [-]. The
/// shipped scenarios give at most 1.1e-7 and 5e-14 (the demo, seeds 1-10 of the paper run); at
/// the bounds of solver.rtol and solver.atol with 10 ms frames at most 6.3e-5; longer frames
/// with loose tolerances 1e-2 and more (docs/interface.md, "Warnings").
inline constexpr double kMaxBalanceError = 1e-3;
/// Largest share of the run's time a wheel may carry no load (fz <= 0) without a warning [-].
inline constexpr double kMaxLiftedShare = 0.05;
/// Longest time the centre of mass may be off the road (RoadEdges) without a warning [s].
inline constexpr double kMaxOffRoadS = 1.0;

/// Where the road ends on either side of the route's line: one lane of `half_width_m` each
/// side (two lanes of lane_width_m, one each way), or an imported road's own edges along the
/// route (`lanes`, owned by the route: road::LanedRoute of an OpenDRIVE file).
struct RoadEdges {
  double half_width_m = 0.0;
  const road::LaneWidths* lanes = nullptr;
  /// Whether a centre of mass `lateral_m` left of the line at route s [m] is off the road.
  bool beyond(double s_m, double lateral_m) const {
    if (!lanes) return std::fabs(lateral_m) > half_width_m;
    return lateral_m > lanes->left_at(s_m) || -lateral_m > lanes->right_at(s_m);
  }
};

/// What the checks count frame by frame (RunStatistics keeps it: it is part of a snapshot).
struct RunTally {
  std::vector<double> lifted_s;  ///< per wheel: time with fz <= 0 at the frame end [s]
  double off_road_s = 0.0;       ///< time with |lateral offset| > half the road's width [s]
  double max_offset_m = 0.0;     ///< largest |lateral offset| from the centre line [m]
  double time_s = 0.0;           ///< time counted [s]
  /// Where along the centre line the vehicle was at the last frame end [m], and its travelled
  /// distance then [m]: the next projection's guess (the travelled distance alone drifts from
  /// the centre line's arc length as the vehicle weaves).
  double route_s_m = 0.0, at_distance_m = 0.0;
};

/// The warnings of a run: its result, its tally, the wheel names (in the tally's order) and the
/// road's edges. Empty when every check passes.
std::vector<std::string> run_warnings(const RunResult& r, const RunTally& tally,
                                      const std::vector<std::string>& wheel_names,
                                      const RoadEdges& edges);

/// The warnings as the command line shows them: "warning: ...\n" each (on stderr).
std::string warning_lines(const std::vector<std::string>& warnings);

}  // namespace iwdsim::sim
