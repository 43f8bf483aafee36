// The ghost of `iwdsim drive --ghost RUN_DIR` (docs/drive.md, The view): where an earlier run
// was at each time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace iwdsim::window {

/// An earlier run's positions against time, from its timeseries.csv.
class Ghost {
 public:
  /// Reads `file` (a timeseries.csv: t_s, x_m, y_m, yaw_rad, s_m); false with `why` (whole
  /// "error: ..." lines from the CSV reader, or one reason) when it holds no usable track.
  bool load(const std::filesystem::path& file, std::string& why);

  /// Where the ghost is at `time_s` [s]: position [m], heading [rad] and arc length [m],
  /// interpolated between rows (before the first row: at the first row); false after the last
  /// row, and with fewer than two rows.
  bool at(double time_s, double& x_m, double& y_m, double& yaw_rad, double& s_m) const;

 private:
  std::vector<double> t_, x_, y_, yaw_, s_;
};

}  // namespace iwdsim::window
