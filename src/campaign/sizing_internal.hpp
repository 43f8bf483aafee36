// What the three parts of sizing share (docs/sizing.md): the plan's reader (sizing_plan.cpp),
// the search (sizing_search.cpp) and the output files (sizing_output.cpp). Not a public header:
// only those files include it.
#pragma once

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/sizing.hpp"
#include "campaign/stats.hpp"
#include "io/number_format.hpp"

namespace iwdsim::campaign::sizing_detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Points of the first grid, from min to max (docs/sizing.md "Algorithm").
inline constexpr int kGridPoints = 5;
/// Points a refined grid puts between two neighbouring candidates.
inline constexpr int kRefinedPoints = 9;
/// The finest tolerance, as a fraction of max − min.
inline constexpr double kFinestTolerance = 1e-6;

/// The names of Statistic and Monotone, in their order, as the plan writes them.
const std::vector<std::string>& statistic_names();
const std::vector<std::string>& monotone_names();

// Numbers as io writes them (io/number_format.hpp): text, CSV (empty for none), JSON (null).
inline std::string num(double x) {
  return io::text_number(x);
}
inline std::string csv_num(double x) {
  return io::csv_number(x);
}
inline nlohmann::ordered_json ojnum(double x) {
  return io::ordered_json_number(x);
}

inline const std::string& statistic_name(Statistic s) {
  return statistic_names()[static_cast<std::size_t>(s)];
}

inline const std::string& monotone_name(Monotone m) {
  return monotone_names()[static_cast<std::size_t>(m)];
}

/// The name of a target's statistic in sizing.csv: "p95", "mean_ci95_high".
inline std::string statistic_column(const Target& t) {
  if (t.ci95) return t.at_most ? "mean_ci95_high" : "mean_ci95_low";
  return statistic_name(t.statistic);
}

/// A whole text as a finite number (a motor scale of the swept variable).
inline bool parse_number(const std::string& text, double& x) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, x);
  return !text.empty() && r.ec == std::errc() && r.ptr == e && std::isfinite(x);
}

/// A candidate of the minimised variable as text: its number, or a catalogue's datasheet path.
inline std::string value_text(const FreeVariable& f, double x) {
  if (!f.is_catalogue()) return num(x);
  return f.catalogue.at(static_cast<std::size_t>(x)).path;
}

/// The points of the first grid of the minimised variable: min, min + ¼(max − min), …, max.
inline std::vector<double> first_grid(const FreeVariable& f) {
  std::vector<double> xs;
  for (int i = 0; i < kGridPoints; ++i)
    xs.push_back(i + 1 == kGridPoints ? f.max : f.min + (f.max - f.min) * i / (kGridPoints - 1.0));
  return xs;
}

}  // namespace iwdsim::campaign::sizing_detail
