// Builds report.html from a run directory: decimated plot series (min/max per bucket, so peaks
// survive), requirement tables, inlined echarts and report.js (docs/report.md §3).
#include "report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "io/analysis_output.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/json_file.hpp"
#include "io/number_format.hpp"
#include "report/assets.hpp"
#include "report/html.hpp"
#include "sim/schema.hpp"

namespace iwdsim::report {

namespace sk = sim::schema::summary;  // summary.json keys
using html::esc;
using html::script_safe;
namespace {

using nlohmann::json;

[[noreturn]] void bad_input(const std::filesystem::path& file, const std::string& found,
                            const std::string& allowed) {
  io::Diagnostics d;
  d.add({file.string(), "", 0, found, allowed});
  d.throw_if_any();
  throw std::logic_error("unreachable");
}

constexpr const char* kSummaryKind = "a summary.json written by iwdsim run (docs/interface.md)";
constexpr const char* kTimeseriesKind = "timeseries.csv written by iwdsim run (docs/interface.md)";
constexpr const char* kRouteKind = "route.csv written by iwdsim run (docs/interface.md)";

/// summary.json parsed (io/json_file.hpp): a file that is not there, not a regular file, too
/// large or not a JSON object is bad input on one located line. Its values are read through
/// io::JsonValue: a value of another type than iwdsim writes is refused naming its key path.
io::JsonDocument read_summary(const std::filesystem::path& file) {
  io::JsonDocument doc = io::read_json_file(file, kSummaryKind, "run the scenario again");
  doc.root();  // refused unless an object
  return doc;
}

/// A CSV file of the run folder, nullopt-like (false) when it is absent: the report draws
/// without it. A file there that is not a regular file is refused (never read: a fifo would
/// block).
bool present(const std::filesystem::path& file) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(file, ec));
}

