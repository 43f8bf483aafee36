// Builds a campaign's report.html from its campaign.json and campaign.csv: the design-point
// tables here, the charts' data as one JSON block that campaign_report.js draws with the inlined
// echarts (docs/report.md, "The campaign report").
#include "report/campaign_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/analysis_output.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/json_file.hpp"
#include "io/number_format.hpp"
#include "report/assets.hpp"
#include "report/html.hpp"

namespace iwdsim::report {

namespace fs = std::filesystem;

namespace {

using html::esc;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kJsonKind = "a campaign.json written by iwdsim campaign";
constexpr const char* kCsvKind = "a campaign.csv written by iwdsim campaign";
/// The largest campaign.json or campaign.csv read: the campaign.csv of a plan's most jobs (a
/// million, src/campaign/plan.cpp) is about 300 MB.
constexpr std::uintmax_t kMaxFileBytes = 1u << 30;

[[noreturn]] void bad_input(const fs::path& file, int line, const std::string& found,
                            const std::string& allowed) {
  io::Diagnostics d;
  d.add({file.string(), "", line, found, allowed});
  d.throw_if_any();
  throw std::logic_error("unreachable");
}

/// campaign.json parsed (io/json_file.hpp) and its shape checked: what the report reads must be
/// there with the right type, so that a broken file is told as such, on a located line where
/// the JSON is bad.
json read_campaign_json(const fs::path& file) {
  json j =
      io::read_json_file(file, kJsonKind, "run `iwdsim campaign` on the plan again", kMaxFileBytes)
          .any_root()
          .json();
  const auto want = [&](bool ok, const std::string& what) {
    if (!ok) bad_input(file, 0, what, kJsonKind);
  };
  want(j.is_object(), "JSON that is not an object");
  want(j.value("format", "") == "iwdsim-campaign", "no \"format\": \"iwdsim-campaign\"");
  want(j.contains("figures") && j["figures"].is_object(), "no \"figures\" object");
  want(j.contains("design_points") && j["design_points"].is_array() && !j["design_points"].empty(),
       "no \"design_points\" list");
  for (const auto& [k, v] : j["figures"].items())
    want(v.is_string(), "a figure label that is not text (\"" + k + "\")");
  for (const json& p : j["design_points"]) {
    want(p.is_object() && p.contains("design") && p["design"].is_object() &&
             p.contains("figures") && p["figures"].is_object(),
         "a design point without \"design\" and \"figures\"");
    for (const auto& [k, f] : p["figures"].items())
      want(f.is_object(), "a design point's figure \"" + k + "\" that is not an object");
  }
  if (j.contains("verdict_criteria")) {  // a rated motor's campaign (docs/campaigns.md)
    want(j["verdict_criteria"].is_array(), "\"verdict_criteria\" that is not a list");
    for (const json& k : j["verdict_criteria"])
      want(k.is_string(), "a verdict criterion that is not text");
    for (const json& p : j["design_points"]) {
      want(p.contains("verdict") && p["verdict"].is_object(),
           "a design point without a \"verdict\" object (campaign.json has verdict_criteria)");
      for (const auto& [k, v] : p["verdict"].items())
        want(v.is_object() && v.value("routes_judged", json()).is_number_unsigned() &&
                 v.value("routes_meeting", json()).is_number_unsigned(),
             "a verdict criterion \"" + k + "\" without routes_judged and routes_meeting counts");
    }
  }
  return j;
}

/// A number of a campaign.csv cell, NaN when empty or not a number.
double number_or_nan(const std::string& t) {
  return io::csv_cell_number(t).value_or(kNaN);
}

/// A number of campaign.json, NaN when it is null or absent.
double num(const json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number()) return kNaN;
  return obj[key].get<double>();
}

json jnum(double x, int digits = 6) {
  return io::json_significant(x, digits);
}

/// A figure of the report: campaign.json's column, its label and the unit inside the label's
/// last brackets ("average speed [km/h]" → "km/h").
struct Figure {
  std::string column, label, unit;
};

std::string unit_of(const std::string& label) {
  const auto a = label.rfind('['), b = label.rfind(']');
  return a != std::string::npos && b != std::string::npos && b > a ? label.substr(a + 1, b - a - 1)
                                                                   : std::string("-");
}

/// The S2 window [s] of a figure column "s2_<W>s_rms_torque_nm" (job.cpp names them so), or
/// nullopt for any other column.
std::optional<double> s2_window(const std::string& column) {
  const std::string pre = "s2_", post = "s_rms_torque_nm";
  if (column.size() <= pre.size() + post.size() || column.rfind(pre, 0) != 0 ||
      column.compare(column.size() - post.size(), post.size(), post) != 0)
    return std::nullopt;
  const double w =
      number_or_nan(column.substr(pre.size(), column.size() - pre.size() - post.size()));
  if (!(w > 0)) return std::nullopt;
  return w;
}

/// Per design-key, the shortest tail of its dotted path that no other key ends with
/// ("vehicle.gear.ratio" → "ratio" unless another key also ends in "ratio").
std::vector<std::string> short_keys(const std::vector<std::string>& keys) {
  const auto tail = [](const std::string& k, int parts) {
    std::size_t p = k.size();
    for (int i = 0; i < parts; ++i) {
      const auto d = p == 0 ? std::string::npos : k.rfind('.', p - 1);
      if (d == std::string::npos) return k;
      p = d;
    }
    return k.substr(p + 1);
  };
  std::vector<std::string> out;
  for (const auto& k : keys) {
    std::string s = k;
    for (int parts = 1; parts < 16; ++parts) {
      const std::string t = tail(k, parts);
      bool unique = true;
      for (const auto& o : keys)
        if (&o != &k &&
            (o == t || (o.size() > t.size() && o.compare(o.size() - t.size(), t.size(), t) == 0 &&
                        o[o.size() - t.size() - 1] == '.')))
          unique = false;
      if (unique || t == k) {
        s = t;
        break;
      }
    }
    out.push_back(s);
  }
  return out;
}

/// "1..6" for consecutive seeds, else the list (the first 12 and how many more).
std::string seeds_text(const json& seeds) {
  std::vector<long long> v;
  for (const auto& s : seeds)
    if (s.is_number_integer()) v.push_back(s.get<long long>());
  if (v.empty()) return "–";
  bool run = v.size() > 2;
  for (std::size_t i = 1; i < v.size(); ++i) run = run && v[i] == v[i - 1] + 1;
  if (run) return fmt::format("{}..{}", v.front(), v.back());
  std::string t;
  for (std::size_t i = 0; i < v.size() && i < 12; ++i) t += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > 12) t += fmt::format(", … ({} in all)", v.size());
  return t;
}

