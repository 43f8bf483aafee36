// Route CSV reader (docs/model.md §6.3).
#include "io/route_csv.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/csv.hpp"

namespace iwdsim::io {

std::unique_ptr<core::TableRoute> read_route_csv(const std::filesystem::path& file,
                                                 Diagnostics& diag) {
  Diagnostics local;
  const std::string name = file.string();
  const char* cols[] = {"s_m", "curvature_per_m", "grade", "mu", "f"};
  int idx[5];
  int bank = -1;
  std::vector<double> s;
  std::vector<core::RoadPoint> pts;
  // Streamed (io::read_csv_rows): only the five road columns of each row are kept.
  const bool read = read_csv_rows(
      file, local,
      [&](const std::vector<std::string>& header) {
        bool ok = true;
        for (int k = 0; k < 5; ++k) {
          idx[k] = -1;
          for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == cols[k]) idx[k] = static_cast<int>(i);
          if (idx[k] < 0) {
            local.add({name, cols[k], 1, "no column '" + std::string(cols[k]) + "'",
                       "a header with s_m,curvature_per_m,grade,mu,f (extra columns allowed)"});
            ok = false;
          }
        }
        bank = -1;  // optional: the bank angle of an imported road (docs/model.md §6.3)
        for (std::size_t i = 0; i < header.size(); ++i)
          if (header[i] == "bank_rad") bank = static_cast<int>(i);
        return ok;
      },
      [&](const std::vector<double>& row, int ln) {
        core::RoadPoint p{row[idx[1]], row[idx[2]], row[idx[3]], row[idx[4]]};
        bool ok = true;
        if (bank >= 0) {
          p.bank_rad = row[static_cast<std::size_t>(bank)];
          if (!(std::abs(p.bank_rad) <= kMaxRouteBank_rad)) {
            local.add({name, "bank_rad", ln, fmt::format("{:g}", p.bank_rad),
                       fmt::format("a number in [-{0:g}, {0:g}] (rad)", kMaxRouteBank_rad)});
            ok = false;
          }
        }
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
        if (local.items().size() < 20) return true;
        local.add({name, "", ln, "more problems (the first 20 are shown)", "a file without them"});
        return false;
      });
  if (read && local.empty() && s.size() < 2)
    local.add({name, "", 0, fmt::format("{} rows", s.size()), "at least 2 rows"});
  for (const auto& d : local.items()) diag.add(d);
  if (!local.empty()) return nullptr;
  return std::make_unique<core::TableRoute>(std::move(s), std::move(pts));
}

}  // namespace iwdsim::io