/// The numbers of one record of a CSV file iwdsim wrote into `vals` (NaN for an empty cell): a
/// record of another length or a cell that is not a number is refused on its line.
void numbers_of(const io::CsvReader& in, const std::vector<std::string>& header,
                const std::vector<std::string>& cells, std::vector<double>& vals,
                const char* kind) {
  io::Diagnostics d;
  if (cells.size() != header.size()) {
    d.add({in.file_name(), "", in.line(), fmt::format("{} values", cells.size()),
           fmt::format("{} values, one per header column (a {})", header.size(), kind)});
    d.throw_if_any();
  }
  vals.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (io::trimmed(cells[i]).empty()) {
      vals[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const auto v = io::csv_cell_number(cells[i]);
    if (!v) {
      d.add({in.file_name(), header[i], in.line(),
             "'" + std::string(io::trimmed(cells[i])).substr(0, 40) + "'",
             std::string("a number or an empty cell (a ") + kind + ")"});
      d.throw_if_any();
    }
    vals[i] = *v;
  }
}

/// The header of a CSV file iwdsim wrote (names without blanks at their ends); false for an
/// empty file. A reading problem is thrown.
bool read_header(io::CsvReader& in, std::vector<std::string>& header, io::Diagnostics& d) {
  if (!in.next(header)) {
    d.throw_if_any();
    return false;
  }
  for (auto& h : header) h = std::string(io::trimmed(h));
  return true;
}

/// Keeps, per time bucket, the samples with the smallest and the largest value, so that a
/// plotted series of any length has at most 2 points per bucket and keeps every peak.
class MinMaxDecimator {
 public:
  MinMaxDecimator(double t0, double t1, std::size_t buckets)
      : t0_(t0), width_((t1 > t0 ? t1 - t0 : 1.0) / static_cast<double>(buckets)), b_(buckets) {}
  void add(double t, double v) {
    if (!std::isfinite(v)) return;
    const auto i = static_cast<std::size_t>(
        std::clamp((t - t0_) / width_, 0.0, static_cast<double>(b_.size() - 1)));
    Cell& c = b_[i];
    if (!c.used || v < c.vmin) {
      c.vmin = v;
      c.tmin = t;
    }
    if (!c.used || v > c.vmax) {
      c.vmax = v;
      c.tmax = t;
    }
    c.used = true;
  }
  /// {"t": [...], "v": [...]} in time order.
  json to_json(int digits) const {
    json t = json::array(), v = json::array();
    for (const Cell& c : b_) {
      if (!c.used) continue;
      const bool min_first = c.tmin <= c.tmax;
      const double ta = min_first ? c.tmin : c.tmax, va = min_first ? c.vmin : c.vmax;
      const double tb = min_first ? c.tmax : c.tmin, vb = min_first ? c.vmax : c.vmin;
      t.push_back(io::json_significant(ta, 7));
      v.push_back(io::json_significant(va, digits));
      if (tb != ta) {
        t.push_back(io::json_significant(tb, 7));
        v.push_back(io::json_significant(vb, digits));
      }
    }
    return {{"t", std::move(t)}, {"v", std::move(v)}};
  }

 private:
  struct Cell {
    bool used = false;
    double vmin = 0, vmax = 0, tmin = 0, tmax = 0;
  };
  double t0_, width_;
  std::vector<Cell> b_;
};

/// Column position by header name.
std::map<std::string, std::size_t> column_index(const std::vector<std::string>& header) {
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  return col;
}

struct Column {
  std::string key;    ///< series name in the report
  std::size_t index;  ///< column in the CSV
  int digits;
};

/// Reads timeseries.csv once, streaming, into min/max-decimated series.
json read_timeseries(const std::filesystem::path& file, double duration_hint, std::size_t buckets) {
  if (!present(file)) return json{{"present", false}};
  io::Diagnostics diag;
  io::CsvReader in(file, kTimeseriesKind, diag);
  std::vector<std::string> header, cells;
  if (!read_header(in, header, diag)) return json{{"present", false}};
  const auto col = column_index(header);
  if (!col.count(sim::schema::kTime))
    bad_input(file, "no t_s column", "a timeseries.csv written by iwdsim run (docs/interface.md)");
  namespace schema = sim::schema;
  using schema::WheelColumn;
  // Wheels are told by their motor-torque columns (prefix + wheel name + suffix).
  const auto [tq_prefix, tq_suffix] = schema::wheel_column_parts(WheelColumn::kMotorTorque);
  std::vector<std::string> wheels;
  for (const auto& h : header)
    if (h.size() > tq_prefix.size() + tq_suffix.size() && h.rfind(tq_prefix, 0) == 0 &&
        h.compare(h.size() - tq_suffix.size(), tq_suffix.size(), tq_suffix) == 0)
      wheels.push_back(h.substr(tq_prefix.size(), h.size() - tq_prefix.size() - tq_suffix.size()));
  // Series are named by their columns; report.js builds the same names from data.schema.
  std::vector<Column> cols;
  const auto want = [&](const std::string& name, int digits) {
    if (col.count(name)) cols.push_back({name, col.at(name), digits});
  };
  want(schema::kSpeedKmh, 4);
  for (const char* c : {schema::kTraceSpeedKmh, schema::kBandLowKmh, schema::kBandHighKmh})
    want(c, 4);  // a trace run's driver columns
  for (const auto& w : wheels) want(schema::wheel_column(WheelColumn::kMotorTorque, w), 4);
  for (const auto& w : wheels) want(schema::wheel_column(WheelColumn::kMotorSpeed, w), 4);
  want(schema::kT1, 5);
  for (const auto& w : wheels) want(schema::wheel_column(WheelColumn::kCoolantOutlet, w), 5);
  want(schema::kT3, 5);
  want(schema::kT4, 5);
  want(schema::kRadiatorHeat, 4);
  want(schema::kBatterySoc, 6);  // a vehicle with a battery
  want(schema::kBatteryPower, 4);
  const std::size_t it = col.at(schema::kTime);

  double t_end = duration_hint;
  std::vector<double> v;
  if (!(t_end > 0.0)) {  // no duration in the summary: one extra pass for the time range
    io::CsvReader first(file, kTimeseriesKind, diag);
    std::vector<std::string> h;
    read_header(first, h, diag);
    while (first.next(cells)) {
      numbers_of(first, header, cells, v, kTimeseriesKind);
      if (std::isfinite(v[it])) t_end = v[it];
    }
    diag.throw_if_any();
  }
  std::vector<MinMaxDecimator> dec(cols.size(), MinMaxDecimator(0.0, t_end, buckets));
  std::size_t rows = 0;
  while (in.next(cells)) {
    numbers_of(in, header, cells, v, kTimeseriesKind);
    if (!std::isfinite(v[it])) continue;
    ++rows;
    const double t = v[it];
    for (std::size_t c = 0; c < cols.size(); ++c) dec[c].add(t, v[cols[c].index]);
  }
  diag.throw_if_any();
  json series = json::object();
  for (std::size_t c = 0; c < cols.size(); ++c)
    series[cols[c].key] = dec[c].to_json(cols[c].digits);
  return {{"present", rows > 0}, {"rows", rows}, {"wheels", wheels}, {"series", std::move(series)}};
}

/// Reads route.csv: a strided plan view coloured by μ and f, and a min/max curvature profile.
json read_route(const std::filesystem::path& file, const ReportOptions& opt) {
  if (!present(file)) return json{{"present", false}};
  io::Diagnostics diag;
  io::CsvReader in(file, kRouteKind, diag);
  std::vector<std::string> header, cells;
  if (!read_header(in, header, diag)) return json{{"present", false}};
  const auto col = column_index(header);
  for (const char* k : {"s_m", "curvature_per_m", "mu", "f"})
    if (!col.count(k))
      bad_input(file, std::string("no ") + k + " column",
                "a route.csv written by iwdsim run (docs/interface.md)");
  const bool has_xy = col.count("x_m") && col.count("y_m");
  std::vector<std::vector<double>> rows;
  std::vector<double> v;
  while (in.next(cells)) {
    numbers_of(in, header, cells, v, kRouteKind);
    rows.push_back(v);
  }
  diag.throw_if_any();
  if (rows.empty()) return json{{"present", false}};
  const auto at = [&](const std::vector<double>& r, const char* k) {
    const std::size_t i = col.at(k);
    return i < r.size() ? r[i] : std::numeric_limits<double>::quiet_NaN();
  };
  const std::size_t stride =
      std::max<std::size_t>(1, (rows.size() + opt.route_points - 1) / opt.route_points);
  json x = json::array(), y = json::array(), mu = json::array(), f = json::array(),
       s = json::array();
  for (std::size_t i = 0; i < rows.size(); i += stride) {
    if (i + stride >= rows.size()) i = rows.size() - 1;  // always keep the end point
    s.push_back(io::json_significant(at(rows[i], "s_m"), 7));
    if (has_xy) {
      x.push_back(io::json_significant(at(rows[i], "x_m"), 6));
      y.push_back(io::json_significant(at(rows[i], "y_m"), 6));
    }
    mu.push_back(io::json_significant(at(rows[i], "mu"), 3));
    f.push_back(io::json_significant(at(rows[i], "f"), 3));
  }
  const double s_end = at(rows.back(), "s_m"), s0 = at(rows.front(), "s_m");
  MinMaxDecimator k(s0, s_end, opt.profile_buckets);
  for (const auto& r : rows) k.add(at(r, "s_m"), at(r, "curvature_per_m"));
  json out = {{"present", true},  {"has_xy", has_xy}, {"s", s}, {"x", x},
              {"y", y},           {"mu", mu},         {"f", f}, {"curvature", k.to_json(4)},
              {"length_m", s_end}};
  // The profile (docs/report.md §3): elevation and grade, and the bank angle of a banked road.
  MinMaxDecimator grade(s0, s_end, opt.profile_buckets);
  for (const auto& r : rows) grade.add(at(r, "s_m"), at(r, "grade"));
  out["grade"] = grade.to_json(4);
  if (col.count("z_m")) {
    json z = json::array();
    for (std::size_t i = 0; i < rows.size(); i += stride) {
      if (i + stride >= rows.size()) i = rows.size() - 1;
      z.push_back(io::json_significant(at(rows[i], "z_m"), 6));
    }
    out["z"] = z;
  }
  if (col.count("bank_rad")) {
    MinMaxDecimator bank(s0, s_end, opt.profile_buckets);
    for (const auto& r : rows) bank.add(at(r, "s_m"), at(r, "bank_rad"));
    out["bank"] = bank.to_json(4);
  }
  return out;
}

/// The value at `path` below `j`, nullopt when a key on the way is absent; a value on the way
/// that is not an object is refused naming its key path.
std::optional<io::JsonValue> at_path(const io::JsonValue& j, const std::vector<std::string>& path) {
  std::optional<io::JsonValue> p = j;
  for (const auto& k : path) {
    p = p->optional_member(k);
    if (!p) return std::nullopt;
  }
  return p;
}

/// A number of the summary at `path` (NaN when absent or null; another type is refused).
double number_at(const io::JsonValue& j, const std::vector<std::string>& path) {
  const auto p = at_path(j, path);
  return p ? p->number_or_null() : std::numeric_limits<double>::quiet_NaN();
}

/// A figure from the summary for a table cell ("–" when absent or null; a flag as yes or no;
/// another type is refused naming its key path).
std::string num(const io::JsonValue& j, const std::vector<std::string>& path, int decimals) {
  const auto p = at_path(j, path);
  if (!p) return "–";
  if (p->json().is_boolean()) return p->boolean() ? "yes" : "no";
  const double x = p->number_or_null();
  return std::isnan(x) ? "–" : fmt::format("{:.{}f}", x, decimals);
}

std::string tables(const io::JsonValue& s) {
  std::string h;
  // The units by name: motors (in the order of vehicle.wheels where it is given) and axles.
  std::map<std::string, io::JsonValue> motors;
  std::vector<std::string> names;
  if (const auto m = s.optional_member(sk::kMotors))
    for (const auto& [name, u] : m->object()) {
      motors.emplace(name, u);
      names.push_back(name);
    }
  if (const auto wheels = at_path(s, {sk::kVehicle, "wheels"})) {
    names.clear();
    for (const io::JsonValue& w : wheels->array()) names.push_back(w.string());
  }
  std::vector<std::pair<std::string, io::JsonValue>> axles;
  if (const auto a = at_path(s, {sk::kAnalysis, "axles"})) axles = a->object();

  h += "<h3>Key figures</h3><table class=\"kv\" id=\"table-key\">";
  const auto kv = [&](const std::string& label, const std::string& value) {
    h += "<tr><th>" + label + "</th><td>" + value + "</td></tr>";
  };
  const double distance_m = number_at(s, {sk::kDistance});
  kv("distance [km]", std::isnan(distance_m) ? "–" : fmt::format("{:.3f}", distance_m / 1e3));
  kv("duration [s]", num(s, {sk::kDuration}, 1));
  kv("average speed [km/h]", num(s, {sk::kAverageSpeed}, 2));
  kv("max speed [km/h]", num(s, {sk::kMaxSpeed}, 2));
  kv("running average settled at [m] (±" + num(s, {sk::kRunningAverage, "tolerance"}, 2) + ")",
     num(s, {sk::kRunningAverage, "settled_distance_m"}, 0));
  kv("net electrical energy per km [kWh/km]", num(s, {sk::kEnergy, "kwh_per_km"}, 3));
  kv("traction / regeneration / motor loss [kWh]",
     num(s, {sk::kEnergy, "traction_kwh"}, 3) + " / " + num(s, {sk::kEnergy, "regen_mech_kwh"}, 3) +
         " / " + num(s, {sk::kEnergy, "motor_loss_kwh"}, 3));
  kv("share of spent energy: traction / loss",
     num(s, {sk::kEnergy, "shares", "traction_of_spent"}, 3) + " / " +
         num(s, {sk::kEnergy, "shares", "loss_of_spent"}, 3));
  h += "</table>";

  h += "<h3>Per motor and axle</h3><table id=\"table-motors\"><tr><th>unit</th><th>peak |T| "
       "[N·m]</th>"
       "<th>max T [N·m]</th><th>min T [N·m]</th><th>RMS T [N·m]</th><th>peak P [kW]</th>"
       "<th>peak regen P [kW]</th><th>max speed [rpm]</th><th>mean loss [kW]</th>"
       "<th>sustained loss [kW]</th><th>const. torque</th><th>const. power</th><th>regen</th>"
       "<th>at limit</th><th>idle</th></tr>";
  const auto unit_row = [&](const std::string& name, const io::JsonValue& u) {
    h += "<tr><td>" + esc(name) + "</td>";
    for (const char* k : {"peak_torque_nm", "max_torque_nm", "min_torque_nm", "rms_torque_nm"})
      h += "<td>" + num(u, {k}, 0) + "</td>";
    for (const char* k : {"peak_power_kw", "peak_regen_power_kw"})
      h += "<td>" + num(u, {k}, 1) + "</td>";
    h += "<td>" + num(u, {"max_speed_rpm"}, 0) + "</td>";
    h += "<td>" + num(u, {"mean_loss_kw"}, 2) + "</td><td>" + num(u, {"sustained_loss_kw"}, 2) +
         "</td>";
    for (const char* k : {"constant_torque", "constant_power", "regen", "at_limit", "idle"})
      h += "<td>" + num(u, {"time_shares", k}, 3) + "</td>";
    h += "</tr>";
  };
  for (const auto& n : names)
    if (motors.count(n)) unit_row(n, motors.at(n));
  for (const auto& [name, u] : axles) unit_row(name, u);
  h += "</table>";

  // Short-term ratings: rows = windows, columns = units
  const auto window_table = [&](const std::string& id, const std::string& title, const char* key,
                                int decimals) {
    h += "<h3>" + title + "</h3><table id=\"" + id + "\"><tr><th>window</th>";
    for (const auto& n : names) h += "<th>" + esc(n) + "</th>";
    for (const auto& a : axles) h += "<th>" + esc(a.first) + "</th>";
    h += "</tr>";
    const auto windows = [](const io::JsonValue& u) {
      const auto w = u.optional_member("windows");
      return w ? w->array() : std::vector<io::JsonValue>{};
    };
    const std::vector<io::JsonValue> wins = names.empty() || !motors.count(names[0])
                                                ? std::vector<io::JsonValue>{}
                                                : windows(motors.at(names[0]));
    for (std::size_t w = 0; w < wins.size(); ++w) {
      const double window_s = number_at(wins[w], {"window_s"});
      const double ws = std::isnan(window_s) ? 0.0 : window_s;
      const auto full_v = wins[w].optional_member("full");
      const bool full = full_v && full_v->boolean();
      h += "<tr><th>" + (ws >= 60 ? fmt::format("{:g} min", ws / 60) : fmt::format("{:g} s", ws)) +
           (full ? "" : " *") + "</th>";
      const auto cell = [&](const io::JsonValue& u) {
        const std::vector<io::JsonValue> uw = windows(u);
        h += "<td>" + (w < uw.size() ? num(uw[w], {key}, decimals) : std::string("–")) + "</td>";
      };
      for (const auto& n : names)
        if (motors.count(n)) cell(motors.at(n));
      for (const auto& a : axles) cell(a.second);
      h += "</tr>";
    }
    h += "</table>";
  };
  window_table("table-window-torque", "Short-term ratings: maximum moving-window RMS torque [N·m]",
               "max_rms_torque_nm", 0);
  window_table("table-window-loss", "Maximum moving-window mean loss [kW]", "max_mean_loss_kw", 2);
  h += "<p class=\"note\">* the run was shorter than the window: the value is the whole-run "
       "figure.</p>";

  h += "<h3>Cooling</h3><table class=\"kv\" id=\"table-cooling\">";
  kv("max motor outlet T2 [°C]", num(s, {sk::kCoolant, "max_motor_outlet_c"}, 2));
  kv("max T1 / T3 / T4 [°C]", num(s, {sk::kCoolant, "max_node_c", "t1"}, 2) + " / " +
                                  num(s, {sk::kCoolant, "max_node_c", "t3"}, 2) + " / " +
                                  num(s, {sk::kCoolant, "max_node_c", "t4"}, 2));
  kv("heat rejected [kWh]", num(s, {sk::kCoolant, "heat_rejected_kwh"}, 3));
  kv("sustained heat Q<sub>sust</sub> [kW] (window " +
         num(s, {sk::kCoolant, "sustained_window_s"}, 0) +
         " s, full: " + num(s, {sk::kCoolant, "sustained_window_full"}, 0) + ")",
     num(s, {sk::kCoolant, "sustained_heat_kw"}, 2));
  kv("required ε·C<sub>min</sub> for outlet ≤ " + num(s, {sk::kCoolant, "target_outlet_c"}, 0) +
         " °C at ambient " + num(s, {sk::kCoolant, "ambient_c"}, 0) + " °C [W/K]",
     num(s, {sk::kCoolant, "required_eps_cmin_wpk"}, 0));
  kv("ε·C<sub>min</sub> the run's radiator achieved [W/K]",
     num(s, {sk::kCoolant, "run_eps_cmin_wpk"}, 0));
  h += "</table>";
  if (const auto d = s.optional_member(sk::kDerating)) {  // docs/model.md §4.3: torque cut =
                                                          // (1 − f)·envelope limit
    h += "<h3>Thermal derating</h3><table id=\"table-derating\"><tr><th>motor</th><th>time "
         "derated [s]</th><th>largest torque cut [N·m]</th><th>∫ torque cut dt [N·m·s]</th></tr>";
    h += "<tr><td>any motor</td><td>" + num(*d, {"time_derated_s"}, 1) +
         "</td><td>–</td><td>–</td></tr>";
    if (const auto per = d->optional_member("motors"))
      for (const auto& n : names)
        if (const auto u = per->optional_member(n))
          h += "<tr><td>" + esc(n) + "</td><td>" + num(*u, {"time_derated_s"}, 1) + "</td><td>" +
               num(*u, {"max_torque_cut_nm"}, 0) + "</td><td>" + num(*u, {"torque_cut_nms"}, 0) +
               "</td></tr>";
    h += "</table>";
  }
  return h;
}

/// The output names report.js needs, from sim/schema.hpp.
json schema_json() {
  namespace schema = sim::schema;
  using schema::WheelColumn;
  const auto parts = [](WheelColumn c) {
    const auto [prefix, suffix] = schema::wheel_column_parts(c);
    return json::array({prefix, suffix});
  };
  return {{"columns",
           {{"speed", schema::kSpeedKmh},
            {"trace_speed", schema::kTraceSpeedKmh},
            {"band_low", schema::kBandLowKmh},
            {"band_high", schema::kBandHighKmh},
            {"t1", schema::kT1},
            {"t3", schema::kT3},
            {"t4", schema::kT4},
            {"q_rad", schema::kRadiatorHeat},
            {"battery_soc", schema::kBatterySoc},
            {"battery_power", schema::kBatteryPower}}},
          {"wheel",
           {{"motor_torque", parts(WheelColumn::kMotorTorque)},
            {"motor_speed", parts(WheelColumn::kMotorSpeed)},
            {"coolant_outlet", parts(WheelColumn::kCoolantOutlet)}}},
          {"summary",
           {{"running_average", schema::summary::kRunningAverage},
            {"coolant", schema::summary::kCoolant},
            {"analysis", schema::summary::kAnalysis},
            {"vehicle", schema::summary::kVehicle},
            {"drive_quality", schema::summary::kDriveQuality},
            {"battery", schema::summary::kBattery}}}};
}

/// The battery's figures (summary.json battery; docs/model.md §8): "" without a battery.
std::string battery_table(const io::JsonValue& s) {
  const auto battery = s.optional_member(sk::kBattery);
  if (!battery) return "";
  const io::JsonValue& b = *battery;
  std::string h = "<table class=\"kv\" id=\"table-battery\">";
  const auto kv = [&](const std::string& label, const std::string& value) {
    h += "<tr><th>" + label + "</th><td>" + value + "</td></tr>";
  };
  const double distance_m = number_at(s, {sk::kDistance});
  const double km = std::isnan(distance_m) ? 0.0 : distance_m / 1e3;
  const double per_km = number_at(b, {"kwh_per_km"});
  kv("energy at the battery [kWh/km] / [kWh/mi]",
     num(b, {"kwh_per_km"}, 4) + " / " +
         (std::isnan(per_km) ? std::string("–") : fmt::format("{:.4f}", per_km * 1.609344)));
  kv("the motors' net electrical energy [kWh/km]", num(s, {sk::kEnergy, "kwh_per_km"}, 4));
  kv("stored energy used [kWh] over [km]",
     num(b, {"drawn_kwh"}, 4) + fmt::format(" over {:.3f}", km));
  kv("state of charge initial / lowest / final [-]", num(b, {"soc_initial"}, 4) + " / " +
                                                         num(b, {"soc_lowest"}, 4) + " / " +
                                                         num(b, {"soc_final"}, 4));
  kv("discharged / charged at the terminal [kWh]",
     num(b, {"discharged_kwh"}, 4) + " / " + num(b, {"charged_kwh"}, 4));
  kv("battery loss / auxiliary load [kWh]",
     num(b, {"loss_kwh"}, 4) + " / " + num(b, {"auxiliary_kwh"}, 4));
  // Where the braking went: regeneration is held within what the battery accepts, the friction
  // brakes take the rest (docs/model.md §8).
  kv("braking: regeneration at the motor shafts / friction brakes [kWh]",
     num(s, {sk::kEnergy, "regen_kwh"}, 4) + " / " +
         num(s, {sk::kEnergy, "balance", "friction_brake_kwh"}, 4));
  kv("capacity [kWh]", num(b, {"capacity_kwh"}, 1));
  const double balance = number_at(b, {"balance_error"});
  kv("battery balance error [-]",
     std::isnan(balance) ? std::string("–") : fmt::format("{:.2e}", balance));
  h += "</table><p class=\"note\">Energy at the battery: capacity × fall of the state of charge "
       "over the distance driven (docs/model.md §8).</p>";
  return h;
}

/// A trace run's drive quality (summary.json drive_quality; docs/model.md §7.2, docs/report.md §3):
/// "" for other runs.
std::string drive_quality_table(const io::JsonValue& s) {
  const auto quality = s.optional_member(sk::kDriveQuality);
  if (!quality) return "";
  const io::JsonValue& q = *quality;
  std::string h = "<table class=\"kv\" id=\"table-drive-quality\">";
  const auto kv = [&](const std::string& label, const std::string& value) {
    h += "<tr><th>" + label + "</th><td>" + value + "</td></tr>";
  };
  kv("time outside the EPA band (±2 mph, ±1 s) [s]", num(q, {"time_outside_band_s"}, 1));
  kv("excursions outside the band / largest [km/h]",
     num(q, {"band_excursions"}, 0) + " / " + num(q, {"worst_excursion_kmh"}, 2));
  kv("RMSSE, root mean squared speed error [km/h]", num(q, {"rmsse_kmh"}, 3));
  kv("ER, energy rating [%]", num(q, {"er_pct"}, 2));
  kv("DR, distance rating [%]", num(q, {"dr_pct"}, 2));
  kv("EER, energy economy rating [%]", num(q, {"eer_pct"}, 2));
  kv("ASCR, absolute speed change rating [%]", num(q, {"ascr_pct"}, 2));
  kv("IWR, inertial work rating [%]", num(q, {"iwr_pct"}, 2));
  kv("cycle energy driven / target [kJ]",
     num(q, {"driven", "cycle_energy_kj"}, 1) + " / " + num(q, {"target", "cycle_energy_kj"}, 1));
  kv("distance driven / target [m]",
     num(q, {"driven", "distance_m"}, 1) + " / " + num(q, {"target", "distance_m"}, 1));
  kv("road load A [N], B [N/(m/s)], C [N/(m/s)²], m<sub>e</sub> [kg]",
     num(q, {"road_load", "a_n"}, 1) + ", " + num(q, {"road_load", "b_n_per_mps"}, 1) + ", " +
         num(q, {"road_load", "c_n_per_mps2"}, 3) + ", " + num(q, {"road_load", "mass_eff_kg"}, 0));
  h += "</table><p class=\"note\">SAE J2951 on a 10 Hz basis, speeds filtered twice by a "
       "centred 5-point average; the band is counted on the driven speed as recorded "
       "(docs/model.md §7.2).</p>";
  return h;
}

/// A boolean member of `c`, `otherwise` when absent.
bool flag(const io::JsonValue& c, std::string_view key, bool otherwise) {
  const auto x = c.optional_member(key);
  return x ? x->boolean() : otherwise;
}

/// What a verdict criterion is held against, for the table (docs/motors.md).
std::string criterion_label(const std::string& key, const io::JsonValue& c) {
  if (key == "peak_torque") return "peak torque |T| / T<sub>peak</sub>(ω), worst operating point";
  if (key == "peak_power") return "peak power |T ω| / the peak curve's largest power";
  if (key == "s1_rms") return "RMS over the run of T / T<sub>S1</sub>(ω) (continuous, S1)";
  if (key == "winding_temperature") return "peak winding temperature [°C] / limit";
  if (key == "derating") return "time derated [s]";
  const auto kind = c.optional_member("kind");
  const bool s2 = kind && kind->string() == "s2";
  const auto duration = c.optional_member("duration_s");
  return fmt::format("worst {:g} s window: RMS of T / T<sub>{}</sub>(ω) ({})",
                     duration ? duration->number() : 0.0, s2 ? "S2" : "peak",
                     s2 ? "IEC 60034-1 S2, from cold" : "manufacturer's peak rating");
}

/// The duty verdict (summary.json verdict; docs/motors.md "The duty verdict"): "" without.
std::string verdict_table(const io::JsonValue& s) {
  const auto verdict = s.optional_member(sk::kVerdict);
  if (!verdict) return "";
  const io::JsonValue& v = *verdict;
  const io::JsonValue crit = v.member("criteria");
  std::string h = "<h3>Duty verdict against the motor's ratings: " +
                  std::string(flag(v, "meets", false) ? "meets" : "fails") +
                  "</h3><table id=\"table-verdict\"><tr><th>criterion</th><th>value</th>"
                  "<th>limit</th><th>verdict</th><th>margin [%]</th><th>where</th></tr>";
  for (const io::JsonValue& key_j : v.member("order").array()) {
    const std::string key = key_j.string();
    const io::JsonValue c = crit.member(key);
    h += "<tr><td>" + criterion_label(key, c) + "</td>";
    if (!flag(c, "judged", false)) {
      const auto why = c.optional_member("why");
      h += "<td>–</td><td>–</td><td>not judged</td><td>–</td><td>" +
           esc(why ? why->string() : std::string()) + "</td></tr>";
      continue;
    }
    const bool temp = key == "winding_temperature", time = key == "derating";
    const int dec = temp || time ? 1 : 3;
    const bool meets = flag(c, "meets", false);
    h += "<td>" + num(c, {"value"}, dec) + "</td><td>" + num(c, {"limit"}, dec) + "</td>";
    h += meets ? "<td style=\"color:#1a7f37\">meets</td>" : "<td style=\"color:#c00\">fails</td>";
    h += "<td>" + num(c, {"margin_pct"}, 1) + "</td><td>";
    std::string where;
    if (const auto motor = c.optional_member("motor"); motor && !motor->string().empty())
      where = "motor " + esc(motor->string()) + ", ";
    if (c.has("speed_rpm"))
      where += num(c, {"speed_rpm"}, 0) + " rpm, " + num(c, {"torque_nm"}, 0) + " N·m, ";
    const char* when = c.has("duration_s") ? "window ending at t = "
                       : time              ? "first at t = "
                                           : "t = ";
    const auto value = c.optional_member("value");
    if (!time || (value && value->number_or_null() > 0.0))
      where += when + num(c, {"t_s"}, 2) + " s";
    if (!flag(c, "full", true)) where += " (run shorter: whole-run figure)";
    h += where + "</td></tr>";
  }
  h += "</table><p class=\"note\">Ratios of the duty to the datasheet curves at the speed the "
       "motor ran, at the data voltage " +
       num(v, {"ratings", "data_voltage_v"}, 0) +
       " V; margin > 0 meets by, < 0 fails by; the winding margin is of the rise from ambient "
       "to the limit; a window is moving, so a short-time rating from cold (S2) is read "
       "conservatively (docs/motors.md, \"The duty verdict\").</p>";
  return h;
}

}  // namespace