/// Decimals that give a column's largest |mean| four significant digits (at least 0, at most 4).
int decimals_for(double largest) {
  if (!(largest > 0) || !std::isfinite(largest)) return 2;
  return std::clamp(3 - static_cast<int>(std::floor(std::log10(largest))), 0, 4);
}

struct Point {
  std::string name;                 ///< "P0"
  std::string design;               ///< "ratio=8, flow_lpm=20"
  std::string axis;                 ///< the name and each key=value on a line of its own
  const json* summary;              ///< its design_points[] entry
  std::vector<std::string> values;  ///< its value of each design key, as campaign.csv has it
};

class Builder {
  /// A design point's row head in the point tables: its name and its value of each design key.
  std::string point_row_head(std::size_t p) const {
    const json& design = (*points_[p].summary)["design"];
    std::string h = "<tr><th>" + points_[p].name + "</th>";
    for (const auto& k : keys_)
      h += "<td>" + esc(design.contains(k) ? design[k].get<std::string>() : "–") + "</td>";
    return h;
  }

 public:
  explicit Builder(const fs::path& dir)
      : json_file_(dir / "campaign.json"), csv_file_(dir / "campaign.csv") {
    c_ = read_campaign_json(json_file_);
    try {
      collect();
    } catch (const json::exception&) {
      bad_input(json_file_, 0, "a campaign.json of another shape (a value of another type)",
                kJsonKind);
    }
    read_routes();
  }

