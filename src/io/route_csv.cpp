// Route CSV reader (docs/model.md §6.3).
#include "io/route_csv.hpp"

#include <fmt/format.h>

#include "io/csv.hpp"

namespace iwdsim::io {

std::unique_ptr<core::TableRoute> read_route_csv(const std::filesystem::path& file,
                                                 Diagnostics& diag) {
  Diagnostics local;
  const CsvTable t = read_csv(file, local);
  const std::string name = file.string();
  const char* cols[] = {"s_m", "curvature_per_m", "grade", "mu", "f"};
  int idx[5];
  for (int k = 0; k < 5; ++k) {
    idx[k] = t.column(cols[k]);
    if (idx[k] < 0 && !t.header.empty())
      local.add({name, cols[k], 1, "no column '" + std::string(cols[k]) + "'",
                 "a header with s_m,curvature_per_m,grade,mu,f (extra columns allowed)"});
  }
  std::vector<double> s;
  std::vector<core::RoadPoint> pts;
  bool columns_ok = true;
  for (int k = 0; k < 5; ++k) columns_ok = columns_ok && idx[k] >= 0;
  if (columns_ok) {
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto& row = t.rows[r];
      const int ln = t.row_lines[r];
      core::RoadPoint p{row[idx[1]], row[idx[2]], row[idx[3]], row[idx[4]]};
      bool ok = true;
      if (!s.empty() && !(row[idx[0]] > s.back())) {
        local.add({name, "s_m", ln, fmt::format("{:g} after {:g}", row[idx[0]], s.back()),
                   "strictly increasing s_m"});
        ok = false;
      }
      if (!(p.mu > 0 && p.mu <= 2)) {
        local.add({name, "mu", ln, fmt::format("{:g}", p.mu), "a number in (0, 2]"});
        ok = false;
      }
      if (!(p.f >= 0 && p.f < 1)) {
        local.add({name, "f", ln, fmt::format("{:g}", p.f), "a number in [0, 1)"});
        ok = false;
      }
      if (!(std::abs(p.grade) < 1)) {
        local.add({name, "grade", ln, fmt::format("{:g}", p.grade), "a number in (-1, 1)"});
        ok = false;
      }
      if (ok) {
        s.push_back(row[idx[0]]);
        pts.push_back(p);
      }
    }
    if (local.empty() && s.size() < 2)
      local.add({name, "", 0, fmt::format("{} rows", s.size()), "at least 2 rows"});
  }
  for (const auto& d : local.items()) diag.add(d);
  if (!local.empty()) return nullptr;
  return std::make_unique<core::TableRoute>(std::move(s), std::move(pts));
}

}  // namespace iwdsim::io
