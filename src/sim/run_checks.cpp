// The run's own checks of its result (docs/interface.md, "Warnings").
#include "sim/run_checks.hpp"

#include <fmt/format.h>

#include <cmath>

namespace iwdsim::sim {

std::vector<std::string> run_warnings(const RunResult& r, const RunTally& t,
                                      const std::vector<std::string>& wheel_names,
                                      const RoadEdges& edges) {
  std::vector<std::string> out;
  // A NaN balance is a failed check too (!(x <= limit)).
  if (!(std::fabs(r.energy.relative_error) <= kMaxBalanceError))
    out.push_back(fmt::format(
        "energy balance error {:.3g} (energy.balance_error) beyond {:g}: the energy figures do "
        "not add up; tighten solver.rtol or solver.atol",
        r.energy.relative_error, kMaxBalanceError));
  if (r.heat && !(std::fabs(r.heat->relative_error) <= kMaxBalanceError))
    out.push_back(fmt::format(
        "coolant heat balance error {:.3g} (coolant.heat_balance_error) beyond {:g}: the "
        "cooling figures do not add up; tighten solver.rtol or solver.atol",
        r.heat->relative_error, kMaxBalanceError));
  if (r.battery && !(std::fabs(r.battery->relative_error) <= kMaxBalanceError))
    out.push_back(
        fmt::format("battery energy balance error {:.3g} (battery.balance_error) beyond {:g}: the "
                    "battery figures do not add up; tighten solver.rtol or solver.atol",
                    r.battery->relative_error, kMaxBalanceError));
  if (t.time_s > 0.0) {
    for (std::size_t i = 0; i < t.lifted_s.size() && i < wheel_names.size(); ++i) {
      const double share = t.lifted_s[i] / t.time_s;
      if (share > kMaxLiftedShare)
        out.push_back(fmt::format(
            "wheel {} lifted (fz <= 0) for {:.1f} % of the run ({:.2f} s of {:.2f} s), more "
            "than {:g} %: check the centre of mass (cg_x_from_rear_m, cg_height_m) and the "
            "manoeuvre",
            wheel_names[i], 100.0 * share, t.lifted_s[i], t.time_s, 100.0 * kMaxLiftedShare));
    }
    if (t.off_road_s > kMaxOffRoadS && !edges.lanes)
      out.push_back(fmt::format(
          "vehicle off the road: its centre of mass was more than {:g} m (half the road's "
          "width: two lanes of lane_width_m) from the route's centre line for {:.2f} s, more "
          "than {:g} s; largest offset {:.2f} m",
          edges.half_width_m, t.off_road_s, kMaxOffRoadS, t.max_offset_m));
    else if (t.off_road_s > kMaxOffRoadS)
      out.push_back(fmt::format(
          "vehicle off the road: its centre of mass was beyond the road's edges (the widths of "
          "its lanes in the OpenDRIVE file) for {:.2f} s, more than {:g} s; largest offset "
          "{:.2f} m from the followed lane's centre",
          t.off_road_s, kMaxOffRoadS, t.max_offset_m));
  }
  return out;
}

std::string warning_lines(const std::vector<std::string>& warnings) {
  std::string s;
  for (const auto& w : warnings) s += "warning: " + w + "\n";
  return s;
}

}  // namespace iwdsim::sim