  std::string html() const {
    std::string h;
    h.reserve(assets::echarts_js().size() + 1'000'000);
    h += html::head("iwdsim campaign report");
    h += assets::report_css();
    h += "</style></head><body>\n<header><h1>iwdsim — campaign report</h1><p>Design points of "
         "one campaign side by side: their figures over routes, the distribution of each over "
         "the routes, the operating points, the short-term ratings and how many routes are "
         "enough (definitions in docs/report.md, “The campaign report”).</p></header>\n<main>\n";
    h += header_table();
    h += point_tables();
    h += figures_html();
    h += "</main>\n<script type=\"application/json\" id=\"iwdsim-data\">" +
         html::script_safe(data_.dump()) + "</script>\n<script>";
    h += assets::echarts_js();
    h += "</script>\n<script>";
    h += assets::campaign_report_js();
    h += "</script>\n</body></html>\n";
    return h;
  }

 private:
  void collect() {
    for (const auto& [k, v] : c_["figures"].items())
      figures_.push_back({k, v.get<std::string>(), unit_of(v.get<std::string>())});
    for (const auto& k : c_.value("design_keys", json::array()))
      keys_.push_back(k.get<std::string>());
    const auto shorts = short_keys(keys_);
    const json& pts = c_["design_points"];
    for (std::size_t p = 0; p < pts.size(); ++p) {
      Point pt{fmt::format("P{}", p), "", fmt::format("P{}", p), &pts[p], {}};
      for (std::size_t k = 0; k < keys_.size(); ++k) {
        const json& d = pts[p]["design"];
        const std::string v = d.contains(keys_[k]) ? d[keys_[k]].get<std::string>() : "–";
        pt.values.push_back(d.contains(keys_[k]) ? v : "");
        pt.design += (k ? ", " : "") + shorts[k] + "=" + v;
        pt.axis += "\n" + shorts[k] + "=" + v;
      }
      if (keys_.empty()) pt.design = "base scenario";
      points_.push_back(std::move(pt));
    }
  }

  const Figure* figure(const std::string& column) const {
    for (const auto& f : figures_)
      if (f.column == column) return &f;
    return nullptr;
  }

  /// Routes with a value of `column` at design point p (campaign.json's n).
  std::size_t n_of(std::size_t p, const std::string& column) const {
    const json& f = (*points_[p].summary)["figures"];
    return f.contains(column) ? f[column].value("n", std::size_t{0}) : 0;
  }

  /// Whether some design point has a value of `column`.
  bool has_values(const std::string& column) const {
    if (!figure(column)) return false;
    for (std::size_t p = 0; p < points_.size(); ++p)
      if (n_of(p, column) > 0) return true;
    return false;
  }

