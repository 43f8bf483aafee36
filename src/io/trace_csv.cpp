// Speed-trace reader (docs/model.md §7.1).
#include "io/trace_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "core/param_table.hpp"
#include "io/csv.hpp"

namespace iwdsim::io {

namespace {

// The column names of each quantity: FASTSim's, then iwdsim's own.
constexpr const char* kTime[] = {"cycSecs", "t_s"};
constexpr const char* kSpeed[] = {"cycMps", "speed_mps"};
constexpr const char* kGrade[] = {"cycGrade", "grade"};
constexpr const char* kShape =
    "cycSecs,cycMps[,cycGrade] or t_s,speed_mps[,grade] (other columns "
    "ignored)";

int find_column(const std::vector<std::string>& header, const char* const (&names)[2]) {
  for (const char* n : names)
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == n) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::shared_ptr<const core::Trace> read_trace_csv(const std::filesystem::path& file,
                                                  Diagnostics& diag) {
  Diagnostics local;
  const std::string name = file.string();
  int it = -1, iv = -1, ig = -1;
  std::string time_col, speed_col, grade_col;
  std::vector<core::TracePoint> pts;
  std::optional<double> previous_t;
  const bool read = read_csv_rows(
      file, local,
      [&](const std::vector<std::string>& header) {
        it = find_column(header, kTime);
        iv = find_column(header, kSpeed);
        ig = find_column(header, kGrade);
        if (it < 0)
          local.add(
              {name, "", 1, "no time column (cycSecs or t_s)", std::string("a header ") + kShape});
        if (iv < 0)
          local.add({name, "", 1, "no speed column (cycMps or speed_mps)",
                     std::string("a header ") + kShape});
        if (it < 0 || iv < 0) return false;
        time_col = header[static_cast<std::size_t>(it)];
        speed_col = header[static_cast<std::size_t>(iv)];
        if (ig >= 0) grade_col = header[static_cast<std::size_t>(ig)];
        return true;
      },
      [&](const std::vector<double>& row, int ln) {
        const core::TracePoint p{row[static_cast<std::size_t>(it)],
                                 row[static_cast<std::size_t>(iv)],
                                 ig >= 0 ? row[static_cast<std::size_t>(ig)] : 0.0};
        bool ok = true;
        if (!previous_t && p.t_s != 0.0) {
          local.add({name, time_col, ln,
                     fmt::format("{} s (the first time)", core::format_number(p.t_s)),
                     "a trace starting at 0 s"});
          ok = false;
        } else if (previous_t && !(p.t_s > *previous_t)) {
          local.add({name, time_col, ln,
                     fmt::format("{} s after {} s ({})", core::format_number(p.t_s),
                                 core::format_number(*previous_t),
                                 p.t_s == *previous_t ? "repeated" : "decreasing"),
                     "strictly increasing times"});
          ok = false;
        }
        if (!(p.speed_mps >= 0.0)) {
          local.add({name, speed_col, ln, fmt::format("{} m/s", core::format_number(p.speed_mps)),
                     "a speed >= 0 m/s"});
          ok = false;
        }
        if (!(std::fabs(p.grade) < 1.0)) {
          local.add(
              {name, grade_col, ln, core::format_number(p.grade), "a grade (tan α) in (-1, 1)"});
          ok = false;
        }
        for (const core::TraceRangeProblem& q : core::trace_range_problems(p)) {
          const bool time = q.value == core::TraceRangeProblem::Value::kTime;
          local.add({name, time ? time_col : speed_col, ln, q.found, q.allowed});
          ok = false;
        }
        if (ok) pts.push_back(p);
        if (!previous_t || p.t_s > *previous_t) previous_t = p.t_s;
        if (local.items().size() < 20) return true;
        local.add({name, "", ln, "more problems (the first 20 are shown)", "a file without them"});
        return false;
      });
  if (read && local.empty() && pts.size() < 2)
    local.add({name, "", 0, fmt::format("{} row{}", pts.size(), pts.size() == 1 ? "" : "s"),
               "a trace of at least 2 rows"});
  for (const auto& d : local.items()) diag.add(d);
  if (!local.empty()) return nullptr;
  return std::make_shared<const core::Trace>(std::move(pts));
}

}  // namespace iwdsim::io
