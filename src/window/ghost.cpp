// The ghost (window/ghost.hpp).
#include "window/ghost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/csv.hpp"

namespace iwdsim::window {

bool Ghost::load(const std::filesystem::path& file, std::string& why) {
  io::Diagnostics diag;
  const io::CsvTable tab = io::read_csv(file, diag);
  if (!diag.empty()) {
    why = diag.to_string();
    return false;
  }
  const int ct = tab.column("t_s"), cx = tab.column("x_m"), cy = tab.column("y_m"),
            cp = tab.column("yaw_rad"), cs = tab.column("s_m");
  if (ct < 0 || cx < 0 || cy < 0 || cp < 0 || cs < 0) {
    why = file.string() + ": no t_s, x_m, y_m, yaw_rad, s_m columns (a timeseries.csv)";
    return false;
  }
  for (std::size_t i = 0; i < tab.rows.size(); ++i) {  // numbers are finite (read_csv)
    const auto& r = tab.rows[i];
    if (!t_.empty() && !(r[ct] > t_.back())) {
      why = fmt::format("{}: data row {}: t_s = {} after {}; allowed times that increase",
                        file.string(), i + 1, r[ct], t_.back());
      return false;
    }
    t_.push_back(r[ct]);
    x_.push_back(r[cx]);
    y_.push_back(r[cy]);
    yaw_.push_back(r[cp]);
    s_.push_back(r[cs]);
  }
  if (t_.empty()) why = file.string() + ": no data rows";
  return !t_.empty();
}

bool Ghost::at(double time_s, double& x_m, double& y_m, double& yaw_rad, double& s_m) const {
  if (t_.empty() || time_s > t_.back()) return false;
  const auto it = std::upper_bound(t_.begin(), t_.end(), time_s);
  const std::size_t j = it == t_.begin() ? 1 : static_cast<std::size_t>(it - t_.begin());
  if (j >= t_.size()) return false;
  const double w = std::clamp((time_s - t_[j - 1]) / std::max(t_[j] - t_[j - 1], 1e-9), 0.0, 1.0);
  x_m = x_[j - 1] + w * (x_[j] - x_[j - 1]);
  y_m = y_[j - 1] + w * (y_[j] - y_[j - 1]);
  yaw_rad = yaw_[j - 1] + w * std::remainder(yaw_[j] - yaw_[j - 1], 2 * M_PI);
  s_m = s_[j - 1] + w * (s_[j] - s_[j - 1]);
  return true;
}

}  // namespace iwdsim::window