  /// campaign.csv: every job's figures, grouped by design point in job order.
  void read_routes() {
    values_.assign(figures_.size(), std::vector<std::vector<double>>(points_.size()));
    route_names_.assign(points_.size(), {});
    std::vector<std::string> header;
    std::map<std::string, std::size_t> col;
    std::vector<std::size_t> fig_col;
    // Read as RFC 4180 records (design values may be quoted); '#' starts no comment here.
    io::Diagnostics diag;
    io::CsvReader::Options opt;
    opt.comments = false;
    io::CsvReader in(csv_file_, std::string(kCsvKind).substr(2), diag, opt);
    std::vector<std::string> row;
    std::size_t jobs = 0;
    while (in.next(row)) {
      const int line = in.line();
      if (header.empty()) {
        header = row;
        for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
        for (const char* k : {"job", "point", "seed"})
          if (!col.count(k))
            bad_input(csv_file_, line, std::string("no ") + k + " column", kCsvKind);
        for (const auto& k : keys_)  // the plan's design keys (docs/campaigns.md §3)
          if (!col.count(k))
            bad_input(csv_file_, line, "no " + k + " column (a design key of campaign.json)",
                      std::string(kCsvKind) + " of the plan of campaign.json");
        for (const auto& f : figures_) {
          if (!col.count(f.column))
            bad_input(csv_file_, line, "no " + f.column + " column (campaign.json has that figure)",
                      std::string(kCsvKind) + " with campaign.json");
          fig_col.push_back(col.at(f.column));
        }
        continue;
      }
      if (row.size() != header.size())
        bad_input(csv_file_, line,
                  fmt::format("a row of {} fields (the header has {})", row.size(), header.size()),
                  kCsvKind);
      const std::string& point = row[col.at("point")];
      const double p = number_or_nan(point);
      if (!(p >= 0) || p >= static_cast<double>(points_.size()) || p != std::floor(p))
        bad_input(csv_file_, line, "point '" + point + "'",
                  fmt::format("a design point of campaign.json (0 to {})", points_.size() - 1));
      const auto pi = static_cast<std::size_t>(p);
      check_plan_row(row, col, line, jobs++, pi);
      for (std::size_t f = 0; f < figures_.size(); ++f)
        values_[f][pi].push_back(number_or_nan(row[fig_col[f]]));
      const std::string road = col.count("road") ? row[col.at("road")] : "";
      route_names_[pi].push_back((road.empty() ? "" : "road " + road + ", ") + "seed " +
                                 row[col.at("seed")]);
    }
    diag.throw_if_any();
    if (header.empty()) bad_input(csv_file_, 0, "an empty file", kCsvKind);
    const std::size_t want = c_.value("jobs", std::size_t{0});
    if (jobs != want)
      bad_input(csv_file_, 0, fmt::format("{} jobs (campaign.json has {})", jobs, want),
                std::string(kCsvKind) + " of the plan of campaign.json");
    build_data();
  }