namespace {

std::string build_html(const std::filesystem::path& run_dir, const io::JsonDocument& doc,
                       const ReportOptions& opt) {
  const io::JsonValue summary = doc.root();
  const double duration_s = number_at(summary, {sk::kDuration});
  const double duration = std::isnan(duration_s) ? 0.0 : duration_s;
  json data;
  data["summary"] = doc.tree();
  data["route"] = read_route(run_dir / "route.csv", opt);
  data["timeseries"] = read_timeseries(run_dir / "timeseries.csv", duration, opt.time_buckets);
  data["schema"] = schema_json();

  std::string html;
  html.reserve(assets::echarts_js().size() + 2'000'000);
  html += html::head("iwdsim report");
  html += assets::report_css();
  html +=
      "</style></head><body>\n<header><h1>iwdsim — operating modes of the wheel motors</h1>"
      "<p>Run directory report: route, speed, motor torques and speeds, coolant, operating points, "
      "and the requirements they imply (definitions in docs/report.md).</p></header>\n<main>\n";
  const auto fig = [&](const std::string& id, const std::string& title, const std::string& paper,
                       const std::string& extra = "") {
    html += "<section class=\"figure\" id=\"fig-" + id + "\"><h2>" + title +
            " <span class=\"paper\">" + paper + "</span></h2>" + extra +
            "<div class=\"chart\" id=\"chart-" + id + "\"></div></section>\n";
  };
  fig("route-mu", "Route plan view coloured by μ<sub>max</sub>", "paper Figure 5");
  fig("route-f", "Route plan view coloured by rolling resistance f", "paper Figure 5");
  fig("curvature", "Curvature, μ and f along the route", "paper Figure 5");
  fig("profile", "Elevation, grade and bank along the route", "docs/model.md §1");
  fig("speed", "Speed and running average speed", "paper Figure 7");
  if (summary.has(sk::kDriveQuality))  // a trace run: how well it followed its trace
    fig("trace", "Trace, EPA speed-tolerance band and driven speed", "SAE J2951",
        drive_quality_table(summary));
  if (summary.has(sk::kBattery))  // a vehicle with a battery
    fig("battery", "Battery state of charge and terminal power", "docs/model.md §8",
        battery_table(summary));
  fig("torque", "Motor torques", "paper Figure 8",
      "<p class=\"hint\">Click a wheel in the legend to hide or show it; drag or scroll to "
      "zoom.</p>");
  fig("rotor", "Rotor speeds", "paper Figure 9");
  fig("coolant", "Coolant temperatures of the loop nodes", "paper Figure 10");
  const bool verdict = summary.has(sk::kVerdict);
  std::string heat_note;
  if (verdict) {  // a motor with ratings: its curves and, with a loss map, efficiency contours
    const auto map = summary.member(sk::kVerdict).optional_member("efficiency_map");
    heat_note = !map || map->json().is_null()
                    ? "<p class=\"note\">With the datasheet's peak, S1 and short-time curves; "
                      "no efficiency contours: the motor has no loss map.</p>"
                    : "<p class=\"note\">With the datasheet's peak, S1 and short-time curves "
                      "over the motor's efficiency contours (from its loss map).</p>";
  }
  fig("heatmap", "Operating points over the torque envelope (time per cell)", "eq. (2)",
      "<label>motor <select id=\"heatmap-unit\"></select></label>" + heat_note);
  html += "<section id=\"tables\"><h2>Requirements</h2>" + verdict_table(summary) +
          tables(summary) + "</section>\n</main>\n";
  // Text that is not UTF-8 (a foreign CSV header) is replaced, not thrown about.
  html += "<script type=\"application/json\" id=\"iwdsim-data\">" +
          script_safe(data.dump(-1, ' ', false, json::error_handler_t::replace)) + "</script>\n";
  html += "<script>";
  html += assets::echarts_js();
  html += "</script>\n<script>";
  html += assets::report_js();
  if (verdict) {
    html += "</script>\n<script>";
    html += assets::report_verdict_js();
  }
  html += "</script>\n</body></html>\n";
  return html;
}

}  // namespace

std::string build_report(const std::filesystem::path& run_dir, const ReportOptions& opt) {
  return build_html(run_dir, read_summary(run_dir / "summary.json"), opt);
}

void write_report(const std::filesystem::path& run_dir, const ReportOptions& options) {
  io::write_file_atomic(run_dir / "report.html", build_report(run_dir, options));
}

}  // namespace iwdsim::report