  /// A campaign.csv row must be the job of campaign.json's plan it says it is: job numbers in
  /// order, and the design point's values (a campaign.csv of another plan is refused).
  void check_plan_row(const std::vector<std::string>& row,
                      const std::map<std::string, std::size_t>& col, int line, std::size_t job,
                      std::size_t point) const {
    const std::string& j = row[col.at("job")];
    if (number_or_nan(j) != static_cast<double>(job))
      bad_input(csv_file_, line, "job '" + j + "'",
                fmt::format("job {} (rows in job order, as iwdsim campaign writes them)", job));
    const std::size_t per = (*points_[point].summary).value("jobs", std::size_t{0});
    if (per > 0 && job / per != point)
      bad_input(csv_file_, line, fmt::format("job {} at design point {}", job, point),
                fmt::format("design point {} ({} jobs a point in campaign.json)", job / per, per));
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      const std::string& v = row[col.at(keys_[k])];
      if (v != points_[point].values[k])
        bad_input(csv_file_, line, fmt::format("{} = '{}' at design point {}", keys_[k], v, point),
                  fmt::format("'{}', campaign.json's value (a campaign.csv of its plan)",
                              points_[point].values[k]));
    }
  }

  // ---- HTML -------------------------------------------------------------------------------

  std::string header_table() const {
    std::string h =
        "<section id=\"campaign\"><h2>Campaign</h2><table class=\"kv\" "
        "id=\"table-campaign\">";
    const auto kv = [&](const std::string& k, const std::string& v) {
      h += "<tr><th>" + k + "</th><td class=\"text\">" + v + "</td></tr>";
    };
    kv("plan", esc(c_.value("plan", "–")));
    kv("scenario", esc(c_.value("scenario", "–")));
    const std::size_t failed = c_.value("failed_jobs", std::size_t{0});
    kv("jobs (design points × routes)",
       fmt::format("{} ({} × {}){}", c_.value("jobs", std::size_t{0}), points_.size(),
                   routes_per_point(),
                   failed ? fmt::format(", {} failed", failed) : std::string()));
    std::string keys;
    for (const auto& k : keys_) keys += (keys.empty() ? "" : ", ") + esc(k);
    kv("design keys", keys.empty() ? "none (the base scenario only)" : keys);
    std::string roads;
    for (const auto& r : c_.value("roads", json::array()))
      roads += (roads.empty() ? "" : ", ") + esc(r.get<std::string>());
    const json seeds = c_.value("seeds", json::array());
    const std::size_t n_roads = c_.value("roads", json::array()).size();
    kv("routes per design point",
       fmt::format(
           "{} — {} {} on {}", routes_per_point(), seeds.size() == 1 ? "seed" : "seeds",
           esc(seeds_text(seeds)),
           roads.empty() ? "the scenario's road" : (n_roads == 1 ? "road " : "roads ") + roads));
    kv("handling maps measured", fmt::format("{}", c_.value("handling_maps", std::size_t{0})));
    h += "</table></section>\n";
    return h;
  }

  std::size_t routes_per_point() const {
    return (*points_.front().summary).value("jobs", std::size_t{0});
  }

  /// One table: a row per design point, its design values, then per figure "mean ± half width"
  /// over "p5 / p50 / p95".
  std::string point_table(const std::string& id, const std::string& title,
                          const std::vector<std::string>& columns, bool with_runs) const {
    std::vector<const Figure*> figs;
    for (const auto& c : columns)
      if (has_values(c)) figs.push_back(figure(c));
    if (figs.empty()) return "";
    std::string h = "<h3>" + title + "</h3><div class=\"scroll\"><table class=\"points\" id=\"" +
                    id + "\"><tr><th>point</th>";
    for (const auto& k : keys_) h += "<th>" + esc(k) + "</th>";
    if (with_runs) h += "<th>routes</th><th>stop reasons</th>";
    for (const Figure* f : figs) h += "<th>" + esc(f->label) + "</th>";
    h += "</tr>";
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const json& pt = *points_[p].summary;
      h += point_row_head(p);
      if (with_runs) {
        const std::size_t failed = pt.value("failed", std::size_t{0});
        h += fmt::format("<td>{}{}</td><td class=\"text\">", pt.value("jobs", std::size_t{0}),
                         failed ? fmt::format(" ({} failed)", failed) : std::string());
        std::string stops;
        const json reasons = pt.value("stop_reasons", json::object());
        for (const auto& [reason, count] : reasons.items())
          stops += (stops.empty() ? "" : ", ") + esc(reason) + " (" + count.dump() + ")";
        h += stops + "</td>";
      }
      for (const Figure* f : figs) {
        double largest = 0;
        for (std::size_t q = 0; q < points_.size(); ++q)
          largest = std::max(
              largest,
              std::fabs(
                  num((*points_[q].summary)["figures"].value(f->column, json::object()), "mean")));
        const int d = decimals_for(largest);
        const json s = pt["figures"].value(f->column, json::object());
        const double mean = num(s, "mean"), lo = num(s, "ci95_low"), hi = num(s, "ci95_high");
        const std::size_t n = s.value("n", std::size_t{0});
        if (!std::isfinite(mean) || n == 0) {
          h += "<td>–</td>";
          continue;
        }
        const std::string hw = n >= 2 && std::isfinite(hi) && std::isfinite(lo)
                                   ? fmt::format(" ± {:.{}f}", (hi - lo) / 2, d)
                                   : std::string(" (1 route)");
        h += fmt::format(
            "<td><span class=\"mean\">{:.{}f}{}</span><br><span class=\"pct\">{:.{}f} / {:.{}f} "
            "/ {:.{}f}</span>{}</td>",
            mean, d, hw, num(s, "p5"), d, num(s, "p50"), d, num(s, "p95"), d,
            n < pt.value("jobs", n) ? fmt::format("<br><span class=\"pct\">n = {}</span>", n)
                                    : std::string());
      }
      h += "</tr>";
    }
    h += "</table></div>";
    return h;
  }

  std::string point_tables() const {
    std::string h =
        "<section id=\"points\"><h2>Design points side by side</h2><p class=\"hint\">Each cell: "
        "the mean over the design point's routes ± the half width of its 95 % confidence "
        "interval (Student t), and below it the 5th / 50th / 95th percentiles over the routes. "
        "“n = …” when fewer routes than the point's have a value.</p>";
    h += point_table("table-points-driving", "Driving, energy and torque",
                     {"average_speed_kmh", "energy_kwh_per_km", "peak_torque_nm", "rms_torque_nm"},
                     true);
    std::vector<std::string> s2, s2_empty;
    for (const auto& [w, column] : s2_columns())
      (has_values(column) ? s2 : s2_empty).push_back(column);
    h += point_table("table-points-s2",
                     "Short-term (S2) ratings: largest moving-window RMS torque of any motor [N·m]",
                     s2, false);
    if (!s2_empty.empty()) {
      std::string names;
      for (const auto& c : s2_empty)
        names += (names.empty() ? "" : ", ") + fmt::format("{:g} s", *s2_window(c));
      h +=
          "<p class=\"note\">Windows without a value (every route was shorter): " + names + ".</p>";
    }
    h += point_table("table-points-cooling", "Cooling",
                     {"max_motor_outlet_c", "max_winding_c", "required_eps_cmin_wpk"}, false);
    h += verdict_table();
    h += "</section>\n";
    return h;
  }

  /// The duty verdict per design point (a rated motor's campaign only): per criterion the share
  /// of the routes judged on which it meets, and how many of how many.
  std::string verdict_table() const {
    if (!c_.contains("verdict_criteria") || c_["verdict_criteria"].empty()) return "";
    std::string h =
        "<h3>Duty verdict: share of routes on which each criterion meets the datasheet</h3>"
        "<p class=\"hint\">Criteria as in each run's report (docs/motors.md, “The duty "
        "verdict”); a cell is the share of the routes judged (meets / judged). “–”: no route "
        "judged (no winding model, or every route failed).</p><div class=\"scroll\"><table "
        "class=\"points\" id=\"table-points-verdict\"><tr><th>point</th>";
    for (const auto& k : keys_) h += "<th>" + esc(k) + "</th>";
    for (const json& k : c_["verdict_criteria"]) h += "<th>" + esc(k.get<std::string>()) + "</th>";
    h += "</tr>";
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const json& pt = *points_[p].summary;
      h += point_row_head(p);
      for (const json& k : c_["verdict_criteria"]) {
        const json v = pt["verdict"].value(k.get<std::string>(), json::object());
        const std::size_t judged = v.value("routes_judged", std::size_t{0});
        const std::size_t meeting = v.value("routes_meeting", std::size_t{0});
        h += judged == 0 ? std::string("<td>–</td>")
                         : fmt::format(
                               "<td><span class=\"mean\">{:.0f} %</span><br><span "
                               "class=\"pct\">{} / {}</span></td>",
                               100.0 * static_cast<double>(meeting) / static_cast<double>(judged),
                               meeting, judged);
      }
      h += "</tr>";
    }
    return h + "</table></div>";
  }

  std::string figures_html() const {
    std::string h;
    const auto section = [&](const std::string& id, const std::string& title,
                             const std::string& hint, const std::string& body) {
      h += "<section class=\"figure\" id=\"fig-" + id + "\"><h2>" + title + "</h2>" +
           (hint.empty() ? "" : "<p class=\"hint\">" + hint + "</p>") + body + "</section>\n";
    };
    const auto charts = [&](const char* key, const char* cls) {
      std::string b =
          std::string("<div class=\"") + (std::string(cls) == "wide" ? "" : "grid") + "\">";
      for (const auto& c : data_["charts"])
        if (c["kind"] == key)
          b += "<div class=\"chart " + std::string(cls) + "\" id=\"chart-" +
               c["id"].get<std::string>() + "\"></div>";
      return b + "</div>";
    };
    const auto count = [&](const char* key) {
      std::size_t n = 0;
      for (const auto& c : data_["charts"]) n += c["kind"] == key ? 1 : 0;
      return n;
    };
    section("distributions", "Distributions over the routes",
            "One chart per figure, the design points side by side. Box: quartiles over the "
            "point's routes; whiskers: 5th and 95th percentiles; dots: one per route (spread "
            "sideways only to be seen; hover for the route); red: the mean with its 95 % "
            "confidence interval.",
            charts("distribution", "small"));
    std::string hm = charts("heatmap", "heat");
    if (count("heatmap") == 0)
      hm = "<p class=\"note\">campaign.json holds no operating points (every job failed).</p>";
    section("heatmaps", "Operating points over all routes (time per cell)",
            "Time-weighted histogram of the motors' operating points (mean of the motors, summed "
            "over every route of the design point) over rotor speed |n| and torque · sign ω: "
            "positive is motoring, negative braking. One colour scale for every design point, so "
            "the maps compare; the cells' sum is the routes' total driving time. The motor "
            "envelope is not drawn: campaign.json does not carry it (the run report of a job kept "
            "with --keep-runs draws it).",
            hm);
    section("s2", "Short-term (S2) ratings against the window length",
            "For each design point, the largest moving-window RMS torque of any motor over a "
            "window of that length, over all routes: the line joins the medians (p50), the bar "
            "spans the 5th to the 95th percentile. A window longer than every route has no "
            "value and is left out.",
            count("s2") ? charts("s2", "wide")
                        : "<p class=\"note\">No route was as long as the shortest window.</p>");
    section("ci", "How many routes are enough: the 95 % confidence half width against the routes",
            "Half width of the 95 % confidence interval of the mean over the first n routes "
            "(job order), for n = 2 … all: where the curve has flattened below the precision "
            "needed, more routes would not change the answer.",
            count("ci") ? charts("ci", "small")
                        : "<p class=\"note\">One route per design point: no interval.</p>");
    return h;
  }

  // ---- chart data --------------------------------------------------------------------------

  std::vector<std::pair<double, std::string>> s2_columns() const {
    std::vector<std::pair<double, std::string>> out;
    for (const auto& f : figures_)
      if (const auto w = s2_window(f.column)) out.emplace_back(*w, f.column);
    std::sort(out.begin(), out.end());
    return out;
  }

  void build_data() {
    json pts = json::array();
    for (const auto& p : points_)
      pts.push_back({{"name", p.name}, {"design", p.design}, {"axis", p.axis}});
    json charts = json::array();
    // Distributions: the main figures, each with its per-route values.
    std::vector<std::string> dist = {"average_speed_kmh",    "energy_kwh_per_km",  "peak_torque_nm",
                                     "rms_torque_nm",        "max_motor_outlet_c", "max_winding_c",
                                     "required_eps_cmin_wpk"};
    for (const auto& [w, column] : s2_columns()) dist.push_back(column);
    for (const auto& column : dist) {
      if (!has_values(column)) continue;
      const std::size_t f = static_cast<std::size_t>(figure(column) - figures_.data());
      json values = json::array(), ci = json::array();
      for (std::size_t p = 0; p < points_.size(); ++p) {
        json v = json::array();
        for (double x : values_[f][p]) v.push_back(jnum(x));
        values.push_back(std::move(v));
        const json s = (*points_[p].summary)["figures"].value(column, json::object());
        ci.push_back({jnum(num(s, "mean")), jnum(num(s, "ci95_low")), jnum(num(s, "ci95_high"))});
      }
      charts.push_back({{"id", "dist-" + column},
                        {"kind", "distribution"},
                        {"title", figures_[f].label},
                        {"unit", figures_[f].unit},
                        {"values", std::move(values)},
                        {"mean_ci", std::move(ci)}});
    }
    // Operating points: one map per design point, on one colour scale.
    double hmax = 0;
    for (const auto& p : points_) {
      const json& h = (*p.summary).value("operating_points_s", json());
      if (!h.is_object()) continue;
      for (const auto& s : h.at("seconds")) hmax = std::max(hmax, s.get<double>());
    }
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const json& h = (*points_[p].summary).value("operating_points_s", json());
      if (!h.is_object()) continue;
      const int sb = h.at("speed_bins").get<int>(), tb = h.at("torque_bins").get<int>();
      const json& sec = h.at("seconds");
      if (sb <= 0 || tb <= 0 ||
          sec.size() != static_cast<std::size_t>(sb) * static_cast<std::size_t>(tb))
        bad_input(json_file_, 0,
                  fmt::format("design point {}'s operating_points_s of {} cells, not {} × {}", p,
                              sec.size(), sb, tb),
                  kJsonKind);
      // Cells as [speed bin, torque bin, s], the empty ones left out.
      json cells = json::array();
      double total = 0;
      for (int i = 0; i < sb; ++i)
        for (int j = 0; j < tb; ++j) {
          const double s = sec[static_cast<std::size_t>(i * tb + j)].get<double>();
          total += s;
          if (s > 0) cells.push_back({i, j, io::significant(s, 5)});
        }
      charts.push_back({{"id", fmt::format("heatmap-{}", p)},
                        {"kind", "heatmap"},
                        {"point", p},
                        {"title", points_[p].name + "  " + points_[p].design},
                        {"speed_max_rpm", io::significant(core::radps_to_rpm(
                                              h.at("speed_max_radps").get<double>()))},
                        {"torque_max_nm", h.at("torque_max_nm").get<double>()},
                        {"speed_bins", sb},
                        {"torque_bins", tb},
                        {"cells", std::move(cells)},
                        {"total_s", io::significant(total, 5)},
                        {"out_of_frame_s", jnum(num(h, "out_of_frame_s"), 5)},
                        {"scale_max_s", io::significant(hmax, 5)}});
    }
    // S2 ratings against the window: per point p5/p50/p95 of each window that has values.
    {
      json windows = json::array(), per = json::array();
      std::vector<std::string> cols;
      for (const auto& [w, column] : s2_columns())
        if (has_values(column)) {
          windows.push_back(w);
          cols.push_back(column);
        }
      for (std::size_t p = 0; p < points_.size(); ++p) {
        json rows = json::array();
        for (std::size_t k = 0; k < cols.size(); ++k) {
          const json s = (*points_[p].summary)["figures"].value(cols[k], json::object());
          if (n_of(p, cols[k]) == 0) continue;  // no route of this point filled the window
          rows.push_back({windows[k], jnum(num(s, "p5")), jnum(num(s, "p50")), jnum(num(s, "p95")),
                          n_of(p, cols[k])});
        }
        per.push_back(std::move(rows));
      }
      if (!cols.empty())
        charts.push_back({{"id", "s2"}, {"kind", "s2"}, {"windows_s", windows}, {"points", per}});
    }
    // The 95 % half width against the number of routes.
    for (const char* column : {"average_speed_kmh", "max_motor_outlet_c", "energy_kwh_per_km"}) {
      json per = json::array();
      bool any = false;
      for (const auto& p : points_) {
        const json by = (*p.summary).value("ci95_half_width_by_routes", json::object());
        json rows = json::array();
        const json routes = by.value("routes", json::array()), hw = by.value(column, json::array());
        for (std::size_t i = 0; i < routes.size() && i < hw.size(); ++i)
          if (hw[i].is_number()) {
            rows.push_back({routes[i], jnum(hw[i].get<double>())});
            any = true;
          }
        per.push_back(std::move(rows));
      }
      const Figure* f = figure(column);
      if (!any || !f) continue;
      charts.push_back({{"id", std::string("ci-") + column},
                        {"kind", "ci"},
                        {"title", f->label},
                        {"unit", f->unit},
                        {"points", std::move(per)}});
    }
    json routes = json::array();
    for (const auto& r : route_names_) routes.push_back(r);
    data_ = {
        {"points", std::move(pts)}, {"routes", std::move(routes)}, {"charts", std::move(charts)}};
  }

  fs::path json_file_, csv_file_;
  json c_;
  std::vector<Figure> figures_;
  std::vector<std::string> keys_;
  std::vector<Point> points_;
  /// values_[figure][point][route]: campaign.csv's values (NaN: empty cell).
  std::vector<std::vector<std::vector<double>>> values_;
  std::vector<std::vector<std::string>> route_names_;  ///< [point][route]: "seed 3"
  json data_;
};

}  // namespace

std::string build_campaign_report(const fs::path& dir) {
  return Builder(dir).html();
}

void write_campaign_report(const fs::path& dir) {
  io::write_file_atomic(dir / "report.html", build_campaign_report(dir));
}

}  // namespace iwdsim::report
